//! Text with FontStyle (6.47, 6.20) as triangles.
//!
//! [`tessellate`] is a pure function from the field values of a Text node ([`Text`]) and of its
//! FontStyle ([`FontStyle`], its defaults when `fontStyle` is NULL) to a [`TextMesh`] in the
//! Text node's local coordinates, plus [`TextWarning`]s, each naming the node type and field it
//! is about, for the caller to turn into diagnostics with the node's place.
//! [`Text::from_node`] and [`FontStyle::from_node`] read those values from resolved nodes.
//!
//! ```
//! use vrml_geometry::text::{tessellate, FontStyle, Text, TextOptions};
//!
//! let text = Text { string: vec!["Hello".into(), "world".into()], ..Text::default() };
//! let style = FontStyle { family: vec!["SANS".into()], justify: vec!["MIDDLE".into()], ..FontStyle::default() };
//! let out = tessellate(&text, &style, &TextOptions::default());
//! let xs = out.mesh.positions.iter().map(|p| p[0]);
//! let (min, max) = xs.fold((f32::MAX, f32::MIN), |(a, b), x| (a.min(x), b.max(x)));
//! assert!((min + max).abs() < 0.1, "MIDDLE centres each line on x = 0");
//! ```
//!
//! # What the mesh is
//! * Flat, in the z = 0 plane, every normal +z, every triangle counter-clockwise seen from +z.
//!   Text is **two-sided** (6.47.1): a consumer draws it without back-face culling, as for
//!   `solid FALSE`.
//! * Glyphs are the outlines of the bundled DejaVu fonts (`fonts/README.md`), SERIF, SANS and
//!   TYPEWRITER each in PLAIN, BOLD, ITALIC and BOLDITALIC; curves are flattened to within
//!   [`TextOptions::tolerance`] × `size`, and the outlines filled with the non-zero rule, holes
//!   (o, e, B) included.
//! * `size` is one em, so capitals stand about 0.73 × size tall. Characters advance by their
//!   advance width, with no kerning and no shaping (6.20.3 "natural advance width"); `language`
//!   is kept in [`FontStyle`] and changes nothing.
//! * Layout follows 6.20.3 and Tables 6.2 to 6.5 with metric edges, not ink: a line runs from
//!   its pen start to the sum of its advances, and reaches the font's typographic ascender
//!   (0.76 × size) above its baseline and descender (0.24 × size) below, one size in all; a
//!   vertical line is one size wide (`layout.rs`). view3dscene (measured, README "Rendering")
//!   makes a line one `size × spacing` row with the baseline 0.16 × size above its bottom, so
//!   its baselines lie 0.07 × size lower for minor BEGIN and 0.08 × size lower for END; its
//!   glyphs are a 20-pixel bitmap whose "Wy" is `size` tall (an em of size × 20/19).
//!   [`texture_font`] draws Text that way, for renderers that must match view3dscene.
//!   `length` and `maxExtent` scale lines along the major axis, glyphs included (6.47.1
//!   allows scaling or changing the spacing; scaling also works for a line of one character).
//! * Texture coordinates (6.47.3): s = (x − x₀) / size, t = (y − y₀) / size, where (x₀, y₀) is
//!   the origin of the first string as justified: for horizontal text its pen start on its
//!   baseline (its left end for left-to-right text). Not the bounding box: the spec scales both
//!   axes equally, one font height per unit.
//!
//! # Limitations
//! * Characters outside the bundled subsets (Latin-1, Latin Extended-A, Greek, basic Cyrillic,
//!   common punctuation) and control characters are skipped with one warning per character;
//!   no .notdef box is drawn, so the rest of the line closes up.
//! * No bidirectional reordering: with `leftToRight` FALSE the characters of a string are
//!   placed right to left in string order, as 6.20.3 says, not reordered.
//! * Vertical text uses upright glyphs, each advancing by the font's ascent + descent (one em),
//!   centred in a column one em wide; the bundled fonts have no vertical metrics.

