//! Bytes to text: gzip detection and inflation with a size limit, and what to do with bytes that
//! are not UTF-8.
//!
//! # How bytes that are not UTF-8 are kept (the default, [`NonUtf8::Keep`])
//! VRML97's classic encoding is UTF-8 (4.2.2), but real files carry Latin-1 or Shift-JIS bytes in
//! comments and strings, and browsers read them. The syntax tree borrows `&str`, so the bytes
//! must become text; they become it reversibly: every byte that is not part of a UTF-8 character
//! becomes one private-use character, U+10FF00 + the byte (U+10FF80..=U+10FFFF, the top of
//! plane 16, which no encoding maps anything to), and [`encode`] turns each such character back
//! into its byte. Every ASCII byte is valid UTF-8, so only bytes 0x80..=0xFF are ever kept this
//! way, and the lexer treats a kept character exactly as it would the byte (an identifier
//! character, or text inside a comment or string): the same tokens, the same spans.
//!
//! Why this is lossless for any input: the text is made of (a) the input's valid UTF-8
//! characters outside U+10FF80..=U+10FFFF, copied, and (b) one kept character per other byte,
//! *including* the four bytes of a valid character in that range, should a file contain one.
//! [`encode`] copies (a) and turns each character of (b) back into its byte, so
//! `encode(decode(bytes)) == bytes` for every byte string, not only for likely ones.
//!
//! Why it is fast: a valid UTF-8 file (nearly every file) costs the UTF-8 validation and one
//! `memmem` search for the two bytes `F4 8F` that start a character of that range; the text is
//! the input buffer itself, not a copy. Only a file with bytes to keep is copied, once.
//! [`encode`] is one `memchr` for `F4` over the output, and returns the text itself when there is
//! none.

use crate::code::Code;
use crate::error::{ErrorKind, ParseError, Warning};
use crate::{Options, Span};
use std::borrow::Cow;
use std::io::Read;

/// What [`decode`] does with bytes that are not UTF-8.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum NonUtf8 {
    /// Keep each such byte as a private-use character that [`encode`] turns back into the byte
    /// (the default): the lossless printer, and every printer after [`encode`], gives back the
    /// original bytes. It is lossless because each such byte becomes one private-use character,
    /// U+10FF00 + the byte, which no encoding maps anything to.
    #[default]
    Keep,
    /// Read a file that is not valid UTF-8 as text in this encoding (`encoding_rs`: Shift_JIS,
    /// windows-1252 for "latin1", EUC-JP, ...): the text is Unicode, and what is printed from it
    /// is UTF-8. A file that is valid UTF-8 is read as UTF-8 (its header says `utf8`, and a
    /// Latin-1 or Shift-JIS file with non-ASCII text is practically never valid UTF-8).
    Decode(&'static encoding_rs::Encoding),
    /// Replace each invalid sequence by U+FFFD (lossy).
    Replace,
    /// Refuse the file with [`ErrorKind::InvalidUtf8`], naming the line and byte.
    Refuse,
}

/// Bytes that were not UTF-8, found by [`decode`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NotUtf8 {
    /// How many bytes were not UTF-8.
    pub bytes: usize,
    /// The byte offset in the decoded text of the first of them (of what it became; for
    /// [`NonUtf8::Decode`] with `malformed`, of the first U+FFFD).
    pub first: usize,
    /// What was done with them ([`Options::non_utf8`]).
    pub handled: NonUtf8,
    /// For [`NonUtf8::Decode`]: some bytes were not valid in that encoding either, and became
    /// U+FFFD.
    pub malformed: bool,
}

