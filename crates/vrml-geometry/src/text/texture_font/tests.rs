//! The texture font against FreeType's bitmaps (the rasteriser view3dscene's fonts were made
//! with) and Castle's layout.

use super::*;

fn lines(strings: &[&str]) -> Text {
    Text {
        string: strings.iter().map(|s| s.to_string()).collect(),
        ..Text::default()
    }
}

fn styled(family: &str, justify: &[&str], size: f32, spacing: f32) -> FontStyle {
    FontStyle {
        family: vec![family.to_string()],
        justify: justify.iter().map(|s| s.to_string()).collect(),
        size,
        spacing,
        ..FontStyle::default()
    }
}

fn run(text: &Text, style: &FontStyle) -> TextureFontText {
    texture_font(text, style, 20, &TextOptions::default())
}

/// The bitmap of `c` in `family` at 20 pixels, with its advance.
fn bitmap(family: font::Family, c: char) -> (Bitmap, f32) {
    let data = font::face_data(family, font::Style::Plain);
    let face = ttf_parser::Face::parse(data, 0).unwrap();
    let font = FontRef::new(data).unwrap();
    let outlines = font.outline_glyphs();
    let hinting = HintingInstance::new(
        &outlines,
        Size::new(20.0),
        LocationRef::default(),
        HintingOptions::default(),
    )
    .unwrap();
    let id = face.glyph_index(c).unwrap();
    let glyph = outlines.get(skrifa::GlyphId::new(u32::from(id.0))).unwrap();
    rasterise(&glyph, &hinting).unwrap()
}

/// Quad `i`'s [left, bottom, right, top].
fn quad_box(mesh: &TextMesh, i: usize) -> [f32; 4] {
    let p = &mesh.positions[i * 4..i * 4 + 4];
    [p[0][0], p[0][1], p[2][0], p[2][1]]
}

fn near(a: f32, b: f32) -> bool {
    (a - b).abs() < 1e-5
}

#[test]
fn bitmaps_are_freetypes() {
    // FreeType 2.13 (freetype-py, FT_LOAD_RENDER: the TrueType interpreter, smooth target) on
    // these very files: (width, rows, bitmap_left, bitmap_top, advance) and the coverage sum.
    let freetype = [
        (font::Family::Serif, 'T', (14, 15, 0, 15, 13), 12516),
        (font::Family::Serif, 'e', (10, 10, 1, 10, 12), 10964),
        (font::Family::Serif, 'g', (12, 14, 1, 10, 13), 15699),
        (font::Family::Sans, 'W', (20, 15, 0, 15, 20), 26560),
        (font::Family::Sans, 'y', (12, 15, 0, 11, 12), 12235),
        (font::Family::Typewriter, 'm', (11, 11, 1, 11, 12), 15766),
    ];
    for (family, c, (w, h, left, top, advance), ink) in freetype {
        let (b, a) = bitmap(family, c);
        assert_eq!(
            (b.width, b.height, b.left, b.top, a as i32),
            (w, h, left, top, advance),
            "{family:?} {c}: FreeType's box and advance"
        );
        let sum: u32 = b.coverage.iter().map(|&v| u32::from(v)).sum();
        let off = (f64::from(sum) - f64::from(ink)).abs() / f64::from(ink);
        assert!(
            off < 0.03,
            "{family:?} {c}: ink {sum} against FreeType's {ink}"
        );
    }
}

#[test]
fn first_baseline_and_castles_pixel() {
    // "Wy" is 19 bitmap pixels tall in SERIF: size 1.9 makes one pixel 0.1.
    let out = run(&lines(&["Wy"]), &styled("SERIF", &[], 1.9, 1.0));
    assert!(out.warnings.is_empty(), "{:?}", out.warnings);
    assert_eq!(out.mesh.positions.len(), 8, "two quads");
    assert_eq!(out.mesh.indices.len(), 12);
    let (w, w_advance) = bitmap(font::Family::Serif, 'W');
    let (y, _) = bitmap(font::Family::Serif, 'y');
    // FIRST: the baseline at 0, each glyph a pixel above it, widened by half a texel.
    let b = quad_box(&out.mesh, 0);
    let expect = [
        (w.left as f32 - 0.5) * 0.1,
        (1.0 + (w.top - w.height as i32) as f32 - 0.5) * 0.1,
        (w.left as f32 + w.width as f32 + 0.5) * 0.1,
        (1.0 + w.top as f32 + 0.5) * 0.1,
    ];
    assert!(
        b.iter().zip(expect).all(|(a, e)| near(*a, e)),
        "{b:?} {expect:?}"
    );
    // The next character starts a whole hinted advance later.
    let b = quad_box(&out.mesh, 1);
    assert!(near(b[0], (w_advance + y.left as f32 - 0.5) * 0.1), "{b:?}");
    assert!(out.mesh.normals.iter().all(|n| *n == [0.0, 0.0, 1.0]));
}

