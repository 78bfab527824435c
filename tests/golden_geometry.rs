//! Golden tests of the tessellator: each `fixtures/geometry/*.wrl` is resolved and tessellated.
//! Its `# expect:` line holds hand-computed values (triangles, segments, points, world area,
//! bounding box, warnings, skipped, meshes, instances), checked first; then a dump of every
//! mesh (vertices and triangles of small meshes, with normals, colours and texture
//! coordinates), the instances, what was skipped and the warnings is compared with
//! `*.expected.txt`. Bless with `UPDATE_EXPECT=1 cargo test --test golden_geometry`.

mod common;

use std::fmt::Write;
use std::path::Path;
use vrml_geometry::{Options, Tessellation};

/// A number with up to 4 decimals, no trailing zeros, no `-0`.
fn num(x: f32) -> String {
    let s = format!("{:.4}", x);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

fn nums(v: &[f32]) -> String {
    v.iter().map(|&x| num(x)).collect::<Vec<_>>().join(" ")
}

fn dump(scene: &vrml_runtime::Scene, t: &Tessellation, warnings: &str) -> String {
    let mut out = String::new();
    let s = t.summary();
    let bbox = s.bounds.map_or("none".to_string(), |[lo, hi]| {
        format!("[{} {}]", nums(&lo), nums(&hi))
    });
    writeln!(
        out,
        "summary: {} triangles, {} segments, {} points, area {}, bbox {bbox}",
        s.triangles,
        s.segments,
        s.points,
        num(s.area as f32)
    )
    .unwrap();
    writeln!(
        out,
        "shapes {}, instances {}, meshes {}, appearances {}",
        t.shapes,
        t.instances.len(),
        t.meshes.len(),
        t.appearances.len()
    )
    .unwrap();
    for (i, m) in t.meshes.iter().enumerate() {
        let node = scene.node(m.node);
        writeln!(
            out,
            "mesh {i}: {}{}, {} triangles, {} segments, {} points, {} vertices, area {}{}{}{}",
            node.type_name(),
            node.def_name()
                .map(|d| format!(" \"{d}\""))
                .unwrap_or_default(),
            m.triangles().len(),
            m.segments().len(),
            m.point_count(),
            m.positions.len(),
            num(m.area() as f32),
            if m.solid { ", solid" } else { ", two-sided" },
            if m.colors.is_empty() { "" } else { ", colours" },
            if m.tex_coords.is_empty() {
                ""
            } else {
                ", texture coordinates"
            }
        )
        .unwrap();
        if m.positions.len() <= 40 {
            for (v, p) in m.positions.iter().enumerate() {
                let mut line = format!("  v{v} p({})", nums(p));
                if let Some(n) = m.normals.get(v) {
                    line += &format!(" n({})", nums(n));
                }
                if let Some(c) = m.colors.get(v) {
                    line += &format!(" c({})", nums(c));
                }
                if let Some(tc) = m.tex_coords.get(v) {
                    line += &format!(" t({})", nums(tc));
                }
                writeln!(out, "{line}").unwrap();
            }
            for t in m.triangles() {
                writeln!(out, "  triangle {} {} {}", t[0], t[1], t[2]).unwrap();
            }
            for l in m.segments() {
                writeln!(out, "  segment {} {}", l[0], l[1]).unwrap();
            }
        }
    }
    for (i, inst) in t.instances.iter().enumerate() {
        let path: Vec<&str> = inst
            .path
            .iter()
            .map(|&id| scene.node(id).type_name())
            .collect();
        let w = inst.world.w_axis;
        writeln!(
            out,
            "instance {i}: mesh {}, appearance {}, path {}, translation {}{}",
            inst.mesh.index(),
            inst.appearance
                .map_or("none".into(), |a| a.index().to_string()),
            path.join(" > "),
            nums(&[w.x, w.y, w.z]),
            if inst.reverses_winding() {
                ", mirrored"
            } else {
                ""
            }
        )
        .unwrap();
    }
    for a in &t.appearances {
        writeln!(
            out,
            "appearance: material {}, texture {}",
            a.material.is_some(),
            a.texture.is_some()
        )
        .unwrap();
    }
    for s in &t.skipped {
        writeln!(
            out,
            "skipped {} ({} place(s)): {}",
            s.type_name, s.places, s.reason
        )
        .unwrap();
    }
    out.push_str(warnings);
    out
}

/// Check the `# expect:` values; a mismatch is pushed onto `failures`.
fn check_expectations(name: &str, text: &str, t: &Tessellation, failures: &mut Vec<String>) {
    let Some(line) = text.lines().find_map(|l| l.strip_prefix("# expect:")) else {
        failures.push(format!("{name}: no `# expect:` line"));
        return;
    };
    let s = t.summary();
    for item in line.split(';').map(str::trim).filter(|i| !i.is_empty()) {
        let mut words = item.split_whitespace();
        let key = words.next().unwrap_or_default();
        let values: Vec<&str> = words.collect();
        let int = |v: usize| -> (bool, String) {
            let want: usize = values[0].parse().expect("an integer");
            (v == want, format!("{key} {v}, expected {want}"))
        };
        let (ok, message) = match key {
            "triangles" => int(s.triangles as usize),
            "segments" => int(s.segments as usize),
            "points" => int(s.points as usize),
            "warnings" => int(t.warnings.len()),
            "skipped" => int(t.skipped.len()),
            "meshes" => int(t.meshes.len()),
            "instances" => int(t.instances.len()),
            "area" => {
                let want: f64 = values[0].parse().expect("a number");
                let tolerance = match values.get(1) {
                    Some(p) => {
                        want * p
                            .trim_end_matches('%')
                            .parse::<f64>()
                            .expect("a percentage")
                            / 100.0
                    }
                    None => 1e-4 * want.max(1.0),
                };
                (
                    (s.area - want).abs() <= tolerance,
                    format!("area {}, expected {want} ± {tolerance}", s.area),
                )
            }
            "bbox" => {
                let want: Vec<f32> = values
                    .iter()
                    .map(|v| v.parse().expect("a number"))
                    .collect();
                match s.bounds {
                    Some([lo, hi]) => {
                        let got = [lo, hi].concat();
                        let ok = got
                            .iter()
                            .zip(&want)
                            .all(|(g, w)| (g - w).abs() <= 1e-4 * w.abs().max(1.0));
                        (
                            ok && want.len() == 6,
                            format!("bbox {got:?}, expected {want:?}"),
                        )
                    }
                    None => (false, format!("no bbox, expected {want:?}")),
                }
            }
            other => (false, format!("unknown expectation `{other}`")),
        };
        if !ok {
            failures.push(format!("{name}: {message}"));
        }
    }
}

#[test]
fn geometry_fixtures_match_their_hand_computed_values_and_goldens() {
    let files = common::fixtures("geometry");
    assert!(files.len() >= 20, "fixtures/geometry has too few files");
    let root = format!(
        "{}/",
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("fixtures")
            .display()
    );
    let mut failures = Vec::new();
    for path in files {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let text = std::fs::read_to_string(&path).expect("fixture is readable");
        let document =
            vrml_parser::parse(&text).unwrap_or_else(|e| panic!("{}", e.render((&name, &text))));
        let resolved = vrml_runtime::resolve(&document, &Default::default())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let t = vrml_geometry::tessellate(&resolved.scene, &Options::default())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        check_expectations(&name, &text, &t, &mut failures);
        // Every triangle winds counterclockwise toward its normals (all these have generated
        // normals), in world space, mirrored instances included; except a fan of a concave
        // polygon claimed convex, which folds over itself by nature.
        for tri in t.world_triangles().filter(|_| !name.ends_with("-fan.wrl")) {
            let [a, b, c] = tri.positions;
            let g = (b - a).cross(c - a);
            if g.length() > 1e-6 && tri.normals.iter().any(|n| n.dot(g) <= 0.0) {
                failures.push(format!(
                    "{name}: triangle {} of instance {} winds against its normals",
                    tri.triangle, tri.instance
                ));
                break;
            }
        }
        let warnings: String = t
            .warnings
            .iter()
            .map(|d| d.render((&name, &text), &[]))
            .collect();
        let actual = dump(&resolved.scene, &t, &warnings.replace(&root, ""));
        common::golden(
            &common::sibling(&path, ".expected.txt"),
            &actual,
            &mut failures,
        );
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
