//! PROTO definitions, instances and IS (4.8).
//!
//! A PROTO is lowered once, where it is defined: its field defaults and its body are resolved
//! into a [`Template`] (checked there, so its errors are reported once, even if nothing
//! instantiates it), with each `IS` recorded as a slot. An instance types its own field values
//! and copies the template with them (`template.rs`): "a complete copy of the body" (4.8.3)
//! without resolving the body again. The first body node is the instance; the other body nodes
//! exist and run, and go to [`crate::Scene::hidden`]. IS connections of events are kept in the
//! template so that ROUTEs to and from an instance are rewired to the body nodes they reach.

use super::externproto::ExternDef;
use super::fields::{Dir, find};
use super::template::{Arg, Slot, SlotTarget, Template};
use super::{Binding, Resolver, Scope};
use crate::native::wiring::NativeKind;
use crate::scene::{Name, NodeId, SourceId};
use crate::value::FieldValue;
use std::collections::HashMap;
use std::rc::Rc;
use vrml_parser::Code;
use vrml_parser::{self as syntax, AccessKind, BodyElement, FieldType, Span, Token};

/// What a declared node type name stands for.
#[derive(Clone)]
pub(crate) enum TypeDef<'a> {
    Proto(Rc<ProtoDef<'a>>),
    Extern(Rc<ExternDef<'a>>),
}

/// One member of a PROTO interface.
pub(crate) struct IfaceMember<'a> {
    pub access: AccessKind,
    pub ty: FieldType,
    pub name: &'a str,
    /// Where its name is declared (in the PROTO's source), for "declared here".
    pub span: Span,
    /// The default, typed once at the declaration (fields and exposedFields); the nodes of a
    /// node-typed default are in the template.
    pub typed: Option<FieldValue>,
}

/// A PROTO definition: its interface and its lowered body.
pub(crate) struct ProtoDef<'a> {
    pub name: &'a str,
    pub name_span: Span,
    pub interface: Rc<[IfaceMember<'a>]>,
    pub source: SourceId,
    /// A native implementation takes over instances (TriangleGrid, FractMountain).
    pub native: Option<NativeKind>,
    /// The body, lowered (empty for natives, and for a PROTO refused by the node budget).
    pub template: Template,
    /// How many nodes an instance makes at least (see `budget`).
    pub least_nodes: u64,
    /// How deep PROTO instances nest in an instance: 1, plus the deepest instance in the body.
    pub depth: usize,
}

impl ProtoDef<'_> {
    /// A place in the file that defines this PROTO.
    pub fn at(&self, span: Span) -> crate::Location {
        crate::Location {
            source: self.source,
            span,
        }
    }

    pub fn members(&self) -> impl Iterator<Item = (AccessKind, FieldType, &str)> + Clone {
        self.interface.iter().map(|m| (m.access, m.ty, m.name))
    }
}

/// The interface of the PROTO whose body is being lowered: what IS refers to, and what the
/// lowering records for the template.
pub(crate) struct IsEnv<'a> {
    pub name: &'a str,
    pub name_span: Span,
    pub source: SourceId,
    pub interface: Rc<[IfaceMember<'a>]>,
    /// Where the instances' values go.
    pub slots: Vec<Slot>,
    /// `(interface member, body node, its member)` for each IS of an event.
    pub connections: Vec<(usize, NodeId, Name)>,
}

impl IsEnv<'_> {
    fn at(&self, span: Span) -> crate::Location {
        crate::Location {
            source: self.source,
            span,
        }
    }

    fn members(&self) -> impl Iterator<Item = (AccessKind, FieldType, &str)> + Clone {
        self.interface.iter().map(|m| (m.access, m.ty, m.name))
    }
}

/// What ROUTEs to and from a DEF'd instance need: its PROTO (the interface, and the IS
/// connections of its template) and where the instance's copy of the body starts.
pub(crate) struct InstanceInfo<'a> {
    pub proto: Rc<ProtoDef<'a>>,
    pub base: usize,
}

impl InstanceInfo<'_> {
    /// The body members that interface member `member` (its index) is connected to, in this
    /// instance.
    pub fn targets(&self, member: usize) -> Vec<(NodeId, Name)> {
        let t = &self.proto.template;
        t.connections
            .iter()
            .filter(|(m, ..)| *m == member)
            .map(|(_, id, name)| (NodeId::new(self.base + id.index() - t.body), name.clone()))
            .collect()
    }
}

