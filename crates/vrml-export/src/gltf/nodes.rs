//! The Transform hierarchy as glTF nodes, with the cameras and lights in their places.
//!
//! The scene is walked from its roots along the edges that hold children (Group, Transform,
//! Anchor, Billboard and Collision `children`, Switch `choice`, LOD `level`); each grouping
//! node on the way to something exported becomes a glTF node named by its DEF name, each
//! Shape a node with its mesh. A glTF node has one parent, so a USE'd subtree gives new glTF
//! nodes at each place, which share the glTF meshes. The Shapes are matched, in walk order, to
//! the tessellation's instances (by the path from the root), so whatever Switch choice or LOD
//! level the tessellation drew is what is placed; Viewpoints and lights are taken where the
//! grouping rules make them part of the world (the chosen Switch choice, LOD level 0). A
//! Billboard is a plain node: its turn toward the viewer is not carried (glTF has none).
//!
//! A Transform (6.52, `T × C × R × SR × S × -SR × -C`) is one node with translation, rotation
//! and scale when `scaleOrientation` does not matter (no rotation, or a uniform scale):
//! translation `T + C - R(S(C))`. Otherwise a node's matrix would not be a TRS, which glTF
//! forbids, so it is three nodes: `[T + C, R × SR]`, then `[scale S]`, then
//! `[-(SR⁻¹ C), SR⁻¹]`; the first carries the DEF name.
//!
//! Viewpoint (6.53): a camera node at `position`, turned by `orientation` (both look down −Z
//! with +Y up). `yfov` is `fieldOfView`: VRML applies it to the smaller side of the window,
//! which is the height in the usual landscape window, and leaving `aspectRatio` out lets the
//! viewer's window decide, as in VRML; in a portrait window the view is wider than VRML's.
//! `znear` is half the first NavigationInfo's `avatarSize[0]` (default 0.125, 6.29) and
//! `zfar` its `visibilityLimit` (when 0, 10 × the world box's diagonal, at least 1000: some
//! readers refuse a camera without `zfar`).
//!
//! Lights (6.16, 6.38, 6.45) through `KHR_lights_punctual`: `intensity` and `color` as they
//! are, `range` from `radius`, a spot's `outerConeAngle` from `cutOffAngle` and
//! `innerConeAngle` from `beamWidth`, the direction as the node's rotation (glTF lights shine
//! down −Z). glTF lights fall off as 1/d² inside their range; VRML's `attenuation` (default
//! 1 0 0: no fall-off) cannot be said, and a light whose attenuation is not 0 0 1 (the one
//! that matches) is converted with a warning. `ambientIntensity` has no glTF counterpart
//! (warned when not 0). VRML scopes a DirectionalLight to its siblings and a PointLight to its
//! radius; glTF lights light the whole scene. Lights that are `on FALSE` are left out, with a
//! warning.

use super::document::{Builder, def_name};
use crate::Error;
use glam::{Quat, Vec3};
use gltf_json as json;
use json::extensions::scene::khr_lights_punctual as lights;
use json::validation::Checked::Valid;
use std::f32::consts::{FRAC_PI_2, FRAC_PI_4};
use vrml_parser::Code;
use vrml_runtime::{Node, NodeId, NodeKind};

/// Most nodes the walk visits (each once per path), past which the rest of the scene is
/// left out with a warning: the tessellation has its own, lower, limit on places, and the
/// walk follows every Switch choice and LOD level besides.
pub const MAX_VISITS: usize = 4_000_000;

/// A node of the walk's current path: the scene node and, once made, its glTF nodes (the
/// outer one, which its parent holds, and the inner one, which holds its children).
#[derive(Clone, Copy)]
struct Step {
    node: NodeId,
    gltf: Option<(u32, u32)>,
}

