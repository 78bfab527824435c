//! Light sources (4.6.6, 6.16, 6.35, 6.45) and the headlight (6.29): collected from the drawn
//! part of the scene with their world transforms, and how much of each reaches a point
//! (attenuation, radius, the spot cone of Table 4.7).

use crate::traverse::drawn;
use glam::{Affine3A, Mat4, Vec3};
use vrml_runtime::{FieldValue, Node, NodeId, NodeKind, Scene};

/// Where a light comes from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Kind {
    /// Parallel rays travelling along `direction` (world, unit).
    Directional { direction: Vec3 },
    /// A point or spot light. Radius, attenuation and the cone are measured in the light's own
    /// coordinate system (4.6.6), so a scaled light reaches as far as its scaled radius.
    Positional {
        /// World position.
        location: Vec3,
        /// World to the light's coordinate system.
        to_local: Affine3A,
        local_location: Vec3,
        radius: f32,
        attenuation: Vec3,
        spot: Option<Spot>,
    },
}

/// A SpotLight's cone, in its own coordinate system.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Spot {
    /// Unit.
    pub direction: Vec3,
    pub beam_width: f32,
    pub cut_off_angle: f32,
}

/// One light, on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Light {
    pub kind: Kind,
    pub color: Vec3,
    pub intensity: f32,
    pub ambient_intensity: f32,
}

impl Light {
    /// The headlight: a directional light along the view direction, intensity 1, white,
    /// ambientIntensity 0 (6.29).
    pub fn headlight(forward: Vec3) -> Light {
        Light {
            kind: Kind::Directional {
                direction: forward.normalize(),
            },
            color: Vec3::ONE,
            intensity: 1.0,
            ambient_intensity: 0.0,
        }
    }

    /// The unit vector from `p` (world) toward the light and the factor `att · spot` of the
    /// lighting equation (4.14.4), or `None` when the light does not reach `p` (beyond the
    /// radius, outside the cone: then not even its ambient part counts).
    #[inline]
    pub fn reach(&self, p: Vec3) -> Option<(Vec3, f32)> {
        match &self.kind {
            Kind::Directional { direction } => Some((-*direction, 1.0)),
            Kind::Positional {
                location,
                to_local,
                local_location,
                radius,
                attenuation,
                spot,
            } => {
                let d = to_local.transform_point3(p) - *local_location;
                let r = d.length();
                if r > *radius {
                    return None;
                }
                let a = *attenuation;
                let att = 1.0 / (a.x + a.y * r + a.z * r * r).max(1.0);
                let spot = match spot {
                    None => 1.0,
                    Some(s) => spot_factor(s, d, r)?,
                };
                let l = (*location - p).normalize_or_zero();
                Some((l, att * spot))
            }
        }
    }
}

/// Table 4.7: 0 outside the cut-off angle, 1 inside the beam, a linear ramp between. `d` runs
/// from the light to the point, `r` is its length.
fn spot_factor(s: &Spot, d: Vec3, r: f32) -> Option<f32> {
    if r == 0.0 {
        return Some(1.0);
    }
    let cos = (d.dot(s.direction) / r).clamp(-1.0, 1.0);
    let alpha = cos.acos();
    let beam = s.beam_width.min(s.cut_off_angle);
    if alpha >= s.cut_off_angle {
        None
    } else if alpha <= beam {
        Some(1.0)
    } else {
        Some((alpha - s.cut_off_angle) / (beam - s.cut_off_angle))
    }
}

/// The lights of the drawn scene.
#[derive(Clone, Debug, Default)]
pub(crate) struct SceneLights {
    pub lights: Vec<Light>,
    /// Lights that reach every lit shape: PointLight, SpotLight, the headlight, and
    /// DirectionalLights at the root of the file (whose group is the whole scene).
    pub global: Vec<u32>,
    /// The other DirectionalLights, each with the path from a root to its parent group (for a
    /// root light of an inlined file, the Group that `vrml_runtime::inline` put in place of the
    /// Inline): it lights the shapes below that group (4.6.6), those whose path starts with
    /// this one.
    pub scoped: Vec<(u32, Vec<NodeId>)>,
}

impl SceneLights {
    /// The DirectionalLights that reach the Shape whose path from a root is `path`.
    pub fn scope(&self, path: &[NodeId]) -> Vec<u32> {
        self.scoped
            .iter()
            .filter(|(_, group)| path.len() > group.len() && path.starts_with(group))
            .map(|&(light, _)| light)
            .collect()
    }
}

