//! The naming plan: before the first byte is written, which nodes are printed, in which order,
//! how often each is met, the DEF name each gets, and the nodes the printer makes up (the
//! hidden nodes' Switch and the holders that give a hidden node a field of its type).

use crate::nodes::{self, NodeClass, NodeInterface};
use crate::scene::{Declaration, Kept, Node, NodeId, NodeKind, Scene};
use crate::value::FieldValue;
use std::borrow::Cow;
use std::collections::{HashMap, HashSet};

use super::WriteOptions;

/// What a node body writes, in order.
pub(super) enum Entry<'a> {
    /// A Script's eventIn or eventOut declaration: no value.
    Event(&'a Declaration),
    /// A Script's field declaration with its value.
    Declared(&'a Declaration, Cow<'a, FieldValue>),
    /// `name value`.
    Field(&'a str, &'a FieldValue),
    /// A field of unknown type kept as written ([`Kept::Text`]).
    Verbatim(&'a str),
}

impl Entry<'_> {
    pub(super) fn value(&self) -> Option<&FieldValue> {
        match self {
            Entry::Event(_) => None,
            Entry::Declared(_, v) => Some(v),
            Entry::Field(_, v) => Some(v),
            Entry::Verbatim(_) => None,
        }
    }
}

/// Everything decided before the first byte is written: which nodes are printed, in which
/// order, and the name each one gets.
pub(super) struct Plan<'a> {
    pub(super) scene: &'a Scene,
    pub(super) keep_defaults: bool,
    /// [`WriteOptions::threads`].
    pub(super) threads: usize,
    /// Nodes the printer makes up, as nodes `scene.nodes.len()..`: the `Switch` that holds
    /// the hidden nodes and the holders that give a hidden node a field of its type.
    pub(super) made: Vec<Node>,
    /// The hidden nodes' `Switch`, one of [`Plan::made`].
    pub(super) switch: Option<NodeId>,
    /// The DEF name of each node (the made ones included), if it gets one.
    pub(super) names: Vec<Option<String>>,
    /// Bytes the output is expected to take.
    pub(super) size: usize,
    /// For each root (and, last, the hidden nodes' Switch), the unloaded EXTERNPROTOs whose
    /// first instance in print order is in it: each declaration is written just before that
    /// root, so an unknown node of the same name written before it stays unknown.
    pub(super) extern_before: Vec<Vec<usize>>,
}

impl<'a> Plan<'a> {
    pub(super) fn new(scene: &'a Scene, options: &WriteOptions) -> Plan<'a> {
        let n = scene.nodes.len();
        let mut plan = Plan {
            scene,
            keep_defaults: options.keep_defaults,
            threads: options.threads,
            made: Vec::new(),
            switch: None,
            names: vec![None; n],
            size: 64,
            extern_before: Vec::new(),
        };
        let valid = |id: NodeId| id.index() < n;

        // Walk the graph in print order (the order of the printer's DFS), counting how often
        // each node is met.
        let mut refs = vec![0u32; n];
        let mut order = Vec::new();
        let mut stack: Vec<NodeId> = Vec::new();
        let mut walk =
            |plan: &mut Plan<'a>, start: NodeId, refs: &mut Vec<u32>, order: &mut Vec<NodeId>| {
                stack.push(start);
                while let Some(id) = stack.pop() {
                    let count = &mut refs[id.index()];
                    *count = count.saturating_add(1);
                    if *count > 1 {
                        continue;
                    }
                    order.push(id);
                    let node = &scene.nodes[id.index()];
                    let entries = plan.entries(id, node);
                    plan.size += estimate(node, &entries);
                    let first = stack.len();
                    for e in &entries {
                        if let Some(v) = e.value() {
                            stack.extend(v.nodes().iter().copied().filter(|&c| valid(c)));
                        }
                    }
                    // The stack pops last-in first, so put the children in reverse.
                    stack[first..].reverse();
                }
            };
        let mut declared = vec![false; scene.extern_protos.len()];
        let first_uses = |order: &[NodeId], declared: &mut Vec<bool>| -> Vec<usize> {
            let mut uses = Vec::new();
            for id in order {
                if let NodeKind::ExternProto(i) = scene.nodes[id.index()].kind
                    && let Some(d) = declared.get_mut(i)
                    && !*d
                {
                    *d = true;
                    uses.push(i);
                }
            }
            uses
        };
        for &root in &scene.roots {
            let seen = order.len();
            if valid(root) {
                walk(&mut plan, root, &mut refs, &mut order);
            }
            let uses = first_uses(&order[seen..], &mut declared);
            plan.extern_before.push(uses);
        }
        let hidden_from = order.len();
        let mut choice: Vec<NodeId> = scene.hidden.iter().copied().filter(|&h| valid(h)).collect();
        for &h in &choice {
            walk(&mut plan, h, &mut refs, &mut order);
        }
        let mut routed = vec![false; n];
        for route in &scene.routes {
            if !(valid(route.from) && valid(route.to)) {
                continue;
            }
            for end in [route.from, route.to] {
                routed[end.index()] = true;
                if refs[end.index()] == 0 {
                    // Neither printed nor below a printed node: keep it alive with the hidden.
                    choice.push(end);
                    walk(&mut plan, end, &mut refs, &mut order);
                }
            }
        }
        // The nodes kept X3D statements name (allow_x3d) need their names, as routed ones do.
        for id in scene.x3d.iter().flat_map(|x| x.nodes()) {
            if valid(id) {
                routed[id.index()] = true;
            }
        }
        let uses = first_uses(&order[hidden_from..], &mut declared);
        plan.extern_before.push(uses);
        if !choice.is_empty() {
            plan.size += 32 + 16 * choice.len();
            // A hidden node that is not a children node (a Material after the first node of a
            // PROTO body) may not stand in `choice` (Table 4.3): it goes into a holder whose
            // fields give it a place of its type, one holder per node.
            let choice: Vec<NodeId> = choice.into_iter().map(|id| plan.hold(id)).collect();
            let mut switch = made_node("Switch");
            switch.fields = vec![
                crate::scene::Field {
                    name: Cow::Borrowed("choice"),
                    value: FieldValue::MFNode(choice),
                },
                crate::scene::Field {
                    name: Cow::Borrowed("whichChoice"),
                    value: FieldValue::SFInt32(-1),
                },
            ];
            plan.switch = Some(plan.make(switch));
        }
        plan.names.resize(n + plan.made.len(), None);
        plan.size += 48 * scene.routes.len();
        plan.assign_names(&order, &refs, &routed);
        plan
    }

