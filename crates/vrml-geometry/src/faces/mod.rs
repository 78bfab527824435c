//! The polygon pipeline of IndexedFaceSet (6.23, 4.6.3), which ElevationGrid and Extrusion also
//! run on the faces they build: faces split at -1, degenerate ones dropped (and counted, so the
//! caller can warn), per-face Newell normals, creaseAngle smoothing by vertex identity, the four
//! colour and normal bindings, texture coordinates, triangulation (fan for `convex TRUE`,
//! earcut on the best-fit plane for `convex FALSE`), and welding of corners that agree on every
//! attribute.
//!
//! Everything is a pass over packed arrays: no allocation per face or vertex (earcut, for
//! concave faces only, allocates per face), no hashing. A million-vertex mesh costs a few
//! arrays of one word per corner.

mod smooth;
mod smooth_triangles;
mod triangulate;
pub(crate) mod weld;

use crate::mesh::Vertices;
use glam::{DVec3, Vec3};
use smooth::Smoothing;
use weld::Weld;

#[derive(Clone, Copy)]
/// One polygon mesh in IndexedFaceSet terms.
pub(crate) struct Polygons<'a> {
    /// The points (`coord.point`); a vertex's identity is its index here.
    pub points: &'a [[f32; 3]],
    /// Faces separated by -1 (`coordIndex`).
    pub coord_index: &'a [i32],
    /// Colours (`color`, `colorIndex`, `colorPerVertex`).
    pub color: Option<Binding<'a, [f32; 3]>>,
    /// Normals (`normal`, `normalIndex`, `normalPerVertex`); `None` generates them.
    pub normal: Option<Binding<'a, [f32; 3]>>,
    /// Texture coordinates.
    pub tex_coord: TexCoord<'a>,
    /// Vertices counterclockwise seen from the front.
    pub ccw: bool,
    /// Faces are convex (fan) or not (earcut).
    pub convex: bool,
    /// Radians; neighbouring faces closer than this are smoothed (4.6.3.5).
    pub crease_angle: f32,
}

/// Values bound per vertex or per face, with or without an index list (6.23's four cases).
#[derive(Clone, Copy)]
pub(crate) struct Binding<'a, T> {
    /// The values (`Color.color`, `Normal.vector`).
    pub values: &'a [T],
    /// The index list (`colorIndex`, `normalIndex`); empty means none.
    pub index: &'a [i32],
    /// Per vertex (TRUE) or per face.
    pub per_vertex: bool,
}

/// Where texture coordinates come from.
#[derive(Clone, Copy)]
pub(crate) enum TexCoord<'a> {
    /// None wanted.
    None,
    /// Per vertex, through `index` (`texCoordIndex`) or, when it is empty, `coordIndex`.
    Given {
        /// The coordinates.
        values: &'a [[f32; 2]],
        /// The index list.
        index: &'a [i32],
    },
    /// IndexedFaceSet's default: the bounding box of the points that faces use, the longest
    /// side along s (6.23).
    BoundingBox,
}

/// How often one kind of bad input occurred, and where first.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Count {
    /// How many.
    pub n: usize,
    /// The first face (or list position) it happened at.
    pub first: usize,
    /// The offending value there, where there is one.
    pub value: i64,
}

impl Count {
    pub(crate) fn add(&mut self, at: usize, value: i64) {
        if self.n == 0 {
            self.first = at;
            self.value = value;
        }
        self.n += 1;
    }
}

/// Bad references of one binding.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct IndexProblems {
    /// The index list ended before the corner or face needing it (the fallback was used).
    pub short: Count,
    /// An index (given, or taken from coordIndex or the face number) past the values.
    pub out_of_range: Count,
}

