//! Field values of nodes: member lookup, typing, node-valued fields and their contexts.

use super::{Resolver, Scope};
use crate::nodes::{self, NodeClass};
use crate::scene::{Name, NodeId, NodeKind};
use crate::value::FieldValue;
use std::borrow::Cow;
use vrml_parser::{AccessKind, FieldType, Token, Value};

/// Which members a name may denote.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) enum Dir {
    /// A field or exposedField: what a node body may give a value.
    Value,
    /// What receives events: eventIn or exposedField; `set_zzz` names exposedField `zzz`, and a
    /// ROUTE may leave out `set_` (digest 4.6).
    In,
    /// What sends events: eventOut or exposedField; `zzz_changed` names exposedField `zzz`, and a
    /// ROUTE may leave out `_changed`.
    Out,
    /// Any member, exactly.
    Any,
}

/// A member of a node's interface, found by name.
#[derive(Clone, Debug)]
pub(crate) struct MemberRef {
    pub name: Name,
    pub ty: FieldType,
    pub access: AccessKind,
}

/// Find `name` among `(access, type, name)` members by the rules of `dir`.
pub(crate) fn find<'m, I>(
    members: I,
    name: &str,
    dir: Dir,
) -> Option<(AccessKind, FieldType, &'m str)>
where
    I: Iterator<Item = (AccessKind, FieldType, &'m str)> + Clone,
{
    let exact = |n: &str, ok: &dyn Fn(AccessKind) -> bool| {
        members.clone().find(|(a, _, m)| *m == n && ok(*a))
    };
    match dir {
        Dir::Any => exact(name, &|_| true),
        Dir::Value => exact(name, &|a| a.has_value()),
        Dir::In => exact(name, &|a| {
            matches!(a, AccessKind::EventIn | AccessKind::ExposedField)
        })
        .or_else(|| {
            exact(name.strip_prefix("set_")?, &|a| {
                a == AccessKind::ExposedField
            })
        })
        .or_else(|| exact(&format!("set_{name}"), &|a| a == AccessKind::EventIn)),
        Dir::Out => exact(name, &|a| {
            matches!(a, AccessKind::EventOut | AccessKind::ExposedField)
        })
        .or_else(|| {
            exact(name.strip_suffix("_changed")?, &|a| {
                a == AccessKind::ExposedField
            })
        })
        .or_else(|| exact(&format!("{name}_changed"), &|a| a == AccessKind::EventOut)),
    }
}

impl Dir {
    /// Whether a member of kind `access` can be named in this direction.
    pub fn fits(self, access: AccessKind) -> bool {
        match self {
            Dir::Any => true,
            Dir::Value => access.has_value(),
            Dir::In => matches!(access, AccessKind::EventIn | AccessKind::ExposedField),
            Dir::Out => matches!(access, AccessKind::EventOut | AccessKind::ExposedField),
        }
    }
}

impl<'a> Resolver<'a, '_> {
    /// The names of node `id`'s members that fit `dir`, for suggestions in errors (`member` is
    /// the lookup on the hot path).
    pub fn member_names(&self, id: NodeId, dir: Dir) -> Vec<String> {
        let node = &self.scene.nodes[id.index()];
        let script = nodes::builtin("Script").expect("Script is built in");
        let members: Vec<(AccessKind, &str)> = match &node.kind {
            NodeKind::Builtin(iface) => iface.members.iter().map(|m| (m.access, m.name)).collect(),
            NodeKind::Script(decls) => script
                .members
                .iter()
                .map(|m| (m.access, m.name))
                .chain(decls.iter().map(|d| (d.access, d.name.as_str())))
                .collect(),
            NodeKind::ExternProto(index) => self.scene.extern_protos[*index]
                .interface
                .iter()
                .map(|d| (d.access, d.name.as_str()))
                .collect(),
            NodeKind::Unknown { .. } => Vec::new(),
        };
        members
            .into_iter()
            .filter(|(access, _)| dir.fits(*access))
            .map(|(_, name)| name.to_string())
            .collect()
    }

    /// The member `name` of node `id`. For an unknown node type every name is accepted (`None`
    /// type information is returned as `Some` with the name only when checks cannot be made: the
    /// caller treats `NodeKind::Unknown` separately).
    pub fn member(&self, id: NodeId, name: &str, dir: Dir) -> Option<MemberRef> {
        let node = &self.scene.nodes[id.index()];
        let found = match &node.kind {
            NodeKind::Builtin(iface) => find(
                iface.members.iter().map(|m| (m.access, m.ty, m.name)),
                name,
                dir,
            )
            .map(|(access, ty, n)| (access, ty, Cow::Borrowed(static_name(iface, n)))),
            NodeKind::Script(decls) => {
                let script = nodes::builtin("Script").expect("Script is built in");
                let builtin = script.members.iter().map(|m| (m.access, m.ty, m.name));
                let declared = decls.iter().map(|d| (d.access, d.ty, d.name.as_str()));
                find(builtin.chain(declared), name, dir)
                    .map(|(a, t, n)| (a, t, Cow::Owned(n.to_string())))
            }
            NodeKind::ExternProto(index) => {
                let decls = &self.scene.extern_protos[*index].interface;
                find(
                    decls.iter().map(|d| (d.access, d.ty, d.name.as_str())),
                    name,
                    dir,
                )
                .map(|(a, t, n)| (a, t, Cow::Owned(n.to_string())))
            }
            NodeKind::Unknown { .. } => None,
        };
        found.map(|(access, ty, name)| MemberRef { name, ty, access })
    }

    /// `name value` in a node body; `first` is where the body first gave this field.
    pub fn set_field(
        &mut self,
        id: NodeId,
        name: &Token<'a>,
        value: &'a Value<'a>,
        first: vrml_parser::Span,
        scope: &mut Scope<'a, '_>,
    ) {
        let Some(member) = self.member(id, name.text, Dir::Value) else {
            self.no_such_field(id, name, value, scope);
            return;
        };
        let Some(typed) = self.value(member.ty, value, scope, Some((id, &member.name))) else {
            return;
        };
        let node = &mut self.scene.nodes[id.index()];
        match node.fields.iter_mut().find(|f| f.name == member.name) {
            Some(field) => {
                let twice = field.given;
                field.value = typed;
                field.given = true;
                if twice {
                    let message =
                        format!("field `{}` is given twice; the last value wins", name.text);
                    let labels = (first != name.span())
                        .then(|| (scope.at(first), "first given here".to_string()))
                        .into_iter()
                        .collect();
                    self.warn_with(scope.at(name.span()), message, labels);
                }
            }
            None => node.fields.push(crate::Field {
                name: member.name,
                value: typed,
                given: true,
            }),
        }
    }

    /// Report `name value` where `name` is not a field of node `id`: an event (then the value is
    /// what should not be there: OpenVRML says "expected IS"), or nothing at all.
    fn no_such_field(
        &mut self,
        id: NodeId,
        name: &Token<'a>,
        value: &'a Value<'a>,
        scope: &mut Scope<'a, '_>,
    ) {
        let type_name = self.scene.nodes[id.index()].type_name.clone();
        let event = self
            .member(id, name.text, Dir::Any)
            .map(|m| m.access)
            .or_else(|| {
                self.member(id, name.text, Dir::In)
                    .map(|_| AccessKind::EventIn)
            })
            .or_else(|| {
                self.member(id, name.text, Dir::Out)
                    .map(|_| AccessKind::EventOut)
            });
        match event {
            Some(access) => {
                let message = format!(
                    "`{}` is an {access} of {type_name}: events take no value in a file, only IS or ROUTE",
                    name.text
                );
                let labels = vec![(
                    scope.at(name.span()),
                    format!("the {access} `{}`", name.text),
                )];
                self.error_with(scope.at(value.first().span()), message, labels);
            }
            None if matches!(self.scene.nodes[id.index()].kind, NodeKind::Builtin(_))
                && super::extensions::is_extension(&type_name, name.text) =>
            {
                self.warn(
                    scope.at(name.span()),
                    format!("`{}` is not a VRML97 field of {type_name} but a browser extension (X3D, Castle); kept as written", name.text),
                );
                let kept = self.kept(name, value, scope);
                self.scene.extension_fields.push((id, kept));
            }
            None => {
                let names = self.member_names(id, Dir::Value);
                let hint =
                    super::suggest::did_you_mean(name.text, names.iter().map(String::as_str));
                let mut labels = Vec::new();
                let mut what = type_name.to_string();
                if let NodeKind::ExternProto(index) = self.scene.nodes[id.index()].kind {
                    what = format!("EXTERNPROTO `{type_name}`");
                    if let Some(at) = self.scene.extern_protos[index].location {
                        labels.push((at, "declared here".to_string()));
                    }
                }
                let message = format!("{what} has no field `{}`{hint}", name.text);
                self.error_with(scope.at(name.span()), message, labels);
            }
        }
    }

    /// Type a value as `ty`. `field` is the node and field it is for (context checks of node
    /// values); errors are reported and give `None`.
    pub fn value(
        &mut self,
        ty: FieldType,
        value: &'a Value<'a>,
        scope: &mut Scope<'a, '_>,
        field: Option<(NodeId, &str)>,
    ) -> Option<FieldValue> {
        if ty.is_node() {
            return self.node_value(ty, value, scope, field);
        }
        match crate::typing::type_value(ty, value) {
            Ok(typed) => {
                for (message, span) in typed.warnings {
                    self.warn(scope.at(span), message);
                }
                Some(typed.value)
            }
            Err(e) => {
                self.error(scope.at(e.span), e.message);
                None
            }
        }
    }

    /// SFNode and MFNode values: node statements, `NULL`, lists of nodes.
    fn node_value(
        &mut self,
        ty: FieldType,
        value: &'a Value<'a>,
        scope: &mut Scope<'a, '_>,
        field: Option<(NodeId, &str)>,
    ) -> Option<FieldValue> {
        let allowed = field.and_then(|(id, name)| self.allowed(id, name));
        let one = |r: &mut Self,
                   v: &'a Value<'a>,
                   scope: &mut Scope<'a, '_>|
         -> Result<Option<NodeId>, ()> {
            match v {
                Value::Node(statement) => {
                    let id = r.node_statement(statement, scope);
                    if let (Some(id), Some((allowed, parent))) = (id, allowed.as_ref()) {
                        r.check_context(id, *allowed, parent, scope, statement.first());
                    }
                    Ok(id)
                }
                other => {
                    let found = describe(other);
                    r.error(
                        scope.at(other.first().span()),
                        format!("expected {ty} (a node), found {found}"),
                    );
                    Err(())
                }
            }
        };
        match (ty, value) {
            (FieldType::SFNode, Value::Null(_)) => Some(FieldValue::SFNode(None)),
            (FieldType::SFNode, Value::Node(_)) => {
                one(self, value, scope).ok().map(FieldValue::SFNode)
            }
            (FieldType::MFNode, Value::Node(_)) => one(self, value, scope)
                .ok()
                .map(|id| FieldValue::MFNode(id.into_iter().collect())),
            (FieldType::MFNode, Value::List(list)) => {
                let mut ids = Vec::with_capacity(list.items.len());
                for item in &list.items {
                    if let Ok(Some(id)) = one(self, item, scope) {
                        ids.push(id);
                    }
                }
                Some(FieldValue::MFNode(ids))
            }
            (FieldType::MFNode, Value::Null(t)) => {
                // Ambiguity A10: the grammar has no NULL for MFNode; 5.7's prose reads it as empty.
                self.warn(
                    scope.at(t.span()),
                    "NULL is not an MFNode value; read as the empty list `[]` (A10)".into(),
                );
                Some(FieldValue::MFNode(Vec::new()))
            }
            (_, other) => {
                let expected = if ty == FieldType::SFNode {
                    "SFNode (a node or NULL)"
                } else {
                    "MFNode (nodes in `[ ]`)"
                };
                self.error(
                    scope.at(other.first().span()),
                    format!("expected {expected}, found {}", describe(other)),
                );
                None
            }
        }
    }

    /// The node classes allowed in field `name` of node `id` (Table 4.3), with a label for
    /// messages; `None`: no restriction.
    fn allowed(&self, id: NodeId, name: &str) -> Option<(NodeClass, String)> {
        let node = &self.scene.nodes[id.index()];
        match &node.kind {
            NodeKind::Builtin(iface) => iface
                .allowed(name)
                .map(|c| (c, format!("{}.{name}", iface.name))),
            _ => None,
        }
    }

    /// A node stands in a field that takes `allowed` classes (Table 4.3, 4.6.5).
    fn check_context(
        &mut self,
        child: NodeId,
        allowed: NodeClass,
        parent: &str,
        scope: &Scope<'a, '_>,
        at: &Token<'a>,
    ) {
        if let Some(class) = self.class_of(child)
            && !nodes::fits(class, allowed)
        {
            let type_name = &self.scene.nodes[child.index()].type_name;
            let message = format!(
                "a {type_name} node cannot stand in {parent}, which takes {allowed} (Table 4.3)"
            );
            // "shall" (4.6.5), but real files break it and browsers cope: a warning, an
            // error with `Options::strict`.
            self.warn(scope.at(at.span()), message);
        }
    }
}

/// The `&'static str` of a built-in member name found in `iface`.
fn static_name(iface: &'static nodes::NodeInterface, name: &str) -> &'static str {
    iface
        .members
        .iter()
        .find(|m| m.name == name)
        .map_or("", |m| m.name)
}

/// "a string", "number `1`", "`TRUE`", for messages.
pub(crate) fn describe(value: &Value<'_>) -> String {
    match value {
        Value::Numbers(t) => format!(
            "number `{}`",
            t.text
                .split([' ', ',', '\t', '\n', '\r'])
                .next()
                .unwrap_or("")
        ),
        Value::String(_) => "a string".into(),
        Value::Bool(t) | Value::Null(t) | Value::Word(t) => format!("`{}`", t.text),
        Value::Node(n) => match n.node() {
            Some(node) => format!("a {} node", node.type_name()),
            None => "a USE".into(),
        },
        Value::List(_) => "a list".into(),
    }
}
