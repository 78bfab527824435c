//! Parse + resolve + write never panic.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(document) = vrml_parser::parse(text) else { return };
    let options = vrml_runtime::Options { max_nodes: 100_000, max_points: 1 << 16, ..Default::default() };
    if let Ok(resolved) = vrml_runtime::resolve(&document, &options) {
        let _ = vrml_runtime::write(&resolved.scene, &Default::default());
    }
});