#[test]
fn minor_justification_as_castles_string_pos_y() {
    // Two lines of "H" (top 15 in SANS at 20 pixels); size 1.9 so that a pixel is 0.1. The
    // descent of "y" is 4: lines other than FIRST sit (4 - 1) × spacing above their row's
    // bottom, and every glyph one pixel above its baseline.
    let (h, _) = bitmap(font::Family::Sans, 'H');
    for (minor, spacing, baselines) in [
        ("FIRST", 1.0, [0.0, -19.0]),
        ("BEGIN", 1.0, [-19.0 + 3.0, -38.0 + 3.0]),
        ("MIDDLE", 1.0, [3.0, -19.0 + 3.0]),
        ("END", 1.0, [19.0 + 3.0, 3.0]),
        ("BEGIN", 2.0, [-38.0 + 6.0, -76.0 + 6.0]),
        ("FIRST", 2.0, [0.0, -38.0]),
    ] {
        let out = run(
            &lines(&["H", "H"]),
            &styled("SANS", &["BEGIN", minor], 1.9, spacing),
        );
        for (line, baseline) in baselines.iter().enumerate() {
            let top = quad_box(&out.mesh, line)[3];
            let expect = (baseline + 1.0 + h.top as f32 + 0.5) * 0.1;
            assert!(
                near(top, expect),
                "{minor} spacing {spacing} line {line}: {top} {expect}"
            );
        }
    }
}

#[test]
fn major_justification_by_whole_pixel_widths() {
    let (i, i_advance) = bitmap(font::Family::Sans, 'i');
    let (m, m_advance) = bitmap(font::Family::Sans, 'm');
    let width = i_advance + m_advance;
    for (major, start) in [
        ("BEGIN", 0.0),
        ("FIRST", 0.0),
        ("MIDDLE", -width / 2.0),
        ("END", -width),
    ] {
        let out = run(&lines(&["im"]), &styled("SANS", &[major], 1.9, 1.0));
        let left = quad_box(&out.mesh, 0)[0];
        assert!(
            near(left, (start + i.left as f32 - 0.5) * 0.1),
            "{major}: {left}"
        );
        let left = quad_box(&out.mesh, 1)[0];
        let expect = (start + i_advance + m.left as f32 - 0.5) * 0.1;
        assert!(near(left, expect), "{major}: {left} {expect}");
    }
}

#[test]
fn atlas_texels_and_coordinates() {
    let out = run(&lines(&["gog"]), &FontStyle::default());
    let atlas = &out.atlas;
    assert_eq!(atlas.components, 2, "intensity and alpha");
    assert!(atlas.texels.iter().all(|t| t[..3] == [255, 255, 255]));
    // Two distinct glyphs, each once, one transparent texel between and around them.
    let (g, _) = bitmap(font::Family::Serif, 'g');
    let (o, _) = bitmap(font::Family::Serif, 'o');
    assert_eq!(atlas.width as usize, 1 + g.width + 1 + o.width + 1);
    assert_eq!(atlas.height as usize, g.height.max(o.height) + 2);
    let (w, h) = (atlas.width as usize, atlas.height as usize);
    let alpha = |x: usize, y: usize| atlas.texels[y * w + x][3];
    assert!(
        (0..w).all(|x| alpha(x, 0) == 0 && alpha(x, h - 1) == 0),
        "padding rows"
    );
    assert!(
        (0..h).all(|y| alpha(0, y) == 0 && alpha(w - 1, y) == 0),
        "padding columns"
    );
    // The bitmap's top row is the atlas's row g.height (bottom first, above the padding).
    for column in 0..g.width {
        assert_eq!(alpha(1 + column, g.height), g.coverage[column]);
        assert_eq!(
            alpha(1 + column, 1),
            g.coverage[(g.height - 1) * g.width + column]
        );
    }
    // Quad corners address the centres of padding texels: the filter fades to nothing there.
    assert_eq!(out.mesh.tex_coords.len(), 12);
    for t in &out.mesh.tex_coords {
        let (x, y) = (t[0] * w as f32 - 0.5, t[1] * h as f32 - 0.5);
        assert!(near(x, x.round()) && near(y, y.round()), "{t:?}");
        assert_eq!(alpha(x.round() as usize, y.round() as usize), 0, "{t:?}");
    }
    // The third character reuses the first one's texels.
    assert_eq!(out.mesh.tex_coords[0..4], out.mesh.tex_coords[8..12]);
}

