//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

// Each test file uses some of these.
#[allow(unused_imports)]
pub use wrl_test_support::{Expect, expectations, report};

/// The shared corpus, or `None` (with a message saying so) when it is absent.
pub fn corpus() -> Option<PathBuf> {
    wrl_test_support::corpus("the corpus tests")
}

/// The significant tokens of VRML text after its first line, found by a tokenizer written
/// independently of the parser: strings, brackets, braces, dots, and words or numbers; comments,
/// whitespace and commas dropped. Two texts that parse to the same tree apart from trivia have
/// the same tokens.
pub fn significant_tokens(text: &str) -> Vec<&str> {
    let body = match text.find(['\n', '\r']) {
        Some(i) => &text[i..],
        None => "",
    };
    let b = body.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b' ' | b'\t' | b'\n' | b'\r' | b',' => i += 1,
            b'#' => {
                while i < b.len() && b[i] != b'\n' && b[i] != b'\r' {
                    i += 1;
                }
            }
            b'"' => {
                let start = i;
                i += 1;
                while i < b.len() && b[i] != b'"' {
                    i += if b[i] == b'\\' { 2 } else { 1 };
                }
                i = (i + 1).min(b.len());
                out.push(&body[start..i]);
            }
            b'{' | b'}' | b'[' | b']' => {
                out.push(&body[i..i + 1]);
                i += 1;
            }
            _ => {
                let start = i;
                while i < b.len()
                    && !matches!(
                        b[i],
                        b' ' | b'\t'
                            | b'\n'
                            | b'\r'
                            | b','
                            | b'#'
                            | b'"'
                            | b'{'
                            | b'}'
                            | b'['
                            | b']'
                    )
                {
                    i += 1;
                }
                let word = &body[start..i];
                let wb = word.as_bytes();
                let number = wb[0].is_ascii_digit()
                    || matches!(wb[0], b'+' | b'-')
                    || (wb[0] == b'.' && wb.get(1).is_some_and(u8::is_ascii_digit));
                if number {
                    out.push(word);
                } else {
                    // `A.b`, `A . b` and `A. b` are the same ROUTE tokens.
                    let mut rest = word;
                    while let Some(dot) = rest.find('.') {
                        if dot > 0 {
                            out.push(&rest[..dot]);
                        }
                        out.push(".");
                        rest = &rest[dot + 1..];
                    }
                    if !rest.is_empty() {
                        out.push(rest);
                    }
                }
            }
        }
    }
    out
}

/// A unified-style line diff of two texts, for failure messages (first differing lines only).
pub fn diff(expected: &str, actual: &str) -> String {
    let (e, a): (Vec<&str>, Vec<&str>) = (expected.lines().collect(), actual.lines().collect());
    let first = e
        .iter()
        .zip(&a)
        .position(|(x, y)| x != y)
        .unwrap_or(e.len().min(a.len()));
    let mut out = format!("first difference at line {}:\n", first + 1);
    for l in e.iter().skip(first).take(5) {
        out.push_str(&format!("- {l}\n"));
    }
    for l in a.iter().skip(first).take(5) {
        out.push_str(&format!("+ {l}\n"));
    }
    out
}

/// Compare `actual` with the golden file `expected_path`; with `UPDATE_EXPECT=1`, write it
/// instead. A mismatch is pushed onto `failures` with a diff.
pub fn golden(expected_path: &Path, actual: &str, failures: &mut Vec<String>) {
    if std::env::var_os("UPDATE_EXPECT").is_some_and(|v| v == "1") {
        std::fs::write(expected_path, actual).expect("golden file is writable");
        return;
    }
    match std::fs::read_to_string(expected_path) {
        Ok(expected) if expected == actual => {}
        Ok(expected) => failures.push(format!(
            "{} differs (bless with UPDATE_EXPECT=1):\n{}",
            expected_path.display(),
            diff(&expected, actual)
        )),
        Err(_) => failures.push(format!(
            "{} is missing (create it with UPDATE_EXPECT=1)",
            expected_path.display()
        )),
    }
}

/// [`golden`] for output that need not be UTF-8 (bytes kept from a Latin-1 or Shift-JIS file):
/// compared byte for byte, the diff shown with the bad bytes replaced.
pub fn golden_bytes(expected_path: &Path, actual: &[u8], failures: &mut Vec<String>) {
    if std::env::var_os("UPDATE_EXPECT").is_some_and(|v| v == "1") {
        std::fs::write(expected_path, actual).expect("golden file is writable");
        return;
    }
    match std::fs::read(expected_path) {
        Ok(expected) if expected == actual => {}
        Ok(expected) => failures.push(format!(
            "{} differs (bless with UPDATE_EXPECT=1):\n{}",
            expected_path.display(),
            diff(
                &String::from_utf8_lossy(&expected),
                &String::from_utf8_lossy(actual)
            )
        )),
        Err(_) => failures.push(format!(
            "{} is missing (create it with UPDATE_EXPECT=1)",
            expected_path.display()
        )),
    }
}