/// What went wrong, counted, for the caller to turn into warnings naming its own fields.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub(crate) struct Problems {
    /// coordIndex values below -1 (read as face ends).
    pub separators: Count,
    /// Faces with a coordIndex past the points (skipped).
    pub out_of_range: Count,
    /// Faces with fewer than 3 distinct vertices or no area (skipped).
    pub degenerate: Count,
    /// `convex FALSE` faces earcut could not triangulate (fanned instead).
    pub triangulation: Count,
    /// Colour references.
    pub color: IndexProblems,
    /// Normal references.
    pub normal: IndexProblems,
    /// Texture coordinate references.
    pub tex_coord: IndexProblems,
    /// Given normals of zero length (the face normal was used).
    pub zero_normals: Count,
    /// Vertices whose creaseAngle smoothing exceeded the work limit (flat there).
    pub smoothing: Count,
}

/// Limits for one mesh.
#[derive(Clone, Copy)]
pub(crate) struct Limits {
    /// Most triangles.
    pub triangles: usize,
    /// Most face-pair comparisons for creaseAngle smoothing.
    pub smoothing_work: usize,
}

/// The mesh would have more triangles than allowed.
#[derive(Debug)]
pub(crate) struct TooMany(pub usize);

/// The corners of face `coord_index[start..end]` that remain after dropping consecutive
/// repeats and a last vertex equal to the first, as positions in coord_index.
pub(crate) enum Face {
    Ok,
    OutOfRange(i32),
    Degenerate,
}

/// Faces of an index list: `each(face, start, end)` for every run between negative values
/// (any negative ends a face, as browsers read it; values below -1 are counted). A final run
/// without -1 is a face too.
pub(crate) fn for_each_face(
    index: &[i32],
    separators: &mut Count,
    mut each: impl FnMut(usize, usize, usize),
) {
    let (mut face, mut start) = (0, 0);
    for (k, &i) in index.iter().enumerate() {
        if i < 0 {
            if i < -1 {
                separators.add(k, i64::from(i));
            }
            each(face, start, k);
            face += 1;
            start = k + 1;
        }
    }
    if start < index.len() {
        each(face, start, index.len());
    }
}

/// Keep the corners of `index[start..end]` that make a polygon, in `out` (positions in index).
pub(crate) fn corners(
    points: usize,
    index: &[i32],
    start: usize,
    end: usize,
    out: &mut Vec<u32>,
) -> Face {
    out.clear();
    if end - start == 3 {
        // Most faces are triangles: three checks, no loop.
        let (a, b, c) = (index[start], index[start + 1], index[start + 2]);
        for v in [a, b, c] {
            if v as u32 as usize >= points {
                return Face::OutOfRange(v);
            }
        }
        if a == b || b == c || c == a {
            return Face::Degenerate;
        }
        out.extend_from_slice(&[start as u32, start as u32 + 1, start as u32 + 2]);
        return Face::Ok;
    }
    for k in start..end {
        let v = index[k];
        if v as u32 as usize >= points {
            return Face::OutOfRange(v);
        }
        if out.last().is_some_and(|&last| index[last as usize] == v) {
            continue;
        }
        out.push(k as u32);
    }
    while out.len() > 1 && index[out[0] as usize] == index[out[out.len() - 1] as usize] {
        out.pop();
    }
    if out.len() < 3 {
        Face::Degenerate
    } else {
        Face::Ok
    }
}

/// The faces that pass 1 kept (a non-zero normal), for the later passes. When every face of
/// the mesh was kept whole (no repeated, missing or out-of-range points: the usual case),
/// their corners are the index runs as they are and need no second check.
pub(crate) struct Kept<'a> {
    pub points: usize,
    pub index: &'a [i32],
    pub face_normals: &'a [[f32; 3]],
    pub clean: bool,
    /// Clean, and every face a triangle followed by a separator: face `f` is
    /// `index[4f..4f + 3]`, and the passes read it so, without looking for separators.
    pub triangles: bool,
}

impl<'a> Kept<'a> {
    /// `visit(f, corners)` for every kept face, `corners` being positions in coordIndex.
    #[inline]
    pub fn each(&self, ks: &mut Vec<u32>, mut visit: impl FnMut(usize, &[u32])) {
        let mut ignored = Count::default();
        for_each_face(self.index, &mut ignored, |f, start, end| {
            // A clean mesh kept every face (no need to read its normal).
            if !self.clean && self.face_normals[f] == [0.0; 3] {
                return;
            }
            if self.clean {
                ks.clear();
                ks.extend(start as u32..end as u32);
            } else if !matches!(corners(self.points, self.index, start, end, ks), Face::Ok) {
                return;
            }
            visit(f, ks);
        });
    }

