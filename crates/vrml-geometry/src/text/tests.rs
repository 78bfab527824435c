//! Tests of Text tessellation against the font's own metrics and the layout rules of 6.20.3.

use super::flatten::Flattener;
use super::glyph::{self, area};
use super::layout::{self, Advance, Frame, Justify, Place};
use super::*;

fn lines(strings: &[&str]) -> Text {
    Text {
        string: strings.iter().map(|s| s.to_string()).collect(),
        ..Text::default()
    }
}

fn family(name: &str) -> FontStyle {
    FontStyle {
        family: vec![name.to_string()],
        ..FontStyle::default()
    }
}

fn run(text: &Text, style: &FontStyle) -> Tessellated {
    tessellate(text, style, &TextOptions::default())
}

/// [min x, min y, max x, max y] of the mesh.
fn bbox(mesh: &TextMesh) -> [f32; 4] {
    mesh.positions
        .iter()
        .fold([f32::MAX, f32::MAX, f32::MIN, f32::MIN], |b, p| {
            [
                b[0].min(p[0]),
                b[1].min(p[1]),
                b[2].max(p[0]),
                b[3].max(p[1]),
            ]
        })
}

fn mesh_area(mesh: &TextMesh) -> f64 {
    mesh.indices
        .chunks_exact(3)
        .map(|t| {
            let [a, b, c] = [t[0], t[1], t[2]].map(|i| mesh.positions[i as usize].map(f64::from));
            ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2.0
        })
        .sum()
}

fn close(a: f32, b: f32, tolerance: f32) -> bool {
    (a - b).abs() <= tolerance
}

/// The sum of the advances of `s` in SERIF PLAIN, in ems.
fn advance_sum(s: &str) -> f32 {
    let face = face(Family::Serif, Style::Plain);
    let units: f32 = s
        .chars()
        .map(|c| {
            f32::from(
                face.glyph_hor_advance(face.glyph_index(c).unwrap())
                    .unwrap(),
            )
        })
        .sum();
    units / 2048.0
}

/// The face for a family and style, parsed.
fn face(family: Family, style: Style) -> ttf_parser::Face<'static> {
    ttf_parser::Face::parse(face_data(family, style), 0).unwrap()
}

const FAMILIES: [Family; 3] = [Family::Serif, Family::Sans, Family::Typewriter];
const STYLES: [Style; 4] = [Style::Plain, Style::Bold, Style::Italic, Style::BoldItalic];

#[test]
fn every_bundled_face_parses_and_covers_iso_8859_1() {
    for family in FAMILIES {
        for style in STYLES {
            let face = face(family, style);
            assert_eq!(face.units_per_em(), 2048);
            // Table 7.1: a browser displays all of ISO 8859-1.
            for c in (0x20..=0x7E)
                .chain(0xA0..=0xFF)
                .map(|c| char::from_u32(c).unwrap())
            {
                assert!(
                    face.glyph_index(c).is_some(),
                    "{family:?} {style:?} lacks {c:?}"
                );
            }
            let name = face
                .names()
                .into_iter()
                .find(|n| n.name_id == ttf_parser::name_id::FAMILY);
            let name = name.and_then(|n| n.to_string()).unwrap();
            let expected = match family {
                Family::Serif => "DejaVu Serif",
                Family::Sans => "DejaVu Sans",
                Family::Typewriter => "DejaVu Sans Mono",
            };
            assert_eq!(name, expected);
            assert_eq!(
                face.is_bold(),
                matches!(style, Style::Bold | Style::BoldItalic),
                "{name} {style:?}"
            );
            assert_eq!(
                face.is_italic() || face.is_oblique(),
                matches!(style, Style::Italic | Style::BoldItalic)
            );
        }
    }
}

#[test]
fn typewriter_is_fixed_pitch() {
    let style = family("TYPEWRITER");
    let narrow = run(&lines(&["iiii"]), &style).mesh;
    let wide = run(&lines(&["MMMM"]), &style).mesh;
    // Four advances of 1233/2048 em each, whatever the letters: the pen ends at the same x, so
    // END-justified lines end at the same place.
    let end = FontStyle {
        justify: vec!["END".into()],
        ..style
    };
    let narrow_end = run(&lines(&["iiii"]), &end).mesh;
    let wide_end = run(&lines(&["MMMM"]), &end).mesh;
    let advance = 1233.0 / 2048.0;
    for (begin, end) in [(&narrow, &narrow_end), (&wide, &wide_end)] {
        assert!(close(bbox(begin)[0] - bbox(end)[0], 4.0 * advance, 1e-4));
    }
    assert!(bbox(&wide)[2] - bbox(&wide)[0] > bbox(&narrow)[2] - bbox(&narrow)[0]);
}

