//! `wrl render` as a user runs it: pictures written, options honoured, errors reported with
//! exit codes (0 rendered, 1 the input has errors, 2 usage or I/O).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use vrml_render::Image;

fn wrl(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_wrl"))
        .args(args)
        .output()
        .expect("wrl runs")
}

fn fixture(path: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/render")
        .join(path)
        .to_string_lossy()
        .into_owned()
}

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("wrl-render-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Render `file` with `args` to a temporary PNG and read it back.
fn render(file: &str, name: &str, args: &[&str]) -> Image {
    let out_path = temp(name);
    let out_str = out_path.to_string_lossy().into_owned();
    let mut all = vec!["render", file, "-o", &out_str];
    all.extend_from_slice(args);
    let out = wrl(&all);
    assert!(out.status.success(), "{}", stderr(&out));
    Image::read_png(&std::fs::read(&out_path).expect("the PNG was written")).expect("PNG")
}

#[test]
fn writes_a_png_of_the_size_asked_for() {
    let image = render(&fixture("viewpoint.wrl"), "size.png", &["--size", "120x90"]);
    assert_eq!((image.width, image.height), (120, 90));
    // The orange cone stands in the middle of the picture, on a black sky.
    let [r, g, b] = image.pixel(60, 40);
    assert!(r > 150 && g > 40 && b < 60, "{:?}", [r, g, b]);
    assert_eq!(image.pixel(2, 2), [0, 0, 0]);
}

#[test]
fn viewpoints_by_number_and_by_def_name() {
    let file = fixture("viewpoint.wrl");
    let first = render(&file, "first.png", &["--size", "80x60"]);
    let zero = render(&file, "zero.png", &["--size", "80x60", "--viewpoint", "0"]);
    let second = render(
        &file,
        "second.png",
        &["--size", "80x60", "--viewpoint", "1"],
    );
    assert_eq!(first, zero);
    assert_ne!(first, second);
    let out = wrl(&[
        "render",
        &file,
        "-o",
        &temp("bad.png").to_string_lossy(),
        "--viewpoint",
        "Nope",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let message = stderr(&out);
    assert!(
        message.contains("no Viewpoint Nope") && message.contains("0, 1"),
        "{message}"
    );
}

#[test]
fn fit_frames_a_scene_the_default_viewer_misses() {
    let dir = temp("far");
    std::fs::create_dir_all(&dir).unwrap();
    let scene = dir.join("far.wrl");
    std::fs::write(
        &scene,
        "#VRML V2.0 utf8\nTransform { translation 30 20 60 children Shape { geometry Sphere { radius 5 } } }\n",
    )
    .unwrap();
    let file = scene.to_string_lossy().into_owned();
    let plain = render(&file, "plain.png", &["--size", "80x60"]);
    assert!(
        plain.rgb.iter().all(|&c| c == 0),
        "the sphere is behind the default viewer"
    );
    let framed = render(&file, "framed.png", &["--size", "80x60", "--fit"]);
    assert_eq!(
        framed.pixel(40, 30),
        [255, 255, 255],
        "the unlit sphere fills the middle"
    );
}

#[test]
fn one_thread_gives_the_same_bytes() {
    let file = fixture("transparency.wrl");
    let all = render(&file, "all.png", &["--size", "96x72", "--samples", "9"]);
    let one = render(
        &file,
        "one.png",
        &["--size", "96x72", "--samples", "9", "--threads", "1"],
    );
    assert_eq!(all, one);
}

#[test]
fn texture_font_draws_the_golden_picture_of_view3dscenes_text() {
    // The golden fixtures (tests/golden_render.rs) are 160 x 120 with 4 samples: the flag gives
    // the picture `text-texture-font.options` asks for, and without it the outlines.
    let args = ["--size", "160x120", "--samples", "4"];
    let file = fixture("text.wrl");
    let font = render(
        &file,
        "font.png",
        &[&args[..], &["--texture-font", "20"]].concat(),
    );
    let outline = render(&file, "outline.png", &args);
    let golden =
        |name: &str| Image::read_png(&std::fs::read(fixture(name)).expect("golden")).expect("PNG");
    assert!(font == golden("text-texture-font.expected.png"));
    assert!(outline == golden("text.expected.png"));
}

#[test]
fn like_view3dscene_sets_its_switches_and_given_flags_win() {
    let args = ["--size", "160x120", "--samples", "1"];
    let file = fixture("text.wrl");
    let like = render(
        &file,
        "like.png",
        &[&args[..], &["--like-view3dscene"]].concat(),
    );
    // view3dscene's dark grey sky where the scene has no Background.
    assert_eq!(like.pixel(0, 0), [26, 26, 26]);
    let plain = render(&file, "plain.png", &args);
    assert_eq!(plain.pixel(0, 0), [0, 0, 0]);
    // The texture font at 20 pixels, unless another size is asked for.
    let font = render(
        &file,
        "like-12.png",
        &[&args[..], &["--like-view3dscene", "--texture-font", "12"]].concat(),
    );
    assert!(font != like);
    let font20 = render(
        &file,
        "like-20.png",
        &[&args[..], &["--like-view3dscene", "--texture-font", "20"]].concat(),
    );
    assert!(font20 == like);
}

#[test]
fn bad_options_are_usage_errors() {
    let out_path = temp("never.png").to_string_lossy().into_owned();
    let file = fixture("primitives.wrl");
    for (args, expected) in [
        (vec!["--size", "0x5"], "WIDTHxHEIGHT"),
        (vec!["--size", "big"], "WIDTHxHEIGHT"),
        (vec!["--samples", "3"], "square number"),
        (vec!["--size", "100000x100000"], "Options::max_samples"),
        (vec!["--texture-font", "0"], "1..=64"),
        (vec!["--texture-font", "65"], "1..=64"),
    ] {
        let mut all = vec!["render", file.as_str(), "-o", out_path.as_str()];
        all.extend(args.iter());
        let out = wrl(&all);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(
            stderr(&out).contains(expected),
            "{args:?}: {}",
            stderr(&out)
        );
    }
    assert!(!Path::new(&out_path).exists());
}

#[test]
fn textures_that_cannot_be_read_are_warnings_and_the_picture_is_made() {
    let out_path = temp("missing.png");
    let out = wrl(&[
        "render",
        &fixture("texture-missing.wrl"),
        "-o",
        &out_path.to_string_lossy(),
        "--size",
        "64x48",
    ]);
    assert!(out.status.success());
    let message = stderr(&out);
    assert!(
        message.contains("warning: ImageTexture url: no image could be read"),
        "{message}"
    );
    assert!(
        message.contains("network URLs are not fetched"),
        "{message}"
    );
    assert!(out_path.is_file());
}

#[test]
fn errors_in_the_scene_and_unwritable_outputs() {
    let dir = temp("errors");
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.wrl");
    std::fs::write(&bad, "#VRML V2.0 utf8\nShape { geometry Box { size 1 } }\n").unwrap();
    let out = wrl(&[
        "render",
        &bad.to_string_lossy(),
        "-o",
        &dir.join("x.png").to_string_lossy(),
    ]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let out = wrl(&[
        "render",
        &fixture("primitives.wrl"),
        "-o",
        &dir.join("no/such/folder/x.png").to_string_lossy(),
        "--size",
        "32x24",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("cannot write"), "{}", stderr(&out));
}

#[test]
fn inline_worlds_are_drawn_and_an_inlined_file_with_errors_leaves_its_inline_out() {
    // The Inline's world is drawn (vrml_runtime::inline grafts it): the same picture as the
    // golden test's.
    let image = render(
        &fixture("inline-texture.wrl"),
        "inline.png",
        &["--size", "160x120"],
    );
    let golden =
        Image::read_png(&std::fs::read(fixture("inline-texture.expected.png")).unwrap()).unwrap();
    assert_eq!(image, golden);

    let dir = temp("inline-errors");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("broken.wrl"),
        "#VRML V2.0 utf8\nShape { geometry Box { size 1 } }\n",
    )
    .unwrap();
    let main = dir.join("main.wrl");
    std::fs::write(
        &main,
        "#VRML V2.0 utf8\nInline { url \"broken.wrl\" }\nShape { appearance Appearance { material Material { } } geometry Sphere { } }\n",
    )
    .unwrap();
    let png = dir.join("main.png");
    let out = wrl(&[
        "render",
        &main.to_string_lossy(),
        "-o",
        &png.to_string_lossy(),
        "--size",
        "40x30",
    ]);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("broken.wrl:2:"),
        "the error names the inlined file: {err}"
    );
    assert!(err.contains("without the Inline worlds"), "{err}");
    // The rest is drawn: the sphere in the middle.
    let image = Image::read_png(&std::fs::read(&png).expect("the PNG was written")).unwrap();
    assert_ne!(image.pixel(20, 15), [0, 0, 0]);
}
