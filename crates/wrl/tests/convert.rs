//! `wrl convert` to the mesh formats as a user runs it: files written (OBJ with its MTL),
//! read back by the small readers here and checked against hand-computed values and against
//! `wrl stats`; and over the corpus, every valid file's STL against `wrl stats --json`.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn wrl(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_wrl"))
        .args(args)
        .output()
        .expect("wrl runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A fresh folder for one test.
fn folder(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("wrl-convert-{}-{test}", std::process::id()));
    std::fs::remove_dir_all(&dir).ok();
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

fn write_scene(dir: &Path, name: &str, body: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, format!("#VRML V2.0 utf8\n{body}\n")).unwrap();
    path.to_string_lossy().into_owned()
}

/// `wrl convert input -o output` (plus `extra`), which must succeed.
fn convert(input: &str, output: &Path, extra: &[&str]) -> Output {
    let out = output.to_string_lossy();
    let mut args = vec!["convert", input, "-o", &out];
    args.extend_from_slice(extra);
    let run = wrl(&args);
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    run
}

type V = [f64; 3];

fn sub(a: V, b: V) -> V {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: V, b: V) -> V {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: V, b: V) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn area([a, b, c]: [V; 3]) -> f64 {
    let n = cross(sub(b, a), sub(c, a));
    0.5 * dot(n, n).sqrt()
}

/// A binary STL's facets: (normal, corners), in f64.
fn read_stl(path: &Path) -> Vec<(V, [V; 3])> {
    let bytes = std::fs::read(path).expect("STL written");
    assert!(bytes.len() >= 84 && !bytes.starts_with(b"solid"));
    let n = u32::from_le_bytes(bytes[80..84].try_into().unwrap()) as usize;
    assert_eq!(
        bytes.len(),
        84 + 50 * n,
        "{}: count and size agree",
        path.display()
    );
    let f = |at: usize| f32::from_le_bytes(bytes[at..at + 4].try_into().unwrap()) as f64;
    let v = |at: usize| [f(at), f(at + 4), f(at + 8)];
    (0..n)
        .map(|i| {
            let at = 84 + 50 * i;
            (v(at), [v(at + 12), v(at + 24), v(at + 36)])
        })
        .collect()
}

/// A binary PLY's vertex count, face count and first vertex colour (header checked loosely).
fn read_ply(path: &Path) -> (usize, usize, Vec<[u8; 3]>) {
    let bytes = std::fs::read(path).expect("PLY written");
    let end = bytes
        .windows(11)
        .position(|w| w == b"end_header\n")
        .expect("header")
        + 11;
    let header = std::str::from_utf8(&bytes[..end]).unwrap();
    assert!(header.starts_with("ply\nformat binary_little_endian 1.0\n"));
    let count = |element: &str| {
        header
            .lines()
            .find_map(|l| l.strip_prefix(&format!("element {element} ")))
            .map_or(0, |n| n.parse::<usize>().unwrap())
    };
    let (nv, nf, ne) = (count("vertex"), count("face"), count("edge"));
    assert_eq!(bytes.len(), end + 15 * nv + 13 * nf + 8 * ne, "sizes agree");
    let colours = (0..nv)
        .map(|i| {
            let at = end + 15 * i + 12;
            [bytes[at], bytes[at + 1], bytes[at + 2]]
        })
        .collect();
    (nv, nf, colours)
}

/// An OBJ's `mtllib`, triangles (corners resolved) and object names.
fn read_obj(path: &Path) -> (String, Vec<[V; 3]>, Vec<String>) {
    let text = std::fs::read_to_string(path).expect("OBJ written");
    let (mut v, mut triangles, mut names, mut mtllib) =
        (Vec::new(), Vec::new(), Vec::new(), String::new());
    for line in text.lines() {
        let words: Vec<&str> = line.split_whitespace().collect();
        match words.first().copied() {
            Some("mtllib") => mtllib = words[1..].join(" "),
            Some("o") => names.push(words[1..].join(" ")),
            Some("v") => v.push([1, 2, 3].map(|k| words[k].parse::<f64>().unwrap())),
            Some("f") => {
                let c: Vec<V> = words[1..]
                    .iter()
                    .map(|w| v[w.split('/').next().unwrap().parse::<usize>().unwrap() - 1])
                    .collect();
                assert_eq!(c.len(), 3);
                triangles.push([c[0], c[1], c[2]]);
            }
            _ => {}
        }
    }
    (mtllib, triangles, names)
}

