//! creaseAngle smoothing (4.6.3.5): the normal at corner (f, v) is the sum of the normals of
//! the faces g around vertex v whose angle to f is less than creaseAngle (f itself always
//! included), normalised. Vertex identity is the coordIndex value, never the position.
//!
//! Cost: on smooth surfaces every pair of faces around a vertex is closer than the crease
//! angle, so every corner there sums all of them: the point's mean, which one pass over the
//! corners accumulates (in face order) without listing any point's faces. Where all the faces
//! lie within half the crease angle of the mean, every pair is closer than the crease angle
//! (triangle inequality on the sphere), which a second pass tells. Only the few other points
//! list their faces (with their normals, read together) and compare every pair; those with a
//! pair beyond the crease angle (real creases) keep their list, and their corners compare
//! pairs when they are built. The pair comparisons are within a work limit; beyond it a
//! corner keeps its face normal and is counted.
//!
//! The passes run on one thread, in face order, and touch a few words per point: the faces
//! around every point are never listed (for a 2 M-triangle mesh that list alone was 24 MB, and
//! building it cost more than these passes).

use super::{Count, Kept, Polygons};
use glam::Vec3;

pub(crate) struct Smoothing {
    /// cos(creaseAngle).
    cos: f32,
    /// Per point: the normal all its corners take (zero for a point no kept face uses, or
    /// whose corners compare pairs).
    means: Vec<[f32; 3]>,
    /// Per point: `NONE`, or the row of faces its corners compare.
    rows: Vec<u32>,
    /// Faces of row r (the points whose corners compare pairs):
    /// `faces[offsets[r]..offsets[r + 1]]`, in face order, with their normals (read together,
    /// and far apart in the face normals).
    offsets: Vec<u32>,
    faces: Vec<Around>,
    /// Per entry of `faces`: where the point is among the face's corners (saturating at 255:
    /// only the triangles of `smooth_triangles` read it).
    corners: Vec<u8>,
    /// The point of each row.
    row_points: Vec<u32>,
    /// Points no kept face uses.
    pub unused: usize,
    /// Pair comparisons still allowed.
    pub work_left: usize,
}

/// A face around a point, with its normal.
#[derive(Clone, Copy, Default)]
pub(crate) struct Around {
    pub face: u32,
    pub normal: [f32; 3],
}

/// The corners of the point share its mean.
const NONE: u32 = u32::MAX;
/// While deciding, per point: its corners share the mean,
const SHARED: u8 = 0;
/// its faces must be listed and compared in pairs,
const PAIRS: u8 = 1;
/// or compared with the mean first (pass 2).
const CHECK: u8 = 2;

impl Smoothing {
    /// Whether `p` smooths at all (creaseAngle > 0; 0 is flat: every corner its face normal).
    pub fn wanted(p: &Polygons) -> bool {
        p.normal.is_none() && p.crease_angle > 0.0
    }

