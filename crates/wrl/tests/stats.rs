//! `wrl stats` as a user runs it: its JSON against analytic areas and boxes of the primitives,
//! against an area summed independently (by hand here, and by Python over the peers' benchmark
//! mesh), and its exit codes.

use std::path::PathBuf;
use std::process::{Command, Output};

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("wrl-stats-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

fn wrl(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_wrl"))
        .args(args)
        .output()
        .expect("wrl runs")
}

/// `wrl stats --json` of a scene body, parsed.
fn stats(name: &str, body: &str) -> serde_json::Value {
    let path = temp(name);
    std::fs::write(&path, format!("#VRML V2.0 utf8\n{body}\n")).unwrap();
    let out = wrl(&["stats", "--json", path.to_str().unwrap()]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stats prints JSON")
}

fn close(got: f64, want: f64, relative: f64) -> bool {
    (got - want).abs() <= relative * want.abs().max(1e-9)
}

#[test]
fn primitives_match_their_analytic_areas_and_boxes() {
    use std::f64::consts::PI;
    let (r, h) = (1.5f64, 4.0f64);
    let slant = (r * r + h * h).sqrt();
    // (scene, exact area, exact box, triangles)
    let cases: Vec<(String, f64, [f64; 6])> = vec![
        (
            "Shape { geometry Box {} }".into(),
            24.0,
            [-1.0, -1.0, -1.0, 1.0, 1.0, 1.0],
        ),
        (
            "Transform { scale 2 2 2 children Shape { geometry Box {} } }".into(),
            96.0,
            [-2.0, -2.0, -2.0, 2.0, 2.0, 2.0],
        ),
        (
            "Transform { translation 1 2 3 children Shape { geometry Box { size 1 2 4 } } }".into(),
            2.0 * (2.0 + 8.0 + 4.0),
            [0.5, 1.0, 1.0, 1.5, 3.0, 5.0],
        ),
        (
            format!("Shape {{ geometry Sphere {{ radius {r} }} }}"),
            4.0 * PI * r * r,
            [-r, -r, -r, r, r, r],
        ),
        (
            format!(
                "Transform {{ scale 3 3 3 children Shape {{ geometry Sphere {{ radius {r} }} }} }}"
            ),
            9.0 * 4.0 * PI * r * r,
            [-3.0 * r, -3.0 * r, -3.0 * r, 3.0 * r, 3.0 * r, 3.0 * r],
        ),
        (
            format!("Shape {{ geometry Cylinder {{ radius {r} height {h} }} }}"),
            2.0 * PI * r * h + 2.0 * PI * r * r,
            [-r, -h / 2.0, -r, r, h / 2.0, r],
        ),
        (
            format!("Shape {{ geometry Cone {{ bottomRadius {r} height {h} }} }}"),
            PI * r * slant + PI * r * r,
            [-r, -h / 2.0, -r, r, h / 2.0, r],
        ),
        // A quarter turn about X lays the cylinder along Z.
        (
            format!(
                "Transform {{ rotation 1 0 0 1.5707963 children Shape {{ geometry Cylinder {{ radius {r} height {h} top FALSE }} }} }}"
            ),
            2.0 * PI * r * h + PI * r * r,
            [-r, -r, -h / 2.0, r, r, h / 2.0],
        ),
    ];
    for (i, (body, area, bbox)) in cases.iter().enumerate() {
        let v = stats(&format!("primitive{i}.wrl"), body);
        let got = v["area"].as_f64().unwrap();
        // The default tessellation keeps every area within 0.5 % (below, never above).
        assert!(
            close(got, *area, 0.005) && got <= area * (1.0 + 1e-6),
            "{body}: area {got}, exact {area}"
        );
        let b: Vec<f64> = v["bbox"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        for (g, w) in b.iter().zip(bbox) {
            assert!(
                (g - w).abs() < 1e-4 * w.abs().max(1.0),
                "{body}: bbox {b:?}, exact {bbox:?}"
            );
        }
        assert_eq!(v["segments"], 0);
        assert!(v["triangles"].as_u64().unwrap() >= 12);
    }
}

/// A mesh file and its area summed independently: a 30 x 20 heightfield of quads (non-planar,
/// split along their first corner as a fan does), plus planar polygons whose area needs no
/// triangulation (Newell's formula): pentagons, and concave stars with `convex FALSE`.
#[test]
fn a_generated_mesh_matches_an_independent_area_sum() {
    let (nx, nz) = (30usize, 20usize);
    let height = |i: usize, j: usize| ((i * 7 + j * 13) % 11) as f64 * 0.1;
    let mut points = Vec::new();
    for j in 0..nz {
        for i in 0..nx {
            points.push([i as f64, height(i, j), j as f64 * 0.5]);
        }
    }
    let mut index = Vec::new();
    let mut area = 0.0;
    let tri = |a: [f64; 3], b: [f64; 3], c: [f64; 3]| {
        let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let x = [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ];
        0.5 * (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt()
    };
    for j in 0..nz - 1 {
        for i in 0..nx - 1 {
            let q = [
                i + j * nx,
                i + (j + 1) * nx,
                i + 1 + (j + 1) * nx,
                i + 1 + j * nx,
            ];
            index.push(format!("{} {} {} {} -1", q[0], q[1], q[2], q[3]));
            area += tri(points[q[0]], points[q[1]], points[q[2]])
                + tri(points[q[0]], points[q[2]], points[q[3]]);
        }
    }
    let grid = format!(
        "Shape {{ geometry IndexedFaceSet {{ solid FALSE coord Coordinate {{ point [ {} ] }} coordIndex [ {} ] }} }}",
        points
            .iter()
            .map(|p| format!("{} {} {}", p[0], p[1], p[2]))
            .collect::<Vec<_>>()
            .join(", "),
        index.join(" ")
    );
    // Stars with 5 points (outer radius 2, inner 0.8) in the plane y = 10, concave: their area
    // by the shoelace formula.
    let mut star = Vec::new();
    for k in 0..10 {
        let a = std::f64::consts::PI * k as f64 / 5.0;
        let rho = if k % 2 == 0 { 2.0 } else { 0.8 };
        star.push([rho * a.cos(), 10.0, -rho * a.sin()]);
    }
    let shoelace: f64 = (0..10)
        .map(|k| {
            let (p, q) = (star[k], star[(k + 1) % 10]);
            p[0] * -q[2] - q[0] * -p[2]
        })
        .sum::<f64>()
        .abs()
        / 2.0;
    let stars = 4;
    area += stars as f64 * shoelace;
    let star_text = star
        .iter()
        .map(|p| format!("{} {} {}", p[0], p[1], p[2]))
        .collect::<Vec<_>>()
        .join(", ");
    let mut body = grid;
    for s in 0..stars {
        body += &format!(
            "\nTransform {{ translation {} 0 0 children Shape {{ geometry IndexedFaceSet {{ convex FALSE coord Coordinate {{ point [ {star_text} ] }} coordIndex [ 0 1 2 3 4 5 6 7 8 9 ] }} }} }}",
            5 * s
        );
    }
    let v = stats("mesh.wrl", &body);
    let got = v["area"].as_f64().unwrap();
    assert!(close(got, area, 1e-5), "area {got}, independent sum {area}");
    assert_eq!(v["triangles"], 2 * (nx - 1) * (nz - 1) + stars * 8);
    assert_eq!(v["nodes"]["IndexedFaceSet"], 1 + stars);
}

/// The peers' benchmark mesh (`gen_mesh.py`), with its area summed by Python from the file.
#[test]
fn the_benchmark_mesh_matches_a_python_area_sum() {
    let peers = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/peers");
    let python = wrl_test_support::peers_python();
    let (Some(python), true) = (python, peers.join("bench/gen_mesh.py").is_file()) else {
        wrl_test_support::report(
            "SKIPPED: the peers' venv or gen_mesh.py is absent (run ../shared/peers/install.sh)",
        );
        return;
    };
    let path = temp("bench.wrl");
    let made = Command::new(&python)
        .arg(peers.join("bench/gen_mesh.py"))
        .arg(&path)
        .args(["--vertices", "10000"])
        .output()
        .expect("python runs");
    assert!(
        made.status.success(),
        "{}",
        String::from_utf8_lossy(&made.stderr)
    );
    // Triangles `a, b, c, -1,` over `x y z,` points: an area sum that shares no code with wrl.
    let script = r#"
import sys, math
text = open(sys.argv[1]).read()
pts = text[text.index("point [") + 7:text.index("]")]
P = [tuple(map(float, l.strip().rstrip(",").split())) for l in pts.strip().splitlines()]
idx = text[text.index("coordIndex [") + 12:]
idx = idx[:idx.index("]")]
I = [int(x) for x in idx.replace(",", " ").split()]
area = 0.0
for k in range(0, len(I), 4):
    a, b, c = P[I[k]], P[I[k + 1]], P[I[k + 2]]
    u = [b[i] - a[i] for i in range(3)]; v = [c[i] - a[i] for i in range(3)]
    x = (u[1]*v[2]-u[2]*v[1], u[2]*v[0]-u[0]*v[2], u[0]*v[1]-u[1]*v[0])
    area += 0.5 * math.sqrt(sum(t * t for t in x))
print(area, len(I) // 4)
"#;
    let out = Command::new(&python)
        .arg("-c")
        .arg(script)
        .arg(&path)
        .output()
        .expect("python runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let mut words = text.split_whitespace();
    let area: f64 = words.next().unwrap().parse().unwrap();
    let triangles: u64 = words.next().unwrap().parse().unwrap();
    let v = wrl(&["stats", "--json", path.to_str().unwrap()]);
    assert_eq!(v.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&v.stdout).unwrap();
    assert_eq!(v["triangles"].as_u64(), Some(triangles));
    let got = v["area"].as_f64().unwrap();
    assert!(close(got, area, 1e-5), "area {got}, Python {area}");
}

#[test]
fn stats_prints_text_and_reports_errors_and_skips() {
    let path = temp("skips.wrl");
    std::fs::write(&path, "#VRML V2.0 utf8\nShape { geometry Text { string \"hi\" } }\nInline { url \"x.wrl\" }\nShape { geometry Box {} }\n").unwrap();
    let out = wrl(&["stats", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8_lossy(&out.stdout);
    let errors = String::from_utf8_lossy(&out.stderr);
    // The Text is drawn (its glyphs), the missing Inline world is a warning and skipped.
    assert!(!text.contains("skipped    Text"), "{text}");
    assert!(!text.contains("triangles  12\n"), "{text}");
    assert!(errors.contains("x.wrl"), "{errors}");
    assert!(
        text.contains("skipped    Inline (1 place(s)): its world is not in the scene (x.wrl)"),
        "{text}"
    );

    // A scene error: exit 1 with the place; a missing file: exit 2.
    std::fs::write(
        &path,
        "#VRML V2.0 utf8\nShape { geometry Box { size 1 } }\n",
    )
    .unwrap();
    let out = wrl(&["stats", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains(":2:"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = wrl(&["stats", "/nonexistent/file.wrl"]);
    assert_eq!(out.status.code(), Some(2));

    // Bad geometry: a warning on stderr, the rest counted.
    std::fs::write(&path, "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0 ] } coordIndex [ 0 1 2 -1 0 1 7 ] } }\n").unwrap();
    let out = wrl(&["stats", "--json", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("warning: IndexedFaceSet: coordIndex: 1 face(s) skipped"),
        "{err}"
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(
        (v["triangles"].as_u64(), v["warnings"].as_u64()),
        (Some(1), Some(1))
    );

    // A DAG of USEs with 2^24 places: a clear error, quickly.
    let mut body = String::from("#VRML V2.0 utf8\nDEF L0 Shape { geometry Box {} }\n");
    for i in 1..=24 {
        body += &format!(
            "DEF L{i} Group {{ children [ USE L{} USE L{} ] }}\n",
            i - 1,
            i - 1
        );
    }
    std::fs::write(&path, body).unwrap();
    let out = wrl(&["stats", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("Options::max_places"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// `--lod-from-viewpoint` picks each LOD level by the bound Viewpoint's distance (6.26); without
/// it, level 0. The LOD switches at 10 from its centre: a Box (12 triangles) near, a
/// two-triangle IndexedFaceSet far.
#[test]
fn lod_levels_follow_the_bound_viewpoint_on_request() {
    let lod = "LOD { range [ 10 ] level [
        Shape { geometry Box {} }
        Shape { geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0 ] }
                                          coordIndex [ 0 1 2 3 -1 ] } }
      ] }";
    let near = format!("Viewpoint {{ position 0 0 5 }}\n{lod}");
    // The first Viewpoint in file order is bound, wherever its Transform puts it; the second
    // (close to the LOD) is not.
    let far = format!(
        "Transform {{ translation 0 0 20 children Viewpoint {{ position 0 0 5 }} }}\nViewpoint {{ position 0 0 1 }}\n{lod}"
    );
    let run = |name: &str, body: &str, flag: bool| {
        let path = temp(name);
        std::fs::write(&path, format!("#VRML V2.0 utf8\n{body}\n")).unwrap();
        let p = path.to_str().unwrap();
        let args: &[&str] = if flag {
            &["stats", "--json", "--lod-from-viewpoint", p]
        } else {
            &["stats", "--json", p]
        };
        let out = wrl(args);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        v["triangles"].as_u64().unwrap()
    };
    assert_eq!(run("lod-near.wrl", &near, true), 12);
    assert_eq!(run("lod-far.wrl", &far, true), 2);
    assert_eq!(
        run("lod-far0.wrl", &far, false),
        12,
        "level 0 without the flag"
    );
    // No Viewpoint: the default viewer at 0 0 10 is exactly at the range, which takes level 1.
    assert_eq!(run("lod-default.wrl", lod, true), 2);
}

/// Geometry warnings name the place and show the source line, although `stats` lets go of
/// the text while it tessellates (it reads the file again to show them).
#[test]
fn geometry_warnings_show_their_source_line() {
    let path = temp("bad-index.wrl");
    let body = "Shape { geometry IndexedFaceSet {\n  coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0 ] }\n  coordIndex [ 0 1 7 -1 ] } }";
    std::fs::write(&path, format!("#VRML V2.0 utf8\n{body}\n")).unwrap();
    let out = wrl(&["stats", "--json", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("bad-index.wrl:"), "{stderr}");
    assert!(
        stderr.contains("2 | Shape { geometry IndexedFaceSet {"),
        "the source line: {stderr}"
    );
}
