//! The VRML97 scene graph: resolve a parsed file into a [`Scene`] (typing, validation, DEF/USE,
//! PROTO and EXTERNPROTO expansion, ROUTE rewiring, the native TriangleGrid and FractMountain
//! nodes), walk it, query it, edit it with checks, and write it back out.
//!
//! ```
//! use vrml_runtime::FieldValue;
//! let text = "#VRML V2.0 utf8
//! PROTO Ball [ field SFFloat r 1 ] { Shape { geometry Sphere { radius IS r } } }
//! DEF T Transform { children Ball { r 2 } }";
//! let document = vrml_parser::parse(text).unwrap();
//! let mut scene = vrml_runtime::resolve(&document, &vrml_runtime::Options::default()).unwrap().scene;
//! // Walk: every node of the transformation hierarchy with its world transform.
//! let shapes = scene.walk().filter(|v| scene.node(v.node).type_name() == "Shape").count();
//! assert_eq!(shapes, 1);
//! // Find by DEF, read typed values, edit with checks.
//! let t = scene.find_def("T").unwrap();
//! scene.set_field(t, "translation", FieldValue::SFVec3f([0.0, 1.0, 0.0])).unwrap();
//! assert!(scene.set_field(t, "translation", FieldValue::SFFloat(1.0)).is_err());
//! let flat = vrml_runtime::write(&scene, &vrml_runtime::WriteOptions::default());
//! assert!(flat.contains("translation 0 1 0"));
//! assert!(flat.contains("radius 2") && !flat.contains("PROTO"));
//! ```
//!
//! # What a resolved [`Scene`] guarantees
//! * No PROTO, IS or ROUTE-to-instance is left: every PROTO instance is a fresh copy of its
//!   body (4.8.3), made from the PROTO's template (the body resolved once, where the PROTO is
//!   defined); its first node stands in its place, the other body nodes (Scripts, TimeSensors,
//!   interpolators) are [`Scene::hidden`], alive but not rendered.
//! * No EXTERNPROTO is left except those that could not be loaded: they are in
//!   [`Scene::extern_protos`] and their instances are [`NodeKind::ExternProto`] nodes, each
//!   with a warning naming the URLs tried.
//! * Every field of a standard node is typed ([`FieldValue`], packed vectors for arrays) and has a
//!   value ([`Node::field`]): the file's, or the spec's default, shared (a node stores only the
//!   fields given a value, [`Node::fields`]).
//! * USE is sharing: a node used twice is one [`NodeId`] under two parents. DEF names are
//!   bound per scope, the closest preceding DEF winning (4.6.2); [`Scene::find_def`] gives the
//!   file's top-level bindings.
//! * Every route is bound to `(node, event)` with matching types and directions, rewired
//!   through IS to the nodes inside instances, and given once (4.10.2).
//! * TriangleGrid and FractMountain nodes are generated: they are IndexedFaceSet or ElevationGrid
//!   nodes in the scene (their natives take over PROTO/EXTERNPROTO declarations of those names,
//!   keeping the file's defaults, unless [`Options::natives`] is off).
//! * Nothing the resolver does not understand is dropped silently: unknown node types are kept
//!   ([`NodeKind::Unknown`]) and so are browser-extension fields ([`Node::extensions`]),
//!   each with a warning: their values as written, except that nodes in them are resolved
//!   ([`Kept`]), so DEF and USE across them work and print back.
//! * The transformation hierarchy is acyclic (4.4.2), and [`Scene::children`] is the one notion
//!   of edge that the printer, the cycle check and [`Scene::walk`] follow.
//!
//! # Editing
//! A [`NodeId`] is only ever handed out by a scene, and a scene changes only through checked
//! edits ([`Scene::set_field`], [`Scene::add_node`], [`Scene::add_root`], [`Scene::add_route`],
//! ...): the field must exist, the value have its type, numbers be finite, nodes fit the field
//! (Table 4.3) and make no cycle. So whatever an embedder does, [`write()`] prints text that
//! reads back as the same scene.
//!
//! # Diagnostics
//! One pass reports every error, not just the first ([`ResolveError`]); warnings come back with
//! the scene ([`Resolved::warnings`]). What is an error and what a warning follows the spec and
//! OpenVRML's test suite, lenient where real files deviate harmlessly: wrong node contexts
//! (Table 4.3), root nodes that are not children nodes, IS pairings Table 4.4 forbids (the value
//! is taken, no events flow), redundant interface declarations, a field given twice, are
//! warnings; [`Options::strict`] makes them errors. A PROTO's own errors are reported once, where
//! it is defined, even when nothing instantiates it. A single failure (an edit refused, a
//! native's fields, a file the loader cannot give) is the crate's [`Error`].
//!
//! # Limits
//! Every limit is in [`Options`]: nodes made (templates included), PROTO nesting, EXTERNPROTO
//! chains, Inline nesting, native points, and the parser's limits for loaded files
//! ([`Options::parse`]). Files come through the [`Loader`]; [`FileLoader`] reads only below its
//! root and never the network.
//!
//! # Limitations
//! Inline worlds are read by [`inline()`], a pass of its own after [`resolve()`]. Script code
//! is kept, not run. X3D features in VRML97 files (X3D field types, exposedField in a Script,
//! IMPORT/EXPORT) are errors or dropped with a warning, as VRML97 says; with
//! [`Options::allow_x3d`] they are warnings and carried through (see there).