impl NotUtf8 {
    /// The warning to show, once per file, at the first byte (`None` when the bytes were
    /// decoded from a named encoding without trouble: that is what was asked for). It names
    /// the command-line flags and the library option that choose what happens.
    pub fn warning(&self) -> Option<Warning> {
        let n = self.bytes;
        let bytes = if n == 1 { "byte" } else { "bytes" };
        let message = match self.handled {
            NonUtf8::Keep => format!(
                "{n} {bytes} not UTF-8 (Latin-1 or Shift-JIS text?), the first here: kept as they \
                 are, byte for byte; `--encoding NAME` (shift_jis, latin1, ...) reads them as \
                 text, `--lossy` replaces them with U+FFFD (`Options::non_utf8`)"
            ),
            NonUtf8::Replace => format!(
                "{n} {bytes} not UTF-8, the first here, replaced with U+FFFD; `--encoding NAME` \
                 (shift_jis, latin1, ...) reads them as text (`Options::non_utf8`)"
            ),
            NonUtf8::Decode(encoding) if self.malformed => format!(
                "the file is not UTF-8, and not all of it is {} either: what is not became \
                 U+FFFD (the first here); is `--encoding` right?",
                encoding.name()
            ),
            NonUtf8::Decode(_) | NonUtf8::Refuse => return None,
        };
        Some(Warning {
            code: Code::NotUtf8,
            message,
            span: Span::new(self.first, self.first + 1),
        })
    }
}

/// Text decoded from bytes, and what was found on the way.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Decoded<'b> {
    /// The text, ready for [`crate::parse_with`]; borrowed from the input when it is plain
    /// UTF-8.
    pub text: Cow<'b, str>,
    /// Bytes that were not UTF-8, if there were any.
    pub not_utf8: Option<NotUtf8>,
}

/// The bytes of a `.wrl`, `.wrl.gz` or `.wrz` file as text, ready for [`crate::parse_with`].
///
/// * gzip is recognised by its magic bytes (`1f 8b`), whatever the file is called, and inflated
///   up to `Options::max_decompressed_bytes` (a small gzip must not become gigabytes);
/// * a UTF-8 byte order mark is kept: the parser accepts it before the header, so the lossless
///   round trip still holds;
/// * bytes that are not UTF-8 are handled as [`Options::non_utf8`] says: kept (the default;
///   [`encode`] gives them back), decoded from a named encoding, replaced or refused.
///
/// ```
/// let bytes = b"#VRML V2.0 utf8\nWorldInfo { title \"caf\xe9\" }\n";
/// let decoded = vrml_parser::decode(bytes, &vrml_parser::Options::default()).unwrap();
/// assert_eq!(decoded.not_utf8.unwrap().bytes, 1);
/// let document = vrml_parser::parse(&decoded.text).unwrap();
/// assert_eq!(*vrml_parser::encode(&document.to_string()), bytes[..]); // byte for byte
/// ```
pub fn decode<'b>(bytes: &'b [u8], options: &Options) -> Result<Decoded<'b>, ParseError> {
    check_size(bytes, options)?;
    if is_gzip(bytes) {
        let inflated = inflate(bytes, options)?;
        return from_vec(inflated, options.non_utf8).map_err(|(e, _)| e);
    }
    if let Ok(text) = std::str::from_utf8(bytes)
        && plain(text, options.non_utf8)
    {
        return Ok(Decoded {
            text: Cow::Borrowed(text),
            not_utf8: None,
        });
    }
    convert(bytes, options.non_utf8).map(|(text, not_utf8)| Decoded {
        text: Cow::Owned(text),
        not_utf8,
    })
}

/// [`decode`] for bytes the caller owns: plain UTF-8 becomes the `String` without a copy (what
/// a command reading a 50 MB file wants). On error the bytes come back, to show the error on.
pub fn decode_owned(
    bytes: Vec<u8>,
    options: &Options,
) -> Result<Decoded<'static>, (ParseError, Vec<u8>)> {
    if is_gzip(&bytes) || check_size(&bytes, options).is_err() {
        return match decode(&bytes, options) {
            Ok(decoded) => Ok(Decoded {
                text: Cow::Owned(decoded.text.into_owned()),
                not_utf8: decoded.not_utf8,
            }),
            Err(e) => Err((e, bytes)),
        };
    }
    from_vec(bytes, options.non_utf8)
}

