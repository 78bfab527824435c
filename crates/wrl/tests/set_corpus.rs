//! `wrl set` on the shared corpus (`../shared/corpus`): in every valid file with a top-level
//! DEF'd node that has an SFVec3f, SFColor or SFFloat field, that field is set to a new value
//! by running `wrl set` (a field the file gives in about half the files, one it does not give
//! in the others, so both replacing and adding are exercised):
//! * only that value's bytes change, or one line is added (for a node whose `}` stands on the
//!   line of its last element, that line is split as the edit layout documents);
//! * the result resolves without error;
//! * resolving it again gives the new value: `scene.find_def(name)`, then `node.field(f)`;
//! * and, in every file with a top-level DEF, `Document::find_def` (the syntax tree) and
//!   `Scene::find_def` know the same names and, for built-in nodes, the same nodes.
//!
//! `cargo test` runs the files up to 100 kB (412 of the 439 valid files, 2.3 of their 13 MB:
//! 7 s of CPU, 21 s on this machine loaded twelve times over, in a debug build);
//! `WRL_SET_CORPUS=all` runs every valid file (19 to 22 s of CPU, 50 to 70 s loaded so).

#[path = "../../../tests/common/mod.rs"]
mod common;

use std::path::PathBuf;
use std::process::Command;
use vrml_parser::{BodyElement, DeclarationInit, Document, Span};
use vrml_runtime::{FieldValue, NodeKind, Scene};

/// The largest file `cargo test` runs (see the module docs).
const SAMPLE_BYTES: u64 = 100_000;

fn corpus() -> Option<PathBuf> {
    wrl_test_support::corpus("the `wrl set` corpus test")
}

/// The field chosen in one file.
struct Choice {
    name: String,
    field: String,
    old: FieldValue,
    given: bool,
}

/// The new value's text and typed value: one that differs from the old.
fn new_value(old: &FieldValue) -> (String, FieldValue) {
    let pick = |a: [f32; 3], b: [f32; 3]| if [a] == [b; 1] { [0.75, 0.5, 1.25] } else { a };
    match old {
        FieldValue::SFVec3f(v) => {
            let n = pick([1.5, 2.0, 0.25], *v);
            (
                format!("{} {} {}", n[0], n[1], n[2]),
                FieldValue::SFVec3f(n),
            )
        }
        FieldValue::SFColor(v) => {
            let n = pick([0.25, 0.5, 0.75], *v);
            (
                format!("{} {} {}", n[0], n[1], n[2]),
                FieldValue::SFColor(n),
            )
        }
        FieldValue::SFFloat(v) => {
            let n = if *v == 0.5 { 0.75 } else { 0.5 };
            (n.to_string(), FieldValue::SFFloat(n))
        }
        _ => unreachable!("only these types are chosen"),
    }
}

/// A top-level DEF'd node of the file (a built-in or a Script, the node the syntax tree's DEF
/// writes: not a PROTO instance or a native, whose scene node is another) and one of its
/// SFVec3f / SFColor / SFFloat fields; given by the file when `prefer_given`, if it can.
fn choose(scene: &Scene, document: &Document<'_>, prefer_given: bool) -> Option<Choice> {
    let mut defs: Vec<(&str, _)> = scene.defs().collect();
    defs.sort_by_key(|(name, _)| *name);
    let top = document.top_level_defs();
    let mut fallback = None;
    for (name, id) in defs {
        let node = scene.node(id);
        if !matches!(node.kind(), NodeKind::Builtin(_) | NodeKind::Script(_)) {
            continue;
        }
        let Some(def) = top.get(name) else {
            continue;
        };
        if def.node.type_name() != node.type_name() {
            continue;
        }
        for (field, value, given) in node.values() {
            if !matches!(
                value,
                FieldValue::SFVec3f(_) | FieldValue::SFColor(_) | FieldValue::SFFloat(_)
            ) {
                continue;
            }
            let choice = Choice {
                name: name.to_string(),
                field: field.to_string(),
                old: value.clone(),
                given,
            };
            if given == prefer_given {
                return Some(choice);
            }
            fallback.get_or_insert(choice);
        }
    }
    fallback
}

/// The span of the value the node gives `field` (the last time), as the syntax tree has it.
fn given_span(document: &Document<'_>, name: &str, field: &str) -> Option<Span> {
    let def = document.find_def(name)?;
    def.node.body.iter().rev().find_map(|e| match e {
        BodyElement::Field { name, value } if name.text == field => Some(value.span()),
        BodyElement::Declaration(d) if d.name.text == field => match &d.init {
            DeclarationInit::Value(v) => Some(v.span()),
            _ => None,
        },
        _ => None,
    })
}