/// "VRML" at size 1: the mesh's box is the union of the glyphs' boxes from the font, placed by
/// their advances, and it lies within the font's metrics (advance sum wide, ascent and descent).
#[test]
fn vrml_at_size_1_spans_the_glyph_boxes() {
    for family_name in ["SERIF", "SANS", "TYPEWRITER"] {
        let out = run(&lines(&["VRML"]), &family(family_name));
        assert!(out.warnings.is_empty(), "{:?}", out.warnings);
        let family = font::family(&[family_name.to_string()], &mut Vec::new());
        let face = face(family, Style::Plain);
        let em = 2048.0;
        let mut pen = 0.0;
        let mut expected = [f32::MAX, f32::MAX, f32::MIN, f32::MIN];
        for c in "VRML".chars() {
            let id = face.glyph_index(c).unwrap();
            let b = face.glyph_bounding_box(id).unwrap();
            expected = [
                expected[0].min((pen + f32::from(b.x_min)) / em),
                expected[1].min(f32::from(b.y_min) / em),
                expected[2].max((pen + f32::from(b.x_max)) / em),
                expected[3].max(f32::from(b.y_max) / em),
            ];
            pen += f32::from(face.glyph_hor_advance(id).unwrap());
        }
        let got = bbox(&out.mesh);
        for i in 0..4 {
            assert!(
                close(got[i], expected[i], 0.002),
                "{family_name}: {got:?} vs {expected:?}"
            );
        }
        // Within the metrics: from the pen start to the sum of advances, and from the
        // descender to the ascender (capitals: no descent, about 0.73 em tall).
        // (Ink may overhang the pen a little: DejaVu Serif's V starts 20 units left of it.)
        assert!(
            got[0] >= -0.02 && got[2] <= pen / em + 0.02,
            "{got:?} within 0..{}",
            pen / em
        );
        assert!(got[1] >= -492.0 / em - 1e-6 && got[3] <= 1556.0 / em);
        assert!(close(got[1], 0.0, 1e-6), "capitals sit on the baseline");
        assert!(
            close(got[3], 1493.0 / em, 0.01),
            "cap height of DejaVu: {}",
            got[3]
        );
    }
}

#[test]
fn each_letter_is_its_own_glyph() {
    // The triangles of "VRML" are those of V, R, M and L, each placed once.
    let style = FontStyle::default();
    let whole = run(&lines(&["VRML"]), &style).mesh;
    let parts: usize = ["V", "R", "M", "L"]
        .iter()
        .map(|s| run(&lines(&[s]), &style).mesh.indices.len())
        .sum();
    assert_eq!(whole.indices.len(), parts);
    let area_parts: f64 = ["V", "R", "M", "L"]
        .iter()
        .map(|s| mesh_area(&run(&lines(&[s]), &style).mesh))
        .sum();
    assert!((mesh_area(&whole) - area_parts).abs() < 1e-4);
}

#[test]
fn mesh_is_flat_facing_z_and_well_formed() {
    for family_name in ["SERIF", "SANS", "TYPEWRITER"] {
        for style_name in ["PLAIN", "BOLD", "ITALIC", "BOLDITALIC"] {
            let style = FontStyle {
                style: style_name.into(),
                ..family(family_name)
            };
            let text = lines(&[
                "The quick brown fox",
                "jumps over the lazy dog",
                "ÀÉÎõü ß æ Ωλ Жя €…",
            ]);
            let out = run(&text, &style);
            assert!(out.warnings.is_empty(), "{:?}", out.warnings);
            let m = &out.mesh;
            assert_eq!(m.positions.len(), m.normals.len());
            assert_eq!(m.positions.len(), m.tex_coords.len());
            assert!(m.indices.len().is_multiple_of(3) && !m.indices.is_empty());
            assert!(m.indices.iter().all(|&i| (i as usize) < m.positions.len()));
            assert!(
                m.positions
                    .iter()
                    .all(|p| p[2] == 0.0 && p[0].is_finite() && p[1].is_finite())
            );
            assert!(m.normals.iter().all(|n| *n == [0.0, 0.0, 1.0]));
            for t in m.indices.chunks_exact(3) {
                let [a, b, c] = [t[0], t[1], t[2]].map(|i| m.positions[i as usize]);
                let cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
                assert!(
                    cross > 0.0,
                    "{family_name} {style_name}: a triangle faces -z"
                );
            }
        }
    }
}

/// The leftmost x where the horizontal line at `y` crosses a triangle edge.
fn leftmost_at(mesh: &TextMesh, y: f32) -> f32 {
    let mut left = f32::MAX;
    for t in mesh.indices.chunks_exact(3) {
        for (i, j) in [(0, 1), (1, 2), (2, 0)] {
            let (a, b) = (mesh.positions[t[i] as usize], mesh.positions[t[j] as usize]);
            if (a[1] - y) * (b[1] - y) <= 0.0 && a[1] != b[1] {
                left = left.min(a[0] + (y - a[1]) / (b[1] - a[1]) * (b[0] - a[0]));
            }
        }
    }
    left
}

