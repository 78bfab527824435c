//! What the rasterizer draws: world-space triangles, segments and points with their looks
//! (Appearance resolved: Material, texture, TextureTransform), gathered from the scene's
//! geometry before any pixel is touched.

use crate::texture::Mipmapped;
use glam::{Affine2, Vec2, Vec3};

/// Material (6.27) as the lighting model reads it (4.14).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Material {
    pub diffuse: Vec3,
    pub ambient_intensity: f32,
    pub specular: Vec3,
    pub emissive: Vec3,
    pub shininess: f32,
    pub transparency: f32,
}

impl Default for Material {
    /// The spec's defaults (6.27).
    fn default() -> Self {
        Material {
            diffuse: Vec3::splat(0.8),
            ambient_intensity: 0.2,
            specular: Vec3::ZERO,
            emissive: Vec3::ZERO,
            shininess: 0.2,
            transparency: 0.0,
        }
    }
}

/// A shape's Appearance: lit when it has a Material (4.14.2, 6.41).
#[derive(Clone, Debug, Default)]
pub(crate) struct Look {
    pub material: Option<Material>,
    /// Index into [`DrawList::textures`].
    pub texture: Option<usize>,
    /// TextureTransform (6.49) as a matrix on (s, t).
    pub texture_transform: Affine2,
}

/// Triangles of one shape in one place, in world space. Triangles are wound counterclockwise
/// as seen from the side their normals point to (the geometry applied `ccw`).
#[derive(Clone, Debug, Default)]
pub(crate) struct Mesh {
    pub positions: Vec<Vec3>,
    /// One per position, unit length, world space.
    pub normals: Vec<Vec3>,
    /// One per position, or empty when the geometry has no Color.
    pub colors: Vec<Vec3>,
    /// One per position, or empty (untextured, or nothing to map).
    pub tex_coords: Vec<Vec2>,
    pub triangles: Vec<[u32; 3]>,
    /// Back faces may be culled; otherwise they are lit from behind (4.6.3.4).
    pub solid: bool,
    /// Index into [`DrawList::looks`].
    pub look: usize,
    /// Index into [`DrawList::scopes`]: the DirectionalLights that reach this shape.
    pub scope: usize,
}

/// Line segments of an IndexedLineSet in one place (6.24): unlit, never textured.
#[derive(Clone, Debug, Default)]
pub(crate) struct Lines {
    pub positions: Vec<Vec3>,
    /// One per position, or empty.
    pub colors: Vec<Vec3>,
    pub segments: Vec<[u32; 2]>,
    pub look: usize,
}

/// The points of a PointSet in one place (6.36): unlit, never textured.
#[derive(Clone, Debug, Default)]
pub(crate) struct Points {
    pub positions: Vec<Vec3>,
    /// One per position, or empty.
    pub colors: Vec<Vec3>,
    pub look: usize,
}

/// Everything to draw.
#[derive(Clone, Debug, Default)]
pub(crate) struct DrawList {
    pub meshes: Vec<Mesh>,
    pub lines: Vec<Lines>,
    pub points: Vec<Points>,
    pub looks: Vec<Look>,
    pub textures: Vec<Mipmapped>,
    /// For each scope, the indices into the light list of the DirectionalLights in it (the
    /// global lights, PointLight, SpotLight and the headlight, reach every lit shape).
    pub scopes: Vec<Vec<u32>>,
}

impl DrawList {
    /// The world bounding box of everything drawn, or `None` when there is nothing.
    pub fn bounds(&self) -> Option<(Vec3, Vec3)> {
        let mut min = Vec3::splat(f32::INFINITY);
        let mut max = Vec3::splat(f32::NEG_INFINITY);
        let positions = self
            .meshes
            .iter()
            .map(|m| &m.positions)
            .chain(self.lines.iter().map(|l| &l.positions))
            .chain(self.points.iter().map(|p| &p.positions));
        for list in positions {
            for &p in list {
                if p.is_finite() {
                    min = min.min(p);
                    max = max.max(p);
                }
            }
        }
        (min.x <= max.x).then_some((min, max))
    }
}