    /// Give names: first to the nodes that need one, in print order, then to the others that
    /// had one, where it is still free.
    pub(super) fn assign_names(&mut self, order: &[NodeId], refs: &[u32], routed: &[bool]) {
        let scene = self.scene;
        let own_name = |id: NodeId| {
            scene.nodes[id.index()]
                .name
                .as_deref()
                .filter(|name| is_id(name))
        };
        // Words of texts kept as written: generated names avoid them all, and names that such a
        // text DEFs are taken (a DEF there would rebind the name for the USEs after it).
        let mut words: HashSet<&str> = HashSet::new();
        let mut taken: HashSet<&str> = HashSet::new();
        for &id in order {
            let unknown = match &scene.nodes[id.index()].kind {
                NodeKind::Unknown { body } => body.as_slice(),
                _ => &[],
            };
            let extras = &scene.nodes[id.index()].extensions;
            let texts = unknown.iter().chain(extras).filter_map(|k| match k {
                Kept::Text(text) => Some(text.as_str()),
                Kept::Field(_) => None,
            });
            for text in texts {
                let mut after_def = false;
                for word in text
                    .split(|c: char| !is_id_char(c))
                    .filter(|w| !w.is_empty())
                {
                    words.insert(word);
                    if after_def {
                        taken.insert(word);
                    }
                    after_def = word == "DEF";
                }
            }
        }
        let reserved: HashSet<&str> = order.iter().filter_map(|&id| own_name(id)).collect();
        let mut emitted: HashSet<String> = HashSet::new();
        let mut next_suffix: HashMap<&str, u32> = HashMap::new();
        let needs = |id: NodeId| refs[id.index()] > 1 || routed[id.index()];
        for &id in order.iter().filter(|&&id| needs(id)) {
            let name = match own_name(id) {
                Some(name) if !emitted.contains(name) && !taken.contains(name) => name.to_string(),
                own => {
                    let base = own.unwrap_or("");
                    let suffix =
                        next_suffix
                            .entry(base)
                            .or_insert(if base.is_empty() { 1 } else { 2 });
                    loop {
                        let candidate = format!("{base}_{suffix}");
                        *suffix += 1;
                        let s = candidate.as_str();
                        if !reserved.contains(s) && !words.contains(s) && !emitted.contains(s) {
                            break candidate;
                        }
                    }
                }
            };
            emitted.insert(name.clone());
            self.names[id.index()] = Some(name);
        }
    }

    /// Node `id`: one of the scene's, or one the printer made.
    pub(super) fn node(&self, id: NodeId) -> Option<&Node> {
        let i = id.index();
        match self.scene.nodes.get(i) {
            Some(node) => Some(node),
            None => self.made.get(i - self.scene.nodes.len()),
        }
    }

    /// How many nodes [`Plan::node`] knows: the scene's and the made ones.
    pub(super) fn len(&self) -> usize {
        self.scene.nodes.len() + self.made.len()
    }