/// The signed area of a closed polyline (positive counter-clockwise).
fn polygon_area(points: &[[f32; 2]]) -> f64 {
    let n = points.len();
    (0..n)
        .map(|i| {
            let (a, b) = (points[i], points[(i + 1) % n]);
            f64::from(a[0]) * f64::from(b[1]) - f64::from(b[0]) * f64::from(a[1])
        })
        .sum::<f64>()
        / 2.0
}

/// Glyphs with holes: the triangles cover the outer contour less the holes, and not the holes'
/// middles.
#[test]
fn holes_are_left_open() {
    let face = face(Family::Serif, Style::Plain);
    for (c, holes) in [('o', 1), ('e', 1), ('B', 2), ('A', 1), ('8', 2)] {
        let id = face.glyph_index(c).unwrap();
        let mut flattener = Flattener::new(2.0);
        face.outline_glyph(id, &mut flattener).unwrap();
        let contours = flattener.finish();
        assert_eq!(contours.len(), 1 + holes, "{c:?}");
        let areas: Vec<f64> = contours.iter().map(|c| polygon_area(c)).collect();
        let outer = areas.iter().map(|a| a.abs()).fold(0.0, f64::max);
        let filled = areas.iter().sum::<f64>().abs();
        let mesh = glyph::triangulate(&face, id, 2.0);
        let got = area(&mesh);
        assert!(
            got < outer * 0.95,
            "{c:?}: {got} not less than its outline {outer}"
        );
        assert!(
            (got - filled).abs() < filled * 1e-3,
            "{c:?}: {got} vs outline minus holes {filled}"
        );
    }
    // The middle of the 'o' is its hole: no triangle covers it.
    let id = face.glyph_index('o').unwrap();
    let b = face.glyph_bounding_box(id).unwrap();
    let centre = [
        f32::from(b.x_min + b.x_max) / 2.0,
        f32::from(b.y_min + b.y_max) / 2.0,
    ];
    let mesh = glyph::triangulate(&face, id, 2.0);
    let inside = |t: &[u32]| {
        let [a, b, c] = [t[0], t[1], t[2]].map(|i| mesh.points[i as usize]);
        let side = |p: [f32; 2], q: [f32; 2]| {
            (q[0] - p[0]) * (centre[1] - p[1]) - (q[1] - p[1]) * (centre[0] - p[0])
        };
        side(a, b) > 0.0 && side(b, c) > 0.0 && side(c, a) > 0.0
    };
    assert!(!mesh.indices.chunks_exact(3).any(inside));
}

#[test]
fn finer_tolerance_means_more_triangles_and_truer_area() {
    let text = lines(&["O"]);
    let with = |tolerance: f32| {
        tessellate(
            &text,
            &FontStyle::default(),
            &TextOptions {
                tolerance,
                ..TextOptions::default()
            },
        )
    };
    let (coarse, default, fine) = (with(0.01), with(0.001), with(0.0001));
    assert!(fine.mesh.indices.len() > default.mesh.indices.len());
    assert!(default.mesh.indices.len() > coarse.mesh.indices.len());
    // Chords cut inside the outer arcs and into the hole: the default is within 0.5% of the
    // area the finest tolerance gives, the coarse one further off.
    let (a, b, c) = (
        mesh_area(&coarse.mesh),
        mesh_area(&default.mesh),
        mesh_area(&fine.mesh),
    );
    assert!((b - c).abs() / c < 0.005, "{b} vs {c}");
    assert!((a - c).abs() > (b - c).abs(), "{a} vs {b} vs {c}");
    // The tolerance is relative to size: size 10 has the same triangles, ten times larger.
    let big = FontStyle {
        size: 10.0,
        ..FontStyle::default()
    };
    let scaled = run(&text, &big);
    let unit = run(&text, &FontStyle::default());
    assert_eq!(scaled.mesh.indices, unit.mesh.indices);
    assert!((mesh_area(&scaled.mesh) / mesh_area(&unit.mesh) - 100.0).abs() < 1e-3);
}

#[test]
fn bold_is_heavier_and_italic_leans() {
    let text = lines(&["l"]);
    let plain = run(&text, &FontStyle::default()).mesh;
    let bold = run(
        &text,
        &FontStyle {
            style: "BOLD".into(),
            ..FontStyle::default()
        },
    )
    .mesh;
    let italic = run(
        &text,
        &FontStyle {
            style: "ITALIC".into(),
            ..FontStyle::default()
        },
    )
    .mesh;
    assert!(mesh_area(&bold) > 1.3 * mesh_area(&plain));
    // The left edge of an italic l is further right at its top than at its foot; not so upright.
    let lean = |m: &TextMesh| leftmost_at(m, 0.65) - leftmost_at(m, 0.15);
    assert!(lean(&italic) > 0.05, "italic leans by {}", lean(&italic));
    assert!(lean(&plain).abs() < 0.01, "plain leans by {}", lean(&plain));
}

