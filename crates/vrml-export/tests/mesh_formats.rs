//! OBJ, STL and PLY written from small scenes with hand-computed expectations, and read back
//! by the tiny readers below (test code, independent of the writers).

use glam::Vec3;
use vrml_export::{Mtl, Options, Report, write_obj, write_ply, write_stl};

/// A scene resolved and tessellated with the default options.
fn scene(body: &str) -> (vrml_runtime::Scene, vrml_geometry::Tessellation) {
    let text = format!("#VRML V2.0 utf8\n{body}\n");
    let document = vrml_parser::parse(&text).expect("parses");
    let scene = vrml_runtime::resolve(&document, &Default::default())
        .expect("resolves")
        .scene;
    let tessellation = vrml_geometry::tessellate(&scene, &Default::default()).expect("tessellates");
    (scene, tessellation)
}

// ---------------------------------------------------------------- STL

/// A binary STL read back: per facet the stored normal and the three corners.
struct Stl {
    facets: Vec<(Vec3, [Vec3; 3])>,
}

fn read_stl(bytes: &[u8]) -> Stl {
    assert!(
        bytes.len() >= 84,
        "an STL has an 80-byte header and a count"
    );
    assert!(
        !bytes.starts_with(b"solid"),
        "binary STL must not look like ASCII STL"
    );
    let n = u32::from_le_bytes(bytes[80..84].try_into().unwrap()) as usize;
    assert_eq!(bytes.len(), 84 + 50 * n, "the count matches the facets");
    let f = |at: usize| f32::from_le_bytes(bytes[at..at + 4].try_into().unwrap());
    let v = |at: usize| Vec3::new(f(at), f(at + 4), f(at + 8));
    let facets = (0..n)
        .map(|i| {
            let at = 84 + 50 * i;
            assert_eq!(&bytes[at + 48..at + 50], &[0, 0], "attribute count 0");
            (v(at), [v(at + 12), v(at + 24), v(at + 36)])
        })
        .collect();
    Stl { facets }
}

fn stl(body: &str) -> (Stl, Report) {
    let (scene, t) = scene(body);
    let mut out = Vec::new();
    let report = write_stl(&scene, &t, &mut out).expect("writes");
    (read_stl(&out), report)
}

fn area(corners: &[Vec3; 3]) -> f64 {
    let [a, b, c] = corners.map(|p| p.as_dvec3());
    0.5 * (b - a).cross(c - a).length()
}

/// Every facet's stored normal is unit, agrees with its counterclockwise corners, and points
/// away from `centre` (for convex solids around it).
fn assert_outward(stl: &Stl, centre: Vec3) {
    for (normal, corners) in &stl.facets {
        let [a, b, c] = *corners;
        let winding = (b - a).cross(c - a).normalize();
        assert!((normal.length() - 1.0).abs() < 1e-5, "unit normal {normal}");
        assert!(
            normal.dot(winding) > 0.999,
            "normal {normal} vs winding {winding}"
        );
        let mid = (a + b + c) / 3.0;
        assert!(
            normal.dot(mid - centre) > 0.0,
            "facet at {mid} faces inward"
        );
    }
}

#[test]
fn stl_box_has_12_outward_triangles_of_area_24_and_96_when_scaled() {
    let (s, report) = stl("Shape { geometry Box {} }");
    assert!(report.warnings.is_empty());
    assert_eq!(s.facets.len(), 12);
    let total: f64 = s.facets.iter().map(|f| area(&f.1)).sum();
    assert!((total - 24.0).abs() < 1e-9, "{total}");
    assert_outward(&s, Vec3::ZERO);

    let (s, _) =
        stl("Transform { translation 10 0 0 scale 2 2 2 children Shape { geometry Box {} } }");
    assert_eq!(s.facets.len(), 12);
    let total: f64 = s.facets.iter().map(|f| area(&f.1)).sum();
    assert!((total - 96.0).abs() < 1e-9, "{total}");
    for (_, corners) in &s.facets {
        for p in corners {
            assert!(
                (p.x - 10.0).abs() == 2.0 && p.y.abs() == 2.0 && p.z.abs() == 2.0,
                "{p}"
            );
        }
    }
    assert_outward(&s, Vec3::new(10.0, 0.0, 0.0));
}

