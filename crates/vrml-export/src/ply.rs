//! Binary little-endian PLY with vertex colours, for full-colour 3D printing.

use crate::{Error, Report};
use std::io::Write;
use vrml_geometry::Tessellation;
use vrml_runtime::Scene;

/// Write every triangle of every Shape place, in world space, with a colour per vertex (the
/// Color node's, else the Material's diffuse colour, else white), as binary little-endian PLY.
pub fn write_ply(
    scene: &Scene,
    tessellation: &Tessellation,
    out: &mut dyn Write,
) -> Result<Report, Error> {
    let _ = (scene, tessellation, out);
    unimplemented!("PLY writer: owned by the mesh-formats helper")
}