fn lines(text: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut rest = text;
    while !rest.is_empty() {
        let end = match rest.find(['\n', '\r']) {
            Some(i) if rest[i..].starts_with("\r\n") => i + 2,
            Some(i) => i + 1,
            None => rest.len(),
        };
        out.push(&rest[..end]);
        rest = &rest[end..];
    }
    out
}

fn indentation(line: &str) -> &str {
    &line[..line.len() - line.trim_start_matches([' ', '\t']).len()]
}

/// Whether `new` is `old` with one line added, `INDENT field value`, indented as the layout
/// says; or with the node's one line split into the line up to its last element, the new field
/// and its `}` (the layout of a node whose `}` is on its last element's line).
fn one_line_added(
    old: &str,
    new: &str,
    document: &Document<'_>,
    c: &Choice,
    value: &str,
) -> Result<(), String> {
    let (o, n) = (lines(old), lines(new));
    let head = o.iter().zip(&n).take_while(|(a, b)| a == b).count();
    let tail = o[head..]
        .iter()
        .rev()
        .zip(n[head..].iter().rev())
        .take_while(|(a, b)| a == b)
        .count();
    let (o_mid, n_mid) = (&o[head..o.len() - tail], &n[head..n.len() - tail]);
    let wanted = format!("{} {value}", c.field);
    let field_line = |line: &str| {
        line.trim_start_matches([' ', '\t'])
            .trim_end_matches(['\n', '\r'])
            == wanted
    };
    let node = document.find_def(&c.name).expect("the DEF").node;
    let source = document.source;
    // The line holding byte `at`, up to `at`.
    let line_of = |at: usize| {
        let start = source[..at].rfind(['\n', '\r']).map_or(0, |i| i + 1);
        &source[start..at]
    };
    let starts_line = |at: usize| line_of(at).trim_start_matches([' ', '\t']).is_empty();
    let node_indent = indentation(line_of(node.type_name.offset)).to_string();
    let expected_indent = node
        .body
        .iter()
        .rev()
        .map(|e| e.span().start)
        .find(|&at| starts_line(at))
        .map(|at| indentation(line_of(at)).to_string());
    let indent_ok = |line: &str| match &expected_indent {
        Some(i) => indentation(line) == i,
        None => {
            indentation(line).len() > node_indent.len()
                && indentation(line).starts_with(&node_indent)
        }
    };
    match (o_mid, n_mid) {
        ([], [added]) if field_line(added) && indent_ok(added) => Ok(()),
        ([line], [first, added, brace]) if field_line(added) && indent_ok(added) => {
            let first = first.trim_end_matches(['\n', '\r']);
            let brace_text = brace.trim_start_matches([' ', '\t']);
            let ok = line.starts_with(first)
                && line.ends_with(brace_text)
                && brace_text.starts_with('}')
                && indentation(brace) == node_indent
                && line[first.len()..line.len() - brace_text.len()]
                    .bytes()
                    .all(|b| b == b' ' || b == b'\t');
            if ok {
                Ok(())
            } else {
                Err(format!(
                    "the node's line was not split as documented: {line:?} -> {n_mid:?}"
                ))
            }
        }
        _ => Err(format!("more than one added line: -{o_mid:?} +{n_mid:?}")),
    }
}

/// The syntax tree's top-level DEF names are the scene's, and each denotes the same node: for
/// a built-in or a Script, the node written at the DEF (for a PROTO instance or a native the
/// scene's node is the expansion, written elsewhere).
fn same_top_level_defs(scene: &Scene, document: &Document<'_>) -> Result<(), String> {
    let mut syntax: Vec<&str> = document
        .defs()
        .iter()
        .filter(|d| d.proto.is_none())
        .map(|d| d.name.text)
        .collect();
    syntax.sort();
    syntax.dedup();
    let mut resolved: Vec<&str> = scene.defs().map(|(name, _)| name).collect();
    resolved.sort();
    if syntax != resolved {
        return Err(format!(
            "top-level DEF names differ: syntax {syntax:?}, scene {resolved:?}"
        ));
    }
    let top = document.top_level_defs();
    for (name, id) in scene.defs() {
        let node = scene.node(id);
        let def = top[name];
        let builtin = matches!(node.kind(), NodeKind::Builtin(_) | NodeKind::Script(_));
        if builtin && def.node.type_name() == node.type_name() {
            let at = node.location().map(|l| l.span);
            if at != Some(def.node.type_name.span()) {
                return Err(format!(
                    "`{name}`: the syntax tree's DEF is not the scene's node"
                ));
            }
        }
    }
    Ok(())
}