    /// `visit(f, points)` for every kept face, `points` being its corners' point numbers (the
    /// coordIndex values): for the passes that need no corner positions, without copying a
    /// clean face's corners.
    #[inline]
    pub fn each_points(&self, buf: &mut Vec<i32>, mut visit: impl FnMut(usize, &[i32])) {
        if self.triangles {
            for (f, face) in self.index.chunks_exact(4).enumerate() {
                visit(f, &face[..3]);
            }
            return;
        }
        let mut ignored = Count::default();
        let mut ks = Vec::new();
        for_each_face(self.index, &mut ignored, |f, start, end| {
            // A clean mesh kept every face (no need to read its normal).
            if !self.clean && self.face_normals[f] == [0.0; 3] {
                return;
            }
            if self.clean {
                visit(f, &self.index[start..end]);
            } else if matches!(
                corners(self.points, self.index, start, end, &mut ks),
                Face::Ok
            ) {
                buf.clear();
                buf.extend(ks.iter().map(|&k| self.index[k as usize]));
                visit(f, buf);
            }
        });
    }
}

/// The area vector of a polygon (Newell's normal, twice the area for a planar one), in f64 and
/// relative to the first vertex so that large coordinates keep their precision; `None` when it
/// is too small to give a direction (collinear or coincident points).
pub(crate) fn newell(points: &[[f32; 3]], index: &[i32], ks: &[u32]) -> Option<DVec3> {
    let p = |k: u32| Vec3::from(points[index[k as usize] as usize]).as_dvec3();
    let p0 = p(ks[0]);
    let mut n = DVec3::ZERO;
    let mut scale = 0.0f64;
    let mut prev = p(ks[1]) - p0;
    scale = scale.max(prev.length_squared());
    for &k in &ks[2..] {
        let next = p(k) - p0;
        scale = scale.max(next.length_squared());
        n += prev.cross(next);
        prev = next;
    }
    // f32 inputs: points meant to be collinear are off by about 1e-7 of their size.
    let length = n.length();
    (length.is_finite() && length > 1e-7 * scale).then_some(n)
}

/// [`newell`] of the triangle `q`, normalised: bit for bit what `newell(..).normalize()`
/// gives (the same operations in the same order; the length is computed once and reused, as
/// normalising computes it again the same way).
#[inline]
fn newell_triangle(q: [Vec3; 3]) -> Option<Vec3> {
    let p0 = q[0].as_dvec3();
    let prev = q[1].as_dvec3() - p0;
    let next = q[2].as_dvec3() - p0;
    let scale = 0.0f64.max(prev.length_squared()).max(next.length_squared());
    let n = DVec3::ZERO + prev.cross(next);
    let length = n.length();
    (length.is_finite() && length > 1e-7 * scale).then(|| (n * (1.0 / length)).as_vec3())
}

/// Tessellate `p`: the vertices (positions, normals, colours if bound, texture coordinates if
/// asked for), the triangles, and (in `problems`) what was wrong.
pub(crate) fn tessellate(
    p: &Polygons,
    limits: Limits,
    problems: &mut Problems,
) -> Result<(Vertices, Vec<[u32; 3]>), TooMany> {
    // Several meshes often share one big Coordinate, each using a few of its points: the
    // per-point arrays below are then sized by the points in use, not by the Coordinate
    // (bindings still look up through the original coordIndex).
    if p.points.len() > 4096 && p.coord_index.len().saturating_mul(2) < p.points.len() {
        let n = p.points.len();
        let mut used: Vec<u32> = p
            .coord_index
            .iter()
            .filter(|&&i| i >= 0 && (i as usize) < n)
            .map(|&i| i as u32)
            .collect();
        used.sort_unstable();
        used.dedup();
        let points: Vec<[f32; 3]> = used.iter().map(|&v| p.points[v as usize]).collect();
        // Out-of-range values stay as they are (still out of range, and warned about as
        // written); separators too.
        let index: Vec<i32> = p
            .coord_index
            .iter()
            .map(|&i| match used.binary_search(&(i as u32)) {
                Ok(at) if i >= 0 => at as i32,
                _ => i,
            })
            .collect();
        let compact = Polygons {
            points: &points,
            coord_index: &index,
            ..*p
        };
        return build(&compact, p.coord_index, limits, problems);
    }
    build(p, p.coord_index, limits, problems)
}

