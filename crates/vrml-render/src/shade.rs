//! The lighting model (4.14): how Material, Color and texture combine (Tables 4.5 and 4.6) and
//! the lighting equation (4.14.4), evaluated per sample (Phong shading, the spec's ideal).

use crate::draw::Look;
use crate::light::Light;
use crate::texture::Mipmapped;
use glam::{Vec2, Vec3};

/// How RGB and RGBA textures combine with Material.diffuseColor and Color.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum TextureMode {
    /// As the spec says (Tables 4.5, 4.6): an RGB(A) texture replaces the diffuse colour, and a
    /// texture's alpha replaces `1 - transparency`.
    #[default]
    Replace,
    /// As Castle Game Engine and X_ITE do (geometry.md D1, G6): an RGB(A) texture multiplies the
    /// diffuse colour (or Color), and its alpha multiplies `1 - transparency`.
    Modulate,
}

/// What one sample of a surface needs to be shaded.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Fragment {
    /// World position.
    pub position: Vec3,
    /// Unit normal, already turned toward the viewer on the back of a two-sided surface.
    pub normal: Vec3,
    /// Unit vector toward the eye.
    pub to_eye: Vec3,
    /// The interpolated Color, if the geometry has one.
    pub color: Option<Vec3>,
    /// Texture coordinates, if the geometry has them.
    pub tex_coord: Option<Vec2>,
    /// How the texture coordinates change from this sample to the next one right and below
    /// (the sample's footprint on the texture, which picks the mipmap level), if known.
    pub tex_step: Option<[Vec2; 2]>,
}

/// What the whole picture shares.
pub(crate) struct Shading<'a> {
    pub lights: &'a [Light],
    /// Lights that reach every lit shape.
    pub global: &'a [u32],
    pub textures: &'a [Mipmapped],
    pub texture_mode: TextureMode,
    /// Ambient light that every lit shape receives besides its lights' (0 in VRML97, which has
    /// no global ambient term; Castle uses 0.2).
    pub global_ambient: f32,
}

