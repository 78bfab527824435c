//! The usual big mesh, without the corner-by-corner pass: every face a triangle kept whole,
//! every point used, normals smoothed by creaseAngle, no colours or texture coordinates.
//! Vertex i is then point i with its shared normal, and the triangles are the coordIndex
//! without its separators, copied across threads. Only the points on creases (few: see
//! `smooth`) give their corners normals of their own, point by point and each in face order:
//! the first is the point's vertex, the others new vertices after the points, patched into
//! the triangles. The same vertices and triangles on any number of threads.

use super::Count;
use super::smooth::Smoothing;
use super::weld::CHAIN;
use crate::mesh::Vertices;
use glam::Vec3;

/// The vertices and triangles (wound for `ccw`) of a mesh whose faces are triangles as
/// `Kept::triangles` says, and whose points are all used.
pub(crate) fn build(
    points: &[[f32; 3]],
    index: &[i32],
    ccw: bool,
    mut smoothing: Smoothing,
    skipped: &mut Count,
) -> (Vertices, Vec<[u32; 3]>) {
    let faces = index.len() / 4;
    let mut out = vec![[0u32; 3]; faces];
    let threads = super::threads_for(index.len());
    let chunk = faces.div_ceil(threads).max(1);
    let fill = |first: usize, part: &mut [[u32; 3]]| {
        for (i, t) in part.iter_mut().enumerate() {
            let at = 4 * (first + i);
            let [a, b, c] = [index[at], index[at + 1], index[at + 2]].map(|v| v as u32);
            *t = if ccw { [a, b, c] } else { [a, c, b] };
        }
    };
    if threads == 1 {
        fill(0, &mut out);
    } else {
        std::thread::scope(|scope| {
            for (c, part) in out.chunks_mut(chunk).enumerate() {
                scope.spawn(move || fill(c * chunk, part));
            }
        });
    }
    // Room for the most new vertices creases can make (all but the first corner of each
    // crease point), so that neither array is copied as it grows.
    let more = smoothing.listed() - smoothing.rows();
    let mut positions = Vec::with_capacity(points.len() + more);
    positions.extend_from_slice(points);
    let mut normals = smoothing.take_means();
    normals.reserve_exact(more);
    if smoothing.rows() > 0 {
        patch_creases(
            points,
            ccw,
            &smoothing,
            &mut positions,
            &mut normals,
            &mut out,
            skipped,
        );
    }
    let vertices = Vertices {
        positions,
        normals,
        colors: Vec::new(),
        tex_coords: Vec::new(),
    };
    (vertices, out)
}

/// The corners of crease points, point by point and each in face order (everything a
/// corner needs is in its point's row: the faces' normals and where the point is among their
/// corners): each its own normal, welded among its point's vertices (the point's own first,
/// then new ones after the points), patched into `out`.
fn patch_creases(
    points: &[[f32; 3]],
    ccw: bool,
    smoothing: &Smoothing,
    positions: &mut Vec<[f32; 3]>,
    normals: &mut Vec<[f32; 3]>,
    out: &mut [[u32; 3]],
    skipped: &mut Count,
) {
    let mut work = smoothing.work_left;
    let mut mine: Vec<u32> = Vec::with_capacity(CHAIN);
    for r in 0..smoothing.rows() {
        let (v, around, corners) = smoothing.row_at(r);
        mine.clear();
        for (g, &j) in around.iter().zip(corners) {
            let n: [f32; 3] = smoothing
                .normal(v, g.face as usize, Vec3::from(g.normal), &mut work, skipped)
                .into();
            // Searched from the newest, as `weld` does.
            let found = mine
                .iter()
                .rev()
                .take(CHAIN)
                .find(|&&id| normals[id as usize] == n);
            let id = match (found, mine.is_empty()) {
                (Some(&id), _) => id,
                (None, true) => {
                    normals[v] = n;
                    mine.push(v as u32);
                    v as u32
                }
                (None, false) => {
                    let id = positions.len() as u32;
                    positions.push(points[v]);
                    normals.push(n);
                    mine.push(id);
                    id
                }
            };
            // Wound the other way when `ccw` is FALSE: corners 1 and 2 swap.
            let j = usize::from(j);
            let slot = if ccw || j == 0 { j } else { 3 - j };
            out[g.face as usize][slot] = id;
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::faces::{Limits, Polygons, Problems, TexCoord, tessellate};

    /// The fast path gives every triangle corner the position and normal, bit for bit, that
    /// the corner-by-corner pass gives it, with as many vertices: the pass takes over when one
    /// point is unused, and when the last face has no separator (then the smoothing, too,
    /// reads the faces by their separators). For both windings, many creases, and more than
    /// one thread's worth of faces.
    #[test]
    fn the_same_corners_as_the_general_pass() {
        let (points, index) = crate::faces::bumpy_grid(200, 7, 1.2);
        let mut with_unused = points.clone();
        with_unused.push([1e3, 1e3, 1e3]);
        let limits = Limits {
            triangles: usize::MAX,
            smoothing_work: usize::MAX,
        };
        for ccw in [true, false] {
            let mesh = |points: &[[f32; 3]], index: &[i32]| {
                let p = Polygons {
                    points,
                    coord_index: index,
                    color: None,
                    normal: None,
                    tex_coord: TexCoord::None,
                    ccw,
                    convex: true,
                    crease_angle: 0.8,
                };
                let mut problems = Problems::default();
                let built = tessellate(&p, limits, &mut problems).expect("built");
                assert_eq!(problems, Problems::default());
                built
            };
            let (fast, fast_triangles) = mesh(&points, &index);
            let (general, general_triangles) = mesh(&with_unused, &index);
            let (unended, unended_triangles) = mesh(&points, &index[..index.len() - 1]);
            // The fast path numbers vertices by point: vertex i is point i.
            assert_eq!(fast.positions[..points.len()], points[..]);
            assert!(fast.positions.len() > points.len() + 1000, "creases");
            assert_eq!(fast.positions.len(), general.positions.len());
            assert_eq!(fast_triangles.len(), general_triangles.len());
            let corner = |v: &crate::mesh::Vertices, i: u32| {
                let i = i as usize;
                (
                    v.positions[i].map(f32::to_bits),
                    v.normals[i].map(f32::to_bits),
                )
            };
            assert_eq!(fast.positions.len(), unended.positions.len());
            for ((a, b), c) in fast_triangles
                .iter()
                .zip(&general_triangles)
                .zip(&unended_triangles)
            {
                for ((&i, &j), &k) in a.iter().zip(b).zip(c) {
                    assert_eq!(corner(&fast, i), corner(&general, j), "ccw {ccw}");
                    assert_eq!(corner(&fast, i), corner(&unended, k), "ccw {ccw}");
                }
            }
        }
    }
}