/// [`tessellate`], with `original` the coordIndex that per-vertex bindings without an index
/// list follow (the same as `p.coord_index` unless the points were compacted).
fn build(
    p: &Polygons,
    original: &[i32],
    limits: Limits,
    problems: &mut Problems,
) -> Result<(Vertices, Vec<[u32; 3]>), TooMany> {
    let points = p.points;
    let index = p.coord_index;
    let mut ks: Vec<u32> = Vec::with_capacity(16);

    // Pass 1: face normals, triangle count, the box of the points in use (faces split
    // across threads: each face's normal is a pure function of its corners).
    let faces = index.iter().filter(|&&i| i < 0).count()
        + usize::from(index.last().is_some_and(|&i| i >= 0));
    let mut face_normals: Vec<[f32; 3]> = vec![[0.0; 3]; faces];
    let want_box = matches!(p.tex_coord, TexCoord::BoundingBox);
    let pass = face_pass(points, index, p.ccw, want_box, &mut face_normals);
    problems.separators = pass.separators;
    problems.out_of_range = pass.out_of_range;
    problems.degenerate = pass.degenerate;
    let (triangles, clean, lo, hi) = (pass.triangles, pass.clean, pass.lo, pass.hi);
    if triangles > limits.triangles {
        return Err(TooMany(triangles));
    }
    // Pass 2: what smoothing needs (nothing for flat shading or given normals).
    let kept = Kept {
        points: points.len(),
        index,
        face_normals: &face_normals,
        clean,
        triangles: clean && triangles == faces && index.len() == faces * 4,
    };
    let smoothing = Smoothing::wanted(p).then(|| Smoothing::new(p, &kept, limits.smoothing_work));
    let plain = p.color.is_none() && matches!(p.tex_coord, TexCoord::None);
    if plain
        && kept.triangles
        && let Some(s) = &smoothing
        && s.unused == 0
    {
        let s = smoothing.expect("smoothing");
        // The crease rows carry the normals they need: the face normals' memory can hold
        // the triangles instead of fresh pages.
        drop(face_normals);
        let built = smooth_triangles::build(points, index, p.ccw, s, &mut problems.smoothing);
        return Ok(built);
    }

    let box_axes = box_mapping(lo, hi);

    // Pass 3: corners to vertices, faces to triangles.
    // The most vertices there can be: one per corner (every separator but perhaps a last
    // one ends a face), or, smoothed without colours or texture coordinates, one per point
    // but for the crease points, which have at most one per corner of theirs.
    let corners = index.len().saturating_sub(faces) + 1;
    let most = match (&smoothing, plain) {
        (Some(s), true) => (points.len() - s.rows() + s.listed()).min(corners),
        _ => corners,
    };
    let mut weld = Weld::new(
        points.len(),
        most,
        p.color.is_some(),
        !matches!(p.tex_coord, TexCoord::None),
    );
    let mut out: Vec<[u32; 3]> = Vec::with_capacity(triangles);
    let mut vertices: Vec<u32> = Vec::with_capacity(16);
    let mut scratch = triangulate::Scratch::default();
    let mut work = smoothing.as_ref().map_or(0, |s| s.work_left);
    // Without colours and texture coordinates, a point whose corners share one normal has one
    // vertex.
    kept.each(&mut ks, |f, ks| {
        let n_f = Vec3::from(face_normals[f]);
        if let (true, 3, Some(s)) = (plain, ks.len(), &smoothing) {
            // The usual big mesh: triangles, smoothed, no colours or texture coordinates.
            // What the general path below does for them, without its corner list.
            let mut t = [0u32; 3];
            for (slot, &k) in t.iter_mut().zip(ks.iter()) {
                let v = index[k as usize] as usize;
                *slot = match s.shared(v) {
                    Some(n) => weld.only(v, points[v], n),
                    None => {
                        let n = s.normal(v, f, n_f, &mut work, &mut problems.smoothing);
                        weld.vertex(v, points[v], n.into(), None, None)
                    }
                };
            }
            out.push(if p.ccw { t } else { [t[0], t[2], t[1]] });
            return;
        }
        vertices.clear();
        for &k in ks.iter() {
            let k = k as usize;
            let v = index[k] as usize;
            if let (true, Some(s)) = (plain, &smoothing)
                && let Some(n) = s.shared(v)
            {
                vertices.push(weld.only(v, points[v], n));
                continue;
            }
            let normal = match (&p.normal, &smoothing) {
                (Some(b), _) => given_normal(b, f, k, original, n_f, problems),
                (None, Some(s)) => s.normal(v, f, n_f, &mut work, &mut problems.smoothing),
                (None, None) => n_f,
            };
            // Table 4.5: white where there is no usable colour.
            let color = p
                .color
                .as_ref()
                .map(|b| lookup(b, f, k, original, &mut problems.color).unwrap_or([1.0; 3]));
            let tex = match p.tex_coord {
                TexCoord::None => None,
                TexCoord::Given { values, index: ti } => {
                    let b = Binding {
                        values,
                        index: ti,
                        per_vertex: true,
                    };
                    Some(lookup(&b, f, k, original, &mut problems.tex_coord).unwrap_or([0.0; 2]))
                }
                TexCoord::BoundingBox => Some(box_axes.map(points[v])),
            };
            vertices.push(weld.vertex(v, points[v], normal.into(), color, tex));
        }
        let positions = &weld.positions;
        let before = out.len();
        if p.convex || vertices.len() == 3 {
            triangulate::fan(&vertices, positions, &mut out);
        } else if !triangulate::earcut(&vertices, positions, n_f, &mut scratch, &mut out) {
            problems.triangulation.add(f, 0);
            triangulate::fan(&vertices, positions, &mut out);
        }
        if !p.ccw {
            // The front is the other side: wind the triangles the other way (4.6.3.3).
            for t in &mut out[before..] {
                t.swap(1, 2);
            }
        }
    });
    Ok((weld.finish(), out))
}

