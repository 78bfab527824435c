//! Low-level encoders shared by every printer (canonical here, resolved and splice in the
//! runtime): indentation, string quoting, number formatting, and the line layout ([`layout`]:
//! width, packing of number groups). They live once so that all outputs agree on spelling and
//! on where lines break.

pub mod layout;

use std::fmt::{self, Display, Formatter};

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
    // Copy the runs between the two escaped characters in one piece each.
    let mut rest = s;
    while let Some(i) = rest.find(['"', '\\']) {
        out.push_str(&rest[..i]);
        out.push('\\');
        out.push_str(&rest[i..i + 1]);
        rest = &rest[i + 1..];
    }
    out.push_str(rest);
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

/// Write an `f32` as the shortest text that reads back to the same value. The digits are the
/// shortest round-trip digits (Ryū); the spelling is the plain one (`1` not `1.0`, `0.25` not
/// `2.5e-1`, `123456.79`) unless the plain text is longer than 6 characters and the exponent form
/// (`1e-7`, `3.4028235e38`) is shorter, so short values such as `100000` stay plain. `-0` keeps
/// its sign. A value exactly halfway between two shortest decimals gets the even last digit
/// (`312985.125f32` is `312985.12`).
///
/// VRML has no spelling for infinities and NaN (A.4), so that the output always parses they are
/// written as the largest finite value of the same sign and as `0`.
pub fn push_f32(out: &mut String, v: f32) {
    let v = if v.is_finite() {
        v
    } else if v.is_nan() {
        0.0
    } else {
        f32::MAX.copysign(v)
    };
    push_shortest(out, ryu::Buffer::new().format_finite(v));
}

/// Write an `f64` the same way as [`push_f32`] (SFTime).
pub fn push_f64(out: &mut String, v: f64) {
    let v = if v.is_finite() {
        v
    } else if v.is_nan() {
        0.0
    } else {
        f64::MAX.copysign(v)
    };
    push_shortest(out, ryu::Buffer::new().format_finite(v));
}

/// Write an `i32` in decimal, without allocating.
pub fn push_i32(out: &mut String, v: i32) {
    out.push_str(itoa::Buffer::new().format(v));
}

/// The decimal digits of a Ryū text: `digits[..len]` without leading or trailing zeros (`"0"` for
/// zero), and the exponent of the first digit (`d.ddd × 10^exp`).
struct Decimal {
    negative: bool,
    digits: [u8; 24],
    len: usize,
    exp: i32,
}

impl Decimal {
    /// Read Ryū's output: `[-]ddd.ddd` or `[-]d[.ddd]e[-]xx`.
    fn parse(text: &str) -> Decimal {
        let bytes = text.as_bytes();
        let negative = bytes.first() == Some(&b'-');
        let body = &bytes[usize::from(negative)..];
        let (mantissa, exp10) = match body.iter().position(|&b| b == b'e') {
            Some(i) => (&body[..i], parse_exp(&body[i + 1..])),
            None => (body, 0),
        };
        let mut d = Decimal {
            negative,
            digits: [b'0'; 24],
            len: 0,
            exp: 0,
        };
        // The exponent of the first digit of the mantissa, before leading zeros are dropped.
        let int_len = mantissa
            .iter()
            .position(|&b| b == b'.')
            .unwrap_or(mantissa.len());
        let mut exp = exp10 + int_len as i32 - 1;
        for &b in mantissa {
            if b == b'.' {
                continue;
            }
            if d.len == 0 && b == b'0' {
                exp -= 1;
                continue;
            }
            if d.len < d.digits.len() {
                d.digits[d.len] = b;
                d.len += 1;
            }
        }
        while d.len > 0 && d.digits[d.len - 1] == b'0' {
            d.len -= 1;
        }
        if d.len == 0 {
            d.len = 1;
            exp = 0;
        }
        d.exp = exp;
        d
    }

    /// Length of the plain spelling, sign included.
    fn plain_len(&self) -> usize {
        let n = self.len as i64;
        let e = i64::from(self.exp);
        let body = if e >= n - 1 {
            e + 1
        } else if e >= 0 {
            n + 1
        } else {
            n + 1 - e
        };
        body as usize + usize::from(self.negative)
    }