impl Builder<'_> {
    /// Walk the scene and make the nodes, meshes, cameras and lights; the root nodes.
    pub fn hierarchy(&mut self) -> Result<Vec<json::Index<json::Node>>, Error> {
        let scene = self.scene;
        let instances = &self.tessellation.instances;
        let mut next = 0usize;
        let mut roots = Vec::new();
        let mut path: Vec<Step> = Vec::new();
        let mut stack: Vec<(NodeId, usize, bool)> =
            scene.roots().iter().rev().map(|&r| (r, 0, true)).collect();
        let mut cameras = Vec::new();
        let mut navigation: Option<NodeId> = None;
        let mut visits = 0usize;
        let mut children = Vec::new();
        while let Some((id, depth, active)) = stack.pop() {
            visits += 1;
            if visits > MAX_VISITS {
                self.warn(
                    id,
                    "",
                    Code::Limit,
                    format!(
                        "the walk passed {MAX_VISITS} nodes; the rest of the scene is not converted"
                    ),
                );
                break;
            }
            path.truncate(depth);
            path.push(Step {
                node: id,
                gltf: None,
            });
            let node = scene.node(id);
            if !matches!(node.kind(), NodeKind::Builtin(_)) {
                continue;
            }
            let kind = node.type_name();
            match kind {
                "Shape" => {
                    let Some(instance) = instances.get(next) else {
                        continue;
                    };
                    let same = instance.shape == id
                        && instance.path.len() == path.len()
                        && instance.path.iter().zip(&path).all(|(a, b)| *a == b.node);
                    if !same {
                        continue; // not drawn (no geometry, skipped), or not this choice
                    }
                    next += 1;
                    let Some(mesh) = self.mesh_for(instance.mesh, instance.appearance)? else {
                        continue;
                    };
                    let parent = self.ensure(&mut path[..depth], &mut roots);
                    let shape = self.root.push(json::Node {
                        mesh: Some(mesh),
                        name: def_name(scene, id),
                        ..Default::default()
                    });
                    self.attach(parent, shape, &mut roots);
                }
                "Viewpoint" if active => {
                    let parent = self.ensure(&mut path[..depth], &mut roots);
                    let camera = self.camera(node);
                    cameras.push(camera);
                    let at = self.root.push(json::Node {
                        camera: Some(camera),
                        name: def_name(scene, id),
                        translation: vec3(node, "position", [0.0, 0.0, 10.0]),
                        rotation: rotation(node, "orientation").map(unit_quaternion),
                        ..Default::default()
                    });
                    self.attach(parent, at, &mut roots);
                }
                "NavigationInfo" if active && navigation.is_none() => navigation = Some(id),
                "DirectionalLight" | "PointLight" | "SpotLight" if active => {
                    if let Some(at) = self.light(id) {
                        let parent = self.ensure(&mut path[..depth], &mut roots);
                        self.attach(parent, at, &mut roots);
                    }
                }
                _ => {
                    let field = match kind {
                        "Group" | "Transform" | "Anchor" | "Billboard" | "Collision" => "children",
                        "Switch" => "choice",
                        "LOD" => "level",
                        _ => continue,
                    };
                    let which = node
                        .field("whichChoice")
                        .and_then(|v| v.as_i32())
                        .unwrap_or(-1);
                    children.clear();
                    for edge in scene.edges(id) {
                        if edge.field == field && edge.in_hierarchy(scene) {
                            let on = match kind {
                                "Switch" => usize::try_from(which).is_ok_and(|w| w == edge.index),
                                "LOD" => edge.index == 0,
                                _ => true,
                            };
                            children.push((edge.child, depth + 1, active && on));
                        }
                    }
                    stack.extend(children.drain(..).rev());
                }
            }
        }
        if next < instances.len() {
            let shape = instances[next].shape;
            self.warn(
                shape,
                "",
                Code::Geometry,
                format!(
                    "{} drawn Shape places could not be placed in the hierarchy; not converted",
                    instances.len() - next
                ),
            );
        }
        self.clip(&cameras, navigation);
        Ok(roots)
    }

    /// Make the glTF nodes of the path that are not made yet; the inner node of the last.
    fn ensure(
        &mut self,
        path: &mut [Step],
        roots: &mut Vec<json::Index<json::Node>>,
    ) -> Option<u32> {
        let mut parent: Option<u32> = None;
        for step in path.iter_mut() {
            let (_, inner) = match step.gltf {
                Some(made) => made,
                None => {
                    let made = self.group(step.node);
                    self.attach(parent, json::Index::new(made.0), roots);
                    step.gltf = Some(made);
                    made
                }
            };
            parent = Some(inner);
        }
        parent
    }

    fn attach(
        &mut self,
        parent: Option<u32>,
        child: json::Index<json::Node>,
        roots: &mut Vec<json::Index<json::Node>>,
    ) {
        match parent {
            Some(p) => self.root.nodes[p as usize]
                .children
                .get_or_insert_with(Vec::new)
                .push(child),
            None => roots.push(child),
        }
    }

    /// The glTF node(s) of a grouping node: outer and inner index.
    fn group(&mut self, id: NodeId) -> (u32, u32) {
        let node = self.scene.node(id);
        let name = def_name(self.scene, id);
        let push = |b: &mut Self, n: json::Node| b.root.push(n).value() as u32;
        if node.type_name() != "Transform" {
            let i = push(
                self,
                json::Node {
                    name,
                    ..Default::default()
                },
            );
            return (i, i);
        }
        let t = Vec3::from(finite3(self, id, "translation", [0.0; 3]));
        let c = Vec3::from(finite3(self, id, "center", [0.0; 3]));
        let s = Vec3::from(finite3(self, id, "scale", [1.0; 3]));
        let r = rotation(node, "rotation").unwrap_or(Quat::IDENTITY);
        let sr = rotation(node, "scaleOrientation").unwrap_or(Quat::IDENTITY);
        let uniform =
            (s.x - s.y).abs() <= 1e-6 * s.x.abs() && (s.y - s.z).abs() <= 1e-6 * s.y.abs();
        if uniform || sr.abs_diff_eq(Quat::IDENTITY, 1e-7) || sr.abs_diff_eq(-Quat::IDENTITY, 1e-7)
        {
            let translation = t + c - r * (s * c);
            let i = push(
                self,
                json::Node {
                    name,
                    translation: trs_translation(translation),
                    rotation: trs_rotation(r),
                    scale: (s != Vec3::ONE).then_some(s.to_array()),
                    ..Default::default()
                },
            );
            return (i, i);
        }
        let inner = push(
            self,
            json::Node {
                translation: trs_translation(-(sr.inverse() * c)),
                rotation: trs_rotation(sr.inverse()),
                ..Default::default()
            },
        );
        let middle = push(
            self,
            json::Node {
                scale: Some(s.to_array()),
                children: Some(vec![json::Index::new(inner)]),
                ..Default::default()
            },
        );
        let outer = push(
            self,
            json::Node {
                name,
                translation: trs_translation(t + c),
                rotation: trs_rotation(r * sr),
                children: Some(vec![json::Index::new(middle)]),
                ..Default::default()
            },
        );
        (outer, inner)
    }

    fn camera(&mut self, node: &Node) -> json::Index<json::Camera> {
        let fov = node
            .field("fieldOfView")
            .and_then(|v| v.as_f32())
            .unwrap_or(FRAC_PI_4);
        let yfov = if fov.is_finite() && fov > 0.0 && fov < std::f32::consts::PI {
            fov
        } else {
            FRAC_PI_4
        };
        let name = node
            .field("description")
            .and_then(|v| v.as_str())
            .filter(|d| !d.is_empty())
            .map(str::to_string)
            .or_else(|| node.def_name().map(str::to_string));
        self.root.push(json::Camera {
            name,
            orthographic: None,
            perspective: Some(json::camera::Perspective {
                aspect_ratio: None,
                yfov,
                zfar: None,
                znear: 0.125,
                extensions: None,
                extras: Default::default(),
            }),
            type_: Valid(json::camera::Type::Perspective),
            extensions: None,
            extras: Default::default(),
        })
    }

    /// The clipping planes of every camera from the NavigationInfo (6.29). glTF lets `zfar`
    /// out for an infinite far plane (VRML's `visibilityLimit 0`), but some readers
    /// (view3dscene 4.2) refuse a camera without it, so it is then 10 times the diagonal of the
    /// world's bounding box, at least 1000: beyond everything drawn.
    fn clip(&mut self, cameras: &[json::Index<json::Camera>], navigation: Option<NodeId>) {
        if cameras.is_empty() {
            return;
        }
        let nav = navigation.map(|n| self.scene.node(n));
        let avatar = nav
            .and_then(|n| n.field("avatarSize"))
            .and_then(|v| v.as_f32_slice())
            .unwrap_or(&[]);
        let near = avatar.first().map_or(0.125, |a| a / 2.0);
        let limit = nav
            .and_then(|n| n.field("visibilityLimit"))
            .and_then(|v| v.as_f32())
            .unwrap_or(0.0);
        let far = if limit.is_finite() && limit > 0.0 {
            limit
        } else {
            let diagonal = self
                .tessellation
                .summary()
                .bounds
                .map_or(0.0, |[lo, hi]| (Vec3::from(hi) - Vec3::from(lo)).length());
            (10.0 * diagonal).max(1000.0)
        };
        for c in cameras {
            if let Some(p) = self.root.cameras[c.value()].perspective.as_mut() {
                if near.is_finite() && near > 0.0 {
                    p.znear = near;
                }
                p.zfar = Some(if far.is_finite() && far > p.znear {
                    far
                } else {
                    p.znear * 1e6
                });
            }
        }
    }

    /// The light node of a DirectionalLight, PointLight or SpotLight; `None` when it is off.
    fn light(&mut self, id: NodeId) -> Option<json::Index<json::Node>> {
        let node = self.scene.node(id);
        let kind = node.type_name();
        let f = |name: &str, default: f32| {
            node.field(name)
                .and_then(|v| v.as_f32())
                .filter(|x| x.is_finite())
                .unwrap_or(default)
        };
        if node.field("on").and_then(|v| v.as_bool()) == Some(false) {
            self.warn(id, "on", Code::Geometry, "the light is off; not converted");
            return None;
        }
        if f("ambientIntensity", 0.0) != 0.0 {
            self.warn(
                id,
                "ambientIntensity",
                Code::Geometry,
                "glTF lights have no ambient part; not carried",
            );
        }
        let attenuation = node.field("attenuation").and_then(|v| v.as_vec3f());
        if kind != "DirectionalLight" && attenuation.is_some_and(|a| a != [0.0, 0.0, 1.0]) {
            let [a, b, c] = attenuation.unwrap_or_default();
            self.warn(
                id,
                "attenuation",
                Code::Geometry,
                format!(
                    "glTF lights fall off as 1/d² within their range; `{a} {b} {c}` is not carried"
                ),
            );
        }
        let color = node
            .field("color")
            .and_then(|v| v.as_color())
            .unwrap_or([1.0; 3]);
        let radius = f("radius", 100.0);
        let (type_, spot, range) = match kind {
            "DirectionalLight" => (lights::Type::Directional, None, None),
            "PointLight" => (lights::Type::Point, None, Some(radius)),
            _ => {
                // glTF: 0 < outer <= π/2, in double precision (f32's π/2 is just above it).
                let outer = f("cutOffAngle", FRAC_PI_4).clamp(1e-4, 1.570_796_2);
                let inner = f("beamWidth", FRAC_PI_2).clamp(0.0, outer * 0.999);
                (
                    lights::Type::Spot,
                    Some(lights::Spot {
                        inner_cone_angle: inner,
                        outer_cone_angle: outer,
                    }),
                    Some(radius),
                )
            }
        };
        let light = lights::Light {
            color: color.map(|c| c.clamp(0.0, 1.0)),
            extensions: None,
            extras: Default::default(),
            intensity: f("intensity", 1.0).max(0.0),
            name: def_name(self.scene, id),
            range: range.filter(|r| *r > 0.0),
            spot,
            type_: Valid(type_),
        };
        let lights_list: &mut Vec<lights::Light> = self.root.as_mut();
        let index = json::Index::new(lights_list.len() as u32);
        lights_list.push(light);
        self.use_extension("KHR_lights_punctual");
        let direction = match kind {
            "PointLight" => None,
            _ => Some(finite3(self, id, "direction", [0.0, 0.0, -1.0])),
        };
        let rotation = direction.and_then(|d| {
            let d = Vec3::from(d).normalize_or_zero();
            if d == Vec3::ZERO {
                return None;
            }
            Some(Quat::from_rotation_arc(Vec3::NEG_Z, d))
        });
        let translation = match kind {
            "DirectionalLight" => None,
            _ => trs_translation(Vec3::from(finite3(self, id, "location", [0.0; 3]))),
        };
        Some(self.root.push(json::Node {
            name: def_name(self.scene, id),
            translation,
            rotation: rotation.and_then(trs_rotation),
            extensions: Some(json::extensions::scene::Node {
                khr_lights_punctual: Some(lights::KhrLightsPunctual { light: index }),
            }),
            ..Default::default()
        }))
    }
}