/// What pass 1 found over a run of faces.
pub(crate) struct FacePass {
    triangles: usize,
    /// Every face kept whole (see [`Kept::clean`]).
    pub clean: bool,
    separators: Count,
    out_of_range: Count,
    degenerate: Count,
    lo: Vec3,
    hi: Vec3,
}

impl FacePass {
    /// The faces of `self` followed by those of `next`.
    fn then(mut self, next: FacePass) -> FacePass {
        let first = |a: &mut Count, b: Count| {
            if a.n == 0 {
                *a = b;
            } else {
                a.n += b.n;
            }
        };
        self.triangles += next.triangles;
        self.clean &= next.clean;
        first(&mut self.separators, next.separators);
        first(&mut self.out_of_range, next.out_of_range);
        first(&mut self.degenerate, next.degenerate);
        self.lo = self.lo.min(next.lo);
        self.hi = self.hi.max(next.hi);
        self
    }
}

/// Below this many coordIndex values, pass 1 stays on the calling thread.
const PARALLEL_MIN: usize = 1 << 16;

/// Face normals of every face of `index` into `normals` (zero for a face that is skipped),
/// with the counts of pass 1. Large meshes are cut into runs of whole faces, one per thread;
/// the results do not depend on the cut (each normal depends on its face alone, the counts
/// merge in order).
fn face_pass(
    points: &[[f32; 3]],
    index: &[i32],
    ccw: bool,
    want_box: bool,
    normals: &mut [[f32; 3]],
) -> FacePass {
    face_pass_on(
        threads_for(index.len()),
        points,
        index,
        ccw,
        want_box,
        normals,
    )
}

