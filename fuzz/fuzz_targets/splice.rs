//! Splice never panics; without natives it gives the input back.
#![no_main]
use libfuzzer_sys::fuzz_target;
use vrml_runtime::NativeKind;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(document) = vrml_parser::parse(text) else { return };
    let options = vrml_runtime::Options { max_nodes: 100_000, max_points: 1 << 16, ..Default::default() };
    if let Ok(spliced) = vrml_runtime::splice(&document, &options, &[NativeKind::FractMountain, NativeKind::TriangleGrid]) {
        if spliced.replaced == 0 && !text.contains("PROTO") {
            assert_eq!(spliced.text, text);
        }
    }
});
