//! X3D conversion over the corpus, checked by the peers: for each valid corpus file, the `.x3d`
//! and `.x3dv` that `wrl convert` writes
//! * are well-formed XML (parsed with `roxmltree`),
//! * load in Castle Game Engine's `tovrmlx3d` without a warning the original did not also give,
//! * render the same as the original in `view3dscene` (`../shared/peers/render.sh`, compared by
//!   `lib/imgdiff.py`),
//! * load in X_ITE (`../shared/peers/parse.sh xite`) without an error or warning the original
//!   did not also give (an EXTERNPROTO URN it cannot fetch, say).
//!
//! The files: every valid corpus file, and the X3D-content ones (`common::X3D_CONTENT`), read
//! with `allow_x3d`. `cargo test` runs a fixed sample ([`SAMPLE`]); `X3D_CORPUS=all` runs every
//! file (`scripts/x3d-corpus.sh` does, in a release build, and writes a report). The outputs are written
//! into a mirror of the corpus folders made of symbolic links, so that relative URLs (textures,
//! Inlines, EXTERNPROTOs) resolve from the outputs as from the originals, without writing into
//! the corpus.

mod common;

use std::collections::{BTreeSet, HashSet};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use vrml_x3d::Encoding;

/// The `cargo test` sample: a fixed list, so that a run checks the same files whatever the
/// corpus holds, chosen for what they exercise (PROTO with IS and ROUTEs, Script, Inline,
/// textures, EXTERNPROTO, unknown nodes, X3D content) and for their speed: the whole run takes
/// about 2 minutes on 2 cores (most of it the peers: view3dscene and X_ITE start per file).
const SAMPLE: &[&str] = &[
    "bradenmcd+openvrml/models/Anchor.wrl",
    "castle-engine+demo-models/vrml_2/normals.wrl",
    "coin3d+coin/models/vrml97/script/simple-boolean.wrl",
    "create3000+titania/Library/Tests/PROTO/Material.wrl",
    "latheefth+FreeWRL/freewrl/tests/15.wrl",
    "mufti11+white_dune/docs/x3d/BooleanTriggerPROTO.wrl",
    "create3000+titania/Library/Tests/PROTO/GoldenSphereAnimation.wrl",
    "create3000+titania/Library/Tests/Scripting/UserDefinedFields.wrl",
];

