//! X3D conversion against expansion on the 75 MB benchmark mesh (the peers' `gen_mesh.py
//! --vertices 1000000`, made by `wrl_suite::generate::mesh`), both measured in the same run, in
//! MB/s of source text:
//!
//! * `x3d/expand_mesh75mb`: what `wrl expand` does: parse, resolve, write the flat VRML.
//! * `x3d/convert_xml_mesh75mb`: what `wrl convert -o OUT.x3d` does: parse, resolve (the
//!   conversion checks the file first), convert the syntax tree, write the XML.
//! * `x3d/convert_classic_mesh75mb`: the same to `.x3dv`.
//! * `x3d/flatten_xml_mesh75mb`: `wrl convert --expand -o OUT.x3d`.
//!
//! Conversion must take at most twice the time of expansion.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};

mod common;
use vrml_runtime::{Options, WriteOptions};
use vrml_x3d::Encoding;
use wrl_suite::generate;

fn resolve(document: &vrml_parser::Document<'_>) -> vrml_runtime::Resolved {
    vrml_runtime::resolve(document, &Options::default()).expect("benchmark input resolves")
}

fn expand(text: &str) -> usize {
    let document = vrml_parser::parse(text).expect("benchmark input parses");
    let resolved = resolve(&document);
    let mut out = CountingSink(0);
    vrml_runtime::write_to(&resolved.scene, &WriteOptions::default(), &mut out).expect("writes");
    out.0
}

/// As `wrl convert` does it: the conversion as written (from the syntax tree) beside the
/// check (the resolve), on another thread; `--expand` flattens the resolved scene after it.
fn convert(text: &str, encoding: Encoding, flat: bool) -> usize {
    let document = vrml_parser::parse(text).expect("benchmark input parses");
    let options = vrml_x3d::Options::default();
    let (resolved, converted) = std::thread::scope(|s| {
        let converted = (!flat).then(|| s.spawn(|| vrml_x3d::convert(&document, &options).x3d));
        let resolved = resolve(&document);
        (resolved, converted.map(|h| h.join().expect("converts")))
    });
    let x3d = match converted {
        Some(x3d) => x3d,
        None => vrml_x3d::flatten(&resolved.scene, &options),
    };
    let mut out = CountingSink(0);
    vrml_x3d::write_to(&x3d, encoding, &mut out).expect("writes");
    out.0
}

/// Counts what is written and keeps nothing, as `-o /dev/null` would.
struct CountingSink(usize);

impl std::io::Write for CountingSink {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.0 += buf.len();
        Ok(buf.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

fn benches(c: &mut Criterion) {
    let mesh = generate::mesh(1_000_000);
    let mut group = c.benchmark_group("x3d");
    common::configure(&mut group, 20);
    group.throughput(Throughput::BytesDecimal(mesh.len() as u64));
    group.bench_function("expand_mesh75mb", |b| {
        b.iter(|| black_box(expand(black_box(&mesh))))
    });
    group.bench_function("convert_xml_mesh75mb", |b| {
        b.iter(|| black_box(convert(black_box(&mesh), Encoding::Xml, false)))
    });
    group.bench_function("convert_classic_mesh75mb", |b| {
        b.iter(|| black_box(convert(black_box(&mesh), Encoding::Classic, false)))
    });
    group.bench_function("flatten_xml_mesh75mb", |b| {
        b.iter(|| black_box(convert(black_box(&mesh), Encoding::Xml, true)))
    });
    group.finish();
}

criterion_group!(x3d_benches, benches);
criterion_main!(x3d_benches);