/// Table 4.4: may a body member of kind `body` be connected to an interface member of kind
/// `iface`? A body exposedField takes any kind; the others only their own kind.
fn legal_is(body: AccessKind, iface: AccessKind) -> bool {
    body == AccessKind::ExposedField || body == iface
}

impl<'a> Resolver<'a, '_> {
    /// `PROTO Name [ interface ] { body }`: check the interface, lower the body into a
    /// template, and make the type visible.
    pub fn define_proto(&mut self, p: &'a syntax::Proto<'a>, scope: &mut Scope<'a, '_>) {
        let name = p.name.text;
        if crate::nodes::builtin(name).is_some() {
            self.error(Code::ProtoName,
                scope.at(p.name.span()),
                format!("PROTO `{name}` has the name of a built-in node (4.8: node type names must be unique); it shadows it from here on"),
            );
        }
        let interface = self.interface(p, scope);
        let native = crate::native::wiring::native_kind(name).filter(|_| self.options.natives);
        let mut def = ProtoDef {
            name,
            name_span: p.name.span(),
            interface: Rc::from(Vec::new()),
            source: scope.source,
            native,
            template: Template::default(),
            // A native makes its own few nodes, whatever the body says.
            least_nodes: 1,
            depth: 1,
        };
        let least = match native {
            None => super::budget::least_nodes(&p.body, &self.types, scope.types_floor),
            Some(_) => 0,
        };
        let what = || format!("an instance of PROTO `{name}`");
        if native.is_none() && self.fits(least, scope.at(p.name.span()), what) {
            let (template, depth, interface) = self.lower(p, interface, scope);
            def.least_nodes = template.body_len() as u64;
            def.template = template;
            def.depth = depth;
            def.interface = interface;
        } else {
            if native.is_none() {
                def.least_nodes = least;
            }
            def.interface = Rc::from(interface);
        }
        self.types.push(name, TypeDef::Proto(Rc::new(def)));
    }

    /// The interface of `p`, checked, with the defaults of types other than SFNode/MFNode
    /// typed (node defaults are lowered with the body).
    fn interface(
        &mut self,
        p: &'a syntax::Proto<'a>,
        scope: &mut Scope<'a, '_>,
    ) -> Vec<IfaceMember<'a>> {
        let name = p.name.text;
        let mut interface: Vec<IfaceMember<'a>> = Vec::with_capacity(p.interface.len());
        for d in &p.interface {
            // Read on either way: without the switch the error is reported once, not again
            // as "no such member" at every use.
            self.x3d_declaration(d, scope);
            let ty = d.field_type;
            let member = d.name.text;
            // 4.7: member names are unique, and exposedField zzz is also set_zzz and
            // zzz_changed. X3D-era tools write `eventIn T set_zzz` next to `exposedField T zzz`
            // (the same member twice); with the same type that is redundant, not contradictory:
            // warn and keep the exposedField. A real clash (another type) is an error.
            let earlier = interface.iter().position(|m: &IfaceMember| {
                m.name == member
                    || (m.access == AccessKind::ExposedField
                        && (member == format!("set_{}", m.name)
                            || member == format!("{}_changed", m.name)))
                    || (d.access == AccessKind::ExposedField
                        && (m.name == format!("set_{member}")
                            || m.name == format!("{member}_changed")))
            });
            if let Some(index) = earlier {
                let other = &interface[index];
                let labels = vec![(
                    scope.at(other.span),
                    format!("`{}` declared here", other.name),
                )];
                if other.ty != ty {
                    self.error_with(Code::ProtoConflict,
                        scope.at(d.name.span()),
                        format!("`{member}` ({ty}) conflicts with the {} {} `{}` declared before it in PROTO `{name}` (4.7: exposedField zzz is also set_zzz and zzz_changed)", other.access, other.ty, other.name),
                        labels,
                    );
                    continue;
                }
                self.warn_with(
                    Code::ProtoRedundant,
                    scope.at(d.name.span()),
                    format!(
                        "`{member}` repeats the {} `{}` declared before it in PROTO `{name}`",
                        other.access, other.name
                    ),
                    labels,
                );
                if other.name == member && other.access == d.access {
                    // The same member declared twice: the later declaration wins.
                    interface.remove(index);
                } else if d.access == AccessKind::ExposedField {
                    interface.remove(index);
                } else {
                    continue;
                }
            }
            let typed = match &d.init {
                syntax::DeclarationInit::Value(v) if !ty.is_node() => {
                    self.value(ty, v, scope, None)
                }
                _ if d.access.has_value() && !ty.is_node() => Some(FieldValue::initial(ty)),
                _ => None,
            };
            interface.push(IfaceMember {
                access: d.access,
                ty,
                name: member,
                span: d.name.span(),
                typed,
            });
        }
        interface
    }

    /// Lower `p`'s node-typed defaults and body into a template, in an arena of its own; the
    /// defaults' typed values go into the interface. Returns the template, its depth and the
    /// interface.
    fn lower(
        &mut self,
        p: &'a syntax::Proto<'a>,
        mut interface: Vec<IfaceMember<'a>>,
        scope: &mut Scope<'a, '_>,
    ) -> (Template, usize, Rc<[IfaceMember<'a>]>) {
        let count = interface.len();
        self.enter_template();
        self.lowering.push((p.name.text, 0));
        // Only PROTOs with node-typed defaults have ranges (most have none).
        let mut default_nodes = Vec::new();
        for (index, member) in interface.iter_mut().enumerate() {
            if !member.ty.is_node() || !member.access.has_value() {
                continue;
            }
            let declared = p
                .interface
                .iter()
                .find(|d| d.name.text == member.name && d.access == member.access);
            let Some(syntax::DeclarationInit::Value(default)) = declared.map(|d| &d.init) else {
                member.typed = Some(FieldValue::initial(member.ty));
                continue;
            };
            // Each default is a scope of its own (ambiguity A11) that sees the DEFs made
            // before the PROTO, as Castle and other browsers allow.
            let start = self.scene.nodes.len();
            let mut fresh = Scope {
                source: scope.source,
                location: scope.location.clone(),
                types_floor: scope.types_floor,
                defs: HashMap::new(),
                outer: Some(&scope.defs),
                is: None,
                extern_depth: scope.extern_depth,
            };
            member.typed = self.value(member.ty, default, &mut fresh, None);
            if default_nodes.is_empty() {
                default_nodes = vec![0..0; count];
            }
            default_nodes[index] = start..self.scene.nodes.len();
        }
        let body = self.scene.nodes.len();
        let interface: Rc<[IfaceMember<'a>]> = Rc::from(interface);
        let mut env = IsEnv {
            name: p.name.text,
            name_span: p.name.span(),
            source: scope.source,
            interface: interface.clone(),
            slots: Vec::new(),
            connections: Vec::new(),
        };
        let mark = self.types.len();
        let roots = {
            let mut body_scope = Scope {
                source: scope.source,
                location: scope.location.clone(),
                types_floor: scope.types_floor,
                defs: HashMap::new(),
                outer: None,
                is: Some(&mut env),
                extern_depth: scope.extern_depth,
            };
            self.statements(&p.body, &mut body_scope, false)
        };
        self.types.truncate(mark);
        let depth = self.lowering.pop().map_or(0, |(_, depth)| depth);
        let (nodes, hidden, routes, pending) = self.leave_template();
        let mut template = Template {
            nodes,
            body,
            roots,
            hidden,
            routes,
            slots: env.slots,
            natives: pending.natives,
            externals: pending.externals,
            connections: env.connections,
            default_nodes,
        };
        template.shrink();
        (template, 1 + depth, interface)
    }

    /// An instance of `proto`: its interface values, then a copy of the template.
    pub fn instance(
        &mut self,
        proto: &Rc<ProtoDef<'a>>,
        node: &'a syntax::Node<'a>,
        def: Option<&Token<'a>>,
        scope: &mut Scope<'a, '_>,
    ) -> Option<Binding<'a>> {
        let at = scope.at(node.type_name.span());
        if let Some(native) = proto.native {
            return self.native(native, Some(proto), node, def, scope);
        }
        if self.in_template() {
            if proto.depth >= self.options.max_proto_depth {
                self.error(
                    Code::Limit,
                    at,
                    format!(
                        "PROTO instances nested deeper than {} (Options::max_proto_depth)",
                        self.options.max_proto_depth
                    ),
                );
                return None;
            }
            if let Some((_, depth)) = self.lowering.last_mut() {
                *depth = (*depth).max(proto.depth);
            }
        }
        let mut args: Vec<Option<Arg>> = vec![None; proto.interface.len()];
        // Instance members IS-connected to the enclosing PROTO's interface events: (member, the
        // enclosing interface's member).
        let mut pending: Vec<(usize, usize)> = Vec::new();
        for element in &node.body {
            match element {
                BodyElement::Field { name, value } => {
                    let Some(index) = self.iface_index(proto, name, Dir::Value, scope) else { continue };
                    let ty = proto.interface[index].ty;
                    if let Some(v) = self.value(ty, value, scope, None) {
                        args[index] = Some(Arg::Value(v));
                    }
                }
                BodyElement::Is { name, is, target } => {
                    let Some(index) = self.iface_index(proto, name, Dir::Any, scope) else { continue };
                    let m = &proto.interface[index];
                    if let Some((value, target)) = self.is_target(m.access, m.ty, name, is, target, scope) {
                        if let Some(outer) = value.filter(|_| m.access.has_value()) {
                            args[index] = Some(Arg::Outer(outer));
                        }
                        if let Some(target) = target {
                            pending.push((index, target));
                        }
                    }
                }
                BodyElement::Declaration(d) => self.error(Code::Declaration,
                    scope.at(d.access_token.span()),
                    format!("interface declarations are allowed only in Script nodes, not in an instance of PROTO `{}`", proto.name),
                ),
                BodyElement::Route(r) => self.route(r, scope),
                BodyElement::Proto(p) => self.define_proto(p, scope),
                BodyElement::ExternProto(e) => self.define_externproto(e, scope),
            }
        }
        if proto.template.nodes.is_empty() && proto.least_nodes > 0 {
            // Refused by the node budget where it was defined (reported there).
            return None;
        }
        let made = self.instantiate(proto, &args, scope.is.as_deref_mut(), at)?;
        // An instance inside another PROTO body, IS-connected to that PROTO's interface: routes
        // through the outer interface reach what this instance's members reach.
        if let Some(outer) = scope.is.as_deref_mut() {
            let info = InstanceInfo {
                proto: proto.clone(),
                base: made.base,
            };
            for (index, target) in pending {
                let reached = info.targets(index);
                outer
                    .connections
                    .extend(reached.into_iter().map(|(id, name)| (target, id, name)));
            }
        }
        let Some((&first, rest)) = made.roots.split_first() else {
            self.warn(
                Code::ProtoEmpty,
                at,
                format!(
                    "PROTO `{}` has no node in its body: this instance is empty and left out",
                    proto.name
                ),
            );
            return None;
        };
        self.scene.hidden.extend_from_slice(rest);
        let instance = def.map(|def| {
            self.scene.nodes[first.index()].name = Some(def.text.to_string());
            Rc::new(InstanceInfo {
                proto: proto.clone(),
                base: made.base,
            })
        });
        Some(Binding {
            node: first,
            instance,
        })
    }

    /// The interface member of `proto` named by `name`, or an error.
    fn iface_index(
        &mut self,
        proto: &ProtoDef<'a>,
        name: &Token<'a>,
        dir: Dir,
        scope: &Scope<'a, '_>,
    ) -> Option<usize> {
        if let Some((_, _, found)) = find(proto.members(), name.text, dir) {
            return proto.interface.iter().position(|m| m.name == found);
        }
        let (code, message) = match find(proto.members(), name.text, Dir::Any) {
            Some((access, _, _)) => (
                Code::EventValue,
                format!(
                    "`{}` is an {access} of PROTO `{}`: events have no value in a file",
                    name.text, proto.name
                ),
            ),
            None => {
                let fitting = proto.members().filter(|(a, _, _)| dir.fits(*a));
                let hint = crate::suggest::did_you_mean(name.text, fitting.map(|(_, _, n)| n));
                let message = format!("PROTO `{}` has no field `{}`{hint}", proto.name, name.text);
                (Code::UnknownField, message)
            }
        };
        let labels = vec![(proto.at(proto.name_span), "declared here".to_string())];
        self.error_with(code, scope.at(name.span()), message, labels);
        None
    }

    /// The member of the enclosing PROTO's interface that `IS target` names (its index), or the
    /// error: IS outside a PROTO body, or no such member.
    pub fn is_member(
        &mut self,
        is: &Token<'a>,
        target: &Token<'a>,
        scope: &Scope<'a, '_>,
    ) -> Option<usize> {
        let Some(env) = scope.is.as_deref() else {
            self.error(
                Code::IsOutsideProto,
                scope.at(is.span()),
                "IS is allowed only inside a PROTO body (4.8.3)".into(),
            );
            return None;
        };
        // The interface side may name an exposedField `zzz` as `set_zzz` or `zzz_changed` too.
        let found = find(env.members(), target.text, Dir::Any)
            .or_else(|| find(env.members(), target.text, Dir::In))
            .or_else(|| find(env.members(), target.text, Dir::Out));
        let index = found.and_then(|(_, _, n)| env.interface.iter().position(|m| m.name == n));
        if index.is_none() {
            let labels = vec![(env.at(env.name_span), "interface declared here".to_string())];
            let hint = crate::suggest::did_you_mean(target.text, env.members().map(|(_, _, n)| n));
            let message = format!(
                "IS `{}`: PROTO `{}` declares no such member{hint}",
                target.text, env.name
            );
            self.error_with(Code::IsMember, scope.at(target.span()), message, labels);
        }
        index
    }

    /// Check `name IS target` for a member of kind `access` and type `ty` against the enclosing
    /// PROTO's interface. Returns the interface member whose value flows in (for members with
    /// values on both sides) and the one whose events flow (none when Table 4.4 forbids the
    /// pairing), or reports the error.
    pub fn is_target(
        &mut self,
        access: AccessKind,
        ty: FieldType,
        name: &Token<'a>,
        is: &Token<'a>,
        target: &Token<'a>,
        scope: &mut Scope<'a, '_>,
    ) -> Option<(Option<usize>, Option<usize>)> {
        let index = self.is_member(is, target, scope)?;
        let env = scope.is.as_deref()?;
        let m = &env.interface[index];
        let (m_access, m_ty, m_name) = (m.access, m.ty, m.name);
        let labels = vec![(
            env.at(m.span),
            format!("{} {} `{}` declared here", m.access, m.ty, m.name),
        )];
        if m_ty != ty {
            self.error_with(Code::IsType,
                scope.at(target.span()),
                format!(
                    "IS connects {ty} `{}` to {m_ty} `{m_name}`: the types must be the same (4.8.3)",
                    name.text
                ),
                labels,
            );
            return None;
        }
        let value = (access.has_value() && m_access.has_value()).then_some(index);
        if !legal_is(access, m_access) {
            // Table 4.4 says no; browsers (Castle, white_dune's X3D PROTOs) take the value and
            // drop the events. So does this resolver, with a warning (an error when strict).
            self.warn_with(Code::IsAccess,
                scope.at(target.span()),
                format!(
                    "IS cannot connect the {access} `{}` to the interface {m_access} `{m_name}` (Table 4.4): only the value is taken, no events flow",
                    name.text
                ),
                labels,
            );
            return Some((value, None));
        }
        Some((value, Some(index)))
    }

    /// `name IS target` in the body of a node `id` inside a PROTO body.
    pub fn connect_is(
        &mut self,
        id: NodeId,
        name: &Token<'a>,
        is: &Token<'a>,
        target: &Token<'a>,
        scope: &mut Scope<'a, '_>,
    ) {
        // The body side may be written `translation`, `set_translation` or
        // `translation_changed` (4.8.3).
        let member = self
            .member(id, name.text, Dir::Any)
            .or_else(|| self.member(id, name.text, Dir::In))
            .or_else(|| self.member(id, name.text, Dir::Out));
        let Some(member) = member else {
            let type_name = self.scene.nodes[id.index()].type_name.clone();
            if super::extensions::is_extension(&type_name, name.text) {
                // A browser extension connected to the interface (`metadata IS metadata` in
                // X3D-era PROTOs): it has no meaning in the flat VRML97 scene.
                self.warn(Code::ExtensionField,
                    scope.at(name.span()),
                    format!("`{}` is a browser extension of {type_name}, not VRML97; its IS connection is left out", name.text),
                );
                return;
            }
            let names = self.member_names(id, Dir::Any);
            let hint = crate::suggest::did_you_mean(name.text, names.iter().map(String::as_str));
            self.error(
                Code::UnknownField,
                scope.at(name.span()),
                format!("{type_name} has no member `{}`{hint}", name.text),
            );
            return;
        };
        let Some((value, target)) =
            self.is_target(member.access, member.ty, name, is, target, scope)
        else {
            return;
        };
        let Some(env) = scope.is.as_deref_mut() else {
            return;
        };
        if let Some(index) = value {
            // The instance's value goes here; until then the field holds its type's initial
            // value (and counts as given, so a value written after the IS is "given twice").
            env.slots.push(Slot {
                node: id,
                target: SlotTarget::Field(member.name.clone()),
                member: index,
            });
            let initial = FieldValue::initial(member.ty);
            self.scene.nodes[id.index()].set(member.name.clone(), initial);
        }
        if let Some(target) = target {
            env.connections.push((target, id, member.name));
        }
    }
}
