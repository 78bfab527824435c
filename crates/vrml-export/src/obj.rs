//! Wavefront OBJ with its MTL library.

use crate::{Error, Options, Report};
use std::io::Write;
use vrml_geometry::Tessellation;
use vrml_runtime::Scene;

/// Write the scene as OBJ to `obj` (world-space vertices, one group per Shape place) and its
/// materials to `mtl`, which `obj` names as `mtllib {mtl_name}`.
pub fn write_obj(
    scene: &Scene,
    tessellation: &Tessellation,
    options: &Options,
    obj: &mut dyn Write,
    (mtl_name, mtl): (&str, &mut dyn Write),
) -> Result<Report, Error> {
    let _ = (scene, tessellation, options, obj, mtl_name, mtl);
    unimplemented!("OBJ writer: owned by the mesh-formats helper")
}
