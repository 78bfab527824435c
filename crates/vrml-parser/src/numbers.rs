//! The one reader of number runs (4.2.2, A.4), shared by the parser and the typing of values in
//! the runtime: a run is numbers separated by trivia (whitespace, commas, `#` comments), and the
//! trivia is skipped by the lexer's own function, so no second lexer reads it anywhere.
//!
//! The reader does not convert: a caller gives the conversion of its field type (`f32`, `i32`,
//! pixels...), which reads one number from the start of a slice and says how long it was. The
//! reader checks that each number ends at trivia or at the end of the run, so `1.5x`, or `0x1F`
//! in a float type, stop it where they are. The parser itself validates runs with the block
//! scanner of `scan.rs`, which accepts the same language (a test there compares the two).

use crate::lexer::{is_space, skip_trivia};

/// Call `push` with each number of `run`, converted by `convert` (the value and the length it
/// read, or `None`). Returns how many there were, or the offset in `run` of the first number
/// that `convert` rejects or that is not followed by trivia or the end.
///
/// ```
/// let parse = |s: &[u8]| {
///     let n = s.iter().take_while(|b| b.is_ascii_digit()).count();
///     std::str::from_utf8(&s[..n]).ok()?.parse::<u32>().ok().map(|v| (v, n))
/// };
/// let mut sum = 0;
/// assert_eq!(vrml_parser::numbers::read(b"1 2, # three\n 3", parse, |v| sum += v), Ok(3));
/// assert_eq!(sum, 6);
/// assert_eq!(vrml_parser::numbers::read(b"1 2x 3", parse, |_| ()), Err(2));
/// ```
#[inline(always)]
pub fn read<T>(
    run: &[u8],
    convert: impl Fn(&[u8]) -> Option<(T, usize)>,
    mut push: impl FnMut(T),
) -> Result<usize, usize> {
    let mut i = 0;
    let mut count = 0;
    loop {
        i = skip_trivia(run, i);
        let Some(rest) = run.get(i..).filter(|rest| !rest.is_empty()) else {
            return Ok(count);
        };
        let Some((v, n)) = convert(rest) else {
            return Err(i);
        };
        if n == 0 || !rest.get(n).is_none_or(|&b| is_space(b) || b == b'#') {
            return Err(i);
        }
        push(v);
        count += 1;
        i += n;
    }
}

/// The numbers of a run with their offsets, as text: the simple, slow reader for short values
/// (SFImage headers) and messages. Anything between trivia counts as one number, malformed or not.
///
/// ```
/// let all: Vec<_> = vrml_parser::numbers::Numbers::new("1, -2.5 # c\n0x1F").collect();
/// assert_eq!(all, [(0, "1"), (3, "-2.5"), (12, "0x1F")]);
/// ```
#[derive(Clone, Debug)]
pub struct Numbers<'s> {
    text: &'s str,
    at: usize,
}

