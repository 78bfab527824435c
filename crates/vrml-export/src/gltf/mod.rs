//! glTF 2.0: `.glb` (binary container) and `.gltf` (JSON with the buffer embedded as a `data:`
//! URI, so the output is one file), written with `gltf-json`.
//!
//! What is carried, and how (each file's documentation has the details and the why):
//! * [`nodes`]: the Transform hierarchy as glTF nodes named by DEF name; a USE'd subtree gives
//!   new glTF nodes at each place (a glTF node has one parent) sharing the meshes; Viewpoints
//!   as perspective cameras (`yfov` = `fieldOfView`, see there); DirectionalLight, PointLight
//!   and SpotLight through `KHR_lights_punctual`.
//! * `mesh`: one glTF mesh per geometry node and appearance it is drawn with (a geometry
//!   drawn with two appearances gives two glTF meshes that share their accessors); triangles,
//!   LINES (IndexedLineSet) and POINTS (PointSet) primitives; per-vertex colours as COLOR_0;
//!   texture coordinates as TEXCOORD_0 with `v = 1 - t`; indices u16 when the mesh has at most
//!   65535 vertices, else u32; POSITION with min and max.
//! * [`material`]: Phong Material to metallic-roughness (the table is there), no Material as
//!   `KHR_materials_unlit`, `solid FALSE` as `doubleSided`.
//! * [`texture`]: ImageTexture files through the loader (PNG and JPEG embedded as they are,
//!   GIF as PNG), PixelTexture as PNG, `repeatS`/`repeatT` as wrap modes, TextureTransform as
//!   `KHR_texture_transform` (or baked into the coordinates where the extension's order of
//!   operations cannot say it).
//!
//! The buffer's layout is computed first (`buffer`), then the JSON is written, then the
//! binary data is streamed from the meshes' own arrays: no second copy of the vertex data.
//!
//! # Bad input
//! Never a panic: an index past the vertices leaves that geometry out, non-finite coordinates
//! are written as 0, normals that are not unit length are normalised, colours clamped, a
//! texture that cannot be read leaves the shape untextured; each with a warning naming the
//! node, the field and the place. Empty primitives are left out (glTF forbids them).
//!
//! # Limits
//! The buffer holds at most 4 GiB − 1 (a `.glb` header holds its length in 32 bits; the same
//! limit is applied to `.gltf`); a larger scene is [`Error::TooBig`]. The walk of the
//! hierarchy visits at most [`nodes::MAX_VISITS`] nodes.

mod buffer;
mod container;
mod document;
pub mod material;
mod mesh;
pub mod nodes;
pub mod texture;

use crate::{Error, Options, Report};
use std::io::Write;
use vrml_geometry::Tessellation;
use vrml_runtime::Scene;

/// The largest buffer, in bytes (with room for the headers and the JSON in a `.glb`).
const MAX_BUFFER: u64 = u32::MAX as u64 - (1 << 24);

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
    let mut builder = document::Builder::new(scene, tessellation, options);
    let roots = builder.hierarchy()?;
    if builder.layout.len > MAX_BUFFER {
        return Err(Error::TooBig(format!(
            "the glTF buffer would pass {MAX_BUFFER} bytes, the most a .glb can hold"
        )));
    }
    if !roots.is_empty() {
        let scene = builder.root.push(gltf_json::Scene {
            extensions: None,
            extras: Default::default(),
            name: None,
            nodes: roots,
        });
        builder.root.scene = Some(scene);
    }
    let document::Builder {
        mut root,
        layout,
        warnings,
        ..
    } = builder;
    match container {
        Container::Binary => container::glb(&mut root, &layout, out)?,
        Container::Json => container::gltf(&mut root, &layout, out)?,
    }
    Ok(Report { warnings })
}
