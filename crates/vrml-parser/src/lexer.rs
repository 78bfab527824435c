//! The lexical rules of 4.2.2, A.3 and A.4: trivia, identifiers, numbers, strings.
//!
//! Written by hand rather than with parser combinators: the number-run loop is the hot path of
//! every real file (coordinate arrays) and must scan at memory speed, one pass, no allocation.
//! Trivia is owned by one place, [`Lexer::peek`], which skips it once before each token and hands
//! it to that token as `pre`.

use crate::error::{ErrorKind, ParseError};
use crate::{Span, Token};

/// The kind of the next token, decided by its first byte.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    Eof,
    LBrace,
    RBrace,
    LBracket,
    RBracket,
    Dot,
    String,
    Number,
    /// An identifier or a keyword.
    Word,
    /// A byte that can start no token (a control character, `'`, `\`).
    Bad,
}

/// Whitespace of 4.2.2: space, tab, CR, LF and comma.
#[inline(always)]
pub(crate) fn is_space(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\n' | b'\r' | b',')
}

/// Bytes that can never be part of an identifier (A.3 IdRestChars): controls, space, `"`, `#`,
/// `'`, `,`, `.`, `[`, `\`, `]`, `{`, `}`, DEL. Every byte of a multi-byte UTF-8 character is
/// allowed, so an identifier always ends on a character boundary.
#[inline(always)]
pub(crate) fn is_id_rest(b: u8) -> bool {
    !matches!(
        b,
        0..=0x20 | b'"' | b'#' | b'\'' | b',' | b'.' | b'[' | b'\\' | b']' | b'{' | b'}' | 0x7f
    )
}

/// A.3 IdFirstChar: IdRestChars minus digits, `+` and `-`.
#[inline(always)]
pub(crate) fn is_id_first(b: u8) -> bool {
    is_id_rest(b) && !matches!(b, b'0'..=b'9' | b'+' | b'-')
}

/// Bytes that may follow a number: trivia, brackets, braces, a quote, or the end.
#[inline(always)]
fn ends_number(b: u8) -> bool {
    is_space(b) || matches!(b, b'#' | b'[' | b']' | b'{' | b'}' | b'"')
}

/// Whether the text at `i` starts a number: a digit, a sign, or `.` before a digit.
#[inline(always)]
pub(crate) fn starts_number(bytes: &[u8], i: usize) -> bool {
    match bytes.get(i) {
        Some(b'0'..=b'9' | b'+' | b'-') => true,
        Some(b'.') => matches!(bytes.get(i + 1), Some(b'0'..=b'9')),
        _ => false,
    }
}

/// The end of one number starting at `i`, if the text there matches A.4's `float`
/// (`[+-]?(digits.?|digits?.digits)([eE][+-]?digits)?`) or `int32` with hex (`[+-]?0[xX]hex+`).
/// Returns `Err(end)` with the end of the bad text when it does not.
#[inline(always)]
pub(crate) fn scan_number(bytes: &[u8], mut i: usize) -> Result<usize, usize> {
    let start = i;
    if matches!(bytes.get(i), Some(b'+' | b'-')) {
        i += 1;
    }
    let int_start = i;
    if bytes.get(i) == Some(&b'0') && matches!(bytes.get(i + 1), Some(b'x' | b'X')) {
        i += 2;
        let hex_start = i;
        while i < bytes.len() && bytes[i].is_ascii_hexdigit() {
            i += 1;
        }
        return if i > hex_start && bytes.get(i).is_none_or(|&b| ends_number(b)) {
            Ok(i)
        } else {
            Err(bad_end(bytes, start))
        };
    }
    i += digits(bytes, i);
    let mut digits_seen = i - int_start;
    if bytes.get(i) == Some(&b'.') {
        i += 1;
        let n = digits(bytes, i);
        i += n;
        digits_seen += n;
    }
    if digits_seen == 0 {
        return Err(bad_end(bytes, start));
    }
    if matches!(bytes.get(i), Some(b'e' | b'E')) {
        i += 1;
        if matches!(bytes.get(i), Some(b'+' | b'-')) {
            i += 1;
        }
        let n = digits(bytes, i);
        i += n;
        if n == 0 {
            return Err(bad_end(bytes, start));
        }
    }
    match bytes.get(i) {
        Some(&b) if !ends_number(b) => Err(bad_end(bytes, start)),
        _ => Ok(i),
    }
}

