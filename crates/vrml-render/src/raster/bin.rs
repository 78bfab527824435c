//! From world primitives to tile lists: projection of every vertex, the order of drawing
//! (opaque in scene order, transparent back to front), culling, clipping, line and point
//! quads, and binning into tiles. Chunks of primitives are binned in parallel and joined in
//! order, so the tile lists (and so the picture) do not depend on the thread count.

use super::clip;
use super::{Frame, Numbering, Prim, Proj};
use crate::threads;
use glam::Vec3;

/// Largest sample coordinate (in absolute value) a primitive may reach: with 8 fractional
/// bits, edge functions stay far inside i64.
const GUARD_SAMPLES: f32 = (1u32 << 20) as f32;

/// The entry kinds in a tile list: bits 29 and 30 of an entry.
pub(crate) const KIND_SHIFT: u32 = 29;
pub(crate) const INDEX_MASK: u32 = (1 << KIND_SHIFT) - 1;
pub(crate) const TRIANGLE: u32 = 0;
pub(crate) const CLIPPED: u32 = 1;
pub(crate) const QUAD: u32 = 2;

/// Projected vertices of every mesh and point set (line segments are clipped in 3D first).
pub(crate) struct Projected {
    pub meshes: Vec<Vec<Proj>>,
    pub points: Vec<Vec<Proj>>,
}

/// Project every vertex (in parallel chunks for big meshes).
pub(crate) fn project(frame: &Frame) -> Projected {
    let p = &frame.projection;
    let one = |q: Vec3| -> Proj {
        let c = p.clip(q);
        if c.z >= p.near && c.z.is_finite() {
            let (x, y) = p.screen(c);
            [x, y, 1.0 / c.z]
        } else {
            [0.0, 0.0, -1.0]
        }
    };
    let list = |positions: &[Vec3]| -> Vec<Proj> {
        const CHUNK: usize = 1 << 16;
        if positions.len() <= CHUNK {
            return positions.iter().map(|&q| one(q)).collect();
        }
        let chunks = positions.len().div_ceil(CHUNK);
        threads::run(frame.threads, chunks, |c| {
            let end = ((c + 1) * CHUNK).min(positions.len());
            positions[c * CHUNK..end]
                .iter()
                .map(|&q| one(q))
                .collect::<Vec<_>>()
        })
        .concat()
    };
    let draw = frame.draw;
    Projected {
        meshes: draw.meshes.iter().map(|m| list(&m.positions)).collect(),
        points: draw.points.iter().map(|q| list(&q.positions)).collect(),
    }
}

/// Which looks are drawn with blending: some transparency, or a texture with alpha.
pub(crate) fn transparent_looks(frame: &Frame) -> Vec<bool> {
    frame
        .draw
        .looks
        .iter()
        .map(|look| {
            let material = look.material.is_some_and(|m| m.transparency > 0.0);
            let texture = look
                .texture
                .is_some_and(|t| frame.shading.textures[t].base().has_alpha());
            material || texture
        })
        .collect()
}

/// The unified ids of the opaque primitives in scene order, and of the transparent ones from
/// the farthest to the nearest (by the distance of their centre along the view direction).
pub(crate) fn order(frame: &Frame, numbering: &Numbering) -> (Vec<u32>, Vec<u32>) {
    let blend = transparent_looks(frame);
    let draw = frame.draw;
    let forward = frame.projection.orientation * Vec3::NEG_Z;
    let eye = frame.projection.eye;
    let depth = |p: Vec3| (p - eye).dot(forward);
    let mut opaque = Vec::new();
    let mut transparent: Vec<(f32, u32)> = Vec::new();
    for (m, mesh) in draw.meshes.iter().enumerate() {
        let first = numbering.triangle(m, 0);
        let ids = first..first + mesh.triangles.len() as u32;
        if blend[mesh.look] {
            for (t, ids) in mesh.triangles.iter().zip(ids) {
                let [a, b, c] =
                    t.map(|i| mesh.positions.get(i as usize).copied().unwrap_or_default());
                transparent.push((depth((a + b + c) / 3.0), ids));
            }
        } else {
            opaque.extend(ids);
        }
    }
    for (l, lines) in draw.lines.iter().enumerate() {
        for (s, seg) in lines.segments.iter().enumerate() {
            let id = numbering.segment(l, s);
            if blend[lines.look] {
                let [a, b] =
                    seg.map(|i| lines.positions.get(i as usize).copied().unwrap_or_default());
                transparent.push((depth((a + b) / 2.0), id));
            } else {
                opaque.push(id);
            }
        }
    }
    for (p, points) in draw.points.iter().enumerate() {
        for (i, &q) in points.positions.iter().enumerate() {
            let id = numbering.point(p, i);
            if blend[points.look] {
                transparent.push((depth(q), id));
            } else {
                opaque.push(id);
            }
        }
    }
    // Stable: equal depths keep scene order.
    transparent.sort_by(|a, b| b.0.total_cmp(&a.0));
    (opaque, transparent.into_iter().map(|(_, id)| id).collect())
}

