//! Diamond-square on a square grid, FractMountain type 1 (fractal.md sections 2.3 and 8).
//!
//! As for MDTG, the enumeration ([`for_each_point`]) is separate from the arithmetic
//! ([`heights`]) so tests can instrument exactly what the generator runs.

use super::mdtg::level_scales;
use super::noise;

/// The side 2^k + 1 of the working grid for an n×n ElevationGrid: the smallest with
/// 2^k >= n - 1 (section 8; the result is cropped to n×n). `None` if it overflows.
pub(crate) fn side(n: usize) -> Option<u64> {
    let m = u64::try_from(n.checked_sub(1)?).ok()?;
    m.checked_next_power_of_two()?.checked_add(1)
}

/// Calls `emit(level, target, sources)` once for every point of a size×size grid (size =
/// 2^k + 1) except the four corners, level by level, with `target = z·size + x` and `sources`
/// the points it averages, all computed before:
/// * diamond step: the centre of each square of side `step`, from its corners in the order
///   (z-h, x-h), (z-h, x+h), (z+h, x-h), (z+h, x+h), h = step/2;
/// * square step: each edge midpoint, from its neighbours at distance h in the order up
///   (z-h), down (z+h), left (x-h), right (x+h), the three that exist on the border (no
///   wrap-around, so the mountain does not tile).
///
/// Square-step points only read corners and diamond centres, so within a step the order does
/// not matter. The order of `sources` fixes the floating-point sum, hence the output bits.
pub(crate) fn for_each_point(size: usize, mut emit: impl FnMut(usize, usize, &[usize])) {
    let mut step = size - 1;
    let mut level = 0;
    while step > 1 {
        let half = step / 2;
        for z in (half..size).step_by(step) {
            for x in (half..size).step_by(step) {
                let (up, down) = ((z - half) * size, (z + half) * size);
                let corners = [
                    up + x - half,
                    up + x + half,
                    down + x - half,
                    down + x + half,
                ];
                emit(level, z * size + x, &corners);
            }
        }
        for z in (0..size).step_by(half) {
            // Rows on the coarse lattice hold midpoints at odd multiples of half, the rows in
            // between at even multiples.
            let first = if (z / half) & 1 == 0 { half } else { 0 };
            for x in (first..size).step_by(step) {
                let mut sources = [0; 4];
                let mut k = 0;
                let mut push = |at: usize| {
                    sources[k] = at;
                    k += 1;
                };
                if z >= half {
                    push((z - half) * size + x);
                }
                if z + half < size {
                    push((z + half) * size + x);
                }
                if x >= half {
                    push(z * size + x - half);
                }
                if x + half < size {
                    push(z * size + x + half);
                }
                emit(level, z * size + x, &sources[..k]);
            }
        }
        step = half;
        level += 1;
    }
}

/// The diamond-square heights of the size×size working grid, row-major in z.
///
/// The four corners are 0; every other point is the average of its sources plus
/// `scale·noise(z·size + x)`, the noise uniform on [-1/2, 1/2) (section 7, stream 1). The
/// scale starts at `amplitude` and is multiplied by `decay` = 2^-H once per full level, after
/// the square step (the common statement of section 2.3, rather than Saupe's 2^(-H/2) per
/// half-step; the product over a level is the same).
pub(crate) fn heights(size: usize, amplitude: f64, decay: f64, seed: i32) -> Vec<f64> {
    // Every point is written exactly once, so its slot can hold its own noise until then.
    let mut g = noise::fill(seed, noise::DIAMOND_SQUARE, size * size);
    let last = size - 1;
    for corner in [0, last, last * size, last * size + last] {
        g[corner] = 0.0;
    }
    let scales = level_scales(last.trailing_zeros(), amplitude, decay);
    for_each_point(size, |level, target, sources| {
        let sum: f64 = sources.iter().map(|&s| g[s]).sum();
        g[target] = sum / sources.len() as f64 + scales[level] * g[target];
    });
    g
}

#[cfg(test)]
mod tests {
    use super::super::stats;
    use super::super::{DEFAULT_MAX_POINTS, FractMountain, Geometry, Grid, fract_mountain};
    use super::*;

    #[test]
    fn working_grid_sides() {
        let sides: Vec<u64> = [2, 3, 4, 5, 6, 9, 10, 17, 100, 1025]
            .iter()
            .map(|&n| side(n).unwrap())
            .collect();
        assert_eq!(sides, [2, 3, 5, 5, 9, 9, 17, 17, 129, 1025]);
        assert_eq!(side(0), None);
    }

