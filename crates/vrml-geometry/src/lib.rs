//! VRML97 geometry: every Shape of a resolved scene as triangles (or lines, points), exactly as
//! ISO/IEC 14772-1 clause 6 defines each geometry node, for converters and renderers.
//!
//! ```
//! let text = "#VRML V2.0 utf8
//! Transform { scale 2 2 2 children DEF B Shape { geometry Box {} } }
//! Transform { translation 5 0 0 children USE B }";
//! let document = vrml_parser::parse(text).unwrap();
//! let scene = vrml_runtime::resolve(&document, &Default::default()).unwrap().scene;
//! let geometry = vrml_geometry::tessellate(&scene, &vrml_geometry::Options::default()).unwrap();
//! assert_eq!(geometry.meshes.len(), 1); // one Box, drawn in two places
//! assert_eq!(geometry.instances.len(), 2);
//! assert_eq!(geometry.meshes[0].triangles().len(), 12);
//! let summary = geometry.summary(); // in world space
//! assert_eq!(summary.triangles, 24);
//! assert!((summary.area - (96.0 + 24.0)).abs() < 1e-3);
//! assert_eq!(summary.bounds, Some([[-2.0, -2.0, -2.0], [6.0, 2.0, 2.0]]));
//! ```
//!
//! The result is plain data ([`Tessellation`]): [`Mesh`]es in the geometry nodes' own
//! coordinates (packed `Vec<[f32; 3]>` arrays and `[u32; 3]` triangles, one mesh per geometry
//! node, shared by all the places that use it), [`Instance`]s (one per place of a Shape: mesh,
//! world matrix, path from the root, appearance), [`Appearance`]s (Material values, texture,
//! TextureTransform), what was [`Skipped`] and why, and warnings. [`Tessellation::world_triangles`]
//! gives every triangle in world space, [`Tessellation::summary`] counts, area and bounds.
//!
//! # Guarantees
//! * Every Shape reachable from the roots is met once per place (USE), through Transform,
//!   Group, Anchor, Collision (children, never the proxy), Billboard (as a Group), the chosen
//!   Switch choice and one LOD level ([`Options::viewer`]); nothing of a PROTO body after its
//!   first node.
//! * IndexedFaceSet polygons of any size; `convex FALSE` faces triangulated by ear clipping on
//!   the face's own plane; `ccw`, `solid`, `creaseAngle` (smoothing by vertex identity,
//!   4.6.3.5); colours, normals and texture coordinates with and without index arrays, per
//!   vertex or per face; the spec's default texture coordinates for every node.
//! * Triangles are counterclockwise seen from the front, normals unit length toward the front.
//! * Bad input (degenerate or out-of-range faces, short colour/normal/texCoord lists, bad
//!   spacings, undefined Extrusion lists...) gives a warning naming the node, the field and the
//!   place, and the rest is converted; never a panic. Every limit is an [`Options`] field, and
//!   exceeding one is an [`Error`], checked before the memory is taken.
//! * Deterministic: the same scene and options give the same meshes, bit for bit.
//!
//! # Limitations
//! * Text is drawn with the bundled DejaVu outlines ([`text`]): no kerning, no shaping.
//! * Inline nodes are drawn only once `vrml_runtime::inline` has grafted their worlds into
//!   the scene (`wrl` does); an Inline left in the scene is listed in
//!   [`Tessellation::skipped`].
//! * Billboard does not turn toward a viewer; LOD picks level 0 unless [`Options::viewer`]
//!   is set.
//! * [`tessellate`] reads no texture image: ImageTexture and MovieTexture give their URLs.
//!   [`image`] decodes the files a caller reads (PNG, JPEG, GIF) and PixelTexture's SFImage,
//!   with the component counts of 4.6.11.2, for every consumer alike.
//! * Threads: a large IndexedFaceSet's face normals are split across the cores (at most 8),
//!   and so are the triangles of the usual big mesh (triangles, smoothed, no colours or
//!   texture coordinates: each point is then one vertex, in point order); the output is the
//!   same bit for bit on any number of threads. The smoothing passes and the pass that turns
//!   other meshes' corners into vertices and triangles (welding in first-use order) are one
//!   thread: a 2 M-triangle smooth IndexedFaceSet still costs about as much as its own
//!   parsing and resolving (README, Geometry).