// --- Layout, without a font: advances of 600 units, an em of 1000, ascent 800, descent 200.

fn frame(lengths: &[f32]) -> Frame<'_> {
    Frame {
        horizontal: true,
        left_to_right: true,
        top_to_bottom: true,
        major: Justify::Begin,
        minor: Justify::First,
        scale: 0.001,
        line_step: 1.0,
        ascent: 800.0,
        descent: 200.0,
        column: 1000.0,
        lengths,
        max_extent: 0.0,
    }
}

fn advances(counts: &[usize]) -> Vec<Vec<Advance>> {
    counts
        .iter()
        .map(|&n| {
            vec![
                Advance {
                    major: 600.0,
                    width: 600.0
                };
                n
            ]
        })
        .collect()
}

fn first(placed: &layout::Placed, line: usize) -> Place {
    placed.lines[line][0]
}

#[test]
fn major_alignment_of_each_line() {
    let lines = advances(&[5, 2]); // lengths 3.0 and 1.2
    let lengths: [f32; 0] = [];
    let cases = [
        (Justify::First, true, [0.0, 0.0]),
        (Justify::Begin, true, [0.0, 0.0]),
        (Justify::Middle, true, [-1.5, -0.6]),
        (Justify::End, true, [-3.0, -1.2]),
        // Right to left: the first character is rightmost; BEGIN puts the right edge at 0.
        (Justify::Begin, false, [-0.6, -0.6]),
        (Justify::Middle, false, [1.5 - 0.6, 0.6 - 0.6]),
        (Justify::End, false, [3.0 - 0.6, 1.2 - 0.6]),
    ];
    for (major, left_to_right, expected) in cases {
        let f = Frame {
            major,
            left_to_right,
            ..frame(&lengths)
        };
        let placed = layout::layout(&lines, &f);
        for (line, want) in expected.into_iter().enumerate() {
            let x = first(&placed, line).offset[0];
            assert!(
                close(x, want, 1e-6),
                "{major:?} ltr {left_to_right} line {line}: {x}"
            );
        }
        let second = placed.lines[0][1].offset[0];
        let step = if left_to_right { 0.6 } else { -0.6 };
        assert!(close(second - first(&placed, 0).offset[0], step, 1e-6));
    }
}

#[test]
fn minor_alignment_of_the_block() {
    let lines = advances(&[1, 1, 1]);
    let lengths: [f32; 0] = [];
    // Baselines 0, -1, -2 before the shift; a line reaches 0.8 up and 0.2 down.
    let cases = [
        (Justify::First, true, 0.0),        // the first baseline on y = 0
        (Justify::Begin, true, -0.8),       // the top of the first line on y = 0
        (Justify::End, true, 2.2),          // the bottom of the last line on y = 0
        (Justify::Middle, true, 1.0 - 0.3), // block from -2.2 to 0.8
        // Bottom to top: baselines 0, 1, 2.
        (Justify::First, false, 0.0),
        (Justify::Begin, false, 0.2), // the bottom of the first line on y = 0
        (Justify::End, false, -2.8),  // the top of the last line on y = 0
        (Justify::Middle, false, -1.3), // block from -0.2 to 2.8
    ];
    for (minor, top_to_bottom, expected) in cases {
        let f = Frame {
            minor,
            top_to_bottom,
            ..frame(&lengths)
        };
        let placed = layout::layout(&lines, &f);
        let y = first(&placed, 0).offset[1];
        assert!(
            close(y, expected, 1e-6),
            "{minor:?} ttb {top_to_bottom}: {y}"
        );
        let down = if top_to_bottom { -1.0 } else { 1.0 };
        assert!(close(first(&placed, 2).offset[1] - y, 2.0 * down, 1e-6));
    }
}

