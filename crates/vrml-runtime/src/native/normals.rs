//! Per-vertex normals: the area-weighted average of the adjacent faces' normals, normalised.
//!
//! Weighting by area is what the plain cross product gives for free, and it keeps a sliver
//! triangle from tilting the normal of a vertex as much as a large face would.

use glam::Vec3;

/// Unit normals for the vertices of a triangle mesh whose `coord_index` is a list of
/// triangles `a b c -1` (the form [`super::Mesh`] uses). Faces with an index out of range or a
/// size other than three are ignored; a vertex touching no face gets +Y.
pub fn mesh_normals(points: &[[f32; 3]], coord_index: &[i32]) -> Vec<[f32; 3]> {
    let mut sum = vec![Vec3::ZERO; points.len()];
    let vertex = |i: i32| usize::try_from(i).ok().filter(|&i| i < points.len());
    for face in coord_index.split(|&i| i == -1) {
        let &[a, b, c] = face else { continue };
        let (Some(a), Some(b), Some(c)) = (vertex(a), vertex(b), vertex(c)) else {
            continue;
        };
        let [pa, pb, pc] = [a, b, c].map(|i| Vec3::from_array(points[i]));
        // |(b-a)×(c-a)| is twice the area; counter-clockwise faces point along it (4.6.3.4).
        let n = (pb - pa).cross(pc - pa);
        for i in [a, b, c] {
            sum[i] += n;
        }
    }
    sum.iter()
        .map(|s| s.normalize_or(Vec3::Y).to_array())
        .collect()
}

/// Unit normals for the vertices of an ElevationGrid (6.17: vertex (i,j) at
/// `(x_spacing·i, height[i + j·x_dimension], z_spacing·j)`), pointing up for the default
/// `ccw TRUE`.
///
/// VRML97 does not say how a browser splits a non-planar quad, so each quad contributes the
/// split-independent vector half the cross product of its diagonals (the exact area vector of
/// the quad's bilinear patch projection) to its four corners. `height` must hold
/// `x_dimension·z_dimension` values; missing values count as 0.
pub fn grid_normals(
    x_dimension: usize,
    z_dimension: usize,
    x_spacing: f32,
    z_spacing: f32,
    height: &[f32],
) -> Vec<[f32; 3]> {
    let count = x_dimension.saturating_mul(z_dimension);
    let p = |i: usize, j: usize| {
        let y = height.get(i + j * x_dimension).copied().unwrap_or(0.0);
        Vec3::new(x_spacing * i as f32, y, z_spacing * j as f32)
    };
    let mut sum = vec![Vec3::ZERO; count];
    for j in 0..z_dimension.saturating_sub(1) {
        for i in 0..x_dimension.saturating_sub(1) {
            // Diagonals (i,j)→(i+1,j+1) and (i+1,j)→(i,j+1); their cross product has y =
            // 2·xSpacing·zSpacing > 0 for a flat grid, i.e. it points up.
            let d1 = p(i + 1, j + 1) - p(i, j);
            let d2 = p(i, j + 1) - p(i + 1, j);
            let n = 0.5 * d2.cross(d1);
            for k in [i + j * x_dimension, i + 1 + j * x_dimension] {
                sum[k] += n;
                sum[k + x_dimension] += n;
            }
        }
    }
    sum.iter()
        .map(|s| s.normalize_or(Vec3::Y).to_array())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: [f32; 3], b: [f32; 3]) -> bool {
        a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-6)
    }

    #[test]
    fn flat_meshes_point_up() {
        let points = [[1.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
        assert_eq!(
            mesh_normals(&points, &[0, 1, 2, -1]),
            vec![[0.0, 1.0, 0.0]; 3]
        );
        let g = grid_normals(3, 2, 0.5, 2.0, &[0.0; 6]);
        assert_eq!(g, vec![[0.0, 1.0, 0.0]; 6]);
        // A vertex on no face, bad faces ignored.
        let n = mesh_normals(&[[0.0; 3]; 4], &[0, 1, 9, -1, 0, 1, -1]);
        assert_eq!(n, vec![[0.0, 1.0, 0.0]; 4]);
    }

    #[test]
    fn tilted_plane_and_area_weighting() {
        // The plane y = x: normal (-1, 1, 0)/√2 everywhere.
        let s = std::f32::consts::FRAC_1_SQRT_2;
        let g = grid_normals(
            3,
            3,
            1.0,
            1.0,
            &[0.0, 1.0, 2.0, 0.0, 1.0, 2.0, 0.0, 1.0, 2.0],
        );
        assert!(g.iter().all(|&n| close(n, [-s, s, 0.0])), "{g:?}");
        // Two faces at a shared vertex: the large flat one outweighs the small tilted one.
        let points = [
            [0.0, 0.0, 0.0],
            [10.0, 0.0, 0.0],
            [0.0, 0.0, -10.0],
            [0.0, 0.0, 1.0],
            [1.0, 1.0, 0.0],
        ];
        let n = mesh_normals(&points, &[0, 1, 2, -1, 0, 3, 4, -1]);
        assert!(n[0][1] > 0.99 && n[0][0] < 0.0, "{:?}", n[0]);
        assert!(close(n[1], [0.0, 1.0, 0.0]));
        assert!(close(n[3], [-s, s, 0.0]));
    }
}