fn stats(input: &str, extra: &[&str]) -> serde_json::Value {
    let mut args = vec!["stats", "--json", input];
    args.extend_from_slice(extra);
    let run = wrl(&args);
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    serde_json::from_slice(&run.stdout).expect("JSON")
}

#[test]
fn stl_of_a_box_has_12_triangles_area_24_and_96_under_scale_2() {
    let dir = folder("stl-box");
    for (body, want) in [
        ("Shape { geometry Box {} }", 24.0),
        (
            "Transform { scale 2 2 2 children Shape { geometry Box {} } }",
            96.0,
        ),
    ] {
        let input = write_scene(&dir, "box.wrl", body);
        let out = dir.join("box.stl");
        convert(&input, &out, &[]);
        let facets = read_stl(&out);
        assert_eq!(facets.len(), 12);
        let total: f64 = facets.iter().map(|f| area(f.1)).sum();
        assert!((total - want).abs() < 1e-9, "{body}: {total}");
        for (n, c) in &facets {
            // Outward and agreeing with the counterclockwise corners.
            let mid = [0, 1, 2].map(|k| (c[0][k] + c[1][k] + c[2][k]) / 3.0);
            assert!(dot(*n, mid) > 0.0 && dot(*n, cross(sub(c[1], c[0]), sub(c[2], c[0]))) > 0.0);
        }
    }
    // Nothing left behind but the outputs (written atomically through temporary files).
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["box.stl", "box.wrl"]);
}

#[test]
fn mirrored_transforms_stay_outward_in_stl() {
    let dir = folder("stl-mirror");
    let input = write_scene(
        &dir,
        "m.wrl",
        "Transform { scale -1 1 1 children Shape { geometry Box { size 2 4 6 } } }",
    );
    let out = dir.join("m.stl");
    convert(&input, &out, &[]);
    for (n, c) in read_stl(&out) {
        let mid = [0, 1, 2].map(|k| (c[0][k] + c[1][k] + c[2][k]) / 3.0);
        let winding = cross(sub(c[1], c[0]), sub(c[2], c[0]));
        assert!(dot(winding, mid) > 0.0, "facet at {mid:?} wound inward");
        assert!(dot(n, winding) > 0.0);
    }
}

#[test]
fn obj_and_its_mtl_with_groups_materials_and_a_texture_relative_to_the_output() {
    let dir = folder("obj");
    std::fs::create_dir_all(dir.join("scene/maps")).unwrap();
    std::fs::create_dir_all(dir.join("out")).unwrap();
    std::fs::write(dir.join("scene/maps/wood.png"), b"png bytes").unwrap();
    let input = write_scene(
        &dir.join("scene"),
        "two.wrl",
        "DEF Left Transform { translation -2 0 0 children DEF Crate Shape {
           appearance DEF Wood Appearance { material Material { diffuseColor 0.5 0.25 0 }
             texture ImageTexture { url \"maps/wood.png\" } }
           geometry Box {} } }
         DEF Right Transform { translation 2 0 0 children USE Crate }",
    );
    let out = dir.join("out/two.obj");
    convert(&input, &out, &[]);
    let (mtllib, triangles, names) = read_obj(&out);
    assert_eq!(mtllib, "two.mtl");
    assert_eq!(names, ["Left/Crate", "Right/Crate"]);
    assert_eq!(triangles.len(), 24);
    let total: f64 = triangles.iter().map(|t| area(*t)).sum();
    assert!((total - 48.0).abs() < 1e-9);
    let mtl = std::fs::read_to_string(dir.join("out/two.mtl")).expect("MTL beside the OBJ");
    assert!(mtl.contains("newmtl Wood\n"), "{mtl}");
    assert!(mtl.contains("Kd 0.5 0.25 0\n"), "{mtl}");
    assert!(mtl.contains("map_Kd ../scene/maps/wood.png\n"), "{mtl}");
    let obj = std::fs::read_to_string(&out).unwrap();
    assert_eq!(obj.matches("usemtl Wood\n").count(), 2);
}

