//! `wrl set FILE NAME.field=VALUE... [-o OUT | --in-place]`: set fields of DEF'd nodes and
//! change nothing else in the file.
//!
//! Each NAME is looked up in the file's top-level scope (the DEF that binds it at the end of the
//! file, as `Scene::find_def`); the edits are made with `vrml_parser::Edits`, so every byte
//! outside the changed values (and the added lines) stays. The edited text is then resolved:
//! the value's type and count, the field's existence (built-in, PROTO and EXTERNPROTO
//! interfaces, Script declarations) and everything else the resolver checks. An error that the
//! file did not have before stops the command with exit 1, and nothing is written.

use crate::io::Output;
use crate::report::{ReportArgs, Reporter};
use crate::resolve::{ResolveArgs, resolve};
use crate::{Outcome, io};
use std::collections::HashMap;
use vrml_parser::{Document, Edits, Options, Severity, Splice};
use vrml_runtime::{Diagnostic, SourceId};

/// Arguments of `wrl set`.
#[derive(clap::Args)]
pub struct Args {
    /// The file to edit (`-` reads standard input).
    file: String,
    /// What to set: NAME is a DEF name of the file's top level, VALUE a field value in VRML
    /// syntax (`T.translation='1 2 3'`, `M.diffuseColor='1 0 0'`, `W.info='["a" "b"]'`,
    /// `S.geometry='Box { size 1 2 3 }'`).
    #[arg(required = true, value_name = "NAME.field=VALUE")]
    assignments: Vec<String>,
    /// Where to write (default: standard output), atomically; `.gz` / `.wrz` (any case) are
    /// gzip-compressed.
    #[arg(short, long, value_name = "OUT", conflicts_with = "in_place")]
    output: Option<String>,
    /// Replace FILE itself, atomically (a gzip file stays gzip).
    #[arg(long)]
    in_place: bool,
    #[command(flatten)]
    resolve: ResolveArgs,
}

/// One `NAME.field=VALUE`.
struct Assignment<'a> {
    /// The argument as given.
    text: &'a str,
    name: &'a str,
    field: &'a str,
    value: &'a str,
}

/// Set the fields, check the result, write it.
pub fn run(args: &Args) -> Outcome {
    if args.in_place && args.file == "-" {
        eprintln!("wrl: --in-place needs a file, not standard input");
        return Outcome::Failed;
    }
    let assignments = match assignments(&args.assignments) {
        Ok(assignments) => assignments,
        Err(message) => {
            eprintln!("wrl: {message}");
            return Outcome::Failed;
        }
    };
    // No `--lossy` nor `--encoding`: what is not UTF-8 is kept and written back as it was.
    let options = Options::default();
    let mut reporter = Reporter::new(&ReportArgs::default());
    let input = match io::read(&args.file, &options, &mut reporter) {
        Ok(input) => input,
        Err(outcome) => return outcome,
    };
    let document = match input.parse(&options, &mut reporter) {
        Ok((document, _)) => document,
        Err(outcome) => return outcome,
    };
    if let Some(warning) = input.warning() {
        reporter.report(
            (&input.name, &input.text),
            &[],
            [&Diagnostic::from(&warning)],
        );
    }
    let (text, splices) = match edit(&input, &document, &assignments) {
        Ok(edited) => edited,
        Err(outcome) => return outcome,
    };
    if let Err(outcome) = check(&input, &document, &text, &splices, args, &mut reporter) {
        return outcome;
    }
    let written = if args.in_place {
        if text == input.text {
            // Nothing to change: the file stays as it is, times included.
            return Outcome::Clean;
        }
        // In place: compressed if it was.
        Output {
            gzip: input.gzip,
            ..input.output(Some(&args.file))
        }
        .write(&text)
    } else {
        input.output(args.output.as_deref()).write(&text)
    };
    match written {
        Ok(()) => Outcome::Clean,
        Err(outcome) => outcome,
    }
}

/// Split each argument at its first `=` and the name at its first `.` (a DEF name has no `.`).
fn assignments(args: &[String]) -> Result<Vec<Assignment<'_>>, String> {
    let mut out: Vec<Assignment> = Vec::new();
    for text in args {
        let parsed = text.split_once('=').and_then(|(target, value)| {
            let (name, field) = target.split_once('.')?;
            (!name.is_empty() && !field.is_empty()).then_some(Assignment {
                text,
                name,
                field,
                value,
            })
        });
        let Some(assignment) = parsed else {
            return Err(format!(
                "`{text}` is not NAME.field=VALUE (e.g. T.translation='1 2 3')"
            ));
        };
        if let Some(earlier) = out
            .iter()
            .find(|a| a.name == assignment.name && a.field == assignment.field)
        {
            return Err(format!(
                "`{}.{}` is set twice (`{}` and `{text}`)",
                assignment.name, assignment.field, earlier.text
            ));
        }
        out.push(assignment);
    }
    Ok(out)
}