#[test]
fn vertical_text() {
    // Vertical advances are ascent + descent (one em); the advance width centres the glyph.
    let lines: Vec<Vec<Advance>> = [3, 1]
        .iter()
        .map(|&n| {
            vec![
                Advance {
                    major: 1000.0,
                    width: 600.0
                };
                n
            ]
        })
        .collect();
    let lengths: [f32; 0] = [];
    let f = Frame {
        horizontal: false,
        ..frame(&lengths)
    };
    let placed = layout::layout(&lines, &f);
    // Top to bottom: the first cell spans y 0 to -1, its baseline 0.8 down; the glyph is
    // centred in a column one em wide: (1 - 0.6) / 2 in.
    assert_eq!(
        first(&placed, 0),
        Place {
            offset: [0.2, -0.8],
            scale: [0.001, 0.001]
        }
    );
    assert!(close(placed.lines[0][1].offset[1], -1.8, 1e-6));
    // The second line is the next column to the right.
    assert!(close(first(&placed, 1).offset[0], 1.2, 1e-6));
    // END along the major axis: the bottom of each column on y = 0.
    let end = layout::layout(
        &lines,
        &Frame {
            major: Justify::End,
            ..f.clone()
        },
    );
    assert!(close(end.lines[0][2].offset[1], 0.2, 1e-6));
    assert!(close(first(&end, 1).offset[1], 0.2, 1e-6));
    // Bottom to top: characters go up from y = 0.
    let up = layout::layout(
        &lines,
        &Frame {
            top_to_bottom: false,
            ..f.clone()
        },
    );
    assert!(close(first(&up, 0).offset[1], 0.2, 1e-6));
    assert!(close(up.lines[0][1].offset[1], 1.2, 1e-6));
    // Right to left: columns go left, the first column's right edge on x = 0.
    let rtl = layout::layout(
        &lines,
        &Frame {
            left_to_right: false,
            ..f.clone()
        },
    );
    assert!(close(first(&rtl, 0).offset[0], -0.8, 1e-6));
    assert!(close(first(&rtl, 1).offset[0], -1.8, 1e-6));
    // Minor END: the right edge of the last column on x = 0 (columns span 0..1 and 1..2).
    let minor_end = layout::layout(
        &lines,
        &Frame {
            minor: Justify::End,
            ..f.clone()
        },
    );
    assert!(close(first(&minor_end, 0).offset[0], 0.2 - 2.0, 1e-6));
    // FIRST is BEGIN for vertical text.
    let begin = layout::layout(
        &lines,
        &Frame {
            minor: Justify::Begin,
            ..f.clone()
        },
    );
    assert_eq!(begin.lines, placed.lines);
}

#[test]
fn length_stretches_and_max_extent_squeezes_along_the_major_axis() {
    let lines = advances(&[5, 2]); // natural lengths 3.0 and 1.2
    let placed = layout::layout(&lines, &frame(&[6.0, 0.0]));
    assert!(
        close(placed.lines[0][1].offset[0], 1.2, 1e-6),
        "each advance doubled"
    );
    let scale = placed.lines[0][0].scale;
    assert!(
        close(scale[0], 0.002, 1e-9) && scale[1] == 0.001,
        "glyphs widened, not heightened"
    );
    assert!(
        close(placed.lines[1][1].offset[0], 0.6, 1e-6),
        "a 0 length is natural"
    );
    // maxExtent after length: the longest line (6) squeezed to 2, the others alike.
    let squeezed = layout::layout(
        &lines,
        &Frame {
            max_extent: 2.0,
            ..frame(&[6.0])
        },
    );
    assert!(close(squeezed.lines[0][4].offset[0], 4.0 * 1.2 / 3.0, 1e-6));
    assert!(close(squeezed.lines[1][1].offset[0], 0.6 / 3.0, 1e-6));
    // A longer maxExtent changes nothing.
    let loose = layout::layout(
        &lines,
        &Frame {
            max_extent: 3.5,
            ..frame(&[])
        },
    );
    assert_eq!(loose.lines, layout::layout(&lines, &frame(&[])).lines);
    // END with a length: the stretched line ends on x = 0.
    let end = layout::layout(
        &lines,
        &Frame {
            major: Justify::End,
            ..frame(&[6.0])
        },
    );
    assert!(close(end.lines[0][0].offset[0], -6.0, 1e-6));
}

#[test]
fn justify_values() {
    let read = |values: &[&str]| {
        let mut warnings = Vec::new();
        let values: Vec<String> = values.iter().map(|s| s.to_string()).collect();
        (layout::justify(&values, &mut warnings), warnings)
    };
    // "", "BEGIN" and ["BEGIN" "FIRST"] are the same (6.20.3).
    for values in [&[][..], &[""], &["BEGIN"], &["BEGIN", "FIRST"], &["", ""]] {
        assert_eq!(read(values), ((Justify::Begin, Justify::First), vec![]));
    }
    assert_eq!(read(&["END", "MIDDLE"]).0, (Justify::End, Justify::Middle));
    let (value, warnings) = read(&["LEFT"]);
    assert_eq!(value, (Justify::Begin, Justify::First));
    assert_eq!(warnings, vec![TextWarning::UnknownJustify("LEFT".into())]);
    assert_eq!(
        read(&["MIDDLE", "MIDDLE", "END"]).1,
        vec![TextWarning::ExtraJustify(3)]
    );
}

// --- Layout through the whole pipeline.

