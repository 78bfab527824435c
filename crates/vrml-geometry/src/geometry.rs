//! One geometry node to one mesh: the match on the node type (clause 6), with what every
//! builder is given (the scene, the node, the options, the budget, the report).

use crate::faces::Limits;
use crate::mesh::Mesh;
use crate::report::Report;
use crate::{Error, Options};
use vrml_runtime::{NodeId, NodeKind, Scene};

/// What one geometry builder works with.
pub(crate) struct Job<'a> {
    pub scene: &'a Scene,
    /// The geometry node.
    pub id: NodeId,
    pub options: &'a Options,
    /// Whether texture coordinates are wanted (a Shape using the node has a texture).
    pub tex_coords: bool,
    /// Most primitives this mesh may have (what is left of `max_primitives`, divided by the
    /// places that use the mesh).
    pub budget: usize,
    pub report: &'a mut Report,
}

/// A geometry node's outcome.
pub(crate) enum Built {
    Mesh(Mesh),
    /// Not tessellated, and why (a type without a tessellator yet, a node that is not geometry).
    Skipped(String),
}

impl Job<'_> {
    pub fn limits(&self) -> Limits {
        Limits {
            triangles: self.budget,
            smoothing_work: self.options.max_smoothing_work,
        }
    }

    /// The error for a mesh of `count` primitives that does not fit.
    pub fn too_many(&self, count: usize) -> Error {
        let node = self.scene.node(self.id);
        Error::TooManyPrimitives {
            node: node.label(),
            location: node.location().or(self.report.fallback),
            count,
            limit: self.options.max_primitives,
        }
    }

    /// Check a count known before building.
    pub fn fits(&self, count: usize) -> Result<(), Error> {
        if count > self.budget {
            Err(self.too_many(count))
        } else {
            Ok(())
        }
    }
}

/// Whether a node type is one of VRML97's geometry nodes (Table 4.3's geometry class).
pub(crate) fn is_geometry(type_name: &str) -> bool {
    matches!(
        type_name,
        "Box"
            | "Cone"
            | "Cylinder"
            | "ElevationGrid"
            | "Extrusion"
            | "IndexedFaceSet"
            | "IndexedLineSet"
            | "PointSet"
            | "Sphere"
            | "Text"
    )
}

/// Tessellate the geometry node of `job`.
pub(crate) fn tessellate(job: &mut Job) -> Result<Built, Error> {
    let node = job.scene.node(job.id);
    if !matches!(node.kind(), NodeKind::Builtin(_)) {
        return Ok(Built::Skipped(match node.kind() {
            NodeKind::ExternProto(_) => {
                "an EXTERNPROTO instance that could not be loaded: its geometry is unknown".into()
            }
            _ => format!("{} is not a geometry node VRML97 defines", node.type_name()),
        }));
    }
    match node.type_name() {
        "IndexedFaceSet" => crate::indexed_face_set::tessellate(job),
        "ElevationGrid" => crate::elevation_grid::tessellate(job),
        "Extrusion" => crate::extrusion::tessellate(job),
        "Box" => crate::primitives::r#box(job),
        "Cone" => crate::primitives::cone(job),
        "Cylinder" => crate::primitives::cylinder(job),
        "Sphere" => crate::primitives::sphere(job),
        "IndexedLineSet" => crate::lines::indexed_line_set(job),
        "PointSet" => crate::lines::point_set(job),
        // The call site of Text (6.47): glyph outlines come from `src/text/` (branch `text`).
        "Text" => crate::text_site::text(job),
        other => Ok(Built::Skipped(format!("{other} is not a geometry node"))),
    }
}