#![forbid(unsafe_code)]

mod appearance;
mod elevation_grid;
mod extrusion;
mod faces;
mod fields;
mod geometry;
pub mod image;
mod indexed_face_set;
mod lines;
mod mesh;
mod primitives;
mod report;
pub mod text;
mod text_site;
mod viewer;
mod world;

pub use appearance::{
    Appearance, AppearanceId, Material, Texture, TextureSource, TextureTransform,
};
pub use mesh::{Mesh, MeshId, Primitives};
pub use viewer::bound_viewpoint;
pub use world::{Instance, Skipped, Summary, Tessellation, WorldTriangle};

use vrml_runtime::{Location, Scene};

/// Tessellate every Shape that `scene` draws: one [`Mesh`] per geometry node, one [`Instance`]
/// per place of a Shape.
pub fn tessellate(scene: &Scene, options: &Options) -> Result<Tessellation, Error> {
    world::tessellate(scene, options)
}

/// How finely to tessellate, which LOD level to take, and the limits. Every limit has a
/// default that real scenes stay far below.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// Facets around the axis of a Cone, Cylinder or Sphere (default 48; at least 3). With 48
    /// the side of a Cylinder has 0.07 % less area than the exact surface, its caps 0.29 %.
    pub segments: u32,
    /// Latitude bands of a Sphere (default 24; at least 2). With 48 segments, 0.36 % less area
    /// than the sphere.
    pub stacks: u32,
    /// The viewer's position in world coordinates, for choosing LOD levels by distance (6.26);
    /// `None` (the default) takes level 0, the most detailed, as a converter without a viewer
    /// may (Table 7.1).
    pub viewer: Option<[f32; 3]>,
    /// Texture coordinates for every mesh (default false: only for meshes that some Shape draws
    /// with a texture).
    pub all_tex_coords: bool,
    /// Most places the walk of the transformation hierarchy may visit, every node counted once
    /// per path from a root (default 1,000,000). A USE inside a USE multiplies places: 20
    /// nested groups each USE'd twice have a million.
    pub max_places: usize,
    /// Most primitives (triangles, line segments and points) over all places (default
    /// 100,000,000): a mesh counts once for each place that draws it. Checked before each
    /// mesh is built.
    pub max_primitives: usize,
    /// Most face-pair comparisons one mesh's creaseAngle smoothing may make (default
    /// 100,000,000); corners beyond it keep their face normal, with a warning. Smooth surfaces
    /// need none: only vertices whose faces differ by more than half the angle compare pairs.
    pub max_smoothing_work: usize,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            segments: 48,
            stacks: 24,
            viewer: None,
            all_tex_coords: false,
            max_places: 1_000_000,
            max_primitives: 100_000_000,
            max_smoothing_work: 100_000_000,
        }
    }
}

/// Why a scene could not be tessellated: a limit of [`Options`] was reached.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Error {
    /// The walk met more places than [`Options::max_places`].
    #[error(
        "the scene has more than {limit} places in its transformation hierarchy (Options::max_places); USE inside USE multiplies them"
    )]
    TooManyPlaces {
        /// The limit.
        limit: usize,
    },
    /// A mesh, times the places that draw it, would pass [`Options::max_primitives`].
    #[error(
        "{node}: {count} triangles, segments or points in each of its places would pass the limit of {limit} for the whole scene (Options::max_primitives)"
    )]
    TooManyPrimitives {
        /// The geometry node (type and DEF name).
        node: String,
        /// Where it is (or the Shape that draws it).
        location: Option<Location>,
        /// How many primitives it would make.
        count: usize,
        /// The limit.
        limit: usize,
    },
}
