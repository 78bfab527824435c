//! Rendering diagnostics the way rustc does, in time proportional to what is shown.
//!
//! A [`SourceFile`] indexes its text once (where each line starts, and how many characters come
//! before every 4 KiB mark), so the line and column of any byte cost a binary search and a count
//! of at most 4 KiB, however many diagnostics a file has and however long its lines are. A long
//! line (a minified file, 500,000 fields on one line) is shown as a window of at most
//! [`MAX_SNIPPET`] characters around the caret. Both were quadratic before: every diagnostic
//! counted lines from the start of the file and collected its whole line.

use crate::Span;
use crate::decode::kept_byte;
use crate::error::Label;
use std::cell::OnceCell;
use std::fmt::Write as _;

/// How serious a rendered diagnostic is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Severity {
    /// The file is rejected.
    Error,
    /// The file is accepted.
    Warning,
}

impl Severity {
    /// `error` or `warning`, as rendered.
    pub fn word(self) -> &'static str {
        match self {
            Severity::Error => "error",
            Severity::Warning => "warning",
        }
    }
}

/// Longest stretch of a source line shown; longer lines are cut around the caret, with `…`
/// where they are cut.
pub const MAX_SNIPPET: usize = 120;

/// Bytes between two character counts kept by the index.
const MARK: usize = 4096;

/// A source text prepared for rendering diagnostics: its name, its text and, built on first
/// use, an index of its lines.
///
/// ```
/// use vrml_parser::{SourceFile, Severity, Span};
/// let file = SourceFile::new("a.wrl", "#VRML V2.0 utf8\nGroup { bogus 1 }\n");
/// assert_eq!(file.line_col(24), (2, 9));
/// let text = file.render(Severity::Error, "Group has no field `bogus`", Span::new(24, 29), &[]);
/// assert!(text.starts_with("a.wrl:2:9: error: Group has no field `bogus`\n"));
/// assert!(text.contains("2 | Group { bogus 1 }\n  |         ^^^^^\n"));
/// ```
pub struct SourceFile<'s> {
    /// The name shown in messages.
    pub name: &'s str,
    /// The text.
    pub text: &'s str,
    index: OnceCell<LineIndex>,
}

/// Where lines start, and the number of characters before every [`MARK`] bytes.
struct LineIndex {
    /// The byte offset where each line starts; line 1 starts at 0. A line ends at LF, CR or
    /// CRLF (4.2.2 allows CR alone, and real files use it).
    starts: Vec<usize>,
    /// `chars[k]`: characters in `text[..k * MARK]`, and last the characters of the whole text.
    chars: Vec<usize>,
}

impl LineIndex {
    fn new(text: &str) -> LineIndex {
        let bytes = text.as_bytes();
        let mut starts = vec![0];
        for at in memchr::memchr2_iter(b'\n', b'\r', bytes) {
            // The CR of a CRLF does not end a line: its LF does.
            if bytes[at] == b'\r' && bytes.get(at + 1) == Some(&b'\n') {
                continue;
            }
            starts.push(at + 1);
        }
        let mut chars = Vec::with_capacity(bytes.len() / MARK + 2);
        let mut count = 0;
        for chunk in bytes.chunks(MARK) {
            chars.push(count);
            count += char_starts(chunk);
        }
        chars.push(count);
        LineIndex { starts, chars }
    }

    /// Characters in `text[..offset]`; `offset` is on a character boundary.
    fn chars_before(&self, bytes: &[u8], offset: usize) -> usize {
        let mark = offset / MARK;
        self.chars[mark] + char_starts(&bytes[mark * MARK..offset])
    }

    /// The 0-based line holding byte `offset`.
    fn line(&self, offset: usize) -> usize {
        self.starts.partition_point(|&start| start <= offset) - 1
    }
}

/// Bytes that start a character (not UTF-8 continuation bytes): the characters in `bytes`.
fn char_starts(bytes: &[u8]) -> usize {
    bytes.iter().filter(|&&b| (b as i8) >= -0x40).count()
}

