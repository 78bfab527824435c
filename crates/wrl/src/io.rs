//! Reading inputs (files or `-`, gzip or not, in any encoding) and writing outputs: the one
//! place every command reads and writes through.
//!
//! Outputs are written atomically: into a temporary file beside the target, renamed over it
//! once everything is written, so a failed write (a full disk) leaves the old file as it was
//! and no partial file. Names ending in `.gz` or `.wrz` (any case) are written gzip-compressed.
//! What was read with its non-UTF-8 bytes kept is written with those bytes given back
//! ([`vrml_parser::encode`]).

use crate::Outcome;
use crate::report::Reporter;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use vrml_parser::encoding_rs::Encoding;
use vrml_parser::{NonUtf8, NotUtf8, Options};
use vrml_runtime::Diagnostic;

/// How input bytes that are not UTF-8 are read (shared by the commands that read files).
#[derive(clap::Args, Clone, Debug, Default)]
pub struct InputArgs {
    /// The encoding of files whose bytes are not UTF-8 (shift_jis, latin1, euc-jp, gbk, ...:
    /// any WHATWG label). Their text is decoded, and what is written from it is UTF-8. Without
    /// it, such bytes are kept as they are, byte for byte, with one warning per file.
    #[arg(long, value_name = "NAME", value_parser = encoding)]
    pub encoding: Option<&'static Encoding>,
    /// Replace bytes that are not UTF-8 by U+FFFD.
    #[arg(long, conflicts_with = "encoding")]
    pub lossy: bool,
}

fn encoding(label: &str) -> Result<&'static Encoding, String> {
    Encoding::for_label(label.trim().as_bytes()).ok_or_else(|| {
        format!("unknown encoding `{label}` (try shift_jis, latin1, euc-jp, gbk, windows-1252)")
    })
}

impl InputArgs {
    /// The parser's options for these flags.
    pub fn options(&self) -> Options {
        Options {
            non_utf8: self.non_utf8(),
            ..Options::default()
        }
    }

    /// What happens to bytes that are not UTF-8.
    pub fn non_utf8(&self) -> NonUtf8 {
        match (self.encoding, self.lossy) {
            (Some(encoding), _) => NonUtf8::Decode(encoding),
            (None, true) => NonUtf8::Replace,
            (None, false) => NonUtf8::Keep,
        }
    }
}

/// An input file read into memory and decoded to text.
pub struct Input {
    /// The name to show in messages (`-` is shown as `<stdin>`).
    pub name: String,
    /// The decoded text.
    pub text: String,
    /// Bytes that were not UTF-8, if any.
    pub not_utf8: Option<NotUtf8>,
    /// Whether bytes that are not UTF-8 were kept: what is written from this text must go
    /// through [`vrml_parser::encode`] (see [`Output::keep`]).
    pub kept: bool,
    /// Whether the file was gzip-compressed.
    pub gzip: bool,
}

/// Read `path` (`-` for standard input). An I/O error is printed and gives `Err(Failed)`; a
/// decoding error (bad gzip, too large) is reported and gives `Err(Errors)`.
pub fn read(path: &str, options: &Options, reporter: &mut Reporter) -> Result<Input, Outcome> {
    let name = if path == "-" {
        "<stdin>".to_string()
    } else {
        path.to_string()
    };
    let mut bytes = Vec::new();
    let read = if path == "-" {
        std::io::stdin().read_to_end(&mut bytes).map(|_| ())
    } else {
        std::fs::File::open(path)
            .and_then(|mut f| f.read_to_end(&mut bytes))
            .map(|_| ())
    };
    if let Err(e) = read {
        eprintln!("wrl: cannot read {name}: {e}");
        return Err(Outcome::Failed);
    }
    let kept = options.non_utf8 == NonUtf8::Keep;
    let gzip = vrml_parser::is_gzip(&bytes);
    // The bytes become the text without a copy (a big file is read once, kept once).
    match vrml_parser::decode_owned(bytes, options) {
        Ok(decoded) => Ok(Input {
            name,
            text: decoded.text.into_owned(),
            not_utf8: decoded.not_utf8,
            kept,
            gzip,
        }),
        Err((e, _)) => {
            reporter.parse_error(&name, "", &e);
            Err(Outcome::Errors)
        }
    }
}

impl Input {
    /// The warning about bytes that are not UTF-8, once per file, if there is one.
    pub fn warning(&self) -> Option<vrml_parser::Warning> {
        self.not_utf8.and_then(|found| found.warning())
    }

    /// Parse the text. Gives the document and the diagnostics found so far (the warning about
    /// bytes that are not UTF-8, the parser's warnings), for the caller to report with its own;
    /// a syntax error is reported with them and gives `Err(Errors)`.
    pub fn parse(
        &self,
        options: &Options,
        reporter: &mut Reporter,
    ) -> Result<(vrml_parser::Document<'_>, Vec<Diagnostic>), Outcome> {
        let mut found: Vec<Diagnostic> = self.warning().iter().map(Diagnostic::from).collect();
        match vrml_parser::parse_with(&self.text, options) {
            Ok(document) => {
                found.extend(document.warnings.iter().map(Diagnostic::from));
                Ok((document, found))
            }
            Err(e) => {
                found.push(Diagnostic::from(&e));
                reporter.report((&self.name, &self.text), &[], &found);
                Err(Outcome::Errors)
            }
        }
    }

    /// Where output made from this input goes: written with kept bytes given back.
    pub fn output<'p>(&self, path: Option<&'p str>) -> Output<'p> {
        Output {
            keep: self.kept,
            ..Output::plain(path)
        }
    }
}