    /// Length of the exponent spelling, sign included.
    fn exp_len(&self) -> usize {
        let e = self.exp.unsigned_abs();
        let e_digits = match e {
            0..=9 => 1,
            10..=99 => 2,
            _ => 3,
        };
        usize::from(self.negative)
            + self.len
            + usize::from(self.len > 1)
            + 1
            + usize::from(self.exp < 0)
            + e_digits
    }

    fn push_plain(&self, out: &mut String) {
        if self.negative {
            out.push('-');
        }
        let digits = &self.digits[..self.len];
        let e = self.exp;
        if e < 0 {
            out.push_str("0.");
            for _ in 0..(-e - 1) {
                out.push('0');
            }
            push_ascii(out, digits);
        } else if e as usize >= self.len - 1 {
            push_ascii(out, digits);
            for _ in 0..(e as usize + 1 - self.len) {
                out.push('0');
            }
        } else {
            let point = e as usize + 1;
            push_ascii(out, &digits[..point]);
            out.push('.');
            push_ascii(out, &digits[point..]);
        }
    }

    fn push_exp(&self, out: &mut String) {
        if self.negative {
            out.push('-');
        }
        push_ascii(out, &self.digits[..1]);
        if self.len > 1 {
            out.push('.');
            push_ascii(out, &self.digits[1..self.len]);
        }
        out.push('e');
        if self.exp < 0 {
            out.push('-');
        }
        let mut buf = [0u8; 3];
        let mut e = self.exp.unsigned_abs();
        let mut i = buf.len();
        loop {
            i -= 1;
            buf[i] = b'0' + (e % 10) as u8;
            e /= 10;
            if e == 0 || i == 0 {
                break;
            }
        }
        push_ascii(out, &buf[i..]);
    }
}

fn parse_exp(bytes: &[u8]) -> i32 {
    let (negative, digits) = match bytes.first() {
        Some(b'-') => (true, &bytes[1..]),
        _ => (false, bytes),
    };
    let value = digits
        .iter()
        .fold(0i32, |acc, &b| acc * 10 + i32::from(b - b'0'));
    if negative { -value } else { value }
}

/// Push ASCII text (always valid UTF-8, so the check never fails).
fn push_ascii(out: &mut String, bytes: &[u8]) {
    if let Ok(text) = std::str::from_utf8(bytes) {
        out.push_str(text);
    }
}

