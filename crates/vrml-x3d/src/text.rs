//! Text-level helpers shared by both front ends: number runs as X3D writes them, and comments
//! out of the VRML trivia.

use std::borrow::Cow;

/// The numbers of a VRML number run (its trivia included: whitespace, commas, `#` comments),
/// separated by single spaces, with `, ` after every `arity` numbers of an MF value of tuples
/// (19776-1 5.1 and 19776-2 5.1 allow a comma between MF elements; VRML97 allows it anywhere,
/// even inside a tuple, which X3D's XML encoding does not). Comments are pushed to `comments`.
/// With `decimal`, hexadecimal integers are written in decimal (SFInt32/MFInt32: VRML97
/// allows `0xFF` there, and decimal is valid in every X3D encoding); hex above `i32::MAX` is
/// read as its `u32` bits, as the resolver reads it.
///
/// Hexadecimal numbers kept as such get the lower-case `0x` prefix. A run already in that form
/// (one space between numbers, nothing to rewrite) is borrowed.
pub fn numbers<'s>(
    run: &'s str,
    arity: usize,
    mf: bool,
    decimal: bool,
    comments: &mut Vec<&'s str>,
) -> Cow<'s, str> {
    let group = if mf && arity > 1 { arity } else { 0 };
    if group == 0 && is_plain(run, decimal) {
        return Cow::Borrowed(run);
    }
    let bytes = run.as_bytes();
    let mut out = String::with_capacity(run.len() + run.len() / 8);
    let mut count = 0usize;
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b' ' | b'\t' | b'\n' | b'\r' | b',' => i += 1,
            b'#' => {
                let end = line_end(bytes, i);
                comments.push(comment_text(&run[i + 1..end]));
                i = end;
            }
            _ => {
                let start = i;
                while i < bytes.len()
                    && !matches!(bytes[i], b' ' | b'\t' | b'\n' | b'\r' | b',' | b'#')
                {
                    i += 1;
                }
                if count > 0 {
                    out.push_str(if group > 0 && count.is_multiple_of(group) {
                        ", "
                    } else {
                        " "
                    });
                }
                push_number(&mut out, &run[start..i], decimal);
                count += 1;
            }
        }
    }
    Cow::Owned(out)
}

/// Whether `run` is already numbers separated by single spaces, without hex to rewrite.
fn is_plain(run: &str, decimal: bool) -> bool {
    let bytes = run.as_bytes();
    let mut previous_space = true;
    for &b in bytes {
        match b {
            b' ' if previous_space => return false,
            b' ' => previous_space = true,
            b'\t' | b'\n' | b'\r' | b',' | b'#' => return false,
            b'x' if decimal => return false,
            b'X' => return false,
            _ => previous_space = false,
        }
    }
    !previous_space || bytes.is_empty()
}

fn push_number(out: &mut String, token: &str, decimal: bool) {
    if decimal && let Some(v) = hex_i32(token) {
        vrml_parser::write::push_i32(out, v);
        return;
    }
    // `0X7F` is as valid as `0x7F` in VRML97 (A.4) and X3D, but some X3D readers (Castle Game
    // Engine) take only the lower-case prefix.
    // (The prefix stands first or after a sign: no search through every number.)
    let bytes = token.as_bytes();
    let at = usize::from(matches!(bytes.first(), Some(b'+' | b'-')));
    if bytes.get(at) == Some(&b'0') && bytes.get(at + 1) == Some(&b'X') {
        out.push_str(&token[..at + 1]);
        out.push('x');
        out.push_str(&token[at + 2..]);
    } else {
        out.push_str(token);
    }
}

/// `[+-]0x...` as an int32, hex above `i32::MAX` as `u32` bits (digest A6).
fn hex_i32(token: &str) -> Option<i32> {
    let (negative, body) = match token.as_bytes().first()? {
        b'-' => (true, &token[1..]),
        b'+' => (false, &token[1..]),
        _ => (false, token),
    };
    let digits = body
        .strip_prefix("0x")
        .or_else(|| body.strip_prefix("0X"))?;
    let bits = u32::from_str_radix(digits, 16).ok()?;
    let value = bits as i32;
    Some(if negative {
        value.wrapping_neg()
    } else {
        value
    })
}