    /// Smoothing of the kept faces: per point its mean, or the row of faces its corners
    /// compare.
    pub fn new(p: &Polygons, kept: &Kept, work: usize) -> Smoothing {
        let half_cos = (p.crease_angle * 0.5).cos();
        // At or beyond π every pair is smoothed.
        let all = p.crease_angle >= std::f32::consts::PI;
        let normal = |f: usize| Vec3::from(kept.face_normals[f]);
        let mut buf = Vec::new();

        // Pass 1: each point's sum of its faces' normals, in face order and from zero, as
        // `normal` below sums them (-0 + -0 stays -0; 0 + -0 is 0), and its corners.
        let mut means = vec![[0.0f32; 3]; kept.points];
        let mut rows = vec![0u32; kept.points];
        kept.each_points(&mut buf, |f, vs| {
            let n = normal(f);
            for &v in vs {
                let m = &mut means[v as usize];
                *m = (Vec3::from(*m) + n).into();
                rows[v as usize] += 1;
            }
        });
        // Which points may have corners with normals of their own: those whose faces cancel
        // out (no mean to share) and, unless every pair is smoothed, any of them (pass 2).
        let mut unused = 0;
        let mut state = vec![SHARED; kept.points];
        let mut check = false;
        for ((m, &k), q) in means.iter_mut().zip(&rows).zip(&mut state) {
            let mean = Vec3::from(*m).normalize_or_zero();
            *m = mean.into();
            *q = if k == 0 {
                unused += 1;
                SHARED
            } else if mean == Vec3::ZERO {
                // Faces that cancel out have no mean to share.
                PAIRS
            } else if all {
                SHARED
            } else {
                check = true;
                CHECK
            };
        }
        // Pass 2: a point whose faces all lie within half the crease angle of their mean has
        // every pair within the crease angle; the others compare pairs.
        if check {
            kept.each_points(&mut buf, |f, vs| {
                let n = normal(f);
                for &v in vs {
                    let q = &mut state[v as usize];
                    if *q == CHECK && n.dot(Vec3::from(means[v as usize])) <= half_cos {
                        *q = PAIRS;
                    }
                }
            });
        }
        // Pass 3: the faces of those points, in face order.
        let mut offsets = vec![0u32];
        for (r, &q) in rows.iter_mut().zip(&state) {
            if q == PAIRS {
                let corners = *r;
                *r = (offsets.len() - 1) as u32;
                offsets.push(offsets[offsets.len() - 1] + corners);
            } else {
                *r = NONE;
            }
        }
        drop(state);
        let listed = offsets.len() - 1;
        let mut faces = vec![Around::default(); offsets[listed] as usize];
        let mut corners = vec![0u8; offsets[listed] as usize];
        if listed > 0 {
            let mut at = offsets[..listed].to_vec();
            kept.each_points(&mut buf, |f, vs| {
                for (j, &v) in vs.iter().enumerate() {
                    let r = rows[v as usize];
                    if r != NONE {
                        let slot = &mut at[r as usize];
                        faces[*slot as usize] = Around {
                            face: f as u32,
                            normal: kept.face_normals[f],
                        };
                        corners[*slot as usize] = j.min(255) as u8;
                        *slot += 1;
                    }
                }
            });
        }
        // Every pair closer than the crease angle: every corner sums all the faces, which is
        // the mean (the same sum in the same order). Only the other points keep their rows,
        // moved down in place over the rows let go of (a kept row never lands past where it
        // was read), so the rows cost no second array.
        let cos = p.crease_angle.cos();
        let mut work = work;
        let mut kept_offsets = vec![0u32];
        let mut kept = 0usize;
        let mut row_points = Vec::new();
        for (v, (m, r)) in means.iter_mut().zip(&mut rows).enumerate() {
            if *r == NONE {
                continue;
            }
            let row = *r as usize;
            let range = offsets[row] as usize..offsets[row + 1] as usize;
            let around = &faces[range.clone()];
            // The dot product is symmetric: each unordered pair once.
            let pairs = around.len() * around.len().saturating_sub(1) / 2;
            // Charged whether or not a pair fails (the failing pair may be the last).
            let tested = Vec3::from(*m) != Vec3::ZERO && pairs <= work;
            if tested {
                work -= pairs;
            }
            let smooth = tested
                && around.iter().enumerate().all(|(i, f)| {
                    let n_f = Vec3::from(f.normal);
                    around[i + 1..]
                        .iter()
                        .all(|g| g.face == f.face || n_f.dot(Vec3::from(g.normal)) > cos)
                });
            if smooth {
                *r = NONE;
            } else {
                *m = [0.0; 3];
                *r = (kept_offsets.len() - 1) as u32;
                let len = range.len();
                faces.copy_within(range.clone(), kept);
                corners.copy_within(range, kept);
                kept += len;
                kept_offsets.push(kept as u32);
                row_points.push(v as u32);
            }
        }
        faces.truncate(kept);
        faces.shrink_to_fit();
        corners.truncate(kept);
        corners.shrink_to_fit();
        Smoothing {
            cos,
            means,
            rows,
            offsets: kept_offsets,
            faces,
            corners,
            row_points,
            unused,
            work_left: work,
        }
    }

