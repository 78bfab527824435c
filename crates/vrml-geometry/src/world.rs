//! The scene as Shapes in the world: the transformation hierarchy walked with the grouping
//! rules of clause 6 (which Switch choice, which LOD level, never a Collision proxy), one
//! [`Instance`] per place of a Shape, one [`Mesh`] per geometry node however many places use it.

use crate::appearance::{self, Appearance, AppearanceId};
use crate::geometry::{self, Built, Job};
use crate::mesh::{Mesh, MeshId, triangle_area};
use crate::report::Report;
use crate::{Error, Options};
use glam::{Mat3, Mat4, Vec3};
use std::cell::Cell;
use vrml_runtime::{Diagnostic, Edge, Location, NodeId, NodeKind, Scene};

/// Every Shape of a scene, tessellated: what [`tessellate`](crate::tessellate) returns.
#[derive(Clone, Debug)]
pub struct Tessellation {
    /// One mesh per geometry node that some Shape draws, in the order first met, in the
    /// node's own coordinate system.
    pub meshes: Vec<Mesh>,
    /// One per Appearance node that some drawn Shape uses.
    pub appearances: Vec<Appearance>,
    /// One per place of a Shape whose geometry was tessellated, in traversal order (depth
    /// first, children in order).
    pub instances: Vec<Instance>,
    /// How many places of Shape nodes the walk met (also those with NULL geometry or with
    /// geometry that was skipped).
    pub shapes: usize,
    /// What is in the scene but was not converted, and why (unread Inlines, unknown node types,
    /// unloaded EXTERNPROTO instances, geometry outside a Shape).
    pub skipped: Vec<Skipped>,
    /// Warnings about bad geometry input, each naming the node, the field and the place.
    pub warnings: Vec<Diagnostic>,
}

/// One place of a Shape: its mesh, where it is, what it looks like.
#[derive(Clone, Debug, PartialEq)]
pub struct Instance {
    /// The Shape node.
    pub shape: NodeId,
    /// Its geometry's mesh.
    pub mesh: MeshId,
    /// Its Appearance; `None` when the Shape has none (unlit white, Table 4.5).
    pub appearance: Option<AppearanceId>,
    /// From the mesh's coordinates to the world (the Transforms above, 6.52).
    pub world: Mat4,
    /// The nodes from a root down to the Shape (both included): the grouping nodes and their
    /// DEF names, for converters that keep the hierarchy.
    pub path: Vec<NodeId>,
}

impl Instance {
    /// The matrix for normals: the inverse transpose of the world matrix's 3×3 part
    /// (renormalise after use).
    pub fn normal_matrix(&self) -> Mat3 {
        Mat3::from_mat4(self.world).inverse().transpose()
    }

    /// Whether the world matrix mirrors (negative determinant): triangles must then be wound
    /// the other way to stay counterclockwise seen from the front. Valid VRML97 cannot mirror
    /// (scale > 0), files in the wild can.
    pub fn reverses_winding(&self) -> bool {
        Mat3::from_mat4(self.world).determinant() < 0.0
    }
}

/// A node that was not converted, with the reason and how many places it has.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Skipped {
    /// The node.
    pub node: NodeId,
    /// Its type name.
    pub type_name: String,
    /// Why it was not converted.
    pub reason: String,
    /// How many places of it the walk met.
    pub places: usize,
}

/// One triangle of an instance, in world space (see [`Tessellation::world_triangles`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorldTriangle {
    /// The position in [`Tessellation::instances`].
    pub instance: usize,
    /// The triangle's position in its mesh's [`Mesh::triangles`], for its other attributes.
    pub triangle: usize,
    /// The corners, counterclockwise seen from the front (mirroring undone).
    pub positions: [Vec3; 3],
    /// The unit normals at the corners (inverse transpose of the world matrix).
    pub normals: [Vec3; 3],
    /// Which vertices of the mesh the corners are, in the order of `positions`.
    pub vertices: [u32; 3],
}

/// Counts, area and bounds of a tessellated scene in world space.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Summary {
    /// Triangles over all instances.
    pub triangles: u64,
    /// Line segments over all instances.
    pub segments: u64,
    /// Points over all instances.
    pub points: u64,
    /// The total area of the triangles.
    pub area: f64,
    /// The smallest world box around every vertex drawn, `[min, max]`; `None` when nothing is.
    pub bounds: Option<[[f32; 3]; 2]>,
}