impl Shading<'_> {
    /// The colour and alpha of a surface sample, before fog. `scope` lists the DirectionalLights
    /// that reach it.
    pub fn shade(&self, look: &Look, scope: &[u32], f: &Fragment) -> (Vec3, f32) {
        let texel = match (look.texture, f.tex_coord) {
            (Some(t), Some(st)) => {
                let texture = &self.textures[t];
                let base = texture.base();
                let transform = look.texture_transform;
                let st = transform.transform_point2(st);
                let size = Vec2::new(base.width as f32, base.height as f32);
                let footprint = f.tex_step.map_or(0.0, |[dx, dy]| {
                    let across = |d: Vec2| (transform.transform_vector2(d) * size).length();
                    across(dx).max(across(dy))
                });
                Some((texture.sample(st, footprint), base.components))
            }
            (Some(t), None) => {
                let texture = &self.textures[t];
                Some((texture.sample(Vec2::ZERO, 0.0), texture.base().components))
            }
            (None, _) => None,
        };
        let Some(material) = &look.material else {
            // Unlit (Table 4.5): lights are ignored, the colour is white unless Color or the
            // texture change it.
            let base = f.color.unwrap_or(Vec3::ONE);
            return match texel {
                None => (base, 1.0),
                Some((t, 1)) => (base * t.x, 1.0),
                Some((t, 2)) => (base * t.x, t.w),
                Some((t, 3)) => (t.truncate(), 1.0),
                Some((t, _)) => (t.truncate(), t.w),
            };
        };
        let opacity = 1.0 - material.transparency.clamp(0.0, 1.0);
        let base = f.color.unwrap_or(material.diffuse);
        let modulate = self.texture_mode == TextureMode::Modulate;
        // Table 4.6: the diffuse factor OD and the alpha.
        let (diffuse, alpha) = match texel {
            None => (base, opacity),
            Some((t, 1)) => (base * t.x, opacity),
            Some((t, 2)) if modulate => (base * t.x, opacity * t.w),
            Some((t, 2)) => (base * t.x, t.w),
            Some((t, 3)) if modulate => (base * t.truncate(), opacity),
            Some((t, 3)) => (t.truncate(), opacity),
            Some((t, _)) if modulate => (base * t.truncate(), opacity * t.w),
            Some((t, _)) => (t.truncate(), t.w),
        };
        let mut sum =
            material.emissive + self.global_ambient * diffuse * material.ambient_intensity;
        let exponent = 128.0 * material.shininess.clamp(0.0, 1.0);
        let specular = material.specular;
        let has_specular = specular != Vec3::ZERO;
        for &i in self.global.iter().chain(scope) {
            let light = &self.lights[i as usize];
            let Some((l, factor)) = light.reach(f.position) else {
                continue;
            };
            let mut term = light.ambient_intensity * material.ambient_intensity * diffuse;
            let n_dot_l = f.normal.dot(l);
            if n_dot_l > 0.0 {
                term += light.intensity * n_dot_l * diffuse;
            }
            if has_specular {
                let h = (l + f.to_eye).normalize_or_zero();
                let n_dot_h = f.normal.dot(h).max(0.0);
                term += light.intensity * n_dot_h.powf(exponent) * specular;
            }
            sum += factor * light.color * term;
        }
        (sum.clamp(Vec3::ZERO, Vec3::ONE), alpha.clamp(0.0, 1.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::draw::Material;
    use crate::texture::Texture;

    fn fragment(normal: Vec3) -> Fragment {
        Fragment {
            position: Vec3::ZERO,
            normal,
            to_eye: Vec3::Z,
            color: None,
            tex_coord: None,
            tex_step: None,
        }
    }

    fn lit(material: Material) -> Look {
        Look {
            material: Some(material),
            ..Look::default()
        }
    }

    #[test]
    fn headlight_on_a_facing_surface_gives_the_diffuse_colour() {
        let lights = [Light::headlight(Vec3::NEG_Z)];
        let shading = Shading {
            lights: &lights,
            global: &[0],
            textures: &[],
            texture_mode: TextureMode::Replace,
            global_ambient: 0.0,
        };
        let (c, a) = shading.shade(&lit(Material::default()), &[], &fragment(Vec3::Z));
        assert!((c - Vec3::splat(0.8)).length() < 1e-6 && a == 1.0);
        // Turned away: no light at all (the headlight has no ambient part).
        let (c, _) = shading.shade(&lit(Material::default()), &[], &fragment(Vec3::X));
        assert_eq!(c, Vec3::ZERO);
        // Unlit: white whatever the lights.
        let (c, _) = shading.shade(&Look::default(), &[], &fragment(Vec3::X));
        assert_eq!(c, Vec3::ONE);
    }

    #[test]
    fn rgb_texture_replaces_or_modulates_the_diffuse_colour() {
        let texture = Texture {
            width: 1,
            height: 1,
            components: 3,
            texels: vec![[255, 0, 0, 255]],
            repeat_s: true,
            repeat_t: true,
        };
        let lights = [Light::headlight(Vec3::NEG_Z)];
        let textures = [Mipmapped::new(texture)];
        let mut shading = Shading {
            lights: &lights,
            global: &[0],
            textures: &textures,
            texture_mode: TextureMode::Replace,
            global_ambient: 0.0,
        };
        let look = Look {
            material: Some(Material::default()),
            texture: Some(0),
            ..Look::default()
        };
        let mut f = fragment(Vec3::Z);
        f.tex_coord = Some(Vec2::new(0.5, 0.5));
        assert_eq!(shading.shade(&look, &[], &f).0, Vec3::X);
        shading.texture_mode = TextureMode::Modulate;
        assert!((shading.shade(&look, &[], &f).0 - Vec3::new(0.8, 0.0, 0.0)).length() < 1e-6);
    }

    #[test]
    fn emissive_and_specular_add_and_clamp() {
        let lights = [Light::headlight(Vec3::NEG_Z)];
        let shading = Shading {
            lights: &lights,
            global: &[0],
            textures: &[],
            texture_mode: TextureMode::Replace,
            global_ambient: 0.0,
        };
        let material = Material {
            emissive: Vec3::new(0.5, 0.0, 0.0),
            specular: Vec3::ONE,
            ..Material::default()
        };
        let (c, _) = shading.shade(&lit(material), &[], &fragment(Vec3::Z));
        assert_eq!(c, Vec3::ONE);
    }
}