#[test]
fn stl_mirrored_transform_keeps_triangles_counterclockwise_from_outside() {
    // scale -1 1 1 mirrors: without winding the triangles back, every facet would face in.
    for scale in ["-1 1 1", "1 -2 1", "-1 -1 -1"] {
        let (s, _) = stl(&format!(
            "Transform {{ translation 0 5 0 scale {scale} children Shape {{ geometry Box {{ size 1 2 3 }} }} }}"
        ));
        assert_eq!(s.facets.len(), 12, "{scale}");
        assert_outward(&s, Vec3::new(0.0, 5.0, 0.0));
    }
    // A Cone under a mirror, too: every facet faces away from the axis or down from the base.
    let (s, _) = stl("Transform { scale -1 1 1 children Shape { geometry Cone {} } }");
    let total: f64 = s.facets.iter().map(|f| area(&f.1)).sum();
    let exact = std::f64::consts::PI * (1.0 + 5f64.sqrt());
    assert!((total - exact).abs() / exact < 5e-3, "{total} vs {exact}");
}

#[test]
fn stl_use_in_two_places_writes_both() {
    let (s, _) =
        stl("DEF B Shape { geometry Box {} } Transform { translation 5 0 0 children USE B }");
    assert_eq!(s.facets.len(), 24);
    let total: f64 = s.facets.iter().map(|f| area(&f.1)).sum();
    assert!((total - 48.0).abs() < 1e-9);
    let right = s.facets.iter().filter(|f| f.1[0].x > 3.0).count();
    assert_eq!(right, 12, "one Box at x = 5");
}

#[test]
fn stl_leaves_out_lines_points_and_infinite_places_with_warnings() {
    let (s, report) = stl(
        "Shape { geometry IndexedLineSet { coord Coordinate { point [0 0 0, 1 0 0] } coordIndex [0 1] } }
         Shape { geometry PointSet { coord Coordinate { point [0 0 0] } } }
         Transform { scale 1e38 1e38 1e38 children Shape { geometry Box { size 10 10 10 } } }
         Shape { geometry Box {} }",
    );
    assert_eq!(s.facets.len(), 12, "only the finite Box");
    let text: Vec<&str> = report.warnings.iter().map(|w| w.message.as_str()).collect();
    assert!(
        text.iter()
            .any(|m| m.contains("line segments: STL holds only triangles")),
        "{text:?}"
    );
    assert!(
        text.iter()
            .any(|m| m.contains("points: STL holds only triangles")),
        "{text:?}"
    );
    assert!(
        text.iter().any(
            |m| m.starts_with("Shape: 8 of its 24 vertices are not finite")
                || m.contains("not finite")
        ),
        "{text:?}"
    );
    for (n, corners) in &s.facets {
        assert!(n.is_finite() && corners.iter().all(|p| p.is_finite()));
    }
    // Zero area in world space (scale 0): written, with a zero normal and a warning.
    let (s, report) = stl("Transform { scale 1 0 1 children Shape { geometry Box {} } }");
    assert_eq!(s.facets.len(), 12);
    assert!(s.facets.iter().any(|f| f.0 == Vec3::ZERO));
    assert!(
        report
            .warnings
            .iter()
            .any(|w| w.message.contains("zero area")),
        "{:?}",
        report.warnings
    );
}

// ---------------------------------------------------------------- PLY

/// A binary little-endian PLY read back, checking the header this writer promises.
struct Ply {
    vertices: Vec<([f32; 3], [u8; 3])>,
    faces: Vec<[u32; 3]>,
    edges: Vec<[u32; 2]>,
}

