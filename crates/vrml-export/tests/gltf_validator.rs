//! Every `.glb` written for a valid (or unknown-nodes) corpus file passes the Khronos glTF validator with no
//! errors. The validator is the npm package `gltf-validator`, installed by
//! `scripts/install-gltf-validator.sh` into `${WRL_TOOLS_HOME:-$HOME/.cache/wrl-tools}` (or
//! found through `WRL_GLTF_VALIDATOR=DIR`); without it, or without node or the corpus, the test
//! prints SKIPPED and returns.
//!
//! Every valid file is validated (about 15 s in a debug build, one node process for all), one
//! in ten as `.gltf` too;
//! `WRL_GLTF_SAMPLE=N` validates every N-th file only, for a quick look.

mod gltf_common;

use std::path::{Path, PathBuf};
use std::process::Command;
use vrml_export::gltf::Container;

fn validator() -> Option<PathBuf> {
    let dir = std::env::var_os("WRL_GLTF_VALIDATOR")
        .map(PathBuf::from)
        .or_else(|| {
            let tools = std::env::var_os("WRL_TOOLS_HOME")
                .map(PathBuf::from)
                .or_else(|| {
                    std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache/wrl-tools"))
                })?;
            Some(tools.join("gltf-validator"))
        })?;
    if !dir
        .join("node_modules/gltf-validator/package.json")
        .is_file()
    {
        wrl_test_support::report(&format!(
            "SKIPPED: the glTF validator is not in {} (run scripts/install-gltf-validator.sh)",
            dir.display()
        ));
        return None;
    }
    if Command::new("node").arg("--version").output().is_err() {
        wrl_test_support::report(
            "SKIPPED: node is not installed, so the glTF validator cannot run",
        );
        return None;
    }
    Some(dir)
}

#[test]
fn corpus_glb_files_pass_the_khronos_validator() {
    let Some(corpus) = wrl_test_support::corpus("the glTF validator test") else {
        return;
    };
    let Some(validator) = validator() else { return };
    let sample: usize = std::env::var("WRL_GLTF_SAMPLE")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1)
        .max(1);
    let valid = wrl_test_support::files(&corpus, &["valid", "unknown-nodes"]);
    let chosen: Vec<&str> = valid
        .iter()
        .enumerate()
        .filter(|(i, _)| i % sample == 0)
        .map(|(_, p)| p.as_str())
        .collect();
    let out = tempfile::tempdir().unwrap();
    let loader = vrml_runtime::FileLoader::new(corpus.clone());
    let mut files = Vec::new();
    let mut failures = Vec::new();
    let mut not_converted = 0;
    for (i, path) in chosen.iter().enumerate() {
        let Ok(raw) = std::fs::read(corpus.join(path)) else {
            continue;
        };
        let Ok(decoded) = vrml_parser::decode(&raw, &vrml_parser::Options::default()) else {
            continue;
        };
        let location = corpus.join(path).to_string_lossy().into_owned();
        let converted = std::panic::catch_unwind(|| {
            gltf_common::convert_at(&decoded.text, &location, Some(&loader), Container::Binary)
        });
        match converted {
            Ok(Ok((bytes, warnings))) => {
                // Every drawn Shape finds its place in the node hierarchy.
                if let Some(w) = warnings.iter().find(|w| w.contains("could not be placed")) {
                    failures.push(format!("{path}: {w}"));
                }
                let file = out.path().join(format!("{i}.glb"));
                std::fs::write(&file, bytes).unwrap();
                files.push((file, *path));
                // One file in ten as `.gltf` too: the JSON container with its data URI.
                if i % 10 == 0
                    && let Ok((text, _)) = gltf_common::convert_at(
                        &decoded.text,
                        &location,
                        Some(&loader),
                        Container::Json,
                    )
                {
                    let file = out.path().join(format!("{i}.gltf"));
                    std::fs::write(&file, text).unwrap();
                    files.push((file, *path));
                }
            }
            // Files that do not resolve or tessellate are the other corpus tests' business.
            Ok(Err(_)) => not_converted += 1,
            Err(_) => failures.push(format!("{path}: the glTF writer panicked")),
        }
    }
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/gltf_validator.js");
    let result = Command::new("node")
        .arg(&script)
        .arg(&validator)
        .args(files.iter().map(|f| &f.0))
        .output()
        .expect("node runs");
    assert!(
        result.status.success(),
        "{}",
        String::from_utf8_lossy(&result.stderr)
    );
    let stdout = String::from_utf8_lossy(&result.stdout);
    let mut checked = 0;
    let mut warnings = 0u64;
    let mut codes: std::collections::BTreeMap<String, usize> = Default::default();
    for line in stdout.lines() {
        let v: serde_json::Value = serde_json::from_str(line).unwrap();
        checked += 1;
        warnings += v["warnings"].as_u64().unwrap_or(0);
        for c in v["warning_codes"].as_array().into_iter().flatten() {
            *codes
                .entry(c.as_str().unwrap_or("?").to_string())
                .or_default() += 1;
        }
        if v["errors"].as_u64() != Some(0) {
            let file = PathBuf::from(v["file"].as_str().unwrap());
            let name = files.iter().find(|f| f.0 == file).map_or("?", |f| f.1);
            failures.push(format!("{name}: {} errors: {}", v["errors"], v["messages"]));
        }
    }
    assert_eq!(checked, files.len(), "one report per file");
    wrl_test_support::report(&format!(
        "gltf validator: {checked} .glb and .gltf files of {} valid and unknown-nodes corpus files ({}), {not_converted} not converted (resolve/tessellate errors), {warnings} validator warnings {codes:?}, {} with errors",
        valid.len(),
        if sample == 1 {
            "all".to_string()
        } else {
            format!("every {sample}th")
        },
        failures.len()
    ));
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