#[test]
fn justification_with_the_font() {
    let text = lines(&["VRML"]);
    let pen = advance_sum("VRML");
    let with = |major: &str, minor: &str| {
        let style = FontStyle {
            justify: vec![major.into(), minor.into()],
            ..FontStyle::default()
        };
        bbox(&run(&text, &style).mesh)
    };
    let begin = with("BEGIN", "FIRST");
    let middle = with("MIDDLE", "FIRST");
    let end = with("END", "FIRST");
    assert!(close(middle[0], begin[0] - pen / 2.0, 1e-5));
    assert!(close(end[2], begin[2] - pen, 1e-5));
    assert!(
        end[2] <= 0.02 && begin[0] >= -0.02,
        "ink within a hair of the pen"
    );
    // Minor: FIRST puts the baseline on y = 0, BEGIN the ascender (1556/2048) there, END the
    // descender (492/2048), MIDDLE halfway.
    let ascent = 1556.0 / 2048.0;
    let descent = 492.0 / 2048.0;
    assert!(close(with("BEGIN", "BEGIN")[1], begin[1] - ascent, 1e-5));
    assert!(close(with("BEGIN", "END")[1], begin[1] + descent, 1e-5));
    assert!(close(
        with("BEGIN", "MIDDLE")[1],
        begin[1] - (ascent - descent) / 2.0,
        1e-5
    ));
    assert!(
        close(with("BEGIN", "")[1], begin[1], 0.0),
        "a missing minor value is FIRST"
    );
}

#[test]
fn lines_are_size_times_spacing_apart() {
    let style = FontStyle {
        size: 2.0,
        spacing: 1.5,
        ..FontStyle::default()
    };
    let one = run(&lines(&["A"]), &style).mesh;
    let two = run(&lines(&["A", "A"]), &style).mesh;
    let n = one.positions.len();
    assert_eq!(two.positions.len(), 2 * n);
    for (a, b) in two.positions[..n].iter().zip(&two.positions[n..]) {
        assert!(close(b[0], a[0], 1e-6) && close(b[1], a[1] - 3.0, 1e-5));
    }
    let up = FontStyle {
        top_to_bottom: false,
        ..style.clone()
    };
    let two_up = run(&lines(&["A", "A"]), &up).mesh;
    assert!(close(
        two_up.positions[n][1],
        two_up.positions[0][1] + 3.0,
        1e-5
    ));
    // An empty string still takes its line.
    let gap = run(&lines(&["A", "", "A"]), &style).mesh;
    assert!(close(gap.positions[n][1], gap.positions[0][1] - 6.0, 1e-5));
    // spacing 0: every line on the same baseline.
    let flat = run(
        &lines(&["A", "A"]),
        &FontStyle {
            spacing: 0.0,
            ..style
        },
    )
    .mesh;
    assert_eq!(flat.positions[..n], flat.positions[n..]);
}

#[test]
fn length_and_max_extent_scale_x_only() {
    let natural = run(&lines(&["VRML"]), &FontStyle::default()).mesh;
    let pen = advance_sum("VRML");
    for (text, k) in [
        (
            Text {
                length: vec![5.0],
                ..lines(&["VRML"])
            },
            5.0 / pen,
        ),
        (
            Text {
                length: vec![1.0],
                ..lines(&["VRML"])
            },
            1.0 / pen,
        ),
        (
            Text {
                max_extent: 2.0,
                ..lines(&["VRML"])
            },
            2.0 / pen,
        ),
        (
            Text {
                max_extent: 10.0,
                ..lines(&["VRML"])
            },
            1.0,
        ),
        (
            Text {
                length: vec![4.0],
                max_extent: 2.0,
                ..lines(&["VRML"])
            },
            2.0 / pen,
        ),
    ] {
        let scaled = run(&text, &FontStyle::default());
        assert!(scaled.warnings.is_empty());
        for (a, b) in natural.positions.iter().zip(&scaled.mesh.positions) {
            assert!(close(b[0], a[0] * k, 1e-5) && b[1] == a[1], "{text:?}");
        }
    }
    // maxExtent squeezes every line by the longest one's factor.
    let two = run(
        &Text {
            max_extent: 1.0,
            ..lines(&["VRML", "V"])
        },
        &FontStyle::default(),
    )
    .mesh;
    let v = run(&lines(&["V"]), &FontStyle::default()).mesh;
    let n = natural.positions.len();
    for (a, b) in v.positions.iter().zip(&two.positions[n..]) {
        assert!(close(b[0], a[0] / pen, 1e-5));
    }
}

#[test]
fn texture_coordinates_start_at_the_first_string() {
    // 6.47.3: origin at the first string's origin, one font height per unit, s right, t up.
    let style = FontStyle {
        size: 2.0,
        justify: vec!["MIDDLE".into(), "BEGIN".into()],
        ..FontStyle::default()
    };
    let out = run(&lines(&["VRML", "x"]), &style);
    let pen = advance_sum("VRML") * 2.0;
    let origin = [-pen / 2.0, -2.0 * 1556.0 / 2048.0];
    for (p, t) in out.mesh.positions.iter().zip(&out.mesh.tex_coords) {
        assert!(
            close(t[0], (p[0] - origin[0]) / 2.0, 1e-5)
                && close(t[1], (p[1] - origin[1]) / 2.0, 1e-5)
        );
    }
    // The default layout: texture coordinates are the positions over size.
    let plain = run(&lines(&["VRML"]), &FontStyle::default()).mesh;
    assert!(
        plain
            .positions
            .iter()
            .zip(&plain.tex_coords)
            .all(|(p, t)| p[0] == t[0] && p[1] == t[1])
    );
}