impl Tessellation {
    /// Every triangle of every instance in world space, instance by instance.
    pub fn world_triangles(&self) -> impl Iterator<Item = WorldTriangle> + '_ {
        self.instances
            .iter()
            .enumerate()
            .flat_map(move |(i, instance)| {
                let mesh = &self.meshes[instance.mesh.index()];
                let world = instance.world;
                let normal_matrix = instance.normal_matrix();
                let flip = instance.reverses_winding();
                mesh.triangles()
                    .iter()
                    .enumerate()
                    .map(move |(t, &[a, b, c])| {
                        let vertices = if flip { [a, c, b] } else { [a, b, c] };
                        let positions = vertices.map(|v| {
                            world.transform_point3(Vec3::from(mesh.positions[v as usize]))
                        });
                        let normals = vertices.map(|v| {
                            mesh.normals.get(v as usize).map_or(Vec3::ZERO, |&n| {
                                (normal_matrix * Vec3::from(n)).normalize_or_zero()
                            })
                        });
                        WorldTriangle {
                            instance: i,
                            triangle: t,
                            positions,
                            normals,
                            vertices,
                        }
                    })
            })
    }

    /// Triangle, segment and point counts, the area, and the bounds, in world space.
    pub fn summary(&self) -> Summary {
        let mut s = Summary::default();
        let mut lo = Vec3::splat(f32::INFINITY);
        let mut hi = Vec3::splat(f32::NEG_INFINITY);
        for instance in &self.instances {
            let mesh = &self.meshes[instance.mesh.index()];
            s.triangles += mesh.triangles().len() as u64;
            s.segments += mesh.segments().len() as u64;
            s.points += mesh.point_count() as u64;
            for &p in &mesh.positions {
                let q = instance.world.transform_point3(Vec3::from(p));
                lo = lo.min(q);
                hi = hi.max(q);
            }
            let p = &mesh.positions;
            s.area += mesh
                .triangles()
                .iter()
                .map(|&[a, b, c]| {
                    triangle_area(p[a as usize], p[b as usize], p[c as usize], &instance.world)
                })
                .sum::<f64>();
        }
        if lo.cmple(hi).all() {
            s.bounds = Some([lo.to_array(), hi.to_array()]);
        }
        s
    }
}