    /// Add a made node.
    pub(super) fn make(&mut self, node: Node) -> NodeId {
        self.made.push(node);
        self.size += 48;
        NodeId::new(self.len() - 1)
    }

    /// What stands in the hidden nodes' `choice` for the hidden node `id`: the node itself when
    /// it is a children node (or of a type the printer does not know), else the outermost of
    /// the holders made for it.
    pub(super) fn hold(&mut self, id: NodeId) -> NodeId {
        let class = match &self.scene.nodes[id.index()].kind {
            NodeKind::Builtin(iface) => iface.class,
            // A Script is a children node (6.40); unknown types are kept as they were.
            NodeKind::Script(_) | NodeKind::ExternProto(_) | NodeKind::Unknown { .. } => {
                return id;
            }
        };
        let Some(path) = holders(class) else {
            return id;
        };
        let mut inner = id;
        for &(type_name, field) in path.iter().rev() {
            let mut holder = made_node(type_name);
            holder.fields.push(crate::scene::Field {
                name: Cow::Borrowed(field),
                value: FieldValue::SFNode(Some(inner)),
            });
            inner = self.make(holder);
        }
        inner
    }

    pub(super) fn name(&self, id: NodeId) -> Option<&str> {
        self.names.get(id.index())?.as_deref()
    }

    /// What the body of `node` writes, in order.
    pub(super) fn entries<'n>(&self, id: NodeId, node: &'n Node) -> Vec<Entry<'n>>
    where
        'a: 'n,
    {
        let _ = id;
        let mut entries = self.typed_entries(node);
        entries.extend(node.extensions.iter().map(kept_entry));
        entries
    }

    pub(super) fn typed_entries<'n>(&self, node: &'n Node) -> Vec<Entry<'n>> {
        // A built-in's fields in interface order: those given, unless equal to the default,
        // or all of them with `keep_defaults`.
        let builtin = |iface: &'static NodeInterface, entries: &mut Vec<Entry<'n>>| {
            for member in iface.members.iter().filter(|m| m.access.has_value()) {
                let given = node.fields.iter().find(|f| f.name == member.name);
                let default = member.default_value();
                let value = match (given, default) {
                    (Some(f), Some(d)) if !self.keep_defaults && same(d, &f.value) => continue,
                    (Some(f), _) => &f.value,
                    (None, Some(d)) if self.keep_defaults => d,
                    (None, _) => continue,
                };
                entries.push(Entry::Field(member.name, value));
            }
        };
        let mut entries = Vec::new();
        match &node.kind {
            NodeKind::Builtin(iface) => builtin(iface, &mut entries),
            NodeKind::Script(decls) => {
                entries.extend(decls.iter().map(|d| {
                    if d.access.has_value() {
                        let value = node.fields.iter().find(|f| f.name == d.name).map_or_else(
                            || Cow::Owned(FieldValue::initial(d.ty)),
                            |f| Cow::Borrowed(&f.value),
                        );
                        Entry::Declared(d, value)
                    } else {
                        Entry::Event(d)
                    }
                }));
                if let Some(script) = nodes::builtin("Script") {
                    builtin(script, &mut entries);
                }
            }
            NodeKind::ExternProto(_) => {
                entries.extend(node.fields.iter().map(|f| Entry::Field(&f.name, &f.value)))
            }
            NodeKind::Unknown { body } => entries.extend(body.iter().map(kept_entry)),
        }
        entries
    }
}

/// A built-in node the printer makes, with its defaults.
pub(super) fn made_node(type_name: &str) -> Node {
    match nodes::builtin(type_name) {
        Some(iface) => Node::builtin(iface),
        // Not reached: the printer makes only built-ins of the table.
        None => Node {
            type_name: Cow::Owned(type_name.to_string()),
            kind: NodeKind::Unknown { body: Vec::new() },
            name: None,
            fields: Vec::new(),
            location: None,
            extensions: Vec::new(),
        },
    }
}