    /// The normal all corners of point `v` take, when they share one.
    #[inline]
    pub fn shared(&self, v: usize) -> Option<[f32; 3]> {
        (self.rows[v] == NONE).then(|| self.means[v])
    }

    /// The faces around point `v`, in face order, when its corners compare pairs (empty
    /// otherwise).
    pub fn row(&self, v: usize) -> &[Around] {
        match self.rows[v] {
            NONE => &[],
            r => self.row_at(r as usize).1,
        }
    }

    /// Row `r`: its point, and its faces with where the point is among each one's corners.
    pub fn row_at(&self, r: usize) -> (usize, &[Around], &[u8]) {
        let range = self.offsets[r] as usize..self.offsets[r + 1] as usize;
        (
            self.row_points[r] as usize,
            &self.faces[range.clone()],
            &self.corners[range],
        )
    }

    /// How many faces the rows list in all.
    pub fn listed(&self) -> usize {
        self.faces.len()
    }

    /// How many points have rows.
    pub fn rows(&self) -> usize {
        self.offsets.len() - 1
    }

    /// The shared normals, one per point ([`Smoothing::shared`]; zero where there is none),
    /// as a mesh's vertex normals.
    pub fn take_means(&mut self) -> Vec<[f32; 3]> {
        std::mem::take(&mut self.means)
    }