#[test]
fn setting_a_field_in_every_valid_corpus_file_changes_only_that_value() {
    let Some(root) = corpus() else { return };
    let started = std::time::Instant::now();
    let (mut replaced, mut added, mut without, mut unresolved) = (0, 0, 0, 0);
    let mut failures = Vec::new();
    let all = std::env::var_os("WRL_SET_CORPUS").is_some_and(|v| v == "all");
    let rows: Vec<_> = common::expectations(&root)
        .into_iter()
        .filter(|r| r.expect == "valid")
        .collect();
    let mut sampled = 0;
    for (index, row) in rows.iter().enumerate() {
        let size = std::fs::metadata(root.join(&row.path)).map_or(0, |m| m.len());
        if !all && size > SAMPLE_BYTES {
            continue;
        }
        sampled += 1;
        // Files without a top-level DEF need no resolving (the syntax tree knows).
        let raw = std::fs::read(root.join(&row.path)).expect("corpus file is readable");
        let top_level_def = vrml_parser::decode(&raw, &vrml_parser::Options::default())
            .ok()
            .and_then(|decoded| {
                Some(
                    vrml_parser::parse(&decoded.text)
                        .ok()?
                        .defs()
                        .iter()
                        .any(|d| d.proto.is_none()),
                )
            });
        if top_level_def != Some(true) {
            without += 1;
            continue;
        }
        let Some((text, Ok(resolved))) = common::resolve(&root, &row.path, false) else {
            // Not valid after all (tests/corpus_resolve.rs lists them).
            unresolved += 1;
            continue;
        };
        let document = vrml_parser::parse(&text).expect("a resolved file parses");
        if let Err(e) = same_top_level_defs(&resolved.scene, &document) {
            failures.push(format!("{}: {e}", row.path));
        }
        let Some(choice) = choose(&resolved.scene, &document, index % 2 == 0) else {
            without += 1;
            continue;
        };
        let (value, typed) = new_value(&choice.old);
        let path = root.join(&row.path);
        let out = Command::new(env!("CARGO_BIN_EXE_wrl"))
            .arg("set")
            .arg(&path)
            .arg(format!("{}.{}={value}", choice.name, choice.field))
            .arg("--root")
            .arg(&root)
            .output()
            .expect("wrl runs");
        let what = format!("{}: {}.{}={value}", row.path, choice.name, choice.field);
        if out.status.code() != Some(0) {
            failures.push(format!(
                "{what}: exit {:?}\n{}",
                out.status.code(),
                String::from_utf8_lossy(&out.stderr)
            ));
            continue;
        }
        let Ok(new) = String::from_utf8(out.stdout) else {
            failures.push(format!("{what}: the output is not UTF-8"));
            continue;
        };
        let layout = match given_span(&document, &choice.name, &choice.field) {
            Some(span) if choice.given => {
                replaced += 1;
                let expected = format!("{}{value}{}", &text[..span.start], &text[span.end..]);
                if new == expected {
                    Ok(())
                } else {
                    Err(format!(
                        "not only the value changed:\n{}",
                        common::diff(&expected, &new)
                    ))
                }
            }
            _ => {
                added += 1;
                one_line_added(&text, &new, &document, &choice, &value)
            }
        };
        if let Err(e) = layout {
            failures.push(format!("{what}: {e}"));
            continue;
        }
        // The result checks clean and holds the new value.
        let edited = vrml_parser::parse(&new).expect("wrl set writes VRML that parses");
        let loader = vrml_runtime::FileLoader::new(root.clone());
        let location = path.to_string_lossy().into_owned();
        let options = vrml_runtime::Options {
            loader: Some(&loader),
            location: &location,
            ..vrml_runtime::Options::default()
        };
        match vrml_runtime::resolve(&edited, &options) {
            Err(e) => failures.push(format!("{what}: the result does not resolve: {e}")),
            Ok(again) => {
                let got = again
                    .scene
                    .find_def(&choice.name)
                    .and_then(|id| again.scene.node(id).field(&choice.field).cloned());
                if got.as_ref() != Some(&typed) {
                    failures.push(format!("{what}: resolved again, the field is {got:?}"));
                }
            }
        }
    }
    common::report(&format!(
        "wrl set on the corpus: {replaced} values replaced and {added} fields added in {sampled} of the {} valid files ({}; {without} without such a top-level DEF, {unresolved} not valid after all), in {:.1} s",
        rows.len(),
        if all {
            "all of them"
        } else {
            "those up to 100 kB; WRL_SET_CORPUS=all runs all"
        },
        started.elapsed().as_secs_f64()
    ));
    assert!(
        failures.is_empty(),
        "{} failure(s):\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert!(
        replaced > 50 && added > 50,
        "{replaced} replaced, {added} added"
    );
}
