//! The glTF writer on small scenes with exact expectations, read back from the `.glb`.

mod gltf_common;

use gltf_common::{Glb, convert, convert_at, read_glb};
use serde_json::json;
use vrml_export::gltf::Container;

const H: &str = "#VRML V2.0 utf8\n";

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-5
}

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap()
}

#[test]
fn the_hierarchy_is_kept_with_its_names_and_use_shares_the_mesh() {
    let g = convert(&format!(
        "{H}DEF Top Transform {{ translation 1 2 3 children [
           DEF Arm Transform {{ scale 2 2 2 children DEF Box1 Shape {{ geometry Box {{}} }} }}
           Transform {{ translation 5 0 0 children USE Arm }}
         ] }}"
    ));
    assert_eq!(g.roots().len(), 1);
    let top = g.roots()[0];
    assert_eq!(g.node(top)["name"], "Top");
    assert_eq!(g.node(top)["translation"], json!([1.0, 2.0, 3.0]));
    let kids = g.children(top);
    assert_eq!(kids.len(), 2);
    let arm1 = kids[0];
    assert_eq!(g.node(arm1)["name"], "Arm");
    assert_eq!(g.node(arm1)["scale"], json!([2.0, 2.0, 2.0]));
    let moved = kids[1];
    assert!(g.node(moved).get("name").is_none());
    assert_eq!(g.node(moved)["translation"], json!([5.0, 0.0, 0.0]));
    let arm2 = g.children(moved)[0];
    assert_ne!(
        arm1, arm2,
        "a glTF node has one parent: the USE is a new node"
    );
    assert_eq!(g.node(arm2)["name"], "Arm");
    let (b1, b2) = (g.children(arm1)[0], g.children(arm2)[0]);
    assert_eq!(g.node(b1)["name"], "Box1");
    assert_eq!(g.node(b2)["name"], "Box1");
    assert_eq!(
        g.node(b1)["mesh"],
        g.node(b2)["mesh"],
        "USE shares the mesh"
    );
    assert_eq!(g.count("meshes"), 1);
    let p = g.primitive(0);
    assert!(
        p.get("mode").is_none_or(|m| m == 4),
        "TRIANGLES, the default"
    );
    let pos = &g.json["accessors"][p["attributes"]["POSITION"].as_u64().unwrap() as usize];
    assert_eq!(pos["min"], json!([-1.0, -1.0, -1.0]));
    assert_eq!(pos["max"], json!([1.0, 1.0, 1.0]));
    let idx = &g.json["accessors"][p["indices"].as_u64().unwrap() as usize];
    assert_eq!(idx["count"], 36, "12 triangles");
    assert_eq!(idx["componentType"], 5123, "u16 indices for a small mesh");
    assert!(g.warnings.is_empty(), "{:?}", g.warnings);
}

/// The product of a node chain's TRS, applied to a point.
fn place(g: &Glb, chain: &[u64], p: glam::Vec3) -> glam::Vec3 {
    let mut m = glam::Mat4::IDENTITY;
    for &n in chain {
        let node = g.node(n);
        let v3 = |k: &str, d: [f32; 3]| {
            node.get(k).map_or(glam::Vec3::from(d), |v| {
                glam::Vec3::new(f(&v[0]) as f32, f(&v[1]) as f32, f(&v[2]) as f32)
            })
        };
        let r = node.get("rotation").map_or(glam::Quat::IDENTITY, |v| {
            glam::Quat::from_xyzw(
                f(&v[0]) as f32,
                f(&v[1]) as f32,
                f(&v[2]) as f32,
                f(&v[3]) as f32,
            )
        });
        assert!(node.get("matrix").is_none());
        m *= glam::Mat4::from_scale_rotation_translation(
            v3("scale", [1.0; 3]),
            r,
            v3("translation", [0.0; 3]),
        );
    }
    m.transform_point3(p)
}

