//! The TriangleGrid lattice and its IndexedFaceSet expansion (fractal.md section 1, Decision 1).

/// The lattice index of row `r`, column `c` (0 <= c <= r): `idx(r,c) = r(r+1)/2 + c`.
///
/// It does not depend on n, so the first m(m+1)/2 points of any grid form an m-row grid.
#[inline]
pub fn index(r: usize, c: usize) -> usize {
    r * (r + 1) / 2 + c
}

/// The number of points n(n+1)/2 of an n-row grid, `None` if it overflows `usize`.
pub fn point_count(n: usize) -> Option<usize> {
    // One of n and n+1 is even, so halving the even one first keeps the product exact.
    if n & 1 == 0 {
        (n / 2).checked_mul(n.checked_add(1)?)
    } else {
        n.checked_mul(n.checked_add(1)? / 2)
    }
}

/// [`point_count`] in u64, for the limit check (never overflows for n from an i32).
pub(crate) fn point_count_u64(n: usize) -> Option<u64> {
    let n = u64::try_from(n).ok()?;
    n.checked_mul(n + 1).map(|p| p / 2)
}

/// `Coordinate.point` in index order: (r,c) at `((n-1-r)·spacing, height[idx], c·spacing)`.
///
/// The apex idx(0,0) sits at (n-1, 0, 0) as in the paper; the footprint is the right isosceles
/// triangle (n-1,0,0), (0,0,0), (0,0,n-1) (hypothesis H1, adopted by Decision 1).
pub(crate) fn points(n: usize, spacing: f64, height: &[f32]) -> Vec<[f32; 3]> {
    debug_assert_eq!(Some(height.len()), point_count(n));
    let mut out = Vec::with_capacity(height.len());
    // Coordinates in f64 then rounded once, so x and z are the correctly rounded products.
    let z: Vec<f32> = (0..n).map(|c| (c as f64 * spacing) as f32).collect();
    for r in 0..n {
        let x = z[n - 1 - r];
        let row = &height[index(r, 0)..index(r + 1, 0)];
        out.extend(row.iter().zip(&z).map(|(&y, &z)| [x, y, z]));
    }
    out
}