/// The tiles: squares of `tile_px` pixels (the last row and column may be smaller).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Grid {
    pub tile_px: usize,
    pub samples: usize,
    pub tiles_x: usize,
    pub tiles_y: usize,
    pub width: usize,
    pub height: usize,
}

impl Grid {
    /// Tiles of about 64 x 64 samples.
    pub fn new(frame: &Frame) -> Grid {
        let samples = frame.samples as usize;
        let tile_px = (64 / samples).max(4);
        let (width, height) = (frame.width as usize, frame.height as usize);
        Grid {
            tile_px,
            samples,
            tiles_x: width.div_ceil(tile_px),
            tiles_y: height.div_ceil(tile_px),
            width,
            height,
        }
    }

    pub fn count(&self) -> usize {
        self.tiles_x * self.tiles_y
    }

    /// Tile `t`'s pixels: `(x0, y0, width, height)`.
    pub fn pixel_rect(&self, t: usize) -> (usize, usize, usize, usize) {
        let (tx, ty) = (t % self.tiles_x, t / self.tiles_x);
        let (x0, y0) = (tx * self.tile_px, ty * self.tile_px);
        let w = self.tile_px.min(self.width - x0);
        let h = self.tile_px.min(self.height - y0);
        (x0, y0, w, h)
    }

    /// Tile `t`'s samples: `(x0, y0, x1, y1)`, ends excluded.
    pub fn sample_rect(&self, t: usize) -> (usize, usize, usize, usize) {
        let (x0, y0, w, h) = self.pixel_rect(t);
        let s = self.samples;
        (x0 * s, y0 * s, (x0 + w) * s, (y0 + h) * s)
    }

    /// The tiles a sample-space box touches, as tile column and row ranges (ends excluded), or
    /// `None` when the box holds no sample centre inside the picture.
    fn tiles_of(&self, min: [f32; 2], max: [f32; 2]) -> Option<(usize, usize, usize, usize)> {
        let (ws, hs) = (
            (self.width * self.samples) as i64,
            (self.height * self.samples) as i64,
        );
        // In the rasterizer's fixed point (8 fractional bits, truncated), sample i has its
        // centre at i·256 + 128: the same test decides which samples a triangle may cover.
        let fixed = |c: f32| (c * 256.0) as i64;
        let x0 = ((fixed(min[0]) - 128 + 255) >> 8).max(0);
        let y0 = ((fixed(min[1]) - 128 + 255) >> 8).max(0);
        let x1 = ((fixed(max[0]) - 128) >> 8).min(ws - 1);
        let y1 = ((fixed(max[1]) - 128) >> 8).min(hs - 1);
        if x0 > x1 || y0 > y1 {
            return None;
        }
        let ts = (self.tile_px * self.samples) as i64;
        Some((
            (x0 / ts) as usize,
            (x1 / ts) as usize + 1,
            (y0 / ts) as usize,
            (y1 / ts) as usize + 1,
        ))
    }
}

/// A triangle clipped by the near plane or the guard band (a piece of one).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Clipped {
    pub v: [Proj; 3],
    /// The unified id of the whole triangle.
    pub id: u32,
}

/// A line segment or point drawn as a screen-space quad.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Quad {
    /// Convex, in order.
    pub corners: [Proj; 4],
    /// The segment's ends on screen (for a point, both the point), after clipping...
    pub a: Proj,
    pub b: Proj,
    /// ...and their parameters along the whole segment.
    pub ta: f32,
    pub tb: f32,
    /// The unified id of the segment or point.
    pub id: u32,
}

