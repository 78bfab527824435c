//! Showing diagnostics: rustc-style on standard error, or one JSON object per line on
//! standard output (`--message-format json`); repeats of one kind (code) capped.
//!
//! Every diagnostic, from decoding, the parser or the resolver, is a [`Diagnostic`] rendered
//! against [`SourceFile`]s built once per file, so a run costs time linear in what it shows.
//! A file with 500,000 repeats of one mistake shows the first [`SHOWN_PER_KIND`] and then one
//! line "and 499,990 more like this"; `--all-diagnostics` shows every one.

use crate::Outcome;
use std::borrow::Cow;
use std::collections::HashMap;
use std::io::Write;
use vrml_parser::{ParseError, SourceFile, shown};
use vrml_runtime::{Diagnostic, ResolveError, Source};

/// How many diagnostics of one kind are shown per file, unless `--all-diagnostics`.
pub const SHOWN_PER_KIND: usize = 10;

/// How diagnostics are shown.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct ReportArgs {
    /// Show every diagnostic. By default the first 10 of each kind (code) are shown for each
    /// file, then how many more there are.
    #[arg(long)]
    pub all_diagnostics: bool,
    /// `human`: rustc-style on standard error; `json`: one JSON object per line on standard
    /// output (file, line, column, end_line, end_column, severity, code, message, labels,
    /// help), for editors and CI.
    #[arg(long, value_enum, default_value_t = MessageFormat::Human, value_name = "FORMAT")]
    pub message_format: MessageFormat,
}

/// `--message-format`.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MessageFormat {
    /// rustc-style text with the source line and a caret, on standard error.
    #[default]
    Human,
    /// One JSON object per line, on standard output.
    Json,
}

/// Shows diagnostics as [`ReportArgs`] say.
pub struct Reporter {
    all: bool,
    format: MessageFormat,
}

impl Reporter {
    /// A reporter for these flags.
    pub fn new(args: &ReportArgs) -> Reporter {
        Reporter {
            all: args.all_diagnostics,
            format: args.message_format,
        }
    }

    /// Whether diagnostics go out as JSON (then summaries meant for people are not printed).
    pub fn json(&self) -> bool {
        self.format == MessageFormat::Json
    }

    /// Show the diagnostics of the file `main` (name and text) and of the files the loader
    /// read for it, in the order given.
    pub fn report<'d>(
        &mut self,
        main: (&str, &str),
        sources: &[Source],
        diagnostics: impl IntoIterator<Item = &'d Diagnostic>,
    ) {
        let files = vrml_runtime::source_files(main, sources);
        self.show(&files, diagnostics);
    }

    /// Show why the scene did not resolve (after the parser's warnings, `found`): the
    /// outcome of a command that stops there.
    pub fn unresolved(
        &mut self,
        main: (&str, &str),
        found: &[Diagnostic],
        e: &ResolveError,
    ) -> Outcome {
        let all = found.iter().chain(&e.errors).chain(&e.warnings);
        self.report(main, &e.sources, all);
        Outcome::Errors
    }

    /// Show a parse or decoding error of the file `name` with text `text`.
    pub fn parse_error(&mut self, name: &str, text: &str, e: &ParseError) {
        let files = [SourceFile::new(name, text)];
        self.show(&files, [&Diagnostic::from(e)]);
    }

    fn show<'d>(
        &mut self,
        files: &[SourceFile],
        diagnostics: impl IntoIterator<Item = &'d Diagnostic>,
    ) {
        let mut out: Box<dyn Write> = match self.format {
            MessageFormat::Human => Box::new(std::io::BufWriter::new(std::io::stderr().lock())),
            MessageFormat::Json => Box::new(std::io::BufWriter::new(std::io::stdout().lock())),
        };
        // Per kind: how many were seen; the kinds in the order they were first seen.
        let mut kinds: HashMap<Kind, usize> = HashMap::new();
        let mut order = Vec::new();
        // Repeats usually come in a row: the kind of the last one, and its count so far.
        let mut last: Option<(Kind, usize)> = None;
        for d in diagnostics {
            if !self.all {
                let kind = Kind(d);
                let seen = match last {
                    Some((k, n)) if k == kind => n + 1,
                    _ => {
                        if let Some((k, n)) = last {
                            kinds.insert(k, n);
                        }
                        let n = kinds.get(&kind).copied().unwrap_or_else(|| {
                            order.push(d);
                            0
                        });
                        n + 1
                    }
                };
                last = Some((kind, seen));
                if seen > SHOWN_PER_KIND {
                    continue;
                }
            }
            let text = match self.format {
                MessageFormat::Human => d.render_in(files),
                MessageFormat::Json => json(d, files),
            };
            // The output closed: nothing more to say.
            if out.write_all(text.as_bytes()).is_err() {
                return;
            }
        }
        if let Some((k, n)) = last {
            kinds.insert(k, n);
        }
        let name = files.first().map_or("", |f| f.name);
        for d in order {
            let (count, message) = (kinds[&Kind(d)], &d.message);
            if count <= SHOWN_PER_KIND {
                continue;
            }
            let more = count - SHOWN_PER_KIND;
            let _ = match self.format {
                MessageFormat::Human => writeln!(
                    out,
                    "{name}: and {} more like this: {message} (`--all-diagnostics` shows them)",
                    thousands(more)
                ),
                MessageFormat::Json => writeln!(
                    out,
                    "{}",
                    serde_json::json!({
                        "file": name,
                        "severity": "note",
                        "code": d.code.as_str(),
                        "message": format!("and {} more like this (`--all-diagnostics` shows them)", thousands(more)),
                        "count": more,
                    })
                ),
            };
        }
        let _ = out.flush();
    }
}