/// Walk `scene` and tessellate every Shape it draws.
pub(crate) fn tessellate(scene: &Scene, options: &Options) -> Result<Tessellation, Error> {
    let mut report = Report::default();
    let mut skipped = Skips::new(scene.len());
    let places = collect_places(scene, options, &mut skipped)?;

    // Appearances and geometry, each once, in the order first met.
    const NONE: u32 = u32::MAX;
    let mut appearance_of = vec![NONE; scene.len()];
    let mut appearances: Vec<Appearance> = Vec::new();
    let mut slot_of = vec![NONE; scene.len()];
    struct Pending {
        node: NodeId,
        uses: usize,
        textured: bool,
        fallback: Option<Location>,
    }
    let mut pending: Vec<Pending> = Vec::new();
    let mut drawn: Vec<(usize, u32, Option<AppearanceId>)> = Vec::new();
    for (p, place) in places.iter().enumerate() {
        let shape = scene.node(place.shape);
        let field = |name: &str| shape.field(name).and_then(|v| v.as_node());
        let appearance = field("appearance").and_then(|a| {
            if scene.node(a).type_name() != "Appearance" {
                if appearance_of[a.index()] == NONE {
                    appearance_of[a.index()] = NONE - 1;
                    let found = scene.node(a).type_name().to_string();
                    report.warn(
                        scene,
                        place.shape,
                        "appearance",
                        format!("a {found} is not an Appearance; the Shape is drawn unlit"),
                    );
                }
                return None;
            }
            if appearance_of[a.index()] == NONE {
                appearance_of[a.index()] = appearances.len() as u32;
                report.fallback = fallback(scene, &place.path);
                appearances.push(appearance::read(scene, a, &mut report));
            }
            Some(AppearanceId(appearance_of[a.index()]))
        });
        let Some(g) = field("geometry") else {
            continue; // 6.41: NULL geometry draws nothing
        };
        let node = scene.node(g);
        if !geometry::is_geometry(node.type_name()) || !matches!(node.kind(), NodeKind::Builtin(_))
        {
            let reason = match node.kind() {
                NodeKind::ExternProto(_) => {
                    "an EXTERNPROTO instance that could not be loaded: its geometry is unknown"
                        .to_string()
                }
                NodeKind::Unknown { .. } => {
                    format!("unknown node type {}: not drawn", node.type_name())
                }
                _ => format!(
                    "a {} is not a geometry node: the Shape draws nothing",
                    node.type_name()
                ),
            };
            skipped.add(scene, g, reason);
            continue;
        }
        if slot_of[g.index()] == NONE {
            slot_of[g.index()] = pending.len() as u32;
            pending.push(Pending {
                node: g,
                uses: 0,
                textured: false,
                fallback: fallback(scene, &place.path),
            });
        }
        let slot = &mut pending[slot_of[g.index()] as usize];
        slot.uses += 1;
        slot.textured |= appearance.is_some_and(|a| appearances[a.index()].texture.is_some());
        drawn.push((p, slot_of[g.index()], appearance));
    }

    // Tessellate each geometry node once, within what is left of the budget.
    let mut meshes: Vec<Mesh> = Vec::new();
    let mut mesh_of_slot: Vec<Option<MeshId>> = Vec::with_capacity(pending.len());
    let mut used = 0usize;
    for slot in &pending {
        report.fallback = slot.fallback;
        let left = options.max_primitives.saturating_sub(used);
        let mut job = Job {
            scene,
            id: slot.node,
            options,
            tex_coords: slot.textured || options.all_tex_coords,
            budget: left / slot.uses.max(1),
            report: &mut report,
        };
        match geometry::tessellate(&mut job)? {
            // Builders check their counts before allocating; this holds every one to it.
            Built::Mesh(mesh) if mesh.primitive_count() > job.budget => {
                return Err(job.too_many(mesh.primitive_count()));
            }
            Built::Mesh(mesh) => {
                used += mesh.primitive_count() * slot.uses;
                mesh_of_slot.push(Some(MeshId(meshes.len() as u32)));
                meshes.push(mesh);
            }
            Built::Skipped(reason) => {
                for _ in 0..slot.uses {
                    skipped.add(scene, slot.node, reason.clone());
                }
                mesh_of_slot.push(None);
            }
        }
    }
    let shapes = places.len();
    let mut places: Vec<Option<Place>> = places.into_iter().map(Some).collect();
    let instances = drawn
        .into_iter()
        .filter_map(|(p, slot, appearance)| {
            let mesh = mesh_of_slot[slot as usize]?;
            let place = places[p].take()?;
            Some(Instance {
                shape: place.shape,
                mesh,
                appearance,
                world: place.world,
                path: place.path,
            })
        })
        .collect();
    Ok(Tessellation {
        meshes,
        appearances,
        instances,
        shapes,
        skipped: skipped.list,
        warnings: report.warnings,
    })
}

/// A place of a Shape found by the walk.
struct Place {
    shape: NodeId,
    world: Mat4,
    path: Vec<NodeId>,
}

/// The Shapes' places, following the grouping rules; what is not drawn goes to `skipped`.
fn collect_places(
    scene: &Scene,
    options: &Options,
    skipped: &mut Skips,
) -> Result<Vec<Place>, Error> {
    // The world matrix of the node whose children the walk is about to follow: the LOD rule
    // needs it, and the walk asks `follow` right after yielding that node.
    let current = Cell::new(Mat4::IDENTITY);
    let mut walk = scene.walk_with(|scene, edge| follow(scene, edge, options, current.get()));
    let mut path: Vec<NodeId> = Vec::new();
    let mut visits = 0usize;
    let mut places = Vec::new();
    while let Some(visit) = walk.next() {
        visits += 1;
        if visits > options.max_places {
            return Err(Error::TooManyPlaces {
                limit: options.max_places,
            });
        }
        current.set(visit.world);
        path.truncate(visit.depth);
        path.push(visit.node);
        let node = scene.node(visit.node);
        match node.kind() {
            NodeKind::Builtin(_) => match node.type_name() {
                "Shape" => {
                    places.push(Place {
                        shape: visit.node,
                        world: visit.world,
                        path: path.clone(),
                    });
                    walk.skip_children();
                }
                // Inline (6.25): `vrml_runtime::inline` grafts the worlds it can read into the
                // scene before tessellation; an Inline left is one it could not read.
                "Inline" => {
                    let url = node
                        .field("url")
                        .and_then(|v| v.as_str_slice())
                        .unwrap_or(&[]);
                    let reason = if url.is_empty() {
                        "Inline with an empty url draws nothing".to_string()
                    } else {
                        format!(
                            "its world is not in the scene ({}): read Inlines with vrml_runtime::inline",
                            url.join(", ")
                        )
                    };
                    skipped.add(scene, visit.node, reason);
                }
                t if geometry::is_geometry(t) => {
                    skipped.add(
                        scene,
                        visit.node,
                        format!("a {t} outside a Shape is not drawn"),
                    );
                }
                _ => {}
            },
            NodeKind::Unknown { .. } => {
                skipped.add(scene, visit.node, format!(
                    "unknown node type {}: what it draws is not known (its nodes are kept in the scene)",
                    node.type_name()));
            }
            NodeKind::ExternProto(_) => {
                skipped.add(
                    scene,
                    visit.node,
                    format!(
                        "{}: an EXTERNPROTO that could not be loaded draws nothing",
                        node.type_name()
                    ),
                );
            }
            NodeKind::Script(_) => {}
        }
    }
    Ok(places)
}

