//! Golden tests of the resolver and the resolved printer: `fixtures/resolve/*.wrl` resolve
//! (EXTERNPROTOs loaded from `fixtures/`, never outside it) and print as `*.expected.wrl`, with
//! their warnings in `*.warnings`; what they print resolves again to the same scene.
//! `fixtures/resolve-errors/*.wrl` fail with every error in `*.err` (`*-strict.wrl` are
//! resolved with `Options::strict`). Bless with `UPDATE_EXPECT=1 cargo test`.

mod common;

use std::path::{Path, PathBuf};
use vrml_runtime::{Diagnostic, FileLoader, Options, Source, WriteOptions};

fn fixtures_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures")
        .canonicalize()
        .expect("fixtures/ exists")
}

/// Diagnostics rendered with paths relative to `fixtures/`, so the goldens do not depend on
/// where the repository is checked out.
fn render(diagnostics: &[Diagnostic], name: &str, text: &str, sources: &[Source]) -> String {
    let root = format!("{}/", fixtures_dir().display());
    diagnostics
        .iter()
        .map(|d| d.render((name, text), sources))
        .collect::<String>()
        .replace(&root, "")
}

fn resolve_file(
    path: &Path,
    strict: bool,
) -> (
    String,
    Result<vrml_runtime::Resolved, vrml_runtime::ResolveError>,
) {
    let text = std::fs::read_to_string(path).expect("fixture is readable");
    let document = vrml_parser::parse(&text)
        .unwrap_or_else(|e| panic!("{}", e.render((&path.display().to_string(), &text))));
    let loader = FileLoader::new(fixtures_dir());
    let location = path.to_string_lossy().into_owned();
    let options = Options {
        strict,
        loader: Some(&loader),
        location: &location,
        ..Options::default()
    };
    let result = vrml_runtime::resolve(&document, &options);
    (text, result)
}

fn name(path: &Path) -> String {
    path.strip_prefix(fixtures_dir())
        .unwrap_or(path)
        .to_string_lossy()
        .into_owned()
}

#[test]
fn resolve_fixtures_print_as_expected_and_resolve_again_to_the_same_scene() {
    let mut failures = Vec::new();
    let files: Vec<PathBuf> = common::fixtures("resolve")
        .into_iter()
        .map(|p| p.canonicalize().unwrap())
        .collect();
    assert!(files.len() >= 7, "fixtures/resolve has too few files");
    for path in files {
        let (text, result) = resolve_file(&path, false);
        let resolved = match result {
            Ok(r) => r,
            Err(e) => {
                failures.push(render(&e.errors, &name(&path), &text, &e.sources));
                continue;
            }
        };
        let written = vrml_runtime::write(&resolved.scene, &WriteOptions::default());
        common::golden(
            &common::sibling(&path, ".expected.wrl"),
            &written,
            &mut failures,
        );
        let warnings = render(&resolved.warnings, &name(&path), &text, &resolved.sources);
        let warnings_path = common::sibling(&path, ".warnings");
        if !warnings.is_empty() || warnings_path.exists() {
            common::golden(&warnings_path, &warnings, &mut failures);
        }
        // The output is a scene of its own: it parses, resolves, and prints the same again.
        match vrml_parser::parse(&written) {
            Err(e) => failures.push(format!(
                "{}: output does not parse: {}",
                name(&path),
                e.render(("output", &written))
            )),
            Ok(doc) => match vrml_runtime::resolve(&doc, &Options::default()) {
                Err(e) => failures.push(format!(
                    "{}: output does not resolve:\n{}",
                    name(&path),
                    render(&e.errors, "output", &written, &e.sources)
                )),
                Ok(again) => {
                    let twice = vrml_runtime::write(&again.scene, &WriteOptions::default());
                    if twice != written {
                        failures.push(format!(
                            "{}: resolving the output changes it:\n{}",
                            name(&path),
                            common::diff(&written, &twice)
                        ));
                    }
                }
            },
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn resolve_error_fixtures_report_every_error() {
    let mut failures = Vec::new();
    let files: Vec<PathBuf> = common::fixtures("resolve-errors")
        .into_iter()
        .map(|p| p.canonicalize().unwrap())
        .collect();
    assert!(
        files.len() >= 6,
        "fixtures/resolve-errors has too few files"
    );
    for path in files {
        let strict = path.to_string_lossy().ends_with("-strict.wrl");
        let (text, result) = resolve_file(&path, strict);
        match result {
            Ok(_) => failures.push(format!("{}: resolved, but it should fail", name(&path))),
            Err(e) => {
                let mut rendered = render(&e.errors, &name(&path), &text, &e.sources);
                rendered.push_str(&render(&e.warnings, &name(&path), &text, &e.sources));
                common::golden(&common::sibling(&path, ".err"), &rendered, &mut failures);
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Big arrays are written in chunks formatted on two threads and streamed: the text is the same
/// through `write` and `write_to`, it parses, and resolving and writing it again gives it back.
#[test]
fn big_arrays_stream_and_round_trip() {
    let text = "#VRML V2.0 utf8\nShape { geometry FractMountain { n 700 roughness 1.5 seed 3 colorByHeight TRUE } }\n";
    let document = vrml_parser::parse(text).unwrap();
    let scene = vrml_runtime::resolve(&document, &Options::default())
        .unwrap()
        .scene;
    let written = vrml_runtime::write(&scene, &WriteOptions::default());
    let mut streamed = Vec::new();
    vrml_runtime::write_to(&scene, &WriteOptions::default(), &mut streamed).unwrap();
    assert_eq!(written.as_bytes(), streamed.as_slice());
    assert!(
        written.len() > 5_000_000,
        "a big scene: {} bytes",
        written.len()
    );
    let again = vrml_parser::parse(&written).unwrap();
    let scene2 = vrml_runtime::resolve(&again, &Options::default())
        .unwrap()
        .scene;
    assert!(
        vrml_runtime::write(&scene2, &WriteOptions::default()) == written,
        "the big scene does not round-trip"
    );
}
