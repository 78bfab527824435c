//! The resolved-scene front end (`wrl convert --expand`): a [`Scene`] into the X3D model, with
//! the naming rules of the resolved VRML printer: a node gets a DEF name only where it is
//! shared or routed, its own name when that is unique, a generated one otherwise; the nodes that
//! PROTO instances keep alive but do not render (4.8.3) stand under a Switch that shows none;
//! ROUTEs come last.

use crate::Options;
use crate::model::{
    Access, Declaration, ExternProto, Field, Init, Item, Node, NodeKind, NodeRef, Route, Statement,
    Value, X3d, X3dStatement,
};
use crate::names;
use crate::profile::Needs;
use std::borrow::Cow;
use std::collections::HashSet;
use vrml_parser::write::{push_f32, push_f64, push_i32};
use vrml_runtime::{FieldValue, Kept, NodeId, Scene};

/// The scene as X3D (see the module docs).
pub(crate) fn flatten<'a>(scene: &'a Scene, options: &Options) -> X3d<'a> {
    let mut flat = Flatten::new(scene, options);
    let mut statements = Vec::new();
    let used: Vec<bool> = flat.extern_protos_used();
    for (decl, used) in scene.extern_protos().iter().zip(used) {
        if !used {
            continue;
        }
        flat.needs.add("Core", 2);
        statements.push(Statement::ExternProto(Box::new(ExternProto {
            name: Cow::Borrowed(&decl.name),
            interface: decl
                .interface
                .iter()
                .map(|d| Declaration {
                    comments: Vec::new(),
                    access: d.access.into(),
                    type_name: Cow::Borrowed(d.ty.name()),
                    name: Cow::Borrowed(&d.name),
                    init: Init::None,
                })
                .collect(),
            urls: decl
                .urls
                .iter()
                .map(|u| Cow::Borrowed(u.as_str()))
                .collect(),
        })));
    }
    for &root in scene.roots() {
        let node = flat.node_ref(root);
        statements.push(Statement::Node(node));
    }
    // Hidden nodes, and route ends reached from nowhere else, live under a Switch that shows
    // none (whichChoice -1, its default).
    let mut hidden: Vec<NodeId> = scene.hidden().to_vec();
    for route in scene.routes() {
        for end in [route.from, route.to] {
            if !flat.reached[end.index()] && !hidden.contains(&end) {
                hidden.push(end);
            }
        }
    }
    if !hidden.is_empty() {
        flat.needs.node("Switch");
        let children = hidden.iter().map(|&id| flat.node_ref(id)).collect();
        statements.push(Statement::Node(NodeRef::Node(Box::new(Node {
            type_name: Cow::Borrowed("Switch"),
            kind: NodeKind::Builtin,
            def: None,
            items: vec![Item::Field(Field {
                name: Cow::Borrowed("children"),
                value: Value::Nodes(children),
            })],
        }))));
    }
    for route in scene.routes() {
        let (Some(from), Some(to)) = (flat.name(route.from), flat.name(route.to)) else {
            continue;
        };
        let field = |id: NodeId, name: &'a str| -> &'a str {
            match scene.node(id).interface() {
                Some(iface) => names::field(iface.name, name),
                None => name,
            }
        };
        statements.push(Statement::Route(Route {
            from_node: from,
            from_field: Cow::Borrowed(field(route.from, &route.from_field)),
            to_node: to,
            to_field: Cow::Borrowed(field(route.to, &route.to_field)),
        }));
    }
    // Kept X3D statements (`allow_x3d`): IMPORT, EXPORT and ROUTEs to IMPORTed nodes.
    for statement in scene.x3d_statements() {
        let name = |id: NodeId| flat.name(id);
        let converted = match statement {
            vrml_runtime::X3dStatement::Import {
                inline,
                exported,
                name: local,
            } => name(*inline).map(|inline| {
                let mut words = vec![inline, Cow::Borrowed("."), Cow::Borrowed(exported.as_str())];
                if local != exported {
                    words.extend([Cow::Borrowed("AS"), Cow::Borrowed(local.as_str())]);
                }
                Statement::X3d(X3dStatement {
                    keyword: Cow::Borrowed("IMPORT"),
                    words,
                })
            }),
            vrml_runtime::X3dStatement::Export {
                node,
                name: as_name,
            } => name(*node).map(|local| {
                let mut words = vec![local];
                if let Some(as_name) = as_name {
                    words.extend([Cow::Borrowed("AS"), Cow::Borrowed(as_name.as_str())]);
                }
                Statement::X3d(X3dStatement {
                    keyword: Cow::Borrowed("EXPORT"),
                    words,
                })
            }),
            vrml_runtime::X3dStatement::Route { from, to } => {
                let end = |end: &'a vrml_runtime::RouteEnd| match end {
                    vrml_runtime::RouteEnd::Node(id, event) => {
                        // A kept route from `LOD.level_changed` means X3D's SFInt32 event
                        // (the resolver keeps only that one), which keeps its name.
                        let field = match scene.node(*id).interface() {
                            Some(iface) if !(iface.name == "LOD" && event == "level_changed") => {
                                names::field(iface.name, event)
                            }
                            _ => event.as_str(),
                        };
                        name(*id).map(|n| (n, Cow::Borrowed(field)))
                    }
                    vrml_runtime::RouteEnd::Imported(node, event) => {
                        Some((Cow::Borrowed(node.as_str()), Cow::Borrowed(event.as_str())))
                    }
                };
                match (end(from), end(to)) {
                    (Some((from_node, from_field)), Some((to_node, to_field))) => {
                        Some(Statement::Route(Route {
                            from_node,
                            from_field,
                            to_node,
                            to_field,
                        }))
                    }
                    _ => None,
                }
            }
        };
        statements.extend(converted);
    }
    let (profile, components) = flat.needs.choose();
    X3d {
        profile,
        components,
        meta: Vec::new(),
        statements,
    }
}

