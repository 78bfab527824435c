//! ROUTE statements (4.10.2): bound to `(node, member)`, checked for direction and type, and
//! rewired through PROTO instances to the body members their interface events are connected to.

use super::fields::{Dir, MemberRef, find};
use super::{Binding, Resolver, Scope};
use crate::scene::{Name, NodeId, NodeKind, Route};
use std::borrow::Cow;
use vrml_parser::Code;
use vrml_parser::{self as syntax, AccessKind, FieldType, Token};

/// One end of a route, before rewiring.
pub(super) struct End {
    /// The body members it reaches (one for a plain node; any number through an instance).
    pub(super) targets: Vec<(NodeId, Name)>,
    /// Its type; `None` for unknown node types, which cannot be checked.
    ty: Option<FieldType>,
}

impl<'a> Resolver<'a, '_> {
    /// `ROUTE a.out TO b.in`, in the scope it is written in (names defined before it).
    pub fn route(&mut self, r: &'a syntax::Route<'a>, scope: &mut Scope<'a, '_>) {
        if self.imported_route(r, scope) {
            return;
        }
        let from = self.end(&r.from_node, &r.from_field, Dir::Out, scope);
        let to = self.end(&r.to_node, &r.to_field, Dir::In, scope);
        let (Some(from), Some(to)) = (from, to) else {
            return;
        };
        if let (Some(a), Some(b)) = (from.ty, to.ty)
            && a != b
        {
            if self.x3d_lod_level(r, &from, &to, b, scope) {
                return;
            }
            let labels = vec![(
                scope.at(r.from_field.span()),
                format!("the eventOut is {a}"),
            )];
            self.error_with(
                Code::RouteType,
                scope.at(r.to_field.span()),
                format!(
                    "ROUTE from {a} `{}.{}` to {b} `{}.{}`: the types must be the same (4.10.2)",
                    r.from_node.text, r.from_field.text, r.to_node.text, r.to_field.text
                ),
                labels,
            );
            return;
        }
        if from.targets.is_empty() || to.targets.is_empty() {
            self.warn(Code::RouteUnconnected,
                scope.at(r.keyword.span()),
                "this ROUTE reaches no node: the PROTO interface event it names is connected to nothing by IS; left out".into(),
            );
        }
        for (from_node, from_field) in &from.targets {
            for (to_node, to_field) in &to.targets {
                let route = Route {
                    from: *from_node,
                    from_field: from_field.clone(),
                    to: *to_node,
                    to_field: to_field.clone(),
                };
                // An identical route is ignored (4.10.2).
                if self.route_set.insert(route.clone()) {
                    self.scene.routes.push(route);
                }
            }
        }
    }

    /// Resolve one end: the node name, then the event in the direction `dir`.
    pub(super) fn end(
        &mut self,
        node: &Token<'a>,
        field: &Token<'a>,
        dir: Dir,
        scope: &Scope<'a, '_>,
    ) -> Option<End> {
        let Some(binding) = self.lookup(scope, node.text) else {
            let hint = crate::suggest::did_you_mean(node.text, scope.defs.keys().copied());
            let message = format!(
                "ROUTE names `{}`, but there is no DEF `{}` before it in this scope{hint}",
                node.text, node.text
            );
            self.unbound(scope.at(node.span()), node.text, message);
            return None;
        };
        let what = if dir == Dir::Out {
            "eventOut"
        } else {
            "eventIn"
        };
        let Binding { node: id, instance } = binding;
        if let Some(info) = instance {
            let members = info.proto.members();
            let Some((_, ty, name)) = find(members.clone(), field.text, dir) else {
                let message = match find(members.clone(), field.text, Dir::Any) {
                    Some((access, _, _)) => {
                        let owner = format!("PROTO `{}`", info.proto.name);
                        wrong_member(what, node.text, access, field.text, &owner)
                    }
                    None => {
                        let fitting = members.filter(|(a, _, _)| dir.fits(*a)).map(|(_, _, n)| n);
                        let hint = crate::suggest::did_you_mean(field.text, fitting);
                        format!(
                            "expected an {what} of `{}`, found `{}`{hint}",
                            node.text, field.text
                        )
                    }
                };
                let labels = self.def_label(node.text, scope.at(node.span()));
                self.error_with(Code::RouteEnd, scope.at(field.span()), message, labels);
                return None;
            };
            let targets = info
                .targets(
                    info.proto
                        .interface
                        .iter()
                        .position(|m| m.name == name)
                        .unwrap_or(usize::MAX),
                )
                .into_iter()
                .map(
                    |(node, member)| match self.member(node, &member, Dir::Any) {
                        Some(m) => (node, event_name(m.name, m.access, dir)),
                        None => (node, member),
                    },
                )
                .collect();
            return Some(End {
                targets,
                ty: Some(ty),
            });
        }
        if let NodeKind::Unknown { .. } = self.scene.nodes[id.index()].kind {
            return Some(End {
                targets: vec![(id, Cow::Owned(field.text.to_string()))],
                ty: None,
            });
        }
        match self.member(id, field.text, dir) {
            Some(MemberRef { name, ty, access }) => Some(End {
                targets: vec![(id, event_name(name, access, dir))],
                ty: Some(ty),
            }),
            None => {
                let type_name = self.scene.nodes[id.index()].type_name.clone();
                let message = match self.member(id, field.text, Dir::Any) {
                    Some(m) => wrong_member(what, node.text, m.access, field.text, &type_name),
                    None => {
                        let names = self.member_names(id, dir);
                        let hint = crate::suggest::did_you_mean(
                            field.text,
                            names.iter().map(String::as_str),
                        );
                        format!(
                            "expected an {what} of `{}` ({type_name}), found `{}`{hint}",
                            node.text, field.text
                        )
                    }
                };
                let labels = self.def_label(node.text, scope.at(node.span()));
                self.error_with(Code::RouteEnd, scope.at(field.span()), message, labels);
                None
            }
        }
    }
}

/// "expected an eventOut of `T`, found the field `f` of Owner": a member that exists but cannot
/// be this end of a route.
fn wrong_member(what: &str, node: &str, access: AccessKind, field: &str, owner: &str) -> String {
    let why = if access == AccessKind::Field {
        " (a plain field cannot be routed)"
    } else {
        ""
    };
    format!("expected an {what} of `{node}`, found the {access} `{field}` of {owner}{why}")
}

/// The event name of a member as a route end: an exposedField `zzz` is written `set_zzz` as a
/// destination and `zzz_changed` as a source (4.7), the clearer spelling of the same event.
pub(crate) fn event_name(name: Name, access: vrml_parser::AccessKind, dir: Dir) -> Name {
    match (access, dir) {
        (vrml_parser::AccessKind::ExposedField, Dir::In) => Cow::Owned(format!("set_{name}")),
        (vrml_parser::AccessKind::ExposedField, Dir::Out) => Cow::Owned(format!("{name}_changed")),
        _ => name,
    }
}
