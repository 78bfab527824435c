//! Golden tests of the X3D converter: each `fixtures/x3d/*.wrl` (not the `lib-*.wrl` files
//! their EXTERNPROTOs load) resolves, and converts to `*.x3d` (XML encoding) and `*.x3dv`
//! (classic VRML encoding); `expand-*.wrl` also to `*.expanded.x3d` / `*.expanded.x3dv`, the
//! flattened scene of `wrl convert --expand`. Every XML output is well-formed (`roxmltree`).
//! Bless with `UPDATE_EXPECT=1 cargo test --test golden_x3d`.

mod common;

use std::path::Path;
use vrml_x3d::{Encoding, Options};

fn well_formed(xml: &str, name: &str, failures: &mut Vec<String>) {
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..roxmltree::ParsingOptions::default()
    };
    match roxmltree::Document::parse_with_options(xml, options) {
        Ok(doc) => {
            let root = doc.root_element();
            let scene = root.children().find(|n| n.has_tag_name("Scene"));
            if !root.has_tag_name("X3D") || scene.is_none() {
                failures.push(format!("{name}: not <X3D> with a <Scene>"));
            }
        }
        Err(e) => failures.push(format!("{name}: not well-formed XML: {e}")),
    }
}

#[test]
fn x3d_fixtures_convert_as_expected() {
    let mut failures = Vec::new();
    let fixtures: Vec<_> = common::fixtures("x3d")
        .into_iter()
        .filter(|p| !p.file_name().unwrap().to_string_lossy().starts_with("lib-"))
        .collect();
    for path in &fixtures {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let text = std::fs::read_to_string(path).expect("fixture is readable");
        let document = vrml_parser::parse(&text).expect("fixture parses");
        let loader = vrml_runtime::FileLoader::new(path.parent().unwrap().to_path_buf());
        let location = path.to_string_lossy().into_owned();
        let options = vrml_runtime::Options {
            loader: Some(&loader),
            location: &location,
            // X3D content under a VRML97 header, read as `--allow-x3d` reads it.
            allow_x3d: name.contains("x3d-content"),
            ..vrml_runtime::Options::default()
        };
        let resolved = match vrml_runtime::resolve(&document, &options) {
            Ok(resolved) => resolved,
            Err(e) => {
                failures.push(format!("{name} does not resolve: {e}"));
                continue;
            }
        };
        let converted = vrml_x3d::convert(&document, &Options::default());
        for w in &converted.warnings {
            // The one rename the converter warns about, as the fixture asks for it.
            let expected = name.starts_with("rename-prototype")
                && w.message.contains("is an X3D built-in node");
            if !expected {
                failures.push(format!("{name}: conversion warns: {}", w.message));
            }
        }
        if name.starts_with("rename-prototype") && converted.warnings.len() != 1 {
            failures.push(format!(
                "{name}: {} warnings, 1 expected",
                converted.warnings.len()
            ));
        }
        let mut outputs = vec![(converted.x3d, "")];
        if name.starts_with("expand-") {
            outputs.push((
                vrml_x3d::flatten(&resolved.scene, &Options::default()),
                ".expanded",
            ));
        }
        for (x3d, suffix) in &outputs {
            let xml = vrml_x3d::write(x3d, Encoding::Xml);
            well_formed(&xml, &name, &mut failures);
            common::golden(
                &common::sibling(path, &format!("{suffix}.x3d")),
                &xml,
                &mut failures,
            );
            let classic = vrml_x3d::write(x3d, Encoding::Classic);
            common::golden(
                &common::sibling(path, &format!("{suffix}.x3dv")),
                &classic,
                &mut failures,
            );
        }
    }
    assert!(fixtures.len() >= 15, "{} fixtures", fixtures.len());
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The flattened scene's XML holds exactly the nodes the resolved scene does: nothing is lost
/// or invented by the writer.
#[test]
fn flattened_xml_has_the_scene_nodes() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/x3d/expand-protos.wrl");
    let text = std::fs::read_to_string(&path).expect("fixture is readable");
    let document = vrml_parser::parse(&text).expect("fixture parses");
    let resolved = vrml_runtime::resolve(&document, &Default::default()).expect("resolves");
    let xml = vrml_x3d::write(
        &vrml_x3d::flatten(&resolved.scene, &Options::default()),
        Encoding::Xml,
    );
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..roxmltree::ParsingOptions::default()
    };
    let doc = roxmltree::Document::parse_with_options(&xml, options).expect("well-formed");
    let scene = doc
        .root_element()
        .children()
        .find(|n| n.has_tag_name("Scene"))
        .expect("a Scene");
    let written = scene
        .descendants()
        .filter(|n| n.is_element() && n != &scene)
        .filter(|n| n.tag_name().name() != "ROUTE" && !n.has_attribute("USE"))
        .count();
    // The nodes reached from the roots and the hidden nodes, each once, and the Switch that
    // holds the hidden ones.
    let s = &resolved.scene;
    let mut seen = std::collections::HashSet::new();
    let mut stack: Vec<_> = s.roots().iter().chain(s.hidden()).copied().collect();
    while let Some(id) = stack.pop() {
        if seen.insert(id) {
            stack.extend(s.children(id));
        }
    }
    assert!(!s.hidden().is_empty());
    assert_eq!(written, seen.len() + 1, "{xml}");
    let routes = scene.children().filter(|n| n.has_tag_name("ROUTE")).count();
    assert_eq!(routes, s.routes().len());
}
