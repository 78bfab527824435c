//! One tile: rasterize its opaque primitives into a depth and visibility buffer, shade each
//! covered sample once (the Background behind the rest), blend its transparent primitives back
//! to front, and average each pixel's samples.

use super::bin::{Bins, CLIPPED, Grid, INDEX_MASK, KIND_SHIFT, Projected, QUAD, TRIANGLE};
use super::{Frame, Numbering, Prim, Proj};
use crate::shade::Fragment;
use glam::Vec3;

/// No primitive covers the sample.
const EMPTY: u32 = u32::MAX;
/// Set in a visibility entry when the triangle is seen from its back.
const BACK: u32 = 1 << 31;
/// Lines and points are pulled this much toward the eye (in 1/w), so that a line drawn on a
/// face is seen, as OpenGL browsers do with a polygon offset.
const LINE_BIAS: f32 = 1.0 + 1.0 / 4096.0;

/// The tile's samples, row by row.
struct Buffers {
    width: usize,
    height: usize,
    depth: Vec<f32>,
    ids: Vec<u32>,
    color: Vec<Vec3>,
}

/// Draw tile `t`: its RGB pixels, rows top first.
pub(crate) fn draw(
    frame: &Frame,
    grid: &Grid,
    numbering: &Numbering,
    projected: &Projected,
    opaque: &Bins,
    transparent: &Bins,
    t: usize,
) -> Vec<u8> {
    let (x0, y0, x1, y1) = grid.sample_rect(t);
    let (width, height) = (x1 - x0, y1 - y0);
    let far = frame.projection.far;
    let init = if far.is_finite() { 1.0 / far } else { 0.0 };
    let mut buffers = Buffers {
        width,
        height,
        depth: vec![init; width * height],
        ids: vec![EMPTY; width * height],
        color: vec![Vec3::ZERO; width * height],
    };
    let ctx = Context {
        frame,
        numbering,
        projected,
    };

    for &entry in &opaque.tiles[t] {
        let Buffers { depth, ids, .. } = &mut buffers;
        ctx.raster(opaque, entry, (x0, y0, x1, y1), |i, _, _, iw, back| {
            if iw > depth[i] {
                depth[i] = iw;
                ids[i] = entry | if back { BACK } else { 0 };
            }
        });
    }

    // The Background is smooth: one colour per pixel (at its centre) serves all its samples
    // that no primitive covers.
    let uniform = frame.background.uniform_color();
    let s = grid.samples;
    for py in 0..height / s {
        for px in 0..width / s {
            let mut sky = uniform;
            for j in py * s..(py + 1) * s {
                for i in px * s..(px + 1) * s {
                    let k = j * width + i;
                    buffers.color[k] = match buffers.ids[k] {
                        EMPTY => *sky.get_or_insert_with(|| {
                            let (cx, cy) = ((x0 + px * s) as f32, (y0 + py * s) as f32);
                            let half = s as f32 / 2.0;
                            frame
                                .background
                                .color(frame.projection.ray(cx + half, cy + half))
                        }),
                        id => {
                            let (x, y) = ((x0 + i) as f32 + 0.5, (y0 + j) as f32 + 0.5);
                            ctx.shade(opaque, id & !BACK, x, y, id & BACK != 0).0
                        }
                    };
                }
            }
        }
    }

    for &entry in &transparent.tiles[t] {
        let Buffers { depth, color, .. } = &mut buffers;
        ctx.raster(transparent, entry, (x0, y0, x1, y1), |i, x, y, iw, back| {
            if iw > depth[i] {
                let (c, a) = ctx.shade(transparent, entry, x, y, back);
                color[i] = c * a + color[i] * (1.0 - a);
            }
        });
    }

    resolve(&buffers, grid.samples)
}

