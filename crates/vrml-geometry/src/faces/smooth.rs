//! creaseAngle smoothing (4.6.3.5): the normal at corner (f, v) is the sum of the normals of
//! the faces g around vertex v whose angle to f is less than creaseAngle (f itself always
//! included), normalised. Vertex identity is the coordIndex value, never the position.
//!
//! Cost: where all the faces around a vertex lie within half the crease angle of their mean,
//! every pair is closer than the crease angle (triangle inequality on the sphere), so every
//! corner there takes the mean, and it is the usual case on smooth surfaces. The other vertices
//! (on creases) have their corners compare pairs, within a work limit; beyond it a corner keeps
//! its face normal and is counted.
//!
//! The faces around each point are listed once (two passes over the corners: count, then
//! fill, in face order); everything after that is per point, so it is split across threads
//! by ranges of points, and each point's sums are made in face order whatever the split: the
//! same bits on any number of threads.

use super::{Count, Kept, Polygons};
use glam::Vec3;
use std::sync::atomic::{AtomicU32, Ordering};

pub(crate) struct Smoothing {
    /// cos(creaseAngle).
    cos: f32,
    /// Per point: the mean of its faces' normals, or its row of faces.
    per_point: Vec<PointNormal>,
    /// Faces of row r (the points whose corners compare pairs):
    /// `faces[offsets[r]..offsets[r + 1]]`, in face order.
    offsets: Vec<u32>,
    faces: Vec<u32>,
    /// Pair comparisons still allowed.
    pub work_left: usize,
}

/// Per point: the normal all its corners take, or (zero) the row of faces its corners
/// compare.
#[derive(Clone, Copy)]
struct PointNormal {
    mean: [f32; 3],
    row: u32,
}

const NONE: u32 = u32::MAX;
/// A point whose corners compare pairs, before its row is numbered.
const ROW: u32 = u32::MAX - 1;

/// Below this many points, the per-point work stays on the calling thread.
const PARALLEL_MIN: usize = 1 << 15;

impl Smoothing {
    /// Whether `p` smooths at all (creaseAngle > 0; 0 is flat: every corner its face normal).
    pub fn wanted(p: &Polygons) -> bool {
        p.normal.is_none() && p.crease_angle > 0.0
    }

    /// Smoothing of the kept faces: the faces around every point, then per point its mean or
    /// the mark that its corners compare pairs.
    pub fn new(p: &Polygons, kept: &Kept, work: usize) -> Smoothing {
        let threads = (
            super::threads_for(kept.index.len()),
            if kept.points < PARALLEL_MIN {
                1
            } else {
                super::cores()
            },
        );
        Smoothing::new_on(threads, p, kept, work)
    }