fn floor_char_boundary(s: &str, mut i: usize) -> usize {
    i = i.min(s.len());
    while !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

impl<'s> SourceFile<'s> {
    /// A file named `name` with text `text`; the index is built when first needed.
    pub fn new(name: &'s str, text: &'s str) -> SourceFile<'s> {
        SourceFile {
            name,
            text,
            index: OnceCell::new(),
        }
    }

    fn index(&self) -> &LineIndex {
        self.index.get_or_init(|| LineIndex::new(self.text))
    }

    /// 1-based line and column (in characters) of byte `offset`.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let offset = floor_char_boundary(self.text, offset);
        let line = self.index().line(offset);
        (line + 1, self.column(line, offset))
    }

    /// The 1-based column of `offset` (a character boundary) on 0-based `line`: counted from
    /// the line's start when it is near, from the index's marks on a long line.
    fn column(&self, line: usize, offset: usize) -> usize {
        let index = self.index();
        let (start, bytes) = (index.starts[line], self.text.as_bytes());
        let before = if offset - start <= 2 * MARK {
            char_starts(&bytes[start..offset])
        } else {
            index.chars_before(bytes, offset) - index.chars_before(bytes, start)
        };
        before + 1
    }

    /// The byte range of 0-based `line`, without its terminator.
    fn line_range(&self, line: usize) -> (usize, usize) {
        let index = self.index();
        let start = index.starts[line];
        let end = match index.starts.get(line + 1) {
            None => self.text.len(),
            Some(&next) => {
                let bytes = self.text.as_bytes();
                if next >= 2 && bytes[next - 1] == b'\n' && bytes[next - 2] == b'\r' {
                    next - 2
                } else {
                    next - 1
                }
            }
        };
        (start, end.max(start))
    }

    /// `path:line:col: severity: message`, then the source line with carets under the span,
    /// then each label the same way.
    pub fn render(
        &self,
        severity: Severity,
        message: &str,
        span: Span,
        labels: &[Label],
    ) -> String {
        let mut out = String::new();
        self.render_into(&mut out, severity, message, span, labels);
        out
    }

    /// [`SourceFile::render`] appended to `out`.
    pub fn render_into(
        &self,
        out: &mut String,
        severity: Severity,
        message: &str,
        span: Span,
        labels: &[Label],
    ) {
        let at = floor_char_boundary(self.text, span.start);
        let line = self.index().line(at);
        let _ = writeln!(
            out,
            "{}:{}:{}: {}: {}",
            self.name,
            line + 1,
            self.column(line, at),
            severity.word(),
            shown(message)
        );
        self.snippet(out, line, span, "");
        for label in labels {
            let at = floor_char_boundary(self.text, label.span.start);
            let l = self.index().line(at);
            let c = self.column(l, at);
            let message = shown(&label.message);
            let _ = writeln!(out, "  --> {}:{}:{c}: {message}", self.name, l + 1);
            self.snippet(out, l, label.span, &message);
        }
    }

    /// 0-based `line`, that of `span.start` (or a window of it), and carets under the span.
    fn snippet(&self, out: &mut String, line: usize, span: Span, note: &str) {
        let text = self.text;
        let at = floor_char_boundary(text, span.start);
        let (line_start, line_end) = self.line_range(line);
        let line = line + 1;
        // The window: the whole line when it fits, else MAX_SNIPPET characters with the caret
        // at most half of them in.
        let line_text = &text[line_start..line_end];
        let fits = line_text.len() <= MAX_SNIPPET || line_text.chars().nth(MAX_SNIPPET).is_none();
        let (from, to) = if fits {
            (line_start, line_end)
        } else {
            let mut from = at;
            for _ in 0..MAX_SNIPPET / 2 {
                match text[line_start..from].chars().next_back() {
                    Some(c) => from -= c.len_utf8(),
                    None => break,
                }
            }
            let to = text[from..line_end]
                .char_indices()
                .nth(MAX_SNIPPET)
                .map_or(line_end, |(i, _)| from + i);
            (from, to)
        };
        let (open, close) = (
            if from > line_start { "…" } else { "" },
            if to < line_end { "…" } else { "" },
        );
        let shown: String = shown(&text[from..to])
            .chars()
            .map(|c| if c == '\t' { ' ' } else { c })
            .collect();
        let pad = text[from..at.max(from)].chars().count() + usize::from(!open.is_empty());
        let span_end = floor_char_boundary(text, span.end).clamp(at, to.max(at));
        let carets = text[at..span_end].chars().count().max(1);
        let width = line.to_string().len();
        let _ = writeln!(out, "{:width$} |", "");
        let _ = writeln!(out, "{line:width$} | {open}{shown}{close}");
        let _ = write!(out, "{:width$} | {:pad$}{:^<carets$}", "", "", "");
        if note.is_empty() {
            out.push('\n');
        } else {
            let _ = writeln!(out, " {note}");
        }
    }
}

