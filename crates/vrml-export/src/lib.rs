//! VRML97 scenes written to the formats other pipelines read: glTF 2.0 (`.glb` and `.gltf`, the
//! Transform hierarchy, materials, textures, cameras and lights kept), Wavefront OBJ with its
//! MTL, binary STL and binary little-endian PLY with vertex colours.
//!
//! Every writer takes a resolved [`Scene`](vrml_runtime::Scene) and its [`Tessellation`](vrml_geometry::Tessellation) (made once by
//! `vrml_geometry::tessellate`, shared by all formats) and streams to a [`Write`](std::io::Write); what it could
//! not carry over is a warning in the returned [`Report`], never a silent drop.
//!
//! ```
//! let text = "#VRML V2.0 utf8
//! Transform { scale 2 2 2 children DEF B Shape { geometry Box {} } }";
//! let document = vrml_parser::parse(text).unwrap();
//! let scene = vrml_runtime::resolve(&document, &Default::default()).unwrap().scene;
//! let tessellation = vrml_geometry::tessellate(&scene, &Default::default()).unwrap();
//! let mut stl = Vec::new();
//! let report = vrml_export::write_stl(&scene, &tessellation, &mut stl).unwrap();
//! assert!(report.warnings.is_empty());
//! assert_eq!(stl.len(), 80 + 4 + 12 * 50); // header, count, 12 facets
//! assert_eq!(u32::from_le_bytes(stl[80..84].try_into().unwrap()), 12);
//! ```
//!
//! # Guarantees (OBJ, STL, PLY)
//! * World space: every place of a Shape (a USE'd Shape once per place) with its world matrix
//!   applied; triangles counterclockwise seen from the front, also under a mirroring transform
//!   ([`vrml_geometry::Instance::reverses_winding`]).
//! * Streaming: output goes out in 64 KiB chunks as it is made (give the writers a file, or
//!   a `BufWriter`); only the small per-place buffers and, for PLY, a weld table per mesh are
//!   held.
//! * Bad data never panics: a vertex that is not finite in world space is left out with what
//!   touches it, a triangle of zero area keeps a zero normal (STL), lines and points where the
//!   format has none are left out; each with a warning naming the node and its place.
//!
//! # Limitations
//! * OBJ and MTL cannot hold a PixelTexture (MTL refers to image files) or a MovieTexture:
//!   warned about, left out. PLY does not bake textures into its vertex colours (warned about).
//! * Indices are 32-bit: more than 2^31 vertices in a PLY, or 2^32 triangles in an STL, is
//!   [`Error::TooBig`].

#![forbid(unsafe_code)]

pub mod gltf;
mod obj;
mod place;
mod ply;
mod stl;

pub use obj::{Mtl, write_obj};
pub use ply::write_ply;
pub use stl::write_stl;

use vrml_runtime::{Diagnostic, Loader};

/// What the writers need besides the scene: where textures come from, and the limits.
#[derive(Clone, Copy)]
pub struct Options<'a> {
    /// Reads ImageTexture files (the sandboxed `vrml_runtime::FileLoader` in `wrl`); `None`
    /// leaves every ImageTexture out, with a warning.
    pub loader: Option<&'a dyn Loader>,
    /// The scene file's location: the base of relative texture URLs (4.5.2).
    pub location: &'a str,
    /// Largest decoded texture, in pixels (default 64 Mi): a bigger one is left out with a
    /// warning.
    pub max_texture_pixels: u64,
}

impl Default for Options<'_> {
    fn default() -> Self {
        Options {
            loader: None,
            location: "",
            max_texture_pixels: 64 << 20,
        }
    }
}

/// What a writer could not carry over: warnings naming the node, the field and the place.
#[derive(Clone, Debug, Default)]
pub struct Report {
    /// The warnings, in the order found.
    pub warnings: Vec<Diagnostic>,
}

/// Why a file could not be written.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The output could not be written.
    #[error("{0}")]
    Io(#[from] std::io::Error),
    /// The format cannot hold the scene (a glTF buffer over 4 GiB, an STL over 2^32
    /// triangles...).
    #[error("{0}")]
    TooBig(String),
}