/// The edited text and its splices, or the errors printed.
fn edit(
    input: &io::Input,
    document: &Document<'_>,
    assignments: &[Assignment<'_>],
) -> Result<(String, Vec<Splice>), Outcome> {
    let defs = document.defs();
    let top = document.top_level_defs();
    let mut edits = Edits::new(document);
    let mut failed = false;
    for a in assignments {
        let Some(def) = top.get(a.name) else {
            failed = true;
            unknown_def(input, &defs, a);
            continue;
        };
        if let Err(e) = edits.set_field(def.node, a.field, a.value) {
            failed = true;
            match (&e, e.span()) {
                (vrml_parser::EditError::Value(error), _) => {
                    eprintln!("wrl: {}: VALUE is not one VRML field value", a.text);
                    eprint!("{}", error.render(("VALUE", a.value)));
                }
                (_, Some(span)) => {
                    let message = format!("cannot set `{}.{}`: {e}", a.name, a.field);
                    eprint!("{}", render(&input.text, &input.name, &message, span));
                }
                (_, None) => eprintln!("wrl: {}: {e}", a.text),
            }
        }
    }
    if failed {
        eprintln!("wrl: {}: nothing written", input.name);
        return Err(Outcome::Errors);
    }
    Ok((edits.apply(), edits.splices()))
}

/// Report a NAME that the file's top level does not bind: DEF'd only in a PROTO, or not at all.
fn unknown_def(input: &io::Input, defs: &[vrml_parser::Def<'_, '_>], a: &Assignment<'_>) {
    if let Some(def) = defs.iter().find(|d| d.name.text == a.name) {
        let proto = def.proto.map_or("", |p| p.name.text);
        let message = format!(
            "`{}` is DEF'd only inside PROTO `{proto}`, a scope of its own (4.6.2): `wrl set` sets fields of DEF names of the file's top level (set the PROTO's interface default, or a field of a DEF'd instance)",
            a.name
        );
        eprint!(
            "{}",
            render(&input.text, &input.name, &message, def.name.span())
        );
        return;
    }
    let top: Vec<&str> = defs
        .iter()
        .filter(|d| d.proto.is_none())
        .map(|d| d.name.text)
        .collect();
    let hint = vrml_runtime::did_you_mean(a.name, top.iter().copied());
    eprintln!(
        "{}: error: no DEF `{}` at the top level of the file{hint}",
        input.name, a.name
    );
}

fn render(text: &str, name: &str, message: &str, span: vrml_parser::Span) -> String {
    vrml_parser::render((name, text), Severity::Error, message, span, &[])
}

/// Resolve the edited text; print what it has that the file did not (errors, warnings).
/// `Err` when there is a new error.
fn check(
    input: &io::Input,
    document: &Document<'_>,
    text: &str,
    splices: &[Splice],
    args: &Args,
    reporter: &mut Reporter,
) -> Result<(), Outcome> {
    let edited_input = io::Input {
        name: input.name.clone(),
        text: text.to_string(),
        ..*input
    };
    let options = Options::default();
    let edited = match vrml_parser::parse(text) {
        Ok(edited) => edited,
        Err(e) => {
            // Edits keep the syntax by construction; this is a bug, and nothing is written.
            eprintln!("wrl: internal error: the edited text does not parse ({e}); nothing written");
            return Err(Outcome::Errors);
        }
    };
    let (errors, warnings, sources) = match resolve(&edited_input, &edited, &args.resolve, &options)
    {
        Ok(resolved) => (Vec::new(), resolved.warnings, resolved.sources),
        Err(e) => (e.errors, e.warnings, e.sources),
    };
    if errors.is_empty() && warnings.is_empty() {
        return Ok(());
    }
    // What the file had before the edit is not the edit's doing.
    let before = match resolve(input, document, &args.resolve, &options) {
        Ok(resolved) => resolved.warnings,
        Err(e) => e.errors.into_iter().chain(e.warnings).collect(),
    };
    let old = known(&before, splices);
    let fresh = |list: &[Diagnostic]| -> Vec<Diagnostic> {
        let mut old = old.clone();
        list.iter()
            .filter(|d| match old.get_mut(&key(d, d.location.span.start)) {
                Some(n) if *n > 0 => {
                    *n -= 1;
                    false
                }
                _ => true,
            })
            .cloned()
            .collect()
    };
    let (new_errors, new_warnings) = (fresh(&errors), fresh(&warnings));
    let shown = format!("{} (as edited)", input.name);
    let main = (shown.as_str(), edited_input.text.as_str());
    reporter.report(main, &sources, &new_warnings);
    if new_errors.is_empty() {
        if !errors.is_empty() {
            eprintln!(
                "wrl: {}: note: the file has {} error(s) of its own, not from this edit (`wrl check` shows them)",
                input.name,
                errors.len()
            );
        }
        return Ok(());
    }
    reporter.report(main, &sources, &new_errors);
    eprintln!(
        "wrl: {}: nothing written: the edit makes {} new error(s)",
        input.name,
        new_errors.len()
    );
    Err(Outcome::Errors)
}

/// A diagnostic's identity across the edit: severity, message, and place (in the edited text).
type Key = (bool, String, SourceId, usize);

fn key(d: &Diagnostic, start: usize) -> Key {
    (d.is_error(), d.message.clone(), d.location.source, start)
}

/// The diagnostics of the file before the edit, each counted under its place in the edited
/// text; those about bytes the edit changed are left out (they were about the old value).
fn known(before: &[Diagnostic], splices: &[Splice]) -> HashMap<Key, usize> {
    let mut known = HashMap::new();
    for d in before {
        let start = d.location.span.start;
        let moved = if d.location.source != SourceId(0) {
            Some(start)
        } else {
            shift(start, splices)
        };
        if let Some(start) = moved {
            *known.entry(key(d, start)).or_insert(0) += 1;
        }
    }
    known
}

/// Where byte `offset` of the source is in the edited text, or `None` when the edit replaced it.
fn shift(offset: usize, splices: &[Splice]) -> Option<usize> {
    let mut delta: isize = 0;
    for s in splices {
        if s.span.start <= offset && offset < s.span.end {
            return None;
        }
        // An insertion at `offset` puts its text before that byte.
        if s.span.end <= offset {
            delta += s.text.len() as isize - (s.span.end - s.span.start) as isize;
        }
    }
    Some(offset.saturating_add_signed(delta))
}
