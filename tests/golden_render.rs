//! Golden pictures: `fixtures/render/<name>.wrl` rendered at 160 x 120 with 4 samples per
//! pixel and the default (spec) options, or those `<name>.options` changes ([`read_options`]),
//! must give exactly `<name>.expected.png`, pixel for pixel; its warnings, if any, are in `<name>.warnings`. `UPDATE_EXPECT=1` rewrites both (look
//! at every picture before committing it). A mismatch writes the new picture next to the temp
//! directory's `wrl-golden-render/` for comparison.

mod common;

use vrml_render::{Image, Options, TextGlyphs};
use vrml_runtime::FileLoader;

/// The options a fixture's `<name>.options` file sets beside the defaults, one per line
/// (`#` starts a comment): `texture_font PIXELS` ([`TextGlyphs::TextureFont`]) and
/// `missing_panorama R G B` (`Options::missing_panorama`).
fn read_options(path: &std::path::Path, options: &mut Options) {
    let Ok(text) = std::fs::read_to_string(common::sibling(path, ".options")) else {
        return;
    };
    for line in text.lines().map(str::trim) {
        let words: Vec<&str> = line.split_whitespace().collect();
        let number = |i: usize| -> f32 { words[i].parse().expect("a number") };
        match words.as_slice() {
            [] => {}
            [comment, ..] if comment.starts_with('#') => {}
            ["texture_font", pixels] => {
                options.text = TextGlyphs::TextureFont {
                    pixels: pixels.parse().expect("a pixel size"),
                }
            }
            ["missing_panorama", _, _, _] => {
                options.missing_panorama = Some([number(1), number(2), number(3)])
            }
            _ => panic!("{}: unknown option line `{line}`", path.display()),
        }
    }
}

fn render(path: &std::path::Path, threads: usize) -> (Image, String) {
    let text = std::fs::read_to_string(path).unwrap();
    let document = vrml_parser::parse(&text).expect("fixture parses");
    let loader = FileLoader::new(path.parent().unwrap().to_path_buf());
    let location = path.to_string_lossy().into_owned();
    let resolve_options = vrml_runtime::Options {
        loader: Some(&loader),
        location: &location,
        ..vrml_runtime::Options::default()
    };
    let mut resolved =
        vrml_runtime::resolve(&document, &resolve_options).expect("fixture resolves");
    // Inline worlds are grafted by the runtime, as `wrl render` does; what that finds is part
    // of the fixture's warnings.
    let inlined = vrml_runtime::inline(&mut resolved, &resolve_options);
    let mut options = Options {
        width: 160,
        height: 120,
        samples: 4,
        threads,
        loader: Some(&loader),
        location: &location,
        sources: &resolved.sources,
        ..Options::default()
    };
    read_options(path, &mut options);
    let rendered = vrml_render::render(&resolved.scene, &options).expect("fixture renders");
    let name = path.file_name().unwrap().to_string_lossy().into_owned();
    let warnings: String = inlined
        .iter()
        .chain(&rendered.warnings)
        .map(|w| w.render((&name, &text), &resolved.sources))
        .collect();
    // The loader names files by their full path: keep the goldens independent of the clone.
    let folder = path.parent().unwrap().to_string_lossy().into_owned();
    (rendered.image, warnings.replace(&folder, "fixtures/render"))
}

#[test]
fn render_fixtures_match_their_pictures() {
    let update = std::env::var_os("UPDATE_EXPECT").is_some_and(|v| v == "1");
    let out = std::env::temp_dir().join("wrl-golden-render");
    let mut failures = Vec::new();
    let files = common::fixtures("render");
    assert!(files.len() >= 15, "{} render fixtures", files.len());
    for path in &files {
        let (image, warnings) = render(path, 0);
        let expected_path = common::sibling(path, ".expected.png");
        let warnings_path = common::sibling(path, ".warnings");
        if !warnings.is_empty() || warnings_path.exists() {
            common::golden(&warnings_path, &warnings, &mut failures);
        }
        if update {
            std::fs::write(&expected_path, image.png()).unwrap();
            continue;
        }
        let name = expected_path
            .file_name()
            .unwrap()
            .to_string_lossy()
            .into_owned();
        let expected = match std::fs::read(&expected_path) {
            Ok(bytes) => Image::read_png(&bytes).expect("golden picture decodes"),
            Err(_) => {
                failures.push(format!(
                    "{name} is missing (create it with UPDATE_EXPECT=1)"
                ));
                continue;
            }
        };
        if expected != image {
            let differing = expected
                .rgb
                .chunks(3)
                .zip(image.rgb.chunks(3))
                .filter(|(a, b)| a != b)
                .count();
            let largest = expected
                .rgb
                .iter()
                .zip(&image.rgb)
                .map(|(a, b)| a.abs_diff(*b))
                .max()
                .unwrap_or(0);
            std::fs::create_dir_all(&out).unwrap();
            std::fs::write(out.join(&name), image.png()).unwrap();
            failures.push(format!(
                "{name}: {differing} pixels differ (largest channel difference {largest}); the new picture is in {}",
                out.display()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn one_thread_draws_the_same_picture_as_all_cores() {
    for name in [
        "transparency.wrl",
        "near-clip.wrl",
        "image-texture.wrl",
        "text-texture-font.wrl",
    ] {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("fixtures/render")
            .join(name);
        assert_eq!(render(&path, 1).0, render(&path, 3).0, "{name}");
    }
}