mod flatten;
mod font;
mod glyph;
mod layout;
mod node;
mod texture_font;
mod warning;

#[cfg(test)]
mod tests;

use std::collections::HashMap;

pub use font::{Family, Style, face_data};
pub use texture_font::{MAX_PIXELS, TextureFont, TextureFontText, texture_font};
pub use warning::TextWarning;

use layout::{Advance, Frame};

/// The field values of a Text node (6.47), `fontStyle` apart.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Text {
    /// `string`: one line per entry, UTF-8.
    pub string: Vec<String>,
    /// `length`: the wanted length of each line along the major axis; 0 or missing is natural.
    pub length: Vec<f32>,
    /// `maxExtent`: the longest line is squeezed to this if longer; 0 is no limit.
    pub max_extent: f32,
}

/// The field values of a FontStyle node (6.20); [`Default`] gives the spec's defaults, the
/// style of a Text whose `fontStyle` is NULL.
#[derive(Clone, Debug, PartialEq)]
pub struct FontStyle {
    /// `family`: names in order of preference; the first of SERIF, SANS, TYPEWRITER wins.
    pub family: Vec<String>,
    /// `horizontal`.
    pub horizontal: bool,
    /// `justify`: major then minor alignment.
    pub justify: Vec<String>,
    /// `language`: kept, without effect on the geometry.
    pub language: String,
    /// `leftToRight`.
    pub left_to_right: bool,
    /// `size`: the em, in local units.
    pub size: f32,
    /// `spacing`: baselines are `size × spacing` apart.
    pub spacing: f32,
    /// `style`: PLAIN, BOLD, ITALIC or BOLDITALIC.
    pub style: String,
    /// `topToBottom`.
    pub top_to_bottom: bool,
}

impl Default for FontStyle {
    fn default() -> FontStyle {
        FontStyle {
            family: vec!["SERIF".to_string()],
            horizontal: true,
            justify: vec!["BEGIN".to_string()],
            language: String::new(),
            left_to_right: true,
            size: 1.0,
            spacing: 1.0,
            style: "PLAIN".to_string(),
            top_to_bottom: true,
        }
    }
}

/// How finely and how much to tessellate.
#[derive(Clone, Debug, PartialEq)]
pub struct TextOptions {
    /// Largest distance between a glyph's curve and the segments that replace it, as a fraction
    /// of `size`. Default 0.001 (a millimetre on text one metre high); each curve is cut into at
    /// most 64 segments, whatever the value.
    pub tolerance: f32,
    /// Most characters laid out, over all strings; the rest are skipped with a warning.
    /// Default 100 000 (Table 7.1 asks browsers for 100 strings of 100 characters).
    pub max_characters: usize,
}

impl Default for TextOptions {
    fn default() -> TextOptions {
        TextOptions {
            tolerance: 0.001,
            max_characters: 100_000,
        }
    }
}

/// Triangles in the Text node's local coordinates; `positions`, `normals` and `tex_coords` are
/// per vertex.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TextMesh {
    /// Vertex positions, z = 0.
    pub positions: Vec<[f32; 3]>,
    /// Vertex normals, all (0, 0, 1).
    pub normals: Vec<[f32; 3]>,
    /// Default texture coordinates (6.47.3).
    pub tex_coords: Vec<[f32; 2]>,
    /// Three vertex indices per triangle, counter-clockwise seen from +z.
    pub indices: Vec<u32>,
}

/// The result of [`tessellate`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Tessellated {
    /// The triangles.
    pub mesh: TextMesh,
    /// What could not be done as the fields asked.
    pub warnings: Vec<TextWarning>,
}

