//! VRML97 scenes written to the formats other pipelines read: glTF 2.0 (`.glb` and `.gltf`, the
//! Transform hierarchy, materials, textures, cameras and lights kept), Wavefront OBJ with its
//! MTL, binary STL and binary little-endian PLY with vertex colours.
//!
//! Every writer takes a resolved [`Scene`] and its [`Tessellation`] (made once by
//! `vrml_geometry::tessellate`, shared by all formats) and streams to a [`Write`]; what it could
//! not carry over is a warning in the returned [`Report`], never a silent drop.
//!
//! OWNERSHIP (remove this paragraph when both halves are in): `gltf/` is written by one helper,
//! `obj.rs`, `stl.rs`, `ply.rs` and `wrl convert`'s wiring by another. The shared items below are
//! the contract between them; change them only together.

#![forbid(unsafe_code)]

pub mod gltf;
mod obj;
mod ply;
mod stl;

pub use obj::write_obj;
pub use ply::write_ply;
pub use stl::write_stl;

use std::io::Write;
use vrml_geometry::Tessellation;
use vrml_runtime::{Diagnostic, Loader, Scene};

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

/// Keep the unused-import lint quiet until the writers use these.
#[allow(dead_code)]
fn _contract(_: &Scene, _: &Tessellation, _: &mut dyn Write) {}
