//! Text drawn as a texture font, the way view3dscene (Castle Game Engine) draws it: each glyph
//! rasterised once at a small pixel size with the font's TrueType hinting, the bitmaps packed
//! into one intensity-alpha texture, and each character a textured quad, magnified (and so
//! blurred) by the texture filter. This is not the spec's picture of Text: [`super::tessellate`]
//! makes that, from the outlines. It is what a renderer uses to match the peer's pictures
//! (vrml-render's `TextGlyphs::TextureFont`), since outline glyphs cannot cover the same pixels
//! as a 20-pixel bitmap seen 4 times larger.
//!
//! The glyphs are hinted by `skrifa` (the TrueType interpreter, FreeType's default smooth
//! target) and their coverage computed by `ab_glyph_rasterizer` (exact area coverage, as
//! FreeType's smooth rasteriser). The tests hold six glyphs to FreeType's boxes, advances and
//! ink (within 3 %); a one-off comparison over the printable ASCII of four faces (freetype-py,
//! not kept) found the same boxes and advances and 1.4 % of the ink apart.
//!
//! The layout is Castle's `TextProxy`, measured against view3dscene 4.2 where its source and
//! the installed program differ:
//! * one bitmap pixel is `size / row`, where `row` is the height of "Wy" in the bitmaps (19 for
//!   every DejaVu face at 20 pixels): so the em is `size × 20 / 19`;
//! * characters advance by whole pixels (the hinted advance), lines are `row × spacing` apart;
//!   the major justification places each line by its width in pixels (BEGIN and FIRST at 0,
//!   MIDDLE centred, END ending at 0);
//! * the minor justification as Castle's `StringPosY`: FIRST puts the first baseline at 0; the
//!   others put the bottom of the block at 0 (BEGIN), the middle (MIDDLE) or the top (END),
//!   each line's baseline `(descent − 1) × spacing` pixels above its row's bottom, where
//!   `descent` is how far "y" reaches below its baseline;
//! * every glyph is one pixel higher than its baseline (measured: 1.0 for each justification,
//!   with spacing 1 and 2);
//! * each quad is its bitmap widened by half a texel of transparent padding on every side, so
//!   the filter fades the glyph out instead of cutting it.
//!
//! Castle ignores `length`, `maxExtent`, `horizontal`, `leftToRight` and `topToBottom`, and so
//! does this layout: text is horizontal, left to right, top to bottom.

use std::collections::HashMap;

use ab_glyph_rasterizer::{Rasterizer, point};
use skrifa::instance::{LocationRef, Size};
use skrifa::outline::{DrawSettings, HintingInstance, HintingOptions, OutlineGlyph, OutlinePen};
use skrifa::{FontRef, MetadataProvider};

use super::layout::Justify;
use super::{FontStyle, Numbers, Text, TextMesh, TextOptions, TextWarning, font, layout};
use crate::image::TextureImage;

/// The largest pixel size. A glyph is then at most about 64 x 80 texels, so the atlas of a
/// Text using every glyph of a bundled face (about 900) stays under 5 million texels (20 MB);
/// view3dscene's 20 pixels make glyphs of about 20 x 25.
pub const MAX_PIXELS: u32 = 64;

/// The quads of a Text node's characters and the texture they sample.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureFontText {
    /// Two triangles per drawn character, in the Text node's coordinates (z = 0, normals +z);
    /// `tex_coords` address [`TextureFontText::atlas`], not the spec's default coordinates.
    pub mesh: TextMesh,
    /// The glyph bitmaps side by side, each with a row and column of transparent texels around
    /// it: two components, intensity 255 and alpha the glyph's coverage (Table 4.5: the
    /// Material's diffuse colour shows where the glyph covers).
    pub atlas: TextureImage,
    /// What could not be done as the fields asked (as [`super::tessellate`] reports them).
    pub warnings: Vec<TextWarning>,
}

/// A glyph rasterised at the texture font's size: coverage rows top first.
struct Bitmap {
    width: usize,
    height: usize,
    /// Pixels from the pen to the bitmap's left edge.
    left: i32,
    /// Pixels from the baseline up to the bitmap's top edge.
    top: i32,
    coverage: Vec<u8>,
}

/// The quads of `text` in `style`, its glyphs rasterised at `pixels` per em (view3dscene uses
/// 20; clamped to 1..=[`MAX_PIXELS`]). At most `options.max_characters` characters are laid
/// out. For many Text nodes, [`TextureFont::layout`] hints each face and rasterises each glyph
/// once for all of them.
pub fn texture_font(
    text: &Text,
    style: &FontStyle,
    pixels: u32,
    options: &TextOptions,
) -> TextureFontText {
    TextureFont::new(pixels).layout(text, style, options)
}