fn from_vec(bytes: Vec<u8>, how: NonUtf8) -> Result<Decoded<'static>, (ParseError, Vec<u8>)> {
    let bytes = match String::from_utf8(bytes) {
        Ok(text) if plain(&text, how) => {
            return Ok(Decoded {
                text: Cow::Owned(text),
                not_utf8: None,
            });
        }
        Ok(text) => text.into_bytes(),
        Err(e) => e.into_bytes(),
    };
    match convert(&bytes, how) {
        Ok((text, not_utf8)) => Ok(Decoded {
            text: Cow::Owned(text),
            not_utf8,
        }),
        Err(e) => Err((e, bytes)),
    }
}

/// Whether valid UTF-8 `text` is the decoded text as it is: always, except when kept characters
/// must be told from the file's own characters of that range (see the module documentation).
fn plain(text: &str, how: NonUtf8) -> bool {
    how != NonUtf8::Keep || find_kept(text.as_bytes(), 0).is_none()
}

/// Whether `bytes` start with the gzip magic number.
pub fn is_gzip(bytes: &[u8]) -> bool {
    bytes.starts_with(&[0x1f, 0x8b])
}

fn check_size(bytes: &[u8], options: &Options) -> Result<(), ParseError> {
    if bytes.len() as u64 > options.max_input_bytes {
        return Err(too_large(
            bytes.len() as u64,
            options.max_input_bytes,
            "the input",
            "Options::max_input_bytes",
        ));
    }
    Ok(())
}

fn too_large(size: u64, limit: u64, what: &'static str, option: &'static str) -> ParseError {
    ParseError::too_large(size, limit, what, option, Span::default())
}

fn inflate(bytes: &[u8], options: &Options) -> Result<Vec<u8>, ParseError> {
    let by_ratio = (bytes.len() as u64)
        .saturating_mul(options.max_inflation)
        .max(64 << 20);
    let limit = options.max_decompressed_bytes.min(by_ratio);
    // MultiGzDecoder: a file may be several gzip members back to back (gzip's own rule).
    let mut out = Vec::new();
    let mut reader = flate2::read::MultiGzDecoder::new(bytes).take(limit.saturating_add(1));
    reader
        .read_to_end(&mut out)
        .map_err(|e| ParseError::new(ErrorKind::Gzip(e.to_string()), Span::default()))?;
    if out.len() as u64 > limit {
        return Err(too_large(
            out.len() as u64,
            limit,
            "the gzip data inflated",
            "Options::max_decompressed_bytes, and max_inflation times the compressed size",
        ));
    }
    Ok(out)
}

/// The text of bytes that are not plain UTF-8 (or, for [`NonUtf8::Keep`], that contain
/// characters of the kept range), handled as `how` says.
fn convert(bytes: &[u8], how: NonUtf8) -> Result<(String, Option<NotUtf8>), ParseError> {
    let mut found = NotUtf8 {
        bytes: 0,
        first: 0,
        handled: how,
        malformed: false,
    };
    let text = match how {
        NonUtf8::Keep | NonUtf8::Replace => {
            let mut text = String::with_capacity(bytes.len() + bytes.len() / 8);
            for chunk in bytes.utf8_chunks() {
                if how == NonUtf8::Keep {
                    push_valid_kept(&mut text, chunk.valid());
                } else {
                    text.push_str(chunk.valid());
                }
                let invalid = chunk.invalid();
                if invalid.is_empty() {
                    continue;
                }
                if found.bytes == 0 {
                    found.first = text.len();
                }
                found.bytes += invalid.len();
                if how == NonUtf8::Keep {
                    text.extend(invalid.iter().map(|&b| kept_char(b)));
                } else {
                    text.push('\u{FFFD}');
                }
            }
            text
        }
        NonUtf8::Decode(encoding) => {
            let (mut valid_up_to, mut at) = (None, 0);
            for chunk in bytes.utf8_chunks() {
                at += chunk.valid().len();
                if !chunk.invalid().is_empty() {
                    valid_up_to.get_or_insert(at);
                    found.bytes += chunk.invalid().len();
                }
                at += chunk.invalid().len();
            }
            let Some(valid_up_to) = valid_up_to else {
                // Valid UTF-8 after all (only Keep gets here with valid text).
                return Ok((String::from_utf8_lossy(bytes).into_owned(), None));
            };
            let (text, malformed) = encoding.decode_without_bom_handling(bytes);
            found.malformed = malformed;
            found.first = if malformed {
                text.find('\u{FFFD}').unwrap_or(0)
            } else {
                encoding
                    .decode_without_bom_handling(&bytes[..valid_up_to])
                    .0
                    .len()
            };
            text.into_owned()
        }
        NonUtf8::Refuse => return Err(invalid_utf8(bytes)),
    };
    Ok((text, (found.bytes > 0).then_some(found)))
}

