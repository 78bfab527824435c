//! Colouring by height: the bands of the paper's comparison figure (Demidov's painting, low to
//! high: blue, green, brown, white), blended smoothly instead of in hard steps, which would
//! draw contour lines across the facets.

/// The ramp's stops: (relative height, colour). Water up to 0.18, grass 0.28 to 0.45, rock
/// (brown) 0.6 to 0.72, snow from 0.86.
const STOPS: [(f32, [f32; 3]); 8] = [
    (0.00, [0.05, 0.15, 0.45]),
    (0.18, [0.15, 0.40, 0.75]),
    (0.28, [0.22, 0.55, 0.20]),
    (0.45, [0.30, 0.50, 0.15]),
    (0.60, [0.48, 0.36, 0.20]),
    (0.72, [0.52, 0.44, 0.36]),
    (0.86, [0.95, 0.95, 0.97]),
    (1.00, [1.00, 1.00, 1.00]),
];

/// The colour of relative height `t` in [0, 1] (clamped; NaN counts as 0).
///
/// Between two stops the colours are blended with smoothstep, so the ramp is continuous with
/// a continuous derivative: bands merge gradually instead of in visible steps.
pub fn height_color(t: f32) -> [f32; 3] {
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
    let k = STOPS
        .iter()
        .position(|s| t <= s.0)
        .unwrap_or(STOPS.len() - 1);
    if k == 0 {
        return STOPS[0].1;
    }
    let ((t0, a), (t1, b)) = (STOPS[k - 1], STOPS[k]);
    let s = (t - t0) / (t1 - t0);
    let s = s * s * (3.0 - 2.0 * s);
    // This form is exact at both ends, so the stops themselves are hit exactly.
    [0, 1, 2].map(|i| a[i] * (1.0 - s) + b[i] * s)
}

/// One colour per height: the heights are mapped linearly onto [0, 1] between their minimum
/// and maximum, so every mountain uses the whole ramp whatever its amplitude. A flat list
/// (or an empty one) is all water, the colour of 0.
pub fn colors_by_height(heights: &[f32]) -> Vec<[f32; 3]> {
    let (lo, hi) = heights
        .iter()
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), &h| {
            (lo.min(h), hi.max(h))
        });
    let range = f64::from(hi) - f64::from(lo);
    let scale = if range > 0.0 { 1.0 / range } else { 0.0 };
    heights
        .iter()
        .map(|&h| height_color(((f64::from(h) - f64::from(lo)) * scale) as f32))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ramp_hits_its_stops_and_is_continuous() {
        for (t, c) in STOPS {
            assert_eq!(height_color(t), c);
        }
        assert_eq!(height_color(-1.0), STOPS[0].1);
        assert_eq!(height_color(2.0), [1.0; 3]);
        assert_eq!(height_color(f32::NAN), STOPS[0].1);
        // No jumps: 10 000 steps change no channel by more than 0.002.
        let mut prev = height_color(0.0);
        for i in 1..=10_000 {
            let c = height_color(i as f32 / 10_000.0);
            for k in 0..3 {
                assert!((c[k] - prev[k]).abs() < 0.002, "t = {}", i as f32 / 1e4);
                assert!((0.0..=1.0).contains(&c[k]));
            }
            prev = c;
        }
    }

    #[test]
    fn low_is_blue_high_is_white() {
        let c = colors_by_height(&[-3.0, 5.0, 1.0]);
        assert_eq!(c[0], STOPS[0].1);
        assert_eq!(c[1], [1.0; 3]);
        assert!(c[0][2] > c[0][0] && c[0][2] > c[0][1], "blue");
        assert_eq!(c[2], height_color(0.5));
        assert_eq!(colors_by_height(&[2.0; 4]), vec![STOPS[0].1; 4]);
        assert!(colors_by_height(&[]).is_empty());
    }
}
