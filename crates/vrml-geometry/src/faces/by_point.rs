//! Corners to vertices for the usual big mesh: smoothed (creaseAngle > 0, no Normal node), no
//! colours, no texture coordinates. The vertices are numbered by point (a point's vertices
//! together, points in order; a point's own vertices in the order its corners first make them)
//! instead of by first use, so that no step waits for the one before it in the faces:
//!
//! 1. per point, on all cores by ranges of points: a point whose corners share its mean has
//!    one vertex; a crease point welds the normals of its corners (its row of faces, in face
//!    order) exactly as [`Weld`](super::weld::Weld) would, and notes which of its vertices each
//!    corner takes;
//! 2. the ranges' vertices laid end to end (a prefix sum gives each point its first vertex);
//! 3. per run of faces, on all cores: each corner finds its vertex (a smooth point's one
//!    vertex, or the one its place in the point's row took), then triangulates as the general
//!    path does.
//!
//! Each point's vertices and each corner's choice depend on that point's corners alone, and the
//! runs' triangles are joined in face order: the same bits on any number of threads. The mesh
//! is the one first-use numbering gives, its vertices permuted: the same triangles with the
//! same positions and normals, in the same order.

use super::smooth::Smoothing;
use super::{Count, Kept, triangulate};
use crate::mesh::Vertices;
use std::collections::HashMap;

/// Below this many points, step 1 stays on the calling thread.
const PARALLEL_MIN: usize = 1 << 15;

/// What one range of points gives: its vertices and, per point, where its first vertex is in
/// them; per entry of its rows, which of the point's vertices that corner takes.
struct Range {
    first: Vec<u32>,
    positions: Vec<[f32; 3]>,
    normals: Vec<[f32; 3]>,
    row_vertex: Vec<u32>,
}

/// The vertices and triangles of the kept faces, with the faces earcut could not triangulate.
/// Only when no corner can reach the smoothing work limit (`s.total_work() <= s.work_left`).
pub(crate) fn weld(
    points: &[[f32; 3]],
    kept: &Kept,
    s: &Smoothing,
    convex: bool,
    ccw: bool,
) -> (Vertices, Vec<[u32; 3]>, Count) {
    let threads = (
        if points.len() < PARALLEL_MIN {
            1
        } else {
            super::cores()
        },
        super::threads_for(kept.index.len()),
    );
    weld_on(threads, points, kept, s, convex, ccw)
}

