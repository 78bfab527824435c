//! The resolver and the resolved printer against the shared corpus (`../shared/corpus`).
//!
//! * every `valid` file resolves without error (EXTERNPROTOs loaded from inside the corpus
//!   only), expands, and the expansion resolves again to the same scene (it prints the same);
//! * every `unknown-nodes` file resolves with a warning naming its unknown node types and keeps
//!   them in the output;
//! * OpenVRML's suite: every `good` file resolves; every `bad` file is rejected at the place
//!   `EXPECT.tsv` quotes from OpenVRML's own test (see `at_quoted_place`).

mod common;

use vrml_runtime::{Options, WriteOptions};

/// Files of the corpus (`valid` or `unknown-nodes`) that VRML97 rejects after all, each checked
/// by hand. Most are X3D content under a VRML97 header, written by Titania; OpenVRML's bad
/// suite rejects the same constructs, and this resolver follows VRML97 and OpenVRML there.
const NOT_VALID_AFTER_ALL: &[(&str, &str)] = &[
    (
        "castle-engine+demo-models/shadow_volumes/fountain.wrl",
        "gives EditableTransform a field `rotation` its EXTERNPROTO does not declare (4.9; OpenVRML's \
         bad/unrecognized-field.wrl is the same case)",
    ),
    (
        "castle-engine+demo-models/nurbs/errors/no_longer_supported_vrml97_amendment_nurbs/nurbs_curve_interpolators.wrl",
        "declares an exposedField in a Script (6.40 forbids it; OpenVRML's bad/exposedfield-in-script.wrl)",
    ),
    (
        "create3000+titania/Library/Tests/PROTO/RandomSwitcher_proto.wrl",
        "exposedField in a Script (6.40)",
    ),
    (
        "create3000+titania/Library/Tests/PROTO/References.wrl",
        "exposedField in a Script (6.40)",
    ),
    (
        "create3000+titania/Library/Tests/Basic/Comments.wrl",
        "exposedField in a Script (6.40), and a USE in one PROTO default of a DEF in another (OpenVRML's \
         bad/use-def-in-different-proto-default-value.wrl)",
    ),
    (
        "create3000+titania/Library/Tests/PROTO/Particle/Particle.wrl",
        "X3D field type SFDouble in a PROTO interface",
    ),
    (
        "create3000+titania/Library/Tests/PROTO/Particle/particleEmmiter.wrl",
        "X3D field type SFDouble",
    ),
    (
        "create3000+titania/Library/Tests/PROTO/Particle/index.wrl",
        "X3D field type SFDouble",
    ),
    (
        "create3000+titania/Library/Tests/PROTO/Particle/index.T.wrl",
        "X3D field type SFDouble",
    ),
    (
        "create3000+titania/Library/Tests/Basic/SelfReference.wrl",
        "NULL in an MFNode list of a Script (inside X3D MetadataSet nodes); a VRML97 list of nodes \
         holds nodes only",
    ),
    (
        "create3000+titania/Library/Tests/Navigation/LOD.wrl",
        "routes X3D's SFInt32 `LOD.level_changed` to an SFInt32 eventIn; in VRML97 it names the \
         MFNode exposedField `level` (the LOD is DEFined in X3D metadata, an unknown node)",
    ),
    (
        "create3000+titania/Library/Tests/Scripting/UserDefinedFields.wrl",
        "X3D field types (SFDouble, SFColorRGBA, SFMatrix3d, ...) in a Script",
    ),
    (
        "create3000+titania/Library/Tests/PROTO/GoldenSphereAnimation.wrl",
        "ROUTEs to nodes named by X3D IMPORT statements, which VRML97 does not have",
    ),
];

