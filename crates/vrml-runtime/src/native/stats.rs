//! Test-only statistics: a golden hash and a Hurst-exponent estimator.

use super::noise;

/// FNV-1a (64-bit) over the little-endian bits of the values.
pub(crate) fn fnv1a(values: &[f32]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for v in values {
        for b in v.to_bits().to_le_bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    }
    h
}

/// The lags of the estimator.
const LAGS: std::ops::RangeInclusive<usize> = 2..=16;

/// Mean squared height difference against lag, pooled over profiles.
#[derive(Default)]
pub(crate) struct Msd {
    sum: [f64; 17],
    count: [u64; 17],
}

impl Msd {
    /// Adds every pair (h[i], h[i+d]) of one straight profile, for all lags d.
    pub(crate) fn add_profile(&mut self, h: &[f64]) {
        for d in LAGS {
            for w in h.windows(d + 1) {
                let diff = w[d] - w[0];
                self.sum[d] += diff * diff;
                self.count[d] += 1;
            }
        }
    }

    /// The least-squares slope of ln sqrt(MSD(d)) against ln d: for fractional Brownian
    /// motion, sqrt(MSD) grows as d^H.
    pub(crate) fn hurst(&self) -> f64 {
        let pts: Vec<(f64, f64)> = LAGS
            .map(|d| {
                assert!(self.count[d] > 0);
                let msd = self.sum[d] / self.count[d] as f64;
                ((d as f64).ln(), 0.5 * msd.ln())
            })
            .collect();
        let k = pts.len() as f64;
        let mx = pts.iter().map(|p| p.0).sum::<f64>() / k;
        let my = pts.iter().map(|p| p.1).sum::<f64>() / k;
        let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
        let sxx: f64 = pts.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
        sxy / sxx
    }
}

/// Exact 1-D midpoint displacement on 2^levels + 1 points: endpoints 0, the midpoint of each
/// segment the average of its ends plus scale·(u - 1/2), scale starting at 1 and shrinking by
/// 2^-hurst per level; the same noise law as the generators (stream 99, unused by them).
pub(crate) fn md1d(levels: u32, hurst: f64, seed: i32) -> Vec<f64> {
    let len = (1usize << levels) + 1;
    let noise = noise::fill(seed, 99, len);
    let mut h = vec![0.0; len];
    let (mut step, mut scale) = (len - 1, 1.0);
    let decay = 2f64.powf(-hurst);
    while step > 1 {
        let half = step / 2;
        for i in (half..len).step_by(step) {
            h[i] = (h[i - half] + h[i + half]) / 2.0 + scale * noise[i];
        }
        scale *= decay;
        step = half;
    }
    h
}

/// The estimator's reading on exact 1-D midpoint displacement, pooled over `seeds` profiles.
pub(crate) fn md1d_hurst(levels: u32, hurst: f64, seeds: i32) -> f64 {
    let mut msd = Msd::default();
    for seed in 0..seeds {
        msd.add_profile(&md1d(levels, hurst, seed));
    }
    msd.hurst()
}

#[test]
fn estimator_reads_a_straight_line_and_white_noise() {
    // A linear profile has sqrt(MSD) = slope·d: H = 1 exactly. Uncorrelated noise has a
    // lag-independent MSD: H = 0.
    let mut line = Msd::default();
    line.add_profile(&(0..100).map(|i| 0.3 * i as f64).collect::<Vec<_>>());
    assert!((line.hurst() - 1.0).abs() < 1e-12);
    let mut white = Msd::default();
    white.add_profile(&noise::fill(1, 98, 20_000));
    assert!(white.hurst().abs() < 0.02, "{}", white.hurst());
}
