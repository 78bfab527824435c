//! Texture images (4.6.11, 6.22, 6.33): decoded into one form, sampled bilinearly with repeat or
//! clamp (6.48 no, 4.6.11 and geometry.md 9.6).

mod load;

pub(crate) use load::Textures;

use glam::{Vec2, Vec4};

/// A decoded texture: RGBA texels, bottom row first (texture space has t upward, 4.6.11.1),
/// and the component count that picks the row of Tables 4.5 and 4.6.
#[derive(Clone, Debug, PartialEq)]
pub struct Texture {
    /// Texels per row.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// 1 intensity, 2 intensity and alpha, 3 RGB, 4 RGBA (4.6.11.2). Intensity images are
    /// stored with R = G = B.
    pub components: u8,
    /// `width * height` texels, left to right, bottom row first.
    pub texels: Vec<[u8; 4]>,
    /// `repeatS`: wrap s, or clamp it to [0, 1].
    pub repeat_s: bool,
    /// `repeatT`.
    pub repeat_t: bool,
}

impl Texture {
    /// A decoded image (`vrml_geometry::image`, which gives the renderer and the writers one
    /// reading of every file), repeating in both directions; the caller sets the node's
    /// `repeatS` / `repeatT`.
    pub fn new(image: vrml_geometry::image::TextureImage) -> Texture {
        Texture {
            width: image.width,
            height: image.height,
            components: image.components,
            texels: image.texels,
            repeat_s: true,
            repeat_t: true,
        }
    }

    /// Whether some texel is not opaque: the shapes it covers are drawn with blending.
    pub fn has_alpha(&self) -> bool {
        matches!(self.components, 2 | 4) && self.texels.iter().any(|t| t[3] < 255)
    }

    /// The colour at (s, t), filtered bilinearly between the four nearest texel centres (the
    /// spec leaves filtering to the browser, 9.5). Components in [0, 1]. Colours are weighted
    /// by their alpha (premultiplied), so that the colour of a transparent texel does not
    /// bleed into its opaque neighbours.
    pub fn sample(&self, st: Vec2) -> Vec4 {
        let (x0, x1, fx) = axis(st.x, self.width, self.repeat_s);
        let (y0, y1, fy) = axis(st.y, self.height, self.repeat_t);
        let w = self.width as usize;
        let texel = |x: usize, y: usize| {
            let t = self.texels[y * w + x];
            let a = t[3] as f32;
            Vec4::new(t[0] as f32 * a, t[1] as f32 * a, t[2] as f32 * a, a)
        };
        let bottom = texel(x0, y0).lerp(texel(x1, y0), fx);
        let top = texel(x0, y1).lerp(texel(x1, y1), fx);
        let p = bottom.lerp(top, fy);
        if p.w <= 0.0 {
            return Vec4::ZERO;
        }
        let rgb = p.truncate() / (p.w * 255.0);
        rgb.extend(p.w / 255.0)
    }
}

/// A texture and its mipmap chain (each level half the size of the one before, down to 1 x 1,
/// each texel the alpha-weighted mean of the 2 x 2 texels it covers): a texture seen smaller
/// than its texels is filtered between the two levels nearest its footprint (trilinear), as
/// OpenGL browsers draw it, instead of shimmering. The spec leaves filtering open (9.5).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Mipmapped {
    /// Level 0 is the texture itself.
    pub levels: Vec<Texture>,
}

impl Mipmapped {
    pub fn new(base: Texture) -> Self {
        let mut levels = vec![base];
        while let Some(last) = levels.last()
            && (last.width > 1 || last.height > 1)
        {
            let next = half(last);
            levels.push(next);
        }
        Mipmapped { levels }
    }

    pub fn base(&self) -> &Texture {
        &self.levels[0]
    }

    /// The colour at `st` for a sample whose footprint spans `footprint` texels of level 0
    /// (1 or less: the texture itself, bilinearly).
    pub fn sample(&self, st: Vec2, footprint: f32) -> Vec4 {
        let lod = if footprint > 1.0 && footprint.is_finite() {
            footprint.log2().min((self.levels.len() - 1) as f32)
        } else {
            0.0
        };
        let level = lod.floor() as usize;
        let f = lod - level as f32;
        let a = self.levels[level].sample(st);
        match self.levels.get(level + 1) {
            Some(next) if f > 0.0 => a.lerp(next.sample(st), f),
            _ => a,
        }
    }
}

/// The next mipmap level of `t`: half as wide and high (at least 1), each texel the mean of
/// the texels it covers, colours weighted by their alpha.
fn half(t: &Texture) -> Texture {
    let (w, h) = (t.width as usize, t.height as usize);
    let (w2, h2) = ((w / 2).max(1), (h / 2).max(1));
    let mut texels = Vec::with_capacity(w2 * h2);
    for y in 0..h2 {
        for x in 0..w2 {
            let (mut sum, mut alpha, mut n) = ([0u32; 3], 0u32, 0u32);
            for sy in (2 * y)..(2 * y + 2).min(h) {
                for sx in (2 * x)..(2 * x + 2).min(w) {
                    let p = t.texels[sy * w + sx];
                    let a = p[3] as u32;
                    for k in 0..3 {
                        sum[k] += p[k] as u32 * a;
                    }
                    alpha += a;
                    n += 1;
                }
            }
            let c = |k: usize| sum[k].checked_div(alpha).unwrap_or(0) as u8;
            texels.push([c(0), c(1), c(2), ((alpha + n / 2) / n) as u8]);
        }
    }
    Texture {
        width: w2 as u32,
        height: h2 as u32,
        components: t.components,
        texels,
        repeat_s: t.repeat_s,
        repeat_t: t.repeat_t,
    }
}

