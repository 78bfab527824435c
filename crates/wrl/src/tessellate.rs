//! Shared by `stats` and `convert`: the tessellation flags, the one call to
//! `vrml_geometry::tessellate` with its limit errors as diagnostics, and letting go of a big
//! input's text while the meshes are built.

use crate::io::Input;
use std::borrow::Cow;
use vrml_geometry::{Error, Tessellation};
use vrml_parser::{Code, Severity};
use vrml_runtime::{Diagnostic, Scene};

/// How to tessellate.
#[derive(clap::Args, Clone, Debug)]
pub struct GeometryArgs {
    /// Facets around the axis of Cone, Cylinder and Sphere.
    #[arg(long, value_name = "N", default_value_t = vrml_geometry::Options::default().segments)]
    pub segments: u32,
    /// Latitude bands of a Sphere.
    #[arg(long, value_name = "N", default_value_t = vrml_geometry::Options::default().stacks)]
    pub stacks: u32,
    /// Choose LOD levels by their distance from the Viewpoint bound at load time (the first
    /// in file order, or the default viewer at 0 0 10), as a browser would show the scene
    /// first; without it, every LOD draws level 0, its most detailed.
    #[arg(long)]
    pub lod_from_viewpoint: bool,
}

/// Why the scene was not tessellated: a limit, at a node's place or for the whole scene.
pub enum Failure {
    /// At a geometry node (or the Shape that draws it).
    At(Diagnostic),
    /// For the whole scene (too many places).
    Scene(String),
}

/// Tessellate `scene` as `args` say.
pub fn tessellate(scene: &Scene, args: &GeometryArgs) -> Result<Tessellation, Failure> {
    let mut options = vrml_geometry::Options {
        segments: args.segments,
        stacks: args.stacks,
        ..vrml_geometry::Options::default()
    };
    if args.lod_from_viewpoint {
        let viewer = vrml_geometry::bound_viewpoint(scene, options.max_places);
        // 6.53: the default viewer stands at (0, 0, 10).
        options.viewer = Some(viewer.unwrap_or([0.0, 0.0, 10.0]));
    }
    vrml_geometry::tessellate(scene, &options).map_err(|e| match &e {
        Error::TooManyPrimitives {
            location: Some(location),
            ..
        } => Failure::At(Diagnostic {
            severity: Severity::Error,
            code: Code::Limit,
            message: e.to_string(),
            location: *location,
            labels: Vec::new(),
        }),
        _ => Failure::Scene(e.to_string()),
    })
}

/// An input whose text may have been let go of (see [`release`]).
pub struct Released {
    /// Whether the text was dropped and must be read again to show source lines.
    dropped: bool,
    /// Its length, to tell whether the file read again is the same.
    length: usize,
}

/// Drop the text of a plain input file (not standard input, not gzip, UTF-8 as it is) once it
/// has been resolved: after that it only serves to show the source lines of diagnostics, and
/// for a big mesh it is among the largest things in memory. [`Released::text`] reads it
/// again when there is something to show.
pub fn release(input: &mut Input) -> Released {
    let dropped = input.name != "<stdin>" && !input.gzip && input.not_utf8.is_none();
    let length = input.text.len();
    if dropped {
        input.text = String::new();
    }
    Released { dropped, length }
}

impl Released {
    /// The input's text, read again if it was dropped (empty, which only loses the source
    /// lines, when it cannot be read or has changed in between).
    pub fn text<'a>(&self, input: &'a Input, parse: &vrml_parser::Options) -> Cow<'a, str> {
        if !self.dropped {
            return Cow::Borrowed(&input.text);
        }
        let again = std::fs::read(&input.name)
            .ok()
            .and_then(|bytes| vrml_parser::decode_owned(bytes, parse).ok())
            .map(|d| d.text.into_owned())
            .filter(|t| t.len() == self.length);
        Cow::Owned(again.unwrap_or_default())
    }
}
