//! Resolve VRML97 scenes: typing, validation, DEF/USE, PROTO and EXTERNPROTO expansion, ROUTE
//! rewiring, and the native TriangleGrid and FractMountain nodes; write the flattened scene.
//! (Work in progress: see the issue tracker.)

#![forbid(unsafe_code)]

mod error;
pub mod load;
pub mod native;
pub mod nodes;
mod resolve;
mod scene;
mod typing;
mod value;
mod write;

pub use error::{Diagnostic, ResolveError, Source};
pub use load::{FileLoader, LoadError, Loaded, Loader};
pub use resolve::resolve;
pub use scene::{
    Declaration, ExternProtoDecl, Field, Location, Name, Node, NodeId, NodeKind, Route, Scene,
    SourceId,
};
pub use value::{FieldValue, Image};
pub use write::{WriteOptions, write};

/// Switches and limits of [`resolve`]. Every limit has a default that real files never reach.
#[derive(Clone, Copy)]
pub struct Options<'a> {
    /// Turn every warning into an error (default false).
    pub strict: bool,
    /// Let the native TriangleGrid and FractMountain take over nodes of those names, also when
    /// the file declares them with PROTO or EXTERNPROTO (default true).
    pub natives: bool,
    /// Loads EXTERNPROTO files; `None` leaves every EXTERNPROTO unloaded, with a warning.
    pub loader: Option<&'a dyn Loader>,
    /// The resolved document's own location, as the loader understands it: the base of its
    /// relative EXTERNPROTO URLs (for [`FileLoader`], a file path).
    pub location: &'a str,
    /// Most nodes a resolved scene may have, expansion included (default 10 million).
    pub max_nodes: usize,
    /// Deepest nesting of PROTO instances inside PROTO bodies (default 64).
    pub max_proto_depth: usize,
    /// Longest chain of EXTERNPROTO files loading each other (default 16).
    pub max_externproto_depth: usize,
    /// Most points one native node may generate (default [`native::DEFAULT_MAX_POINTS`]).
    pub max_points: usize,
}

impl Default for Options<'_> {
    fn default() -> Self {
        Options {
            strict: false,
            natives: true,
            loader: None,
            location: "",
            max_nodes: 10_000_000,
            max_proto_depth: 64,
            max_externproto_depth: 16,
            max_points: native::DEFAULT_MAX_POINTS,
        }
    }
}

/// A resolved scene, the warnings found on the way, and the files the loader read (which the
/// warnings may point into).
#[derive(Clone, Debug)]
pub struct Resolved {
    /// The scene.
    pub scene: Scene,
    /// Warnings, in file order.
    pub warnings: Vec<Diagnostic>,
    /// Files the EXTERNPROTO loader read.
    pub sources: Vec<Source>,
}
