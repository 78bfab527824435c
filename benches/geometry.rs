//! Tessellation throughput, in triangles per second: `vrml_geometry::tessellate` on resolved
//! scenes (parsing and resolving are outside the timing). The big IndexedFaceSet is a
//! heightfield of triangles like `../shared/peers/bench/gen_mesh.py`'s, smooth-shaded
//! (creaseAngle 1.2) and flat; then quads, an ElevationGrid, an Extrusion and Spheres.
//!
//! Run with `cargo bench --bench geometry`.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};

mod common;

fn scene(text: &str) -> vrml_runtime::Scene {
    let document = vrml_parser::parse(text).expect("parses");
    vrml_runtime::resolve(&document, &vrml_runtime::Options::default())
        .expect("resolves")
        .scene
}

fn tessellate(c: &mut Criterion) {
    let mut group = c.benchmark_group("tessellate");
    common::configure(&mut group, 3);
    let options = vrml_geometry::Options::default();
    let mut cases: Vec<(String, String)> = vec![
        (
            "ifs_triangles_smooth_100k".into(),
            common::heightfield(317, 1.2, false),
        ),
        (
            "ifs_triangles_smooth_1m".into(),
            common::heightfield(1000, 1.2, false),
        ),
        (
            "ifs_triangles_flat_1m".into(),
            common::heightfield(1000, 0.0, false),
        ),
        (
            "ifs_triangles_all_smooth_1m".into(),
            common::heightfield(1000, 3.2, false),
        ),
        (
            "ifs_quads_smooth_1m".into(),
            common::heightfield(1000, 1.2, true),
        ),
    ];
    let heights: String = (0..1000 * 1000)
        .map(|k| format!("{} ", (k % 37) as f32 * 0.01))
        .collect();
    cases.push((
        "elevation_grid_1m".into(),
        format!("#VRML V2.0 utf8\nShape {{ geometry ElevationGrid {{ xDimension 1000 zDimension 1000 creaseAngle 1 height [ {heights} ] }} }}\n"),
    ));
    let cross: String = (0..=64)
        .map(|k| {
            let a = std::f32::consts::TAU * k as f32 / 64.0;
            format!("{} {}, ", a.cos(), -a.sin())
        })
        .collect();
    let spine: String = (0..2000)
        .map(|k| {
            let a = k as f32 * 0.01;
            format!(
                "{} {} {}, ",
                10.0 * a.cos(),
                k as f32 * 0.01,
                10.0 * a.sin()
            )
        })
        .collect();
    cases.push((
        "extrusion_helix_256k".into(),
        format!("#VRML V2.0 utf8\nShape {{ geometry Extrusion {{ creaseAngle 1 crossSection [ {cross} ] spine [ {spine} ] }} }}\n"),
    ));
    let spheres: String = (0..100).map(|k| format!("Transform {{ translation {k} 0 0 children Shape {{ geometry Sphere {{ radius {} }} }} }}\n", 1.0 + k as f32 * 0.01)).collect();
    cases.push(("spheres_100".into(), format!("#VRML V2.0 utf8\n{spheres}")));
    for (name, text) in &cases {
        let scene = scene(text);
        let triangles = vrml_geometry::tessellate(&scene, &options)
            .expect("tessellates")
            .summary()
            .triangles;
        group.throughput(Throughput::Elements(triangles));
        group.bench_with_input(BenchmarkId::from_parameter(name), &scene, |b, scene| {
            b.iter(|| vrml_geometry::tessellate(black_box(scene), &options).expect("tessellates"))
        });
    }
    group.finish();
}

criterion_group!(benches, tessellate);
criterion_main!(benches);