/// The lights that are on in the drawn part of `scene` (at most `max_places` places walked),
/// inlined worlds included: they light as they would in place.
pub(crate) fn collect(scene: &Scene, max_places: usize) -> SceneLights {
    let mut out = SceneLights::default();
    // path: the nodes from the roots down to the current one.
    let mut path: Vec<NodeId> = Vec::new();
    for visit in scene.walk_with(drawn).take(max_places) {
        path.truncate(visit.depth);
        path.push(visit.node);
        let node = scene.node(visit.node);
        if !matches!(node.kind(), NodeKind::Builtin(_))
            || !matches!(
                node.type_name(),
                "DirectionalLight" | "PointLight" | "SpotLight"
            )
        {
            continue;
        }
        let Some(light) = light(node, visit.world) else {
            continue;
        };
        let index = out.lights.len() as u32;
        out.lights.push(light);
        let group = &path[..visit.depth];
        match light.kind {
            Kind::Directional { .. } if !group.is_empty() => {
                out.scoped.push((index, group.to_vec()));
            }
            _ => out.global.push(index),
        }
    }
    out
}

/// A light node placed by `world`, or `None` when it is off or degenerate.
fn light(node: &Node, world: Mat4) -> Option<Light> {
    let f32_field = |name: &str, default: f32| {
        node.field(name)
            .and_then(FieldValue::as_f32)
            .filter(|v| v.is_finite())
            .unwrap_or(default)
    };
    let vec3 = |name: &str, default: Vec3| {
        node.field(name)
            .and_then(FieldValue::as_vec3f)
            .map(Vec3::from)
            .filter(|v| v.is_finite())
            .unwrap_or(default)
    };
    if node.field("on").and_then(FieldValue::as_bool) == Some(false) {
        return None;
    }
    let color = node
        .field("color")
        .and_then(FieldValue::as_color)
        .map_or(Vec3::ONE, Vec3::from);
    let kind = match node.type_name() {
        "DirectionalLight" => {
            let direction = world.transform_vector3(vec3("direction", Vec3::NEG_Z));
            Kind::Directional {
                direction: direction.try_normalize()?,
            }
        }
        other => {
            let local_location = vec3("location", Vec3::ZERO);
            let to_local = Affine3A::from_mat4(world).inverse();
            if !to_local.is_finite() {
                return None;
            }
            let spot = (other == "SpotLight").then(|| Spot {
                direction: vec3("direction", Vec3::NEG_Z)
                    .try_normalize()
                    .unwrap_or(Vec3::NEG_Z),
                beam_width: f32_field("beamWidth", std::f32::consts::FRAC_PI_2),
                cut_off_angle: f32_field("cutOffAngle", std::f32::consts::FRAC_PI_4),
            });
            Kind::Positional {
                location: world.transform_point3(local_location),
                to_local,
                local_location,
                radius: f32_field("radius", 100.0),
                attenuation: vec3("attenuation", Vec3::X),
                spot,
            }
        }
    };
    Some(Light {
        kind,
        color,
        intensity: f32_field("intensity", 1.0).clamp(0.0, 1.0),
        ambient_intensity: f32_field("ambientIntensity", 0.0).clamp(0.0, 1.0),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(radius: f32, attenuation: Vec3, spot: Option<Spot>, scale: f32) -> Light {
        let world = Mat4::from_scale(Vec3::splat(scale));
        Light {
            kind: Kind::Positional {
                location: Vec3::ZERO,
                to_local: Affine3A::from_mat4(world).inverse(),
                local_location: Vec3::ZERO,
                radius,
                attenuation,
                spot,
            },
            color: Vec3::ONE,
            intensity: 1.0,
            ambient_intensity: 0.0,
        }
    }

    #[test]
    fn radius_and_attenuation_are_in_the_lights_coordinates() {
        let light = point(10.0, Vec3::new(0.0, 1.0, 0.0), None, 2.0);
        // 8 world units away is 4 light units: att = 1 / max(4, 1).
        let (l, f) = light.reach(Vec3::new(8.0, 0.0, 0.0)).unwrap();
        assert!((f - 0.25).abs() < 1e-6);
        assert!((l - Vec3::NEG_X).length() < 1e-6);
        assert!(light.reach(Vec3::new(21.0, 0.0, 0.0)).is_none());
        // Attenuation 0 0 0 behaves like 1 0 0.
        let flat = point(10.0, Vec3::ZERO, None, 1.0);
        assert_eq!(flat.reach(Vec3::new(3.0, 0.0, 0.0)).unwrap().1, 1.0);
    }

    #[test]
    fn spot_cone_table_4_7() {
        let spot = Spot {
            direction: Vec3::NEG_Z,
            beam_width: 0.2,
            cut_off_angle: 0.4,
        };
        let light = point(100.0, Vec3::X, Some(spot), 1.0);
        let at = |angle: f32| light.reach(Vec3::new(angle.sin(), 0.0, -angle.cos()));
        assert_eq!(at(0.1).unwrap().1, 1.0);
        assert!((at(0.3).unwrap().1 - 0.5).abs() < 1e-3);
        assert!(at(0.5).is_none());
        // beamWidth larger than cutOffAngle is the cut-off angle: a hard edge.
        let wide = Spot {
            beam_width: 1.0,
            ..spot
        };
        let light = point(100.0, Vec3::X, Some(wide), 1.0);
        assert_eq!(
            light
                .reach(Vec3::new(0.35f32.sin(), 0.0, -0.35f32.cos()))
                .unwrap()
                .1,
            1.0
        );
    }
}