/// The holders that give a hidden node of class `class` a place of its type under a `Switch`
/// (Table 4.3), outermost first, as `(node type, field)`: a Material goes into
/// `Shape { appearance Appearance { material M } }`. `None` for children nodes, which stand in
/// `choice` themselves. MovieTexture, both a texture and a sound source, is held as a texture.
pub(super) fn holders(class: NodeClass) -> Option<&'static [(&'static str, &'static str)]> {
    const SHAPE_APPEARANCE: (&str, &str) = ("Shape", "appearance");
    const SHAPE_FACES: (&str, &str) = ("Shape", "geometry");
    let table: [(NodeClass, &'static [(&str, &str)]); 11] = [
        (NodeClass::GEOMETRY, &[("Shape", "geometry")]),
        (NodeClass::APPEARANCE, &[SHAPE_APPEARANCE]),
        (
            NodeClass::MATERIAL,
            &[SHAPE_APPEARANCE, ("Appearance", "material")],
        ),
        (
            NodeClass::TEXTURE,
            &[SHAPE_APPEARANCE, ("Appearance", "texture")],
        ),
        (
            NodeClass::TEXTURE_TRANSFORM,
            &[SHAPE_APPEARANCE, ("Appearance", "textureTransform")],
        ),
        (
            NodeClass::COORDINATE,
            &[SHAPE_FACES, ("IndexedFaceSet", "coord")],
        ),
        (
            NodeClass::COLOR,
            &[SHAPE_FACES, ("IndexedFaceSet", "color")],
        ),
        (
            NodeClass::NORMAL,
            &[SHAPE_FACES, ("IndexedFaceSet", "normal")],
        ),
        (
            NodeClass::TEXTURE_COORDINATE,
            &[SHAPE_FACES, ("IndexedFaceSet", "texCoord")],
        ),
        (
            NodeClass::FONT_STYLE,
            &[("Shape", "geometry"), ("Text", "fontStyle")],
        ),
        (NodeClass::AUDIO_SOURCE, &[("Sound", "source")]),
    ];
    if class.intersects(NodeClass::CHILDREN) {
        return None;
    }
    table
        .into_iter()
        .find(|(c, _)| class.intersects(*c))
        .map(|(_, path)| path)
}

pub(super) fn kept_entry(kept: &Kept) -> Entry<'_> {
    match kept {
        Kept::Text(text) => Entry::Verbatim(text),
        Kept::Field(field) => Entry::Field(&field.name, &field.value),
    }
}

/// A rough size of what `node` writes, for reserving the output.
pub(super) fn estimate(node: &Node, entries: &[Entry<'_>]) -> usize {
    let mut size = 8 + node.type_name.len();
    for e in entries {
        size += 32;
        if let Entry::Verbatim(text) = e {
            size += text.len();
        }
        size += match e.value() {
            // Generous: pages reserved and never written cost nothing, but a guess too small
            // copies the whole output once more.
            Some(FieldValue::MFColor(v) | FieldValue::MFVec3f(v)) => 40 * v.len(),
            Some(FieldValue::MFVec2f(v)) => 27 * v.len(),
            Some(FieldValue::MFRotation(v)) => 53 * v.len(),
            Some(FieldValue::MFFloat(v)) => 13 * v.len(),
            Some(FieldValue::MFTime(v)) => 22 * v.len(),
            Some(FieldValue::MFInt32(v)) => 12 * v.len(),
            Some(FieldValue::MFString(v)) => v.iter().map(|s| s.len() + 8).sum(),
            Some(FieldValue::MFNode(v)) => 8 * v.len(),
            Some(FieldValue::SFString(s)) => s.len(),
            Some(FieldValue::SFImage(image)) => 11 * image.pixels.len(),
            _ => 0,
        };
    }
    size
}

/// Bitwise equality for floats (so `-0` is not taken for the default `0`), `==` otherwise.
pub(super) fn same(a: &FieldValue, b: &FieldValue) -> bool {
    pub(super) fn bits(a: &[f32], b: &[f32]) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
    }
    pub(super) fn bits64(a: &[f64], b: &[f64]) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
    }
    use FieldValue as V;
    match (a, b) {
        (V::SFColor(x), V::SFColor(y)) | (V::SFVec3f(x), V::SFVec3f(y)) => bits(x, y),
        (V::SFFloat(x), V::SFFloat(y)) => x.to_bits() == y.to_bits(),
        (V::SFRotation(x), V::SFRotation(y)) => bits(x, y),
        (V::SFTime(x), V::SFTime(y)) => x.to_bits() == y.to_bits(),
        (V::SFVec2f(x), V::SFVec2f(y)) => bits(x, y),
        (V::MFColor(x), V::MFColor(y)) | (V::MFVec3f(x), V::MFVec3f(y)) => {
            bits(x.as_flattened(), y.as_flattened())
        }
        (V::MFFloat(x), V::MFFloat(y)) => bits(x, y),
        (V::MFRotation(x), V::MFRotation(y)) => bits(x.as_flattened(), y.as_flattened()),
        (V::MFTime(x), V::MFTime(y)) => bits64(x, y),
        (V::MFVec2f(x), V::MFVec2f(y)) => bits(x.as_flattened(), y.as_flattened()),
        _ => a == b,
    }
}

/// A character that may stand in an Id after its first (A.3 `IdRestChars`).
pub(super) fn is_id_char(c: char) -> bool {
    !matches!(
        c,
        '\0'..=' ' | '"' | '#' | '\'' | ',' | '.' | '[' | '\\' | ']' | '{' | '}' | '\x7f'
    )
}

/// Whether `s` can be written as a DEF name: an Id (A.3) that is not a keyword (4.3.1).
pub(super) fn is_id(s: &str) -> bool {
    vrml_parser::is_name(s)
}
