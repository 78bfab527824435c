//! End-to-end checks of the rasterizer on hand-built draw lists.

use super::*;
use crate::draw::{DrawList, Lines, Look, Material, Mesh, Points};
use crate::light::{Light, SceneLights};
use glam::{Vec2, Vec3};

fn lit(diffuse: Vec3, transparency: f32) -> Look {
    Look {
        material: Some(Material {
            diffuse,
            transparency,
            ..Material::default()
        }),
        ..Look::default()
    }
}

/// A square of side 2 at height `z` facing +Z, centred on (cx, cy).
fn square(cx: f32, cy: f32, z: f32, look: usize) -> Mesh {
    let positions = vec![
        Vec3::new(cx - 1.0, cy - 1.0, z),
        Vec3::new(cx + 1.0, cy - 1.0, z),
        Vec3::new(cx + 1.0, cy + 1.0, z),
        Vec3::new(cx - 1.0, cy + 1.0, z),
    ];
    Mesh {
        normals: vec![Vec3::Z; 4],
        positions,
        colors: Vec::new(),
        tex_coords: vec![
            Vec2::new(0.0, 0.0),
            Vec2::new(1.0, 0.0),
            Vec2::new(1.0, 1.0),
            Vec2::new(0.0, 1.0),
        ],
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        solid: true,
        look,
        scope: 0,
    }
}

/// `mesh` turned by 0.5 radians about the Z axis.
fn turned(mut mesh: Mesh) -> Mesh {
    let q = glam::Quat::from_rotation_z(0.5);
    for p in &mut mesh.positions {
        *p = q * *p;
    }
    mesh
}

fn headlight() -> SceneLights {
    SceneLights {
        lights: vec![Light::headlight(Vec3::NEG_Z)],
        global: vec![0],
        ..SceneLights::default()
    }
}

fn picture(draw: &DrawList, lights: &SceneLights, options: &Options) -> Image {
    let scene = vrml_runtime::Scene::default();
    let camera = options.camera.unwrap_or_default();
    let mut warnings = Vec::new();
    let image = render_list(
        &scene,
        &bind::Bound::default(),
        &texture::Textures::new(None, 0),
        draw,
        lights,
        camera,
        options,
        &mut warnings,
    )
    .unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
    image
}

fn small() -> Options<'static> {
    Options {
        width: 64,
        height: 48,
        samples: 1,
        threads: 1,
        ..Options::default()
    }
}

#[test]
fn a_lit_square_facing_the_headlight_has_its_diffuse_colour_on_black() {
    let draw = DrawList {
        meshes: vec![square(0.0, 0.0, 0.0, 0)],
        looks: vec![lit(Vec3::new(1.0, 0.5, 0.0), 0.0)],
        scopes: vec![Vec::new()],
        ..DrawList::default()
    };
    let image = picture(&draw, &headlight(), &small());
    assert_eq!(image.pixel(32, 24), [255, 128, 0]);
    assert_eq!(image.pixel(0, 0), [0, 0, 0]);
    // The square spans 2 units at distance 10 with a vertical field of view of π/4: its half
    // height is 1 / tan(π/8) / 10 of the half picture, 0.2414 * 24 = 5.8 pixels.
    let covered = (0..48).filter(|&y| image.pixel(32, y) != [0, 0, 0]).count();
    assert!((11..=12).contains(&covered), "{covered}");
}

#[test]
fn back_faces_of_solid_shapes_are_culled_and_two_sided_ones_lit_from_behind() {
    let mut mesh = square(0.0, 0.0, 0.0, 0);
    for t in &mut mesh.triangles {
        t.swap(1, 2);
    }
    let mut draw = DrawList {
        meshes: vec![mesh],
        looks: vec![lit(Vec3::ONE, 0.0)],
        scopes: vec![Vec::new()],
        ..DrawList::default()
    };
    assert_eq!(
        picture(&draw, &headlight(), &small()).pixel(32, 24),
        [0, 0, 0]
    );
    draw.meshes[0].solid = false;
    // The normals point at the viewer but the triangles face away: the back is lit with the
    // reversed normals, so the headlight does not reach it.
    assert_eq!(
        picture(&draw, &headlight(), &small()).pixel(32, 24),
        [0, 0, 0]
    );
    for n in &mut draw.meshes[0].normals {
        *n = -*n;
    }
    assert_eq!(
        picture(&draw, &headlight(), &small()).pixel(32, 24),
        [255, 255, 255]
    );
}