#[test]
fn ply_keeps_per_vertex_colours_and_stl_reads_inline_worlds() {
    let dir = folder("ply");
    write_scene(&dir, "part.wrl", "Shape { geometry Box {} }");
    let input = write_scene(
        &dir,
        "main.wrl",
        "Shape { geometry IndexedFaceSet {
           coord Coordinate { point [0 0 0, 1 0 0, 0 1 0] } coordIndex [0 1 2]
           color Color { color [1 0 0, 0 1 0, 0 0 1] } } }
         Transform { translation 5 0 0 children Inline { url \"part.wrl\" } }",
    );
    let out = dir.join("main.ply");
    convert(&input, &out, &[]);
    let (nv, nf, colours) = read_ply(&out);
    assert_eq!(
        (nv, nf),
        (3 + 8, 1 + 12),
        "the Inline's Box is in the world"
    );
    assert_eq!(&colours[..3], &[[255, 0, 0], [0, 255, 0], [0, 0, 255]]);
    assert!(colours[3..].iter().all(|c| *c == [255; 3]), "unlit: white");
    let out = dir.join("main.stl");
    convert(&input, &out, &[]);
    assert_eq!(read_stl(&out).len(), 13);
}

#[test]
fn segments_and_warnings_go_through_as_in_stats() {
    let dir = folder("warnings");
    let input = write_scene(
        &dir,
        "w.wrl",
        "Shape { geometry Cylinder {} }
         Shape { geometry IndexedFaceSet { coord Coordinate { point [0 0 0, 1 0 0] } coordIndex [0 1 5 -1] } }
         Shape { geometry PointSet { coord Coordinate { point [0 0 0] } } }",
    );
    let want = stats(&input, &["--segments", "8"])["triangles"]
        .as_u64()
        .unwrap();
    let out = dir.join("w.stl");
    let run = convert(&input, &out, &["--segments", "8"]);
    assert_eq!(read_stl(&out).len() as u64, want);
    let err = stderr(&run);
    // The tessellation's warning (a face past the points) and the writer's (points in STL).
    assert!(
        err.contains("coordIndex") && err.contains("warning"),
        "{err}"
    );
    assert!(err.contains("STL holds only triangles"), "{err}");
    // The text was let go while converting and read again for the messages: the source line
    // is shown under each warning.
    assert!(err.contains("coordIndex [0 1 5 -1]"), "{err}");

    // A gzipped input keeps its text (it cannot be read back as it was): same messages.
    let gz = dir.join("w.wrl.gz");
    let mut z = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    std::io::Write::write_all(&mut z, &std::fs::read(&input).unwrap()).unwrap();
    std::fs::write(&gz, z.finish().unwrap()).unwrap();
    let run = convert(&gz.to_string_lossy(), &out, &["--segments", "8"]);
    assert_eq!(read_stl(&out).len() as u64, want);
    assert!(
        stderr(&run).contains("coordIndex [0 1 5 -1]"),
        "{}",
        stderr(&run)
    );
}

#[test]
fn usage_errors_for_mesh_formats() {
    let dir = folder("usage");
    let input = write_scene(&dir, "a.wrl", "Shape { geometry Box {} }");
    let out = dir.join("a.stl").to_string_lossy().into_owned();
    let run = wrl(&["convert", "--expand", &input, "-o", &out]);
    assert_eq!(run.status.code(), Some(2));
    assert!(
        stderr(&run).contains("--expand is for X3D"),
        "{}",
        stderr(&run)
    );
    let run = wrl(&["convert", &input, "-o", "a.dae"]);
    assert_eq!(run.status.code(), Some(2));
    assert!(
        stderr(&run).contains(".glb, .gltf, .obj, .stl, .ply"),
        "{}",
        stderr(&run)
    );
    // A file with errors is not converted, and nothing is written.
    let bad = write_scene(&dir, "bad.wrl", "Shape { geometry Box { size 1 } }");
    let out = dir.join("bad.obj");
    let run = wrl(&["convert", &bad, "-o", &out.to_string_lossy()]);
    assert_eq!(run.status.code(), Some(1));
    assert!(!out.exists() && !dir.join("bad.mtl").exists());
}

