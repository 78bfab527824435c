//! The parser's one error type, its warnings, and the rustc-style renderer that the runtime
//! reuses for its own diagnostics.

use crate::Span;
use std::fmt::Write as _;

/// Why a file could not be parsed. `Display` gives one line; [`ParseError::render`] adds the place.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ErrorKind {
    /// The next token is not one the grammar allows here.
    #[error("expected {expected}, found {found}")]
    Expected {
        /// What the grammar allows, e.g. "a field name or `}`".
        expected: String,
        /// What is there, e.g. "`]`" or "end of file".
        found: String,
    },
    /// A `"` without its closing quote; reported where the string starts.
    #[error("unterminated string: no closing `\"` before the end of the file")]
    UnterminatedString,
    /// A number that is not a VRML97 `float` or `int32` (A.4).
    #[error("invalid number `{0}`")]
    InvalidNumber(String),
    /// A reserved word (4.3.1) where a name is needed.
    #[error("`{0}` is a reserved word and cannot be used as a name")]
    ReservedWord(String),
    /// A declaration names a type that is not one of the 20 field types.
    #[error("unknown field type `{0}` (VRML97 has SFBool ... MFVec3f; no X3D types)")]
    UnknownFieldType(String),
    /// The file is not VRML97: no header, or a VRML 1.0 / X3D header.
    #[error("{0}")]
    NotVrml97(String),
    /// Nodes or values nested deeper than [`crate::Options::max_depth`].
    #[error("nesting deeper than {0} levels (Options::max_depth)")]
    TooDeep(usize),
    /// The input, its decompressed form, a name or a string is larger than its limit.
    #[error("{what} is larger than the limit of {limit} bytes ({option})")]
    TooLarge {
        /// How many bytes there were (at least: inflating stops just past the limit).
        size: u64,
        /// The limit.
        limit: u64,
        /// What is too large ("the input", "a name").
        what: &'static str,
        /// Which option sets the limit.
        option: &'static str,
    },
    /// The bytes are not UTF-8. VRML97's classic encoding is UTF-8 (4.2.2).
    #[error(
        "invalid UTF-8 at line {line}, byte {byte} (files with Latin-1 or Shift-JIS text can be read with `Options::lossy_utf8`)"
    )]
    InvalidUtf8 {
        /// 1-based line of the first bad byte.
        line: usize,
        /// 0-based offset of the first bad byte in the (decompressed) input.
        byte: usize,
    },
    /// A gzip stream that could not be inflated.
    #[error("corrupt gzip data: {0}")]
    Gzip(String),
}

/// A secondary place that matters for an error ("DEF here").
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Label {
    /// Where.
    pub span: Span,
    /// What it is.
    pub message: String,
}

/// A parse error: what went wrong and where.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{kind}")]
pub struct ParseError {
    /// What went wrong.
    pub kind: ErrorKind,
    /// Where, as a byte range of the source.
    pub span: Span,
    /// Other places worth showing.
    pub labels: Vec<Label>,
}

impl ParseError {
    pub(crate) fn new(kind: ErrorKind, span: Span) -> ParseError {
        ParseError {
            kind,
            span,
            labels: Vec::new(),
        }
    }

    /// [`ErrorKind::TooLarge`]: `what` has `size` bytes, over the `limit` that `option` sets.
    pub(crate) fn too_large(
        size: u64,
        limit: u64,
        what: &'static str,
        option: &'static str,
        span: Span,
    ) -> ParseError {
        let kind = ErrorKind::TooLarge {
            size,
            limit,
            what,
            option,
        };
        ParseError::new(kind, span)
    }

    /// `path:line:col: error: message`, the source line and a caret under the span.
    pub fn render(&self, source: &str, path: &str) -> String {
        render(
            source,
            path,
            Severity::Error,
            &self.kind.to_string(),
            self.span,
            &self.labels,
        )
    }
}

/// A harmless deviation from the spec that the parser accepted (real files do these things).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Warning {
    /// What was accepted and why it is questionable.
    pub message: String,
    /// Where.
    pub span: Span,
}

impl Warning {
    /// `path:line:col: warning: message` and the source line.
    pub fn render(&self, source: &str, path: &str) -> String {
        render(
            source,
            path,
            Severity::Warning,
            &self.message,
            self.span,
            &[],
        )
    }
}

/// How serious a rendered diagnostic is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// The file is rejected.
    Error,
    /// The file is accepted.
    Warning,
}

