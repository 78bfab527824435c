//! Golden tests of files that are not UTF-8: `fixtures/encoding/<label>.wrl`, written in the
//! encoding its name says (`shift_jis`, `latin1`: WHATWG labels).
//!
//! * Read as they are (the default), they give back their bytes exactly: the lossless printer
//!   byte for byte, and the canonical form with the same bytes in its comments and strings
//!   (`<label>.expected.wrl`, not UTF-8 either);
//! * read with their encoding named, their text is Unicode and the canonical form is UTF-8
//!   (`<label>.expected.utf8.wrl`).
//!
//! Bless with `UPDATE_EXPECT=1 cargo test --test golden_encoding`.

mod common;

use vrml_parser::{NonUtf8, Options, canonical, decode, encode, encoding_rs::Encoding, parse};

#[test]
fn files_that_are_not_utf8_round_trip_byte_for_byte_or_decode_to_utf8() {
    let mut failures = Vec::new();
    let files = common::fixtures("encoding");
    assert!(files.len() >= 2, "fixtures/encoding has too few files");
    for path in files {
        let raw = std::fs::read(&path).expect("fixture is readable");
        assert!(
            std::str::from_utf8(&raw).is_err(),
            "{}: a fixture of this stage must not be UTF-8",
            path.display()
        );
        // Kept: byte for byte, one warning.
        let decoded = decode(&raw, &Options::default()).expect("fixture decodes");
        let found = decoded
            .not_utf8
            .expect("bytes that are not UTF-8 are found");
        assert!(found.bytes > 0 && found.warning().is_some());
        let doc = parse(&decoded.text).unwrap_or_else(|e| {
            panic!("{}", e.render((&path.display().to_string(), &decoded.text)))
        });
        assert_eq!(
            *encode(&doc.to_string()),
            raw[..],
            "{}: the lossless printer gives back the bytes",
            path.display()
        );
        let pretty = canonical(&doc);
        let again = canonical(&parse(&pretty).expect("the canonical form parses"));
        assert_eq!(again, pretty, "{}: idempotent", path.display());
        let kept = encode(&pretty);
        assert!(
            std::str::from_utf8(&kept).is_err(),
            "the bytes are still there"
        );
        common::golden_bytes(
            &common::sibling(&path, ".expected.wrl"),
            &kept,
            &mut failures,
        );

        // Decoded from the encoding the file's name says: Unicode text, UTF-8 output.
        let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("");
        let label = stem.split('-').next().unwrap_or(stem);
        let encoding = Encoding::for_label(label.as_bytes())
            .unwrap_or_else(|| panic!("{}: `{label}` names no encoding", path.display()));
        let options = Options {
            non_utf8: NonUtf8::Decode(encoding),
            ..Options::default()
        };
        let decoded = decode(&raw, &options).expect("fixture decodes");
        let found = decoded
            .not_utf8
            .expect("bytes that are not UTF-8 are found");
        assert!(!found.malformed, "{}: all of it is {label}", path.display());
        assert!(
            found.warning().is_none(),
            "what was asked for is no warning"
        );
        let doc = parse(&decoded.text).expect("the decoded text parses");
        assert_eq!(doc.to_string(), decoded.text);
        let pretty = canonical(&doc);
        // Same tokens as the kept form: the encoding changes the characters, not the syntax.
        assert_eq!(
            common::significant_tokens(&pretty).len(),
            common::significant_tokens(&decode(&kept, &Options::default()).unwrap().text).len()
        );
        common::golden(
            &common::sibling(&path, ".expected.utf8.wrl"),
            &pretty,
            &mut failures,
        );
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