#[test]
fn transforms_with_center_and_scale_orientation_place_points_as_vrml_does() {
    let text = format!(
        "{H}DEF A Transform {{ translation 1 0 0 rotation 0 0 1 0.5 center 0.5 0.5 0
            scale 2 1 1 children Shape {{ geometry Box {{}} }} }}
         DEF B Transform {{ translation 0 1 0 rotation 0 1 0 0.3 center 1 0 0 scale 3 1 0.5
            scaleOrientation 0 0 1 0.7 children Shape {{ geometry Box {{}} }} }}"
    );
    let g = convert(&text);
    let document = vrml_parser::parse(&text).unwrap();
    let scene = vrml_runtime::resolve(&document, &Default::default())
        .unwrap()
        .scene;
    for (root, def, nodes) in [(0usize, "A", 1usize), (1, "B", 3)] {
        let mut chain = vec![g.roots()[root]];
        assert_eq!(g.node(chain[0])["name"], def);
        while g.node(*chain.last().unwrap()).get("mesh").is_none() {
            let kids = g.children(*chain.last().unwrap());
            chain.push(kids[0]);
        }
        assert_eq!(chain.len() - 1, nodes, "{def}: TRS nodes");
        let local = vrml_runtime::local_matrix(scene.node(scene.find_def(def).unwrap())).unwrap();
        for p in [
            glam::Vec3::ZERO,
            glam::Vec3::X,
            glam::Vec3::new(0.3, -2.0, 1.5),
        ] {
            let want = local.transform_point3(p);
            let got = place(&g, &chain, p);
            assert!(
                (want - got).length() < 1e-5,
                "{def}: {p} -> {got}, VRML {want}"
            );
        }
    }
}

#[test]
fn phong_materials_become_metallic_roughness() {
    let g = convert(&format!(
        "{H}Shape {{ appearance Appearance {{ material DEF M Material {{ diffuseColor 1 0 0
            transparency 0.25 shininess 1 specularColor 1 1 1 emissiveColor 0 0 0.5 }} }}
            geometry Box {{}} }}
         Shape {{ appearance Appearance {{ material Material {{}} }}
            geometry IndexedFaceSet {{ solid FALSE coord Coordinate {{ point [0 0 0, 1 0 0, 0 1 0] }} coordIndex [0 1 2] }} }}
         Shape {{ geometry Sphere {{}} }}"
    ));
    assert_eq!(g.count("meshes"), 3);
    let red = g.material(0);
    assert_eq!(red["name"], "M");
    let pbr = &red["pbrMetallicRoughness"];
    assert_eq!(pbr["baseColorFactor"], json!([1.0, 0.0, 0.0, 0.75]));
    assert_eq!(red["alphaMode"], "BLEND");
    assert_eq!(pbr["metallicFactor"], 0.0);
    assert!(close(
        f(&pbr["roughnessFactor"]),
        (2.0f64 / 130.0).powf(0.25)
    ));
    assert_eq!(red["emissiveFactor"], json!([0.0, 0.0, 0.5]));
    assert!(red.get("doubleSided").is_none_or(|d| d == false));
    assert!(red.get("extensions").is_none());
    // The default Material: diffuse 0.8, black specular (roughness 1), opaque.
    let default = g.material(1);
    assert!(close(
        f(&default["pbrMetallicRoughness"]["baseColorFactor"][0]),
        0.8
    ));
    assert_eq!(default["pbrMetallicRoughness"]["roughnessFactor"], 1.0);
    assert!(default.get("alphaMode").is_none_or(|m| m == "OPAQUE"));
    assert_eq!(default["doubleSided"], true, "solid FALSE");
    // No Appearance: unlit white.
    let unlit = g.material(2);
    assert_eq!(unlit["extensions"]["KHR_materials_unlit"], json!({}));
    assert_eq!(
        unlit["pbrMetallicRoughness"]["baseColorFactor"],
        json!([1.0, 1.0, 1.0, 1.0])
    );
    assert!(
        g.json["extensionsUsed"]
            .as_array()
            .unwrap()
            .contains(&json!("KHR_materials_unlit"))
    );
}

#[test]
fn one_geometry_with_two_appearances_gives_two_meshes_sharing_accessors() {
    let g = convert(&format!(
        "{H}Shape {{ appearance Appearance {{ material Material {{ diffuseColor 1 0 0 }} }} geometry DEF G Box {{}} }}
         Shape {{ appearance Appearance {{ material Material {{ diffuseColor 0 0 1 }} }} geometry USE G }}"
    ));
    assert_eq!(g.count("meshes"), 2);
    assert_eq!(g.json["meshes"][0]["name"], "G");
    let (a, b) = (g.primitive(0), g.primitive(1));
    assert_eq!(a["attributes"], b["attributes"]);
    assert_eq!(a["indices"], b["indices"]);
    assert_ne!(a["material"], b["material"]);
    assert_eq!(g.count("accessors"), 3, "POSITION, NORMAL, indices, once");
}