/// 1-based line and column (in characters) of byte `offset`. A line ends at LF, CR or CRLF
/// (4.2.2 allows CR alone, and real files use it).
pub fn line_col(source: &str, offset: usize) -> (usize, usize) {
    let offset = floor_char_boundary(source, offset.min(source.len()));
    let before = &source.as_bytes()[..offset];
    let mut line = 1;
    let mut line_start = 0;
    let mut i = 0;
    while i < before.len() {
        match before[i] {
            b'\n' => {
                line += 1;
                line_start = i + 1;
            }
            b'\r' if before.get(i + 1) != Some(&b'\n') => {
                line += 1;
                line_start = i + 1;
            }
            _ => {}
        }
        i += 1;
    }
    let col = source[line_start..offset].chars().count() + 1;
    (line, col)
}

fn floor_char_boundary(s: &str, mut i: usize) -> usize {
    while !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// The text of the line holding byte `offset`, and the byte offset where it starts.
fn line_at(source: &str, offset: usize) -> (&str, usize) {
    let offset = floor_char_boundary(source, offset.min(source.len()));
    let start = source[..offset].rfind(['\n', '\r']).map_or(0, |i| i + 1);
    let end = source[offset..]
        .find(['\n', '\r'])
        .map_or(source.len(), |i| offset + i);
    (&source[start..end], start)
}

/// Render a diagnostic the way rustc does: a `path:line:col: severity: message` line, then the
/// source line with carets under the span, then each label the same way.
pub fn render(
    source: &str,
    path: &str,
    severity: Severity,
    message: &str,
    span: Span,
    labels: &[Label],
) -> String {
    let (line, col) = line_col(source, span.start);
    let word = match severity {
        Severity::Error => "error",
        Severity::Warning => "warning",
    };
    let mut out = format!("{path}:{line}:{col}: {word}: {message}\n");
    snippet(&mut out, source, span, "");
    for label in labels {
        let (l, c) = line_col(source, label.span.start);
        let _ = writeln!(out, "  --> {path}:{l}:{c}: {}", label.message);
        snippet(&mut out, source, label.span, &label.message);
    }
    out
}

/// Longest source line shown; longer lines (minified files) are cut around the caret.
const MAX_SNIPPET: usize = 120;

fn snippet(out: &mut String, source: &str, span: Span, note: &str) {
    let (text, start) = line_at(source, span.start);
    let (line, _) = line_col(source, span.start);
    let col = source[start..floor_char_boundary(source, span.start.min(source.len()))]
        .chars()
        .count();
    let chars: Vec<char> = text.chars().collect();
    let from = col.saturating_sub(MAX_SNIPPET / 2).min(chars.len());
    let to = (from + MAX_SNIPPET).min(chars.len());
    let shown: String = chars[from..to]
        .iter()
        .map(|&c| if c == '\t' { ' ' } else { c })
        .collect();
    let span_chars = source
        .get(span.start..span.end.min(start + text.len()).max(span.start))
        .map_or(1, |s| s.chars().count().max(1));
    let width = line.to_string().len();
    let _ = writeln!(out, "{:width$} |", "");
    let _ = writeln!(out, "{line:width$} | {shown}");
    let carets = "^".repeat(span_chars.min(to.saturating_sub(col).max(1)));
    let pad = " ".repeat(col - from);
    if note.is_empty() {
        let _ = writeln!(out, "{:width$} | {pad}{carets}", "");
    } else {
        let _ = writeln!(out, "{:width$} | {pad}{carets} {note}", "");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_col_counts_lf_cr_and_crlf() {
        let s = "a\nb\r\nc\rd";
        assert_eq!(line_col(s, 0), (1, 1));
        assert_eq!(line_col(s, 2), (2, 1));
        assert_eq!(line_col(s, 5), (3, 1));
        assert_eq!(line_col(s, 7), (4, 1));
    }

    #[test]
    fn columns_count_characters_not_bytes() {
        assert_eq!(line_col("é x", 3), (1, 3));
    }

    #[test]
    fn render_points_at_the_span() {
        let src = "#VRML V2.0 utf8\nShape { geometry }\n";
        let e = ParseError::new(
            ErrorKind::Expected {
                expected: "a field value".into(),
                found: "`}`".into(),
            },
            Span::new(33, 34),
        );
        let r = e.render(src, "a.wrl");
        assert!(
            r.starts_with("a.wrl:2:18: error: expected a field value, found `}`\n"),
            "{r}"
        );
        assert!(r.contains("2 | Shape { geometry }\n"), "{r}");
        assert!(r.contains("  |                  ^\n"), "{r}");
    }
}