/// An SFVec3f that must be finite: a warning and the default otherwise.
fn finite3(b: &mut Builder, id: NodeId, field: &str, default: [f32; 3]) -> [f32; 3] {
    let v = b
        .scene
        .node(id)
        .field(field)
        .and_then(|v| v.as_vec3f())
        .unwrap_or(default);
    if v.iter().all(|x| x.is_finite()) {
        v
    } else {
        b.warn(
            id,
            field,
            Code::Geometry,
            "not finite numbers; the default is used",
        );
        default
    }
}

fn vec3(node: &Node, field: &str, default: [f32; 3]) -> Option<[f32; 3]> {
    let v = node
        .field(field)
        .and_then(|v| v.as_vec3f())
        .unwrap_or(default);
    (v.iter().all(|x| x.is_finite()) && v != [0.0; 3]).then_some(v)
}

/// An SFRotation as a unit quaternion; `None` for a zero axis or non-finite numbers.
fn rotation(node: &Node, field: &str) -> Option<Quat> {
    let [x, y, z, angle] = node.field(field).and_then(|v| v.as_rotation())?;
    let axis = Vec3::new(x, y, z);
    let length = axis.length();
    if !(length.is_finite() && length > 0.0 && angle.is_finite()) {
        return None;
    }
    Some(Quat::from_axis_angle(axis / length, angle).normalize())
}

fn unit_quaternion(q: Quat) -> json::scene::UnitQuaternion {
    json::scene::UnitQuaternion(q.normalize().to_array())
}

fn trs_rotation(q: Quat) -> Option<json::scene::UnitQuaternion> {
    let q = q.normalize();
    (q.is_finite() && !q.abs_diff_eq(Quat::IDENTITY, 1e-9) && !q.abs_diff_eq(-Quat::IDENTITY, 1e-9))
        .then(|| unit_quaternion(q))
}

fn trs_translation(t: Vec3) -> Option<[f32; 3]> {
    (t.is_finite() && t != Vec3::ZERO).then_some(t.to_array())
}
