//! Field values of nodes: member lookup, typing, node-valued fields and their contexts.

use super::{Resolver, Scope};
use crate::nodes::{self, NodeClass};
use crate::scene::{NodeId, NodeKind};
use crate::value::FieldValue;
use vrml_parser::Code;
use vrml_parser::{AccessKind, FieldType, Token, Value};

pub(crate) use crate::scene::{Dir, MemberRef, find};

impl<'a> Resolver<'a, '_> {
    /// The names of node `id`'s members that fit `dir`, for suggestions in errors.
    pub fn member_names(&self, id: NodeId, dir: Dir) -> Vec<String> {
        self.scene.member_names(id, dir)
    }

    /// The member `name` of node `id` by the rules of `dir` (`None` for unknown node types).
    pub fn member(&self, id: NodeId, name: &str, dir: Dir) -> Option<MemberRef> {
        self.scene.member(id, name, dir)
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
        if self.scene.nodes[id.index()].set(member.name, typed) {
            let message = format!("field `{}` is given twice; the last value wins", name.text);
            let labels = (first != name.span())
                .then(|| (scope.at(first), "first given here".to_string()))
                .into_iter()
                .collect();
            self.warn_with(Code::FieldTwice, scope.at(name.span()), message, labels);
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
                self.error_with(
                    Code::EventValue,
                    scope.at(value.first().span()),
                    message,
                    labels,
                );
            }
            None if matches!(self.scene.nodes[id.index()].kind, NodeKind::Builtin(_))
                && super::extensions::is_extension(&type_name, name.text) =>
            {
                self.warn(Code::ExtensionField,
                    scope.at(name.span()),
                    format!("`{}` is not a VRML97 field of {type_name} but a browser extension (X3D, Castle); kept as written", name.text),
                );
                let kept = self.kept(name, value, scope);
                self.scene.nodes[id.index()].extensions.push(kept);
            }
            // X3D-era files give an instance fields that the PROTO its URL names has and the
            // EXTERNPROTO does not declare (4.9 forbids it; Castle reads them).
            // (Without the switch, the error below says so.)
            None if matches!(self.scene.nodes[id.index()].kind, NodeKind::ExternProto(_))
                && self.options.allow_x3d =>
            {
                let what = format!(
                    "EXTERNPROTO `{type_name}` does not declare a field `{}` (4.9)",
                    name.text
                );
                self.x3d(Code::UnknownField, scope.at(name.span()), &what);
                let kept = self.kept(name, value, scope);
                self.scene.nodes[id.index()].extensions.push(kept);
            }
            None => {
                let names = self.member_names(id, Dir::Value);
                let hint =
                    crate::suggest::did_you_mean(name.text, names.iter().map(String::as_str));
                let mut labels = Vec::new();
                let mut what = type_name.to_string();
                let mut x3d = "";
                if let NodeKind::ExternProto(index) = self.scene.nodes[id.index()].kind {
                    what = format!("EXTERNPROTO `{type_name}`");
                    if let Some(at) = self.scene.extern_protos[index].location {
                        labels.push((at, "declared here".to_string()));
                    }
                    // A near miss is a typo; otherwise it may be the X3D-era habit.
                    if hint.is_empty() {
                        x3d = " (X3D-era files give fields that the PROTO the URL names has: \
                               --allow-x3d reads them with a warning)";
                    }
                }
                let message = format!("{what} has no field `{}`{hint}{x3d}", name.text);
                self.error_with(Code::UnknownField, scope.at(name.span()), message, labels);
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
        match crate::typing::type_value(ty, value, self.options.threads) {
            Ok(typed) => {
                for (message, span) in typed.warnings {
                    self.warn(Code::LenientValue, scope.at(span), message);
                }
                Some(typed.value)
            }
            Err(e) => {
                self.error(Code::BadValue, scope.at(e.span), e.message);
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
                    let hint = match other {
                        Value::Null(_) if ty == FieldType::MFNode => {
                            " (X3D content: --allow-x3d reads it with a warning)"
                        }
                        _ => "",
                    };
                    r.error(
                        Code::BadValue,
                        scope.at(other.first().span()),
                        format!("expected {ty} (a node), found {found}{hint}"),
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
                    // X3D-era writers (Titania) put NULL in MFNode lists; a list of nodes holds
                    // nodes only (5.7), so with the switch the NULL is left out.
                    if let Value::Null(t) = item {
                        let what =
                            "NULL in an MFNode list, which holds nodes only (5.7); it is left out";
                        if self.options.allow_x3d {
                            self.x3d(Code::BadValue, scope.at(t.span()), what);
                            continue;
                        }
                    }
                    if let Ok(Some(id)) = one(self, item, scope) {
                        ids.push(id);
                    }
                }
                Some(FieldValue::MFNode(ids))
            }
            (FieldType::MFNode, Value::Null(t)) => {
                // Ambiguity A10: the grammar has no NULL for MFNode; 5.7's prose reads it as empty.
                self.warn(
                    Code::LenientValue,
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
                    Code::BadValue,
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
            self.warn(Code::NodeContext, scope.at(at.span()), message);
        }
    }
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