fn read_ply(bytes: &[u8]) -> Ply {
    let end = bytes
        .windows(11)
        .position(|w| w == b"end_header\n")
        .expect("a header")
        + 11;
    let header = std::str::from_utf8(&bytes[..end]).unwrap();
    let mut lines = header.lines();
    assert_eq!(lines.next(), Some("ply"));
    assert_eq!(lines.next(), Some("format binary_little_endian 1.0"));
    let (mut nv, mut nf, mut ne) = (0usize, 0usize, 0usize);
    let mut properties = Vec::new();
    for line in lines {
        let words: Vec<&str> = line.split(' ').collect();
        match words[0] {
            "element" => {
                let n = words[2].parse().unwrap();
                match words[1] {
                    "vertex" => nv = n,
                    "face" => nf = n,
                    "edge" => ne = n,
                    other => panic!("unexpected element {other}"),
                }
            }
            "property" => properties.push(words[1..].join(" ")),
            _ => {}
        }
    }
    let mut want = vec![
        "float x",
        "float y",
        "float z",
        "uchar red",
        "uchar green",
        "uchar blue",
        "list uchar int vertex_indices",
    ];
    if ne > 0 {
        want.extend(["int vertex1", "int vertex2"]);
    }
    assert_eq!(properties, want);
    let mut at = end;
    let mut take = |n: usize| {
        let s = &bytes[at..at + n];
        at += n;
        s
    };
    let f = |b: &[u8]| f32::from_le_bytes(b.try_into().unwrap());
    let u = |b: &[u8]| u32::from_le_bytes(b.try_into().unwrap());
    let vertices = (0..nv)
        .map(|_| {
            let b = take(15);
            (
                [f(&b[0..4]), f(&b[4..8]), f(&b[8..12])],
                [b[12], b[13], b[14]],
            )
        })
        .collect();
    let faces: Vec<[u32; 3]> = (0..nf)
        .map(|_| {
            let b = take(13);
            assert_eq!(b[0], 3, "triangles");
            [u(&b[1..5]), u(&b[5..9]), u(&b[9..13])]
        })
        .collect();
    let edges = (0..ne)
        .map(|_| {
            let b = take(8);
            [u(&b[0..4]), u(&b[4..8])]
        })
        .collect();
    assert_eq!(at, bytes.len(), "nothing after the elements");
    for t in &faces {
        assert!(t.iter().all(|&v| (v as usize) < nv), "index in range");
    }
    Ply {
        vertices,
        faces,
        edges,
    }
}

fn ply(body: &str) -> (Ply, Report) {
    let (scene, t) = scene(body);
    let mut out = Vec::new();
    let report = write_ply(&scene, &t, &mut out).expect("writes");
    (read_ply(&out), report)
}

fn ply_area(p: &Ply) -> f64 {
    let v = |i: u32| Vec3::from(p.vertices[i as usize].0);
    p.faces.iter().map(|t| area(&t.map(v))).sum()
}

#[test]
fn ply_box_is_8_shared_vertices_and_12_faces_in_the_material_colour() {
    let (p, report) = ply("Transform { scale 2 2 2 children Shape {
           appearance Appearance { material Material { diffuseColor 1 0.5 0 } }
           geometry Box {} } }");
    assert!(report.warnings.is_empty(), "{:?}", report.warnings);
    assert_eq!(p.vertices.len(), 8, "corners welded: the Box is closed");
    assert_eq!(p.faces.len(), 12);
    assert!((ply_area(&p) - 96.0).abs() < 1e-9);
    for (pos, colour) in &p.vertices {
        assert!(pos.iter().all(|x| x.abs() == 2.0), "{pos:?}");
        assert_eq!(*colour, [255, 128, 0]);
    }
    // Closed: every edge is used by exactly two faces, once in each direction.
    let mut directed = std::collections::HashSet::new();
    for &[a, b, c] in &p.faces {
        for e in [(a, b), (b, c), (c, a)] {
            assert!(directed.insert(e), "edge {e:?} twice in one direction");
        }
    }
    for &(a, b) in &directed {
        assert!(directed.contains(&(b, a)), "open edge {a}-{b}");
    }
    // Unlit (no Material): white.
    let (p, _) = ply("Shape { geometry Box {} }");
    assert!(p.vertices.iter().all(|v| v.1 == [255; 3]));
}