/// Append valid UTF-8 `valid`, with every character of the kept range written as the kept
/// characters of its four bytes (so that [`encode`] gives those bytes back).
fn push_valid_kept(text: &mut String, valid: &str) {
    let bytes = valid.as_bytes();
    let mut from = 0;
    while let Some(at) = find_kept(bytes, from) {
        text.push_str(&valid[from..at]);
        text.extend(bytes[at..at + 4].iter().map(|&b| kept_char(b)));
        from = at + 4;
    }
    text.push_str(&valid[from..]);
}

/// The first character of the kept range (U+10FF80..=U+10FFFF, UTF-8 `F4 8F BE|BF xx`) in
/// valid UTF-8 `bytes` at or after `from`.
fn find_kept(bytes: &[u8], from: usize) -> Option<usize> {
    memchr::memmem::find_iter(&bytes[from..], &[0xF4, 0x8F])
        .map(|i| from + i)
        .find(|&i| matches!(bytes.get(i + 2), Some(0xBE | 0xBF)))
}

/// The character that keeps byte `b` (0x80..=0xFF).
fn kept_char(b: u8) -> char {
    char::from_u32(0x10FF00 + u32::from(b)).expect("U+10FF80..=U+10FFFF are characters")
}

/// The byte a character of [`NonUtf8::Keep`] stands for, or `None` for any other character.
pub fn kept_byte(c: char) -> Option<u8> {
    let c = u32::from(c);
    (0x10FF80..=0x10FFFF)
        .contains(&c)
        .then(|| (c - 0x10FF00) as u8)
}

/// The bytes that text decoded with [`NonUtf8::Keep`] stands for: each kept character becomes
/// its byte again, all else is UTF-8. For every byte string `b`,
/// `encode(&decode(b)?.text) == b`. Text without kept characters comes back as it is.
pub fn encode(text: &str) -> Cow<'_, [u8]> {
    let bytes = text.as_bytes();
    if memchr::memchr(0xF4, bytes).is_none() {
        return Cow::Borrowed(bytes);
    }
    let mut out = Vec::with_capacity(bytes.len());
    let taken = encode_chunk(bytes, &mut out);
    debug_assert_eq!(taken, bytes.len(), "a &str ends on a character boundary");
    Cow::Owned(out)
}

/// [`encode`] for a stream of UTF-8 cut into chunks anywhere: appends what `chunk` stands for
/// to `out` and returns how many bytes of `chunk` it took. The rest (at most 3 bytes: the start
/// of a kept character cut by the chunk's end) must come again in front of the next chunk.
pub fn encode_chunk(chunk: &[u8], out: &mut Vec<u8>) -> usize {
    let mut from = 0;
    for at in memchr::memchr_iter(0xF4, chunk) {
        if at < from {
            continue;
        }
        match chunk.get(at..(at + 4).min(chunk.len())) {
            Some(&[0xF4, 0x8F, third @ (0xBE | 0xBF), last]) => {
                out.extend_from_slice(&chunk[from..at]);
                out.push(if third == 0xBE { last } else { last + 0x40 });
                from = at + 4;
            }
            // Cut by the end of the chunk, and may still be a kept character.
            Some([0xF4] | [0xF4, 0x8F] | [0xF4, 0x8F, 0xBE | 0xBF]) => {
                out.extend_from_slice(&chunk[from..at]);
                return at;
            }
            _ => {}
        }
    }
    out.extend_from_slice(&chunk[from..]);
    chunk.len()
}

