//! Golden tests of the syntax stage: `fixtures/parse/*.wrl` parse, print back byte for byte, and
//! format to `*.expected.wrl` (warnings to `*.warnings`); `fixtures/parse-errors/*.wrl` are
//! rejected with the rendered error in `*.err`. Bless with `UPDATE_EXPECT=1 cargo test`.

mod common;

use vrml_parser::{Options, canonical, decode, parse};

fn name(path: &std::path::Path) -> String {
    path.file_name()
        .and_then(|n| n.to_str())
        .unwrap_or("")
        .to_string()
}

#[test]
fn parse_fixtures_round_trip_and_format_as_expected() {
    let mut failures = Vec::new();
    let files = common::fixtures("parse");
    assert!(files.len() >= 8, "fixtures/parse has too few files");
    for path in files {
        let raw = std::fs::read(&path).expect("fixture is readable");
        let text = decode(&raw, &Options::default())
            .expect("fixture decodes")
            .text;
        let doc = match parse(&text) {
            Ok(doc) => doc,
            Err(e) => {
                failures.push(e.render((&name(&path), &text)));
                continue;
            }
        };
        if doc.to_string() != *text {
            failures.push(format!("{}: lossless print differs", path.display()));
        }
        let pretty = canonical(&doc);
        match parse(&pretty) {
            Ok(again) if canonical(&again) == pretty => {}
            Ok(_) => failures.push(format!(
                "{}: canonical form is not idempotent",
                path.display()
            )),
            Err(e) => failures.push(format!(
                "{}: canonical form does not parse: {e}",
                path.display()
            )),
        }
        assert_eq!(
            common::significant_tokens(&text),
            common::significant_tokens(&pretty),
            "{}",
            path.display()
        );
        common::golden(
            &common::sibling(&path, ".expected.wrl"),
            &pretty,
            &mut failures,
        );
        let warnings: String = doc
            .warnings
            .iter()
            .map(|w| w.render((&name(&path), &text)))
            .collect();
        let warnings_path = common::sibling(&path, ".warnings");
        if !warnings.is_empty() || warnings_path.exists() {
            common::golden(&warnings_path, &warnings, &mut failures);
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn error_fixtures_are_rejected_with_the_expected_message() {
    let mut failures = Vec::new();
    let files = common::fixtures("parse-errors");
    assert!(files.len() >= 10, "fixtures/parse-errors has too few files");
    for path in files {
        let raw = std::fs::read(&path).expect("fixture is readable");
        let rendered = match decode(&raw, &Options::default()) {
            Err(e) => format!("{}: error: {e}\n", name(&path)),
            Ok(decoded) => match parse(&decoded.text) {
                Ok(_) => {
                    failures.push(format!("{}: parsed, but it should not", path.display()));
                    continue;
                }
                Err(e) => e.render((&name(&path), &decoded.text)),
            },
        };
        common::golden(&common::sibling(&path, ".err"), &rendered, &mut failures);
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