#[test]
fn empty_strings_make_no_triangles() {
    for text in [lines(&[]), lines(&[""]), lines(&["", ""]), lines(&["   "])] {
        let out = run(&text, &FontStyle::default());
        assert_eq!(out, Tessellated::default(), "{text:?}");
    }
    // Spaces advance the pen: "A A" is wider than "AA".
    let wide = bbox(&run(&lines(&["A A"]), &FontStyle::default()).mesh);
    let narrow = bbox(&run(&lines(&["AA"]), &FontStyle::default()).mesh);
    assert!(wide[2] - narrow[2] > 0.2);
}

#[test]
fn missing_characters_warn_and_take_no_space() {
    let out = run(&lines(&["A中B", "中\u{7}"]), &FontStyle::default());
    assert_eq!(
        out.warnings,
        vec![
            TextWarning::MissingCharacter {
                character: '中',
                line: 0,
                count: 2
            },
            TextWarning::MissingCharacter {
                character: '\u{7}',
                line: 1,
                count: 1
            },
        ]
    );
    assert_eq!(out.warnings[0].field(), "string");
    assert_eq!(
        out.warnings[0].to_string(),
        "no glyph for '中' (U+4E2D) in string 0 (2 times): skipped"
    );
    let ab = run(&lines(&["AB"]), &FontStyle::default());
    assert_eq!(out.mesh, ab.mesh, "the rest of the line closes up");
}

#[test]
fn family_and_style_choice() {
    let pick = |names: &[&str]| {
        let mut warnings = Vec::new();
        let names: Vec<String> = names.iter().map(|s| s.to_string()).collect();
        (font::family(&names, &mut warnings), warnings.len())
    };
    assert_eq!(pick(&[]), (Family::Serif, 0));
    assert_eq!(pick(&[""]), (Family::Serif, 0));
    assert_eq!(
        pick(&["Arial", "SANS", "SERIF"]),
        (Family::Sans, 0),
        "the first supported name"
    );
    assert_eq!(pick(&["TYPEWRITER"]), (Family::Typewriter, 0));
    assert_eq!(pick(&["sans"]), (Family::Serif, 1), "case-sensitive");
    let out = run(
        &lines(&["A"]),
        &FontStyle {
            family: vec!["Helvetica".into()],
            style: "bold".into(),
            ..FontStyle::default()
        },
    );
    assert_eq!(
        out.warnings,
        vec![
            TextWarning::UnknownFamily(vec!["Helvetica".into()]),
            TextWarning::UnknownStyle("bold".into())
        ]
    );
    assert_eq!(out.mesh, run(&lines(&["A"]), &FontStyle::default()).mesh);
    assert_eq!(
        (out.warnings[0].node(), out.warnings[0].field()),
        ("FontStyle", "family")
    );
    // Each family draws differently.
    let a = |family_name: &str| run(&lines(&["a"]), &family(family_name)).mesh;
    assert_ne!(a("SERIF"), a("SANS"));
    assert_ne!(a("SANS"), a("TYPEWRITER"));
}

#[test]
fn bad_numbers_warn_and_fall_back() {
    let text = Text {
        length: vec![-1.0, f32::NAN],
        max_extent: -2.0,
        ..lines(&["A", "B"])
    };
    let style = FontStyle {
        size: 0.0,
        spacing: -1.0,
        ..FontStyle::default()
    };
    let out = run(&text, &style);
    let fields: Vec<&str> = out.warnings.iter().map(TextWarning::field).collect();
    assert_eq!(fields, ["size", "spacing", "length", "length", "maxExtent"]);
    assert_eq!(
        out.mesh,
        run(&lines(&["A", "B"]), &FontStyle::default()).mesh
    );
    for size in [f32::NAN, f32::INFINITY, -3.0] {
        let out = run(
            &lines(&["A"]),
            &FontStyle {
                size,
                ..FontStyle::default()
            },
        );
        assert_eq!(out.warnings.len(), 1);
        assert!(out.mesh.positions.iter().all(|p| p[0].is_finite()));
    }
}

#[test]
fn character_limit() {
    let options = TextOptions {
        max_characters: 3,
        ..TextOptions::default()
    };
    let out = tessellate(&lines(&["VR", "ML"]), &FontStyle::default(), &options);
    assert_eq!(
        out.warnings,
        vec![TextWarning::TooManyCharacters { limit: 3 }]
    );
    let vrm = run(&lines(&["VR", "M"]), &FontStyle::default());
    assert_eq!(out.mesh, vrm.mesh);
}

