//! Inline worlds through the CLI (issue 13): `wrl check` follows Inline URLs and reports
//! problems in the inlined files under their own paths (a headerless part is a warning), and
//! `wrl expand --inline` writes one self-contained file that draws the same as the world it
//! came from (view3dscene through `../shared/peers/render.sh`, compared by `lib/imgdiff.py`).
//!
//! The world is `fixtures/inline/robot`: a main file, parts in a subfolder, a part without a
//! header used twice, a PROTO library beside them.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn wrl(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_wrl"))
        .args(args)
        .output()
        .expect("wrl runs")
}

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/inline")
}

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("wrl-inline-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn check_follows_inlines_and_reports_in_the_parts() {
    let main = fixtures().join("robot/main.wrl");
    let out = wrl(&["check", main.to_str().unwrap()]);
    let err = text(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    // The headerless part: one warning, at its own path, line 1.
    assert_eq!(
        err.matches("no `#VRML V2.0 utf8` header").count(),
        1,
        "{err}"
    );
    assert!(err.contains("parts/arm.wrl:1:1: warning"), "{err}");
    // An error inside an inlined part: exit 1, the error shown in the part.
    let bad = fixtures().join("cycle/main-bad.wrl");
    let out = wrl(&["check", bad.to_str().unwrap()]);
    let err = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("cycle/bad.wrl:2:29: error: expected SFVec3f"),
        "{err}"
    );
    // --no-inline: the parts are not read.
    let out = wrl(&["check", "--no-inline", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    // A cycle and a missing file are warnings.
    let cycle = fixtures().join("cycle/a.wrl");
    let out = wrl(&["check", cycle.to_str().unwrap()]);
    let err = text(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    assert!(
        err.contains("a cycle") && err.contains("missing.wrl"),
        "{err}"
    );
}

#[test]
fn expand_inline_writes_one_self_contained_file() {
    let main = fixtures().join("robot/main.wrl");
    let dir = temp("expand");
    let flat = dir.join("robot.wrl");
    let out = wrl(&[
        "expand",
        "--inline",
        main.to_str().unwrap(),
        "-o",
        flat.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let written = std::fs::read_to_string(&flat).unwrap();
    assert!(!written.contains("Inline"), "{written}");
    assert!(!written.contains("EXTERNPROTO"), "{written}");
    assert_eq!(written.matches("Sphere").count(), 2, "two hands");
    // On its own, in another folder: nothing left to read, and it checks clean.
    let out = wrl(&["check", flat.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(out.stderr.is_empty(), "{}", text(&out.stderr));
    // Without --inline the Inlines stay.
    let out = wrl(&["expand", main.to_str().unwrap()]);
    assert!(text(&out.stdout).contains("Inline {"));
}

/// view3dscene draws the original world and the expanded file the same. It refuses a part
/// without a header, so its original is a copy of the world whose headerless part has the
/// header line; the expanded file is made from the fixture itself.
#[test]
fn expand_inline_draws_the_same_world() {
    let peers = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/peers");
    let render = peers.join("render.sh");
    let (true, Some(python)) = (render.is_file(), wrl_test_support::peers_python()) else {
        wrl_test_support::report(
            "SKIPPED: ../shared/peers/render.sh or the peers' venv is absent (run install.sh)",
        );
        return;
    };
    let dir = temp("render");
    // The twin for view3dscene.
    let twin = dir.join("twin");
    for file in [
        "main.wrl",
        "parts/torso.wrl",
        "parts/arm.wrl",
        "parts/hand.wrl",
        "protos/joint.wrl",
    ] {
        let from = fixtures().join("robot").join(file);
        let to = twin.join(file);
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        let mut content = std::fs::read_to_string(&from).unwrap();
        if !content.starts_with("#VRML") {
            content.insert_str(0, "#VRML V2.0 utf8\n");
        }
        std::fs::write(&to, content).unwrap();
    }
    let flat = dir.join("robot.wrl");
    let main = fixtures().join("robot/main.wrl");
    let out = wrl(&[
        "expand",
        "--inline",
        main.to_str().unwrap(),
        "-o",
        flat.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let picture = |file: &Path, png: &Path| {
        let out = Command::new("bash")
            .arg(&render)
            .arg(file)
            .arg(png)
            .args(["400", "300"])
            .output()
            .expect("render.sh runs");
        (out.status.code(), text(&out.stderr))
    };
    let original = dir.join("original.png");
    let expanded = dir.join("expanded.png");
    match picture(&twin.join("main.wrl"), &original) {
        (Some(0), _) => {}
        (code, err) => {
            wrl_test_support::report(&format!(
                "SKIPPED: render.sh could not draw the original ({code:?}): {err}"
            ));
            return;
        }
    }
    let (code, err) = picture(&flat, &expanded);
    assert_eq!(code, Some(0), "render.sh on the expanded file: {err}");
    let diff = Command::new(&python)
        .arg(peers.join("lib/imgdiff.py"))
        .arg(&original)
        .arg(&expanded)
        .output()
        .expect("imgdiff runs");
    assert_eq!(
        diff.status.code(),
        Some(0),
        "the pictures differ: {}",
        text(&diff.stdout)
    );
}
