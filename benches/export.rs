//! glTF writing throughput, in output bytes per second: `vrml_export::gltf::write` on
//! tessellated scenes (parsing, resolving and tessellating are outside the timing), to
//! `io::sink()` so that only the writer is measured. The big case is a 1000 × 1000 heightfield
//! like `../shared/peers/bench/gen_mesh.py`'s (2 M triangles, smooth), written as `.glb` and as
//! `.gltf` (base64); then 100 textured Spheres (PixelTexture, USE'd appearance).
//!
//! `stages/*` put the writer beside the rest of a conversion of the big mesh: `check` (parse and
//! resolve, what `wrl check` does), `tessellate`, and `convert_glb` (all of it, to a file-sized
//! `Vec`), so the ratio convert / check that the issue bounds (at most 2) can be read off.
//!
//! Run with `cargo bench --bench export`.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use vrml_export::gltf::{self, Container};

mod common;

fn scene(text: &str) -> vrml_runtime::Scene {
    let document = vrml_parser::parse(text).expect("parses");
    vrml_runtime::resolve(&document, &vrml_runtime::Options::default())
        .expect("resolves")
        .scene
}

fn write(
    scene: &vrml_runtime::Scene,
    t: &vrml_geometry::Tessellation,
    c: Container,
    out: &mut dyn std::io::Write,
) {
    gltf::write(scene, t, &vrml_export::Options::default(), c, out).expect("writes");
}

fn writer(c: &mut Criterion) {
    let mut group = c.benchmark_group("gltf_write");
    common::configure(&mut group, 3);
    let spheres: String = (0..100)
        .map(|k| format!("Transform {{ translation {k} 0 0 children Shape {{ appearance USE A geometry Sphere {{ radius {} }} }} }}\n", 1.0 + k as f32 * 0.01))
        .collect();
    let cases = [
        ("heightfield_1m", common::heightfield(1000, 1.2, false)),
        (
            "spheres_100_textured",
            format!(
                "#VRML V2.0 utf8\nShape {{ appearance DEF A Appearance {{ texture PixelTexture {{ image 2 2 3 0xFF0000 0x00FF00 0x0000FF 0xFFFFFF }} }} geometry Sphere {{}} }}\n{spheres}"
            ),
        ),
    ];
    for (name, text) in &cases {
        let scene = scene(text);
        let t = vrml_geometry::tessellate(&scene, &vrml_geometry::Options::default())
            .expect("tessellates");
        for (container, suffix) in [(Container::Binary, "glb"), (Container::Json, "gltf")] {
            let mut sized = Vec::new();
            write(&scene, &t, container, &mut sized);
            group.throughput(Throughput::Bytes(sized.len() as u64));
            group.bench_with_input(
                BenchmarkId::from_parameter(format!("{name}.{suffix}")),
                &(),
                |b, _| b.iter(|| write(black_box(&scene), &t, container, &mut std::io::sink())),
            );
        }
    }
    group.finish();
}

fn stages(c: &mut Criterion) {
    let mut group = c.benchmark_group("stages");
    common::configure(&mut group, 10);
    let text = common::heightfield(1000, 1.2, false);
    group.throughput(Throughput::Bytes(text.len() as u64));
    group.bench_function("check", |b| b.iter(|| scene(black_box(&text))));
    let s = scene(&text);
    let options = vrml_geometry::Options::default();
    group.bench_function("tessellate", |b| {
        b.iter(|| vrml_geometry::tessellate(black_box(&s), &options).expect("tessellates"))
    });
    drop(s);
    group.bench_function("convert_glb", |b| {
        b.iter(|| {
            let s = scene(black_box(&text));
            let t = vrml_geometry::tessellate(&s, &options).expect("tessellates");
            let mut out = Vec::with_capacity(64 << 20);
            write(&s, &t, Container::Binary, &mut out);
            out.len()
        })
    });
    group.finish();
}

criterion_group!(benches, writer, stages);
criterion_main!(benches);