/// Differences the peers show that the X3D cannot avoid: `(file, what the peer says, why)`.
/// A new warning or a failed check of `file` that contains `what` is reported, not failed.
const KNOWN: &[(&str, &str, &str)] = &[
    (
        "self-referential-script",
        "Cycles in graph",
        "Castle's XML reader warns about a Script field that USEs its own Script (4.6.2 allows \
         it; Castle's VRML reader does not warn)",
    ),
    (
        "self-referential-script",
        "render exit",
        "view3dscene cannot load the XML of a Script field that USEs its own Script (see above)",
    ),
    (
        "unimplemented-externproto.wrl",
        "ExternProtoDeclare",
        "an EXTERNPROTO with no URL: X_ITE's XML reader asks for a url; neither file can load it",
    ),
    (
        "UserDefinedFields.wrl",
        "MFImage",
        "Castle 4.2 does not know X3D's MFImage: it stops at the declaration in the original too",
    ),
    (
        "shadow_spot_simple.wrl",
        "",
        "Viewpoint.autoCenterOfRotation is a Castle extension that its VRML reader knows and its \
         XML reader does not: the .x3d warns and renders otherwise; the .x3dv is the same",
    ),
    (
        "proto_other.wrl",
        "incompatible as an IS mapping",
        "IS connects a field to an interface eventIn, which Table 4.4 forbids (the resolver \
         warns): X_ITE's XML reader says so, its VRML reader does not",
    ),
    (
        "docs/x3d/Polyline2DPROTO.wrl",
        "incompatible as an IS mapping",
        "a Script field IS-connected to a PROTO exposedField, which VRML97's Table 4.4 allows \
         and Castle takes, X_ITE's readers refuse (the PROTO, named like X3D's Polyline2D, is \
         written as Polyline2D_PROTO, so X_ITE no longer keeps its built-in instead)",
    ),
    (
        "docs/x3d/CADGeometryPROTO.wrl",
        "incompatible as an IS mapping",
        "as Polyline2DPROTO.wrl: Script fields IS-connected to PROTO exposedFields, which X_ITE \
         refuses; and X_ITE's XML reader tries the URLs of the EXTERNPROTO MetadataString (not \
         in the corpus, and offline) where its VRML reader takes its built-in node",
    ),
    (
        "fountain.wrl",
        "EditableTransform",
        "the EXTERNPROTO's file (prototypes/useful_prototypes.x3dv) is not in the corpus, and \
         the instances give a field the EXTERNPROTO does not declare (4.9; --allow-x3d keeps \
         it): Castle's VRML reader stops the file at the first one, its XML reader and X_ITE \
         report each instance instead",
    ),
    (
        "nurbs_curve_interpolators.wrl",
        "",
        "VRML97 NURBS-amendment nodes whose names X3D took with other fields (X3D's \
         NurbsCurve.controlPoint is a Coordinate node, 19775-1 27.4.3): the converter keeps \
         unknown nodes as written, and X3D readers type them by X3D's interface (Castle keeps \
         the file in its errors/no_longer_supported folder)",
    ),
    (
        "UserDefinedFields.wrl",
        "render exit",
        "view3dscene stops at the MFImage declaration (see above): the original is blank after \
         it, the XML does not load at all",
    ),
    (
        "freewrl/tests/17.wrl",
        "render exit 3 for the original",
        "its EXTERNPROTOs name the file itself (`17.wrl#test`): Castle refuses that \
         self-reference in the original (blank); from the X3D, another file, it loads the \
         .wrl's PROTO and draws it",
    ),
    (
        "SelfReference.wrl",
        "Cycles in graph",
        "a Script field that USEs its own Script (as self-referential-script above)",
    ),
    (
        "SelfReference.wrl",
        "not allowed in the field value of the node MetadataSet",
        "Titania writes scene nodes into MetadataSet.value, where X3D allows metadata nodes only \
         (19775-1 7.4.3): Castle's X3D readers say so, its VRML reader does not",
    ),
    (
        "LOD.wrl",
        "",
        "Castle's VRML reader stops the original at `LOD.level` inside Titania's MetadataSet \
         (\"will skip the rest of the file\"), so the original is blank where the X3D loads whole \
         and renders; and the LOD stands in MetadataSet.value, where X3D allows metadata nodes \
         only (19775-1 7.4.3), which Castle's X3D readers report",
    ),
    (
        "nurbs_dune_tests.wrl",
        "",
        "its EXTERNPROTO declares controlPoint twice (4.8.2 forbids it): Castle's VRML reader \
         types the instances' field by the first declaration, its X3D readers by the second",
    ),
];

/// The reason a problem of `path` is known, if it is.
fn known(path: &str, problem: &str) -> Option<&'static str> {
    KNOWN
        .iter()
        .find(|(file, what, _)| path.contains(file) && problem.contains(what))
        .map(|(_, _, why)| *why)
}

/// What the peers said about one converted file.
#[derive(Debug, Default)]
struct Outcome {
    path: String,
    /// Problems found (empty: all checks passed).
    problems: Vec<String>,
    /// Per encoding: "same", "blank" (original and output both blank), "skipped".
    renders: Vec<String>,
    /// Problems that are known (see [`KNOWN`]), with why.
    known: Vec<String>,
}

struct Peers {
    dir: PathBuf,
    castle: bool,
    render: bool,
    xite: bool,
}

fn peers() -> Peers {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/peers");
    let runs = |cmd: &str, args: &[&str]| {
        Command::new(cmd)
            .args(args)
            .output()
            .is_ok_and(|o| o.status.success())
    };
    let castle = runs("tovrmlx3d", &["--version"]);
    let render = castle && runs("view3dscene", &["--version"]) && dir.join("render.sh").is_file();
    let home = wrl_test_support::peers_home().unwrap_or_default();
    let xite = home.join("node/node_modules/x_ite-node").is_dir() && runs("node", &["--version"]);
    // X3D_CORPUS_PEERS=castle,xite runs only those (render needs castle too).
    let chosen = std::env::var("X3D_CORPUS_PEERS").ok();
    let wanted = |name: &str| {
        chosen
            .as_ref()
            .is_none_or(|c| c.split(',').any(|p| p == name))
    };
    Peers {
        dir,
        castle: castle && wanted("castle"),
        render: render && wanted("render"),
        xite: xite && wanted("xite"),
    }
}

