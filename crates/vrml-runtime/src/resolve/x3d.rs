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
use crate::scene::{Location, RouteEnd, X3dStatement};
use vrml_parser::{AccessKind, Code, Declaration, Route, Token};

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
    /// [`Resolver::x3d`].
    pub fn x3d_declaration(&mut self, d: &'a Declaration<'a>, scope: &Scope<'a, '_>) {
        if AccessKind::from_keyword(d.access_token.text).is_none() {
            self.x3d(
                Code::X3d,
                scope.at(d.access_token.span()),
                &format!(
                    "`{}` is X3D's name for `{}`, not a VRML97 keyword",
                    d.access_token.text, d.access
                ),
            );
        }
        if d.field_type.is_x3d() {
            self.x3d(
                Code::X3d,
                scope.at(d.type_token.span()),
                &format!("`{}` is not a VRML97 field type", d.type_token.text),
            );
        }
    }

    /// Whether the scope is the main file's own, where nodes are the scene's (not a PROTO
    /// body's template, not a library file): the only place a kept statement can stay.
    fn in_scene(&self, scope: &Scope<'a, '_>) -> bool {
        self.saved.is_empty() && self.reading.is_empty() && scope.is.is_none()
    }

    /// PROFILE, COMPONENT, UNIT, META, IMPORT, EXPORT under a VRML97 header. The parser warned
    /// about each; with `allow_x3d` IMPORT and EXPORT are kept in the scene (so that ROUTEs to
    /// IMPORTed nodes can be), the others have no meaning in a VRML97 scene and are left out.
    /// Without the switch they are left out too (valid VRML97 files from Castle carry
    /// EXPORTs), and a ROUTE that names an IMPORTed node is the error.
    pub fn x3d_statement(
        &mut self,
        x: &'a vrml_parser::X3dStatement<'a>,
        scope: &mut Scope<'a, '_>,
    ) {
        let at = scope.at(x.keyword.span());
        let words: Vec<&'a str> = x.tokens.iter().map(|t| t.text).collect();
        let keyword = x.keyword.text;
        if keyword == "IMPORT" {
            // `IMPORT inline . exported [AS name]`
            let name = words.get(4).or(words.get(2)).copied().unwrap_or("");
            self.imported.push(name);
        }
        let kept = matches!(keyword, "IMPORT" | "EXPORT") && self.options.allow_x3d;
        if !kept {
            let message = format!(
                "X3D statement `{keyword}` has no meaning in VRML97; it is left out of the resolved scene"
            );
            self.warn(Code::X3d, at, message);
            return;
        }
        if !self.in_scene(scope) {
            self.warn(Code::X3d, at, format!("X3D statement `{keyword}` in a PROTO body: kept in X3D conversion, left out of the expanded scene (its names are per instance)"));
            return;
        }
        let node = words.first().copied().unwrap_or("");
        let Some(binding) = self.lookup(scope, node) else {
            let message = format!(
                "{keyword} names `{node}`, but there is no DEF `{node}` before it in this scope; left out"
            );
            self.warn(Code::X3d, scope.at(x.tokens[0].span()), message);
            return;
        };
        let statement = match (keyword, &words[..]) {
            ("IMPORT", [_, _, exported]) => X3dStatement::Import {
                inline: binding.node,
                exported: (*exported).into(),
                name: (*exported).into(),
            },
            ("IMPORT", [_, _, exported, _, name]) => X3dStatement::Import {
                inline: binding.node,
                exported: (*exported).into(),
                name: (*name).into(),
            },
            (_, [_]) => X3dStatement::Export {
                node: binding.node,
                name: None,
            },
            (_, [_, _, name]) => X3dStatement::Export {
                node: binding.node,
                name: Some((*name).into()),
            },
            _ => return,
        };
        self.x3d(Code::X3d, at, &format!("`{keyword}` (19775-1 4.9.3)"));
        self.scene.x3d.push(statement);
    }

    /// A ROUTE with an end that an IMPORT named: `true` when it was one (handled here: kept
    /// with `allow_x3d`, an error naming the switch without it).
    pub fn imported_route(&mut self, r: &'a Route<'a>, scope: &mut Scope<'a, '_>) -> bool {
        let imported =
            |t: &Token<'a>| self.imported.contains(&t.text) && !scope.defs.contains_key(t.text);
        let (from_imported, to_imported) = (imported(&r.from_node), imported(&r.to_node));
        if !from_imported && !to_imported {
            return false;
        }
        let name = if from_imported {
            r.from_node.text
        } else {
            r.to_node.text
        };
        let what = format!(
            "ROUTE names `{name}`, which an X3D IMPORT names (19775-1 4.9.3): an X3D browser binds it once the Inline has loaded"
        );
        if !self.x3d(Code::X3d, scope.at(r.keyword.span()), &what) {
            return true;
        }
        let end = |r: &mut Self, node: &Token<'a>, field: &Token<'a>, dir, imported: bool| {
            if imported {
                return Some(RouteEnd::Imported(node.text.into(), field.text.into()));
            }
            let end = r.end(node, field, dir, scope)?;
            let (id, event) = end.targets.first()?.clone();
            Some(RouteEnd::Node(id, event.to_string()))
        };
        let from = end(
            self,
            &r.from_node,
            &r.from_field,
            super::fields::Dir::Out,
            from_imported,
        );
        let to = end(
            self,
            &r.to_node,
            &r.to_field,
            super::fields::Dir::In,
            to_imported,
        );
        if let (Some(from), Some(to)) = (from, to)
            && self.in_scene(scope)
        {
            self.scene.x3d.push(X3dStatement::Route { from, to });
        }
        true
    }

    /// `ROUTE lod.level_changed TO x.set_level` to an SFInt32: X3D's LOD reports the level it
    /// shows as `level_changed` (19775-1 23.4.3), where VRML97's `level_changed` is the MFNode
    /// event of `level`. `true` when it is that case and X3D content is allowed: the route is
    /// kept as written, with X3D's meaning, as an X3D statement. Without the switch the type
    /// error stands, with a hint.
    pub(super) fn x3d_lod_level(
        &mut self,
        r: &'a Route<'a>,
        from: &super::route::End,
        to: &super::route::End,
        to_type: vrml_parser::FieldType,
        scope: &mut Scope<'a, '_>,
    ) -> bool {
        let lod = match from.targets[..] {
            [(id, ref event)] if &**event == "level_changed" => {
                self.scene.nodes[id.index()].type_name == "LOD"
            }
            _ => false,
        };
        if !lod || to_type != vrml_parser::FieldType::SFInt32 || to.targets.len() != 1 {
            return false;
        }
        let what = "ROUTE from X3D's SFInt32 `LOD.level_changed` (19775-1 23.4.3; VRML97's is the MFNode event of `level`)";
        if !self.x3d(Code::RouteType, scope.at(r.from_field.span()), what) {
            return true;
        }
        if self.in_scene(scope) {
            let (a, ea) = from.targets[0].clone();
            let (b, eb) = to.targets[0].clone();
            self.scene.x3d.push(X3dStatement::Route {
                from: RouteEnd::Node(a, ea.to_string()),
                to: RouteEnd::Node(b, eb.to_string()),
            });
        }
        true
    }
}
