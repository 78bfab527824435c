//! Warnings about bad geometry input, each naming the node (type and DEF name), the field and
//! the place in the file: `IndexedFaceSet "Hull": coordIndex: ...`.

use std::fmt::Display;
use vrml_parser::{Code, Severity};
use vrml_runtime::{Diagnostic, Location, NodeId, Scene};

/// Collects the warnings of one tessellation.
#[derive(Default)]
pub(crate) struct Report {
    pub warnings: Vec<Diagnostic>,
    /// Where to point when the node itself was made by expansion and has no place in a file
    /// (a native's IndexedFaceSet): the Shape that draws it, or an ancestor.
    pub fallback: Option<Location>,
}

impl Report {
    /// Warn about field `field` of node `id`.
    pub fn warn(&mut self, scene: &Scene, id: NodeId, field: &str, message: impl Display) {
        let node = scene.node(id);
        let name = node.label();
        let message = if field.is_empty() {
            format!("{name}: {message}")
        } else {
            format!("{name}: {field}: {message}")
        };
        let location = node.location().or(self.fallback).unwrap_or_default();
        self.warnings.push(Diagnostic {
            severity: Severity::Warning,
            code: Code::Geometry,
            message,
            location,
            labels: Vec::new(),
        });
    }
}