    /// [`Smoothing::new`] with (runs of faces, runs of points) for the threads.
    fn new_on(threads: (usize, usize), p: &Polygons, kept: &Kept, work: usize) -> Smoothing {
        let points = kept.points;
        // The faces around each point, in face order: counted per run of faces, the runs'
        // counts give each run where its faces go in every point's list, then each run fills
        // its places. Runs are cut by the number of threads, and each point's list comes out
        // in face order whatever the cut.
        let runs = super::runs_of(kept.index, threads.0);
        let count = |run: &super::Run| {
            let mut counts = vec![0u32; points];
            kept.run(run).each_points(&mut Vec::new(), |_, vs| {
                for &v in vs {
                    counts[v as usize] += 1;
                }
            });
            counts
        };
        let mut starts: Vec<Vec<u32>> = if runs.len() == 1 {
            vec![count(&runs[0])]
        } else {
            std::thread::scope(|scope| {
                let handles: Vec<_> = runs.iter().map(|run| scope.spawn(|| count(run))).collect();
                let counts = handles.into_iter().map(|h| h.join());
                counts
                    .map(|c| c.expect("counting does not panic"))
                    .collect()
            })
        };
        let mut offsets = vec![0u32; points + 1];
        for v in 0..points {
            let mut at = offsets[v];
            for counts in &mut starts {
                let n = counts[v];
                counts[v] = at;
                at += n;
            }
            offsets[v + 1] = at;
        }
        let faces: Vec<AtomicU32> = (0..offsets[points]).map(|_| AtomicU32::new(0)).collect();
        let fill = |run: &super::Run, mut at: Vec<u32>| {
            let first = run.first_face as u32;
            kept.run(run).each_points(&mut Vec::new(), |f, vs| {
                for &v in vs {
                    let slot = &mut at[v as usize];
                    // Each place is written by one run only: relaxed is enough.
                    faces[*slot as usize].store(first + f as u32, Ordering::Relaxed);
                    *slot += 1;
                }
            });
        };
        if runs.len() == 1 {
            fill(&runs[0], starts.pop().expect("one run"));
        } else {
            std::thread::scope(|scope| {
                for (run, at) in runs.iter().zip(starts) {
                    scope.spawn(|| fill(run, at));
                }
            });
        }
        let faces: Vec<u32> = faces.into_iter().map(AtomicU32::into_inner).collect();

        let test = PointTest {
            half_cos: (p.crease_angle * 0.5).cos(),
            // At or beyond π every pair is smoothed.
            all: p.crease_angle >= std::f32::consts::PI,
            offsets: &offsets,
            faces: &faces,
            face_normals: kept.face_normals,
        };
        let mut per_point = vec![
            PointNormal {
                mean: [0.0; 3],
                row: NONE,
            };
            points
        ];
        let threads = threads.1.max(1);
        let chunk = points.div_ceil(threads).max(1);
        std::thread::scope(|scope| {
            for (c, part) in per_point.chunks_mut(chunk).enumerate() {
                let test = &test;
                let mut work = move || {
                    for (i, q) in part.iter_mut().enumerate() {
                        *q = test.point(c * chunk + i);
                    }
                };
                if threads == 1 {
                    work();
                } else {
                    scope.spawn(work);
                }
            }
        });
        // Only the points on creases keep their faces: the list of every point's faces is
        // the largest array here, and the corners' pass comes next.
        let mut rows = vec![0u32];
        let mut row_faces = Vec::new();
        for (v, q) in per_point.iter_mut().enumerate() {
            if q.row == ROW {
                q.row = (rows.len() - 1) as u32;
                row_faces.extend_from_slice(&faces[offsets[v] as usize..offsets[v + 1] as usize]);
                rows.push(row_faces.len() as u32);
            }
        }
        drop((offsets, faces));
        Smoothing {
            cos: p.crease_angle.cos(),
            per_point,
            offsets: rows,
            faces: row_faces,
            work_left: work,
        }
    }

    /// The normal all corners of point `v` take, when they share one.
    #[inline]
    pub fn shared(&self, v: usize) -> Option<[f32; 3]> {
        let PointNormal { mean, row } = self.per_point[v];
        (row == NONE).then_some(mean)
    }

    /// The normal of corner (face `f`, vertex `v`), `n_f` being f's normal.
    #[inline]
    pub fn normal(
        &self,
        v: usize,
        f: usize,
        n_f: Vec3,
        face_normals: &[[f32; 3]],
        work: &mut usize,
        skipped: &mut Count,
    ) -> Vec3 {
        let PointNormal { mean, row } = self.per_point[v];
        if row == NONE {
            return Vec3::from(mean);
        }
        let r = row as usize;
        let around = &self.faces[self.offsets[r] as usize..self.offsets[r + 1] as usize];
        if around.len() > *work {
            skipped.add(f, v as i64);
            return n_f;
        }
        *work -= around.len();
        let mut sum = Vec3::ZERO;
        for &g in around {
            let n_g = Vec3::from(face_normals[g as usize]);
            // Strictly less than the crease angle: cos(angle) > cos(crease) (4.6.3.5).
            if g as usize == f || n_f.dot(n_g) > self.cos {
                sum += n_g;
            }
        }
        sum.try_normalize().unwrap_or(n_f)
    }
}