#[test]
fn the_nearer_surface_wins_and_transparent_ones_blend_back_to_front() {
    let draw = DrawList {
        meshes: vec![
            square(0.0, 0.0, 0.0, 0),
            square(0.5, 0.0, 1.0, 1),
            square(-0.5, 0.0, 2.0, 2),
        ],
        looks: vec![
            lit(Vec3::new(1.0, 0.0, 0.0), 0.0),
            lit(Vec3::new(0.0, 0.0, 1.0), 0.5),
            lit(Vec3::new(0.0, 1.0, 0.0), 0.5),
        ],
        scopes: vec![Vec::new()],
        ..DrawList::default()
    };
    let image = picture(&draw, &headlight(), &small());
    // Centre: red under blue under green, each half transparent: green over (blue over red).
    let [r, g, b] = image.pixel(32, 24);
    assert_eq!([r, g, b], [64, 128, 64]);
}

#[test]
fn the_same_picture_with_any_thread_count_and_supersampling_smooths_edges() {
    let draw = DrawList {
        meshes: vec![
            turned(square(0.3, 0.1, 0.0, 0)),
            square(-1.2, -0.7, -1.0, 1),
        ],
        looks: vec![lit(Vec3::ONE, 0.0), lit(Vec3::new(0.0, 1.0, 1.0), 0.3)],
        scopes: vec![Vec::new()],
        ..DrawList::default()
    };
    let one = picture(
        &draw,
        &headlight(),
        &Options {
            samples: 16,
            ..small()
        },
    );
    let many = picture(
        &draw,
        &headlight(),
        &Options {
            samples: 16,
            threads: 3,
            ..small()
        },
    );
    assert_eq!(one, many);
    let greys: std::collections::BTreeSet<u8> = one.rgb.chunks(3).map(|p| p[0]).collect();
    assert!(greys.len() > 5, "edges have in-between shades: {greys:?}");
}

#[test]
fn triangles_through_the_near_plane_are_clipped_not_dropped() {
    // A floor from behind the eye to far ahead, seen from 1 unit above it.
    let floor = Mesh {
        positions: vec![
            Vec3::new(-50.0, 0.0, 50.0),
            Vec3::new(50.0, 0.0, 50.0),
            Vec3::new(50.0, 0.0, -50.0),
            Vec3::new(-50.0, 0.0, -50.0),
        ],
        normals: vec![Vec3::Y; 4],
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        solid: true,
        ..Mesh::default()
    };
    let draw = DrawList {
        meshes: vec![floor],
        looks: vec![Look::default()],
        scopes: vec![Vec::new()],
        ..DrawList::default()
    };
    let camera = Camera {
        position: Vec3::new(0.0, 1.0, 0.0),
        ..Camera::default()
    };
    let options = Options {
        camera: Some(camera),
        ..small()
    };
    let image = picture(&draw, &headlight(), &options);
    // Unlit white below the horizon (row 24), black sky above.
    assert_eq!(image.pixel(0, 47), [255, 255, 255]);
    assert_eq!(image.pixel(63, 30), [255, 255, 255]);
    assert_eq!(image.pixel(32, 10), [0, 0, 0]);
}