/// The `.wrl` inputs of a fixture folder (not the `.expected.wrl` outputs), sorted.
pub fn fixtures(stage: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures")
        .join(stage);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("fixture folder is readable").path())
        .filter(|p| {
            let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
            (name.ends_with(".wrl") || name.ends_with(".wrl.gz")) && !name.contains(".expected.")
        })
        .collect();
    files.sort();
    files
}

/// `dir/stem` + `suffix` for a fixture `dir/stem.wrl`.
pub fn sibling(fixture: &Path, suffix: &str) -> PathBuf {
    let name = fixture.file_name().and_then(|n| n.to_str()).unwrap_or("");
    let stem = name
        .strip_suffix(".wrl.gz")
        .or_else(|| name.strip_suffix(".wrl"))
        .unwrap_or(name);
    fixture.with_file_name(format!("{stem}{suffix}"))
}

/// Decode, parse and resolve a corpus file with EXTERNPROTOs loaded from inside the corpus only;
/// `None` when it does not decode or parse.
pub fn resolve(
    root: &Path,
    path: &str,
    strict: bool,
) -> Option<(
    String,
    Result<vrml_runtime::Resolved, vrml_runtime::ResolveError>,
)> {
    resolve_options(root, path, strict, false)
}

/// [`resolve`] with `allow_x3d` as given (not strict).
#[allow(dead_code)]
pub fn resolve_with(
    root: &Path,
    path: &str,
    allow_x3d: bool,
) -> Option<(
    String,
    Result<vrml_runtime::Resolved, vrml_runtime::ResolveError>,
)> {
    resolve_options(root, path, false, allow_x3d)
}

fn resolve_options(
    root: &Path,
    path: &str,
    strict: bool,
    allow_x3d: bool,
) -> Option<(
    String,
    Result<vrml_runtime::Resolved, vrml_runtime::ResolveError>,
)> {
    let raw = std::fs::read(root.join(path)).ok()?;
    let text = vrml_parser::decode(&raw, &vrml_parser::Options::default())
        .ok()?
        .text
        .into_owned();
    let document = vrml_parser::parse(&text).ok()?;
    let result = resolve_at(&document, root, path, strict, allow_x3d);
    Some((text, result))
}

/// Resolve `document` as if it were the corpus file `root/path` (its EXTERNPROTOs and
/// Inlines read through a loader confined to `root`).
pub fn resolve_at(
    document: &vrml_parser::Document,
    root: &Path,
    path: &str,
    strict: bool,
    allow_x3d: bool,
) -> Result<vrml_runtime::Resolved, vrml_runtime::ResolveError> {
    let loader = vrml_runtime::FileLoader::new(root.to_path_buf());
    let location = root.join(path).to_string_lossy().into_owned();
    let options = vrml_runtime::Options {
        strict,
        allow_x3d,
        loader: Some(&loader),
        location: &location,
        ..vrml_runtime::Options::default()
    };
    vrml_runtime::resolve(document, &options)
}

/// The corpus files that are X3D content under a VRML97 header which `--allow-x3d` reads
/// (`tests/corpus_resolve.rs` lists them with what VRML97 says of each; three more there are
/// not X3D constructs and stay errors: a USE of one PROTO default's DEF in another, and PROTO
/// instances USEd inside their own field values).
#[allow(dead_code)]
pub const X3D_CONTENT: &[&str] = &[
    "castle-engine+demo-models/shadow_volumes/fountain.wrl",
    "castle-engine+demo-models/nurbs/errors/no_longer_supported_vrml97_amendment_nurbs/nurbs_curve_interpolators.wrl",
    "create3000+titania/Library/Tests/PROTO/RandomSwitcher_proto.wrl",
    "create3000+titania/Library/Tests/PROTO/References.wrl",
    "create3000+titania/Library/Tests/PROTO/Particle/Particle.wrl",
    "create3000+titania/Library/Tests/PROTO/Particle/particleEmmiter.wrl",
    "create3000+titania/Library/Tests/Basic/SelfReference.wrl",
    "create3000+titania/Library/Tests/Navigation/LOD.wrl",
    "create3000+titania/Library/Tests/Scripting/UserDefinedFields.wrl",
    "create3000+titania/Library/Tests/PROTO/GoldenSphereAnimation.wrl",
];