/// The triangles of a Text node whose FontStyle has the values `style` (6.47, 6.20).
pub fn tessellate(text: &Text, style: &FontStyle, options: &TextOptions) -> Tessellated {
    let mut warnings = Vec::new();
    let family = font::family(&style.family, &mut warnings);
    let face_style = font::style(&style.style, &mut warnings);
    let (major, minor) = layout::justify(&style.justify, &mut warnings);
    let numbers = Numbers::check(text, style, &mut warnings);
    // The bundled files are checked by a test; should one not parse, there is nothing to draw.
    let Ok(face) = ttf_parser::Face::parse(face_data(family, face_style), 0) else {
        return Tessellated {
            mesh: TextMesh::default(),
            warnings,
        };
    };
    let metrics = font::metrics(&face);
    let lines = glyph_lines(
        &face,
        metrics,
        text,
        style.horizontal,
        options,
        &mut warnings,
    );
    let frame = Frame {
        horizontal: style.horizontal,
        left_to_right: style.left_to_right,
        top_to_bottom: style.top_to_bottom,
        major,
        minor,
        scale: numbers.size / metrics.units_per_em,
        line_step: numbers.size * numbers.spacing,
        ascent: metrics.ascent,
        descent: metrics.descent,
        column: metrics.units_per_em,
        lengths: &numbers.lengths,
        max_extent: numbers.max_extent,
    };
    let advances: Vec<Vec<Advance>> = lines
        .iter()
        .map(|line| line.iter().map(|g| g.1).collect())
        .collect();
    let placed = layout::layout(&advances, &frame);

    // Each distinct glyph is triangulated once, in font units, then placed as often as it
    // occurs; the arrays are sized first, since a page of text is a hundred thousand vertices.
    let tolerance = options.tolerance * metrics.units_per_em;
    let mut cache: HashMap<ttf_parser::GlyphId, glyph::GlyphMesh> = HashMap::new();
    let (mut vertices, mut corners) = (0, 0);
    for &(id, _) in lines.iter().flatten() {
        let shape = cache
            .entry(id)
            .or_insert_with(|| glyph::triangulate(&face, id, tolerance));
        vertices += shape.points.len();
        corners += shape.indices.len();
    }
    let mut mesh = TextMesh {
        positions: Vec::with_capacity(vertices),
        normals: vec![[0.0, 0.0, 1.0]; vertices],
        tex_coords: Vec::with_capacity(vertices),
        indices: Vec::with_capacity(corners),
    };
    let (size, origin) = (numbers.size, placed.origin);
    for (line, places) in lines.iter().zip(&placed.lines) {
        for (&(id, _), place) in line.iter().zip(places) {
            let shape = &cache[&id];
            let first = mesh.positions.len() as u32;
            for p in &shape.points {
                let x = place.offset[0] + place.scale[0] * p[0];
                let y = place.offset[1] + place.scale[1] * p[1];
                mesh.positions.push([x, y, 0.0]);
                mesh.tex_coords
                    .push([(x - origin[0]) / size, (y - origin[1]) / size]);
            }
            mesh.indices.extend(shape.indices.iter().map(|i| first + i));
        }
    }
    // Sizes and lengths near f32::MAX can overflow; such coordinates would poison every
    // consumer (bounding boxes, file writers), so nothing is drawn.
    let finite = |v: &[f32]| v.iter().all(|c| c.is_finite());
    if !mesh.positions.iter().all(|p| finite(p)) || !mesh.tex_coords.iter().all(|t| finite(t)) {
        warnings.push(TextWarning::Overflow);
        mesh = TextMesh::default();
    }
    Tessellated { mesh, warnings }
}

/// The advance width of each character of `string`, in ems, in the face that `style`'s family
/// and style choose (0 for a character the face lacks or a control character): the natural
/// widths a line is laid out with (6.20.3), before `length` and `maxExtent`. For callers that
/// measure lines without tessellating them.
///
/// ```
/// use vrml_geometry::text::{advances, FontStyle};
///
/// let widths = advances(&FontStyle { family: vec!["TYPEWRITER".into()], ..FontStyle::default() }, "Wi");
/// assert_eq!(widths[0], widths[1], "TYPEWRITER is fixed pitch");
/// ```
pub fn advances(style: &FontStyle, string: &str) -> Vec<f32> {
    let mut ignored = Vec::new();
    let family = font::family(&style.family, &mut ignored);
    let face_style = font::style(&style.style, &mut ignored);
    let Ok(face) = ttf_parser::Face::parse(face_data(family, face_style), 0) else {
        return vec![0.0; string.chars().count()];
    };
    let em = f32::from(face.units_per_em().max(1));
    string
        .chars()
        .map(|c| {
            let id = if c.is_control() {
                None
            } else {
                face.glyph_index(c)
            };
            id.and_then(|id| face.glyph_hor_advance(id))
                .map_or(0.0, |a| f32::from(a) / em)
        })
        .collect()
}