/// Spell a Ryū text by the rules of [`push_f32`].
fn push_shortest(out: &mut String, text: &str) {
    if !text.contains('e') {
        // Ryū's plain form is the plain spelling with `.0` after integers.
        let plain = text.strip_suffix(".0").unwrap_or(text);
        let unsigned = plain.strip_prefix('-').unwrap_or(plain);
        // With a point, only `0.000ddd` and smaller can be shorter in exponent form: `d.ddd`
        // takes at least three characters more as `d.ddde1`, `0.0ddd` and `0.00ddd` at least as
        // many as plain. So most values need no counting.
        if plain.len() <= 6 || (unsigned.contains('.') && !unsigned.starts_with("0.000")) {
            out.push_str(plain);
            return;
        }
        let d = Decimal::parse(text);
        if d.exp_len() < plain.len() {
            d.push_exp(out);
        } else {
            out.push_str(plain);
        }
        return;
    }
    // Ryū's exponent form is already the exponent spelling (`1e-7`, `1.234e33`).
    let d = Decimal::parse(text);
    let plain = d.plain_len();
    if plain > 6 && text.len() < plain {
        out.push_str(text);
    } else {
        d.push_plain(out);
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
        s.clear();
        quote(&mut s, "\"\\\"é\\");
        assert_eq!(s, "\"\\\"\\\\\\\"é\\\\\"");
        assert_eq!(unquote(&s), "\"\\\"é\\");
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
    fn short_plain_values_stay_plain() {
        for (v, text) in [
            (100000.0f32, "100000"),
            (-100000.0, "-1e5"),
            (1e7, "1e7"),
            (1234567.0, "1234567"),
            (0.0001, "0.0001"),
            (0.00001, "1e-5"),
            (0.001, "0.001"),
            (0.00012345, "1.2345e-4"),
            (-1.5e-10, "-1.5e-10"),
            (f32::MIN_POSITIVE, "1.1754944e-38"),
            (1e-45, "1e-45"),
            (0.0, "0"),
        ] {
            let mut s = String::new();
            push_f32(&mut s, v);
            assert_eq!(s, text);
        }
        for (v, text) in [
            (1e300f64, "1e300"),
            (12345678901234.566, "12345678901234.566"),
            (1e15, "1e15"),
            (5e-324, "5e-324"),
            (-0.0, "-0"),
            (1e21, "1e21"),
            (123456789012345680000.0, "123456789012345680000"),
        ] {
            let mut s = String::new();
            push_f64(&mut s, v);
            assert_eq!(s, text);
        }
    }

    #[test]
    fn non_finite_values_become_finite_text() {
        let mut s = String::new();
        push_f32(&mut s, f32::INFINITY);
        s.push(' ');
        push_f32(&mut s, f32::NEG_INFINITY);
        s.push(' ');
        push_f32(&mut s, f32::NAN);
        s.push(' ');
        push_f64(&mut s, f64::NEG_INFINITY);
        assert_eq!(s, "3.4028235e38 -3.4028235e38 0 -1.7976931348623157e308");
    }

    /// The spelling rule written the slow way, with `Display` and `LowerExp`.
    fn reference<T: Display + fmt::LowerExp + Copy>(v: T) -> String {
        let plain = format!("{v}");
        let exp = format!("{v:e}");
        if plain.len() > 6 && exp.len() < plain.len() {
            exp
        } else {
            plain
        }
    }

    #[test]
    fn fast_formatter_agrees_with_the_reference_rule() {
        // xorshift over raw bit patterns: every exponent range, subnormals included.
        let mut x = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        let mut s = String::new();
        for _ in 0..200_000 {
            let bits = next();
            let f = f32::from_bits(bits as u32);
            if f.is_finite() {
                s.clear();
                push_f32(&mut s, f);
                assert_same_rule(&s, &reference(f));
                assert_eq!(s.parse::<f32>().unwrap().to_bits(), f.to_bits());
            }
            let d = f64::from_bits(bits);
            if d.is_finite() {
                s.clear();
                push_f64(&mut s, d);
                assert_same_rule(&s, &reference(d));
                assert_eq!(s.parse::<f64>().unwrap().to_bits(), d.to_bits());
            }
            // Short decimals, the common case in real files.
            let g = (bits % 2_000_001) as f32 / 1000.0 - 1000.0;
            s.clear();
            push_f32(&mut s, g);
            assert_same_rule(&s, &reference(g));
        }
    }

    /// Equal spellings, except that where the value lies exactly halfway between two shortest
    /// decimals Ryū rounds the last digit to even and `Display` rounds up (`312985.125f32` is
    /// `312985.12` here, `312985.13` there); both read back to the same value.
    fn assert_same_rule(fast: &str, slow: &str) {
        if fast != slow {
            let (a, b) = (fast.as_bytes(), slow.as_bytes());
            let i = a.iter().zip(b).position(|(x, y)| x != y).unwrap_or(0);
            assert!(
                a.len() == b.len()
                    && a[i].is_ascii_digit()
                    && b[i].is_ascii_digit()
                    && a[i + 1..] == b[i + 1..]
                    && (a[i] - b'0').is_multiple_of(2),
                "{fast} vs {slow}"
            );
        }
    }

    #[test]
    fn ints_are_decimal() {
        let mut s = String::new();
        for v in [0, 7, -1, 1234567890, i32::MIN, i32::MAX] {
            s.clear();
            push_i32(&mut s, v);
            assert_eq!(s, v.to_string());
        }
    }

    #[test]
    fn level_indents_two_spaces() {
        assert_eq!(format!("{}x", Level(2)), "    x");
    }
}
