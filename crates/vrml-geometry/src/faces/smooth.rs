//! creaseAngle smoothing (4.6.3.5): the normal at corner (f, v) is the sum of the normals of
//! the faces g around vertex v whose angle to f is less than creaseAngle (f itself always
//! included), normalised. Vertex identity is the coordIndex value, never the position.
//!
//! Cost: where all the faces around a vertex lie within half the crease angle of their mean,
//! every pair is closer than the crease angle (triangle inequality on the sphere), so every
//! corner there takes the mean: that needs only the per-point sum of face normals and one pass
//! to check, and it is the usual case on smooth surfaces. The other vertices (on creases) get
//! rows listing their faces, and their corners compare pairs, within a work limit; beyond it a
//! corner keeps its face normal and is counted.

use super::{Count, Kept, Polygons};
use glam::Vec3;

const NONE: u32 = u32::MAX;

pub(crate) struct Smoothing {
    /// cos(creaseAngle).
    cos: f32,
    /// Per point: the mean of its faces' normals, or its row of faces.
    per_point: Vec<PointNormal>,
    /// Faces of row r: `faces[offsets[r]..offsets[r + 1]]`.
    offsets: Vec<u32>,
    faces: Vec<u32>,
    /// Pair comparisons still allowed.
    pub work_left: usize,
}

/// What pass 1 gathers per point for smoothing: the sum of its faces' normals, how many there
/// are, the first one, and whether any is more than half the crease angle from the first. When
/// none is, every pair of faces there is closer than the crease angle (both within half of it
/// from the first), so all its corners take the normalised sum. One record per point, so that
/// a corner costs one memory access.
pub(crate) struct Gather {
    half_cos: f32,
    all: bool,
    points: Vec<Gathered>,
}

#[derive(Clone, Copy, Default)]
struct Gathered {
    sum: [f32; 3],
    first: [f32; 3],
    /// Faces using the point; the high bit: one is too far from the first.
    degree: u32,
}

const OUTSIDE: u32 = 1 << 31;

impl Gather {
    /// For `points` points and creaseAngle `crease` (> 0).
    pub fn new(points: usize, crease: f32) -> Gather {
        Gather {
            half_cos: (crease * 0.5).cos(),
            // At or beyond π every pair is smoothed.
            all: crease >= std::f32::consts::PI,
            points: vec![Gathered::default(); points],
        }
    }

    /// Face normal `n` at point `v`.
    #[inline]
    pub fn add(&mut self, v: usize, n: Vec3) {
        let g = &mut self.points[v];
        if g.degree == 0 {
            g.first = n.into();
        } else if !self.all && n.dot(Vec3::from(g.first)) <= self.half_cos {
            g.degree |= OUTSIDE;
        }
        g.sum = (Vec3::from(g.sum) + n).into();
        g.degree += 1;
    }
}

/// Per point, after pass 1: the normal all its corners take, or (zero) the row of faces its
/// corners compare.
#[derive(Clone, Copy)]
struct PointNormal {
    mean: [f32; 3],
    row: u32,
}

impl Smoothing {
    /// Whether `p` smooths at all (creaseAngle > 0; 0 is flat: every corner its face normal).
    pub fn wanted(p: &Polygons) -> bool {
        p.normal.is_none() && p.crease_angle > 0.0
    }

    /// Smoothing of the kept faces from what pass 1 gathered: rows of faces (one more pass) only
    /// for the points whose faces spread too far to share the mean.
    pub fn new(p: &Polygons, kept: &Kept, gather: Gather, work: usize) -> Smoothing {
        // Candidates: points whose faces the first-normal test of pass 1 could not clear.
        const CANDIDATE: u32 = NONE - 1;
        let mut candidates = 0usize;
        let mut per_point: Vec<PointNormal> = gather
            .points
            .iter()
            .map(|g| {
                let degree = g.degree & !OUTSIDE;
                let mean = Vec3::from(g.sum).normalize_or_zero();
                let clear = g.degree & OUTSIDE == 0 && mean != Vec3::ZERO || degree == 0;
                candidates += usize::from(!clear);
                PointNormal {
                    mean: mean.into(),
                    row: if clear { NONE } else { CANDIDATE },
                }
            })
            .collect();
        let mut ks = Vec::with_capacity(16);
        // The first-normal test is conservative: a candidate whose faces all lie within half
        // the crease angle of their mean takes the mean after all. One pass over the corners
        // finds the others (on creases); only they get rows of faces and compare pairs.
        const ROW: u32 = NONE - 2;
        if candidates > 0 {
            let half_cos = (p.crease_angle * 0.5).cos();
            kept.each_points(&mut ks, |f, vs| {
                let n_f = Vec3::from(kept.face_normals[f]);
                for &v in vs {
                    let q = &mut per_point[v as usize];
                    if q.row == CANDIDATE {
                        let mean = Vec3::from(q.mean);
                        if mean == Vec3::ZERO || n_f.dot(mean) <= half_cos {
                            q.row = ROW;
                        }
                    }
                }
            });
        }
        let mut offsets = vec![0u32];
        for (q, g) in per_point.iter_mut().zip(&gather.points) {
            match q.row {
                CANDIDATE => q.row = NONE,
                ROW => {
                    q.row = (offsets.len() - 1) as u32;
                    q.mean = [0.0; 3];
                    offsets.push(offsets[offsets.len() - 1] + (g.degree & !OUTSIDE));
                }
                _ => {}
            }
        }
        let rows = offsets.len() - 1;
        let mut faces = Vec::new();
        if rows > 0 {
            let mut fill = offsets[..rows].to_vec();
            faces = vec![0u32; offsets[rows] as usize];
            kept.each_points(&mut ks, |f, vs| {
                for &v in vs {
                    let r = per_point[v as usize].row;
                    if r != NONE {
                        faces[fill[r as usize] as usize] = f as u32;
                        fill[r as usize] += 1;
                    }
                }
            });
        }
        drop(gather);
        Smoothing {
            cos: p.crease_angle.cos(),
            per_point,
            offsets,
            faces,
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
