//! Real clients: what `wrl expand` writes loads in Castle Game Engine's `tovrmlx3d` without a
//! warning, and PROTO-heavy scenes render the same before and after expansion (Castle's
//! `view3dscene` through `../shared/peers/render.sh`, compared by `../shared/peers/lib/imgdiff.py`).
//!
//! Needs Castle's tools (Debian package `view3dscene`, which `.ci/run` installs), Xvfb and
//! Python with numpy and Pillow; where they are missing the tests say so and skip.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;
use vrml_runtime::{FileLoader, Options, WriteOptions};

/// Scenes with PROTOs, EXTERNPROTOs, IS, ROUTEs through instances and Scripts in bodies.
const SCENES: &[&str] = &[
    "fixtures/resolve/is-kinds.wrl",
    "fixtures/resolve/nested-proto.wrl",
    "fixtures/resolve/route-rewiring.wrl",
    "fixtures/resolve/script-in-proto.wrl",
    "fixtures/resolve/def-scopes.wrl",
    "fixtures/resolve/hidden-kinds.wrl",
    "../shared/corpus/castle-engine+demo-models/prototypes/proto_nested.wrl",
    "../shared/corpus/castle-engine+demo-models/prototypes/proto_named.wrl",
    "../shared/corpus/castle-engine+demo-models/prototypes/proto_nodes.wrl",
    "../shared/corpus/castle-engine+demo-models/prototypes/proto_ultra_simple.wrl",
    "../shared/corpus/castle-engine+demo-models/prototypes/proto_other.wrl",
    "../shared/corpus/castle-engine+demo-models/prototypes/extern_proto_routes.wrl",
];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).to_path_buf()
}

/// The peers' scripts, when Castle's tools are installed.
fn peers() -> Option<PathBuf> {
    let peers = root().join("../shared/peers");
    let castle = Command::new("tovrmlx3d")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !castle || !peers.join("parse.sh").is_file() {
        common::report(
            "SKIPPED: Castle's tovrmlx3d (Debian package view3dscene) or ../shared/peers is missing; the Castle interop tests did not run",
        );
        return None;
    }
    Some(peers)
}

/// `wrl expand` of `scene`, written to a temporary file.
fn expand(scene: &Path, out: &Path) {
    let text = std::fs::read_to_string(scene).expect("scene is readable");
    let document = vrml_parser::parse(&text).expect("scene parses");
    let loader = FileLoader::new(scene.parent().unwrap().to_path_buf());
    let location = scene.to_string_lossy().into_owned();
    let options = Options {
        loader: Some(&loader),
        location: &location,
        ..Options::default()
    };
    let resolved = vrml_runtime::resolve(&document, &options).expect("scene resolves");
    std::fs::write(
        out,
        vrml_runtime::write(&resolved.scene, &WriteOptions::default()),
    )
    .expect("temp file is writable");
}

fn scenes() -> Vec<PathBuf> {
    SCENES
        .iter()
        .map(|s| root().join(s))
        .filter(|p| {
            // A corpus file that is absent (no ../shared beside the clone) is said, not skipped
            // silently.
            let here = p.is_file();
            if !here {
                common::report(&format!("SKIPPED: {} is not there", p.display()));
            }
            here
        })
        .collect()
}

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("wrl-interop-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

#[test]
fn expanded_scenes_load_in_castle_without_warnings() {
    let Some(peers) = peers() else { return };
    let mut failures = Vec::new();
    let scenes = scenes();
    for scene in &scenes {
        let name = scene.file_stem().unwrap().to_string_lossy().into_owned();
        let out = temp(&format!("{name}.expanded.wrl"));
        expand(scene, &out);
        let run = Command::new(peers.join("parse.sh"))
            .arg("castle")
            .arg(&out)
            .env("PEER_QUIET", "1")
            .output()
            .expect("parse.sh runs");
        // parse.sh: 0 clean, 2 loaded with warnings, anything else failed.
        if run.status.code() != Some(0) {
            failures.push(format!(
                "{name}: tovrmlx3d exit {:?}:\n{}",
                run.status.code(),
                String::from_utf8_lossy(&run.stderr)
            ));
        }
    }
    common::report(&format!(
        "castle: {} expanded scenes loaded in tovrmlx3d",
        scenes.len()
    ));
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(scenes.len() >= 5);
}

#[test]
fn proto_scenes_render_the_same_before_and_after_expansion() {
    let Some(peers) = peers() else { return };
    let python_ok = Command::new("python3")
        .args(["-c", "import numpy, PIL"])
        .output()
        .is_ok_and(|o| o.status.success());
    let venv = wrl_test_support::peers_python().is_some();
    if !python_ok && !venv {
        common::report("SKIPPED: numpy and Pillow are missing; the render comparison did not run");
        return;
    }
    let mut failures = Vec::new();
    let mut compared = 0;
    for scene in scenes() {
        let name = scene.file_stem().unwrap().to_string_lossy().into_owned();
        let expanded = temp(&format!("{name}.expanded.wrl"));
        expand(&scene, &expanded);
        let (a, b) = (
            temp(&format!("{name}.a.png")),
            temp(&format!("{name}.b.png")),
        );
        let render = |file: &Path, png: &Path| {
            Command::new(peers.join("render.sh"))
                .arg(file)
                .arg(png)
                .args(["320", "240"])
                .output()
                .expect("render.sh runs")
        };
        let (ra, rb) = (render(&scene, &a), render(&expanded, &b));
        if ra.status.code() == Some(3) && rb.status.code() == Some(3) {
            // Both blank (nothing visible from the default viewpoint): nothing to compare.
            continue;
        }
        if !ra.status.success() || !rb.status.success() {
            failures.push(format!(
                "{name}: render exit {:?} / {:?}: {}",
                ra.status.code(),
                rb.status.code(),
                String::from_utf8_lossy(&rb.stderr)
            ));
            continue;
        }
        let diff = Command::new("python3")
            .arg(peers.join("lib/imgdiff.py"))
            .arg(&a)
            .arg(&b)
            .output()
            .expect("imgdiff runs");
        compared += 1;
        if !diff.status.success() {
            failures.push(format!(
                "{name}: the renders differ: {}",
                String::from_utf8_lossy(&diff.stdout)
            ));
        }
    }
    common::report(&format!(
        "castle: {compared} scenes render the same before and after expansion"
    ));
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(compared >= 3, "too few scenes compared: {compared}");
}