/// `text` as shown: a byte kept from a file that is not UTF-8 ([`crate::NonUtf8::Keep`]), a
/// private-use character, is shown as U+FFFD (in a name quoted by a message, too).
pub fn shown(text: &str) -> std::borrow::Cow<'_, str> {
    if !text.chars().any(|c| kept_byte(c).is_some()) {
        return text.into();
    }
    text.chars()
        .map(|c| {
            if kept_byte(c).is_some() {
                '\u{FFFD}'
            } else {
                c
            }
        })
        .collect::<String>()
        .into()
}

/// 1-based line and column (in characters) of byte `offset`. For many offsets in one text, use
/// a [`SourceFile`], which indexes the text once.
pub fn line_col(source: &str, offset: usize) -> (usize, usize) {
    SourceFile::new("", source).line_col(offset)
}

/// Render one diagnostic (see [`SourceFile::render`]) in `file`, its name and text (the order
/// of every `render` of this workspace). For many diagnostics in one text, use a [`SourceFile`],
/// which indexes the text once.
pub fn render(
    (path, source): (&str, &str),
    severity: Severity,
    message: &str,
    span: Span,
    labels: &[Label],
) -> String {
    SourceFile::new(path, source).render(severity, message, span, labels)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::{ErrorKind, ParseError};

    #[test]
    fn line_col_counts_lf_cr_and_crlf() {
        let s = "a\nb\r\nc\rd";
        assert_eq!(line_col(s, 0), (1, 1));
        assert_eq!(line_col(s, 2), (2, 1));
        assert_eq!(line_col(s, 5), (3, 1));
        assert_eq!(line_col(s, 7), (4, 1));
        assert_eq!(line_col(s, 99), (4, 2));
    }

    #[test]
    fn columns_count_characters_not_bytes() {
        assert_eq!(line_col("é x", 3), (1, 3));
        // Across the index's 4 KiB marks, with multibyte characters on both sides.
        let text = "é".repeat(5000) + "\nab" + &"ü".repeat(3000) + "x";
        let file = SourceFile::new("t", &text);
        assert_eq!(file.line_col(10_000), (1, 5001));
        assert_eq!(file.line_col(10_003), (2, 3));
        assert_eq!(file.line_col(10_003 + 6000), (2, 3003));
        for offset in (0..text.len()).step_by(97) {
            let before = &text[..floor_char_boundary(&text, offset)];
            let line = before.matches('\n').count() + 1;
            let start = before.rfind('\n').map_or(0, |i| i + 1);
            let col = before[start..].chars().count() + 1;
            assert_eq!(file.line_col(offset), (line, col), "{offset}");
        }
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
        let r = e.render(("a.wrl", src));
        assert!(
            r.starts_with("a.wrl:2:18: error: expected a field value, found `}`\n"),
            "{r}"
        );
        assert!(r.contains("2 | Shape { geometry }\n"), "{r}");
        assert!(r.contains("  |                  ^\n"), "{r}");
    }

    #[test]
    fn a_long_line_is_shown_as_a_window_around_the_caret() {
        let line = "translation 1 2 3 ".repeat(10_000);
        let src = format!("#VRML V2.0 utf8\nTransform {{ {line}}}\n");
        let at = 16 + 12 + 18 * 5000;
        let r = render(
            ("a.wrl", &src),
            Severity::Warning,
            "w",
            Span::new(at, at + 11),
            &[],
        );
        let shown = r.lines().nth(2).unwrap();
        assert!(shown.starts_with("2 | …") && shown.ends_with('…'), "{r}");
        assert!(shown.chars().count() < MAX_SNIPPET + 10, "{r}");
        let carets = r.lines().nth(3).unwrap();
        // The caret stands under the word it points at.
        let col = carets.find('^').unwrap();
        let under: String = shown.chars().skip(col).take(11).collect();
        assert_eq!(under, "translation", "{r}");
        assert_eq!(carets.matches('^').count(), 11, "{r}");
    }

    #[test]
    fn kept_bytes_are_shown_as_replacement_characters() {
        let src = "#VRML V2.0 utf8\n# caf\u{10FFE9}\n";
        let r = render(
            ("a.wrl", src),
            Severity::Warning,
            "w",
            Span::new(21, 25),
            &[],
        );
        assert!(r.contains("2 | # caf\u{FFFD}\n"), "{r}");
        assert!(r.contains("  |      ^\n"), "{r}");
    }
}