#[test]
fn corpus_valid_files_resolve_expand_and_resolve_again() {
    let Some(root) = common::corpus() else { return };
    let (mut valid, mut unknown, mut failures) = (0, 0, Vec::new());
    for row in common::expectations(&root) {
        if !matches!(row.expect.as_str(), "valid" | "unknown-nodes") {
            continue;
        }
        let Some((text, result)) = common::resolve(&root, &row.path, false) else {
            failures.push(format!("{}: does not parse", row.path));
            continue;
        };
        let expected_failure = NOT_VALID_AFTER_ALL.iter().any(|(p, _)| *p == row.path);
        let resolved = match (result, expected_failure) {
            (Ok(_), true) => {
                failures.push(format!(
                    "{}: resolved, but it is listed as not valid",
                    row.path
                ));
                continue;
            }
            (Err(_), true) => continue,
            (Ok(r), false) => r,
            (Err(e), false) => {
                let first: String = e
                    .errors
                    .iter()
                    .take(3)
                    .map(|d| d.render((&row.path, &text), &e.sources))
                    .collect();
                failures.push(format!(
                    "{} ({}): {} error(s):\n{first}",
                    row.path,
                    row.expect,
                    e.errors.len()
                ));
                continue;
            }
        };
        let written = vrml_runtime::write(&resolved.scene, &WriteOptions::default());
        if row.expect == "unknown-nodes" {
            unknown += 1;
            // They are kept: each non-standard type EXPECT.tsv names is in the output, or, when
            // it stands only in a PROTO nobody instantiates (so it has no place in a flat
            // scene), named in a warning.
            let names = row.reason.strip_prefix("nonstd-nodes:").unwrap_or("");
            for name in names
                .split(',')
                .filter(|n| n.chars().all(|c| c.is_alphanumeric() || c == '_') && !n.is_empty())
            {
                let warned = resolved
                    .warnings
                    .iter()
                    .any(|w| w.message.contains(&format!("`{name}`")));
                if !written.contains(name) && !warned {
                    failures.push(format!("{}: the unknown node type `{name}` is neither in the output nor warned about", row.path));
                }
            }
            if resolved.warnings.is_empty() {
                failures.push(format!(
                    "{}: no warning about its unknown content",
                    row.path
                ));
            }
        } else {
            valid += 1;
        }
        match vrml_parser::parse(&written) {
            Err(e) => failures.push(format!(
                "{}: expansion does not parse: {}",
                row.path,
                e.render(("expansion", &written))
            )),
            Ok(doc) => match vrml_runtime::resolve(&doc, &Options::default()) {
                Err(e) => failures.push(format!(
                    "{}: expansion does not resolve: {}",
                    row.path,
                    e.errors[0].render(("expansion", &written), &e.sources)
                )),
                Ok(again) => {
                    let twice = vrml_runtime::write(&again.scene, &WriteOptions::default());
                    if twice != written {
                        failures.push(format!(
                            "{}: the expansion resolves to another scene:\n{}",
                            row.path,
                            common::diff(&written, &twice)
                        ));
                    }
                }
            },
        }
    }
    common::report(&format!(
        "corpus: {valid} valid and {unknown} unknown-nodes files resolved, expanded and resolved again to the same scene; \
         {} valid file(s) listed as not valid after all",
        NOT_VALID_AFTER_ALL.len()
    ));
    assert!(
        failures.is_empty(),
        "{} corpus failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert!(valid > 400);
}

/// Files of OpenVRML's bad suite that this resolver rejects earlier than OpenVRML's test says,
/// each checked by hand, with the place of our first error. OpenVRML lets a ROUTE name a PROTO's
/// eventOut `val_changed` as `val` (and an eventIn `set_val` as `val`); VRML97 allows leaving out
/// `set_` and `_changed` only for exposedFields (4.7), so `FROM-NODE.val` is the first error.
const REJECTED_EARLIER: &[(&str, (usize, usize), &str)] = &[
    (
        "bradenmcd+openvrml/tests/vrml97/bad/route-sfint32-to-sfbool.wrl",
        (6, 17),
        "`FROM-NODE.val` names no eventOut: `val_changed` is an eventOut, not an exposedField \
         (4.7); OpenVRML reads it as `val_changed` and rejects the types at 6:35",
    ),
    (
        "bradenmcd+openvrml/tests/vrml97/bad/route-to-field.wrl",
        (6, 17),
        "`FROM-NODE.val` names no eventOut (4.7, as above); the route to the field `val` at 6:35, \
         OpenVRML's error, is our second",
    ),
];

/// The line and column OpenVRML's test quotes, from `EXPECT.tsv`'s reason text.
fn quoted_place(reason: &str) -> Option<(usize, usize)> {
    let at = &reason[reason.find("error at ")? + 9..];
    let (line, rest) = at.split_once(':')?;
    let col: String = rest.chars().take_while(char::is_ascii_digit).collect();
    Some((line.parse().ok()?, col.parse().ok()?))
}

/// OpenVRML reports a place in its token stream: the token it failed on, or the end of it, or
/// the end of the token before (where its lexer stood). Our error is at the same place when the
/// quoted position is one of those three for our error's token.
fn at_quoted_place(text: &str, span: vrml_parser::Span, quoted: (usize, usize)) -> bool {
    let token_start = span.start;
    let prev_end = text[..token_start]
        .trim_end_matches([' ', '\t', '\n', '\r', ','])
        .len();
    [token_start, span.end, prev_end]
        .iter()
        .any(|&at| vrml_parser::line_col(text, at) == quoted)
}

#[test]
fn openvrml_suite_good_resolves_and_bad_fails_at_the_quoted_place() {
    let Some(root) = common::corpus() else { return };
    let (mut good, mut bad, mut failures) = (0, 0, Vec::new());
    for row in common::expectations(&root) {
        let Some(kind) = row.path.strip_prefix("bradenmcd+openvrml/tests/vrml97/") else {
            continue;
        };
        // An unknown node type is kept with a warning by design (issue: "kept verbatim"); the
        // suite's rejection is what `strict` gives.
        let strict = kind == "bad/unrecognized-node.wrl";
        let Some((text, result)) = common::resolve(&root, &row.path, strict) else {
            failures.push(format!("{}: does not parse", row.path));
            continue;
        };
        if kind.starts_with("good/") {
            good += 1;
            if let Err(e) = result {
                failures.push(format!(
                    "{}: {}",
                    row.path,
                    e.errors[0].render((&row.path, &text), &e.sources)
                ));
            }
            continue;
        }
        bad += 1;
        match result {
            Ok(_) => failures.push(format!("{}: accepted", row.path)),
            Err(e) => {
                let first = &e.errors[0];
                if let Some((_, place, _)) = REJECTED_EARLIER.iter().find(|(p, ..)| *p == row.path)
                {
                    let ours = vrml_parser::line_col(&text, first.location.span.start);
                    if ours != *place {
                        failures.push(format!(
                            "{}: rejected at {ours:?}, not at {place:?} as REJECTED_EARLIER says",
                            row.path
                        ));
                    }
                    continue;
                }
                if let Some(quoted) = quoted_place(&row.reason)
                    && !at_quoted_place(&text, first.location.span, quoted)
                {
                    failures.push(format!(
                        "{}: rejected at another place than {quoted:?}:\n{}",
                        row.path,
                        first.render((&row.path, &text), &e.sources)
                    ));
                }
            }
        }
    }
    common::report(&format!(
        "openvrml suite: {good} good files resolve, {bad} bad files rejected at OpenVRML's place \
         ({} of them earlier, listed with the reason)",
        REJECTED_EARLIER.len()
    ));
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(good >= 10 && bad >= 10);
}
