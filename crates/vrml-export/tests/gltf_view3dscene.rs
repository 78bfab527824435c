//! The `.glb` of corpus scenes in another program: view3dscene (Castle Game Engine, through
//! `../shared/peers/render.sh`) draws it, not blank, wherever it draws the original `.wrl` and
//! the scene has triangles. A fixed sample (every 24th valid file) in `cargo test`; every valid
//! file with `WRL_GLTF_VIEW3DSCENE=all`.

mod gltf_common;

use std::path::Path;
use std::process::Command;
use vrml_export::gltf::Container;

/// Scenes whose `.glb` view3dscene may draw blank, with why.
const KNOWN: &[(&str, &str)] = &[(
    "castle-engine+demo-models/navigation/castle_extensions/viewpoint_up_down_fields.wrl",
    "its Viewpoints aim with Castle's own `direction`/`up` fields (not VRML97: kept, warned, and the camera is written from `orientation`), so the glTF camera looks elsewhere",
)];

/// What render.sh said of a file: 0 drawn, 3 blank, anything else could not load or render.
fn render(render_sh: &Path, file: &Path, png: &Path) -> Option<i32> {
    Command::new(render_sh)
        .arg(file)
        .arg(png)
        .args(["160", "120"])
        .output()
        .ok()
        .and_then(|o| o.status.code())
}

#[test]
fn view3dscene_draws_the_glb_of_corpus_scenes() {
    let render_sh = wrl_test_support::shared().join("peers/render.sh");
    let Some(corpus) = wrl_test_support::corpus("the view3dscene test of the .glb files") else {
        return;
    };
    let installed = Command::new("view3dscene")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !installed || !render_sh.is_file() {
        wrl_test_support::report(
            "SKIPPED: view3dscene or ../shared/peers/render.sh is absent (../shared/peers/install.sh)",
        );
        return;
    }
    let every = if std::env::var("WRL_GLTF_VIEW3DSCENE").as_deref() == Ok("all") {
        1
    } else {
        24
    };
    let valid = wrl_test_support::files(&corpus, &["valid"]);
    let out = tempfile::tempdir().unwrap();
    let loader = vrml_runtime::FileLoader::new(corpus.clone());
    let (mut drawn, mut not_compared, mut failures) = (0, 0, Vec::new());
    for (i, path) in valid.iter().enumerate().filter(|(i, _)| i % every == 0) {
        let file = corpus.join(path);
        let Ok(raw) = std::fs::read(&file) else {
            continue;
        };
        let Ok(decoded) = vrml_parser::decode(&raw, &vrml_parser::Options::default()) else {
            continue;
        };
        let location = file.to_string_lossy().into_owned();
        let Ok((bytes, _)) =
            gltf_common::convert_at(&decoded.text, &location, Some(&loader), Container::Binary)
        else {
            // Not converted (the validator test counts these): nothing to draw.
            not_compared += 1;
            continue;
        };
        let glb = gltf_common::read_glb(bytes.clone(), Vec::new());
        // Triangles (mode 4, the default): scenes of points and lines alone are a few pixels
        // in either picture, and view3dscene 4.2 draws none of a glTF POINTS primitive
        // (castle-engine demo-models vrml_2/points.wrl), so they are not compared.
        let has_geometry = glb.json["meshes"].as_array().is_some_and(|meshes| {
            meshes.iter().any(|m| {
                m["primitives"].as_array().is_some_and(|ps| {
                    ps.iter()
                        .any(|p| p["mode"].as_u64().is_none_or(|mode| mode == 4))
                })
            })
        });
        let original = render(&render_sh, &file, &out.path().join(format!("{i}.wrl.png")));
        // Only scenes view3dscene draws from the .wrl, with triangles to draw (glTF has no
        // Background: a scene of sky alone is blank as glTF, rightly).
        if original != Some(0) || !has_geometry {
            not_compared += 1;
            continue;
        }
        let glb_file = out.path().join(format!("{i}.glb"));
        std::fs::write(&glb_file, &bytes).unwrap();
        match render(
            &render_sh,
            &glb_file,
            &out.path().join(format!("{i}.glb.png")),
        ) {
            Some(0) => drawn += 1,
            other => match KNOWN.iter().find(|(known, _)| known == path) {
                Some((_, why)) => {
                    println!("known: {path}: render.sh exit {other:?} on its .glb: {why}");
                    not_compared += 1;
                }
                None => failures.push(format!("{path}: render.sh exit {other:?} on its .glb")),
            },
        }
    }
    println!(
        "gltf in view3dscene: {drawn} .glb drawn of {} scenes view3dscene draws with triangles; {not_compared} not compared (blank or unloadable originals, no triangles, not converted)",
        drawn + failures.len()
    );
    assert!(drawn > 0, "no scene was compared");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