impl<'s> Numbers<'s> {
    /// The numbers of `run`, from its start.
    pub fn new(run: &'s str) -> Numbers<'s> {
        Numbers { text: run, at: 0 }
    }
}

impl<'s> Iterator for Numbers<'s> {
    type Item = (usize, &'s str);

    fn next(&mut self) -> Option<(usize, &'s str)> {
        let bytes = self.text.as_bytes();
        let start = skip_trivia(bytes, self.at);
        if start >= bytes.len() {
            self.at = start;
            return None;
        }
        let end = number_end(bytes, start);
        self.at = end;
        // Both ends are at the start, the end, or an ASCII byte: always char boundaries.
        Some((start, self.text.get(start..end).unwrap_or("")))
    }
}

/// The end of the number (or junk) starting at `start`: the next trivia byte or the end.
pub fn number_end(run: &[u8], start: usize) -> usize {
    let mut i = start + 1;
    while let Some(&b) = run.get(i) {
        if is_space(b) || b == b'#' {
            break;
        }
        i += 1;
    }
    i.min(run.len())
}

/// A place near `at` where `run` can be cut into two runs that read the same numbers: just after
/// the first line break in the 64 KiB from `at` (a `#` comment ends at a line break, so none is
/// cut), or, in a run without comments, after any whitespace there. `None` when there is none.
pub fn cut_near(run: &[u8], at: usize) -> Option<usize> {
    let window = run.get(at..(at + (1 << 16)).min(run.len()))?;
    if let Some(k) = window.iter().position(|&b| b == b'\n' || b == b'\r') {
        return Some(at + k + 1);
    }
    if run.contains(&b'#') {
        return None;
    }
    window.iter().position(|&b| is_space(b)).map(|k| at + k + 1)
}

/// How many bytes at the start of a run [`count_bound`] looks at.
const SAMPLE: usize = 1 << 16;

/// A cheap upper bound of the numbers in `run`, to reserve capacity once. In a sample at its
/// start, every number but the first follows a separator, so counting the places where a
/// separator is followed by something else gives an upper bound (words in comments count too;
/// they are rare); a longer run is extrapolated from its sample with a margin of 1/16, and the
/// caller's `Vec` grows in the rare case that falls short. Every number and separator takes at
/// least one byte, which caps the estimate at half the length. Reading the whole run twice would
/// cost a fifth of the typing time: memory bandwidth, not arithmetic, bounds that loop.
pub fn count_bound(run: &[u8]) -> usize {
    let cap = run.len() / 2 + 1;
    let sample = run.get(..SAMPLE).unwrap_or(run);
    // Zipping two slices (not `skip(1)`) lets the compiler vectorise the count.
    let after_space = sample
        .iter()
        .zip(sample.get(1..).unwrap_or_default())
        .map(|(&a, &b)| u32::from(is_space(a) & !is_space(b)))
        .sum::<u32>();
    let in_sample = after_space as usize + 1;
    if sample.len() == run.len() {
        return in_sample.min(cap);
    }
    let guess = in_sample as u128 * run.len() as u128 / sample.len().max(1) as u128;
    let guess = usize::try_from(guess + guess / 16).unwrap_or(cap);
    guess.min(cap)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn int(s: &[u8]) -> Option<(i64, usize)> {
        let n = s
            .iter()
            .enumerate()
            .take_while(|&(k, b)| b.is_ascii_digit() || (k == 0 && *b == b'-'))
            .count();
        std::str::from_utf8(&s[..n])
            .ok()?
            .parse()
            .ok()
            .map(|v| (v, n))
    }

    #[test]
    fn reads_numbers_between_every_kind_of_trivia() {
        let mut all = Vec::new();
        let run = b"1,2\t3\r\n-4 # 5 6\n7#\r8,,";
        assert_eq!(read(run, int, |v| all.push(v)), Ok(6));
        assert_eq!(all, [1, 2, 3, -4, 7, 8]);
        assert_eq!(read(b"", int, |_| ()), Ok(0));
        assert_eq!(read(b"  # only a comment", int, |_| ()), Ok(0));
    }

    #[test]
    fn stops_at_a_number_that_does_not_end_at_trivia() {
        assert_eq!(read(b"1 22x 3", int, |_| ()), Err(2));
        assert_eq!(read(b"1 x", int, |_| ()), Err(2));
        // A comment right after a number ends it.
        assert_eq!(read(b"1#c\n2", int, |_| ()), Ok(2));
    }

    #[test]
    fn cuts_after_a_line_break_and_never_in_a_comment() {
        let run = b"1 2 3 # a, b\n4 5 6\n";
        assert_eq!(cut_near(run, 2), Some(13));
        assert_eq!(cut_near(b"1 2 3 4", 2), Some(4));
        assert_eq!(cut_near(b"1 2 3 #4", 2), None);
        assert_eq!(cut_near(b"1 2", 9), None);
    }

    #[test]
    fn count_bound_is_an_upper_bound() {
        for text in ["", "1", "1 2 3", "1,2,,3, ", "  1  2  ", "1 # a b c\n2"] {
            let count = Numbers::new(text).count();
            assert!(count_bound(text.as_bytes()) >= count, "{text:?}");
        }
        let big = "1.5 -2 3,\n".repeat(20_000);
        let bound = count_bound(big.as_bytes());
        assert!((60_000..=60_000 + 60_000 / 8).contains(&bound), "{bound}");
    }
}
