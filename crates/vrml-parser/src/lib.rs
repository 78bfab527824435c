//! A lossless parser for VRML97 (ISO/IEC 14772-1:1997, classic UTF-8 encoding).
//!
//! ```
//! let source = "#VRML V2.0 utf8\nShape { geometry Box { size 1 2 3 } } # a box\n";
//! let document = vrml_parser::parse(source).unwrap();
//! assert_eq!(document.to_string(), source); // lossless, byte for byte
//! let pretty = vrml_parser::canonical(&document);
//! assert!(pretty.contains("geometry Box {"));
//! ```
//!
//! # Guarantees
//! * Every input that parses prints back byte for byte (`document.to_string() == source`):
//!   comments, commas, CR/LF/CRLF, number spelling and a missing final newline included.
//! * A run of numbers is one [`Token`], never one per number: the tree of a file that is mostly
//!   coordinates costs a small fraction of its size, and parsing is one linear pass.
//! * No input makes the parser panic, recurse without bound or allocate beyond a small multiple
//!   of its size: nesting stops at [`Options::max_depth`] with [`ErrorKind::TooDeep`].
//! * Errors carry a byte span; [`ParseError::render`] gives `path:line:col`, the line and a caret;
//!   a [`SourceFile`] renders any number of diagnostics in time linear in their number.
//! * Bytes that are not UTF-8 (Latin-1, Shift-JIS) are kept by [`decode`] and given back by
//!   [`encode`], byte for byte, or decoded from a named encoding ([`NonUtf8`]).
//! * [`Edits`] (set a field, add one, remove a field or a node, rename a DEF) change only the
//!   bytes they must: every byte outside their splices is the source's, and the result parses.
//!
//! # Limitations
//! * The tree is syntax only: it does not know node or field types (the `vrml-runtime` crate
//!   types values and resolves PROTOs). A field value is kept as the atoms it is written with.
//! * Recovery stops at the first error (VRML has no separators to resynchronise on).
//! * Edits address the document as parsed (to edit the result again, parse it again) and know
//!   the syntax only: whether a value fits its field is for the resolver.

#![forbid(unsafe_code)]

mod canonical;
mod code;
mod decode;
mod edit;
mod error;
mod header;
mod lexer;
mod lossless;
pub mod numbers;
mod parser;
mod render;
mod scan;
mod tree;
mod types;
pub mod write;

pub use canonical::canonical;
pub use code::Code;
pub use decode::{
    Decoded, NonUtf8, NotUtf8, decode, decode_owned, encode, encode_chunk, is_gzip, kept_byte,
};
pub use edit::{Def, EditError, Edits, Splice};
pub use encoding_rs;
pub use error::{ErrorKind, Label, ParseError, Warning};
pub use render::{MAX_SNIPPET, Severity, SourceFile, line_col, render, shown};
pub use tree::*;
pub use types::{AccessKind, FieldType};

/// Limits and switches for reading a file. Every limit has a default that real files never reach.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    /// Deepest nesting of nodes, lists and PROTO bodies (default 512). Real files stay below 50;
    /// the limit keeps recursion within the stack of a 2 MiB thread.
    pub max_depth: usize,
    /// Largest input accepted by [`decode`], compressed or not (default 2 GiB).
    pub max_input_bytes: u64,
    /// Largest text a gzip input may inflate to (default 2 GiB).
    pub max_decompressed_bytes: u64,
    /// How many times its own size a gzip input may inflate to, beyond the first 64 MiB
    /// (default 100). VRML compresses 3 to 10 times; a bomb compresses a thousand times, so a
    /// small gzip cannot become gigabytes.
    pub max_inflation: u64,
    /// What [`decode`] does with bytes that are not UTF-8 (default [`NonUtf8::Keep`]: keep them,
    /// byte for byte, through [`encode`]).
    pub non_utf8: NonUtf8,
    /// Longest name (node, field, type, DEF) in bytes (default 4096).
    pub max_name_bytes: usize,
    /// Longest string in bytes, quotes included (default 64 MiB: inline Script code fits).
    pub max_string_bytes: usize,
    /// Accept a file without the `#VRML V2.0 utf8` line, with a warning (default false). The
    /// parts of a robot model that a main file Inlines often have none; a file on its own
    /// without a header is more likely not VRML at all.
    pub header_optional: bool,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            max_depth: 512,
            max_input_bytes: 2 << 30,
            max_decompressed_bytes: 2 << 30,
            max_inflation: 100,
            non_utf8: NonUtf8::Keep,
            max_name_bytes: 4096,
            max_string_bytes: 64 << 20,
            header_optional: false,
        }
    }
}

/// Whether `s` is a name VRML97 accepts for a node, field or type: an Id of A.3 that is not one
/// of the reserved words of 4.3.1. Printers use it to tell which names they can write.
pub fn is_name(s: &str) -> bool {
    let bytes = s.as_bytes();
    bytes.first().is_some_and(|&b| lexer::is_id_first(b))
        && bytes.iter().all(|&b| lexer::is_id_rest(b))
        && !parser::is_keyword(s)
}

/// Parse VRML97 text with the default [`Options`].
pub fn parse(source: &str) -> Result<Document<'_>, ParseError> {
    parse_with(source, &Options::default())
}

/// Parse one field value written alone (`1 2 3`, `[ "a" "b" ]`, `Box { size 1 2 3 }`,
/// `USE Name`), with nothing around it but trivia: what an edit puts into a document. Spans
/// are offsets into `text`.
///
/// ```
/// let value = vrml_parser::parse_value("[ \"a\" \"b\" ]", &Default::default()).unwrap();
/// assert!(matches!(value, vrml_parser::Value::List(_)));
/// assert!(vrml_parser::parse_value("\"a\" \"b\"", &Default::default()).is_err());
/// ```
pub fn parse_value<'s>(text: &'s str, options: &Options) -> Result<Value<'s>, ParseError> {
    parser::Parser::new(text, 0, options).value_alone()
}

/// Parse VRML97 text. For bytes (gzip, BOM, encodings) call [`decode`] first.
pub fn parse_with<'s>(source: &'s str, options: &Options) -> Result<Document<'s>, ParseError> {
    let mut warnings = Vec::new();
    let header_end = header::header(source, options.header_optional, &mut warnings)?;
    let mut parser = parser::Parser::new(source, header_end, options);
    let statements = parser.statements(lexer::Kind::Eof)?;
    let end = parser.rest();
    warnings.append(&mut parser.warnings);
    Ok(Document {
        source,
        header: &source[..header_end],
        statements,
        end,
        warnings,
    })
}