    /// The normal of corner (face `f`, vertex `v`), `n_f` being f's normal.
    #[inline]
    pub fn normal(
        &self,
        v: usize,
        f: usize,
        n_f: Vec3,
        work: &mut usize,
        skipped: &mut Count,
    ) -> Vec3 {
        if self.rows[v] == NONE {
            return Vec3::from(self.means[v]);
        }
        let around = self.row(v);
        if around.len() > *work {
            skipped.add(f, v as i64);
            return n_f;
        }
        *work -= around.len();
        let mut sum = Vec3::ZERO;
        for g in around {
            let n_g = Vec3::from(g.normal);
            // Strictly less than the crease angle: cos(angle) > cos(crease) (4.6.3.5).
            if g.face as usize == f || n_f.dot(n_g) > self.cos {
                sum += n_g;
            }
        }
        sum.try_normalize().unwrap_or(n_f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::faces::{Polygons, TexCoord};

    /// Every corner's normal is what 4.6.3.5 says, bit for bit: the sum, in face order, of
    /// the normals of the faces around its point that are closer to its face than the crease
    /// angle. On a bumpy surface with many creases, points whose faces cancel out, and a face
    /// with a repeated point; and only real creases keep rows.
    #[test]
    fn every_corner_takes_the_sum_of_its_near_faces() {
        let n: i32 = 60;
        let (mut points, mut index) = crate::faces::bumpy_grid(n, 99, 1.5);
        index.extend_from_slice(&[0, n, 1, n, -1]);
        // Fans of 40 faces: one nearly flat, one a steep cone, one with a fold on one side.
        for (c, (height, fold)) in [(0.05f32, 0.0f32), (3.0, 0.0), (0.05, 2.0)]
            .iter()
            .enumerate()
        {
            let centre = points.len() as i32;
            let x = 100.0 + 10.0 * c as f32;
            points.push([x, *height, 0.0]);
            for s in 0..40 {
                let a = s as f32 * std::f32::consts::TAU / 40.0;
                let up = if s < 5 { *fold } else { 0.0 } + 0.02 * (s % 3) as f32;
                points.push([x + a.cos(), up, a.sin()]);
            }
            for s in 0..40 {
                let (a, b) = (centre + 1 + s, centre + 1 + (s + 1) % 40);
                index.extend_from_slice(&[centre, b, a, -1]);
            }
        }
        // Two faces facing each other about one edge: their normals cancel at its points.
        let a = points.len() as i32;
        points.extend_from_slice(&[[0.0, -5.0, 0.0], [1.0, -5.0, 0.0], [0.0, -4.0, 0.0]]);
        points.push([0.0, -5.0, 0.0]);
        index.extend_from_slice(&[a, a + 1, a + 2, -1, a + 2, a + 1, a + 3, -1]);
        for crease in [0.3f32, 0.7, 1.2, 3.2] {
            let p = Polygons {
                points: &points,
                coord_index: &index,
                color: None,
                normal: None,
                tex_coord: TexCoord::None,
                ccw: true,
                convex: true,
                crease_angle: crease,
            };
            let faces = index.iter().filter(|&&i| i < 0).count();
            let mut face_normals = vec![[0.0f32; 3]; faces];
            let pass =
                crate::faces::face_pass_on(1, &points, &index, true, false, &mut face_normals);
            let kept = Kept {
                points: points.len(),
                index: &index,
                face_normals: &face_normals,
                clean: pass.clean,
                triangles: false,
            };
            let start = usize::MAX / 2;
            let s = Smoothing::new(&p, &kept, start);
            // Every pair test is charged, a failed one too: at least each crease row's pairs.
            let charged: usize = (0..s.rows())
                .map(|r| s.row_at(r).1)
                .filter(|row| row.iter().map(|g| Vec3::from(g.normal)).sum::<Vec3>() != Vec3::ZERO)
                .map(|row| row.len() * (row.len() - 1) / 2)
                .sum();
            assert!(start - s.work_left >= charged, "crease {crease}");
            // The faces around each point, with one entry per corner, in face order.
            let mut around: Vec<Vec<usize>> = vec![Vec::new(); points.len()];
            kept.each_points(&mut Vec::new(), |f, vs| {
                for &v in vs {
                    around[v as usize].push(f);
                }
            });
            let (mut work, mut skipped) = (usize::MAX, Count::default());
            let (mut corners, mut creases) = (0, 0);
            kept.each_points(&mut Vec::new(), |f, vs| {
                let n_f = Vec3::from(face_normals[f]);
                for &v in vs {
                    let mut sum = Vec3::ZERO;
                    for &g in &around[v as usize] {
                        let n_g = Vec3::from(face_normals[g]);
                        if g == f || n_f.dot(n_g) > crease.cos() {
                            sum += n_g;
                        }
                    }
                    let want = sum.try_normalize().unwrap_or(n_f);
                    let got = s
                        .shared(v as usize)
                        .map(Vec3::from)
                        .unwrap_or_else(|| s.normal(v as usize, f, n_f, &mut work, &mut skipped));
                    assert_eq!(
                        got.to_array().map(f32::to_bits),
                        want.to_array().map(f32::to_bits),
                        "crease {crease}, face {f}, point {v}"
                    );
                    corners += 1;
                }
            });
            for r in 0..s.rows() {
                let row: Vec<u32> = s.faces[s.offsets[r] as usize..s.offsets[r + 1] as usize]
                    .iter()
                    .map(|g| g.face)
                    .collect();
                let normal = |f: u32| Vec3::from(face_normals[f as usize]);
                let crease_pair = row.iter().any(|&f| {
                    row.iter()
                        .any(|&g| normal(f).dot(normal(g)) <= crease.cos())
                });
                let cancels = row.iter().map(|&f| normal(f)).sum::<Vec3>() == Vec3::ZERO;
                assert!(crease_pair || cancels, "crease {crease}: row {r} is smooth");
                creases += 1;
            }
            assert_eq!(skipped.n, 0);
            assert!(corners > 20_000);
            // Creases at the smaller angles, only the cancelling pair at π and beyond.
            if crease < 1.0 {
                assert!(creases > 100, "crease {crease}: {creases} rows");
            } else if crease > 3.0 {
                assert_eq!(creases, 2, "crease {crease}");
            }
        }
    }
}
