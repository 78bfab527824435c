//! Background (6.5, geometry.md 10.4): a sky sphere and a ground hemisphere at infinity,
//! centred on the viewer, coloured by angle, and in front of them a cube of six panorama
//! images (their alpha lets the sky show); only the rotation of the node's ancestors applies.
//! Fog never touches it.

use crate::texture::{Texture, Textures};
use crate::warning;
use glam::{Mat4, Quat, Vec3};
use vrml_parser::Code;
use vrml_runtime::{Diagnostic, FieldValue, Node};

/// A colour gradient by angle: knots `(angle, colour)` with non-decreasing angles.
#[derive(Clone, Debug, Default, PartialEq)]
struct Gradient {
    knots: Vec<(f32, Vec3)>,
}

impl Gradient {
    /// The colour at `angle`: linear between knots, the last colour past the last knot.
    fn at(&self, angle: f32) -> Vec3 {
        let knots = &self.knots;
        let i = knots.partition_point(|&(a, _)| a <= angle);
        match i {
            0 => knots[0].1,
            i if i == knots.len() => knots[i - 1].1,
            i => {
                let (a0, c0) = knots[i - 1];
                let (a1, c1) = knots[i];
                let t = if a1 > a0 {
                    (angle - a0) / (a1 - a0)
                } else {
                    1.0
                };
                c0.lerp(c1, t)
            }
        }
    }

    fn last_angle(&self) -> f32 {
        self.knots.last().map_or(0.0, |k| k.0)
    }
}

/// The bound Background, ready to colour rays.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Background {
    /// World to the Background's own frame (its ancestors' rotation only).
    to_local: Quat,
    sky: Gradient,
    /// Empty: no ground.
    ground: Gradient,
    /// The panorama faces, in the order of [`FACES`]; `None` where there is no image.
    panorama: [Option<Texture>; 6],
}

/// A 1 x 1 opaque texture of `color` (components in [0, 1]).
fn one_colour(color: [f32; 3]) -> Texture {
    let byte = |c: f32| (c.clamp(0.0, 1.0) * 255.0).round() as u8;
    Texture {
        width: 1,
        height: 1,
        components: 3,
        texels: vec![[byte(color[0]), byte(color[1]), byte(color[2]), 255]],
        repeat_s: false,
        repeat_t: false,
    }
}

/// The panorama fields, in the order of the cube faces: -Z, +Z, -X, +X, +Y, -Y.
const FACES: [&str; 6] = [
    "frontUrl",
    "backUrl",
    "leftUrl",
    "rightUrl",
    "topUrl",
    "bottomUrl",
];

impl Background {
    /// A uniform sky of one colour (the spec's default Background is black).
    pub fn uniform(color: Vec3) -> Background {
        Background {
            to_local: Quat::IDENTITY,
            sky: Gradient {
                knots: vec![(0.0, color)],
            },
            ground: Gradient::default(),
            panorama: Default::default(),
        }
    }

    /// The Background node placed by `world`, its images read through `textures` relative to
    /// `location`; a face whose image cannot be read is `missing`'s colour, or empty.
    pub fn from_node(
        node: &Node,
        world: Mat4,
        (textures, location): (&Textures, &str),
        missing: Option<[f32; 3]>,
        warnings: &mut Vec<Diagnostic>,
    ) -> Background {
        let (_, rotation, _) = world.to_scale_rotation_translation();
        let to_local = if rotation.is_finite() {
            rotation.inverse()
        } else {
            Quat::IDENTITY
        };
        let sky = gradient(node, "skyColor", "skyAngle", std::f32::consts::PI, warnings).unwrap_or(
            Gradient {
                knots: vec![(0.0, Vec3::ZERO)],
            },
        );
        let ground = gradient(
            node,
            "groundColor",
            "groundAngle",
            std::f32::consts::FRAC_PI_2,
            warnings,
        )
        .unwrap_or_default();
        let panorama = FACES.map(|field| {
            let urls = node
                .field(field)
                .and_then(FieldValue::as_str_slice)
                .unwrap_or(&[]);
            if urls.is_empty() {
                return None;
            }
            let what = format!("Background {field}");
            let mut report =
                |n: &Node, message: String| warnings.push(warning(Code::Texture, n, message));
            let instead = if missing.is_some() {
                "that side of the panorama is painted in one colour"
            } else {
                "that side of the panorama is left empty"
            };
            let read = textures.image(node, (urls, location), (&what, instead), &mut report);
            let mut image = read.or_else(|| missing.map(one_colour))?;
            // Each image covers its face exactly once (geometry.md 10.4).
            image.repeat_s = false;
            image.repeat_t = false;
            Some(image)
        });
        Background {
            to_local,
            sky,
            ground,
            panorama,
        }
    }

    /// The colour of every direction, when the sky is one colour and there is no ground and
    /// no panorama.
    pub fn uniform_color(&self) -> Option<Vec3> {
        let plain = self.ground.knots.is_empty() && self.panorama.iter().all(Option::is_none);
        (self.sky.knots.len() == 1 && plain).then(|| self.sky.knots[0].1)
    }