#[test]
fn ply_per_vertex_and_per_face_colours_come_from_the_color_node() {
    let (p, _) = ply(
        "Shape { appearance Appearance { material Material { diffuseColor 0 0 1 } }
           geometry IndexedFaceSet {
             coord Coordinate { point [0 0 0, 1 0 0, 1 1 0, 0 1 0] }
             coordIndex [0 1 2 3 -1]
             color Color { color [1 0 0, 0 1 0, 0 0 1, 1 1 1] } } }",
    );
    assert_eq!(p.faces.len(), 2);
    assert_eq!(p.vertices.len(), 4, "shared, not 3 per triangle");
    let colour_at = |x: f32, y: f32| p.vertices.iter().find(|v| v.0 == [x, y, 0.0]).unwrap().1;
    assert_eq!(colour_at(0.0, 0.0), [255, 0, 0]);
    assert_eq!(colour_at(1.0, 0.0), [0, 255, 0]);
    assert_eq!(colour_at(1.0, 1.0), [0, 0, 255]);
    assert_eq!(colour_at(0.0, 1.0), [255, 255, 255]);
    assert!((ply_area(&p) - 1.0).abs() < 1e-9);
    // Faces counterclockwise seen from +z (the front of a ccw face in the xy plane).
    for t in &p.faces {
        let [a, b, c] = t.map(|i| Vec3::from(p.vertices[i as usize].0));
        assert!((b - a).cross(c - a).z > 0.0);
    }

    // Per face: two triangles of different colours split the shared edge's points.
    let (p, _) = ply("Shape { geometry IndexedFaceSet {
             coord Coordinate { point [0 0 0, 1 0 0, 1 1 0, 0 1 0] }
             coordIndex [0 1 2 -1 0 2 3 -1]
             colorPerVertex FALSE color Color { color [1 0 0, 0 1 0] } } }");
    assert_eq!(p.faces.len(), 2);
    assert_eq!(p.vertices.len(), 6, "0 and 2 once per colour");
    for t in &p.faces {
        let colours: Vec<[u8; 3]> = t.iter().map(|&v| p.vertices[v as usize].1).collect();
        assert!(
            colours.iter().all(|c| *c == colours[0]),
            "one colour per face"
        );
    }
}

#[test]
fn ply_use_in_two_places_lines_and_a_texture_warning() {
    let (p, report) = ply(
        "DEF B Shape { appearance Appearance { texture ImageTexture { url \"t.png\" } } geometry Box {} }
         Transform { translation 5 0 0 children USE B }
         Shape { appearance Appearance { material Material { emissiveColor 0 1 0 } }
           geometry IndexedLineSet { coord Coordinate { point [0 0 0, 0 3 0] } coordIndex [0 1] } }",
    );
    assert_eq!(p.faces.len(), 24);
    assert_eq!(p.vertices.len(), 8 + 8 + 2);
    assert_eq!(p.edges.len(), 1);
    let [a, b] = p.edges[0];
    assert_eq!(
        p.vertices[a as usize],
        ([0.0; 3], [0, 255, 0]),
        "lines take emissiveColor"
    );
    assert_eq!(p.vertices[b as usize].0, [0.0, 3.0, 0.0]);
    assert!((ply_area(&p) - 48.0).abs() < 1e-9);
    let textures: Vec<_> = report
        .warnings
        .iter()
        .filter(|w| w.message.contains("do not carry the texture"))
        .collect();
    assert_eq!(
        textures.len(),
        1,
        "once per Appearance: {:?}",
        report.warnings
    );
}

// ---------------------------------------------------------------- OBJ