/// The numeric fields, each in its range (6.20.1, 6.47.1) or replaced, with a warning.
struct Numbers {
    size: f32,
    spacing: f32,
    lengths: Vec<f32>,
    max_extent: f32,
}

impl Numbers {
    fn check(text: &Text, style: &FontStyle, warnings: &mut Vec<TextWarning>) -> Numbers {
        let size = if style.size > 0.0 && style.size.is_finite() {
            style.size
        } else {
            warnings.push(TextWarning::BadSize(style.size));
            1.0
        };
        let spacing = if style.spacing >= 0.0 && style.spacing.is_finite() {
            style.spacing
        } else {
            warnings.push(TextWarning::BadSpacing(style.spacing));
            1.0
        };
        let lengths = text
            .length
            .iter()
            .enumerate()
            .map(|(line, &value)| {
                if value >= 0.0 && value.is_finite() {
                    value
                } else {
                    warnings.push(TextWarning::BadLength { line, value });
                    0.0
                }
            })
            .collect();
        let max_extent = if text.max_extent >= 0.0 && text.max_extent.is_finite() {
            text.max_extent
        } else {
            warnings.push(TextWarning::BadMaxExtent(text.max_extent));
            0.0
        };
        Numbers {
            size,
            spacing,
            lengths,
            max_extent,
        }
    }
}

/// The glyphs of each string with their advances (font units), at most
/// `options.max_characters` characters in all. Characters without a glyph, and control
/// characters, are skipped: one warning per distinct character, in order of first occurrence.
fn glyph_lines(
    face: &ttf_parser::Face,
    metrics: font::Metrics,
    text: &Text,
    horizontal: bool,
    options: &TextOptions,
    warnings: &mut Vec<TextWarning>,
) -> Vec<Vec<(ttf_parser::GlyphId, Advance)>> {
    let mut missing: Vec<TextWarning> = Vec::new();
    let mut seen: HashMap<char, usize> = HashMap::new();
    let mut budget = options.max_characters;
    let mut lines = Vec::with_capacity(text.string.len());
    for (line, string) in text.string.iter().enumerate() {
        let mut glyphs = Vec::new();
        for character in string.chars() {
            if budget == 0 {
                break;
            }
            budget -= 1;
            let id = if character.is_control() {
                None
            } else {
                face.glyph_index(character)
            };
            let Some(id) = id else {
                match seen.get(&character) {
                    Some(&i) => {
                        if let TextWarning::MissingCharacter { count, .. } = &mut missing[i] {
                            *count += 1;
                        }
                    }
                    None => {
                        seen.insert(character, missing.len());
                        missing.push(TextWarning::MissingCharacter {
                            character,
                            line,
                            count: 1,
                        });
                    }
                }
                continue;
            };
            let width = f32::from(face.glyph_hor_advance(id).unwrap_or(0));
            // Vertical text: the font's vertical advance, or one line height (ascent + descent).
            let major = if horizontal {
                width
            } else {
                face.glyph_ver_advance(id)
                    .map_or(metrics.ascent + metrics.descent, f32::from)
            };
            glyphs.push((id, Advance { major, width }));
        }
        lines.push(glyphs);
    }
    let total: usize = text.string.iter().map(|s| s.chars().count()).sum();
    if total > options.max_characters {
        warnings.push(TextWarning::TooManyCharacters {
            limit: options.max_characters,
        });
    }
    warnings.extend(missing);
    lines
}