    #[test]
    fn every_point_is_assigned_exactly_once_from_assigned_sources() {
        for k in 0..=9 {
            let size = (1usize << k) + 1;
            const UNSET: usize = usize::MAX;
            let mut set_at = vec![UNSET; size * size];
            let last = size - 1;
            for corner in [0, last, last * size, last * size + last] {
                set_at[corner] = 0;
            }
            let mut square_step_sources = 0;
            for_each_point(size, |level, target, sources| {
                assert_eq!(set_at[target], UNSET, "size {size}: {target} set twice");
                assert!(matches!(sources.len(), 3 | 4));
                // Sources were set before: at an earlier level, or by this level's diamond
                // step (then the target is a square-step point with stamp level + 1 below).
                for &s in sources {
                    assert!(set_at[s] <= 2 * level + 1, "size {size}: unset source");
                }
                let diamond = sources.iter().all(|&s| set_at[s] <= 2 * level);
                if !diamond {
                    square_step_sources += 1;
                }
                set_at[target] = 2 * level + if diamond { 1 } else { 2 };
            });
            assert!(set_at.iter().all(|&l| l != UNSET), "size {size}");
            // Level l has 4^l diamond centres; every other non-corner point is a square-step
            // point, which reads at least one centre of its own level.
            let centres: usize = (0..k).map(|l| 1usize << (2 * l)).sum();
            if k > 0 {
                assert_eq!(square_step_sources, size * size - 4 - centres);
            }
        }
    }

    fn grid(n: i32, roughness: f32, seed: i32) -> Grid {
        let p = FractMountain {
            kind: 1,
            n,
            roughness,
            seed,
            ..FractMountain::default()
        };
        match fract_mountain(&p, DEFAULT_MAX_POINTS).unwrap() {
            Geometry::ElevationGrid(g) => g,
            Geometry::IndexedFaceSet(_) => unreachable!("type 1"),
        }
    }

    #[test]
    fn crops_the_working_grid_and_keeps_the_corner() {
        for n in [2, 3, 5, 7, 20, 33, 60] {
            let g = grid(n, 1.0, 4);
            let n = n as usize;
            assert_eq!(g.height.len(), n * n);
            let size = side(n).unwrap() as usize;
            let full = heights(size, 0.5 * (n - 1) as f64, 0.5, 4);
            for j in 0..n {
                for i in 0..n {
                    assert_eq!(g.height[i + j * n], full[j * size + i] as f32);
                }
            }
            // Corner (0,0) is a working-grid corner; when no cropping happens, all four are.
            assert_eq!(g.height[0], 0.0);
            if size == n {
                let l = n - 1;
                assert_eq!(
                    [g.height[l], g.height[l * n], g.height[l * n + l]],
                    [0.0; 3]
                );
            }
        }
    }

    #[test]
    fn same_seed_same_bytes_other_seed_other_grid() {
        assert_eq!(grid(40, 1.0, 1), grid(40, 1.0, 1));
        assert_ne!(grid(40, 1.0, 1).height, grid(40, 1.0, 2).height);
        assert_ne!(grid(40, 1.0, 1).height, grid(40, 2.0, 1).height);
    }

    #[test]
    fn golden_hashes() {
        // FNV-1a over the f32 bits of `height`; pins the algorithm (see mdtg's golden test).
        let cases = [
            ((33, 1.0, 0), 11632796927981774096),
            ((20, 2.0, 5), 11169144187875611391),
            ((257, 1.5, -1), 10370843611992662975),
        ];
        for ((n, roughness, seed), expected) in cases {
            let g = grid(n, roughness, seed);
            assert_eq!(stats::fnv1a(&g.height), expected, "n = {n}");
        }
    }

    fn row_hurst(n: i32, roughness: f32, seeds: std::ops::Range<i32>) -> f64 {
        let mut msd = stats::Msd::default();
        for seed in seeds {
            let g = grid(n, roughness, seed);
            for row in g.height.chunks_exact(n as usize) {
                let row: Vec<f64> = row.iter().map(|&v| f64::from(v)).collect();
                msd.add_profile(&row);
            }
        }
        msd.hurst()
    }

    #[test]
    fn rows_follow_the_fractal_law_loosely() {
        // Diamond-square rows are not 1-D midpoint displacement (square-step points average
        // four neighbours, two of them off the row), so only a loose check: the same
        // estimator as for MDTG, compared with the 1-D reference within 0.15, and the two
        // roughness values clearly apart.
        let smooth = row_hurst(257, 1.0, 0..4);
        let rough = row_hurst(257, 2.0, 0..4);
        let smooth_ref = stats::md1d_hurst(8, 1.0, 64);
        let rough_ref = stats::md1d_hurst(8, 0.5, 64);
        println!(
            "diamond-square rows: H=1 reads {smooth:.3} (1-D {smooth_ref:.3}), H=0.5 reads {rough:.3} (1-D {rough_ref:.3})"
        );
        assert!(
            (smooth - smooth_ref).abs() < 0.15,
            "{smooth} vs {smooth_ref}"
        );
        assert!((rough - rough_ref).abs() < 0.15, "{rough} vs {rough_ref}");
        assert!(smooth - rough > 0.25, "{smooth} vs {rough}");
    }
}