/// Where to write: a file, or standard output (`None` or `-`).
#[derive(Clone, Copy, Debug)]
pub struct Output<'p> {
    /// The file; `None` or `-` is standard output.
    pub path: Option<&'p str>,
    /// Give back bytes kept from an input that was not UTF-8 ([`vrml_parser::encode`]).
    pub keep: bool,
    /// Compress with gzip (by default when the name ends in `.gz` or `.wrz`, any case).
    pub gzip: bool,
}

impl Output<'_> {
    /// Standard output or `path`, for text that has no kept bytes.
    pub fn plain(path: Option<&str>) -> Output<'_> {
        Output {
            path,
            keep: false,
            gzip: path.is_some_and(|p| p != "-" && is_gzip_name(Path::new(p))),
        }
    }

    fn name(&self) -> &str {
        match self.path {
            None | Some("-") => "<stdout>",
            Some(path) => path,
        }
    }

    /// Write `text`.
    pub fn write(&self, text: &str) -> Result<(), Outcome> {
        self.stream(|w| w.write_all(text.as_bytes()))
    }

    /// Write what `produce` writes (for output too big to hold twice), atomically when it is a
    /// file.
    pub fn stream(
        &self,
        produce: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
    ) -> Result<(), Outcome> {
        let result = match self.path {
            None | Some("-") => write_chain(std::io::stdout().lock(), false, self.keep, produce),
            Some(path) => write_file(Path::new(path), self.gzip, self.keep, produce),
        };
        result.map_err(|e| {
            // A closed pipe (`wrl fmt x | head`) is not worth a message.
            if e.kind() != std::io::ErrorKind::BrokenPipe {
                eprintln!("wrl: cannot write {}: {e}", self.name());
            }
            Outcome::Failed
        })
    }
}

/// Whether a file of this name is written gzip-compressed.
pub fn is_gzip_name(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("gz") || e.eq_ignore_ascii_case("wrz"))
}

fn write_file(
    path: &Path,
    gzip: bool,
    keep: bool,
    produce: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let existing = std::fs::metadata(path).ok();
    let replacing = existing.is_some();
    // A device or a FIFO (`-o /dev/null`, a pipe) cannot be replaced by a rename: write into it.
    if let Some(meta) = &existing
        && !meta.is_file()
    {
        let file = std::fs::OpenOptions::new().write(true).open(path)?;
        return write_chain(file, gzip, keep, produce);
    }
    // Replace what a symbolic link points to, not the link.
    let target: PathBuf = match existing {
        Some(_) => std::fs::canonicalize(path)?,
        None => path.to_path_buf(),
    };
    let dir = match target.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => dir,
        _ => Path::new("."),
    };
    let mut builder = tempfile::Builder::new();
    let file_name = target.file_name().unwrap_or_default().to_string_lossy();
    let prefix = format!(".{file_name}.");
    builder.prefix(&prefix).suffix(".tmp");
    // The new file gets the old one's permissions, or the usual ones (0666 less the umask)
    // rather than the temporary file's 0600.
    if let Some(permissions) = existing
        .map(|meta| meta.permissions())
        .or_else(new_file_permissions)
    {
        builder.permissions(permissions);
    }
    let temp = builder.tempfile_in(dir)?;
    // On any error the temporary file is removed when `temp` is dropped.
    write_chain(temp.as_file(), gzip, keep, produce)?;
    // On disk before it takes an old file's place: after a crash, the old file or the new.
    // A new file has no old one to keep, and the flush would cost more than writing: a
    // converted big mesh is renamed into place as the kernel has it.
    if replacing {
        temp.as_file().sync_all()?;
    }
    temp.persist(&target).map_err(|e| e.error)?;
    Ok(())
}

#[cfg(unix)]
fn new_file_permissions() -> Option<std::fs::Permissions> {
    use std::os::unix::fs::PermissionsExt;
    Some(std::fs::Permissions::from_mode(0o666))
}

#[cfg(not(unix))]
fn new_file_permissions() -> Option<std::fs::Permissions> {
    None
}

/// `produce` → (kept bytes given back) → (gzip) → a 1 MiB buffer → `sink`.
fn write_chain(
    sink: impl Write,
    gzip: bool,
    keep: bool,
    produce: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let mut buffered = std::io::BufWriter::with_capacity(1 << 20, sink);
    if gzip {
        let mut z = flate2::write::GzEncoder::new(&mut buffered, flate2::Compression::default());
        encoded(&mut z, keep, produce)?;
        z.finish()?;
    } else {
        encoded(&mut buffered, keep, produce)?;
    }
    buffered.flush()
}

fn encoded(
    w: &mut dyn Write,
    keep: bool,
    produce: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> std::io::Result<()> {
    if !keep {
        return produce(w);
    }
    let mut kept = Kept {
        inner: w,
        carry: Vec::new(),
        out: Vec::new(),
    };
    produce(&mut kept)?;
    // A stream of whole characters leaves nothing behind; anything else goes out as it is.
    kept.inner.write_all(&kept.carry)
}

/// A writer that gives back the bytes [`vrml_parser::NonUtf8::Keep`] kept, for chunks cut
/// anywhere.
struct Kept<'w> {
    inner: &'w mut dyn Write,
    /// The start of a kept character cut by the end of the last chunk.
    carry: Vec<u8>,
    out: Vec<u8>,
}

impl Write for Kept<'_> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        if self.carry.is_empty() && memchr::memchr(0xF4, buf).is_none() {
            self.inner.write_all(buf)?;
            return Ok(buf.len());
        }
        let mut chunk = std::mem::take(&mut self.carry);
        chunk.extend_from_slice(buf);
        self.out.clear();
        let taken = vrml_parser::encode_chunk(&chunk, &mut self.out);
        self.carry = chunk[taken..].to_vec();
        self.inner.write_all(&self.out)?;
        Ok(buf.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.inner.flush()
    }
}