#![forbid(unsafe_code)]

mod defaults;
mod error;
mod inline;
pub mod load;
pub mod native;
pub mod nodes;
mod resolve;
mod scene;
mod splice;
mod suggest;
mod typing;
mod value;
mod workers;
mod write;

pub use error::{Diagnostic, EditError, Error, ResolveError, Source, source_files};
pub use inline::inline;
pub use load::{FileLoader, LoadError, Loaded, Loader};
pub use native::wiring::NativeKind;
pub use resolve::resolve;
pub use scene::{
    Declaration, Edge, ExternProtoDecl, Field, Kept, Location, Name, Node, NodeId, NodeKind, Route,
    RouteEnd, Scene, SourceId, Visit, Walk, X3dStatement, local_matrix,
};
pub use splice::{Spliced, splice};
pub use suggest::did_you_mean;
pub use value::{FieldValue, Image, X3dValue};
pub use write::{WriteOptions, write, write_to};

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
    /// Most nodes a resolved scene may have, expansion included (default 1 million, about
    /// 450 MB of nodes: real scenes stay far below, their bulk is in arrays; an expansion bomb
    /// stops there, and before it is built when a PROTO's least size shows it cannot fit).
    pub max_nodes: usize,
    /// Deepest nesting of PROTO instances inside PROTO bodies (default 64).
    pub max_proto_depth: usize,
    /// Longest chain of EXTERNPROTO files loading each other (default 16).
    pub max_externproto_depth: usize,
    /// Deepest nesting of Inline worlds that [`inline()`] reads (default 16).
    pub max_inline_depth: usize,
    /// Most points one native node may generate (default [`native::DEFAULT_MAX_POINTS`]).
    pub max_points: usize,
    /// The limits for reading EXTERNPROTO files (the caller's own, for the file it parsed, are
    /// best passed here too, so that a library cannot be bigger than the file that loads it),
    /// and what to do with their bytes that are not UTF-8 (`non_utf8`: by default kept, with a
    /// warning in the file at the first such byte).
    pub parse: vrml_parser::Options,
    /// How many threads the library may use (default 0: what the machine has; 1: the library
    /// spawns no thread at all, for embedders that own their threads). Only big arrays use a
    /// second one: typing converts a number run of over 1 MiB in two halves, and
    /// [`write`](write()) formats big arrays in chunks on two threads ([`WriteOptions::threads`],
    /// the same setting). More than 2 is taken as 2. A worker that panics (a bug of this
    /// crate) makes the field an error that says so, and [`write_to`] an I/O error; never a
    /// short or empty value or a file with a chunk missing.
    pub threads: usize,
    /// Read X3D content in a VRML97 file with a warning instead of an error (default false:
    /// VRML97 and OpenVRML's bad suite reject it, and each error names the switch):
    /// * the 22 X3D field types ([`FieldType::X3D`](vrml_parser::FieldType::X3D): SFDouble,
    ///   SFColorRGBA, SFVec3d, SFMatrix4f, MFBool, ...) in PROTO, EXTERNPROTO and Script
    ///   declarations: typed members like any other ([`X3dValue`], `f64` numbers), routed, IS'd
    ///   and printed back as read;
    /// * X3D's access keywords (`initializeOnly`, `inputOutput`, `inputOnly`, `outputOnly`) and
    ///   exposedField in a Script (6.40 forbids it);
    /// * fields an EXTERNPROTO does not declare (4.9), kept on its instances as written;
    /// * NULL in an MFNode list, left out (a list of nodes holds nodes only);
    /// * IMPORT and EXPORT (19775-1 4.9.3), and ROUTEs that name IMPORTed nodes, kept in the
    ///   scene ([`Scene::x3d_statements`]) and printed after the routes;
    /// * a ROUTE from `LOD.level_changed` to an SFInt32 eventIn: X3D's SFInt32 event, kept.
    pub allow_x3d: bool,
}

impl Default for Options<'_> {
    fn default() -> Self {
        Options {
            strict: false,
            natives: true,
            loader: None,
            location: "",
            max_nodes: 1_000_000,
            max_proto_depth: 64,
            max_externproto_depth: 16,
            max_inline_depth: 16,
            max_points: native::DEFAULT_MAX_POINTS,
            parse: vrml_parser::Options::default(),
            threads: 0,
            allow_x3d: false,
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