#[test]
fn lines_and_points_are_unlit_in_their_colour_or_emissive() {
    let lines = Lines {
        positions: vec![Vec3::new(-3.0, 0.0, 0.0), Vec3::new(3.0, 0.0, 0.0)],
        colors: Vec::new(),
        segments: vec![[0, 1]],
        look: 0,
    };
    let points = Points {
        positions: vec![Vec3::new(0.0, 2.0, 0.0)],
        colors: vec![Vec3::new(0.0, 1.0, 0.0)],
        look: 0,
    };
    let mut emissive = lit(Vec3::ONE, 0.0);
    emissive.material.as_mut().unwrap().emissive = Vec3::new(1.0, 0.0, 0.0);
    let draw = DrawList {
        lines: vec![lines],
        points: vec![points],
        looks: vec![emissive],
        scopes: vec![Vec::new()],
        ..DrawList::default()
    };
    let options = Options {
        point_size: 3.0,
        ..small()
    };
    let image = picture(&draw, &SceneLights::default(), &options);
    // The line lies on the boundary between rows 23 and 24: one of them has it, 1 pixel wide.
    let red = |y| {
        (0..64)
            .filter(|&x| image.pixel(x, y) == [255, 0, 0])
            .count()
    };
    // From x = -3 to 3 at distance 10, tan(fovX / 2) = tan(π/8) * 64/48: pixels 14.6 to 49.4.
    assert_eq!(red(23) + red(24), 34);
    assert_eq!(
        (0..48).filter(|&y| image.pixel(20, y) != [0, 0, 0]).count(),
        1
    );
    // The point is 2 units up: 2 / (10 tan(π/8)) * 24 = 11.6 pixels above the centre.
    let green = (0..48)
        .filter(|&y| image.pixel(32, y) == [0, 255, 0])
        .count();
    assert_eq!(green, 3);
}

// Scene-level: the switches for view3dscene's pictures (`Options::near_plane`,
// `Options::missing_panorama`; the texture font's are in `text.rs`).

/// The resolved scene of a VRML97 text.
pub(crate) fn resolved(text: &str) -> Scene {
    let document = vrml_parser::parse(text).unwrap();
    vrml_runtime::resolve(&document, &Default::default())
        .unwrap()
        .scene
}

#[test]
fn the_near_plane_is_a_share_of_the_avatar_size() {
    // A heads-up square 0.08 in front of the eye, avatarSize 0.15 (FreeWRL's Nancy): the
    // spec's half (0.075) keeps it, view3dscene's 0.6 (0.09) cuts it.
    let scene = "#VRML V2.0 utf8
NavigationInfo { avatarSize [ 0.15, 1.6, 0.75 ] }
Viewpoint { position 0 0 0 }
Shape { appearance Appearance { material Material { emissiveColor 1 1 1 } }
  geometry IndexedFaceSet { coord Coordinate { point [ -0.01 -0.01 -0.08, 0.01 -0.01 -0.08,
    0.01 0.01 -0.08, -0.01 0.01 -0.08 ] } coordIndex [ 0 1 2 3 ] } }";
    let scene = resolved(scene);
    let centre = |near_plane| {
        let options = Options {
            width: 8,
            height: 8,
            samples: 1,
            near_plane,
            ..Options::default()
        };
        let rendered = render(&scene, &options).unwrap();
        (rendered.image.pixel(4, 4), rendered.camera.near)
    };
    assert_eq!(centre(0.5), ([255, 255, 255], 0.075));
    assert_eq!(centre(0.6).0, [0, 0, 0]);
    assert!((centre(0.6).1 - 0.09).abs() < 1e-6);
    assert_eq!(centre(f32::NAN).1, 0.075, "taken as 0.5");
}

#[test]
fn missing_panorama_faces_are_empty_or_one_colour() {
    let scene = "#VRML V2.0 utf8
Viewpoint { position 0 0 0 fieldOfView 0.5 }
Background { skyColor 0 0 1 frontUrl \"nowhere.png\" }";
    let scene = resolved(scene);
    let options = |missing| Options {
        width: 8,
        height: 8,
        samples: 1,
        missing_panorama: missing,
        ..Options::default()
    };
    let spec = render(&scene, &options(None)).unwrap();
    assert_eq!(spec.image.pixel(4, 4), [0, 0, 255], "the sky shows (6.5)");
    let white = render(&scene, &options(Some([1.0; 3]))).unwrap();
    assert_eq!(
        white.image.pixel(4, 4),
        [255, 255, 255],
        "view3dscene's white face"
    );
    assert_eq!(
        spec.warnings.len(),
        white.warnings.len(),
        "warned either way"
    );
    assert!(!white.warnings.is_empty());
}