/// The texture font at one pixel size: each face's hinting and each glyph's bitmap, made once
/// for every Text laid out with it.
pub struct TextureFont {
    pixels: u32,
    faces: HashMap<(font::Family, font::Style), Option<Face>>,
}

/// One face at the font's size.
struct Face {
    parsed: ttf_parser::Face<'static>,
    outlines: skrifa::outline::OutlineGlyphCollection<'static>,
    hinting: HintingInstance,
    /// Each glyph's bitmap and advance; `None` for one that cannot be drawn.
    glyphs: HashMap<ttf_parser::GlyphId, Option<(Bitmap, f32)>>,
    /// Castle's row (the height of "Wy") and the descent of "y", in pixels.
    row: i32,
    descent: i32,
}

impl Face {
    /// The face at `pixels` per em; `None` when the file cannot be read or hinted (the bundled
    /// files are checked by a test).
    fn new(data: &'static [u8], pixels: u32) -> Option<Face> {
        let parsed = ttf_parser::Face::parse(data, 0).ok()?;
        let outlines = FontRef::new(data).ok()?.outline_glyphs();
        let hinting = HintingInstance::new(
            &outlines,
            Size::new(pixels as f32),
            LocationRef::default(),
            HintingOptions::default(),
        )
        .ok()?;
        let mut face = Face {
            parsed,
            outlines,
            hinting,
            glyphs: HashMap::new(),
            row: pixels as i32,
            descent: pixels as i32 / 5,
        };
        let mut top_and_height = |c: char| {
            let id = face.parsed.glyph_index(c)?;
            face.glyph(id).map(|(b, _)| (b.top, b.height as i32))
        };
        if let (Some(w), Some(y)) = (top_and_height('W'), top_and_height('y')) {
            let bottom = y.0 - y.1;
            (face.row, face.descent) = ((w.0.max(y.0) - bottom).max(1), -bottom);
        }
        Some(face)
    }

    /// Glyph `id`'s bitmap and advance, rasterised the first time it is asked for.
    fn glyph(&mut self, id: ttf_parser::GlyphId) -> Option<&(Bitmap, f32)> {
        let (outlines, hinting) = (&self.outlines, &self.hinting);
        self.glyphs
            .entry(id)
            .or_insert_with(|| {
                outlines
                    .get(skrifa::GlyphId::new(u32::from(id.0)))
                    .and_then(|glyph| rasterise(&glyph, hinting))
            })
            .as_ref()
    }
}

impl TextureFont {
    /// The font at `pixels` per em (clamped to 1..=[`MAX_PIXELS`]); faces are read when a Text
    /// first uses them.
    pub fn new(pixels: u32) -> TextureFont {
        TextureFont {
            pixels: pixels.clamp(1, MAX_PIXELS),
            faces: HashMap::new(),
        }
    }

    /// The quads and atlas of `text` in `style` (see [`texture_font`]).
    pub fn layout(
        &mut self,
        text: &Text,
        style: &FontStyle,
        options: &TextOptions,
    ) -> TextureFontText {
        let mut warnings = Vec::new();
        let family = font::family(&style.family, &mut warnings);
        let face_style = font::style(&style.style, &mut warnings);
        let (major, minor) = layout::justify(&style.justify, &mut warnings);
        let numbers = Numbers::check(text, style, &mut warnings);
        let pixels = self.pixels;
        let face = self
            .faces
            .entry((family, face_style))
            .or_insert_with(|| Face::new(font::face_data(family, face_style), pixels));
        let Some(face) = face else {
            return TextureFontText {
                mesh: TextMesh::default(),
                atlas: pack(&[], 1, 2),
                warnings,
            };
        };
        let metrics = font::metrics(&face.parsed);
        let lines = super::glyph_lines(&face.parsed, metrics, text, true, options, &mut warnings);
        for &(id, _) in lines.iter().flatten() {
            face.glyph(id);
        }
        lay_out(face, &lines, (major, minor), &numbers, warnings)
    }
}

