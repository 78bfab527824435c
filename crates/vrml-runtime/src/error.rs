//! Diagnostics of the resolver: the crate's one error type and its warnings.

use crate::scene::{Location, SourceId};
use vrml_parser::{Label, Severity};

/// One error or warning, at a place, with secondary places ("DEF here", "declared here").
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// Error or warning.
    pub severity: Severity,
    /// One line: what was expected and what was found.
    pub message: String,
    /// Where.
    pub location: Location,
    /// Other places that matter.
    pub labels: Vec<(Location, String)>,
}

/// A file the EXTERNPROTO loader read: what diagnostics in it are rendered against.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Source {
    /// The name shown in messages (the path as the loader resolved it).
    pub name: String,
    /// Its text.
    pub text: String,
}

impl Diagnostic {
    /// `path:line:col: error: message`, the source line and a caret, then each label. `main` is
    /// the resolved file's name and text; `loaded` the files the loader read.
    pub fn render(&self, main: (&str, &str), loaded: &[Source]) -> String {
        let source = |id: SourceId| match id.0 {
            0 => Some(main),
            n => loaded
                .get(n as usize - 1)
                .map(|s| (s.name.as_str(), s.text.as_str())),
        };
        let Some((name, text)) = source(self.location.source) else {
            return format!("error: {}\n", self.message);
        };
        let (same, other): (Vec<_>, Vec<_>) = self
            .labels
            .iter()
            .partition(|(l, _)| l.source == self.location.source);
        let labels: Vec<Label> = same
            .into_iter()
            .map(|(l, m)| Label {
                span: l.span,
                message: m.clone(),
            })
            .collect();
        let mut out = vrml_parser::render(
            text,
            name,
            self.severity,
            &self.message,
            self.location.span,
            &labels,
        );
        for (l, m) in other {
            if let Some((n, t)) = source(l.source) {
                let (line, col) = vrml_parser::line_col(t, l.span.start);
                out.push_str(&format!("  --> {n}:{line}:{col}: {m}\n"));
            }
        }
        out
    }

    /// Whether this is an error.
    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

/// Why a scene could not be resolved: every error found in one pass (not just the first), the
/// warnings found with them, and the loaded files they may point into.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{} error(s); the first: {}", errors.len(), errors.first().map_or("", |e| e.message.as_str()))]
pub struct ResolveError {
    /// The errors, in file order.
    pub errors: Vec<Diagnostic>,
    /// The warnings.
    pub warnings: Vec<Diagnostic>,
    /// Files the EXTERNPROTO loader read.
    pub sources: Vec<Source>,
}
