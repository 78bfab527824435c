//! The parser's one error type and its warnings (rendered by `render.rs`, which the runtime
//! reuses for its own diagnostics).

use crate::Span;
use crate::code::Code;
use crate::render::{Severity, render};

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
    /// A declaration names a type that is neither one of the 20 field types nor an X3D one.
    #[error(
        "unknown field type `{0}` (neither one of VRML97's SFBool ... MFVec3f nor an X3D type)"
    )]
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
        "invalid UTF-8 at line {line}, byte {byte} (files with Latin-1 or Shift-JIS text are read with `Options::non_utf8` set to keep, decode or replace the bytes)"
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

    /// `path:line:col: error: message`, the source line and a caret under the span. `file`
    /// is the file's name and text, in the order of the runtime's `Diagnostic::render`.
    pub fn render(&self, file: (&str, &str)) -> String {
        render(
            file,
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
    /// What kind of deviation.
    pub code: Code,
    /// What was accepted and why it is questionable.
    pub message: String,
    /// Where.
    pub span: Span,
}

impl Warning {
    /// `path:line:col: warning: message` and the source line. `file` is the file's name and
    /// text, as for [`ParseError::render`].
    pub fn render(&self, file: (&str, &str)) -> String {
        render(file, Severity::Warning, &self.message, self.span, &[])
    }
}