/// The quads of `lines` (every glyph already in `face`) and their atlas.
fn lay_out(
    face: &Face,
    lines: &[Vec<(ttf_parser::GlyphId, super::layout::Advance)>],
    (major, minor): (Justify, Justify),
    numbers: &Numbers,
    mut warnings: Vec<TextWarning>,
) -> TextureFontText {
    let (row, descent, spacing) = (face.row as f32, face.descent, numbers.spacing);
    let unit = numbers.size / row;
    let glyph = |id: &ttf_parser::GlyphId| face.glyphs.get(id).and_then(Option::as_ref);
    let advance = |id: &ttf_parser::GlyphId| glyph(id).map_or(0.0, |g| g.1);

    // Each distinct drawn glyph once in the atlas, at its x.
    let mut slots: HashMap<ttf_parser::GlyphId, usize> = HashMap::new();
    let mut bitmaps: Vec<(&Bitmap, usize)> = Vec::new();
    let mut atlas_width = 1;
    for (id, _) in lines.iter().flatten() {
        if let Some((bitmap, _)) = glyph(id).filter(|g| g.0.width > 0 && g.0.height > 0) {
            slots.entry(*id).or_insert_with(|| {
                bitmaps.push((bitmap, atlas_width));
                atlas_width += bitmap.width + 1;
                bitmaps.len() - 1
            });
        }
    }
    let atlas_height = bitmaps.iter().map(|b| b.0.height).max().unwrap_or(0) + 2;
    let atlas = pack(&bitmaps, atlas_width, atlas_height);

    let widths: Vec<f32> = lines
        .iter()
        .map(|line| line.iter().map(|(id, _)| advance(id)).sum())
        .collect();
    let count = lines.len() as f32;
    let mut mesh = TextMesh::default();
    for (i, line) in lines.iter().enumerate() {
        let mut pen = match major {
            Justify::Begin | Justify::First => 0.0,
            Justify::Middle => -widths[i] / 2.0,
            Justify::End => -widths[i],
        };
        let rows_up = match minor {
            Justify::First => -(i as f32),
            Justify::Begin => -(i as f32 + 1.0),
            Justify::Middle => count / 2.0 - (i as f32 + 1.0),
            Justify::End => count - (i as f32 + 1.0),
        };
        let mut baseline = rows_up * row * spacing + 1.0;
        if minor != Justify::First {
            baseline += (descent - 1) as f32 * spacing;
        }
        for (id, _) in line {
            if let Some(&slot) = slots.get(id) {
                let (bitmap, x) = bitmaps[slot];
                quad(
                    &mut mesh,
                    [pen + bitmap.left as f32, baseline + bitmap.top as f32],
                    bitmap,
                    x,
                    [atlas.width as f32, atlas.height as f32],
                    unit,
                );
            }
            pen += advance(id);
        }
    }
    let finite = |v: &[f32]| v.iter().all(|c| c.is_finite());
    if !mesh.positions.iter().all(|p| finite(p)) {
        warnings.push(TextWarning::Overflow);
        mesh = TextMesh::default();
    }
    TextureFontText {
        mesh,
        atlas,
        warnings,
    }
}

/// One character's quad: its bitmap, whose top left corner is at `corner` (pixels, y up),
/// widened by half a texel on every side, mapped onto the bitmap's texels at `x` in the atlas.
fn quad(
    mesh: &mut TextMesh,
    corner: [f32; 2],
    bitmap: &Bitmap,
    x: usize,
    atlas: [f32; 2],
    unit: f32,
) {
    let (w, h) = (bitmap.width as f32, bitmap.height as f32);
    let (left, right) = (corner[0] - 0.5, corner[0] + w + 0.5);
    let (bottom, top) = (corner[1] - h - 0.5, corner[1] + 0.5);
    // The bitmap sits on the atlas's second row from the bottom (the first is padding).
    let (s0, s1) = ((x as f32 - 0.5) / atlas[0], (x as f32 + w + 0.5) / atlas[0]);
    let (t0, t1) = (0.5 / atlas[1], (1.5 + h) / atlas[1]);
    let first = mesh.positions.len() as u32;
    for (px, py, s, t) in [
        (left, bottom, s0, t0),
        (right, bottom, s1, t0),
        (right, top, s1, t1),
        (left, top, s0, t1),
    ] {
        mesh.positions.push([px * unit, py * unit, 0.0]);
        mesh.normals.push([0.0, 0.0, 1.0]);
        mesh.tex_coords.push([s, t]);
    }
    mesh.indices
        .extend([first, first + 1, first + 2, first, first + 2, first + 3]);
}