/// `coordIndex` of the (n-1)² triangles, each `a b c -1`, in the order of section 1: per row r,
/// the up-triangles `idx(r,c), idx(r+1,c), idx(r+1,c+1)` for c = 0..=r, then the
/// down-triangles `idx(r,c), idx(r+1,c+1), idx(r,c+1)` for c = 0..r. With x = n-1-r both turn
/// counter-clockwise seen from +Y, VRML's default `ccw TRUE` (4.6.3.4).
///
/// The caller has checked n(n+1)/2 <= 2^31, so every index fits an i32.
pub(crate) fn coord_index(n: usize) -> Vec<i32> {
    let triangles = (n - 1) * (n - 1);
    let mut out = Vec::with_capacity(4 * triangles);
    for r in 0..n - 1 {
        let top = index(r, 0) as i32;
        let bottom = index(r + 1, 0) as i32;
        for c in 0..=r as i32 {
            out.extend([top + c, bottom + c, bottom + c + 1, -1]);
        }
        for c in 0..r as i32 {
            out.extend([top + c, bottom + c + 1, top + c + 1, -1]);
        }
    }
    out
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// (r, c) of a lattice index, by search; tests only.
    pub(crate) fn row_col(i: usize) -> (usize, usize) {
        let mut r = 0;
        while index(r + 1, 0) <= i {
            r += 1;
        }
        (r, i - index(r, 0))
    }

    fn triangles(coord_index: &[i32]) -> Vec<[usize; 3]> {
        assert_eq!(coord_index.len() % 4, 0);
        coord_index
            .chunks_exact(4)
            .map(|t| {
                assert_eq!(t[3], -1, "every face is a triangle followed by -1");
                [t[0] as usize, t[1] as usize, t[2] as usize]
            })
            .collect()
    }

    /// The y component of (b-a)×(c-a); it only depends on the xz projection.
    pub(crate) fn cross_y(p: &[[f32; 3]], t: [usize; 3]) -> f64 {
        let [a, b, c] = t.map(|i| p[i]);
        let (ux, uz) = (f64::from(b[0] - a[0]), f64::from(b[2] - a[2]));
        let (vx, vz) = (f64::from(c[0] - a[0]), f64::from(c[2] - a[2]));
        uz * vx - ux * vz
    }

    /// Checks a lattice mesh: triangle count, counter-clockwise, each edge joins lattice
    /// neighbours (so no vertex lies inside another triangle's edge: no T-junctions), interior
    /// edges are shared by exactly two triangles and boundary edges belong to one.
    pub(crate) fn check_mesh(n: usize, points: &[[f32; 3]], coord_index: &[i32]) {
        let tris = triangles(coord_index);
        assert_eq!(tris.len(), (n - 1) * (n - 1), "n = {n}");
        assert_eq!(Some(points.len()), point_count(n));
        let mut edges = Vec::with_capacity(3 * tris.len());
        for &t in &tris {
            assert!(t.iter().all(|&i| i < points.len()));
            assert!(
                cross_y(points, t) > 0.0,
                "n = {n}: {t:?} is not ccw from +Y"
            );
            for k in 0..3 {
                let (a, b) = (t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3]));
                let ((ra, ca), (rb, cb)) = (row_col(a), row_col(b));
                let step = (rb as isize - ra as isize, cb as isize - ca as isize);
                assert!(
                    matches!(step, (0, 1) | (1, 0) | (1, 1)),
                    "n = {n}: edge {a}-{b} is not a lattice edge"
                );
                edges.push((a, b));
            }
        }
        edges.sort_unstable();
        let mut i = 0;
        let mut boundary = 0;
        while i < edges.len() {
            let mut j = i;
            while j < edges.len() && edges[j] == edges[i] {
                j += 1;
            }
            let (a, b) = edges[i];
            let ((ra, ca), (rb, cb)) = (row_col(a), row_col(b));
            // The three sides of the big triangle: c = 0, c = r, r = n-1.
            let on_boundary =
                (ca == 0 && cb == 0) || (ca == ra && cb == rb) || (ra == n - 1 && rb == n - 1);
            let expected = if on_boundary { 1 } else { 2 };
            assert_eq!(j - i, expected, "n = {n}: edge {a}-{b}");
            boundary += usize::from(on_boundary);
            i = j;
        }
        assert_eq!(boundary, 3 * (n - 1));
        // Each undirected lattice edge appears: 3 n(n-1)/2 of them.
        assert_eq!(edges.len(), 3 * (n - 1) * (n - 1));
    }

    #[test]
    fn index_formula_and_corners() {
        let n = 7;
        assert_eq!(index(0, 0), 0);
        assert_eq!(index(n - 1, 0), n * (n - 1) / 2);
        assert_eq!(index(n - 1, n - 1), n * (n + 1) / 2 - 1);
        let mut expect = 0;
        for r in 0..n {
            for c in 0..=r {
                assert_eq!(index(r, c), expect);
                assert_eq!(row_col(expect), (r, c));
                expect += 1;
            }
        }
        assert_eq!(point_count(n), Some(expect));
        assert_eq!(point_count(usize::MAX), None);
        assert_eq!(point_count(usize::MAX / 2), None);
        assert_eq!(point_count_u64(1 << 31), Some((1 << 30) * ((1 << 31) + 1)));
    }

    #[test]
    fn flat_grids_are_consistent_ccw_meshes() {
        for n in (2..=70).chain([100, 129, 200]) {
            let h = vec![0.0; point_count(n).unwrap()];
            let p = points(n, 0.5, &h);
            check_mesh(n, &p, &coord_index(n));
            assert_eq!(p[0], [0.5 * (n - 1) as f32, 0.0, 0.0]);
            assert_eq!(p[index(n - 1, 0)], [0.0, 0.0, 0.0]);
            assert_eq!(p[index(n - 1, n - 1)], [0.0, 0.0, 0.5 * (n - 1) as f32]);
        }
    }
}