/// A run of whole faces of a coordIndex: `index[start..end]`, faces `first_face..` (`faces`
/// of them).
pub(crate) struct Run {
    pub start: usize,
    pub end: usize,
    pub first_face: usize,
    pub faces: usize,
}

/// `index` cut into at most `threads` runs of whole faces of about equal length, each cut
/// after a separator.
pub(crate) fn runs_of(index: &[i32], threads: usize) -> Vec<Run> {
    let mut cuts = vec![0usize];
    for t in 1..threads.max(1) {
        let at = (index.len() * t / threads).max(*cuts.last().unwrap());
        let after = index[at..].iter().position(|&i| i < 0).map(|k| at + k + 1);
        match after {
            Some(end) if end < index.len() => cuts.push(end),
            _ => break,
        }
    }
    cuts.push(index.len());
    cuts.dedup();
    let mut face = 0;
    cuts.windows(2)
        .map(|w| {
            let run = &index[w[0]..w[1]];
            let faces = run.iter().filter(|&&i| i < 0).count()
                + usize::from(w[1] == index.len() && run.last().is_some_and(|&i| i >= 0));
            let r = Run {
                start: w[0],
                end: w[1],
                first_face: face,
                faces,
            };
            face += faces;
            r
        })
        .collect()
}

/// How many threads a pass over `len` coordIndex values gets.
pub(crate) fn threads_for(len: usize) -> usize {
    if len < PARALLEL_MIN { 1 } else { cores() }
}

/// The threads a large pass is split across: the cores, at most 8.
pub(crate) fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get().min(8))
}