/// The end of the comment starting at `i` (the next CR or LF, or the end).
fn line_end(bytes: &[u8], i: usize) -> usize {
    bytes[i..]
        .iter()
        .position(|&b| b == b'\n' || b == b'\r')
        .map_or(bytes.len(), |p| i + p)
}

/// A comment's text without its `#` and trailing whitespace.
fn comment_text(text: &str) -> &str {
    text.trim_end()
}

/// The comments in VRML trivia (whitespace, commas and `#` comments), in order, each without
/// its `#`.
pub fn comments(trivia: &str) -> impl Iterator<Item = &str> + '_ {
    let bytes = trivia.as_bytes();
    let mut i = 0;
    std::iter::from_fn(move || {
        let start = i + bytes[i..].iter().position(|&b| b == b'#')?;
        let end = line_end(bytes, start);
        i = end;
        Some(comment_text(&trivia[start + 1..end]))
    })
}

/// What follows `#VRML V2.0 utf8` on the first line, if anything: kept as a comment.
pub fn header_comment(header: &str) -> Option<&str> {
    let rest = header.trim_start_matches('\u{feff}');
    let rest = rest.strip_prefix("#VRML V2.0 utf8")?;
    let rest = rest.trim();
    (!rest.is_empty()).then_some(rest)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn n(run: &str, arity: usize, mf: bool, decimal: bool) -> (String, Vec<String>) {
        let mut comments = Vec::new();
        let text = numbers(run, arity, mf, decimal, &mut comments).into_owned();
        (text, comments.into_iter().map(String::from).collect())
    }

    #[test]
    fn runs_become_spaced_tuples() {
        assert_eq!(n("1 2 3", 3, true, false).0, "1 2 3");
        assert_eq!(n("1,2,3, 4 5\n6", 3, true, false).0, "1 2 3, 4 5 6");
        // VRML97: `0 0 1, 0` is one SFRotation; X3D XML has no comma inside a tuple.
        assert_eq!(n("0 0 1, 0", 4, false, false).0, "0 0 1 0");
        assert_eq!(n("0, 1,  2, -1, 3", 1, true, false).0, "0 1 2 -1 3");
        assert_eq!(n(".5 1. +3 -2e-1", 1, true, false).0, ".5 1. +3 -2e-1");
    }

    #[test]
    fn plain_runs_are_borrowed() {
        let mut c = Vec::new();
        assert!(matches!(
            numbers("1 2 3", 1, true, false, &mut c),
            Cow::Borrowed(_)
        ));
        assert!(matches!(
            numbers("1  2", 1, true, false, &mut c),
            Cow::Owned(_)
        ));
        assert!(matches!(
            numbers("0xFF", 1, false, true, &mut c),
            Cow::Owned(_)
        ));
        assert!(matches!(
            numbers("0xFF", 1, false, false, &mut c),
            Cow::Borrowed(_)
        ));
    }

    #[test]
    fn comments_in_runs_are_taken_out() {
        let (text, comments) = n("1 2 3 # first\n 4 5 6 #second", 3, true, false);
        assert_eq!(text, "1 2 3, 4 5 6");
        assert_eq!(comments, [" first", "second"]);
    }

    #[test]
    fn hex_integers_in_decimal() {
        assert_eq!(
            n("0xFF -0x10 0XFFFFFFFF 12", 1, true, true).0,
            "255 -16 -1 12"
        );
        assert_eq!(n("0xFF", 1, false, false).0, "0xFF");
        assert_eq!(n("2 1 1 0X7F 0XfF", 1, false, false).0, "2 1 1 0x7F 0xfF");
    }

    #[test]
    fn comments_in_trivia() {
        let found: Vec<_> = comments("  # one \n,\t#two\r\n  #").collect();
        assert_eq!(found, [" one", "two", ""]);
        assert_eq!(comments("  \n ,").count(), 0);
        assert_eq!(
            header_comment("#VRML V2.0 utf8 made by X "),
            Some("made by X")
        );
        assert_eq!(header_comment("#VRML V2.0 utf8"), None);
    }
}