/// Average each pixel's samples into bytes.
fn resolve(b: &Buffers, s: usize) -> Vec<u8> {
    let (pw, ph) = (b.width / s, b.height / s);
    let mut out = Vec::with_capacity(pw * ph * 3);
    let scale = 1.0 / (s * s) as f32;
    for py in 0..ph {
        for px in 0..pw {
            let mut sum = Vec3::ZERO;
            for j in 0..s {
                let row = (py * s + j) * b.width + px * s;
                for c in &b.color[row..row + s] {
                    sum += *c;
                }
            }
            let c = (sum * scale).clamp(Vec3::ZERO, Vec3::ONE) * 255.0;
            out.extend([c.x, c.y, c.z].map(|v| (v + 0.5) as u8));
        }
    }
    out
}

struct Context<'a> {
    frame: &'a Frame<'a>,
    numbering: &'a Numbering,
    projected: &'a Projected,
}

impl Context<'_> {
    /// Rasterize tile-list entry `entry` inside the sample rectangle `rect`, calling
    /// `cover(index in tile, x, y, 1/w, back)` for each sample centre it covers.
    fn raster(
        &self,
        bins: &Bins,
        entry: u32,
        rect: (usize, usize, usize, usize),
        mut cover: impl FnMut(usize, f32, f32, f32, bool),
    ) {
        let index = (entry & INDEX_MASK) as usize;
        match entry >> KIND_SHIFT {
            TRIANGLE => {
                let Prim::Triangle { mesh, index: tri } = self.numbering.locate(index as u32)
                else {
                    return;
                };
                let m = &self.frame.draw.meshes[mesh];
                let proj = &self.projected.meshes[mesh];
                let v = m.triangles[tri].map(|i| proj[i as usize]);
                triangle(v, rect, m.solid, 1.0, &mut cover);
            }
            CLIPPED => {
                let clipped = &bins.clipped[index];
                let solid = match self.numbering.locate(clipped.id) {
                    Prim::Triangle { mesh, .. } => self.frame.draw.meshes[mesh].solid,
                    _ => false,
                };
                triangle(clipped.v, rect, solid, 1.0, &mut cover);
            }
            QUAD => {
                let c = bins.quads[index].corners;
                triangle([c[0], c[1], c[2]], rect, false, LINE_BIAS, &mut cover);
                triangle([c[0], c[2], c[3]], rect, false, LINE_BIAS, &mut cover);
            }
            _ => {}
        }
    }

    /// The colour and alpha of entry `entry` at sample position (x, y), fog applied.
    fn shade(&self, bins: &Bins, entry: u32, x: f32, y: f32, back: bool) -> (Vec3, f32) {
        let index = (entry & INDEX_MASK) as usize;
        let (color, alpha, position) = match entry >> KIND_SHIFT {
            TRIANGLE => self.shade_triangle(index as u32, x, y, back),
            CLIPPED => self.shade_triangle(bins.clipped[index].id, x, y, back),
            _ => self.shade_quad(&bins.quads[index], x, y),
        };
        let color = match &self.frame.fog {
            Some(fog) => fog.apply(color, (position - self.frame.projection.eye).length()),
            None => color,
        };
        (color, alpha)
    }

    /// A triangle's sample: its place on the triangle is where the sample's ray meets it, so
    /// the attributes are interpolated perspective-correctly whatever clipping did.
    fn shade_triangle(&self, id: u32, x: f32, y: f32, back: bool) -> (Vec3, f32, Vec3) {
        let Prim::Triangle { mesh, index } = self.numbering.locate(id) else {
            return (Vec3::ZERO, 1.0, Vec3::ZERO);
        };
        let draw = self.frame.draw;
        let m = &draw.meshes[mesh];
        let [i0, i1, i2] = m.triangles[index].map(|i| i as usize);
        let (p0, p1, p2) = (m.positions[i0], m.positions[i1], m.positions[i2]);
        let eye = self.frame.projection.eye;
        let dir = self.frame.projection.ray(x, y);
        let [w0, w1, w2] = barycentric(eye, dir, p0, p1, p2);
        let position = p0 * w0 + p1 * w1 + p2 * w2;
        let geometric = (p1 - p0).cross(p2 - p0).normalize_or_zero();
        let mut normal = if m.normals.len() == m.positions.len() {
            (m.normals[i0] * w0 + m.normals[i1] * w1 + m.normals[i2] * w2)
                .try_normalize()
                .unwrap_or(geometric)
        } else {
            geometric
        };
        if back {
            // Two-sided lighting: the back is lit with the reversed normal (4.6.3.4).
            normal = -normal;
        }
        let color = (m.colors.len() == m.positions.len())
            .then(|| m.colors[i0] * w0 + m.colors[i1] * w1 + m.colors[i2] * w2);
        let textured = m.tex_coords.len() == m.positions.len();
        let tex_coord =
            textured.then(|| m.tex_coords[i0] * w0 + m.tex_coords[i1] * w1 + m.tex_coords[i2] * w2);
        // The footprint of the sample on the texture: where the rays through the next samples
        // meet the triangle's plane (not clamped to the triangle, so edges do not shrink it).
        let tex_step = (textured && draw.looks[m.look].texture.is_some())
            .then(|| {
                let st = |x: f32, y: f32| {
                    let dir = self.frame.projection.ray(x, y);
                    plane_weights(eye, dir, p0, p1, p2).map(|[a, b, c]| {
                        m.tex_coords[i0] * a + m.tex_coords[i1] * b + m.tex_coords[i2] * c
                    })
                };
                let here = st(x, y)?;
                Some([st(x + 1.0, y)? - here, st(x, y + 1.0)? - here])
            })
            .flatten();
        let fragment = Fragment {
            position,
            normal,
            to_eye: (eye - position).normalize_or_zero(),
            color,
            tex_coord,
            tex_step,
        };
        let scope = draw.scopes.get(m.scope).map_or(&[][..], Vec::as_slice);
        let (c, a) = self
            .frame
            .shading
            .shade(&draw.looks[m.look], scope, &fragment);
        (c, a, position)
    }

    /// A line or point sample: unlit; the colour of the Color node, else the Material's
    /// emissiveColor, else white (6.24, 6.36).
    fn shade_quad(&self, quad: &super::bin::Quad, x: f32, y: f32) -> (Vec3, f32, Vec3) {
        let draw = self.frame.draw;
        let (a, b) = (quad.a, quad.b);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let length2 = dx * dx + dy * dy;
        let s = if length2 > 0.0 {
            (((x - a[0]) * dx + (y - a[1]) * dy) / length2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        // Perspective-correct parameter along the whole segment.
        let iw = a[2] + (b[2] - a[2]) * s;
        let t = ((quad.ta * a[2]) + (quad.tb * b[2] - quad.ta * a[2]) * s) / iw;
        let (look, position, color) = match self.numbering.locate(quad.id) {
            Prim::Segment { lines, index } => {
                let l = &draw.lines[lines];
                let [i0, i1] = l.segments[index].map(|i| i as usize);
                let position = l.positions[i0].lerp(l.positions[i1], t);
                let color = (l.colors.len() == l.positions.len())
                    .then(|| l.colors[i0].lerp(l.colors[i1], t));
                (l.look, position, color)
            }
            Prim::Point { points, index } => {
                let p = &draw.points[points];
                let color = (p.colors.len() == p.positions.len()).then(|| p.colors[index]);
                (p.look, p.positions[index], color)
            }
            Prim::Triangle { .. } => return (Vec3::ZERO, 1.0, Vec3::ZERO),
        };
        let look = &draw.looks[look];
        let material = look.material;
        let color = color.unwrap_or(material.map_or(Vec3::ONE, |m| m.emissive));
        let alpha = material.map_or(1.0, |m| 1.0 - m.transparency.clamp(0.0, 1.0));
        (color.clamp(Vec3::ZERO, Vec3::ONE), alpha, position)
    }
}

/// Barycentric weights of the point where the ray `eye + t·dir` meets the plane of triangle
/// (p0, p1, p2) (Möller–Trumbore), held inside the triangle.
fn barycentric(eye: Vec3, dir: Vec3, p0: Vec3, p1: Vec3, p2: Vec3) -> [f32; 3] {
    let (e1, e2) = (p1 - p0, p2 - p0);
    let pv = dir.cross(e2);
    let det = e1.dot(pv);
    if det.abs() < f32::MIN_POSITIVE || !det.is_finite() {
        return [1.0 / 3.0; 3];
    }
    let inv = 1.0 / det;
    let tv = eye - p0;
    let u = (tv.dot(pv) * inv).max(0.0);
    let v = (dir.dot(tv.cross(e1)) * inv).max(0.0);
    let (u, v) = if u + v > 1.0 {
        (u / (u + v), v / (u + v))
    } else {
        (u, v)
    };
    if !(u.is_finite() && v.is_finite()) {
        return [1.0 / 3.0; 3];
    }
    [1.0 - u - v, u, v]
}

/// The weights of the triangle's corners at the point where the ray from `eye` along `dir`
/// meets the triangle's plane, inside the triangle or not; `None` when the ray runs along it.
fn plane_weights(eye: Vec3, dir: Vec3, p0: Vec3, p1: Vec3, p2: Vec3) -> Option<[f32; 3]> {
    let (e1, e2) = (p1 - p0, p2 - p0);
    let pv = dir.cross(e2);
    let det = e1.dot(pv);
    if det.abs() < f32::MIN_POSITIVE || !det.is_finite() {
        return None;
    }
    let inv = 1.0 / det;
    let tv = eye - p0;
    let u = tv.dot(pv) * inv;
    let v = dir.dot(tv.cross(e1)) * inv;
    (u.is_finite() && v.is_finite()).then_some([1.0 - u - v, u, v])
}

/// Rasterize one screen triangle inside `rect` (sample indices, ends excluded): exact integer
/// edge functions with 8 fractional bits and the top-left rule, so triangles that share an
/// edge cover each sample on it once. `cover(index, x, y, 1/w, back)`; 1/w is interpolated
/// linearly on screen (it is exactly linear there) and multiplied by `bias`.
fn triangle(
    v: [Proj; 3],
    rect: (usize, usize, usize, usize),
    solid: bool,
    bias: f32,
    cover: &mut impl FnMut(usize, f32, f32, f32, bool),
) {
    // 8 fractional bits. Truncation is as exact as rounding for watertightness (a vertex
    // shared by two triangles snaps to the same point in both) and needs no libm call.
    let fixed = |c: f32| (c * 256.0) as i64;
    let mut p = v.map(|q| (fixed(q[0]), fixed(q[1]), q[2]));
    let area = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
    if area == 0 {
        return;
    }
    // A front face is counterclockwise as seen on screen (4.6.3.4): with y down, its signed
    // area is negative.
    let back = area > 0;
    if back && solid {
        return;
    }
    if !back {
        p.swap(1, 2);
    }
    let area = area.abs();
    // The samples whose centres (i + 0.5 in samples, i·256 + 128 in fixed point) lie in the
    // bounding box: i from ceil((min - 128) / 256) to floor((max - 128) / 256).
    let (x0, y0, x1, y1) = rect;
    let min_x = p[0].0.min(p[1].0).min(p[2].0);
    let max_x = p[0].0.max(p[1].0).max(p[2].0);
    let min_y = p[0].1.min(p[1].1).min(p[2].1);
    let max_y = p[0].1.max(p[1].1).max(p[2].1);
    let sx0 = ((min_x - 128 + 255) >> 8).max(x0 as i64);
    let sy0 = ((min_y - 128 + 255) >> 8).max(y0 as i64);
    let sx1 = (((max_x - 128) >> 8) + 1).min(x1 as i64);
    let sy1 = (((max_y - 128) >> 8) + 1).min(y1 as i64);
    if sx1 <= sx0 || sy1 <= sy0 {
        return;
    }
    let (sx0, sy0, sx1, sy1) = (sx0 as usize, sy0 as usize, sx1 as usize, sy1 as usize);

    // Edge k runs from p[k+1] to p[k+2]: its function is the weight of vertex k.
    struct Edge {
        value: i64,
        step_x: i64,
        step_y: i64,
        bias: i64,
    }
    let start_x = (sx0 as i64) * 256 + 128;
    let start_y = (sy0 as i64) * 256 + 128;
    let edge = |a: (i64, i64, f32), b: (i64, i64, f32)| {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let top_left = dy < 0 || (dy == 0 && dx > 0);
        Edge {
            value: dx * (start_y - a.1) - dy * (start_x - a.0),
            step_x: -dy * 256,
            step_y: dx * 256,
            bias: if top_left { 0 } else { -1 },
        }
    };
    let mut edges = [edge(p[1], p[2]), edge(p[2], p[0]), edge(p[0], p[1])];
    let inv_area = 1.0 / area as f32;
    let weights = [p[0].2 * inv_area, p[1].2 * inv_area, p[2].2 * inv_area];
    let max_iw = p[0].2.max(p[1].2).max(p[2].2) * bias;
    let width = x1 - x0;
    for y in sy0..sy1 {
        let mut e = [edges[0].value, edges[1].value, edges[2].value];
        for x in sx0..sx1 {
            if e[0] + edges[0].bias >= 0 && e[1] + edges[1].bias >= 0 && e[2] + edges[2].bias >= 0 {
                let iw = (e[0] as f32 * weights[0]
                    + e[1] as f32 * weights[1]
                    + e[2] as f32 * weights[2])
                    * bias;
                let index = (y - y0) * width + (x - x0);
                cover(index, x as f32 + 0.5, y as f32 + 0.5, iw.min(max_iw), back);
            }
            e[0] += edges[0].step_x;
            e[1] += edges[1].step_x;
            e[2] += edges[2].step_x;
        }
        for edge in &mut edges {
            edge.value += edge.step_y;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn covered(v: [Proj; 3], solid: bool) -> Vec<(usize, bool)> {
        let mut out = Vec::new();
        triangle(v, (0, 0, 8, 8), solid, 1.0, &mut |i, _, _, _, back| {
            out.push((i, back))
        });
        out
    }

    #[test]
    fn two_triangles_sharing_an_edge_cover_each_sample_once() {
        // A square from (1, 1) to (7, 7) split along its diagonal, both front-facing
        // (counterclockwise as seen on screen), with sample centres exactly on the diagonal.
        let a = [1.0, 1.0, 1.0];
        let b = [7.0, 1.0, 1.0];
        let c = [7.0, 7.0, 1.0];
        let d = [1.0, 7.0, 1.0];
        let mut count = [0u32; 64];
        for (i, back) in covered([a, d, c], true)
            .into_iter()
            .chain(covered([a, c, b], true))
        {
            assert!(!back);
            count[i] += 1;
        }
        // Samples with centres in [1, 7): 6 x 6.
        assert_eq!(count.iter().filter(|&&c| c == 1).count(), 36);
        assert!(count.iter().all(|&c| c <= 1));
    }

    #[test]
    fn back_faces_are_culled_only_when_solid() {
        let v = [[1.0, 1.0, 1.0], [7.0, 1.0, 1.0], [1.0, 7.0, 1.0]];
        assert!(covered(v, true).is_empty());
        let two_sided = covered(v, false);
        assert!(!two_sided.is_empty() && two_sided.iter().all(|&(_, back)| back));
    }

    #[test]
    fn barycentric_of_a_ray_through_a_vertex() {
        let w = barycentric(
            Vec3::new(0.0, 0.0, 5.0),
            Vec3::new(1.0, 0.0, -5.0),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
            Vec3::new(0.0, -1.0, 0.0),
        );
        assert!((w[0] - 1.0).abs() < 1e-6 && w[1].abs() < 1e-6 && w[2].abs() < 1e-6);
    }
}