/// The valid corpus files and the X3D-content ones that resolve, with `allow_x3d` (their X3D
/// content is then kept as written).
fn files(root: &Path) -> Vec<String> {
    common::expectations(root)
        .into_iter()
        .filter(|e| e.expect == "valid" || common::X3D_CONTENT.contains(&e.path.as_str()))
        .map(|e| e.path)
        .filter(|path| {
            common::resolve_with(root, path, true).is_some_and(|(_, result)| result.is_ok())
        })
        .collect()
}

/// A folder for the outputs of `corpus/rel`: the same relative place in `mirror`, whose folders
/// hold links to every entry of the corresponding corpus folder.
fn mirror(root: &Path, rel: &str, mirror: &Path, made: &Mutex<HashSet<PathBuf>>) -> PathBuf {
    let mut made = made.lock().unwrap_or_else(|e| e.into_inner());
    let parent = Path::new(rel).parent().unwrap_or(Path::new(""));
    let mut source = root.to_path_buf();
    let mut target = mirror.to_path_buf();
    let mut components = parent.components().peekable();
    loop {
        if made.insert(target.clone()) {
            std::fs::create_dir_all(&target).expect("mirror folder");
            let next = components.peek().map(|c| c.as_os_str().to_owned());
            if let Ok(entries) = std::fs::read_dir(&source) {
                for entry in entries.flatten() {
                    let name = entry.file_name();
                    if Some(&name) == next.as_ref() || name == "EXPECT.tsv" {
                        continue;
                    }
                    let link = target.join(&name);
                    if !link.exists() {
                        let _ = std::os::unix::fs::symlink(entry.path(), link);
                    }
                }
            }
        }
        match components.next() {
            Some(c) => {
                source.push(c);
                target.push(c);
                // A link made for this folder by a sibling's mirror would hide the real one.
                if target.is_symlink() {
                    let _ = std::fs::remove_file(&target);
                    made.remove(&target);
                }
            }
            None => return target,
        }
    }
}

