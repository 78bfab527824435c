//! glTF 2.0: `.glb` (binary container) and `.gltf` (JSON with the buffer embedded as a `data:`
//! URI, so the output is one file).

use crate::{Error, Options, Report};
use std::io::Write;
use vrml_geometry::Tessellation;
use vrml_runtime::Scene;

/// The two containers of glTF 2.0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Container {
    /// `.glb`: a JSON chunk and a binary chunk.
    Binary,
    /// `.gltf`: JSON only, buffers and images as base64 `data:` URIs.
    Json,
}

/// Write `scene` (tessellated as `tessellation`) as glTF 2.0 to `out`.
pub fn write(
    scene: &Scene,
    tessellation: &Tessellation,
    options: &Options,
    container: Container,
    out: &mut dyn Write,
) -> Result<Report, Error> {
    let _ = (scene, tessellation, options, container, out);
    unimplemented!("glTF writer: owned by the glTF helper")
}
