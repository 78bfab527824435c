//! Node statements: built-in nodes, Script nodes, and node types nobody declared.

use super::proto::TypeDef;
use super::{Binding, Resolver, Scope};
use crate::nodes::{self, NodeInterface};
use crate::scene::{Declaration, Node, NodeKind};
use crate::value::FieldValue;
use std::borrow::Cow;
use std::collections::HashMap;
use vrml_parser::Code;
use vrml_parser::{self as syntax, AccessKind, BodyElement, DeclarationInit, Span, Token};

impl<'a> Resolver<'a, '_> {
    /// A node: a PROTO or EXTERNPROTO instance, a native, a built-in, or an unknown type.
    pub fn node(
        &mut self,
        node: &'a syntax::Node<'a>,
        def: Option<&Token<'a>>,
        scope: &mut Scope<'a, '_>,
    ) -> Option<Binding<'a>> {
        let type_name = node.type_name();
        // Declared types shadow built-ins (a PROTO named like a built-in is reported where it is
        // declared, ambiguity A9).
        if let Some(def_type) = self.types.find(type_name, scope.types_floor).cloned() {
            return match def_type {
                TypeDef::Proto(proto) => self.instance(&proto, node, def, scope),
                TypeDef::Extern(extern_) => self.extern_instance(&extern_, node, def, scope),
            };
        }
        if let Some(native) =
            crate::native::wiring::native_kind(type_name).filter(|_| self.options.natives)
        {
            return self.native(native, None, node, def, scope);
        }
        if self.lowering.iter().any(|(name, _)| *name == type_name) {
            self.error(Code::ProtoRecursive,
                scope.at(node.type_name.span()),
                format!("PROTO `{type_name}` is used in its own body: recursive PROTOs are illegal (4.8.3)"),
            );
            return None;
        }
        match nodes::builtin(type_name) {
            Some(iface) => self.builtin(iface, node, def, scope),
            None => self.unknown(node, def, scope),
        }
    }

    /// A built-in node (Script included: its declarations are members too).
    fn builtin(
        &mut self,
        iface: &'static NodeInterface,
        node: &'a syntax::Node<'a>,
        def: Option<&Token<'a>>,
        scope: &mut Scope<'a, '_>,
    ) -> Option<Binding<'a>> {
        let at = scope.at(node.type_name.span());
        let is_script = iface.name == "Script";
        let kind = if is_script {
            NodeKind::Script(Vec::new())
        } else {
            NodeKind::Builtin(iface)
        };
        let id = self.add(
            Node {
                kind,
                name: def.map(|d| d.text.to_string()),
                location: Some(at),
                ..Node::builtin(iface)
            },
            at,
        )?;
        // A DEF name is in scope from the DEF on, inside the node itself too (4.6.2): a Script
        // may hold itself in an SFNode field.
        if let Some(def) = def {
            scope.defs.insert(
                def.text,
                Binding {
                    node: id,
                    instance: None,
                },
            );
        }
        self.body(id, node, is_script, scope);
        Some(Binding {
            node: id,
            instance: None,
        })
    }

    /// The body of node `id` (already in the arena): field values, IS connections, Script
    /// declarations (where `declarations` allows them), and the ROUTEs and PROTOs a node body
    /// may hold (A.3 `nodeBodyElement`).
    pub fn body(
        &mut self,
        id: crate::NodeId,
        node: &'a syntax::Node<'a>,
        declarations: bool,
        scope: &mut Scope<'a, '_>,
    ) {
        // Where each field was first given, for "given twice".
        let mut first_given: HashMap<&'a str, Span> = HashMap::new();
        for element in &node.body {
            match element {
                BodyElement::Field { name, value } => {
                    let first = *first_given.entry(name.text).or_insert(name.span());
                    self.set_field(id, name, value, first, scope)
                }
                BodyElement::Is { name, is, target } => {
                    self.connect_is(id, name, is, target, scope)
                }
                BodyElement::Declaration(d) if declarations => {
                    self.script_declaration(id, node, d, scope)
                }
                BodyElement::Declaration(d) => {
                    let type_name = self.scene.nodes[id.index()].type_name.clone();
                    self.error(Code::Declaration,
                        scope.at(d.access_token.span()),
                        format!("interface declarations are allowed only in Script nodes (6.40), not in {type_name}"),
                    );
                }
                BodyElement::Route(r) => self.route(r, scope),
                BodyElement::Proto(p) => self.define_proto(p, scope),
                BodyElement::ExternProto(e) => self.define_externproto(e, scope),
            }
        }
    }

    /// `eventIn T name`, `field T name value`, `eventOut T name IS x` in a Script body.
    fn script_declaration(
        &mut self,
        id: crate::NodeId,
        node: &'a syntax::Node<'a>,
        d: &'a syntax::Declaration<'a>,
        scope: &mut Scope<'a, '_>,
    ) {
        // X3D content: an X3D field type or keyword, or an exposedField (X3D's inputOutput)
        // in a Script, which 6.40 forbids; with the switch, an X3D-typed member is a member
        // like the others (routed, typed), and an exposedField one too.
        // Read on either way: without the switch the error is reported once, not again at
        // every ROUTE or IS that names the member.
        self.x3d_declaration(d, scope);
        if d.access == AccessKind::ExposedField {
            let what = match self.options.allow_x3d {
                true => "a Script node cannot declare an exposedField (6.40)",
                false => {
                    "a Script node cannot declare an exposedField (6.40): declare a field, an eventIn or an eventOut"
                }
            };
            self.x3d(Code::Declaration, scope.at(d.access_token.span()), what);
        }
        let ty = d.field_type;
        let name = d.name.text;
        if let Some(earlier) = self.member(id, name, super::fields::Dir::Any) {
            // The same declaration twice is redundant (FreeWRL's tests do it); another type or
            // kind under the same name is a contradiction.
            // The first declaration of the name in this body (none for Script's own `url`,
            // `directOutput` and `mustEvaluate`).
            let first = node.body.iter().find_map(|e| match e {
                BodyElement::Declaration(first) if first.name.text == name => {
                    Some(first.name.span())
                }
                _ => None,
            });
            let labels = first
                .filter(|span| *span != d.name.span())
                .map(|span| (scope.at(span), "first declared here".to_string()))
                .into_iter()
                .collect();
            if earlier.ty == ty && earlier.access == d.access {
                self.warn_with(Code::Declaration, scope.at(d.name.span()), format!("`{name}` is declared twice in this Script node; the first declaration is kept"), labels);
            } else {
                self.error_with(
                    Code::Declaration,
                    scope.at(d.name.span()),
                    format!(
                        "`{name}` is declared twice in this Script node, as {} {} and as {} {ty}",
                        earlier.access, earlier.ty, d.access
                    ),
                    labels,
                );
            }
            return;
        }
        if let NodeKind::Script(decls) = &mut self.scene.nodes[id.index()].kind {
            decls.push(Declaration {
                access: d.access,
                ty,
                name: name.to_string(),
            });
        }
        match &d.init {
            DeclarationInit::Value(value) => {
                if let Some(value) = self.value(ty, value, scope, Some((id, name))) {
                    self.scene.nodes[id.index()].set(Cow::Owned(name.to_string()), value);
                }
            }
            DeclarationInit::Is { is, target } => {
                if d.access.has_value() {
                    let initial = FieldValue::initial(ty);
                    self.scene.nodes[id.index()].set(Cow::Owned(name.to_string()), initial);
                }
                self.connect_is(id, &d.name, is, target, scope);
            }
            DeclarationInit::None => {}
        }
    }
}
