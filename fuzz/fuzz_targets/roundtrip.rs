//! Print-parse-print is stable: the canonical form parses and formats to itself; the resolved
//! form parses, resolves and writes to itself.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(document) = vrml_parser::parse(text) else { return };
    let pretty = vrml_parser::canonical(&document);
    let again = vrml_parser::parse(&pretty).expect("canonical output parses");
    assert_eq!(vrml_parser::canonical(&again), pretty, "canonical form is not idempotent");
    let options = vrml_runtime::Options { max_nodes: 100_000, max_points: 1 << 16, ..Default::default() };
    if let Ok(resolved) = vrml_runtime::resolve(&document, &options) {
        let written = vrml_runtime::write(&resolved.scene, &Default::default());
        let doc = vrml_parser::parse(&written).expect("resolved output parses");
        let scene = vrml_runtime::resolve(&doc, &options).expect("resolved output resolves").scene;
        assert_eq!(vrml_runtime::write(&scene, &Default::default()), written, "resolved form is not stable");
    }
});