/// An OBJ read back: objects with their material and triangles (positions resolved).
#[derive(Debug, Default)]
struct Object {
    name: String,
    material: String,
    triangles: Vec<[Vec3; 3]>,
    normals: Vec<[Vec3; 3]>,
    tex: Vec<[[f32; 2]; 3]>,
    lines: usize,
    points: usize,
}

fn read_obj(text: &str) -> (String, Vec<Object>) {
    let (mut v, mut vt, mut vn) = (Vec::new(), Vec::new(), Vec::new());
    let mut objects: Vec<Object> = Vec::new();
    let mut mtllib = String::new();
    let num = |s: &str| s.parse::<f32>().unwrap_or_else(|_| panic!("number {s}"));
    for line in text.lines() {
        let mut words = line.split_whitespace();
        let Some(key) = words.next() else { continue };
        let rest: Vec<&str> = words.collect();
        match key {
            "#" => {}
            "mtllib" => mtllib = rest.join(" "),
            "o" => objects.push(Object {
                name: rest.join(" "),
                ..Object::default()
            }),
            "g" => assert_eq!(
                rest.join(" "),
                objects.last().unwrap().name,
                "g names its o"
            ),
            "usemtl" => objects.last_mut().unwrap().material = rest.join(" "),
            "v" => {
                assert!(rest.len() == 3 || rest.len() == 6, "{line}");
                v.push(Vec3::new(num(rest[0]), num(rest[1]), num(rest[2])))
            }
            "vt" => vt.push([num(rest[0]), num(rest[1])]),
            "vn" => vn.push(Vec3::new(num(rest[0]), num(rest[1]), num(rest[2]))),
            "f" => {
                assert_eq!(rest.len(), 3, "triangles: {line}");
                let o = objects.last_mut().unwrap();
                let corner = |w: &str| -> (usize, Option<usize>, Option<usize>) {
                    let mut parts = w.split('/');
                    let i = |s: Option<&str>| {
                        s.filter(|s| !s.is_empty())
                            .map(|s| s.parse::<usize>().unwrap() - 1)
                    };
                    (i(parts.next()).unwrap(), i(parts.next()), i(parts.next()))
                };
                let c: Vec<_> = rest.iter().map(|w| corner(w)).collect();
                o.triangles.push([v[c[0].0], v[c[1].0], v[c[2].0]]);
                if c[0].2.is_some() {
                    o.normals.push([0, 1, 2].map(|k| vn[c[k].2.unwrap()]));
                }
                if c[0].1.is_some() {
                    o.tex.push([0, 1, 2].map(|k| vt[c[k].1.unwrap()]));
                }
            }
            "l" => objects.last_mut().unwrap().lines += rest.len() - 1,
            "p" => objects.last_mut().unwrap().points += rest.len(),
            other => panic!("unexpected statement {other}: {line}"),
        }
    }
    (mtllib, objects)
}

fn obj_with(body: &str, options: &Options) -> (String, Vec<Object>, String, Report) {
    let (scene, t) = scene(body);
    let (mut obj, mut mtl) = (Vec::new(), Vec::new());
    let report = write_obj(
        &scene,
        &t,
        options,
        &mut obj,
        Mtl {
            name: "out.mtl",
            folder: "",
            out: &mut mtl,
        },
    )
    .expect("writes");
    let (mtllib, objects) = read_obj(std::str::from_utf8(&obj).unwrap());
    (mtllib, objects, String::from_utf8(mtl).unwrap(), report)
}

fn obj(body: &str) -> (String, Vec<Object>, String, Report) {
    obj_with(body, &Options::default())
}

/// The statements of material `name` in an MTL.
fn material<'m>(mtl: &'m str, name: &str) -> Vec<&'m str> {
    let start = mtl
        .find(&format!("newmtl {name}\n"))
        .unwrap_or_else(|| panic!("no material {name} in\n{mtl}"));
    mtl[start..]
        .lines()
        .skip(1)
        .take_while(|l| !l.is_empty() && !l.starts_with("newmtl"))
        .collect()
}