/// The two texel indices along one axis of `n` texels around coordinate `c`, and the weight of
/// the second. Texel i has its centre at (i + 0.5) / n. Repeat wraps the coordinate (and the
/// neighbour across the edge); clamp holds it in [0, 1] and the neighbours inside the image
/// (geometry.md 9.6).
fn axis(c: f32, n: u32, repeat: bool) -> (usize, usize, f32) {
    let n_f = n as f32;
    let c = if c.is_finite() { c } else { 0.0 };
    if repeat {
        let x = (c - c.floor()) * n_f - 0.5;
        let x0 = x.floor();
        let f = x - x0;
        let i0 = (x0 as i64).rem_euclid(n as i64) as usize;
        let i1 = (i0 + 1) % n as usize;
        (i0, i1, f)
    } else {
        let x = (c.clamp(0.0, 1.0) * n_f - 0.5).clamp(0.0, n_f - 1.0);
        let x0 = x.floor();
        let i0 = x0 as usize;
        let i1 = (i0 + 1).min(n as usize - 1);
        (i0, i1, x - x0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_by_one(repeat: bool) -> Texture {
        Texture {
            width: 2,
            height: 1,
            components: 3,
            texels: vec![[0, 0, 0, 255], [255, 255, 255, 255]],
            repeat_s: repeat,
            repeat_t: repeat,
        }
    }

    #[test]
    fn texel_centres_give_their_own_colour() {
        let t = two_by_one(false);
        assert_eq!(t.sample(Vec2::new(0.25, 0.5)).x, 0.0);
        assert_eq!(t.sample(Vec2::new(0.75, 0.5)).x, 1.0);
        assert_eq!(t.sample(Vec2::new(0.5, 0.5)).x, 0.5);
    }

    #[test]
    fn clamp_holds_the_edge_and_repeat_wraps_across_it() {
        let clamp = two_by_one(false);
        assert_eq!(clamp.sample(Vec2::new(-3.0, 0.5)).x, 0.0);
        assert_eq!(clamp.sample(Vec2::new(1.0, 0.5)).x, 1.0);
        assert_eq!(clamp.sample(Vec2::new(7.0, 0.5)).x, 1.0);
        let repeat = two_by_one(true);
        // s = 0 lies between the last texel (white) and the first (black).
        assert_eq!(repeat.sample(Vec2::new(0.0, 0.5)).x, 0.5);
        assert_eq!(repeat.sample(Vec2::new(2.25, 0.5)).x, 0.0);
        assert_eq!(repeat.sample(Vec2::new(-0.25, 0.5)).x, 1.0);
    }

    #[test]
    fn transparent_texels_do_not_darken_their_neighbours() {
        let t = Texture {
            width: 2,
            height: 1,
            components: 4,
            texels: vec![[255, 255, 255, 255], [0, 0, 0, 0]],
            repeat_s: false,
            repeat_t: false,
        };
        let half = t.sample(Vec2::new(0.5, 0.5));
        assert!(
            (half - Vec4::new(1.0, 1.0, 1.0, 0.5)).length() < 1e-6,
            "{half}"
        );
    }

    #[test]
    fn mipmaps_average_down_to_one_texel_and_filter_by_footprint() {
        let t = Texture {
            width: 4,
            height: 2,
            components: 3,
            texels: [[0, 0, 0, 255], [255, 255, 255, 255]].repeat(4),
            repeat_s: true,
            repeat_t: true,
        };
        let m = Mipmapped::new(t);
        let sizes: Vec<(u32, u32)> = m.levels.iter().map(|l| (l.width, l.height)).collect();
        assert_eq!(sizes, [(4, 2), (2, 1), (1, 1)]);
        // Black and white stripes one texel wide: grey once a sample spans two texels.
        assert_eq!(m.sample(Vec2::new(0.125, 0.5), 1.0).x, 0.0);
        assert!((m.sample(Vec2::new(0.125, 0.5), 2.0).x - 0.5).abs() < 0.01);
        assert!((m.sample(Vec2::new(0.125, 0.5), 1000.0).x - 0.5).abs() < 0.01);
        assert_eq!(m.sample(Vec2::new(0.125, 0.5), f32::NAN).x, 0.0);
    }

    #[test]
    fn odd_coordinates_do_not_panic() {
        for repeat in [false, true] {
            let t = two_by_one(repeat);
            for c in [f32::NAN, f32::INFINITY, -1e30, 1e30, -0.0] {
                let v = t.sample(Vec2::new(c, c));
                assert!(v.is_finite());
            }
        }
    }
}