#[test]
fn glb_and_gltf_are_written() {
    let dir = folder("gltf");
    let input = write_scene(
        &dir,
        "a.wrl",
        "DEF Up Transform { translation 0 1 0 children Shape { geometry Box {} } }",
    );
    convert(&input, &dir.join("a.glb"), &[]);
    let glb = std::fs::read(dir.join("a.glb")).unwrap();
    assert!(glb.starts_with(b"glTF"), "the .glb magic");
    assert_eq!(
        u32::from_le_bytes(glb[4..8].try_into().unwrap()),
        2,
        "glTF 2"
    );
    let length = u32::from_le_bytes(glb[8..12].try_into().unwrap()) as usize;
    assert_eq!(length, glb.len(), "the header's length is the file's");
    convert(&input, &dir.join("a.gltf"), &[]);
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("a.gltf")).unwrap()).unwrap();
    assert_eq!(json["asset"]["version"], "2.0");
    // The DEF'd Transform is a named node with its translation; the Box one mesh of 12
    // triangles (36 indices) on 24 corners (a normal per face).
    let nodes = json["nodes"].as_array().unwrap();
    let up = nodes
        .iter()
        .find(|n| n["name"] == "Up")
        .expect("a node named Up");
    assert_eq!(up["translation"], serde_json::json!([0.0, 1.0, 0.0]));
    assert_eq!(json["meshes"].as_array().unwrap().len(), 1);
    let primitive = &json["meshes"][0]["primitives"][0];
    let accessor = |i: &serde_json::Value| &json["accessors"][i.as_u64().unwrap() as usize];
    assert_eq!(accessor(&primitive["indices"])["count"], 36);
    assert_eq!(accessor(&primitive["attributes"]["POSITION"])["count"], 24);
    assert!(
        json["buffers"][0]["uri"]
            .as_str()
            .unwrap()
            .starts_with("data:")
    );
}

/// Every valid corpus file: its STL has `wrl stats`' triangle count and (summed here from the
/// STL's corners) its area within 1e-3; PLY and OBJ convert too. A sample of every 3rd file
/// by default (debug CI), all of them with `WRL_CONVERT_CORPUS=all`.
#[test]
fn corpus_stl_agrees_with_stats_and_ply_obj_convert() {
    let Some(root) = wrl_test_support::corpus("the corpus conversion test") else {
        return;
    };
    let all = std::env::var("WRL_CONVERT_CORPUS").is_ok_and(|v| v == "all");
    let step = if all { 1 } else { 3 };
    let dir = folder("corpus");
    let (mut files, mut triangles, mut failures) = (0, 0u64, Vec::new());
    let valid = wrl_test_support::files(&root, &["valid"]);
    for path in valid.iter().step_by(step) {
        let input = root.join(path).to_string_lossy().into_owned();
        let run = wrl(&["stats", "--json", &input]);
        if run.status.code() != Some(0) {
            // corpus_resolve.rs accounts for the files that do not resolve; convert must
            // refuse them the same way.
            let out = dir.join("refused.stl");
            let c = wrl(&["convert", &input, "-o", &out.to_string_lossy()]);
            if c.status.code() != run.status.code() {
                failures.push(format!(
                    "{path}: stats exits {:?}, convert {:?}",
                    run.status.code(),
                    c.status.code()
                ));
            }
            continue;
        }
        let s: serde_json::Value = serde_json::from_slice(&run.stdout).expect("JSON");
        let (want_t, want_a) = (
            s["triangles"].as_u64().unwrap(),
            s["area"].as_f64().unwrap(),
        );
        let out = dir.join("x.stl");
        let c = wrl(&["convert", &input, "-o", &out.to_string_lossy()]);
        if c.status.code() != Some(0) {
            failures.push(format!(
                "{path}: convert to STL exits {:?}: {}",
                c.status.code(),
                stderr(&c)
            ));
            continue;
        }
        let facets = read_stl(&out);
        let got_a: f64 = facets.iter().map(|f| area(f.1)).sum();
        if facets.len() as u64 != want_t {
            failures.push(format!(
                "{path}: STL has {} triangles, stats {want_t}",
                facets.len()
            ));
        }
        if (got_a - want_a).abs() > 1e-3 * want_a.abs().max(1e-9) {
            failures.push(format!("{path}: STL area {got_a}, stats {want_a}"));
        }
        for ext in ["ply", "obj"] {
            let out = dir.join(format!("x.{ext}"));
            let c = wrl(&["convert", &input, "-o", &out.to_string_lossy()]);
            if c.status.code() != Some(0) {
                failures.push(format!(
                    "{path}: convert to {ext} exits {:?}",
                    c.status.code()
                ));
            }
        }
        let (_, nf, _) = read_ply(&dir.join("x.ply"));
        if nf as u64 != want_t {
            failures.push(format!("{path}: PLY has {nf} faces, stats {want_t}"));
        }
        files += 1;
        triangles += want_t;
    }
    println!("{files} corpus files (one valid file in {step}), {triangles} triangles: STL = stats");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(files > 0, "no corpus file converted");
}