#[test]
fn spaces_missing_characters_and_limits() {
    // A space advances without a quad; a control character is skipped with a warning.
    let out = run(&lines(&["a b\u{7}"]), &FontStyle::default());
    assert_eq!(out.mesh.positions.len(), 8);
    assert!(matches!(
        out.warnings.as_slice(),
        [TextWarning::MissingCharacter {
            character: '\u{7}',
            ..
        }]
    ));
    let (a, a_advance) = bitmap(font::Family::Serif, 'a');
    let (space, space_advance) = bitmap(font::Family::Serif, ' ');
    assert_eq!((space.width, space.height), (0, 0));
    let (b, _) = bitmap(font::Family::Serif, 'b');
    let unit = 1.0 / 19.0;
    let left = quad_box(&out.mesh, 1)[0];
    let expect = (a_advance + space_advance + b.left as f32 - 0.5) * unit;
    assert!(near(left, expect) && a.width > 0, "{left} {expect}");
    // Nothing to draw.
    let out = run(&lines(&[]), &FontStyle::default());
    assert!(out.mesh.positions.is_empty() && out.warnings.is_empty());
    assert_eq!((out.atlas.width, out.atlas.height), (1, 2));
    // Bad sizes are the outline tessellation's warnings; pixel sizes are clamped.
    let out = run(&lines(&["x"]), &styled("SANS", &[], -1.0, 1.0));
    assert!(out.warnings.contains(&TextWarning::BadSize(-1.0)));
    assert_eq!(out.mesh.positions.len(), 4);
    for pixels in [0, 1, MAX_PIXELS, u32::MAX] {
        let out = texture_font(
            &lines(&["Wg"]),
            &FontStyle::default(),
            pixels,
            &TextOptions::default(),
        );
        assert_eq!(out.mesh.positions.len(), 8, "{pixels} pixels");
        assert!(
            out.atlas.height as usize <= 4 * MAX_PIXELS as usize,
            "{pixels} pixels"
        );
    }
    // The character limit holds.
    let options = TextOptions {
        max_characters: 3,
        ..TextOptions::default()
    };
    let out = texture_font(&lines(&["abcdef"]), &FontStyle::default(), 20, &options);
    assert_eq!(out.mesh.positions.len(), 12);
    assert!(
        out.warnings
            .contains(&TextWarning::TooManyCharacters { limit: 3 })
    );
}

#[test]
fn typewriter_is_fixed_pitch_in_whole_pixels() {
    let out = run(&lines(&["iW"]), &styled("TYPEWRITER", &[], 1.9, 1.0));
    let (i, advance) = bitmap(font::Family::Typewriter, 'i');
    let (w, w_advance) = bitmap(font::Family::Typewriter, 'W');
    assert_eq!(advance, w_advance);
    assert_eq!(advance, advance.round());
    let gap = quad_box(&out.mesh, 1)[0] - quad_box(&out.mesh, 0)[0];
    assert!(
        near(gap, (advance + (w.left - i.left) as f32) * 0.1),
        "{gap}"
    );
}

#[test]
fn one_font_for_many_texts_lays_each_out_as_alone() {
    let mut font = TextureFont::new(20);
    let cases = [
        (lines(&["Wy go"]), styled("SANS", &["MIDDLE"], 1.0, 1.0)),
        (
            lines(&["other", "lines"]),
            styled("SERIF", &["END", "END"], 2.0, 1.5),
        ),
        (lines(&["go Wy"]), styled("SANS", &[], 0.5, 1.0)),
    ];
    for (text, style) in &cases {
        let shared = font.layout(text, style, &TextOptions::default());
        assert_eq!(shared, run(text, style), "{:?}", text.string);
    }
}

#[test]
fn the_atlas_of_every_glyph_at_the_largest_size_stays_small() {
    // Every character of the subsets' ranges (fonts/subset.sh), each once.
    let all: String = (0x20..0x7f)
        .chain(0xa0..0x180)
        .chain(0x370..0x400)
        .chain(0x400..0x460)
        .chain(0x2010..0x2028)
        .filter_map(char::from_u32)
        .collect();
    let out = texture_font(
        &lines(&[&all]),
        &styled("SERIF", &[], 1.0, 1.0),
        MAX_PIXELS,
        &TextOptions::default(),
    );
    let texels = out.atlas.width as usize * out.atlas.height as usize;
    assert!(
        out.mesh.positions.len() > 4 * 500,
        "{} quads",
        out.mesh.positions.len() / 4
    );
    assert!(
        texels < 5_000_000,
        "{} x {}",
        out.atlas.width,
        out.atlas.height
    );
}