fn invalid_utf8(bytes: &[u8]) -> ParseError {
    let e = std::str::from_utf8(bytes).expect_err("only called on invalid UTF-8");
    let byte = e.valid_up_to();
    let before = &bytes[..byte];
    let line = 1
        + before.iter().filter(|&&b| b == b'\n').count()
        + before
            .windows(2)
            .filter(|w| w[0] == b'\r' && w[1] != b'\n')
            .count()
        + usize::from(before.last() == Some(&b'\r'));
    let end = byte + e.error_len().unwrap_or(bytes.len() - byte);
    ParseError::new(ErrorKind::InvalidUtf8 { line, byte }, Span::new(byte, end))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    fn gzip(data: &[u8]) -> Vec<u8> {
        let mut e = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
        e.write_all(data).unwrap();
        e.finish().unwrap()
    }

    fn with(non_utf8: NonUtf8) -> Options {
        Options {
            non_utf8,
            ..Options::default()
        }
    }

    #[test]
    fn gzip_is_detected_by_magic_and_inflated() {
        let z = gzip(b"#VRML V2.0 utf8\nGroup {}\n");
        assert_eq!(
            decode(&z, &Options::default()).unwrap().text,
            "#VRML V2.0 utf8\nGroup {}\n"
        );
    }

    #[test]
    fn a_gzip_bomb_stops_at_the_limit() {
        let z = gzip(&vec![b' '; 10_000_000]);
        let options = Options {
            max_decompressed_bytes: 1_000_000,
            ..Options::default()
        };
        let e = decode(&z, &options).unwrap_err();
        assert!(
            matches!(
                e.kind,
                ErrorKind::TooLarge {
                    limit: 1_000_000,
                    ..
                }
            ),
            "{e}"
        );
    }

    #[test]
    fn a_small_gzip_cannot_inflate_past_its_ratio() {
        // 200 MB of "0 " compresses to about 200 kB: over 100 times its size.
        let z = gzip(&b"0 ".repeat(100_000_000));
        let e = decode(&z, &Options::default()).unwrap_err();
        assert!(matches!(e.kind, ErrorKind::TooLarge { .. }), "{e}");
        // A real-world ratio passes.
        let z = gzip(b"#VRML V2.0 utf8\nGroup {}\n");
        assert!(decode(&z, &Options::default()).is_ok());
    }

    #[test]
    fn corrupt_gzip_is_an_error() {
        let mut z = gzip(b"#VRML V2.0 utf8\nGroup {}\n");
        z.truncate(z.len() - 6);
        assert!(matches!(
            decode(&z, &Options::default()).unwrap_err().kind,
            ErrorKind::Gzip(_)
        ));
    }

    #[test]
    fn plain_utf8_is_borrowed_and_reports_nothing() {
        let decoded = decode("# café\n".as_bytes(), &Options::default()).unwrap();
        assert!(matches!(decoded.text, Cow::Borrowed("# café\n")));
        assert_eq!(decoded.not_utf8, None);
        let owned = decode_owned("# café\n".into(), &Options::default()).unwrap();
        assert_eq!(owned.text, "# café\n");
        assert_eq!(encode(&owned.text), "# café\n".as_bytes());
    }

    #[test]
    fn bytes_that_are_not_utf8_are_kept_and_encode_gives_them_back() {
        let bytes = b"#VRML V2.0 utf8\n# caf\xe9 \x83\x8d\x83{\x83b\x83g\n";
        let decoded = decode(bytes, &Options::default()).unwrap();
        let found = decoded.not_utf8.unwrap();
        assert_eq!((found.bytes, found.first), (6, 21));
        assert_eq!(found.handled, NonUtf8::Keep);
        assert!(
            decoded
                .text
                .starts_with("#VRML V2.0 utf8\n# caf\u{10FFE9} \u{10FF83}")
        );
        assert_eq!(*encode(&decoded.text), bytes[..]);
        let owned = decode_owned(bytes.to_vec(), &Options::default()).unwrap();
        assert_eq!(owned, decoded);
    }

    #[test]
    fn keeping_is_lossless_for_any_bytes_even_the_kept_range_itself() {
        // A valid character of the kept range beside the bytes it would be confused with.
        let mut bytes = "a\u{10FFE9}b".as_bytes().to_vec();
        bytes.extend_from_slice(b"\xe9\xf4\x8f\xbe");
        let decoded = decode(&bytes, &Options::default()).unwrap();
        assert_eq!(decoded.not_utf8.unwrap().bytes, 4);
        assert_eq!(*encode(&decoded.text), bytes[..]);
        // Valid UTF-8 with such a character alone is escaped too, and reported as nothing.
        let decoded = decode("x\u{10FFFF}".as_bytes(), &Options::default()).unwrap();
        assert_eq!(decoded.not_utf8, None);
        assert_eq!(decoded.text.chars().count(), 5);
        assert_eq!(*encode(&decoded.text), *"x\u{10FFFF}".as_bytes());
        // Pseudo-random byte strings.
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        for _ in 0..2000 {
            let len = (state % 64) as usize;
            let bytes: Vec<u8> = (0..len)
                .map(|_| {
                    state ^= state << 13;
                    state ^= state >> 7;
                    state ^= state << 17;
                    [b'a', 0xF4, 0x8F, 0xBE, 0xBF, 0xE9, 0x80, 0xC3, 0xA9][(state % 9) as usize]
                })
                .collect();
            let decoded = decode(&bytes, &Options::default()).unwrap();
            assert_eq!(*encode(&decoded.text), bytes[..], "{bytes:x?}");
        }
    }

    #[test]
    fn encode_chunk_takes_a_stream_cut_anywhere() {
        let text = decode(b"ab\xe9\xfc cd\xff", &Options::default())
            .unwrap()
            .text;
        let bytes = text.as_bytes();
        for cut in 0..=bytes.len() {
            let mut out = Vec::new();
            let taken = encode_chunk(&bytes[..cut], &mut out);
            assert!(cut - taken <= 3);
            let mut rest = bytes[taken..cut].to_vec();
            rest.extend_from_slice(&bytes[cut..]);
            assert_eq!(encode_chunk(&rest, &mut out), rest.len());
            assert_eq!(out, b"ab\xe9\xfc cd\xff", "cut at {cut}");
        }
    }

    #[test]
    fn a_named_encoding_decodes_the_bytes_into_unicode() {
        let sjis = b"# \x83\x8d\x83{\x83b\x83g\n";
        let decoded = decode(sjis, &with(NonUtf8::Decode(encoding_rs::SHIFT_JIS))).unwrap();
        assert_eq!(decoded.text, "# ロボット\n");
        let found = decoded.not_utf8.unwrap();
        assert_eq!((found.first, found.malformed), (2, false));
        let latin1 = encoding_rs::Encoding::for_label(b"latin1").unwrap();
        let decoded = decode(b"caf\xe9", &with(NonUtf8::Decode(latin1))).unwrap();
        assert_eq!(decoded.text, "café");
        // Valid UTF-8 stays UTF-8.
        let decoded = decode("café".as_bytes(), &with(NonUtf8::Decode(latin1))).unwrap();
        assert_eq!((decoded.text.as_ref(), decoded.not_utf8), ("café", None));
        // Bytes that are not Shift_JIS either.
        let decoded = decode(
            b"a\x81\x20b\xff",
            &with(NonUtf8::Decode(encoding_rs::SHIFT_JIS)),
        );
        assert!(decoded.unwrap().not_utf8.unwrap().malformed);
    }

    #[test]
    fn invalid_utf8_can_be_replaced_or_refused() {
        let e = decode(b"#VRML V2.0 utf8\n# caf\xe9\n", &with(NonUtf8::Refuse)).unwrap_err();
        assert_eq!(e.kind, ErrorKind::InvalidUtf8 { line: 2, byte: 21 });
        let decoded = decode(b"# caf\xe9\xe9 x\xff", &with(NonUtf8::Replace)).unwrap();
        assert_eq!(decoded.text, "# caf\u{FFFD}\u{FFFD} x\u{FFFD}");
        assert_eq!(decoded.not_utf8.unwrap().bytes, 3);
    }
}