struct Flatten<'a> {
    scene: &'a Scene,
    keep_defaults: bool,
    /// The DEF name each node is written with, if it needs one.
    names: Vec<Option<String>>,
    /// Whether the node was written already (the next occurrence is a USE).
    written: Vec<bool>,
    /// Whether the node is reached from the roots or the hidden nodes.
    reached: Vec<bool>,
    needs: Needs,
}

impl<'a> Flatten<'a> {
    fn new(scene: &'a Scene, options: &Options) -> Flatten<'a> {
        let n = scene.len();
        let mut refs = vec![0u32; n];
        let mut reached = vec![false; n];
        let mut order = Vec::new();
        let starts = scene.roots().iter().chain(scene.hidden());
        // Depth first, without recursion: a scene may be deep.
        let mut stack: Vec<NodeId> = Vec::new();
        for &start in starts.rev() {
            refs[start.index()] += 1;
            stack.push(start);
        }
        while let Some(id) = stack.pop() {
            if reached[id.index()] {
                continue;
            }
            reached[id.index()] = true;
            order.push(id);
            let children: Vec<NodeId> = scene.children(id).collect();
            for &child in children.iter().rev() {
                refs[child.index()] += 1;
                if !reached[child.index()] {
                    stack.push(child);
                }
            }
        }
        let mut routed = vec![false; n];
        // The nodes kept X3D statements name (IMPORT, EXPORT: `allow_x3d`) too.
        for id in scene.x3d_statements().iter().flat_map(|x| x.nodes()) {
            routed[id.index()] = true;
        }
        for route in scene.routes() {
            routed[route.from.index()] = true;
            routed[route.to.index()] = true;
            if !reached[route.from.index()] {
                order.push(route.from);
            }
            if !reached[route.to.index()] {
                order.push(route.to);
            }
        }
        let needed = |id: NodeId| refs[id.index()] > 1 || routed[id.index()];
        // Own names first come, first served; then generated ones that collide with none.
        let mut names: Vec<Option<String>> = vec![None; n];
        let mut taken: HashSet<String> = HashSet::new();
        for &id in &order {
            if !needed(id) || names[id.index()].is_some() {
                continue;
            }
            if let Some(own) = scene.node(id).def_name()
                && vrml_parser::is_name(own)
                && taken.insert(own.to_string())
            {
                names[id.index()] = Some(own.to_string());
            }
        }
        let own_names: HashSet<&str> = scene.nodes().filter_map(|(_, n)| n.def_name()).collect();
        let mut next = 1;
        for &id in &order {
            if !needed(id) || names[id.index()].is_some() {
                continue;
            }
            let base = scene
                .node(id)
                .def_name()
                .filter(|n| vrml_parser::is_name(n))
                .unwrap_or("");
            let name = loop {
                let candidate = format!("{base}_{next}");
                next += 1;
                if !taken.contains(&candidate) && !own_names.contains(candidate.as_str()) {
                    break candidate;
                }
            };
            taken.insert(name.clone());
            names[id.index()] = Some(name);
        }
        Flatten {
            scene,
            keep_defaults: options.keep_defaults,
            names,
            written: vec![false; n],
            reached,
            needs: Needs::default(),
        }
    }

    fn name(&self, id: NodeId) -> Option<Cow<'a, str>> {
        self.names
            .get(id.index())?
            .as_ref()
            .map(|n| Cow::Owned(n.clone()))
    }