#[test]
fn obj_groups_per_place_named_by_def_with_materials_per_appearance() {
    let (mtllib, objects, mtl, report) = obj("DEF Car Transform { children [
           DEF Body Shape {
             appearance DEF Red Appearance { material Material {
               diffuseColor 1 0 0 ambientIntensity 0.5 specularColor 0.25 0.25 0.25
               shininess 0.5 transparency 0.25 emissiveColor 0 0 0.5 } }
             geometry Box {} }
           DEF Wheel Transform { translation 5 0 0 scale 2 2 2 children DEF Tyre Shape {
             appearance Appearance { material DEF Rubber Material { diffuseColor 0 0 0 } }
             geometry Box {} } }
           Transform { translation -5 0 0 children USE Tyre }
         ] }
         Shape { geometry Box {} }");
    assert!(report.warnings.is_empty(), "{:?}", report.warnings);
    assert_eq!(mtllib, "out.mtl");
    let names: Vec<&str> = objects.iter().map(|o| o.name.as_str()).collect();
    assert_eq!(names, ["Car/Body", "Car/Wheel/Tyre", "Car/Tyre", "shape4"]);
    let materials: Vec<&str> = objects.iter().map(|o| o.material.as_str()).collect();
    assert_eq!(materials, ["Red", "Rubber", "Rubber", "unlit"]);
    let areas: Vec<f64> = objects
        .iter()
        .map(|o| o.triangles.iter().map(area).sum())
        .collect();
    for (got, want) in areas.iter().zip([24.0, 96.0, 24.0, 24.0]) {
        assert!((got - want).abs() < 1e-9, "{areas:?}");
    }
    // World space: the wheel at x = 5 ± 2, the USE (unscaled) at x = -5 ± 1.
    assert!(
        objects[1]
            .triangles
            .iter()
            .flatten()
            .all(|p| (p.x - 5.0).abs() == 2.0)
    );
    assert!(
        objects[2]
            .triangles
            .iter()
            .flatten()
            .all(|p| (p.x + 5.0).abs() == 1.0)
    );
    // Normals are unit and agree with the winding (counterclockwise from the front).
    for o in &objects {
        assert_eq!(o.normals.len(), o.triangles.len());
        for (t, n) in o.triangles.iter().zip(&o.normals) {
            let w = (t[1] - t[0]).cross(t[2] - t[0]).normalize();
            for n in n {
                assert!((n.length() - 1.0).abs() < 1e-6 && n.dot(w) > 0.999);
            }
        }
    }
    assert_eq!(
        material(&mtl, "Red"),
        [
            "Ka 0.5 0 0",
            "Kd 1 0 0",
            "Ks 0.25 0.25 0.25",
            "Ns 64",
            "d 0.75",
            "Ke 0 0 0.5",
            "illum 2"
        ]
    );
    assert_eq!(material(&mtl, "Rubber")[1], "Kd 0 0 0");
    assert_eq!(
        material(&mtl, "unlit"),
        ["Ka 0 0 0", "Kd 1 1 1", "Ks 0 0 0", "d 1", "illum 0"]
    );
}

