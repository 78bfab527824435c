//! Bytes to text: gzip detection and inflation with a size limit, UTF-8 validation.

use crate::error::{ErrorKind, ParseError};
use crate::{Options, Span};
use std::borrow::Cow;
use std::io::Read;

/// The bytes of a `.wrl`, `.wrl.gz` or `.wrz` file as text, ready for [`crate::parse_with`].
///
/// * gzip is recognised by its magic bytes (`1f 8b`), whatever the file is called, and inflated
///   up to `Options::max_decompressed_bytes` (a small gzip must not become gigabytes);
/// * a UTF-8 byte order mark is kept: the parser accepts it before the header, so the lossless
///   round trip still holds;
/// * invalid UTF-8 is an error naming its line and byte, unless `Options::lossy_utf8` is set, in
///   which case each invalid sequence becomes U+FFFD. Real files carry Latin-1 or Shift-JIS bytes
///   in comments and strings; reading them lossily keeps the scene and loses only those
///   characters. (A caller who must keep the bytes can map them itself, e.g. Latin-1 to `char`,
///   before calling [`crate::parse`].)
pub fn decode<'b>(bytes: &'b [u8], options: &Options) -> Result<Cow<'b, str>, ParseError> {
    if bytes.len() as u64 > options.max_input_bytes {
        return Err(too_large(
            bytes.len() as u64,
            options.max_input_bytes,
            "the input",
            "Options::max_input_bytes",
        ));
    }
    let bytes: Cow<'b, [u8]> = if bytes.starts_with(&[0x1f, 0x8b]) {
        let by_ratio = (bytes.len() as u64)
            .saturating_mul(options.max_inflation)
            .max(64 << 20);
        Cow::Owned(inflate(
            bytes,
            options.max_decompressed_bytes.min(by_ratio),
        )?)
    } else {
        Cow::Borrowed(bytes)
    };
    match bytes {
        Cow::Borrowed(b) => text(b, options.lossy_utf8).map(|s| match s {
            Cow::Borrowed(s) => Cow::Borrowed(s),
            Cow::Owned(s) => Cow::Owned(s),
        }),
        Cow::Owned(b) => match String::from_utf8(b) {
            Ok(s) => Ok(Cow::Owned(s)),
            Err(e) => text(e.as_bytes(), options.lossy_utf8).map(|s| Cow::Owned(s.into_owned())),
        },
    }
}

/// [`decode`] for bytes the caller owns: plain UTF-8 becomes the `String` without a copy (what
/// a command reading a 50 MB file wants). On error the bytes come back, to show the error on.
pub fn decode_owned(bytes: Vec<u8>, options: &Options) -> Result<String, (ParseError, Vec<u8>)> {
    if is_gzip(&bytes) || bytes.len() as u64 > options.max_input_bytes {
        return match decode(&bytes, options) {
            Ok(text) => Ok(text.into_owned()),
            Err(e) => Err((e, bytes)),
        };
    }
    String::from_utf8(bytes).or_else(|e| {
        let bytes = e.into_bytes();
        match decode(&bytes, options) {
            Ok(text) => Ok(text.into_owned()),
            Err(e) => Err((e, bytes)),
        }
    })
}

/// Whether `bytes` start with the gzip magic number.
pub fn is_gzip(bytes: &[u8]) -> bool {
    bytes.starts_with(&[0x1f, 0x8b])
}

fn too_large(size: u64, limit: u64, what: &'static str, option: &'static str) -> ParseError {
    ParseError::too_large(size, limit, what, option, Span::default())
}

fn inflate(bytes: &[u8], limit: u64) -> Result<Vec<u8>, ParseError> {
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

fn text(bytes: &[u8], lossy: bool) -> Result<Cow<'_, str>, ParseError> {
    match std::str::from_utf8(bytes) {
        Ok(s) => Ok(Cow::Borrowed(s)),
        Err(_) if lossy => Ok(String::from_utf8_lossy(bytes)),
        Err(e) => {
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
            Err(ParseError::new(
                ErrorKind::InvalidUtf8 { line, byte },
                Span::new(byte, end),
            ))
        }
    }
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

    #[test]
    fn gzip_is_detected_by_magic_and_inflated() {
        let z = gzip(b"#VRML V2.0 utf8\nGroup {}\n");
        assert_eq!(
            decode(&z, &Options::default()).unwrap(),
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
    fn invalid_utf8_names_line_and_byte() {
        let e = decode(b"#VRML V2.0 utf8\n# caf\xe9\n", &Options::default()).unwrap_err();
        assert_eq!(e.kind, ErrorKind::InvalidUtf8 { line: 2, byte: 21 });
        let lossy = Options {
            lossy_utf8: true,
            ..Options::default()
        };
        assert_eq!(decode(b"# caf\xe9", &lossy).unwrap(), "# caf\u{FFFD}");
    }
}