    /// The colour seen along world direction `dir` (any length).
    pub fn color(&self, dir: Vec3) -> Vec3 {
        let d = (self.to_local * dir).normalize_or_zero();
        let behind = self.gradient(d);
        match self.panorama_at(d) {
            Some(image) => behind.lerp(image.truncate(), image.w),
            None => behind,
        }
    }

    /// The panorama's colour and alpha along unit direction `d`, if that face has an image.
    /// Each image is seen upright from the cube's centre (the table of geometry.md 10.4).
    fn panorama_at(&self, d: Vec3) -> Option<glam::Vec4> {
        let a = d.abs();
        let (face, s, t) = if a.z >= a.x && a.z >= a.y {
            if d.z < 0.0 {
                (0, d.x / a.z, d.y / a.z)
            } else {
                (1, -d.x / a.z, d.y / a.z)
            }
        } else if a.x >= a.y {
            if d.x < 0.0 {
                (2, -d.z / a.x, d.y / a.x)
            } else {
                (3, d.z / a.x, d.y / a.x)
            }
        } else if d.y > 0.0 {
            (4, d.x / a.y, d.z / a.y)
        } else {
            (5, d.x / a.y, -d.z / a.y)
        };
        let image = self.panorama[face].as_ref()?;
        Some(image.sample(glam::Vec2::new(0.5 + 0.5 * s, 0.5 + 0.5 * t)))
    }

    /// The sky and ground colour along unit direction `d`.
    fn gradient(&self, d: Vec3) -> Vec3 {
        let from_zenith = d.y.clamp(-1.0, 1.0).acos();
        if !self.ground.knots.is_empty() {
            let from_nadir = std::f32::consts::PI - from_zenith;
            // Past the last groundAngle there is no ground and the sky shows (6.5): a single
            // ground colour without angles is the nadir alone (view3dscene agrees; X_ITE fills
            // the hemisphere, geometry.md D9).
            let reach = self.ground.last_angle();
            if from_nadir <= reach {
                return self.ground.at(from_nadir);
            }
        }
        self.sky.at(from_zenith)
    }
}

/// The knots of a colour list and its angle list: `(0, colors[0])`, then `(angles[k],
/// colors[k + 1])`. There must be one more colour than angles (6.5); otherwise the extra
/// entries are dropped with a warning. `None` when there is no colour.
fn gradient(
    node: &Node,
    colors: &str,
    angles: &str,
    max_angle: f32,
    warnings: &mut Vec<Diagnostic>,
) -> Option<Gradient> {
    let c = node
        .field(colors)
        .and_then(FieldValue::as_color_slice)
        .unwrap_or(&[]);
    let a = node
        .field(angles)
        .and_then(FieldValue::as_f32_slice)
        .unwrap_or(&[]);
    if c.is_empty() {
        return None;
    }
    if c.len() != a.len() + 1 {
        warnings.push(warning(
            Code::BadValue,
            node,
            format!(
                "Background {colors} has {} colours and {angles} {} angles; there must be one more colour than angles (6.5), the extra ones are ignored",
                c.len(),
                a.len()
            ),
        ));
    }
    let mut knots = vec![(0.0, Vec3::from(c[0]))];
    let mut last = 0.0f32;
    for (&angle, &color) in a.iter().zip(&c[1..]) {
        // Angles must not decrease and stay in range; a bad one is held at the previous.
        let angle = if angle.is_finite() {
            angle.clamp(last, max_angle)
        } else {
            last
        };
        last = angle;
        knots.push((angle, Vec3::from(color)));
    }
    Some(Gradient { knots })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gradient_is_linear_between_knots_and_constant_past_the_last() {
        let g = Gradient {
            knots: vec![(0.0, Vec3::ZERO), (1.0, Vec3::ONE)],
        };
        assert_eq!(g.at(0.5), Vec3::splat(0.5));
        assert_eq!(g.at(2.0), Vec3::ONE);
        let single = Gradient {
            knots: vec![(0.0, Vec3::X)],
        };
        assert_eq!(single.at(1.0), Vec3::X);
    }

    #[test]
    fn ground_stops_at_its_last_angle_and_the_sky_shows_below_the_horizon() {
        let bg = Background {
            panorama: Default::default(),
            to_local: Quat::IDENTITY,
            sky: Gradient {
                knots: vec![(0.0, Vec3::Z)],
            },
            ground: Gradient {
                knots: vec![(0.0, Vec3::X), (0.5, Vec3::Y)],
            },
        };
        assert_eq!(bg.color(Vec3::NEG_Y), Vec3::X);
        assert_eq!(bg.color(Vec3::Y), Vec3::Z);
        // 0.8 rad from the nadir: past the last groundAngle, so sky.
        let dir = Vec3::new(0.8f32.sin(), -0.8f32.cos(), 0.0);
        assert_eq!(bg.color(dir), Vec3::Z);
    }
}