#[test]
fn obj_lines_points_colours_and_texture_coordinates() {
    let (_, objects, mtl, report) = obj(
        "Shape { geometry IndexedLineSet { coord Coordinate { point [0 0 0, 1 0 0, 1 1 0] } coordIndex [0 1 2] } }
         Shape { geometry PointSet { coord Coordinate { point [0 0 0, 1 0 0] } } }
         Shape { appearance Appearance {
             texture PixelTexture { image 1 1 3 0xFF0000 }
             textureTransform TextureTransform { translation 0.5 0 } }
           geometry IndexedFaceSet { coord Coordinate { point [0 0 0, 1 0 0, 1 1 0] } coordIndex [0 1 2]
             texCoord TextureCoordinate { point [0 0, 1 0, 1 1] } } }",
    );
    assert_eq!(objects[0].lines, 2);
    assert_eq!(objects[1].points, 2);
    assert_eq!(objects[2].triangles.len(), 1);
    // TextureTransform applied: (s, t) + (0.5, 0).
    let mut s: Vec<f32> = objects[2].tex[0].iter().map(|t| t[0]).collect();
    s.sort_by(f32::total_cmp);
    assert_eq!(s, [0.5, 1.5, 1.5]);
    assert!(
        report
            .warnings
            .iter()
            .any(|w| w.message.contains("PixelTexture")),
        "{:?}",
        report.warnings
    );
    assert!(!mtl.contains("map_Kd"));
    // Per-vertex colours as `v x y z r g b`.
    let (scene, t) = scene(
        "Shape { geometry IndexedFaceSet { coord Coordinate { point [0 0 0, 1 0 0, 1 1 0] } coordIndex [0 1 2]
           color Color { color [1 0 0, 0 1 0, 0 0 1] } } }",
    );
    let (mut o, mut m) = (Vec::new(), Vec::new());
    write_obj(
        &scene,
        &t,
        &Options::default(),
        &mut o,
        Mtl {
            name: "x.mtl",
            folder: "",
            out: &mut m,
        },
    )
    .unwrap();
    let text = String::from_utf8(o).unwrap();
    let vs: Vec<&str> = text.lines().filter(|l| l.starts_with("v ")).collect();
    assert_eq!(vs, ["v 0 0 0 1 0 0", "v 1 0 0 0 1 0", "v 1 1 0 0 0 1"]);
}

#[test]
fn obj_map_kd_is_the_loaded_texture_relative_to_the_output_folder() {
    let dir = std::env::temp_dir().join(format!("vrml-export-obj-{}", std::process::id()));
    let scene_dir = dir.join("scene");
    let out_dir = dir.join("out");
    std::fs::create_dir_all(scene_dir.join("tex")).unwrap();
    std::fs::create_dir_all(&out_dir).unwrap();
    std::fs::write(scene_dir.join("tex/brick.png"), b"not really a png").unwrap();
    let scene_dir = std::fs::canonicalize(&scene_dir).unwrap();
    let out_dir = std::fs::canonicalize(&out_dir).unwrap();
    let location = scene_dir.join("scene.wrl").to_string_lossy().into_owned();
    let loader = vrml_runtime::FileLoader::new(scene_dir.clone());
    let options = Options {
        loader: Some(&loader),
        location: &location,
        ..Options::default()
    };
    let (scene, t) = scene(
        "Shape { appearance DEF Brick Appearance { texture ImageTexture { url [\"missing.png\" \"tex/brick.png\"] repeatS FALSE } } geometry Box {} }
         Shape { appearance DEF Lost Appearance { texture ImageTexture { url \"nowhere.png\" } } geometry Box {} }",
    );
    let (mut o, mut m) = (Vec::new(), Vec::new());
    let folder = out_dir.to_string_lossy().into_owned();
    let report = write_obj(
        &scene,
        &t,
        &options,
        &mut o,
        Mtl {
            name: "x.mtl",
            folder: &folder,
            out: &mut m,
        },
    )
    .unwrap();
    let mtl = String::from_utf8(m).unwrap();
    assert!(
        material(&mtl, "Brick").contains(&"map_Kd -clamp on ../scene/tex/brick.png"),
        "{mtl}"
    );
    assert!(
        !material(&mtl, "Lost")
            .iter()
            .any(|l| l.starts_with("map_Kd"))
    );
    assert!(
        report
            .warnings
            .iter()
            .any(|w| w.message.contains("nowhere.png")),
        "{:?}",
        report.warnings
    );
    // Texture coordinates are written for textured Shapes (a Box's defaults, 6.4).
    let (_, objects) = read_obj(std::str::from_utf8(&o).unwrap());
    assert_eq!(objects[0].tex.len(), 12);
    std::fs::remove_dir_all(&dir).ok();
}
