//! What the benchmarks share.

use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, SamplingMode};
use std::time::Duration;

/// Few flat samples and short times: the inputs are big and each run takes milliseconds to
/// seconds, so ten samples are a stable median and the whole suite stays a few minutes.
pub fn configure(group: &mut BenchmarkGroup<'_, WallTime>, seconds: u64) {
    group
        .sample_size(10)
        .sampling_mode(SamplingMode::Flat)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(seconds));
}

/// A side x side heightfield as an IndexedFaceSet of triangles (`a c b -1 b c d -1`) or quads,
/// white and two-sided, with the given creaseAngle. Not every benchmark uses it.
#[allow(dead_code)]
pub fn heightfield(side: usize, crease: f32, quads: bool) -> String {
    let mut text = format!(
        "#VRML V2.0 utf8\nShape {{ appearance Appearance {{ material Material {{ diffuseColor 1 1 1 }} }}\n geometry IndexedFaceSet {{ solid FALSE creaseAngle {crease} coord Coordinate {{ point [\n"
    );
    for j in 0..side {
        for i in 0..side {
            // A deterministic bumpy surface: a hash of the grid position.
            let h = ((i.wrapping_mul(2654435761) ^ j.wrapping_mul(40503)) % 1000) as f32 / 500.0;
            text += &format!(
                "{} {} {},\n",
                i as f32 * 0.02,
                h * 0.05 + (i as f32 * 0.01).sin(),
                j as f32 * 0.02
            );
        }
    }
    text += "] }\ncoordIndex [\n";
    for j in 0..side - 1 {
        for i in 0..side - 1 {
            let a = i + j * side;
            let (b, c, d) = (a + 1, a + side, a + side + 1);
            if quads {
                text += &format!("{a} {c} {d} {b} -1\n");
            } else {
                text += &format!("{a} {c} {b} -1 {b} {c} {d} -1\n");
            }
        }
    }
    text += "] } }\n";
    text
}