/// [`face_pass`] on `threads` threads.
pub(crate) fn face_pass_on(
    threads: usize,
    points: &[[f32; 3]],
    index: &[i32],
    ccw: bool,
    want_box: bool,
    normals: &mut [[f32; 3]],
) -> FacePass {
    if threads <= 1 {
        return face_run(points, index, 0, 0, ccw, want_box, normals);
    }
    let mut runs = Vec::new();
    let mut rest = normals;
    for run in runs_of(index, threads) {
        let (mine, others) = std::mem::take(&mut rest).split_at_mut(run.faces);
        rest = others;
        runs.push((run.start, run.first_face, &index[run.start..run.end], mine));
    }
    std::thread::scope(|scope| {
        let handles: Vec<_> = runs
            .into_iter()
            .map(|(offset, face, run, mine)| {
                scope.spawn(move || face_run(points, run, offset, face, ccw, want_box, mine))
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("face normals do not panic"))
            .reduce(FacePass::then)
            .expect("at least one run")
    })
}

/// [`face_pass`] over one run of whole faces: `index` starts at position `offset` of the
/// whole coordIndex, with face number `first_face`.
fn face_run(
    points: &[[f32; 3]],
    index: &[i32],
    offset: usize,
    first_face: usize,
    ccw: bool,
    want_box: bool,
    normals: &mut [[f32; 3]],
) -> FacePass {
    let mut pass = FacePass {
        triangles: 0,
        clean: true,
        separators: Count::default(),
        out_of_range: Count::default(),
        degenerate: Count::default(),
        lo: Vec3::splat(f32::INFINITY),
        hi: Vec3::splat(f32::NEG_INFINITY),
    };
    let mut ks: Vec<u32> = Vec::with_capacity(16);
    let mut separators = Count::default();
    for_each_face(index, &mut separators, |f, start, end| {
        let at = first_face + f;
        if end - start == 3 {
            // Most faces are triangles: the same checks and the same arithmetic as below
            // (`corners`, `newell`, normalising), without the corner list.
            let [a, b, c] = [index[start], index[start + 1], index[start + 2]];
            if let Some(&v) = [a, b, c]
                .iter()
                .find(|&&v| v as u32 as usize >= points.len())
            {
                pass.clean = false;
                pass.out_of_range.add(at, i64::from(v));
                return;
            }
            if a == b || b == c || c == a {
                pass.clean = false;
                pass.degenerate.add(at, 0);
                return;
            }
            let q = [a, b, c].map(|v| Vec3::from(points[v as usize]));
            match newell_triangle(q) {
                None => {
                    pass.clean = false;
                    pass.degenerate.add(at, 0);
                }
                Some(n) => {
                    normals[f] = if ccw { n } else { -n }.into();
                    pass.triangles += 1;
                    if want_box {
                        for q in q {
                            pass.lo = pass.lo.min(q);
                            pass.hi = pass.hi.max(q);
                        }
                    }
                }
            }
            return;
        }
        let face = corners(points.len(), index, start, end, &mut ks);
        pass.clean &= matches!(face, Face::Ok) && ks.len() == end - start;
        match face {
            Face::OutOfRange(v) => pass.out_of_range.add(at, i64::from(v)),
            Face::Degenerate => pass.degenerate.add(at, 0),
            Face::Ok => match newell(points, index, &ks) {
                None => {
                    pass.clean = false;
                    pass.degenerate.add(at, 0);
                }
                Some(n) => {
                    let n = n.normalize().as_vec3();
                    let n = if ccw { n } else { -n };
                    normals[f] = n.into();
                    pass.triangles += ks.len() - 2;
                    if want_box {
                        for &k in &ks {
                            let q = Vec3::from(points[index[k as usize] as usize]);
                            pass.lo = pass.lo.min(q);
                            pass.hi = pass.hi.max(q);
                        }
                    }
                }
            },
        }
    });
    if separators.n > 0 {
        separators.first += offset;
    }
    pass.separators = separators;
    pass
}

/// A given normal for corner `k` of face `f`, renormalised (6.30: they shall be unit length);
/// the face normal when the reference is bad or the normal has no length.
fn given_normal(
    b: &Binding<[f32; 3]>,
    f: usize,
    k: usize,
    index: &[i32],
    n_f: Vec3,
    problems: &mut Problems,
) -> Vec3 {
    match lookup(b, f, k, index, &mut problems.normal) {
        None => n_f,
        Some(n) => {
            let n = Vec3::from(n);
            let length = n.length();
            if length > 0.0 && length.is_finite() {
                n / length
            } else {
                problems.zero_normals.add(f, 0);
                n_f
            }
        }
    }
}

/// The value bound to corner `k` of face `f` (6.23's table), or `None` when the reference is
/// out of range. A too short index list falls back to coordIndex (per vertex) or the face
/// number (per face), as X_ITE does.
pub(crate) fn lookup<T: Copy>(
    b: &Binding<T>,
    f: usize,
    k: usize,
    coord_index: &[i32],
    problems: &mut IndexProblems,
) -> Option<T> {
    let i = if b.per_vertex {
        if b.index.is_empty() {
            i64::from(coord_index[k])
        } else if let Some(&i) = b.index.get(k) {
            i64::from(i)
        } else {
            problems.short.add(k, b.index.len() as i64);
            i64::from(coord_index[k])
        }
    } else if b.index.is_empty() {
        f as i64
    } else if let Some(&i) = b.index.get(f) {
        i64::from(i)
    } else {
        problems.short.add(f, b.index.len() as i64);
        f as i64
    };
    let at = if b.per_vertex { k } else { f };
    match usize::try_from(i).ok().and_then(|i| b.values.get(i)) {
        Some(v) => Some(*v),
        None => {
            problems.out_of_range.add(at, i);
            None
        }
    }
}

/// IndexedFaceSet's default texture mapping (6.23): s along the longest side of the box, t
/// along the second longest (ties in the order X, Y, Z), both divided by the longest extent.
#[derive(Clone, Copy)]
struct BoxAxes {
    lo: Vec3,
    s: usize,
    t: usize,
    inv: f32,
}

fn box_mapping(lo: Vec3, hi: Vec3) -> BoxAxes {
    let size = (hi - lo).max(Vec3::ZERO);
    let mut axes = [0usize, 1, 2];
    // Stable: equal extents keep X before Y before Z.
    axes.sort_by(|&a, &b| size[b].total_cmp(&size[a]));
    let longest = size[axes[0]];
    BoxAxes {
        lo: if lo.is_finite() { lo } else { Vec3::ZERO },
        s: axes[0],
        t: axes[1],
        inv: if longest > 0.0 && longest.is_finite() {
            1.0 / longest
        } else {
            0.0
        },
    }
}

impl BoxAxes {
    fn map(&self, p: [f32; 3]) -> [f32; 2] {
        let d = Vec3::from(p) - self.lo;
        [d[self.s] * self.inv, d[self.t] * self.inv]
    }
}

/// A test mesh: an n × n grid of points at unit spacing with random heights below `height`
/// (a fixed sequence from `seed`), two triangles per cell, each ended by -1.
#[cfg(test)]
pub(crate) fn bumpy_grid(n: i32, seed: u32, height: f32) -> (Vec<[f32; 3]>, Vec<i32>) {
    let mut seed = seed;
    let mut next = || {
        seed = seed.wrapping_mul(1664525).wrapping_add(1013904223);
        (seed >> 8) as f32 / (1 << 24) as f32
    };
    let points = (0..n * n)
        .map(|k| [(k % n) as f32, next() * height, (k / n) as f32])
        .collect();
    let mut index = Vec::new();
    for i in 0..n - 1 {
        for j in 0..n - 1 {
            let (v, w) = (i * n + j, (i + 1) * n + j);
            index.extend_from_slice(&[v, w, v + 1, -1, v + 1, w, w + 1, -1]);
        }
    }
    (points, index)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Pass 1 gives the same normals and counts, bit for bit, however many threads share it;
    /// with bad faces (out of range, degenerate, separators below -1) spread over the runs.
    #[test]
    fn face_pass_is_the_same_on_any_number_of_threads() {
        let n: i32 = 200;
        let mut points = Vec::new();
        let mut seed = 12345u32;
        let mut next = || {
            seed = seed.wrapping_mul(1664525).wrapping_add(1013904223);
            (seed >> 8) as f32 / (1 << 24) as f32
        };
        for i in 0..n {
            for j in 0..n {
                points.push([i as f32, next(), j as f32]);
            }
        }
        let mut index = Vec::new();
        for i in 0..n - 1 {
            for j in 0..n - 1 {
                let v = i * n + j;
                let w = v + n;
                if (i + j) % 97 == 0 {
                    index.extend_from_slice(&[v, v, w, -1]); // degenerate
                } else if (i + j) % 101 == 0 {
                    index.extend_from_slice(&[v, 1 << 30, w, -2]); // out of range, odd end
                } else if j % 2 == 0 {
                    index.extend_from_slice(&[v, v + 1, w + 1, w, -1]); // a quad
                } else {
                    index.extend_from_slice(&[v, v + 1, w, -1, v + 1, w + 1, w, -1]);
                }
            }
        }
        index.extend_from_slice(&[0, 1, n]); // a last face without -1
        let faces = index.iter().filter(|&&i| i < 0).count() + 1;
        let run = |threads: usize| {
            let mut normals = vec![[0.0f32; 3]; faces];
            let pass = face_pass_on(threads, &points, &index, true, true, &mut normals);
            let key = (
                pass.triangles,
                pass.clean,
                pass.separators,
                pass.out_of_range,
                pass.degenerate,
                pass.lo.to_array().map(f32::to_bits),
                pass.hi.to_array().map(f32::to_bits),
            );
            let bits: Vec<[u32; 3]> = normals.iter().map(|n| n.map(f32::to_bits)).collect();
            (key, bits)
        };
        let one = run(1);
        assert!(
            one.0.2.n > 0 && one.0.3.n > 0 && one.0.4.n > 0,
            "{:?}",
            one.0
        );
        for threads in [2, 3, 7, 64] {
            assert!(run(threads) == one, "{threads} threads differ from one");
        }
    }
}