    /// Which unloaded EXTERNPROTOs have an instance in the written scene.
    fn extern_protos_used(&self) -> Vec<bool> {
        let mut used = vec![false; self.scene.extern_protos().len()];
        for (id, node) in self.scene.nodes() {
            if let vrml_runtime::NodeKind::ExternProto(i) = node.kind()
                && self.reached[id.index()]
            {
                used[*i] = true;
            }
        }
        used
    }

    fn kind(&self, id: NodeId) -> (Cow<'a, str>, NodeKind) {
        let node = self.scene.node(id);
        match node.kind() {
            vrml_runtime::NodeKind::Builtin(_) => {
                (Cow::Borrowed(node.type_name()), NodeKind::Builtin)
            }
            vrml_runtime::NodeKind::Script(_) => (Cow::Borrowed("Script"), NodeKind::Script),
            vrml_runtime::NodeKind::ExternProto(i) => (
                Cow::Borrowed(self.scene.extern_protos()[*i].name.as_str()),
                NodeKind::ProtoInstance,
            ),
            vrml_runtime::NodeKind::Unknown { .. } => {
                (Cow::Borrowed(node.type_name()), NodeKind::Unknown)
            }
        }
    }

    fn node_ref(&mut self, id: NodeId) -> NodeRef<'a> {
        let (type_name, kind) = self.kind(id);
        if self.written[id.index()]
            && let Some(name) = self.name(id)
        {
            return NodeRef::Use {
                name,
                type_name,
                kind,
            };
        }
        self.written[id.index()] = true;
        let node = stacker::maybe_grow(64 * 1024, 1024 * 1024, || self.node(id, type_name, kind));
        NodeRef::Node(Box::new(node))
    }

    fn node(&mut self, id: NodeId, type_name: Cow<'a, str>, kind: NodeKind) -> Node<'a> {
        let scene = self.scene;
        let node = scene.node(id);
        let mut items = Vec::new();
        match node.kind() {
            vrml_runtime::NodeKind::Builtin(iface) => {
                self.needs.node(iface.name);
                let vrml97 = names::vrml97_defaults(iface.name);
                for (name, value, given) in node.values() {
                    let differs = vrml97.iter().any(|(f, _)| *f == name);
                    if !(given || self.keep_defaults || differs) {
                        continue;
                    }
                    if let Some((component, level)) =
                        crate::profile::field_component(iface.name, name)
                    {
                        self.needs.add(component, level);
                    }
                    let value = self.value(value);
                    items.push(Item::Field(Field {
                        name: Cow::Borrowed(names::field(iface.name, name)),
                        value,
                    }));
                }
            }
            vrml_runtime::NodeKind::Script(decls) => {
                self.needs.node("Script");
                for d in decls {
                    let init = match node.field(&d.name) {
                        Some(value) if d.access.has_value() => Init::Value(self.value(value)),
                        _ => Init::None,
                    };
                    items.push(Item::Declaration(Declaration {
                        comments: Vec::new(),
                        access: d.access.into(),
                        type_name: Cow::Borrowed(d.ty.name()),
                        name: Cow::Borrowed(&d.name),
                        init,
                    }));
                }
                for (name, value, given) in node.values() {
                    let builtin = matches!(name, "url" | "directOutput" | "mustEvaluate");
                    if !builtin || !(given || self.keep_defaults) {
                        continue;
                    }
                    let mut value = self.value(value);
                    if name == "url"
                        && let Value::Strings(urls) = &mut value
                    {
                        for url in urls {
                            if let Some(renamed) = names::script_url(url) {
                                *url = Cow::Owned(renamed);
                            }
                        }
                    }
                    items.push(Item::Field(Field {
                        name: Cow::Borrowed(name),
                        value,
                    }));
                }
            }
            vrml_runtime::NodeKind::ExternProto(_) => {
                for field in node.fields() {
                    let value = self.value(&field.value);
                    items.push(Item::Field(Field {
                        name: Cow::Borrowed(&field.name),
                        value,
                    }));
                }
            }
            vrml_runtime::NodeKind::Unknown { body } => {
                for kept in body {
                    items.push(self.kept(kept));
                }
            }
        }
        for kept in node.extensions() {
            items.push(self.kept(kept));
        }
        Node {
            type_name,
            kind,
            def: self.name(id),
            items,
        }
    }

    /// A field VRML97 does not define, kept as written or as resolved nodes.
    fn kept(&mut self, kept: &'a Kept) -> Item<'a> {
        match kept {
            Kept::Field(field) => {
                let value = self.value(&field.value);
                Item::Field(Field {
                    name: Cow::Borrowed(&field.name),
                    value,
                })
            }
            Kept::Text(text) => kept_text(text),
        }
    }

    fn value(&mut self, value: &'a FieldValue) -> Value<'a> {
        let floats = |v: &[f32], arity: usize, mf: bool| Value::Numbers {
            text: Cow::Owned(join(v, arity, mf, push_f32)),
            mf,
        };
        match value {
            FieldValue::SFBool(b) => Value::Bool(*b),
            FieldValue::SFColor(v) | FieldValue::SFVec3f(v) => floats(v, 3, false),
            FieldValue::SFFloat(v) => floats(std::slice::from_ref(v), 1, false),
            FieldValue::SFRotation(v) => floats(v, 4, false),
            FieldValue::SFVec2f(v) => floats(v, 2, false),
            FieldValue::SFTime(v) => Value::Numbers {
                text: Cow::Owned(join(std::slice::from_ref(v), 1, false, push_f64)),
                mf: false,
            },
            FieldValue::SFInt32(v) => Value::Numbers {
                text: Cow::Owned(join(std::slice::from_ref(v), 1, false, push_i32)),
                mf: false,
            },
            FieldValue::SFImage(image) => {
                let mut text = format!("{} {} {}", image.width, image.height, image.components);
                let digits = 2 * image.components.max(1) as usize;
                for p in &image.pixels {
                    text.push_str(&format!(" 0x{p:0digits$X}"));
                }
                Value::Numbers {
                    text: Cow::Owned(text),
                    mf: false,
                }
            }
            FieldValue::SFString(s) => Value::String(Cow::Borrowed(s)),
            FieldValue::SFNode(None) => Value::Node(None),
            FieldValue::SFNode(Some(id)) => Value::Node(Some(self.node_ref(*id))),
            FieldValue::MFColor(v) | FieldValue::MFVec3f(v) => floats(v.as_flattened(), 3, true),
            FieldValue::MFFloat(v) => floats(v, 1, true),
            FieldValue::MFRotation(v) => floats(v.as_flattened(), 4, true),
            FieldValue::MFVec2f(v) => floats(v.as_flattened(), 2, true),
            FieldValue::MFInt32(v) => Value::Numbers {
                text: Cow::Owned(join(v, 1, true, push_i32)),
                mf: true,
            },
            FieldValue::MFTime(v) => Value::Numbers {
                text: Cow::Owned(join(v, 1, true, push_f64)),
                mf: true,
            },
            FieldValue::MFString(v) => {
                Value::Strings(v.iter().map(|s| Cow::Borrowed(s.as_str())).collect())
            }
            FieldValue::MFNode(ids) => {
                Value::Nodes(ids.iter().map(|&id| self.node_ref(id)).collect())
            }
            FieldValue::X3d(v) if v.ty == vrml_parser::FieldType::MFBool => {
                Value::Bools(v.numbers.iter().map(|&x| x != 0.0).collect())
            }
            FieldValue::X3d(v) => Value::Numbers {
                text: Cow::Owned(join(
                    &v.numbers,
                    v.ty.x3d_arity().max(1),
                    v.ty.is_mf(),
                    push_f64,
                )),
                mf: v.ty.is_mf(),
            },
        }
    }
}

/// Numbers separated by spaces, `, ` between the tuples of an MF value.
fn join<T: Copy>(values: &[T], arity: usize, mf: bool, push: fn(&mut String, T)) -> String {
    let mut out = String::with_capacity(values.len() * 8);
    for (i, &v) in values.iter().enumerate() {
        if i > 0 {
            out.push_str(if mf && arity > 1 && i % arity == 0 {
                ", "
            } else {
                " "
            });
        }
        push(&mut out, v);
    }
    out
}

/// A kept text (`name value` as written, or an unknown node's interface declaration).
fn kept_text(text: &str) -> Item<'_> {
    let text = text.trim();
    let (first, rest) = split_word(text);
    if let Some(access) = vrml_parser::AccessKind::from_keyword(first) {
        let (type_name, rest) = split_word(rest);
        let (name, rest) = split_word(rest);
        return Item::Declaration(Declaration {
            comments: Vec::new(),
            access: Access::from(access),
            type_name: Cow::Borrowed(type_name),
            name: Cow::Borrowed(name),
            init: if rest.is_empty() {
                Init::None
            } else {
                Init::Value(Value::Verbatim(Cow::Borrowed(rest)))
            },
        });
    }
    Item::Field(Field {
        name: Cow::Borrowed(first),
        value: Value::Verbatim(Cow::Borrowed(rest)),
    })
}

fn split_word(s: &str) -> (&str, &str) {
    let s = s.trim_start();
    match s.find(|c: char| c.is_whitespace() || c == ',') {
        Some(i) => (
            &s[..i],
            s[i..].trim_start_matches([' ', '\t', '\n', '\r', ',']),
        ),
        None => (s, ""),
    }
}