/// How many ASCII digits start at `i`. Eight bytes at a time (SWAR): the length of a digit run
/// varies from number to number, and a byte loop mispredicts its exit on almost every number;
/// one word test finds the end of a typical run without a data-dependent branch.
#[inline(always)]
fn digits(bytes: &[u8], mut i: usize) -> usize {
    let start = i;
    while let Some(chunk) = bytes.get(i..i + 8) {
        let word = u64::from_le_bytes(chunk.try_into().expect("eight bytes"));
        let n = leading_digits(word);
        i += n;
        if n < 8 {
            return i - start;
        }
    }
    while i < bytes.len() && bytes[i].is_ascii_digit() {
        i += 1;
    }
    i - start
}

/// The number of ASCII digits at the start (lowest bytes) of `word`.
#[inline(always)]
fn leading_digits(word: u64) -> usize {
    const LOW7: u64 = 0x7f7f_7f7f_7f7f_7f7f;
    const HIGH: u64 = 0x8080_8080_8080_8080;
    let low = word & LOW7;
    // High bit of each byte: set when the byte is >= 0x3A, < 0x30, or >= 0x80 (not a digit).
    // `low` bytes are at most 0x7F, so the additions never carry into the next byte.
    let above = low + 0x4646_4646_4646_4646;
    let at_least_0 = low + 0x5050_5050_5050_5050;
    let not_digit = (above | !at_least_0 | word) & HIGH;
    (not_digit.trailing_zeros() / 8) as usize
}

/// The end of the malformed text that starts at `start`: up to the next byte that ends a number.
fn bad_end(bytes: &[u8], start: usize) -> usize {
    let mut i = start + 1;
    while i < bytes.len() && !ends_number(bytes[i]) {
        i += 1;
    }
    // Stay on a character boundary for the error message.
    while i < bytes.len() && (bytes[i] & 0xC0) == 0x80 {
        i += 1;
    }
    i
}

/// The end of the trivia starting at `i`: whitespace, commas and `#` comments up to CR or LF.
#[inline(always)]
pub(crate) fn skip_trivia(bytes: &[u8], mut i: usize) -> usize {
    loop {
        match bytes.get(i) {
            Some(&b) if is_space(b) => i += 1,
            Some(b'#') => {
                i += 1;
                while i < bytes.len() && !matches!(bytes[i], b'\n' | b'\r') {
                    i += 1;
                }
            }
            _ => return i,
        }
    }
}

/// The cursor. `pre_start..start` is the trivia before the next token once `peek` has run.
pub(crate) struct Lexer<'s> {
    pub(crate) src: &'s str,
    bytes: &'s [u8],
    pre_start: usize,
    start: usize,
    peeked: Option<Kind>,
}

impl<'s> Lexer<'s> {
    pub(crate) fn new(src: &'s str, pos: usize) -> Lexer<'s> {
        Lexer {
            src,
            bytes: src.as_bytes(),
            pre_start: pos,
            start: pos,
            peeked: None,
        }
    }

    /// The kind of the next token, skipping the trivia before it (once).
    #[inline]
    pub(crate) fn peek(&mut self) -> Kind {
        if let Some(kind) = self.peeked {
            return kind;
        }
        self.start = skip_trivia(self.bytes, self.pre_start);
        let kind = match self.bytes.get(self.start) {
            None => Kind::Eof,
            Some(b'{') => Kind::LBrace,
            Some(b'}') => Kind::RBrace,
            Some(b'[') => Kind::LBracket,
            Some(b']') => Kind::RBracket,
            Some(b'"') => Kind::String,
            Some(_) if starts_number(self.bytes, self.start) => Kind::Number,
            Some(b'.') => Kind::Dot,
            Some(&b) if is_id_first(b) => Kind::Word,
            Some(_) => Kind::Bad,
        };
        self.peeked = Some(kind);
        kind
    }

    /// Offset of the next token (after `peek`).
    pub(crate) fn offset(&self) -> usize {
        self.start
    }

    /// The identifier or keyword at the cursor (after `peek` returned `Word`), not consumed.
    pub(crate) fn word(&self) -> &'s str {
        let mut end = self.start + 1;
        while end < self.bytes.len() && is_id_rest(self.bytes[end]) {
            end += 1;
        }
        &self.src[self.start..end]
    }