/// What makes two diagnostics "of one kind": the severity and the code (`unknown-node`,
/// whatever the node type).
#[derive(Clone, Copy)]
struct Kind<'d>(&'d Diagnostic);

impl PartialEq for Kind<'_> {
    fn eq(&self, other: &Self) -> bool {
        (self.0.severity, self.0.code) == (other.0.severity, other.0.code)
    }
}

impl Eq for Kind<'_> {}

impl std::hash::Hash for Kind<'_> {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        (self.0.severity, self.0.code).hash(state);
    }
}

/// A place as JSON reports it: the file, and 1-based line and column (in characters) of the
/// first byte and of the byte after the last.
#[derive(serde::Serialize)]
struct Place<'a> {
    file: &'a str,
    line: usize,
    column: usize,
    end_line: usize,
    end_column: usize,
}

fn place<'a>(files: &'a [SourceFile], location: &vrml_runtime::Location) -> Place<'a> {
    match files.get(location.source.0 as usize) {
        Some(file) => {
            let (line, column) = file.line_col(location.span.start);
            let (end_line, end_column) = file.line_col(location.span.end);
            Place {
                file: file.name,
                line,
                column,
                end_line,
                end_column,
            }
        }
        None => Place {
            file: "",
            line: 0,
            column: 0,
            end_line: 0,
            end_column: 0,
        },
    }
}

#[derive(serde::Serialize)]
struct JsonLabel<'a> {
    #[serde(flatten)]
    place: Place<'a>,
    message: Cow<'a, str>,
}

#[derive(serde::Serialize)]
struct JsonDiagnostic<'a> {
    #[serde(flatten)]
    place: Place<'a>,
    severity: &'static str,
    code: &'static str,
    message: Cow<'a, str>,
    labels: Vec<JsonLabel<'a>>,
    help: Option<Cow<'a, str>>,
}

/// One diagnostic as one line of JSON. `help` is the "did you mean" of the message, if any.
fn json(d: &Diagnostic, files: &[SourceFile]) -> String {
    let help = d
        .message
        .rfind(" (did you mean `")
        .filter(|_| d.message.ends_with("?)"))
        .map(|at| shown(&d.message[at + 2..d.message.len() - 1]));
    let labels = d
        .labels
        .iter()
        .map(|(location, message)| JsonLabel {
            place: place(files, location),
            message: shown(message),
        })
        .collect();
    let diagnostic = JsonDiagnostic {
        place: place(files, &d.location),
        severity: d.severity.word(),
        code: d.code.as_str(),
        message: shown(&d.message),
        labels,
        help,
    };
    let mut line = serde_json::to_string(&diagnostic).expect("a diagnostic serializes");
    line.push('\n');
    line
}

/// `499990` as `499,990`.
pub fn thousands(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thousands_are_separated() {
        assert_eq!(thousands(0), "0");
        assert_eq!(thousands(999), "999");
        assert_eq!(thousands(1000), "1,000");
        assert_eq!(thousands(499_990), "499,990");
        assert_eq!(thousands(12_345_678), "12,345,678");
    }
}
