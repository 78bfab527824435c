//! Binary STL: world-space triangles, for 3D printing.

use crate::{Error, Report};
use std::io::Write;
use vrml_geometry::Tessellation;
use vrml_runtime::Scene;

/// Write every triangle of every Shape place, in world space, as binary STL.
pub fn write_stl(
    scene: &Scene,
    tessellation: &Tessellation,
    out: &mut dyn Write,
) -> Result<Report, Error> {
    let _ = (scene, tessellation, out);
    unimplemented!("STL writer: owned by the mesh-formats helper")
}
