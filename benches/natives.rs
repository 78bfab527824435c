//! Native generator throughput, in points per second: FractMountain type 0 (MDTG on the
//! triangle grid, expanded to IndexedFaceSet data) and type 1 (diamond-square ElevationGrid),
//! generation only (the printer is measured elsewhere).
//!
//! Samples are few and flat so that `cargo bench --bench natives` stays quick; n = 4097
//! (8.4 million points) shows that the cost stays linear in the output.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};

mod common;
use vrml_runtime::native::{
    DEFAULT_MAX_POINTS, FractMountain, TriangleGrid, fract_mountain, triangle_grid,
};

fn natives(c: &mut Criterion) {
    let mut group = c.benchmark_group("natives");
    common::configure(&mut group, 2);
    for (kind, sizes) in [(0, &[257, 1025, 4097][..]), (1, &[257, 1025][..])] {
        for &n in sizes {
            let p = FractMountain {
                kind,
                n,
                roughness: 1.5,
                seed: 1,
                ..FractMountain::default()
            };
            let n = n as u64;
            let points = if kind == 0 { n * (n + 1) / 2 } else { n * n };
            group.throughput(Throughput::Elements(points));
            let id = BenchmarkId::new(format!("fract_mountain_type{kind}"), n);
            group.bench_with_input(id, &p, |b, p| {
                b.iter(|| fract_mountain(black_box(p), DEFAULT_MAX_POINTS))
            });
        }
    }
    // With colours and normals, the most a FractMountain can ask for.
    let p = FractMountain {
        n: 1025,
        color_by_height: true,
        normals: true,
        ..FractMountain::default()
    };
    group.throughput(Throughput::Elements(1025 * 1026 / 2));
    group.bench_with_input(
        BenchmarkId::new("fract_mountain_type0_colors_normals", 1025),
        &p,
        |b, p| b.iter(|| fract_mountain(black_box(p), DEFAULT_MAX_POINTS)),
    );
    // TriangleGrid alone: the lattice expansion without the midpoint displacement.
    let t = TriangleGrid {
        n: 1025,
        height: vec![1.0; 1025 * 1026 / 2],
        ..TriangleGrid::default()
    };
    group.bench_with_input(BenchmarkId::new("triangle_grid", 1025), &t, |b, t| {
        b.iter(|| triangle_grid(black_box(t), DEFAULT_MAX_POINTS))
    });
    group.finish();
}

/// A scene with one FractMountain of each size resolved (generated and expanded into an
/// IndexedFaceSet) and written by the resolved printer: the whole `wrl mountain` job but the
/// file system.
fn expand_and_write(c: &mut Criterion) {
    let mut group = c.benchmark_group("mountain_expand_write");
    common::configure(&mut group, 3);
    for n in [257u64, 1025] {
        let text = format!(
            "#VRML V2.0 utf8\nShape {{ geometry FractMountain {{ n {n} roughness 1.2 seed 1 }} }}\n"
        );
        group.throughput(Throughput::Elements(n * (n + 1) / 2));
        group.bench_with_input(BenchmarkId::from_parameter(n), &text, |b, text| {
            b.iter(|| {
                let document = vrml_parser::parse(text).expect("parses");
                let resolved = vrml_runtime::resolve(&document, &vrml_runtime::Options::default())
                    .expect("resolves");
                black_box(
                    vrml_runtime::write(&resolved.scene, &vrml_runtime::WriteOptions::default())
                        .len(),
                )
            })
        });
    }
    group.finish();
}

criterion_group!(benches, natives, expand_and_write);
criterion_main!(benches);
