//! Materials: VRML97's Phong Material (6.27, lighting model 4.14.4) as glTF's
//! metallic-roughness, or `KHR_materials_unlit` where VRML draws unlit. The mapping, and why:
//!
//! | VRML97 | glTF | why |
//! |---|---|---|
//! | `diffuseColor` | `baseColorFactor` rgb | the colour under white light; 1 1 1 when a Color node or an RGB texture replaces it (Table 4.6) |
//! | `transparency` | `baseColorFactor` alpha = 1 − transparency, `alphaMode BLEND` when > 0; with a 2- or 4-component texture alpha 1 and BLEND (the texture's alpha replaces 1 − transparency, Tables 4.5, 4.6) | VRML blends |
//! | — | `metallicFactor` 0 | Phong materials are dielectric plastics: their highlight has the light's colour |
//! | `shininess`, `specularColor` | `roughnessFactor` = 1 − s × (1 − r), r = (2 / (n + 2))^¼, n = 128 × shininess, s = max(specularColor) | r is the Blinn-Phong exponent as a GGX roughness (α = √(2/(n+2)), roughness = √α); with VRML's default black specularColor there is no highlight at all, which roughness 1 comes closest to (metallic-roughness always has a 4 % Fresnel highlight) |
//! | `emissiveColor` | `emissiveFactor` | the same term |
//! | `ambientIntensity` | — | glTF has no ambient term (a viewer's environment light plays that part); not carried |
//! | no Material | `KHR_materials_unlit`, base colour white | 4.14.2: lights are ignored, the colour is white unless a Color node or texture gives it |
//! | `solid FALSE` | `doubleSided` | both sides are drawn and lit |
//! | IndexedLineSet, PointSet | unlit, base colour = `emissiveColor` (or the Color node's) | 6.24, 6.36: lines and points are not lit |

use super::document::{Builder, MaterialKey, def_name};
use gltf_json as json;
use json::material::{AlphaMode, EmissiveFactor, PbrBaseColorFactor, StrengthFactor};
use json::validation::Checked::Valid;
use vrml_geometry::Material;

/// The roughness for a VRML Material (see the table above).
pub fn roughness(m: &Material) -> f32 {
    let n = 128.0 * unit(m.shininess);
    let r = (2.0 / (n + 2.0)).powf(0.25);
    let s = m.specular_color.iter().fold(0.0f32, |a, &b| a.max(unit(b)));
    (1.0 - s * (1.0 - r)).clamp(0.0, 1.0)
}

fn unit(x: f32) -> f32 {
    if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) }
}

impl Builder<'_> {
    /// The glTF material for `key`, made once.
    pub fn material(&mut self, key: MaterialKey) -> json::Index<json::Material> {
        if let Some(&m) = self.materials.get(&key) {
            return m;
        }
        let appearance = key
            .appearance
            .map(|a| &self.tessellation.appearances[a.index()]);
        let material = appearance.and_then(|a| a.material);
        let textured = match key.appearance {
            Some(a) if !key.unlit_lines => self.look(a).texture,
            _ => None,
        };
        let alpha_texture = textured.is_some_and(|t| matches!(t.components, 2 | 4));
        // Tables 4.5, 4.6: a texture with alpha gives the opacity alone (transparency unused).
        let opacity = match material {
            Some(m) if !alpha_texture => 1.0 - unit(m.transparency),
            _ => 1.0,
        };
        let white = [1.0, 1.0, 1.0];
        let rgb = match (material, key.unlit_lines) {
            _ if key.colors => white,
            (Some(m), true) => m.emissive_color,
            (Some(m), false) if textured.is_none_or(|t| t.components < 3) => m.diffuse_color,
            _ => white,
        };
        let unlit = key.unlit_lines || material.is_none();
        let base_color_texture = textured.map(|t| {
            let extensions = t.transform.map(|e| json::extensions::texture::Info {
                texture_transform: Some(json::extensions::texture::TextureTransform {
                    offset: json::extensions::texture::TextureTransformOffset(e.offset),
                    rotation: json::extensions::texture::TextureTransformRotation(e.rotation),
                    scale: json::extensions::texture::TextureTransformScale(e.scale),
                    tex_coord: Some(0),
                    extras: Default::default(),
                }),
            });
            json::texture::Info {
                index: t.index,
                tex_coord: 0,
                extensions,
                extras: Default::default(),
            }
        });
        if base_color_texture
            .as_ref()
            .is_some_and(|i| i.extensions.is_some())
        {
            self.use_extension("KHR_texture_transform");
        }
        if unlit {
            self.use_extension("KHR_materials_unlit");
        }
        let name = material
            .and_then(|m| def_name(self.scene, m.node))
            .or_else(|| appearance.and_then(|a| def_name(self.scene, a.node)));
        let m = json::Material {
            alpha_mode: Valid(if opacity < 1.0 || alpha_texture {
                AlphaMode::Blend
            } else {
                AlphaMode::Opaque
            }),
            double_sided: key.double_sided && !key.unlit_lines,
            name,
            pbr_metallic_roughness: json::material::PbrMetallicRoughness {
                base_color_factor: PbrBaseColorFactor([
                    unit(rgb[0]),
                    unit(rgb[1]),
                    unit(rgb[2]),
                    opacity,
                ]),
                base_color_texture,
                metallic_factor: StrengthFactor(0.0),
                roughness_factor: StrengthFactor(match material {
                    Some(m) if !unlit => roughness(&m),
                    _ => 1.0,
                }),
                ..Default::default()
            },
            emissive_factor: EmissiveFactor(match material {
                Some(m) if !unlit => m.emissive_color.map(unit),
                _ => [0.0; 3],
            }),
            extensions: unlit.then_some(json::extensions::material::Material {
                unlit: Some(json::extensions::material::Unlit {}),
            }),
            ..Default::default()
        };
        let index = self.root.push(m);
        self.materials.insert(key, index);
        index
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shininess_and_specular_make_roughness() {
        let document = vrml_parser::parse("#VRML V2.0 utf8\nGroup {}").unwrap();
        let scene = vrml_runtime::resolve(&document, &Default::default())
            .unwrap()
            .scene;
        let m = |shininess: f32, specular: f32| Material {
            node: scene.roots()[0],
            ambient_intensity: 0.2,
            diffuse_color: [0.8; 3],
            emissive_color: [0.0; 3],
            shininess,
            specular_color: [specular; 3],
            transparency: 0.0,
        };
        // No highlight (VRML's default black specular): as rough as can be.
        assert_eq!(roughness(&m(0.2, 0.0)), 1.0);
        // White highlight: the Blinn-Phong exponent 128 × shininess.
        assert!((roughness(&m(1.0, 1.0)) - (2.0f32 / 130.0).powf(0.25)).abs() < 1e-6);
        assert!((roughness(&m(0.0, 1.0)) - 1.0).abs() < 1e-6);
        assert!(roughness(&m(0.5, 1.0)) < roughness(&m(0.1, 1.0)));
        assert!(roughness(&m(f32::NAN, f32::NAN)).is_finite());
    }
}