/// What decides, per point, between the mean and comparing pairs.
struct PointTest<'a> {
    half_cos: f32,
    all: bool,
    offsets: &'a [u32],
    faces: &'a [u32],
    face_normals: &'a [[f32; 3]],
}

impl PointTest<'_> {
    /// Point `v`: the mean of its faces' normals when every face lies within half the crease
    /// angle of the first one (then every pair is within the crease angle) or of the mean;
    /// otherwise a row. A point no face uses has the zero mean (never asked for).
    fn point(&self, v: usize) -> PointNormal {
        let around = &self.faces[self.offsets[v] as usize..self.offsets[v + 1] as usize];
        let normal = |f: u32| Vec3::from(self.face_normals[f as usize]);
        let Some((&first, rest)) = around.split_first() else {
            return PointNormal {
                mean: [0.0; 3],
                row: NONE,
            };
        };
        let first = normal(first);
        // From zero, in face order, as a running sum would be (-0 + -0 stays -0; 0 + -0 is 0).
        let mut sum = Vec3::ZERO + first;
        let mut outside = false;
        for &f in rest {
            let n = normal(f);
            outside |= !self.all && n.dot(first) <= self.half_cos;
            sum += n;
        }
        let mean = sum.normalize_or_zero();
        let row = if mean == Vec3::ZERO {
            true
        } else if outside {
            around.iter().any(|&f| normal(f).dot(mean) <= self.half_cos)
        } else {
            false
        };
        PointNormal {
            mean: if row { [0.0; 3] } else { mean.into() },
            row: if row { ROW } else { NONE },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::faces::{Polygons, TexCoord};

    /// The same means, rows and row lists on any number of threads, on a bumpy surface whose
    /// crease points are many (and one face with a repeated point).
    #[test]
    fn smoothing_is_the_same_on_any_number_of_threads() {
        let n: i32 = 120;
        let mut seed = 99u32;
        let mut next = || {
            seed = seed.wrapping_mul(1664525).wrapping_add(1013904223);
            (seed >> 8) as f32 / (1 << 24) as f32
        };
        let points: Vec<[f32; 3]> = (0..n * n)
            .map(|k| [(k % n) as f32, next() * 2.0, (k / n) as f32])
            .collect();
        let mut index = Vec::new();
        for i in 0..n - 1 {
            for j in 0..n - 1 {
                let (v, w) = (i * n + j, (i + 1) * n + j);
                index.extend_from_slice(&[v, w, v + 1, -1, v + 1, w, w + 1, -1]);
            }
        }
        index.extend_from_slice(&[0, n, 1, n, -1]);
        let p = Polygons {
            points: &points,
            coord_index: &index,
            color: None,
            normal: None,
            tex_coord: TexCoord::None,
            ccw: true,
            convex: true,
            crease_angle: 0.7,
        };
        let faces = index.iter().filter(|&&i| i < 0).count();
        let mut face_normals = vec![[0.0f32; 3]; faces];
        let pass = crate::faces::face_pass_on(1, &points, &index, true, false, &mut face_normals);
        let kept = Kept {
            points: points.len(),
            index: &index,
            face_normals: &face_normals,
            clean: pass.clean,
        };
        let key = |s: &Smoothing| {
            let per: Vec<([u32; 3], u32)> = s
                .per_point
                .iter()
                .map(|q| (q.mean.map(f32::to_bits), q.row))
                .collect();
            (per, s.offsets.clone(), s.faces.clone())
        };
        let one = key(&Smoothing::new_on((1, 1), &p, &kept, 1 << 30));
        assert!(one.1.len() > 100, "crease points: {}", one.1.len());
        for threads in [(2, 2), (3, 5), (8, 1), (1, 7)] {
            let other = key(&Smoothing::new_on(threads, &p, &kept, 1 << 30));
            assert!(other == one, "{threads:?} threads differ from one");
        }
    }
}