/// The primitives of each tile, in drawing order.
#[derive(Default)]
pub(crate) struct Bins {
    pub tiles: Vec<Vec<u32>>,
    pub clipped: Vec<Clipped>,
    pub quads: Vec<Quad>,
}

/// Bin the primitives `ids` (unified ids, in drawing order).
pub(crate) fn bin(
    frame: &Frame,
    grid: &Grid,
    numbering: &Numbering,
    projected: &Projected,
    ids: &[u32],
) -> Bins {
    const CHUNK: usize = 1 << 15;
    let chunks = ids.len().div_ceil(CHUNK);
    let parts = threads::run(frame.threads, chunks, |c| {
        let end = ((c + 1) * CHUNK).min(ids.len());
        let mut binner = Binner::new(frame, grid, numbering, projected);
        for &id in &ids[c * CHUNK..end] {
            binner.add(id);
        }
        binner.bins
    });
    let mut out = Bins {
        tiles: vec![Vec::new(); grid.count()],
        ..Bins::default()
    };
    for part in parts {
        let clipped_base = out.clipped.len() as u32;
        let quad_base = out.quads.len() as u32;
        for (tile, list) in out.tiles.iter_mut().zip(part.tiles) {
            tile.extend(list.into_iter().map(|e| match e >> KIND_SHIFT {
                CLIPPED => e + clipped_base,
                QUAD => e + quad_base,
                _ => e,
            }));
        }
        out.clipped.extend(part.clipped);
        out.quads.extend(part.quads);
    }
    out
}

struct Binner<'a> {
    frame: &'a Frame<'a>,
    grid: &'a Grid,
    numbering: &'a Numbering,
    projected: &'a Projected,
    /// The guard band in clip units: `|x| <= guard·w`.
    guard: f32,
    bins: Bins,
}

impl<'a> Binner<'a> {
    fn new(
        frame: &'a Frame,
        grid: &'a Grid,
        numbering: &'a Numbering,
        projected: &'a Projected,
    ) -> Self {
        let p = &frame.projection;
        Binner {
            frame,
            grid,
            numbering,
            projected,
            guard: 2.0 * GUARD_SAMPLES / p.width.max(p.height) - 1.0,
            bins: Bins {
                tiles: vec![Vec::new(); grid.count()],
                ..Bins::default()
            },
        }
    }

    fn push(&mut self, entry: u32, min: [f32; 2], max: [f32; 2]) {
        if let Some((x0, x1, y0, y1)) = self.grid.tiles_of(min, max) {
            for ty in y0..y1 {
                for tx in x0..x1 {
                    self.bins.tiles[ty * self.grid.tiles_x + tx].push(entry);
                }
            }
        }
    }

    fn add(&mut self, id: u32) {
        match self.numbering.locate(id) {
            Prim::Triangle { mesh, index } => self.triangle(id, mesh, index),
            Prim::Segment { lines, index } => self.segment(id, lines, index),
            Prim::Point { points, index } => self.point(id, points, index),
        }
    }

    fn triangle(&mut self, id: u32, m: usize, index: usize) {
        let mesh = &self.frame.draw.meshes[m];
        let proj = &self.projected.meshes[m];
        let [i0, i1, i2] = mesh.triangles[index].map(|i| i as usize);
        let (Some(&a), Some(&b), Some(&c)) = (proj.get(i0), proj.get(i1), proj.get(i2)) else {
            return;
        };
        let fast = [a, b, c]
            .iter()
            .all(|v| v[2] > 0.0 && v[0].abs() < GUARD_SAMPLES && v[1].abs() < GUARD_SAMPLES);
        if fast {
            if let Some((min, max)) = visible(a, b, c, mesh.solid) {
                self.push(TRIANGLE << KIND_SHIFT | id, min, max);
            }
            return;
        }
        // Clip in 3D: recompute clip coordinates from the world positions.
        let p = &self.frame.projection;
        let corners = [i0, i1, i2].map(|i| p.clip(mesh.positions[i]));
        if corners.iter().any(|c| !c.is_finite()) {
            return;
        }
        let polygon = clip::polygon(&corners, p.near, self.guard);
        if polygon.len() < 3 {
            return;
        }
        let screen: Vec<Proj> = polygon
            .iter()
            .map(|&c| {
                let (x, y) = p.screen(c);
                [x, y, 1.0 / c.z]
            })
            .collect();
        for k in 1..screen.len() - 1 {
            let (a, b, c) = (screen[0], screen[k], screen[k + 1]);
            if let Some((min, max)) = visible(a, b, c, mesh.solid) {
                let index = self.bins.clipped.len() as u32;
                self.bins.clipped.push(Clipped { v: [a, b, c], id });
                self.push(CLIPPED << KIND_SHIFT | index, min, max);
            }
        }
    }