/// Which edges of the transformation hierarchy lead to what is drawn (1.3 of
/// spec/geometry.md): the children of grouping nodes (Billboard as a Group: its rotation needs
/// a viewer), one Switch choice, one LOD level, never Collision's proxy.
fn follow(scene: &Scene, edge: &Edge, options: &Options, world: Mat4) -> bool {
    let parent = scene.node(edge.parent);
    if !matches!(parent.kind(), NodeKind::Builtin(_)) {
        return false;
    }
    match parent.type_name() {
        "Group" | "Transform" | "Anchor" | "Billboard" | "Collision" => edge.field == "children",
        // 6.46: choice[whichChoice]; nothing when it is out of range.
        "Switch" => {
            let which = parent
                .field("whichChoice")
                .and_then(|v| v.as_i32())
                .unwrap_or(-1);
            edge.field == "choice" && usize::try_from(which).is_ok_and(|w| w == edge.index)
        }
        "LOD" => edge.field == "level" && edge.index == lod_level(parent, world, options),
        _ => false,
    }
}

/// The LOD level to draw (6.26): level 0 without a viewer (Table 7.1 lets a browser ignore the
/// ranges); with one, by its distance from `center` in the LOD's coordinates: level i when
/// range[i-1] <= d < range[i], the last level standing in for missing ones.
fn lod_level(lod: &vrml_runtime::Node, world: Mat4, options: &Options) -> usize {
    let Some(viewer) = options.viewer else {
        return 0;
    };
    let range = lod
        .field("range")
        .and_then(|v| v.as_f32_slice())
        .unwrap_or(&[]);
    let levels = lod
        .field("level")
        .and_then(|v| v.as_nodes())
        .map_or(0, |l| l.len());
    if range.is_empty() || levels == 0 {
        return 0;
    }
    let center = Vec3::from(
        lod.field("center")
            .and_then(|v| v.as_vec3f())
            .unwrap_or([0.0; 3]),
    );
    let local = world.inverse().transform_point3(Vec3::from(viewer));
    let d = local.distance(center);
    let level = range.iter().take_while(|&&r| d >= r).count();
    level.min(levels - 1)
}

/// The place to point at for a node without one (made by expansion): the nearest node of the
/// path, from the Shape up, that has one.
fn fallback(scene: &Scene, path: &[NodeId]) -> Option<Location> {
    path.iter().rev().find_map(|&id| scene.node(id).location())
}

/// Skipped nodes, each once, with a count of places.
struct Skips {
    at: Vec<u32>,
    list: Vec<Skipped>,
}

impl Skips {
    fn new(nodes: usize) -> Skips {
        Skips {
            at: vec![u32::MAX; nodes],
            list: Vec::new(),
        }
    }

    fn add(&mut self, scene: &Scene, id: NodeId, reason: String) {
        match self.at[id.index()] {
            u32::MAX => {
                self.at[id.index()] = self.list.len() as u32;
                self.list.push(Skipped {
                    node: id,
                    type_name: scene.node(id).type_name().to_string(),
                    reason,
                    places: 1,
                });
            }
            i => self.list[i as usize].places += 1,
        }
    }
}