/// The atlas of `bitmaps` (each at its x, on row 1 from the bottom), intensity 255, alpha
/// the coverage, bottom row first.
fn pack(bitmaps: &[(&Bitmap, usize)], width: usize, height: usize) -> TextureImage {
    let mut texels = vec![[255, 255, 255, 0]; width * height];
    for (bitmap, x) in bitmaps {
        for row in 0..bitmap.height {
            // Bitmap rows are top first; the atlas is bottom first, above a padding row.
            let y = bitmap.height - row;
            for column in 0..bitmap.width {
                texels[y * width + x + column][3] = bitmap.coverage[row * bitmap.width + column];
            }
        }
    }
    TextureImage {
        width: width as u32,
        height: height as u32,
        components: 2,
        texels,
    }
}

/// The glyph hinted at the instance's size and its coverage, with its advance in pixels
/// (rounded, as FreeType's hinted advance): `None` when it cannot be drawn.
fn rasterise(glyph: &OutlineGlyph, hinting: &HintingInstance) -> Option<(Bitmap, f32)> {
    let mut pen = Segments::default();
    let metrics = glyph
        .draw(DrawSettings::hinted(hinting, false), &mut pen)
        .ok()?;
    let advance = metrics.advance_width.unwrap_or(0.0).round();
    // FreeType's bitmap box: the control box (every point, off-curve ones included), to whole
    // pixels.
    let (mut min, mut max) = ([f32::MAX; 2], [f32::MIN; 2]);
    for p in &pen.points {
        for axis in 0..2 {
            min[axis] = min[axis].min(p[axis]);
            max[axis] = max[axis].max(p[axis]);
        }
    }
    if pen.points.is_empty() || !min.iter().chain(&max).all(|v| v.is_finite()) {
        let empty = Bitmap {
            width: 0,
            height: 0,
            left: 0,
            top: 0,
            coverage: Vec::new(),
        };
        return Some((empty, advance));
    }
    let (left, right) = (min[0].floor(), max[0].ceil());
    let (bottom, top) = (min[1].floor(), max[1].ceil());
    let limit = (MAX_PIXELS * 4) as f32;
    if right - left > limit || top - bottom > limit {
        return None;
    }
    let (width, height) = ((right - left) as usize, (top - bottom) as usize);
    let mut rasterizer = Rasterizer::new(width, height);
    let at = |p: [f32; 2]| point(p[0] - left, top - p[1]);
    for segment in &pen.segments {
        match *segment {
            Segment::Line(a, b) => rasterizer.draw_line(at(a), at(b)),
            Segment::Quad(a, b, c) => rasterizer.draw_quad(at(a), at(b), at(c)),
            Segment::Cubic(a, b, c, d) => rasterizer.draw_cubic(at(a), at(b), at(c), at(d)),
        }
    }
    let mut coverage = vec![0; width * height];
    rasterizer.for_each_pixel(|i, alpha| coverage[i] = (alpha.min(1.0) * 255.0).round() as u8);
    let bitmap = Bitmap {
        width,
        height,
        left: left as i32,
        top: top as i32,
        coverage,
    };
    Some((bitmap, advance))
}

/// A glyph outline as the segments the rasteriser takes, in pixels, y up.
#[derive(Default)]
struct Segments {
    segments: Vec<Segment>,
    /// Every point, control points included, for the control box.
    points: Vec<[f32; 2]>,
    start: [f32; 2],
    last: [f32; 2],
}

enum Segment {
    Line([f32; 2], [f32; 2]),
    Quad([f32; 2], [f32; 2], [f32; 2]),
    Cubic([f32; 2], [f32; 2], [f32; 2], [f32; 2]),
}

impl OutlinePen for Segments {
    fn move_to(&mut self, x: f32, y: f32) {
        self.start = [x, y];
        self.last = [x, y];
        self.points.push([x, y]);
    }

    fn line_to(&mut self, x: f32, y: f32) {
        self.segments.push(Segment::Line(self.last, [x, y]));
        self.last = [x, y];
        self.points.push([x, y]);
    }

    fn quad_to(&mut self, cx: f32, cy: f32, x: f32, y: f32) {
        self.segments
            .push(Segment::Quad(self.last, [cx, cy], [x, y]));
        self.last = [x, y];
        self.points.extend([[cx, cy], [x, y]]);
    }

    fn curve_to(&mut self, c0x: f32, c0y: f32, c1x: f32, c1y: f32, x: f32, y: f32) {
        self.segments
            .push(Segment::Cubic(self.last, [c0x, c0y], [c1x, c1y], [x, y]));
        self.last = [x, y];
        self.points.extend([[c0x, c0y], [c1x, c1y], [x, y]]);
    }

    fn close(&mut self) {
        if self.last != self.start {
            self.segments.push(Segment::Line(self.last, self.start));
            self.last = self.start;
        }
    }
}

#[cfg(test)]
mod tests;
