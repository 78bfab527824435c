//! The parser and the canonical printer against the shared corpus of real files
//! (`../shared/corpus`, 520 files written by other projects).
//!
//! * every `valid`, `unknown-nodes` and `questionable` file parses and prints back byte for byte
//!   (after gzip decoding);
//! * `wrl fmt` (the canonical printer) is idempotent on it, and its output has the same
//!   significant tokens, so it parses to the same tree apart from trivia;
//! * the `invalid` files whose fault is syntactic are rejected at the right line and column; the
//!   others (semantic faults) are the resolver's job and are counted.

mod common;

use vrml_parser::{Options, canonical, decode, line_col, parse};

/// Invalid files whose fault is syntactic, with where the parser must stop (line, column) and a
/// piece of its message. Positions were read off the files by hand.
type SyntaxError = (&'static str, Option<(usize, usize)>, &'static str);
const SYNTAX_ERRORS: &[SyntaxError] = &[
    (
        "coin3d+coin/models/io/incorrect/bug055-2.wrl",
        Some((10, 12)),
        "found `*`",
    ),
    (
        "coin3d+coin/models/io/incorrect/bug055-3.wrl",
        Some((8, 1)),
        "found number `0`",
    ),
    (
        "coin3d+coin/models/io/incorrect/bug055-8.wrl",
        Some((10, 3)),
        "expected a value for `children`",
    ),
    (
        "coin3d+coin/models/io/incorrect/bug199-error-1.wrl",
        Some((4, 11)),
        "unterminated string",
    ),
    (
        "coin3d+coin/models/io/incorrect/bug199-error-2.wrl",
        Some((4, 11)),
        "unterminated string",
    ),
    (
        "coin3d+coin/models/io/incorrect/bug199-error-3.wrl",
        Some((4, 11)),
        "unterminated string",
    ),
    (
        "create3000+titania/Library/Tests/Errors/error.wrl",
        Some((4, 12)),
        "expected a value for `asd`",
    ),
    (
        "mufti11+white_dune/warbird/routes.wrl",
        Some((1, 1)),
        "missing header",
    ),
    (
        "latheefth+FreeWRL/freewrl/tests/H-Anim/sarge.wrl",
        None,
        "corrupt gzip",
    ),
];

/// What became of one file: its problems when it parsed, or its error as `line:col: message`.
fn read(root: &std::path::Path, path: &str, bytes: &mut usize) -> Result<Vec<String>, String> {
    let raw = std::fs::read(root.join(path)).expect("corpus file is readable");
    let text = decode(&raw, &Options::default())
        .map_err(|e| format!("0:0: {e}"))?
        .text;
    match parse(&text) {
        Ok(doc) => {
            *bytes += text.len();
            Ok(check_document(path, &text, &doc))
        }
        Err(e) => {
            let (line, col) = line_col(&text, e.span.start);
            Err(format!("{line}:{col}: {e}"))
        }
    }
}

#[test]
fn corpus_parses_round_trips_and_formats_idempotently() {
    let Some(root) = common::corpus() else { return };
    let (mut good, mut rejected, mut semantic, mut bytes) = (0, 0, 0, 0usize);
    let mut failures = Vec::new();
    for row in common::expectations(&root) {
        let syntax_error = SYNTAX_ERRORS.iter().find(|(p, _, _)| *p == row.path);
        match (
            row.expect.as_str(),
            read(&root, &row.path, &mut bytes),
            syntax_error,
        ) {
            ("invalid", Err(error), Some((_, pos, message))) => {
                let at = pos.map(|(l, c)| format!("{l}:{c}: "));
                if !error.contains(message) || at.is_some_and(|at| !error.starts_with(&at)) {
                    failures.push(format!(
                        "{}: wrong error `{error}`, want {pos:?} `{message}`",
                        row.path
                    ));
                }
                rejected += 1;
            }
            ("invalid", Ok(_), Some(_)) => {
                failures.push(format!("{}: accepted, but its syntax is invalid", row.path))
            }
            ("invalid", Ok(problems), None) => {
                failures.extend(problems);
                semantic += 1;
            }
            (_, Ok(problems), _) => {
                failures.extend(problems);
                good += 1;
            }
            (expect, Err(error), _) => failures.push(format!("{} ({expect}): {error}", row.path)),
        }
    }
    common::report(&format!(
        "corpus: {good} files parsed, round-tripped and formatted idempotently ({:.1} MB); \
         {rejected} syntactically invalid files rejected at the right place; \
         {semantic} invalid files parse (their faults are semantic: the resolver's job)",
        bytes as f64 / 1e6
    ));
    assert!(
        failures.is_empty(),
        "{} corpus failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert!(good > 400, "too few corpus files checked: {good}");
    assert_eq!(
        rejected,
        SYNTAX_ERRORS.len(),
        "every listed syntax error is in the corpus"
    );
}

/// The round trip, idempotence and equivalence checks for one parsed file.
fn check_document(path: &str, text: &str, doc: &vrml_parser::Document) -> Vec<String> {
    let mut problems = Vec::new();
    if doc.to_string() != text {
        problems.push(format!(
            "{path}: lossless print differs:\n{}",
            common::diff(text, &doc.to_string())
        ));
    }
    let pretty = canonical(doc);
    match parse(&pretty) {
        Err(e) => problems.push(format!(
            "{path}: canonical output does not parse: {}",
            e.render((path, &pretty))
        )),
        Ok(again) => {
            let twice = canonical(&again);
            if twice != pretty {
                problems.push(format!(
                    "{path}: canonical printing is not idempotent:\n{}",
                    common::diff(&pretty, &twice)
                ));
            }
            if common::significant_tokens(text) != common::significant_tokens(&pretty) {
                problems.push(format!(
                    "{path}: canonical output changed significant tokens"
                ));
            }
        }
    }
    problems
}