/// [`weld`] with (ranges of points, runs of faces) for the threads.
pub(crate) fn weld_on(
    threads: (usize, usize),
    points: &[[f32; 3]],
    kept: &Kept,
    s: &Smoothing,
    convex: bool,
    ccw: bool,
) -> (Vertices, Vec<[u32; 3]>, Count) {
    let face_normals = kept.face_normals;
    // Step 1.
    let threads_points = threads.0.max(1);
    let chunk = points.len().div_ceil(threads_points).max(1);
    let range = |start: usize| {
        let end = (start + chunk).min(points.len());
        let mut r = Range {
            first: Vec::with_capacity(end - start),
            positions: Vec::with_capacity(end - start),
            normals: Vec::with_capacity(end - start),
            row_vertex: Vec::new(),
        };
        for (v, &position) in points.iter().enumerate().take(end).skip(start) {
            r.first.push(r.positions.len() as u32);
            match s.point(v) {
                // A point that no face uses has the zero mean and no vertex.
                Ok(mean) if mean == [0.0; 3] => {}
                Ok(mean) => {
                    r.positions.push(position);
                    r.normals.push(mean);
                }
                Err(row) => {
                    let (around, _) = s.rows(row..row + 1);
                    let mine = r.normals.len();
                    for &g in around {
                        let n: [f32; 3] = s.row_normal(row, g as usize, face_normals).into();
                        // As the chain of Weld::vertex: the newest first, CHAIN deep.
                        let made = r.normals.len() - mine;
                        let found = r.normals[mine..]
                            .iter()
                            .rev()
                            .take(super::weld::CHAIN)
                            .position(|m| *m == n)
                            .map(|back| made - 1 - back);
                        let local = found.unwrap_or_else(|| {
                            r.positions.push(position);
                            r.normals.push(n);
                            made
                        });
                        r.row_vertex.push(local as u32);
                    }
                }
            }
        }
        r
    };
    let starts: Vec<usize> = (0..points.len()).step_by(chunk).collect();
    let ranges: Vec<Range> = if starts.len() <= 1 {
        starts.iter().map(|&a| range(a)).collect()
    } else {
        std::thread::scope(|scope| {
            let handles: Vec<_> = starts
                .iter()
                .map(|&a| {
                    let range = &range;
                    scope.spawn(move || range(a))
                })
                .collect();
            handles
                .into_iter()
                .map(|h| h.join().expect("welding a point does not panic"))
                .collect()
        })
    };
    // Step 2.
    // The first range's arrays grow to take the others (a big array grows in place).
    let mut ranges = ranges.into_iter();
    let Range {
        mut first,
        mut positions,
        mut normals,
        mut row_vertex,
    } = ranges.next().expect("one range at least");
    for r in ranges {
        let base = positions.len() as u32;
        first.extend(r.first.iter().map(|&k| base + k));
        positions.extend_from_slice(&r.positions);
        normals.extend_from_slice(&r.normals);
        row_vertex.extend_from_slice(&r.row_vertex);
    }
    debug_assert_eq!(s.rows(0..s.row_count()).0.len(), row_vertex.len());

    // Step 3.
    let runs = super::runs_of(kept.index, threads.1);
    let (first, row_vertex) = (&first, &row_vertex);
    let at_points = &positions;
    let triangles = |run: &super::Run| {
        let positions = at_points;
        let faces = kept.run(run);
        let index = faces.index;
        let mut out: Vec<[u32; 3]> = Vec::with_capacity(run.faces);
        let mut problems = Count::default();
        let (mut ks, mut vertices) = (Vec::with_capacity(16), Vec::with_capacity(16));
        let mut scratch = triangulate::Scratch::default();
        // A point that comes back in one face (`a b a c`) has one row entry per corner there:
        // how many of its corners this face has had so far.
        let mut again: HashMap<u32, u32> = HashMap::new();
        faces.each(&mut ks, |f_run, ks| {
            let f = run.first_face + f_run;
            if ks.len() == 3 {
                // A triangle: what the general path below does, without its lists.
                let mut t = [0u32; 3];
                for (slot, &k) in t.iter_mut().zip(ks.iter()) {
                    let v = index[k as usize] as usize;
                    *slot = match s.point(v) {
                        Ok(_) => first[v],
                        Err(row) => {
                            let (around, offsets) = s.rows(row..row + 1);
                            let at = around.partition_point(|&g| (g as usize) < f);
                            first[v] + row_vertex[offsets[0] as usize + at]
                        }
                    };
                }
                out.push(if ccw { t } else { [t[0], t[2], t[1]] });
                return;
            }
            vertices.clear();
            again.clear();
            for &k in ks.iter() {
                let v = index[k as usize] as usize;
                let id = match s.point(v) {
                    Ok(_) => first[v],
                    Err(row) => {
                        let (around, offsets) = s.rows(row..row + 1);
                        let mut at = around.partition_point(|&g| (g as usize) < f);
                        if around.get(at + 1) == Some(&(f as u32)) {
                            let seen = again.entry(v as u32).or_insert(0);
                            at += *seen as usize;
                            *seen += 1;
                        }
                        first[v] + row_vertex[offsets[0] as usize + at]
                    }
                };
                vertices.push(id);
            }
            let before = out.len();
            let n_f = glam::Vec3::from(face_normals[f]);
            if convex || vertices.len() == 3 {
                triangulate::fan(&vertices, positions, &mut out);
            } else if !triangulate::earcut(&vertices, positions, n_f, &mut scratch, &mut out) {
                problems.add(f, 0);
                triangulate::fan(&vertices, positions, &mut out);
            }
            if !ccw {
                // The front is the other side: wind the triangles the other way (4.6.3.3).
                for t in &mut out[before..] {
                    t.swap(1, 2);
                }
            }
        });
        (out, problems)
    };
    let parts: Vec<(Vec<[u32; 3]>, Count)> = if runs.len() <= 1 {
        runs.iter().map(triangles).collect()
    } else {
        std::thread::scope(|scope| {
            let handles: Vec<_> = runs
                .iter()
                .map(|run| {
                    let triangles = &triangles;
                    scope.spawn(move || triangles(run))
                })
                .collect();
            handles
                .into_iter()
                .map(|h| h.join().expect("triangulating does not panic"))
                .collect()
        })
    };
    let mut parts = parts.into_iter();
    let (mut out, mut failed) = parts.next().expect("one run at least");
    for (part, problems) in parts {
        out.extend_from_slice(&part);
        if failed.n == 0 {
            failed = problems;
        } else {
            failed.n += problems.n;
        }
    }
    let vertices = Vertices {
        positions,
        normals,
        colors: Vec::new(),
        tex_coords: Vec::new(),
    };
    (vertices, out, failed)
}
