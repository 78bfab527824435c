//! The places of a tessellated scene in world space, shared by the OBJ, STL and PLY writers:
//! each [`Instance`]'s vertices moved by its world matrix (once per vertex, not once per
//! corner), its triangles wound counterclockwise from the front even under a mirroring
//! transform, and the vertices that came out non-finite marked so that writers leave out what
//! touches them (with a warning) instead of writing `NaN` into a file.

use crate::Report;
use glam::{Mat3, Vec3};
use vrml_geometry::{Instance, Mesh, Tessellation};
use vrml_parser::{Code, Severity};
use vrml_runtime::{Diagnostic, NodeId, Scene};

/// One place of a Shape in world space. The buffers are reused from place to place
/// ([`Places::next`]), so walking a scene allocates for its largest mesh only.
pub(crate) struct Place<'t> {
    /// The position of the instance in [`Tessellation::instances`].
    pub index: usize,
    pub instance: &'t Instance,
    pub mesh: &'t Mesh,
    /// The mesh's positions after the world matrix.
    pub positions: &'t [[f32; 3]],
    /// The mesh's normals after the normal matrix, unit length (empty without normals).
    pub normals: &'t [[f32; 3]],
    /// Which positions are not finite (empty when all are).
    pub bad: &'t [bool],
    /// Whether the world matrix mirrors: each triangle's last two corners swap.
    pub flip: bool,
}

impl Place<'_> {
    /// Triangle `t` of the mesh, counterclockwise seen from the front in world space; `None`
    /// when a corner is not finite.
    pub fn triangle(&self, [a, b, c]: [u32; 3]) -> Option<[u32; 3]> {
        let t = if self.flip { [a, c, b] } else { [a, b, c] };
        if !self.bad.is_empty() && t.iter().any(|&v| self.bad[v as usize]) {
            return None;
        }
        Some(t)
    }

    /// Whether vertex `v` is finite.
    pub fn good(&self, v: u32) -> bool {
        self.bad.is_empty() || !self.bad[v as usize]
    }

    /// How many positions are not finite.
    pub fn bad_count(&self) -> usize {
        self.bad.iter().filter(|&&b| b).count()
    }
}

/// Walks the instances of a tessellation, one [`Place`] at a time.
pub(crate) struct Places<'t> {
    tessellation: &'t Tessellation,
    next: usize,
    normals_wanted: bool,
    positions: Vec<[f32; 3]>,
    normals: Vec<[f32; 3]>,
    bad: Vec<bool>,
}

impl<'t> Places<'t> {
    /// The places of `tessellation`; `normals` says whether writers want world normals.
    pub fn new(tessellation: &'t Tessellation, normals: bool) -> Places<'t> {
        Places {
            tessellation,
            next: 0,
            normals_wanted: normals,
            positions: Vec::new(),
            normals: Vec::new(),
            bad: Vec::new(),
        }
    }

    /// The next place, or `None` after the last. (Not an `Iterator`: a place borrows the
    /// walker's buffers.)
    pub fn next(&mut self) -> Option<Place<'_>> {
        let index = self.next;
        let instance = self.tessellation.instances.get(index)?;
        self.next += 1;
        let mesh = &self.tessellation.meshes[instance.mesh.index()];
        let world = instance.world;
        self.positions.clear();
        self.bad.clear();
        let mut any_bad = false;
        self.positions.extend(mesh.positions.iter().map(|&p| {
            let q = world.transform_point3(Vec3::from(p));
            any_bad |= !q.is_finite();
            q.to_array()
        }));
        if any_bad {
            self.bad
                .extend(self.positions.iter().map(|p| !Vec3::from(*p).is_finite()));
        }
        self.normals.clear();
        if self.normals_wanted && !mesh.normals.is_empty() {
            let m = normal_matrix(instance);
            self.normals.extend(mesh.normals.iter().map(|&n| {
                let q = (m * Vec3::from(n)).normalize_or_zero();
                q.to_array()
            }));
        }
        Some(Place {
            index,
            instance,
            mesh,
            positions: &self.positions,
            normals: &self.normals,
            bad: &self.bad,
            flip: instance.reverses_winding(),
        })
    }
}

/// The inverse transpose of the world matrix's 3×3 part; a singular matrix (scale 0) gives the
/// matrix itself rather than infinities (its normals are meaningless either way).
fn normal_matrix(instance: &Instance) -> Mat3 {
    let m = Mat3::from_mat4(instance.world);
    if m.determinant().abs() > f32::MIN_POSITIVE && m.is_finite() {
        m.inverse().transpose()
    } else {
        m
    }
}

/// The name of a place: the DEF names of the nodes of its path, from the root down, joined by
/// `/` (`Car/Wheel/Tyre`), or `None` when none of them has one.
pub(crate) fn path_name(scene: &Scene, path: &[NodeId]) -> Option<String> {
    let names: Vec<&str> = path
        .iter()
        .filter_map(|&id| scene.node(id).def_name())
        .collect();
    (!names.is_empty()).then(|| names.join("/"))
}

impl Report {
    /// Warn about `node` (found at `path`, whose nearest node with a place in a file is pointed
    /// at when `node` has none, as for a native's geometry).
    pub(crate) fn warn(
        &mut self,
        scene: &Scene,
        node: NodeId,
        path: &[NodeId],
        code: Code,
        message: impl std::fmt::Display,
    ) {
        let location = scene
            .node(node)
            .location()
            .or_else(|| path.iter().rev().find_map(|&id| scene.node(id).location()))
            .unwrap_or_default();
        self.warnings.push(Diagnostic {
            severity: Severity::Warning,
            code,
            message: format!("{}: {message}", scene.node(node).label()),
            location,
            labels: Vec::new(),
        });
    }

    /// The warning for a place whose world positions are not all finite.
    pub(crate) fn non_finite(&mut self, scene: &Scene, place: &Place, left_out: &str) {
        let count = place.bad_count();
        if count == 0 {
            return;
        }
        self.warn(
            scene,
            place.instance.shape,
            &place.instance.path,
            Code::Geometry,
            format!(
                "{count} of its {} vertices are not finite in world space (a transform too large, or NaN): {left_out} left out",
                place.positions.len()
            ),
        );
    }
}
