//! The bundled fonts (6.20.2): one DejaVu family per FontStyle family, in all four styles, and
//! the choice of face from the `family` and `style` fields.
//!
//! The files are subsets of DejaVu 2.37 (`fonts/README.md` says which characters and why, and
//! `fonts/subset.sh` remakes them); their licence is `fonts/LICENSE`.

use super::TextWarning;

/// The families every VRML97 browser supports (6.20.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Family {
    /// "SERIF", the default: DejaVu Serif.
    Serif,
    /// "SANS": DejaVu Sans.
    Sans,
    /// "TYPEWRITER", fixed pitch: DejaVu Sans Mono.
    Typewriter,
}

/// The four styles of 6.20.2.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Style {
    /// "PLAIN" (the default; "" is the same).
    Plain,
    /// "BOLD".
    Bold,
    /// "ITALIC" (DejaVu's oblique faces for SANS and TYPEWRITER).
    Italic,
    /// "BOLDITALIC".
    BoldItalic,
}

/// The font files, by family then style.
static FACES: [[&[u8]; 4]; 3] = [
    [
        include_bytes!("../../fonts/DejaVuSerif.ttf"),
        include_bytes!("../../fonts/DejaVuSerif-Bold.ttf"),
        include_bytes!("../../fonts/DejaVuSerif-Italic.ttf"),
        include_bytes!("../../fonts/DejaVuSerif-BoldItalic.ttf"),
    ],
    [
        include_bytes!("../../fonts/DejaVuSans.ttf"),
        include_bytes!("../../fonts/DejaVuSans-Bold.ttf"),
        include_bytes!("../../fonts/DejaVuSans-Oblique.ttf"),
        include_bytes!("../../fonts/DejaVuSans-BoldOblique.ttf"),
    ],
    [
        include_bytes!("../../fonts/DejaVuSansMono.ttf"),
        include_bytes!("../../fonts/DejaVuSansMono-Bold.ttf"),
        include_bytes!("../../fonts/DejaVuSansMono-Oblique.ttf"),
        include_bytes!("../../fonts/DejaVuSansMono-BoldOblique.ttf"),
    ],
];

/// The bytes of the face for `family` and `style` (a TrueType file).
pub fn face_data(family: Family, style: Style) -> &'static [u8] {
    FACES[family as usize][style as usize]
}

/// The first supported name of `family` (6.20.2: case-sensitive, in preference order); SERIF
/// when the list is empty or names nothing supported, with a warning in the second case since
/// the author asked for something else.
pub(crate) fn family(names: &[String], warnings: &mut Vec<TextWarning>) -> Family {
    let known = names.iter().find_map(|name| match name.as_str() {
        "SERIF" => Some(Family::Serif),
        "SANS" => Some(Family::Sans),
        "TYPEWRITER" => Some(Family::Typewriter),
        _ => None,
    });
    match known {
        Some(family) => family,
        None => {
            if names.iter().any(|name| !name.is_empty()) {
                warnings.push(TextWarning::UnknownFamily(names.to_vec()));
            }
            Family::Serif
        }
    }
}

/// The `style` field (6.20.2: case-sensitive); an unknown value is PLAIN, with a warning.
pub(crate) fn style(name: &str, warnings: &mut Vec<TextWarning>) -> Style {
    match name {
        "PLAIN" | "" => Style::Plain,
        "BOLD" => Style::Bold,
        "ITALIC" => Style::Italic,
        "BOLDITALIC" => Style::BoldItalic,
        _ => {
            warnings.push(TextWarning::UnknownStyle(name.to_string()));
            Style::Plain
        }
    }
}

/// What layout needs of a face, in font units.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Metrics {
    /// Font units per em: `size` is one em (6.20.1 "nominal height").
    pub units_per_em: f32,
    /// Top of a line above its baseline: the typographic ascender (OS/2), which with the
    /// descender spans exactly one em in DejaVu; hhea's when OS/2 is missing.
    pub ascent: f32,
    /// Bottom of a line below its baseline, as a positive distance.
    pub descent: f32,
}

pub(crate) fn metrics(face: &ttf_parser::Face) -> Metrics {
    let ascent = face
        .typographic_ascender()
        .unwrap_or_else(|| face.ascender());
    let descent = face
        .typographic_descender()
        .unwrap_or_else(|| face.descender());
    Metrics {
        units_per_em: f32::from(face.units_per_em().max(1)),
        ascent: f32::from(ascent),
        descent: -f32::from(descent),
    }
}