#[test]
fn colours_per_vertex_are_color_0_and_replace_the_diffuse_colour() {
    let g = convert(&format!(
        "{H}Shape {{ appearance Appearance {{ material Material {{ diffuseColor 0 1 0 }} }}
           geometry IndexedFaceSet {{ coord Coordinate {{ point [0 0 0, 1 0 0, 0 1 0] }} coordIndex [0 1 2]
             color Color {{ color [1 0 0, 0 0 1, 1 1 1] }} }} }}"
    ));
    let p = g.primitive(0);
    let colors = g.floats(p["attributes"]["COLOR_0"].as_u64().unwrap());
    assert_eq!(colors.len(), 9);
    let mut seen: Vec<[i32; 3]> = colors
        .chunks(3)
        .map(|c| [c[0] as i32, c[1] as i32, c[2] as i32])
        .collect();
    seen.sort();
    assert_eq!(seen, vec![[0, 0, 1], [1, 0, 0], [1, 1, 1]]);
    assert_eq!(
        g.material(0)["pbrMetallicRoughness"]["baseColorFactor"],
        json!([1.0, 1.0, 1.0, 1.0])
    );
}

const QUAD: &str =
    "geometry IndexedFaceSet { coord Coordinate { point [0 0 0, 1 0 0, 1 1 0, 0 1 0] }
    coordIndex [0 1 2 3] texCoord TextureCoordinate { point [0 0, 1 0, 1 1, 0 1] } }";

#[test]
fn pixel_textures_are_embedded_as_png_top_row_first_with_v_down() {
    let g = convert(&format!(
        "{H}Shape {{ appearance Appearance {{ material Material {{}}
             texture DEF P PixelTexture {{ image 2 2 3 0xFF0000 0x00FF00 0x0000FF 0xFFFFFF repeatS FALSE }} }}
           {QUAD} }}"
    ));
    assert_eq!(g.count("images"), 1);
    let image = &g.json["images"][0];
    assert_eq!(image["mimeType"], "image/png");
    assert_eq!(image["name"], "P");
    let png = g.view(image["bufferView"].as_u64().unwrap());
    let mut reader = png::Decoder::new(std::io::Cursor::new(png))
        .read_info()
        .unwrap();
    let mut pixels = vec![0; reader.output_buffer_size().unwrap()];
    let frame = reader.next_frame(&mut pixels).unwrap();
    assert_eq!((frame.width, frame.height), (2, 2));
    // SFImage is bottom row first: its second row (blue, white) is the PNG's first.
    assert_eq!(
        &pixels[..12],
        &[0, 0, 255, 255, 255, 255, 255, 0, 0, 0, 255, 0]
    );
    let sampler = &g.json["samplers"][g.json["textures"][0]["sampler"].as_u64().unwrap() as usize];
    assert_eq!(sampler["wrapS"], 33071, "repeatS FALSE clamps");
    assert_eq!(sampler["wrapT"], 10497, "repeatT TRUE repeats");
    let m = g.material(0);
    assert_eq!(m["pbrMetallicRoughness"]["baseColorTexture"]["index"], 0);
    // An RGB texture replaces the diffuse colour (Table 4.5).
    assert_eq!(
        m["pbrMetallicRoughness"]["baseColorFactor"],
        json!([1.0, 1.0, 1.0, 1.0])
    );
    // Texture coordinates: each (s, t) as (s, 1 - t), beside its position.
    let p = g.primitive(0);
    let uv = g.floats(p["attributes"]["TEXCOORD_0"].as_u64().unwrap());
    let xyz = g.floats(p["attributes"]["POSITION"].as_u64().unwrap());
    assert_eq!(uv.len() / 2, xyz.len() / 3);
    for (uv, xyz) in uv.chunks(2).zip(xyz.chunks(3)) {
        assert_eq!(uv, [xyz[0], 1.0 - xyz[1]], "the quad's s = x, t = y");
    }
}

