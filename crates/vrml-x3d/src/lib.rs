//! VRML97 to X3D: the XML encoding (ISO/IEC 19776-1, `.x3d`) and the classic VRML encoding
//! (ISO/IEC 19776-2, `.x3dv`), X3D version 3.3 (ISO/IEC 19775-1:2013).
//!
//! ```
//! let text = r#"#VRML V2.0 utf8
//! PROTO Ball [ field SFFloat r 1 ] { Shape { geometry Sphere { radius IS r } } }
//! DEF S Switch { whichChoice 0 choice Ball { r 2 } }  # a comment
//! Script { url "javascript: function f() { return 1 < 2; }" }
//! "#;
//! let document = vrml_parser::parse(text).unwrap();
//! let converted = vrml_x3d::convert(&document, &vrml_x3d::Options::default());
//! let xml = vrml_x3d::write(&converted.x3d, vrml_x3d::Encoding::Xml);
//! assert!(xml.contains(r#"<X3D profile="Immersive" version="3.3""#));
//! assert!(xml.contains(r#"<field accessType="initializeOnly" type="SFFloat" name="r" value="1"/>"#));
//! assert!(xml.contains("<connect nodeField=\"radius\" protoField=\"r\"/>"));
//! assert!(xml.contains("<![CDATA[ecmascript: function f() { return 1 < 2; }]]>"));
//! assert!(xml.contains("<!-- a comment -->"));
//! let classic = vrml_x3d::write(&converted.x3d, vrml_x3d::Encoding::Classic);
//! assert!(classic.starts_with("#X3D V3.3 utf8\nPROFILE Immersive\n"));
//! assert!(classic.contains("  children [\n    Ball {\n      r 2\n    }\n  ]")); // was Switch.choice
//! ```
//!
//! Two front ends fill one model ([`X3d`]), and two writers print it:
//! * [`convert`] reads the syntax tree: DEF/USE, PROTO, EXTERNPROTO, IS, ROUTEs, numbers as
//!   written and comments are kept (`ProtoDeclare`, `ExternProtoDeclare`, `ProtoInstance`,
//!   `fieldValue`, `IS`/`connect` in XML). Field types come from the built-in interfaces and the
//!   document's own declarations.
//! * [`flatten`] reads a resolved [`vrml_runtime::Scene`]: no prototypes, natives generated,
//!   DEF names only where a node is shared or routed (`wrl convert --expand`).
//! * [`write()`] / [`write_to`] print either [`Encoding`].
//!
//! # What changes from VRML97 to X3D
//! All in `names.rs`, `profile.rs` and the writers, each with its clause: the header and
//! `PROFILE` (the smallest standard profile that holds the scene, see [`Profile`]'s module
//! rule), `COMPONENT` statements beyond it; `Switch.choice` and `LOD.level` become `children`,
//! `Collision.collide` becomes `enabled`; access types `inputOnly`, `outputOnly`,
//! `initializeOnly`, `inputOutput`; `javascript:` and `vrmlscript:` become `ecmascript:`;
//! NavigationInfo.type is written when the file relied on VRML97's default (X3D's differs);
//! `containerField` is written where a node's default is not the field it stands in;
//! hexadecimal SFInt32/MFInt32 values are written in decimal; SFBool is `true`/`false` in XML.
//!
//! # Guarantees
//! * The XML is well-formed UTF-8, escaped by `quick-xml`: attribute values (quotes, `&`, `<`,
//!   tab/LF/CR as character references), MFString quoting (`\"`, `\\`), Script code in CDATA
//!   split at `]]>`, comments without `--`; characters XML 1.0 cannot hold (C0 controls other
//!   than tab, LF, CR) become U+FFFD.
//! * Both encodings carry the same scene: the same nodes, fields, DEF/USE sharing, prototypes
//!   and routes, in the same order.
//! * Writing streams: output of hundreds of MB is not held twice.
//! * No input makes conversion panic: a value that does not fit its field's type, or a node type
//!   that is neither standard nor declared, is written as it is with a warning.
//!
//! # Limitations
//! * [`convert`] expects a document that resolves (the `wrl` command resolves it first); it does
//!   not check values again.
//! * Comments are kept before the statement, field or declaration they were written before;
//!   comments inside a value move before its field, and XML keeps comments on fields among the
//!   node's child elements.
//! * DEF names are written as they are: XML validators that read DEF as an XML `ID` reject
//!   names that are not XML names, and names given twice (legal in VRML97).
//! * Fields of unknown node types have no known type: a single string is written as an
//!   SFString, a list of strings as an MFString.

#![forbid(unsafe_code)]

mod classic;
mod from_scene;
mod from_tree;
mod model;
mod names;
mod profile;
mod text;
mod xml;

pub use model::{
    Access, Declaration, ExternProto, Field, Init, Item, Node, NodeKind, NodeRef, Proto, Route,
    Statement, Value, X3d, X3dStatement,
};
pub use profile::{Component, Profile, node_component};

use std::io::{self, Write};

/// The two encodings.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Encoding {
    /// ISO/IEC 19776-1, `.x3d`.
    Xml,
    /// ISO/IEC 19776-2, `.x3dv`.
    Classic,
}

/// Switches of [`convert`] and [`flatten`].
#[derive(Clone, Debug)]
pub struct Options {
    /// Keep the file's comments ([`convert`]; default true).
    pub comments: bool,
    /// Write fields equal to their defaults too ([`flatten`]; default false).
    pub keep_defaults: bool,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            comments: true,
            keep_defaults: false,
        }
    }
}

/// A converted document and what the conversion warned about.
#[derive(Clone, Debug)]
pub struct Converted<'s> {
    /// The X3D scene, borrowing strings from the VRML source.
    pub x3d: X3d<'s>,
    /// Warnings (unknown node types, values that do not fit their type), pointing into the
    /// document's source.
    pub warnings: Vec<vrml_runtime::Diagnostic>,
}

/// Convert a VRML97 document to X3D as written: prototypes, DEF/USE, routes and comments kept.
pub fn convert<'s>(document: &vrml_parser::Document<'s>, options: &Options) -> Converted<'s> {
    from_tree::convert(document, options)
}

/// The X3D form of a resolved scene: prototypes expanded, natives generated.
pub fn flatten<'a>(scene: &'a vrml_runtime::Scene, options: &Options) -> X3d<'a> {
    from_scene::flatten(scene, options)
}

/// Write `x3d` in `encoding` to `out`.
pub fn write_to(x3d: &X3d<'_>, encoding: Encoding, out: &mut dyn Write) -> io::Result<()> {
    match encoding {
        Encoding::Xml => xml::write(x3d, out),
        Encoding::Classic => classic::write(x3d, out),
    }
}

/// `x3d` in `encoding`, as text.
pub fn write(x3d: &X3d<'_>, encoding: Encoding) -> String {
    let mut out = Vec::new();
    write_to(x3d, encoding, &mut out).expect("writing to memory does not fail");
    String::from_utf8(out).expect("both writers write UTF-8")
}
