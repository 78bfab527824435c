//! From the geometry crate's tessellation (meshes in their nodes' coordinates, one instance
//! per place of a Shape, inlined worlds included once `vrml_runtime::inline` has grafted them)
//! to what the rasterizer draws: every instance in world space, with its look (Material,
//! decoded texture, TextureTransform) and the DirectionalLights in its scope.

use crate::draw::{DrawList, Lines, Look, Material, Mesh, Points};
use crate::light::SceneLights;
use crate::text::{TextGlyphs, TextureFonts};
use crate::texture::Textures;
use crate::{Camera, Options, billboard};
use glam::{Affine2, Mat3, Vec2, Vec3};
use std::borrow::Cow;
use std::collections::HashMap;
use vrml_geometry::{Primitives, Tessellation};
use vrml_parser::Code;
use vrml_runtime::{Diagnostic, Scene};

/// The draw list of `tessellation`, textures decoded through `textures`; with a `camera`, the
/// Shapes below Billboards turned toward it (`billboard`).
pub(crate) fn gather(
    (scene, tessellation): (&Scene, &Tessellation),
    camera: Option<&Camera>,
    options: &Options,
    lights: &SceneLights,
    textures: &mut Textures,
    warnings: &mut Vec<Diagnostic>,
) -> DrawList {
    let mut draw = DrawList::default();
    // Look 0 is the Shape without Appearance: unlit white (Table 4.5).
    draw.looks.push(Look::default());
    let mut report = |node: &vrml_runtime::Node, message: String| {
        warnings.push(crate::warning(Code::Texture, node, message));
    };
    let looks: Vec<usize> = tessellation
        .appearances
        .iter()
        .map(|a| {
            let texture = a
                .texture
                .as_ref()
                .and_then(|t| textures.get(scene, t, options, &mut report));
            draw.looks.push(look(a, texture));
            draw.looks.len() - 1
        })
        .collect();
    let mut scopes: HashMap<Vec<u32>, usize> = HashMap::new();
    let mut fonts = TextureFonts::default();
    // The look of texture-font Text: its Shape's look with the glyph atlas, by (look, atlas).
    let mut glyph_looks: HashMap<(usize, usize), usize> = HashMap::new();
    for instance in &tessellation.instances {
        let mesh = &tessellation.meshes[instance.mesh.index()];
        let look = instance.appearance.map_or(0, |a| looks[a.index()]);
        let world = match camera {
            Some(camera) if billboard::under_billboard(scene, &instance.path) => {
                billboard::world(scene, &instance.path, camera)
            }
            _ => instance.world,
        };
        let to_world = |points: &[[f32; 3]]| -> Vec<Vec3> {
            points
                .iter()
                .map(|&p| world.transform_point3(Vec3::from(p)))
                .collect()
        };
        let colors: Vec<Vec3> = mesh.colors.iter().map(|&c| Vec3::from(c)).collect();
        match &mesh.primitives {
            Primitives::Triangles(triangles) => {
                let in_scope = lights.scope(&instance.path);
                let next = scopes.len();
                let scope = *scopes.entry(in_scope).or_insert(next);
                let glyphs = match options.text {
                    TextGlyphs::TextureFont { pixels }
                        if scene.node(mesh.node).type_name() == "Text" =>
                    {
                        Some(fonts.get(scene, mesh.node, pixels, textures))
                    }
                    _ => None,
                };
                // Texture-font Text: its quads and atlas instead of the outline triangles.
                let (positions, normals, tex_coords, triangles, look) = match glyphs {
                    Some((quads, atlas)) => {
                        let look = *glyph_looks.entry((look, atlas)).or_insert_with(|| {
                            let with_atlas = Look {
                                texture: Some(atlas),
                                texture_transform: Affine2::IDENTITY,
                                ..draw.looks[look].clone()
                            };
                            draw.looks.push(with_atlas);
                            draw.looks.len() - 1
                        });
                        let triangles: Vec<[u32; 3]> = quads
                            .indices
                            .chunks_exact(3)
                            .map(|t| [t[0], t[1], t[2]])
                            .collect();
                        (
                            to_world(&quads.positions),
                            &quads.normals,
                            &quads.tex_coords,
                            Cow::Owned(triangles),
                            look,
                        )
                    }
                    None => (
                        to_world(&mesh.positions),
                        &mesh.normals,
                        &mesh.tex_coords,
                        Cow::Borrowed(triangles),
                        look,
                    ),
                };
                let normal_matrix = Mat3::from_mat4(world).inverse().transpose();
                let normals = normals
                    .iter()
                    .map(|&n| (normal_matrix * Vec3::from(n)).normalize_or_zero())
                    .collect();
                // A mirroring transform turns the winding around; undo it so that triangles
                // stay counterclockwise seen from the front (geometry.md 1.2).
                let triangles = if Mat3::from_mat4(world).determinant() < 0.0 {
                    triangles.iter().map(|&[a, b, c]| [a, c, b]).collect()
                } else {
                    triangles.into_owned()
                };
                draw.meshes.push(Mesh {
                    positions,
                    normals,
                    colors,
                    tex_coords: tex_coords.iter().map(|&t| Vec2::from(t)).collect(),
                    triangles,
                    solid: mesh.solid,
                    look,
                    scope,
                });
            }
            Primitives::Lines(segments) => draw.lines.push(Lines {
                positions: to_world(&mesh.positions),
                colors,
                segments: segments.clone(),
                look,
            }),
            Primitives::Points => draw.points.push(Points {
                positions: to_world(&mesh.positions),
                colors,
                look,
            }),
        }
    }
    draw.scopes = vec![Vec::new(); scopes.len()];
    for (lights, index) in scopes {
        draw.scopes[index] = lights;
    }
    draw.textures = std::mem::take(&mut textures.list)
        .into_iter()
        .map(crate::texture::Mipmapped::new)
        .collect();
    draw
}

/// An Appearance as the renderer reads it.
fn look(a: &vrml_geometry::Appearance, texture: Option<usize>) -> Look {
    Look {
        material: a.material.map(|m| Material {
            diffuse: m.diffuse_color.into(),
            ambient_intensity: m.ambient_intensity,
            specular: m.specular_color.into(),
            emissive: m.emissive_color.into(),
            shininess: m.shininess,
            transparency: m.transparency,
        }),
        texture,
        texture_transform: a
            .texture_transform
            .map_or(Affine2::IDENTITY, |t| Affine2::from_mat3(t.matrix())),
    }
}