#[test]
fn overflowing_coordinates_draw_nothing() {
    // Positions stay within f32 (a line as long as f32::MAX), texture coordinates, over a
    // small size, do not.
    let text = Text {
        length: vec![f32::MAX],
        ..lines(&["AB"])
    };
    let small = FontStyle {
        size: 1e-3,
        ..FontStyle::default()
    };
    let out = run(&text, &small);
    assert_eq!(out.warnings, vec![TextWarning::Overflow]);
    assert_eq!(out.mesh, TextMesh::default());
    let huge = FontStyle {
        size: 1e38,
        spacing: 1e3,
        ..FontStyle::default()
    };
    let out = run(&lines(&["A", "B"]), &huge);
    assert_eq!(out.warnings, vec![TextWarning::Overflow]);
}

#[test]
fn many_distinct_missing_characters_are_cheap() {
    // 20 000 distinct CJK characters: one warning each, counted with a map, not a scan.
    let string: String = (0x4E00..0x4E00 + 20_000)
        .filter_map(char::from_u32)
        .collect();
    let start = std::time::Instant::now();
    let out = run(&lines(&[&string]), &FontStyle::default());
    assert_eq!(out.warnings.len(), 20_000);
    assert!(out.mesh.positions.is_empty());
    assert!(start.elapsed().as_secs() < 5, "{:?}", start.elapsed());
}

/// Why the non-zero rule, not ear clipping with holes told by their winding: the bundled fonts
/// have composite glyphs whose parts overlap (a cedilla on its c) and parts wound against the
/// rest (in DejaVu Sans Mono Oblique the body of ΰ turns the other way from its accents). A
/// rasteriser fills both by the non-zero rule; so does this.
#[test]
fn overlapping_and_reversed_contours_fill_as_a_rasteriser_would() {
    let contours = |face: &ttf_parser::Face, c: char| {
        let mut f = Flattener::new(2.0);
        face.outline_glyph(face.glyph_index(c).unwrap(), &mut f)
            .unwrap();
        f.finish()
            .iter()
            .map(|c| polygon_area(c))
            .collect::<Vec<f64>>()
    };
    let filled = |face: &ttf_parser::Face, c: char| {
        area(&glyph::triangulate(face, face.glyph_index(c).unwrap(), 2.0))
    };
    // ç: two contours that overlap; the overlap is covered once.
    let serif = face(Family::Serif, Style::Plain);
    let parts: f64 = contours(&serif, 'ç').iter().map(|a| a.abs()).sum();
    let got = filled(&serif, 'ç');
    assert!(
        got < parts * 0.998 && got > parts * 0.98,
        "{got} vs {parts}"
    );
    // ΰ upright and oblique: the same shape slanted, so nearly the same area, although the
    // oblique's contours do not all turn the same way.
    let (upright, oblique) = (
        face(Family::Typewriter, Style::Plain),
        face(Family::Typewriter, Style::Italic),
    );
    let signs = |areas: Vec<f64>| areas.iter().map(|a| a.signum() as i32).collect::<Vec<_>>();
    assert_eq!(signs(contours(&upright, 'ΰ')), [-1, -1, -1, -1]);
    assert_eq!(signs(contours(&oblique, 'ΰ')), [-1, -1, -1, 1]);
    let (a, b) = (filled(&upright, 'ΰ'), filled(&oblique, 'ΰ'));
    assert!((a - b).abs() < 0.02 * a, "{a} vs {b}");
}

#[test]
fn advances_are_the_widths_lines_are_laid_out_with() {
    // SERIF (the default): the same advances the END justification moves a line by.
    let widths = super::advances(&FontStyle::default(), "VRML");
    assert_eq!(widths.len(), 4);
    assert!(close(widths.iter().sum(), advance_sum("VRML"), 1e-6));
    let style = |justify: &str| FontStyle {
        justify: vec![justify.into()],
        ..FontStyle::default()
    };
    let text = lines(&["VRML"]);
    let shift =
        bbox(&run(&text, &style("BEGIN")).mesh)[0] - bbox(&run(&text, &style("END")).mesh)[0];
    assert!(close(shift, widths.iter().sum(), 1e-5));
    // The family and style are chosen as for the glyphs; a missing character takes no space.
    let mono = super::advances(&family("TYPEWRITER"), "Wi\u{1}\u{10FFFF}");
    assert!(close(mono[0], mono[1], 0.0) && mono[0] > 0.5, "{mono:?}");
    assert_eq!(&mono[2..], &[0.0, 0.0]);
    let bold = FontStyle {
        style: "BOLD".into(),
        ..FontStyle::default()
    };
    assert!(super::advances(&bold, "m")[0] > super::advances(&FontStyle::default(), "m")[0]);
}