    fn segment(&mut self, id: u32, l: usize, index: usize) {
        let lines = &self.frame.draw.lines[l];
        let [i0, i1] = lines.segments[index].map(|i| i as usize);
        let (Some(&pa), Some(&pb)) = (lines.positions.get(i0), lines.positions.get(i1)) else {
            return;
        };
        let p = &self.frame.projection;
        let (ca, cb) = (p.clip(pa), p.clip(pb));
        if !(ca.is_finite() && cb.is_finite()) {
            return;
        }
        let Some((t0, t1)) = clip::segment(ca, cb, p.near, self.guard) else {
            return;
        };
        let end = |t: f32| {
            let c = ca.lerp(cb, t);
            let (x, y) = p.screen(c);
            [x, y, 1.0 / c.z]
        };
        let (a, b) = (end(t0), end(t1));
        let half = self.frame.line_width * self.frame.samples as f32 / 2.0;
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let length = (dx * dx + dy * dy).sqrt();
        // Across the segment; a segment seen end-on is a square.
        let (nx, ny, ex, ey) = if length > 1e-6 {
            (-dy / length * half, dx / length * half, 0.0, 0.0)
        } else {
            (0.0, half, half, 0.0)
        };
        let corners = [
            [a[0] + nx - ex, a[1] + ny - ey, a[2]],
            [b[0] + nx + ex, b[1] + ny + ey, b[2]],
            [b[0] - nx + ex, b[1] - ny + ey, b[2]],
            [a[0] - nx - ex, a[1] - ny - ey, a[2]],
        ];
        self.quad(Quad {
            corners,
            a,
            b,
            ta: t0,
            tb: t1,
            id,
        });
    }

    fn point(&mut self, id: u32, p_index: usize, index: usize) {
        let proj = self.projected.points[p_index][index];
        if !(proj[2] > 0.0 && proj[0].abs() < GUARD_SAMPLES && proj[1].abs() < GUARD_SAMPLES) {
            return;
        }
        let half = self.frame.point_size * self.frame.samples as f32 / 2.0;
        let [x, y, iw] = proj;
        let corners = [
            [x - half, y - half, iw],
            [x + half, y - half, iw],
            [x + half, y + half, iw],
            [x - half, y + half, iw],
        ];
        self.quad(Quad {
            corners,
            a: proj,
            b: proj,
            ta: 0.0,
            tb: 0.0,
            id,
        });
    }

    fn quad(&mut self, quad: Quad) {
        let mut min = [f32::INFINITY; 2];
        let mut max = [f32::NEG_INFINITY; 2];
        for c in &quad.corners {
            for k in 0..2 {
                min[k] = min[k].min(c[k]);
                max[k] = max[k].max(c[k]);
            }
        }
        if !(min[0].is_finite() && min[1].is_finite() && max[0].is_finite() && max[1].is_finite()) {
            return;
        }
        let index = self.bins.quads.len() as u32;
        self.bins.quads.push(quad);
        self.push(QUAD << KIND_SHIFT | index, min, max);
    }
}

/// The sample-space bounding box of a screen triangle, or `None` when it has no area or is a
/// back face of a solid shape. A front face is counterclockwise as seen on screen (4.6.3.4):
/// with y down, its signed area is negative.
fn visible(a: Proj, b: Proj, c: Proj, solid: bool) -> Option<([f32; 2], [f32; 2])> {
    let area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if area == 0.0 || area.is_nan() || (solid && area > 0.0) {
        return None;
    }
    let min = [a[0].min(b[0]).min(c[0]), a[1].min(b[1]).min(c[1])];
    let max = [a[0].max(b[0]).max(c[0]), a[1].max(b[1]).max(c[1])];
    Some((min, max))
}
