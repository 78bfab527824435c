//! MDTG: midpoint displacement on the triangle grid, FractMountain type 0 (fractal.md sections
//! 3.2 and 4 option A).
//!
//! The lattice enumeration ([`for_each_midpoint`]) is separate from the arithmetic
//! ([`heights`]) so that tests can instrument the very enumeration the generator runs.

use super::lattice::{index, point_count};
use super::noise;

/// Where a fine lattice index of one axis lands, at one level of section 4 option A.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Axis {
    /// Even fine index: a position of the coarse level, already computed.
    Coarse,
    /// Odd fine index at a position no coarse index has: a new midpoint.
    New,
    /// Odd fine index that rounds onto a coarse position (only when n-1 is not a power of two,
    /// at the last level): nothing new, skipped.
    Dup,
}

/// The number of levels, L = ceil(log2(n-1)); 0 for n = 2 (just the three corners).
fn level_count(m: usize) -> u32 {
    if m <= 1 {
        0
    } else {
        usize::BITS - (m - 1).leading_zeros()
    }
}

/// p(l, j) = round(j·m / 2^l), rounding half up, in integers (section 4 A).
#[inline]
fn rounded(j: usize, m: usize, l: u32) -> usize {
    // j <= 2^l < 2m, so 2jm + 2^l < 4m² + 2m fits in u64 for any m from an i32.
    ((2 * j as u64 * m as u64 + (1u64 << l)) >> (l + 1)) as usize
}

/// Calls `emit(level, mid, a, b)` once for every lattice point except the three corners, level
/// by level (0 first): `mid` is the new point's index and `a`, `b` the endpoints of the coarse
/// edge it splits, both computed at an earlier level.
///
/// Level l refines the lattice of positions p(l, ·) on each axis to p(l+1, ·), and a fine index
/// pair (I, J), J <= I, is classified per axis:
/// * (Coarse, New): midpoint of the row edge (r, lo)-(r, hi) of the coarse lattice;
/// * (New, Coarse): midpoint of the column edge (lo, c)-(hi, c);
/// * (New, New): midpoint of the diagonal edge (lo_r, lo_c)-(hi_r, hi_c);
/// * anything else is a coarse point or a duplicate of one of the above.
///
/// This is section 3.2's edge enumeration (each coarse edge visited once) mapped through the
/// rounding of option A. When n-1 = 2^k, p(l, j) = j·2^(k-l), there are no duplicates and the
/// result is exactly section 3.2. Otherwise, at the last level an odd index may round onto a
/// coarse position; section 4 says to skip points already assigned. Here the skip is made
/// canonical instead of order-dependent: a point whose row (column) is a coarse position is the
/// midpoint of its row (column) edge, which contains it exactly, and never of a diagonal.
///
/// Exactly once: p(l+1, ·) is strictly increasing on odd indices (its step m/2^(l+1) >= 1/2),
/// so a position is new on an axis for one odd index only, and a point (r, c) is new at the
/// first level where both r and c are positions; its kind is then fixed by which of r, c were
/// positions before. Every position 0..=m is reached at the last level (step <= 1).
pub(crate) fn for_each_midpoint(n: usize, mut emit: impl FnMut(usize, usize, usize, usize)) {
    let m = n - 1;
    let mut pos = Vec::new();
    let mut kind = Vec::new();
    for level in 0..level_count(m) {
        let fine = level + 1;
        let count = 1usize << fine; // fine indices 0..=count
        pos.clear();
        pos.extend((0..=count).map(|j| rounded(j, m, fine)));
        kind.clear();
        kind.extend((0..=count).map(|j| {
            if j & 1 == 0 {
                Axis::Coarse
            } else if pos[j] == pos[j - 1] || pos[j] == pos[j + 1] {
                Axis::Dup
            } else {
                Axis::New
            }
        }));
        let level = level as usize;
        for i in 0..=count {
            let base = index(pos[i], 0);
            match kind[i] {
                Axis::Dup => {}
                Axis::Coarse => {
                    // Row edges: odd J < I (J = I is impossible: I is even).
                    for j in (1..i).step_by(2) {
                        if kind[j] == Axis::New {
                            emit(level, base + pos[j], base + pos[j - 1], base + pos[j + 1]);
                        }
                    }
                }
                Axis::New => {
                    let lo = index(pos[i - 1], 0);
                    let hi = index(pos[i + 1], 0);
                    for j in 0..=i {
                        match kind[j] {
                            Axis::Coarse => emit(level, base + pos[j], lo + pos[j], hi + pos[j]),
                            Axis::New => {
                                emit(level, base + pos[j], lo + pos[j - 1], hi + pos[j + 1]);
                            }
                            Axis::Dup => {}
                        }
                    }
                }
            }
        }
    }
}

