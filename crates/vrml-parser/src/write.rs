//! Low-level encoders shared by every printer (canonical here, resolved and splice in the
//! runtime): indentation, string quoting, number formatting. They live once so that all outputs
//! agree on spelling.

use std::fmt::{self, Display, Formatter, Write};

/// An indentation level; `Display` writes two spaces per level.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Level(pub usize);

impl Level {
    /// One level deeper.
    pub fn next(self) -> Level {
        Level(self.0 + 1)
    }

    /// Width in columns.
    pub fn width(self) -> usize {
        self.0 * INDENT.len()
    }
}

const INDENT: &str = "  ";

impl Display for Level {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        for _ in 0..self.0 {
            f.write_str(INDENT)?;
        }
        Ok(())
    }
}

/// Write `s` as a VRML string: in double quotes, with `"` and `\` escaped (5.9). Newlines are
/// kept as they are, since inline Script code relies on them.
pub fn quote(out: &mut String, s: &str) {
    out.reserve(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        if matches!(c, '"' | '\\') {
            out.push('\\');
        }
        out.push(c);
    }
    out.push('"');
}

/// The value of a string token as written (quotes included): `\"` and `\\` unescaped, and any
/// other backslash pair read as the character after the backslash (ambiguity A7 of the digest).
pub fn unquote(token: &str) -> String {
    let inner = token
        .strip_prefix('"')
        .and_then(|t| t.strip_suffix('"'))
        .unwrap_or(token);
    let mut out = String::with_capacity(inner.len());
    let mut chars = inner.chars();
    while let Some(c) = chars.next() {
        if c == '\\' {
            if let Some(next) = chars.next() {
                out.push(next);
            }
        } else {
            out.push(c);
        }
    }
    out
}

/// Write an `f32` as the shortest text that reads back to the same value: Rust's `Display` and
/// `LowerExp` both give the shortest round-trip digits; take the shorter of the two spellings
/// (`1` not `1.0`, `1e-7` not `0.0000001`, `0.25` not `2.5e-1`). `-0` keeps its sign.
pub fn push_f32(out: &mut String, v: f32) {
    push_float(out, v)
}

/// Write an `f64` the same way (SFTime).
pub fn push_f64(out: &mut String, v: f64) {
    push_float(out, v)
}

fn push_float<T: Display + fmt::LowerExp + Copy>(out: &mut String, v: T) {
    let start = out.len();
    let _ = write!(out, "{v}");
    let plain = out.len() - start;
    if plain > 6 {
        let mut exp = String::new();
        let _ = write!(exp, "{v:e}");
        if exp.len() < plain {
            out.truncate(start);
            out.push_str(&exp);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quote_escapes_quote_and_backslash_only() {
        let mut s = String::new();
        quote(&mut s, "a\"b\\c\nd");
        assert_eq!(s, "\"a\\\"b\\\\c\nd\"");
        assert_eq!(unquote(&s), "a\"b\\c\nd");
    }

    #[test]
    fn floats_are_shortest_round_trip() {
        for (v, text) in [
            (1.0f32, "1"),
            (0.1, "0.1"),
            (-0.0, "-0"),
            (1e-7, "1e-7"),
            (0.25, "0.25"),
            (123456.79, "123456.79"),
            (3.4028235e38, "3.4028235e38"),
        ] {
            let mut s = String::new();
            push_f32(&mut s, v);
            assert_eq!(s, text);
            assert_eq!(s.parse::<f32>().unwrap().to_bits(), v.to_bits());
        }
    }

    #[test]
    fn level_indents_two_spaces() {
        assert_eq!(format!("{}x", Level(2)), "    x");
    }
}