    /// Whether the token after the current word is `{` (the test that makes a word a node type).
    pub(crate) fn word_then_brace(&self) -> bool {
        let after = self.start + self.word().len();
        self.bytes.get(skip_trivia(self.bytes, after)) == Some(&b'{')
    }

    /// True when the current word is followed by a field type name (VRML97 or X3D): what
    /// makes X3D's `inputOutput` a declaration keyword rather than a field name.
    pub(crate) fn word_then_field_type(&self) -> bool {
        let after = skip_trivia(self.bytes, self.start + self.word().len());
        let rest = &self.bytes[after.min(self.bytes.len())..];
        let end = rest
            .iter()
            .position(|b| !b.is_ascii_alphanumeric())
            .unwrap_or(rest.len());
        std::str::from_utf8(&rest[..end])
            .ok()
            .and_then(crate::FieldType::from_any_name)
            .is_some()
    }

    /// Consume the next `len` bytes as one token.
    fn take(&mut self, len: usize) -> Token<'s> {
        debug_assert!(self.peeked.is_some());
        let end = self.start + len;
        let token = Token {
            pre: &self.src[self.pre_start..self.start],
            text: &self.src[self.start..end],
            offset: self.start,
        };
        self.pre_start = end;
        self.start = end;
        self.peeked = None;
        token
    }

    /// Consume a one-byte punctuation token or the current word.
    pub(crate) fn bump(&mut self) -> Token<'s> {
        match self.peek() {
            Kind::Word => self.take(self.word().len()),
            Kind::Eof => self.take(0),
            _ => self.take(1),
        }
    }

    /// Consume a run of numbers, from the first to the end of the last, as one token.
    pub(crate) fn numbers(&mut self) -> Result<Token<'s>, ParseError> {
        let end = crate::scan::number_run(self.bytes, self.start)
            .map_err(|(start, end)| self.invalid_number(start, end))?;
        Ok(self.take(end - self.start))
    }

    fn invalid_number(&self, start: usize, end: usize) -> ParseError {
        ParseError::new(
            ErrorKind::InvalidNumber(self.src[start..end].to_string()),
            Span::new(start, end),
        )
    }

    /// Consume a string (quotes included). Strings may hold newlines (5.9); `\"` and `\\` are
    /// the only escapes, and any other backslash pair is skipped over as a pair (ambiguity A7).
    pub(crate) fn string(&mut self) -> Result<Token<'s>, ParseError> {
        let bytes = self.bytes;
        let mut i = self.start + 1;
        while i < bytes.len() {
            match bytes[i] {
                b'"' => return Ok(self.take(i + 1 - self.start)),
                b'\\' => i += 2,
                _ => i += 1,
            }
        }
        Err(ParseError::new(
            ErrorKind::UnterminatedString,
            Span::new(self.start, self.start + 1),
        ))
    }

    /// Consume all the trivia left (at the end of the file).
    pub(crate) fn rest(&mut self) -> &'s str {
        &self.src[self.pre_start..]
    }

    /// A description of the next token for "expected X, found Y".
    pub(crate) fn found(&mut self) -> String {
        let kind = self.peek();
        let rest = &self.src[self.start..];
        match kind {
            Kind::Eof => "end of file".to_string(),
            Kind::Word => format!("`{}`", shorten(self.word())),
            Kind::Number => {
                let end = scan_number(self.bytes, self.start).unwrap_or_else(|e| e);
                format!("number `{}`", shorten(&self.src[self.start..end]))
            }
            Kind::String => "a string".to_string(),
            Kind::Bad => match rest.chars().next() {
                Some(c) if c.is_control() => format!("control character U+{:04X}", c as u32),
                Some(c) => format!("`{c}`, a character allowed only in strings and comments"),
                None => "end of file".to_string(),
            },
            _ => format!("`{}`", &rest[..1]),
        }
    }

    /// The span of the next token, for errors about it.
    pub(crate) fn next_span(&mut self) -> Span {
        let kind = self.peek();
        let len = match kind {
            Kind::Eof => 0,
            Kind::Word => self.word().len(),
            Kind::Bad => self.src[self.start..]
                .chars()
                .next()
                .map_or(1, char::len_utf8),
            _ => 1,
        };
        Span::new(self.start, self.start + len)
    }
}