/// The MDTG heights of an n-row grid, in index order (section 3.2 with section 4 A).
///
/// The three corners are 0 (Decision 4). Every other point is
/// `(h[a] + h[b])/2 + scale_l·noise(idx)`, with `scale_0 = amplitude` and
/// `scale_{l+1} = scale_l·decay`: the level-based scale of section 4 A, also for the uneven
/// splits of the last level when n-1 is not a power of two. The noise is uniform on [-1/2, 1/2),
/// keyed by the point's index (section 7).
pub(crate) fn heights(n: usize, amplitude: f64, decay: f64, seed: i32) -> Vec<f64> {
    let count = point_count(n).unwrap_or(0); // the caller checked the count
    // Every point is written exactly once, so its slot can hold its own noise until then.
    let mut h = noise::fill(seed, noise::MDTG, count);
    let m = n - 1;
    for corner in [index(0, 0), index(m, 0), index(m, m)] {
        h[corner] = 0.0;
    }
    let scales = level_scales(level_count(m), amplitude, decay);
    for_each_midpoint(n, |level, mid, a, b| {
        h[mid] = (h[a] + h[b]) / 2.0 + scales[level] * h[mid];
    });
    h
}

/// `scale_l = amplitude·decay^l`, multiplied level by level (section 7.4).
pub(crate) fn level_scales(levels: u32, amplitude: f64, decay: f64) -> Vec<f64> {
    std::iter::successors(Some(amplitude), |s| Some(s * decay))
        .take(levels as usize)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::super::lattice::tests::{check_mesh, cross_y};
    use super::super::stats;
    use super::super::{FractMountain, Geometry, fract_mountain};
    use super::*;

    /// Runs the enumeration with a sentinel per point: every endpoint was set at an earlier
    /// level, no point is set twice, none is left. Returns the number of points per level.
    fn check_exactly_once(n: usize) -> Vec<usize> {
        const UNSET: usize = usize::MAX;
        let count = point_count(n).unwrap();
        let mut set_at = vec![UNSET; count];
        let m = n - 1;
        for corner in [index(0, 0), index(m, 0), index(m, m)] {
            set_at[corner] = 0; // "level -1", stored shifted by one
        }
        let mut per_level = Vec::new();
        for_each_midpoint(n, |level, mid, a, b| {
            assert_eq!(set_at[mid], UNSET, "n = {n}: point {mid} set twice");
            assert!(
                set_at[a] <= level && set_at[b] <= level,
                "n = {n}: unset endpoint"
            );
            assert!(a != b && a != mid && b != mid);
            set_at[mid] = level + 1;
            if per_level.len() <= level {
                per_level.resize(level + 1, 0);
            }
            per_level[level] += 1;
        });
        assert!(
            set_at.iter().all(|&l| l != UNSET),
            "n = {n}: point left unset"
        );
        per_level
    }

    #[test]
    fn every_point_is_assigned_exactly_once() {
        for n in (2..=300).chain([513, 1000, 1025, 1026, 2000]) {
            let per_level = check_exactly_once(n);
            assert_eq!(per_level.len() as u32, level_count(n - 1));
            assert_eq!(per_level.iter().sum::<usize>() + 3, n * (n + 1) / 2);
        }
        // Section 3.2: 3, 9, 30, 108, 408 new points per level for n = 33.
        assert_eq!(check_exactly_once(33), [3, 9, 30, 108, 408]);
    }

    /// Section 3.2 transcribed literally (power-of-two n-1 only), with a NaN sentinel and the
    /// per-key noise evaluation instead of the bulk one.
    fn section_3_2(n: usize, amplitude: f64, decay: f64, seed: i32) -> Vec<f64> {
        let mut h = vec![f64::NAN; point_count(n).unwrap()];
        let m = n - 1;
        for corner in [index(0, 0), index(m, 0), index(m, m)] {
            h[corner] = 0.0;
        }
        let (mut step, mut scale) = (m, amplitude);
        while step > 1 {
            let half = step / 2;
            let mut emitted = Vec::new();
            for r in (0..=m).step_by(step) {
                for c in (0..=r).step_by(step) {
                    if c + step <= r {
                        emitted.push(((r, c + half), (r, c), (r, c + step)));
                    }
                    if r + step <= m {
                        emitted.push(((r + half, c), (r, c), (r + step, c)));
                        emitted.push(((r + half, c + half), (r, c), (r + step, c + step)));
                    }
                }
            }
            for ((mr, mc), (ar, ac), (br, bc)) in emitted {
                let (mid, a, b) = (index(mr, mc), index(ar, ac), index(br, bc));
                assert!(h[mid].is_nan() && !h[a].is_nan() && !h[b].is_nan());
                h[mid] = (h[a] + h[b]) / 2.0 + scale * noise::at(seed, noise::MDTG, mid as u64);
            }
            scale *= decay;
            step = half;
        }
        assert!(h.iter().all(|v| !v.is_nan()));
        h
    }

    #[test]
    fn equals_section_3_2_when_n_minus_1_is_a_power_of_two() {
        for n in [2, 3, 5, 9, 17, 33, 65] {
            let fast = heights(n, 10.0, 0.5f64.sqrt(), 5);
            let reference = section_3_2(n, 10.0, 0.5f64.sqrt(), 5);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&fast), bits(&reference), "n = {n}");
        }
    }

    #[test]
    fn in_place_noise_equals_per_key_noise_for_any_n() {
        // The generator keeps each point's noise in its own slot until the point is computed;
        // recompute with a separate per-key noise and a NaN sentinel and compare bit for bit.
        for n in [4, 6, 7, 10, 31, 50, 70] {
            let (amplitude, decay, seed) = (3.0, 0.6, -9);
            let fast = heights(n, amplitude, decay, seed);
            let mut h = vec![f64::NAN; point_count(n).unwrap()];
            for corner in [index(0, 0), index(n - 1, 0), index(n - 1, n - 1)] {
                h[corner] = 0.0;
            }
            let scales = level_scales(level_count(n - 1), amplitude, decay);
            for_each_midpoint(n, |level, mid, a, b| {
                assert!(h[mid].is_nan() && !h[a].is_nan() && !h[b].is_nan());
                let u = noise::at(seed, noise::MDTG, mid as u64);
                h[mid] = (h[a] + h[b]) / 2.0 + scales[level] * u;
            });
            assert_eq!(fast, h, "n = {n}");
        }
    }

    fn mountain(n: i32, roughness: f32, seed: i32) -> super::super::Mesh {
        let p = FractMountain {
            n,
            roughness,
            seed,
            ..FractMountain::default()
        };
        match fract_mountain(&p, super::super::DEFAULT_MAX_POINTS).unwrap() {
            Geometry::IndexedFaceSet(m) => m,
            Geometry::ElevationGrid(_) => unreachable!("type 0"),
        }
    }

    #[test]
    fn mountains_are_consistent_ccw_meshes_with_zero_corners() {
        for n in (2..=70).chain([100, 129, 130]) {
            let mesh = mountain(n, 1.5, n);
            let u = n as usize;
            check_mesh(u, &mesh.points, &mesh.coord_index);
            let top = (n - 1) as f32;
            assert_eq!(mesh.points[index(0, 0)], [top, 0.0, 0.0]);
            assert_eq!(mesh.points[index(u - 1, 0)], [0.0, 0.0, 0.0]);
            assert_eq!(mesh.points[index(u - 1, u - 1)], [0.0, 0.0, top]);
            // Displaced points are really displaced (n >= 3 has midpoints).
            assert_eq!(mesh.points.iter().any(|p| p[1] != 0.0), n >= 3);
            // Orientation with the generated heights, in 3D: (b-a)×(c-a) has y > 0.
            for t in mesh.coord_index.chunks_exact(4) {
                let t = [t[0] as usize, t[1] as usize, t[2] as usize];
                assert!(cross_y(&mesh.points, t) > 0.0);
            }
        }
    }

    #[test]
    fn displacements_stay_within_half_the_amplitude_sum() {
        // |h| <= sum over levels of amplitude/2·decay^l: averages never grow, noise adds at
        // most scale/2 per level.
        for n in [9, 40, 65] {
            let (amplitude, decay) = (8.0, 0.5);
            let bound: f64 = level_scales(level_count(n - 1), amplitude, decay)
                .iter()
                .map(|s| s / 2.0)
                .sum();
            let h = heights(n, amplitude, decay, 1);
            assert!(h.iter().all(|v| v.abs() <= bound));
            // The first level's three midpoints are the corners' average (0) plus
            // amplitude·noise, so they lie in [-4, 4).
            let m = n - 1;
            for mid in [index(m / 2, 0), index(m / 2, m / 2), index(m, m / 2)] {
                assert!((-4.0..4.0).contains(&h[mid]) && h[mid] != 0.0);
            }
        }
    }

    #[test]
    fn same_seed_same_bytes_other_seed_other_mountain() {
        let a = mountain(97, 1.0, 42);
        assert_eq!(a, mountain(97, 1.0, 42));
        let b = mountain(97, 1.0, 43);
        assert_eq!(a.coord_index, b.coord_index);
        let differ = a.points.iter().zip(&b.points).filter(|(p, q)| p != q);
        assert!(
            differ.count() > 4000,
            "almost every non-corner point changes"
        );
        assert_ne!(a.points, mountain(97, 2.0, 42).points);
    }

    #[test]
    fn golden_hashes() {
        // FNV-1a over the f32 bits of the heights. These pin the algorithm: if one changes, the
        // generated mountains changed, which must be a deliberate, documented decision.
        let cases = [
            ((33, 1.0, 0), 1292855708970457225),
            ((64, 2.0, 7), 11569315136142878439),
            ((100, 1.5, -3), 18312526068267486021),
            ((257, 1.0, 12345), 4838272570144076028),
        ];
        for ((n, roughness, seed), expected) in cases {
            let mesh = mountain(n, roughness, seed);
            let y: Vec<f32> = mesh.points.iter().map(|p| p[1]).collect();
            assert_eq!(
                stats::fnv1a(&y),
                expected,
                "n = {n}, roughness = {roughness}, seed = {seed}"
            );
        }
    }

    /// MSD estimator of section-5 fractal law along lattice rows: increments h(r, c+d) - h(r, c)
    /// over every row, pooled over seeds.
    fn row_hurst(n: i32, roughness: f32, seeds: std::ops::Range<i32>) -> f64 {
        let mut msd = stats::Msd::default();
        for seed in seeds {
            let mesh = mountain(n, roughness, seed);
            let n = n as usize;
            for r in 0..n {
                let row: Vec<f64> = mesh.points[index(r, 0)..index(r + 1, 0)]
                    .iter()
                    .map(|p| f64::from(p[1]))
                    .collect();
                msd.add_profile(&row);
            }
        }
        msd.hurst()
    }

    #[test]
    fn rows_follow_the_fractal_law() {
        // Calibration: along a coarse lattice row the construction *is* 1-D midpoint
        // displacement (row midpoints come only from the two row endpoints, section 3.2), and
        // other rows average two such profiles plus fresh noise. So the reference for the
        // estimator, with its bias at small lags (MD is smooth below the finest level), is an
        // exact 1-D midpoint displacement with the same noise law, decay and level count,
        // measured by the same estimator: it reads 0.84 at H = 1 and 0.50 at H = 0.5. The
        // triangle grid reads 0.82-0.85 and 0.45-0.48 over five disjoint sets of six seeds,
        // so it must be within 0.1 of the reference (a wrong decay, e.g. 2^(-H/2) or 2^(-2H)
        // per level, moves the H = 0.5 reading by 0.2 or more), and the two roughness values
        // must be far apart (the law's gap is 0.5; the estimator shrinks it to about 0.37).
        let seeds = 0..6;
        let smooth = row_hurst(257, 1.0, seeds.clone());
        let rough = row_hurst(257, 2.0, seeds);
        let smooth_ref = stats::md1d_hurst(8, 1.0, 64);
        let rough_ref = stats::md1d_hurst(8, 0.5, 64);
        println!(
            "MDTG rows: H=1 reads {smooth:.3} (1-D {smooth_ref:.3}), H=0.5 reads {rough:.3} (1-D {rough_ref:.3})"
        );
        assert!(
            (smooth - smooth_ref).abs() < 0.1,
            "{smooth} vs {smooth_ref}"
        );
        assert!((rough - rough_ref).abs() < 0.1, "{rough} vs {rough_ref}");
        assert!(smooth - rough > 0.25, "{smooth} vs {rough}");
    }
}