/// Castle's warnings, normalised so that the same problem reads the same from VRML and X3D:
/// without the reader's prefix, numbers, quotes and file names.
fn castle_warnings(file: &Path) -> Result<BTreeSet<String>, String> {
    let out = castle(|| {
        Command::new("timeout")
            .arg("300")
            .arg("tovrmlx3d")
            .arg(file)
            .output()
    })
    .map_err(|e| e.to_string())?;
    if !out.status.success() {
        return Err(format!(
            "tovrmlx3d exit {:?}: {}",
            out.status.code(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let stderr = String::from_utf8_lossy(&out.stderr);
    if std::env::var_os("X3D_CORPUS_DEBUG").is_some() {
        common::report(&format!("{}:\n{stderr}", file.display()));
    }
    Ok(stderr
        .lines()
        .filter(|l| l.contains("Warning"))
        .map(normalise_warning)
        .collect())
}

fn normalise_warning(line: &str) -> String {
    let mut text = line.to_string();
    for prefix in ["tovrmlx3d: ", "Warning: ", "VRML/X3D: ", "X3D: ", "VRML: "] {
        if let Some(rest) = text.strip_prefix(prefix) {
            text = rest.to_string();
        }
    }
    text.split_whitespace()
        .filter(|w| !w.contains('/') && !w.contains(".wrl") && !w.contains(".x3d"))
        .map(|w| w.trim_matches(|c: char| c.is_ascii_digit() || "\"',.:;()".contains(c)))
        .filter(|w| !w.is_empty())
        .collect::<Vec<_>>()
        .join(" ")
}

/// X_ITE's exit code (0 clean, 1 rejected, 2 loaded with messages) and its messages,
/// normalised like Castle's warnings (Node's own deprecation notes left out).
fn xite(peers: &Peers, file: &Path) -> Result<(i32, BTreeSet<String>), String> {
    let out = Command::new(peers.dir.join("parse.sh"))
        .arg("xite")
        .arg(file)
        .env("PEER_TIMEOUT", "300")
        .output()
        .map_err(|e| e.to_string())?;
    let code = out.status.code().unwrap_or(-1);
    // 124: timed out (a large scene); compared with the original like any outcome.
    if code == 124 {
        return Ok((code, BTreeSet::from(["timeout".to_string()])));
    }
    if code != 0 && code != 1 && code != 2 {
        return Err(format!(
            "X_ITE exit {code}: {}",
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let stderr = String::from_utf8_lossy(&out.stderr);
    let messages = stderr
        .lines()
        .filter(|l| !l.contains("DeprecationWarning") && !l.contains("--trace-deprecation"))
        .map(|l| {
            let l = l.trim_start_matches("xite message: ");
            normalise_warning(l)
        })
        .filter(|l| !l.is_empty())
        .collect();
    Ok((code, messages))
}

fn render(peers: &Peers, file: &Path, png: &Path) -> Option<i32> {
    castle(|| {
        Command::new(peers.dir.join("render.sh"))
            .arg(file)
            .arg(png)
            .args(["320", "240"])
            .output()
    })
    .ok()
    .and_then(|o| o.status.code())
}

/// Run a Castle Game Engine tool, again when it failed to open a file that another Castle
/// process had open (EAGAIN, "Try again": two scenes that Inline the same file, read at once).
fn castle(
    run: impl Fn() -> std::io::Result<std::process::Output>,
) -> std::io::Result<std::process::Output> {
    let mut tries = 0;
    loop {
        let out = run()?;
        tries += 1;
        if tries == 5 || !String::from_utf8_lossy(&out.stderr).contains("Try again") {
            return Ok(out);
        }
        std::thread::sleep(std::time::Duration::from_millis(200 * tries));
    }
}

fn same_picture(peers: &Peers, a: &Path, b: &Path) -> Result<(), String> {
    let python = wrl_test_support::peers_python().unwrap_or_else(|| PathBuf::from("python3"));
    let out = Command::new(python)
        .arg(peers.dir.join("lib/imgdiff.py"))
        .arg(a)
        .arg(b)
        .output()
        .map_err(|e| e.to_string())?;
    if out.status.success() {
        Ok(())
    } else {
        Err(String::from_utf8_lossy(&out.stdout).trim().to_string())
    }
}

fn check(root: &Path, rel: &str, dir: &Path, peers: &Peers) -> Outcome {
    let mut outcome = Outcome {
        path: rel.to_string(),
        ..Outcome::default()
    };
    let Some((text, Ok(_))) = common::resolve_with(root, rel, true) else {
        outcome.problems.push("does not resolve".into());
        return outcome;
    };
    let document = vrml_parser::parse(&text).expect("resolved files parse");
    let converted = vrml_x3d::convert(&document, &vrml_x3d::Options::default());
    let stem = Path::new(rel)
        .file_name()
        .and_then(|n| n.to_str())
        .unwrap_or("scene")
        .trim_end_matches(".gz")
        .trim_end_matches(".wrz")
        .trim_end_matches(".wrl")
        .to_string();
    let original = root.join(rel);
    let original_warnings = if peers.castle {
        castle_warnings(&original).ok()
    } else {
        None
    };
    // X_ITE is slow to start: the original is run only when an output has messages.
    let mut original_xite: Option<Option<(i32, BTreeSet<String>)>> = None;
    let original_png = dir.join(format!("{stem}.wrl.png"));
    let original_render = peers
        .render
        .then(|| render(peers, &original, &original_png))
        .flatten();
    for (encoding, ext) in [(Encoding::Xml, "x3d"), (Encoding::Classic, "x3dv")] {
        // Not `{stem}.{ext}`: a sibling may refer to that name. Titania's
        // GoldenSpheresProto.wrl inlines "GoldenSphereAnimation.x3dv", which the corpus
        // lacks, and would find the conversion of GoldenSphereAnimation.wrl there instead.
        let out = dir.join(format!("{stem}.converted.{ext}"));
        let written = vrml_x3d::write(&converted.x3d, encoding);
        if encoding == Encoding::Xml {
            let options = roxmltree::ParsingOptions {
                allow_dtd: true,
                ..roxmltree::ParsingOptions::default()
            };
            match roxmltree::Document::parse_with_options(&written, options) {
                Ok(doc) if doc.root_element().has_tag_name("X3D") => {}
                Ok(_) => outcome
                    .problems
                    .push("x3d: the root element is not X3D".into()),
                Err(e) => outcome.problems.push(format!("x3d: not well-formed: {e}")),
            }
        }
        std::fs::write(&out, &written).expect("output is writable");
        if let Some(before) = &original_warnings {
            match castle_warnings(&out) {
                Ok(after) => {
                    let new: Vec<_> = after.difference(before).collect();
                    if !new.is_empty() {
                        outcome
                            .problems
                            .push(format!("{ext}: castle warns {new:?}"));
                    }
                }
                Err(e) => outcome.problems.push(format!("{ext}: {e}")),
            }
        }
        if let Some(mut a) = original_render {
            let png = dir.join(format!("{stem}.{ext}.png"));
            let mut b = render(peers, &out, &png);
            let same = |b: Option<i32>| match (a, b) {
                (3, Some(3)) => true,
                (0, Some(0)) => same_picture(peers, &original_png, &png).is_ok(),
                _ => false,
            };
            if !same(b) {
                // Once more, both: another process reading the same Inline at the same time
                // makes Castle miss it (EAGAIN), and the picture shows it.
                a = render(peers, &original, &original_png).unwrap_or(-1);
                b = render(peers, &out, &png);
            }
            match (a, b) {
                (3, Some(3)) => outcome.renders.push(format!("{ext}: both blank")),
                // view3dscene cannot load the original either (an unsupported feature).
                (1, Some(1)) => outcome.renders.push(format!("{ext}: neither renders")),
                (0, Some(0)) => match same_picture(peers, &original_png, &png) {
                    Ok(()) => outcome.renders.push(format!("{ext}: same")),
                    Err(diff) => outcome
                        .problems
                        .push(format!("{ext}: renders differ: {diff}")),
                },
                (a, b) => outcome.problems.push(format!(
                    "{ext}: render exit {a} for the original, {b:?} for X3D"
                )),
            }
        }
        if peers.xite {
            match xite(peers, &out) {
                Ok((0, _)) => {}
                Ok((code, after)) => {
                    let before = original_xite
                        .get_or_insert_with(|| xite(peers, &original).ok())
                        .clone()
                        .unwrap_or_default();
                    let new: Vec<_> = after.difference(&before.1).collect();
                    if code == 1 && before.0 != 1 {
                        outcome
                            .problems
                            .push(format!("{ext}: X_ITE rejects it: {after:?}"));
                    } else if !new.is_empty() {
                        outcome.problems.push(format!("{ext}: X_ITE says {new:?}"));
                    }
                }
                Err(e) => outcome.problems.push(format!("{ext}: X_ITE: {e}")),
            }
        }
    }
    // When Castle's VRML reader gives up on the original ("will skip the rest of the file": a
    // construct it does not take, such as a PROFILE line or `LOD.level` in Titania's files),
    // the original's picture shows only what came before: a different picture of the X3D,
    // which Castle reads whole, says nothing about the conversion.
    let original_cut = original_warnings
        .as_ref()
        .is_some_and(|w| w.iter().any(|w| w.contains("will skip the rest of")));
    let problems = std::mem::take(&mut outcome.problems);
    for problem in problems {
        let why = known(rel, &problem).or_else(|| {
            (original_cut && (problem.contains("render"))).then_some(
                "Castle's VRML reader skips the rest of the original after a construct it does \
                 not take; the X3D it reads whole",
            )
        });
        match why {
            Some(why) => outcome.known.push(format!("{problem} (known: {why})")),
            None => outcome.problems.push(problem),
        }
    }
    outcome
}

#[test]
fn converted_corpus_loads_and_renders_the_same_in_castle_and_x_ite() {
    let Some(root) = common::corpus() else { return };
    let peers = peers();
    if !peers.castle {
        common::report(
            "SKIPPED: Castle's tovrmlx3d is missing; only the XML well-formedness is checked",
        );
    }
    if !peers.render {
        common::report(
            "SKIPPED: view3dscene or render.sh is missing; the renders are not compared",
        );
    }
    if !peers.xite {
        common::report("SKIPPED: X_ITE (../shared/peers/install.sh) is missing; X_ITE is not run");
    }
    // X3D_CORPUS=all: every file; X3D_CORPUS=a.wrl,b.wrl: those. (Only the whole run lists
    // the corpus: that resolves every file, a minute in a debug build.)
    let only = std::env::var("X3D_CORPUS").unwrap_or_default();
    let whole = !only.is_empty();
    let all = if only == "all" {
        files(&root)
    } else {
        Vec::new()
    };
    let chosen: Vec<String> = if only == "all" {
        all.clone()
    } else if whole {
        only.split(',').map(String::from).collect()
    } else {
        SAMPLE.iter().map(|s| s.to_string()).collect()
    };
    let mirror_root = std::env::temp_dir().join(format!("wrl-x3d-corpus-{}", std::process::id()));
    let made = Mutex::new(HashSet::new());
    let next = AtomicUsize::new(0);
    let results = Mutex::new(Vec::new());
    let jobs: usize = std::env::var("X3D_CORPUS_JOBS")
        .ok()
        .and_then(|j| j.parse().ok())
        .unwrap_or(2);
    // The mirror first: while a thread writes a folder, another one would not find its files.
    let dirs: Vec<PathBuf> = chosen
        .iter()
        .map(|rel| mirror(&root, rel, &mirror_root, &made))
        .collect();
    std::thread::scope(|s| {
        for _ in 0..jobs {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(rel) = chosen.get(i) else { break };
                    let dir = &dirs[i];
                    let outcome = check(&root, rel, dir, &peers);
                    if whole {
                        common::report(&format!(
                            "{} {}: {}",
                            if outcome.problems.is_empty() {
                                "ok  "
                            } else {
                                "FAIL"
                            },
                            outcome.path,
                            if outcome.problems.is_empty() {
                                outcome.renders.join(", ")
                            } else {
                                outcome.problems.join("; ")
                            }
                        ));
                    }
                    results
                        .lock()
                        .unwrap_or_else(|e| e.into_inner())
                        .push(outcome);
                }
            });
        }
    });
    let mut results = results.into_inner().unwrap_or_else(|e| e.into_inner());
    results.sort_by(|a, b| a.path.cmp(&b.path));
    let renders: Vec<&String> = results.iter().flat_map(|r| &r.renders).collect();
    let same = renders.iter().filter(|r| r.ends_with("same")).count();
    let blank = renders.iter().filter(|r| r.ends_with("both blank")).count();
    let failures: Vec<String> = results
        .iter()
        .filter(|r| !r.problems.is_empty())
        .map(|r| format!("{}: {}", r.path, r.problems.join("; ")))
        .collect();
    if let Ok(report) = std::env::var("X3D_CORPUS_REPORT") {
        let mut tsv = String::from("path\tresult\tdetails\n");
        for r in &results {
            let (result, details) = if !r.problems.is_empty() {
                ("fail", r.problems.join("; "))
            } else if !r.known.is_empty() {
                (
                    "known",
                    format!("{}; {}", r.renders.join(", "), r.known.join("; ")),
                )
            } else {
                ("ok", r.renders.join(", "))
            };
            tsv.push_str(&format!("{}\t{result}\t{details}\n", r.path));
        }
        std::fs::write(&report, tsv).expect("report is writable");
    }
    common::report(&format!(
        "x3d corpus: {} files converted ({}), {} clean; renders: {same} same, {blank} both blank (of {} comparisons)",
        results.len(),
        if only == "all" {
            "all"
        } else if whole {
            "chosen"
        } else {
            "sample"
        },
        results.len() - failures.len(),
        renders.len() + failures.iter().filter(|f| f.contains("render")).count(),
    ));
    let _ = std::fs::remove_dir_all(&mirror_root);
    // (A sample file that is gone or no longer resolves is a failure, "does not resolve", not
    // a smaller sample.)
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