fn shorten(s: &str) -> &str {
    match s.char_indices().nth(40) {
        Some((i, _)) => &s[..i],
        None => s,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn number(s: &str) -> Result<usize, usize> {
        scan_number(s.as_bytes(), 0)
    }

    #[test]
    fn numbers_of_the_spec() {
        for ok in [
            "1", "1.", ".5", "-2.5e-3", "1E6", "+3", "0xFF", "-0xE20", "0X1a", "007", "1e+5", "-.5",
        ] {
            assert_eq!(number(ok), Ok(ok.len()), "{ok}");
        }
        for bad in [
            ".", "e5", "-", "+", "1e", "1e+", "0x", "1.2.3", "1..2", "12abc", "0xFG", "--1", "1.5f",
        ] {
            assert!(number(bad).is_err(), "{bad} accepted");
        }
    }

    #[test]
    fn digit_runs_are_counted_exactly() {
        for b in 0..=255u8 {
            let mut chunk = *b"12345678";
            chunk[3] = b;
            let want = if b.is_ascii_digit() { 8 } else { 3 };
            assert_eq!(
                leading_digits(u64::from_le_bytes(chunk)),
                want,
                "byte {b:#x}"
            );
        }
        for s in [
            "",
            "1",
            "123456789012345678x",
            "12345678",
            "1234567",
            "123 4",
        ] {
            let want = s.bytes().take_while(u8::is_ascii_digit).count();
            assert_eq!(digits(s.as_bytes(), 0), want, "{s}");
        }
    }

    #[test]
    fn a_number_ends_at_trivia_and_brackets() {
        for (s, n) in [
            ("1 2", 1),
            ("1,2", 1),
            ("1]", 1),
            ("1#c", 1),
            ("2.5}", 3),
            ("3\"", 1),
        ] {
            assert_eq!(number(s), Ok(n), "{s}");
        }
    }

    #[test]
    fn bad_number_reports_the_whole_word() {
        assert_eq!(number("1.2.3 4"), Err(5));
    }

    #[test]
    fn trivia_includes_commas_and_comments_at_eof() {
        let s = " ,\t# comment\r\n, # at eof";
        assert_eq!(skip_trivia(s.as_bytes(), 0), s.len());
    }

    #[test]
    fn number_run_is_one_token_and_stops_before_trailing_trivia() {
        let src = "1 2 3, # c\n 4 5 6 ] x";
        let mut lx = Lexer::new(src, 0);
        assert_eq!(lx.peek(), Kind::Number);
        let t = lx.numbers().unwrap();
        assert_eq!(t.text, "1 2 3, # c\n 4 5 6");
        assert_eq!(lx.peek(), Kind::RBracket);
        assert_eq!(lx.bump().pre, " ");
    }

    #[test]
    fn identifiers_follow_a3() {
        let mut lx = Lexer::new("a.b", 0);
        assert_eq!(lx.peek(), Kind::Word);
        assert_eq!(lx.word(), "a");
        for (s, w) in [
            ("Ab+-9_:x y", "Ab+-9_:x"),
            ("é{", "é"),
            ("$%&()*/;<=>?@^|~`!", "$%&()*/;<=>?@^|~`!"),
        ] {
            let mut lx = Lexer::new(s, 0);
            assert_eq!(lx.peek(), Kind::Word, "{s}");
            assert_eq!(lx.word(), w);
        }
        for s in ["'", "\\", "\u{1}"] {
            assert_eq!(Lexer::new(s, 0).peek(), Kind::Bad, "{s:?}");
        }
        assert_eq!(Lexer::new("-1", 0).peek(), Kind::Number);
        assert_eq!(Lexer::new(". b", 0).peek(), Kind::Dot);
    }

    #[test]
    fn strings_keep_escapes_and_newlines() {
        let src = r#""a \"q\" \\ b
c" x"#;
        let mut lx = Lexer::new(src, 0);
        assert_eq!(lx.peek(), Kind::String);
        let t = lx.string().unwrap();
        assert_eq!(t.text, &src[..src.len() - 2]);
    }

    #[test]
    fn unterminated_string_is_reported_at_its_start() {
        let mut lx = Lexer::new("  \"abc\\\" def", 0);
        lx.peek();
        let e = lx.string().unwrap_err();
        assert_eq!(e.kind, ErrorKind::UnterminatedString);
        assert_eq!(e.span, Span::new(2, 3));
    }
}