/// A PNG file's bytes.
fn png_file(w: u32, h: u32) -> Vec<u8> {
    let mut out = Vec::new();
    let mut e = png::Encoder::new(&mut out, w, h);
    e.set_color(png::ColorType::Rgb);
    let mut writer = e.write_header().unwrap();
    writer
        .write_image_data(&vec![200; (w * h * 3) as usize])
        .unwrap();
    writer.finish().unwrap();
    out
}

#[test]
fn image_files_come_through_the_loader_and_are_embedded_as_they_are() {
    let dir = tempfile::tempdir().unwrap();
    let png = png_file(3, 2);
    std::fs::create_dir(dir.path().join("tex")).unwrap();
    std::fs::write(dir.path().join("tex/wood.png"), &png).unwrap();
    std::fs::write(dir.path().join("tex/notes.txt"), "not an image").unwrap();
    let wrl = dir.path().join("scene.wrl");
    let text = format!(
        "{H}Shape {{ appearance Appearance {{ texture ImageTexture {{ url [\"missing.png\" \"tex/wood.png\"] }} }} {QUAD} }}
         Transform {{ translation 2 0 0 children Shape {{ appearance Appearance {{ texture DEF Bad ImageTexture {{ url \"tex/notes.txt\" }} }} {QUAD} }} }}"
    );
    std::fs::write(&wrl, &text).unwrap();
    let loader = vrml_runtime::FileLoader::new(dir.path().to_path_buf());
    let (bytes, warnings) = convert_at(
        &text,
        wrl.to_str().unwrap(),
        Some(&loader),
        Container::Binary,
    )
    .unwrap();
    let g = read_glb(bytes, warnings);
    assert_eq!(g.count("images"), 1);
    assert_eq!(g.json["images"][0]["mimeType"], "image/png");
    assert_eq!(
        g.view(g.json["images"][0]["bufferView"].as_u64().unwrap()),
        &png[..],
        "the file's bytes"
    );
    // The unreadable one: a warning naming the node and the field; that shape is untextured.
    assert_eq!(g.warnings.len(), 1, "{:?}", g.warnings);
    assert!(
        g.warnings[0].starts_with("ImageTexture \"Bad\": url:"),
        "{}",
        g.warnings[0]
    );
    assert!(
        g.warnings[0].contains("not a PNG, JPEG or GIF"),
        "{}",
        g.warnings[0]
    );
    assert_eq!(g.count("meshes"), 2);
    assert!(
        g.material(1)["pbrMetallicRoughness"]
            .get("baseColorTexture")
            .is_none()
    );
    assert!(g.primitive(1)["attributes"].get("TEXCOORD_0").is_none());
    // No loader: a warning, nothing embedded, the geometry still there.
    let (bytes, warnings) = convert_at(&text, "", None, Container::Binary).unwrap();
    let g = read_glb(bytes, warnings);
    assert_eq!(g.count("images"), 0);
    assert_eq!(g.count("meshes"), 2);
    assert!(
        g.warnings.iter().all(|w| w.contains("no loader")),
        "{:?}",
        g.warnings
    );
}

#[test]
fn texture_transforms_go_through_the_extension_or_are_baked() {
    let shape = |tt: &str| {
        format!(
            "Shape {{ appearance Appearance {{ texture PixelTexture {{ image 1 1 3 0xFF0000 }}
               textureTransform TextureTransform {{ {tt} }} }} {QUAD} }}"
        )
    };
    let g = convert(&format!("{H}{}", shape("translation 0.25 0.5")));
    let info = &g.material(0)["pbrMetallicRoughness"]["baseColorTexture"];
    let t = &info["extensions"]["KHR_texture_transform"];
    assert_eq!(
        t["offset"],
        json!([0.25, -0.5]),
        "VRML moves (s, t) by +T: v moves by -T.t"
    );
    assert_eq!(t["rotation"], 0.0);
    assert_eq!(t["scale"], json!([1.0, 1.0]));
    assert!(
        g.json["extensionsUsed"]
            .as_array()
            .unwrap()
            .contains(&json!("KHR_texture_transform"))
    );

    // A rotation with a non-uniform scale: VRML scales after rotating, the extension before.
    let text = format!("{H}{}", shape("rotation 0.7 scale 2 0.5 center 0.5 0.5"));
    let g = convert(&text);
    let info = &g.material(0)["pbrMetallicRoughness"]["baseColorTexture"];
    assert!(info.get("extensions").is_none());
    let uv = g.floats(g.primitive(0)["attributes"]["TEXCOORD_0"].as_u64().unwrap());
    let xyz = g.floats(g.primitive(0)["attributes"]["POSITION"].as_u64().unwrap());
    let m = vrml_geometry::TextureTransform {
        node: {
            let d = vrml_parser::parse(&text).unwrap();
            vrml_runtime::resolve(&d, &Default::default())
                .unwrap()
                .scene
                .roots()[0]
        },
        center: [0.5, 0.5],
        rotation: 0.7,
        scale: [2.0, 0.5],
        translation: [0.0, 0.0],
    }
    .matrix();
    for (uv, xyz) in uv.chunks(2).zip(xyz.chunks(3)) {
        let st = m.transform_point2(glam::Vec2::new(xyz[0], xyz[1]));
        assert!(
            close(uv[0] as f64, st.x as f64) && close(uv[1] as f64, 1.0 - st.y as f64),
            "{uv:?} {st}"
        );
    }
}

#[test]
fn lines_and_points_are_unlit_primitives() {
    let g = convert(&format!(
        "{H}Shape {{ appearance Appearance {{ material Material {{ emissiveColor 1 0.5 0 }} }}
           geometry IndexedLineSet {{ coord Coordinate {{ point [0 0 0, 1 0 0, 1 1 0] }} coordIndex [0 1 2 -1] }} }}
         Shape {{ geometry PointSet {{ coord Coordinate {{ point [0 0 0, 0 0 1] }} color Color {{ color [1 0 0, 0 1 0] }} }} }}"
    ));
    let lines = g.primitive(0);
    assert_eq!(lines["mode"], 1);
    assert_eq!(
        g.json["accessors"][lines["indices"].as_u64().unwrap() as usize]["count"],
        4,
        "2 segments"
    );
    assert!(lines["attributes"].get("NORMAL").is_none());
    let m = g.material(0);
    assert_eq!(m["extensions"]["KHR_materials_unlit"], json!({}));
    assert_eq!(
        m["pbrMetallicRoughness"]["baseColorFactor"],
        json!([1.0, 0.5, 0.0, 1.0])
    );
    let points = g.primitive(1);
    assert_eq!(points["mode"], 0);
    assert!(points.get("indices").is_none());
    assert_eq!(
        g.floats(points["attributes"]["COLOR_0"].as_u64().unwrap()),
        vec![1.0, 0.0, 0.0, 0.0, 1.0, 0.0]
    );
    let pos = &g.json["accessors"][points["attributes"]["POSITION"].as_u64().unwrap() as usize];
    assert_eq!(pos["count"], 2);
    assert_eq!(pos["max"], json!([0.0, 0.0, 1.0]));
}

#[test]
fn viewpoints_are_cameras_in_their_place() {
    let g = convert(&format!(
        "{H}NavigationInfo {{ avatarSize [0.5 1.6 0.75] visibilityLimit 500 }}
         DEF Stand Transform {{ translation 0 1 0 children
           DEF Front Viewpoint {{ position 0 0 5 orientation 0 1 0 0.5 fieldOfView 0.6 description \"Front view\" }} }}"
    ));
    assert_eq!(g.count("cameras"), 1);
    let c = &g.json["cameras"][0];
    assert_eq!(c["type"], "perspective");
    assert_eq!(c["name"], "Front view");
    assert!(close(f(&c["perspective"]["yfov"]), 0.6));
    assert!(close(f(&c["perspective"]["znear"]), 0.25));
    assert!(close(f(&c["perspective"]["zfar"]), 500.0));
    assert!(c["perspective"].get("aspectRatio").is_none());
    let stand = g.roots()[0];
    assert_eq!(g.node(stand)["name"], "Stand");
    let cam = g.children(stand)[0];
    assert_eq!(g.node(cam)["name"], "Front");
    assert_eq!(g.node(cam)["camera"], 0);
    assert_eq!(g.node(cam)["translation"], json!([0.0, 0.0, 5.0]));
    let r = &g.node(cam)["rotation"];
    let (s, w) = (0.25f64.sin(), 0.25f64.cos());
    assert!(close(f(&r[1]), s) && close(f(&r[3]), w), "{r}");
}

#[test]
fn lights_go_through_khr_lights_punctual() {
    let g = convert(&format!(
        "{H}DirectionalLight {{ direction 0 -1 0 intensity 0.5 color 1 1 0 }}
         PointLight {{ location 1 2 3 radius 10 attenuation 0 0 1 }}
         SpotLight {{ location 0 5 0 direction 0 -1 0 beamWidth 0.3 cutOffAngle 0.5 }}
         PointLight {{ on FALSE }}"
    ));
    let lights = g.json["extensions"]["KHR_lights_punctual"]["lights"]
        .as_array()
        .unwrap();
    assert_eq!(lights.len(), 3, "the light that is off is left out");
    assert_eq!(lights[0]["type"], "directional");
    assert_eq!(lights[0]["intensity"], 0.5);
    assert_eq!(lights[0]["color"], json!([1.0, 1.0, 0.0]));
    assert_eq!(lights[1]["type"], "point");
    assert_eq!(lights[1]["range"], 10.0);
    assert_eq!(lights[2]["type"], "spot");
    assert!(close(f(&lights[2]["spot"]["innerConeAngle"]), 0.3));
    assert!(close(f(&lights[2]["spot"]["outerConeAngle"]), 0.5));
    assert_eq!(lights[2]["range"], 100.0, "the default radius");
    let roots = g.roots();
    assert_eq!(roots.len(), 3);
    // Each light shines down −Z of its node: the rotation turns −Z to `direction`.
    let r = &g.node(roots[0])["rotation"];
    let q = glam::Quat::from_xyzw(
        f(&r[0]) as f32,
        f(&r[1]) as f32,
        f(&r[2]) as f32,
        f(&r[3]) as f32,
    );
    assert!((q * glam::Vec3::NEG_Z - glam::Vec3::NEG_Y).length() < 1e-5);
    assert_eq!(g.node(roots[1])["translation"], json!([1.0, 2.0, 3.0]));
    assert_eq!(
        g.node(roots[1])["extensions"]["KHR_lights_punctual"]["light"],
        1
    );
    assert!(
        g.json["extensionsUsed"]
            .as_array()
            .unwrap()
            .contains(&json!("KHR_lights_punctual"))
    );
    // The default attenuation (1 0 0, no fall-off) cannot be said: warned, by node and field.
    assert_eq!(g.warnings.len(), 2, "{:?}", g.warnings);
    assert!(
        g.warnings[0].starts_with("SpotLight: attenuation:"),
        "{:?}",
        g.warnings
    );
    assert!(
        g.warnings[1].starts_with("PointLight: on:"),
        "{:?}",
        g.warnings
    );
}

#[test]
fn the_gltf_container_holds_the_same_buffer_as_a_data_uri() {
    use base64::Engine;
    let text = format!(
        "{H}Shape {{ appearance Appearance {{ texture PixelTexture {{ image 1 1 1 0x80 }} }} geometry Box {{}} }}"
    );
    let glb = convert(&text);
    let (bytes, _) = convert_at(&text, "", None, Container::Json).unwrap();
    let json: serde_json::Value = serde_json::from_slice(&bytes).unwrap();
    let uri = json["buffers"][0]["uri"].as_str().unwrap();
    let data = uri
        .strip_prefix("data:application/octet-stream;base64,")
        .unwrap();
    let bin = base64::engine::general_purpose::STANDARD
        .decode(data)
        .unwrap();
    assert_eq!(bin, glb.bin);
    assert_eq!(json["buffers"][0]["byteLength"], bin.len());
    let mut without = json.clone();
    without["buffers"][0].as_object_mut().unwrap().remove("uri");
    let mut glb_json = glb.json.clone();
    glb_json["buffers"][0]
        .as_object_mut()
        .unwrap()
        .remove("uri");
    assert_eq!(without, glb_json);
}

#[test]
fn big_meshes_use_u32_indices_and_empty_ones_are_left_out() {
    let heights = vec!["0"; 300 * 300].join(" ");
    let g = convert(&format!(
        "{H}Shape {{ geometry ElevationGrid {{ xDimension 300 zDimension 300 height [{heights}] }} }}
         Shape {{ geometry IndexedFaceSet {{ coord Coordinate {{ point [] }} coordIndex [] }} }}
         Shape {{ geometry IndexedFaceSet {{ coord Coordinate {{ point [0 0 0, 1 0 0] }} coordIndex [0 1 5 -1] }} }}"
    ));
    assert_eq!(g.count("meshes"), 1, "{:?}", g.warnings);
    let p = g.primitive(0);
    let idx = &g.json["accessors"][p["indices"].as_u64().unwrap() as usize];
    assert_eq!(idx["componentType"], 5125);
    assert_eq!(idx["count"], 299 * 299 * 6);
    let pos = &g.json["accessors"][p["attributes"]["POSITION"].as_u64().unwrap() as usize];
    assert_eq!(pos["count"], 90000);
    assert_eq!(pos["max"], json!([299.0, 0.0, 299.0]));
}

#[test]
fn an_empty_scene_is_a_valid_document() {
    let g = convert(H);
    assert_eq!(g.json["asset"]["version"], "2.0");
    assert!(g.bin.is_empty());
    assert_eq!(g.count("buffers"), 0);
}

#[test]
fn a_texture_with_alpha_gives_the_opacity_and_an_intensity_texture_keeps_the_diffuse_colour() {
    let g = convert(&format!(
        "{H}Shape {{ appearance Appearance {{ material Material {{ diffuseColor 0 0 0 transparency 1 }}
             texture PixelTexture {{ image 1 1 4 0xFFEEDDAA }} }} {QUAD} }}
         Transform {{ translation 3 0 0 children Shape {{ appearance Appearance {{ material Material {{ diffuseColor 0.5 0.25 1 transparency 0.5 }}
             texture PixelTexture {{ image 1 1 1 0xAA }} }} {QUAD} }} }}"
    ));
    // Tables 4.5, 4.6: RGBA replaces the diffuse colour, its alpha replaces 1 − transparency.
    let rgba = g.material(0);
    assert_eq!(
        rgba["pbrMetallicRoughness"]["baseColorFactor"],
        json!([1.0, 1.0, 1.0, 1.0])
    );
    assert_eq!(rgba["alphaMode"], "BLEND");
    // An intensity texture scales the diffuse colour; the opacity is 1 − transparency.
    let grey = g.material(1);
    assert_eq!(
        grey["pbrMetallicRoughness"]["baseColorFactor"],
        json!([0.5, 0.25, 1.0, 0.5])
    );
    assert_eq!(grey["alphaMode"], "BLEND");
}

#[test]
fn a_node_used_twice_under_one_parent_is_two_places() {
    let g = convert(&format!(
        "{H}Group {{ children [ DEF A Transform {{ translation 1 0 0 children Shape {{ geometry Box {{}} }} }} USE A ] }}"
    ));
    let group = g.roots()[0];
    let kids = g.children(group);
    assert_eq!(kids.len(), 2, "{:?}", g.json["nodes"]);
    assert_ne!(kids[0], kids[1]);
    assert_eq!(g.shape_nodes().len(), 2);
    assert_eq!(g.count("meshes"), 1);
}

#[test]
fn switch_choices_not_drawn_are_left_out_with_their_cameras() {
    let g = convert(&format!(
        "{H}Switch {{ whichChoice 1 choice [
           Group {{ children [ Shape {{ geometry Sphere {{}} }} Viewpoint {{ description \"hidden\" }} ] }}
           DEF Shown Group {{ children [ Shape {{ geometry Box {{}} }} Viewpoint {{ description \"shown\" }} ] }} ] }}"
    ));
    assert_eq!(g.count("meshes"), 1);
    assert_eq!(g.json["meshes"][0]["name"], "Box");
    assert_eq!(g.count("cameras"), 1);
    assert_eq!(g.json["cameras"][0]["name"], "shown");
    let switch = g.roots()[0];
    let shown = g.children(switch);
    assert_eq!(shown.len(), 1);
    assert_eq!(g.node(shown[0])["name"], "Shown");
}

#[test]
fn lod_levels_follow_what_the_tessellation_chose() {
    // With a viewer far away, the tessellation draws level 1; the hierarchy follows it.
    let text = format!(
        "{H}LOD {{ range [10] level [ Shape {{ geometry Sphere {{}} }} DEF Far Transform {{ children Shape {{ geometry Box {{}} }} }} ] }}"
    );
    let document = vrml_parser::parse(&text).unwrap();
    let scene = vrml_runtime::resolve(&document, &Default::default())
        .unwrap()
        .scene;
    let options = vrml_geometry::Options {
        viewer: Some([0.0, 0.0, 100.0]),
        ..Default::default()
    };
    let t = vrml_geometry::tessellate(&scene, &options).unwrap();
    let mut out = Vec::new();
    let report =
        vrml_export::gltf::write(&scene, &t, &Default::default(), Container::Binary, &mut out)
            .unwrap();
    let g = read_glb(
        out,
        report.warnings.into_iter().map(|w| w.message).collect(),
    );
    assert!(g.warnings.is_empty(), "{:?}", g.warnings);
    assert_eq!(g.count("meshes"), 1);
    assert_eq!(g.json["meshes"][0]["name"], "Box");
    let lod = g.roots()[0];
    assert_eq!(g.node(g.children(lod)[0])["name"], "Far");
}

#[test]
fn bad_meshes_are_repaired_or_left_out_with_warnings_never_a_panic() {
    // The resolver and the tessellator keep bad numbers out; the writer does not rely on it.
    let text = format!(
        "{H}Shape {{ geometry DEF T IndexedFaceSet {{ coord Coordinate {{ point [0 0 0, 1 0 0, 0 1 0] }} coordIndex [0 1 2]
            color Color {{ color [1 0 0, 0 1 0, 0 0 1] }} }} }}
         Shape {{ geometry DEF Bad IndexedFaceSet {{ coord Coordinate {{ point [0 0 0, 1 0 0, 0 1 0] }} coordIndex [0 1 2] }} }}"
    );
    let document = vrml_parser::parse(&text).unwrap();
    let scene = vrml_runtime::resolve(&document, &Default::default())
        .unwrap()
        .scene;
    let mut t = vrml_geometry::tessellate(&scene, &Default::default()).unwrap();
    let m = &mut t.meshes[0];
    m.positions[1] = [f32::INFINITY, 2.0, f32::NAN];
    m.normals[0] = [0.0, 0.0, 0.0];
    m.normals[1] = [0.0, 3.0, 0.0];
    m.colors[2] = [2.0, -1.0, f32::NAN];
    if let vrml_geometry::Primitives::Triangles(tri) = &mut t.meshes[1].primitives {
        tri[0][2] = 7;
    }
    let mut out = Vec::new();
    let report =
        vrml_export::gltf::write(&scene, &t, &Default::default(), Container::Binary, &mut out)
            .unwrap();
    let g = read_glb(
        out,
        report.warnings.into_iter().map(|w| w.message).collect(),
    );
    assert_eq!(g.warnings.len(), 2, "{:?}", g.warnings);
    assert!(
        g.warnings[0].starts_with("IndexedFaceSet \"T\": coordinates that are not finite"),
        "{:?}",
        g.warnings
    );
    assert!(
        g.warnings[1].starts_with("IndexedFaceSet \"Bad\": index 7 is past the 3 vertices"),
        "{:?}",
        g.warnings
    );
    assert_eq!(g.count("meshes"), 1, "the bad mesh is left out");
    let p = g.primitive(0);
    let a = |name: &str| p["attributes"][name].as_u64().unwrap();
    assert_eq!(g.floats(a("POSITION"))[3..6], [0.0, 2.0, 0.0]);
    let bounds = &g.json["accessors"][a("POSITION") as usize];
    assert_eq!(bounds["min"], json!([0.0, 0.0, 0.0]));
    assert_eq!(bounds["max"], json!([0.0, 2.0, 0.0]));
    assert_eq!(g.floats(a("NORMAL"))[..6], [0.0, 0.0, 1.0, 0.0, 1.0, 0.0]);
    assert_eq!(g.floats(a("COLOR_0"))[6..9], [1.0, 0.0, 0.0]);
}
