//! X3D content under a VRML97 header (what X3D-era tools such as Titania write and browsers
//! read): an error by default, as VRML97 and OpenVRML's bad suite have it, whose message names
//! the switch; with `Options::allow_x3d` a warning, and the content is carried through as
//! written (an SFDouble stays an SFDouble, an IMPORT stays an IMPORT).
//!
//! What the switch covers, each decided where it is met: the X3D field types and access
//! keywords in PROTO, EXTERNPROTO and Script declarations (here), exposedField in a Script
//! (`node.rs`), fields an EXTERNPROTO does not declare (`proto.rs`), NULL in an MFNode list
//! (`fields.rs`), ROUTEs that name IMPORTed nodes and X3D's `LOD.level_changed` (`route.rs`),
//! and the IMPORT and EXPORT statements themselves (`mod.rs`).

use super::{Resolver, Scope};
use crate::scene::Location;
use vrml_parser::{AccessKind, Code, Declaration};

impl<'a> Resolver<'a, '_> {
    /// X3D content at `location`, described by `what`: with `allow_x3d` a warning and `true`
    /// (read it), without it an error that names the switch and `false`.
    pub fn x3d(&mut self, code: Code, location: Location, what: &str) -> bool {
        if self.options.allow_x3d {
            self.warn(
                code,
                location,
                format!("{what}: X3D content, kept (--allow-x3d)"),
            );
            true
        } else {
            self.error(
                code,
                location,
                format!("{what} (X3D content: --allow-x3d reads it with a warning)"),
            );
            false
        }
    }

    /// The X3D parts of a declaration (its type, its access keyword), each reported by
    /// [`Resolver::x3d`]; `true` when the declaration is to be read.
    pub fn x3d_declaration(&mut self, d: &'a Declaration<'a>, scope: &Scope<'a, '_>) -> bool {
        let mut ok = true;
        if AccessKind::from_keyword(d.access_token.text).is_none() {
            ok &= self.x3d(
                Code::X3d,
                scope.at(d.access_token.span()),
                &format!(
                    "`{}` is X3D's name for `{}`, not a VRML97 keyword",
                    d.access_token.text, d.access
                ),
            );
        }
        if d.field_type.is_x3d() {
            ok &= self.x3d(
                Code::X3d,
                scope.at(d.type_token.span()),
                &format!("`{}` is not a VRML97 field type", d.type_token.text),
            );
        }
        ok
    }
}
