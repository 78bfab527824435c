//! The resolved printer: a [`Scene`] back to VRML97 text. See [`write()`] for the layout and the
//! naming rules.
//!
//! Writing is two passes: a plan (which nodes are written, in which order, how often each is met,
//! the names) and the text, one loop over a stack of tasks rather than a recursion, so that a
//! deep scene cannot overflow the stack. The text goes into one `String` whose size is reserved
//! up front; numbers are formatted straight into it by the shared encoders of
//! `vrml_parser::write`, without allocating.

use crate::nodes::{self, NodeInterface};
use crate::scene::{Declaration, Kept, Node, NodeId, NodeKind, Scene};
use crate::value::{FieldValue, Image};
use std::borrow::Cow;
use std::collections::{HashMap, HashSet};
use vrml_parser::write::{Level, push_f32, push_f64, push_i32, quote};

/// Lines are packed to this many columns (as the canonical printer does).
const WIDTH: usize = 80;

/// Options of [`write()`].
#[derive(Clone, Debug, Default)]
pub struct WriteOptions {
    /// Write fields equal to their defaults too (default false: leave them out).
    pub keep_defaults: bool,
}

/// Write a scene as VRML97 text that `vrml_parser::parse` reads and [`resolve`](crate::resolve)
/// turns back into the same scene. The output depends on the scene and the options only, and
/// writing it again after reading it back gives the same text.
///
/// ```
/// let source = "#VRML V2.0 utf8\nShape { geometry DEF B Box { size 1 1 1 } }\nShape { geometry USE B }\n";
/// let document = vrml_parser::parse(source).unwrap();
/// let scene = vrml_runtime::resolve(&document, &Default::default()).unwrap().scene;
/// let text = vrml_runtime::write(&scene, &Default::default());
/// assert_eq!(
///     text,
///     "#VRML V2.0 utf8\nShape {\n  geometry DEF B Box {\n    size 1 1 1\n  }\n}\nShape {\n  geometry USE B\n}\n"
/// );
/// ```
///
/// # Layout
/// * `#VRML V2.0 utf8`, then the root nodes in order, the hidden nodes (see below) and last the
///   ROUTEs, so that every ROUTE comes after both of its nodes (4.6). An unloaded EXTERNPROTO
///   with instances is declared just before the root that holds its first instance.
/// * A node is `Type {`, one field per line two spaces deeper, `}`; without fields `Type {}`.
/// * SF values stay on the field's line. MF values are `[]` when empty and `[ a b ]` on the
///   field's line when that fits in 80 columns; otherwise `[`, the items packed into lines of 80
///   columns one level deeper, `]`. Tuples (MFVec3f, MFColor, MFRotation, MFVec2f) are separated
///   by commas (`x y z, x y z`). In an MFInt32 field whose name ends in `Index` (coordIndex,
///   colorIndex...) a line ends after each `-1`, so that each face is a line. MFString and MFNode
///   put one item per line (MFNode always in brackets). An SFImage is `width height components`
///   and the pixels in hex, `2 * components` digits each (`0xFF0000` is a red RGB pixel, `0x80`
///   a grey one-component pixel), wrapped like numbers.
/// * Floats are the shortest text that reads back to the same value
///   ([`push_f32`](vrml_parser::write::push_f32)); strings keep their line breaks.
/// * Fields equal to the built-in default are left out, unless [`WriteOptions::keep_defaults`].
///   A Script writes its declarations first, in order (`eventIn SFTime touch`,
///   `field SFNode target USE T`; a declared field always has its value), then `url`,
///   `directOutput` and `mustEvaluate` like built-in fields. An instance of an unloaded
///   EXTERNPROTO writes the fields its file gave. A node of unknown type, and a browser
///   extension field, write their [`Kept`] fields in order: text as it was written, one field a
///   line, and node values like any others.
///
/// # Names
/// A node gets a DEF name where one is needed: where it is shared (met more than once from the
/// roots, the hidden nodes and SFNode/MFNode fields) or is the end of a ROUTE. Its first
/// occurrence in print order is `DEF name`, the later ones `USE name` (so a Script field may
/// point back at its own Script). A node keeps the name it had in its file when that name is
/// unique among the names written; a node that needs a name but has none, or whose name another
/// node took first in print order, gets a generated one (`Name_2`, `Name_3`... or `_1`, `_2`...)
/// that equals no node's own name and no word of a kept text. A node that is neither
/// shared nor routed is written without a name: the flat scene has no use for it. Names that are
/// not valid Ids (A.3) or are keywords are replaced like missing ones.
///
/// # Hidden nodes
/// [`Scene::hidden`] nodes exist and run but are not rendered (4.8.3), so they are written as
/// the choices of a `Switch` that shows none (`whichChoice -1`, its default, so the Switch reads
/// back as an ordinary one and writes the same). It gets no name: nothing refers to it. A ROUTE
/// end that is neither a root, nor below one, nor hidden goes there too, so that every ROUTE
/// has its nodes.
///
/// # Limits
/// Node ids outside [`Scene::nodes`] are left out (NULL in an SFNode, skipped in an MFNode,
/// the ROUTE dropped). A kept text is not read (only an unknown node's interface declarations
/// can hold nodes as text): a `USE` in one of a node outside that had to be renamed no longer
/// finds it. Infinities and NaN, which VRML cannot spell, are written
/// as the largest finite value and `0`.
pub fn write(scene: &Scene, options: &WriteOptions) -> String {
    let mut bytes = Vec::new();
    // Writing into a Vec cannot fail, and the printer writes only str pieces.
    let _ = write_to(scene, options, &mut bytes);
    String::from_utf8(bytes).unwrap_or_default()
}

/// [`write()`] into an `io::Write`, a megabyte at a time: a scene with millions of points (an
/// expanded mountain) is never held twice, as a scene and as one big string.
pub fn write_to(
    scene: &Scene,
    options: &WriteOptions,
    sink: &mut dyn std::io::Write,
) -> std::io::Result<()> {
    let plan = Plan::new(scene, options);
    let mut out = String::with_capacity(plan.size.min(FLUSH_AT * 2));
    out.push_str("#VRML V2.0 utf8\n");
    let mut printer = Printer {
        plan: &plan,
        written: vec![false; scene.nodes.len() + 1],
        out,
        tasks: Vec::new(),
        sink,
        failed: None,
    };
    // Only the unloaded EXTERNPROTOs that have instances, each before its first one: one met
    // only in a PROTO nobody instantiated has no place in a flat scene.
    for (position, &root) in scene.roots.iter().enumerate() {
        for &i in plan.extern_before.get(position).into_iter().flatten() {
            push_externproto(&mut printer.out, &scene.extern_protos[i]);
        }
        if printer.plan.node(root).is_some() {
            printer.run(Task::Node(root, Level(0)));
        }
    }
    if let Some(uses) = plan.extern_before.get(scene.roots.len()) {
        for &i in uses {
            push_externproto(&mut printer.out, &scene.extern_protos[i]);
        }
    }
    if printer.plan.switch.is_some() {
        printer.run(Task::Node(printer.plan.switch_id(), Level(0)));
    }
    let Printer {
        mut out,
        sink,
        failed,
        ..
    } = printer;
    if let Some(e) = failed {
        return Err(e);
    }
    for route in &scene.routes {
        let (Some(from), Some(to)) = (plan.name(route.from), plan.name(route.to)) else {
            // An end outside the arena: there is no node to name.
            continue;
        };
        out.push_str("ROUTE ");
        out.push_str(from);
        out.push('.');
        out.push_str(&route.from_field);
        out.push_str(" TO ");
        out.push_str(to);
        out.push('.');
        out.push_str(&route.to_field);
        out.push('\n');
    }
    for statement in &scene.x3d {
        if let Some(line) = statement.classic(|id| plan.name(id)) {
            out.push_str(&line);
            out.push('\n');
        }
    }
    sink.write_all(out.as_bytes())
}

/// `EXTERNPROTO Name [ interface ] [ urls ]` on lines of their own.
fn push_externproto(out: &mut String, decl: &crate::scene::ExternProtoDecl) {
    out.push_str("EXTERNPROTO ");
    out.push_str(&decl.name);
    if decl.interface.is_empty() {
        out.push_str(" []");
    } else {
        out.push_str(" [\n");
        for d in &decl.interface {
            indent(out, Level(1));
            push_declaration(out, d);
            out.push('\n');
        }
        out.push(']');
    }
    out.push(' ');
    let col = line_width(out);
    mf_string(out, &decl.urls, col, Level(0));
    out.push('\n');
}

/// The printer hands its text to the sink when it holds this many bytes.
const FLUSH_AT: usize = 1 << 20;

/// MF values with more items than this are written in chunks, formatted on both cores.
const BIG: usize = 1 << 16;

/// What a node body writes, in order.
enum Entry<'a> {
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
    fn value(&self) -> Option<&FieldValue> {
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
struct Plan<'a> {
    scene: &'a Scene,
    keep_defaults: bool,
    /// The `Switch` that holds the hidden nodes, as node `scene.nodes.len()`.
    switch: Option<Node>,
    /// The DEF name of each node (the switch included), if it gets one.
    names: Vec<Option<String>>,
    /// Bytes the output is expected to take.
    size: usize,
    /// For each root (and, last, the hidden nodes' Switch), the unloaded EXTERNPROTOs whose
    /// first instance in print order is in it: each declaration is written just before that
    /// root, so an unknown node of the same name written before it stays unknown.
    extern_before: Vec<Vec<usize>>,
}

impl<'a> Plan<'a> {
    fn new(scene: &'a Scene, options: &WriteOptions) -> Plan<'a> {
        let n = scene.nodes.len();
        let mut plan = Plan {
            scene,
            keep_defaults: options.keep_defaults,
            switch: None,
            names: vec![None; n + 1],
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
            plan.switch = nodes::builtin("Switch").map(|iface| Node {
                type_name: Cow::Borrowed(iface.name),
                kind: NodeKind::Builtin(iface),
                name: None,
                fields: vec![
                    crate::scene::Field {
                        name: Cow::Borrowed("choice"),
                        value: FieldValue::MFNode(choice),
                    },
                    crate::scene::Field {
                        name: Cow::Borrowed("whichChoice"),
                        value: FieldValue::SFInt32(-1),
                    },
                ],
                location: None,
                extensions: Vec::new(),
            });
        }
        plan.size += 48 * scene.routes.len();
        plan.assign_names(&order, &refs, &routed);
        plan
    }

    /// Give names: first to the nodes that need one, in print order, then to the others that
    /// had one, where it is still free.
    fn assign_names(&mut self, order: &[NodeId], refs: &[u32], routed: &[bool]) {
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

    fn switch_id(&self) -> NodeId {
        NodeId::new(self.scene.nodes.len())
    }

    /// Node `id`: one of the scene's, or the hidden nodes' Switch.
    fn node(&self, id: NodeId) -> Option<&Node> {
        let i = id.index();
        match self.scene.nodes.get(i) {
            Some(node) => Some(node),
            None if i == self.scene.nodes.len() => self.switch.as_ref(),
            None => None,
        }
    }

    fn name(&self, id: NodeId) -> Option<&str> {
        self.names.get(id.index())?.as_deref()
    }

    /// What the body of `node` writes, in order.
    fn entries<'n>(&self, id: NodeId, node: &'n Node) -> Vec<Entry<'n>>
    where
        'a: 'n,
    {
        let _ = id;
        let mut entries = self.typed_entries(node);
        entries.extend(node.extensions.iter().map(kept_entry));
        entries
    }

    fn typed_entries<'n>(&self, node: &'n Node) -> Vec<Entry<'n>> {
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

fn kept_entry(kept: &Kept) -> Entry<'_> {
    match kept {
        Kept::Text(text) => Entry::Verbatim(text),
        Kept::Field(field) => Entry::Field(&field.name, &field.value),
    }
}

/// A rough size of what `node` writes, for reserving the output.
fn estimate(node: &Node, entries: &[Entry<'_>]) -> usize {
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

/// One step of the printer. The printer is a loop over a stack of these instead of a recursion
/// over the node graph, so depth costs heap, not stack.
enum Task<'a> {
    /// A node at the cursor: `DEF n Type { ... }`, `Type {}`, `USE n`. The level is the one of
    /// the line it starts on.
    Node(NodeId, Level),
    /// One line of a node body.
    Entry(Entry<'a>, Level),
    /// The `}` of a body, on its own line.
    Close(Level),
    /// The `]` of an MFNode list, on its own line, and the end of that line.
    CloseList(Level),
    /// Indentation at the start of a line.
    Indent(Level),
    /// The end of a line.
    Newline,
}

struct Printer<'p, 'a> {
    plan: &'p Plan<'a>,
    /// Whether each node has been written (its DEF is behind, so the next one is a USE).
    written: Vec<bool>,
    /// Text not yet handed to the sink.
    out: String,
    tasks: Vec<Task<'p>>,
    sink: &'p mut dyn std::io::Write,
    /// The first error of the sink; writing stops sending once there is one.
    failed: Option<std::io::Error>,
}

impl<'p> Printer<'p, '_> {
    /// Write `task` (a root: a node on its own line) and all it leads to.
    fn run(&mut self, task: Task<'p>) {
        self.tasks.push(Task::Newline);
        self.tasks.push(task);
        while let Some(task) = self.tasks.pop() {
            match task {
                Task::Node(id, level) => self.node(id, level),
                Task::Entry(entry, level) => self.entry(entry, level),
                Task::Close(level) => {
                    indent(&mut self.out, level);
                    self.out.push('}');
                }
                Task::CloseList(level) => {
                    indent(&mut self.out, level);
                    self.out.push_str("]\n");
                }
                Task::Indent(level) => indent(&mut self.out, level),
                Task::Newline => {
                    self.out.push('\n');
                    // At a line's end, so that column counts never span a flush.
                    if self.out.len() >= FLUSH_AT {
                        self.flush();
                    }
                }
            }
        }
    }

    /// Hand the text so far to the sink.
    fn flush(&mut self) {
        if self.failed.is_none()
            && let Err(e) = self.sink.write_all(self.out.as_bytes())
        {
            self.failed = Some(e);
        }
        self.out.clear();
    }

    /// A big MF value (more than [`BIG`] items): `[`, then chunks of items, each starting on a
    /// line of its own, formatted two at a time on two threads and handed to the sink as they
    /// come, then `]`. Inside a chunk the layout is the one of small lists.
    fn big_array(&mut self, name: &str, value: &FieldValue, level: Level) -> bool {
        let inner = level.next();
        let faces = name.ends_with("Index");
        let chunks: Vec<Box<dyn Fn() -> String + Sync + '_>> = match value {
            FieldValue::MFVec3f(v) | FieldValue::MFColor(v) if v.len() > BIG => {
                chunked(v, |c| chunk_text(c, inner, true, |o, t| push_floats(o, t)))
            }
            FieldValue::MFVec2f(v) if v.len() > BIG => {
                chunked(v, |c| chunk_text(c, inner, true, |o, t| push_floats(o, t)))
            }
            FieldValue::MFRotation(v) if v.len() > BIG => {
                chunked(v, |c| chunk_text(c, inner, true, |o, t| push_floats(o, t)))
            }
            FieldValue::MFFloat(v) if v.len() > BIG => {
                chunked(v, |c| chunk_text(c, inner, false, |o, x| push_f32(o, *x)))
            }
            FieldValue::MFInt32(v) if v.len() > BIG && faces => face_chunks(v, inner),
            FieldValue::MFInt32(v) if v.len() > BIG => {
                chunked(v, |c| chunk_text(c, inner, false, |o, x| push_i32(o, *x)))
            }
            _ => return false,
        };
        self.out.push('[');
        for pair in chunks.chunks(2) {
            let texts: Vec<String> = std::thread::scope(|s| {
                let later = pair.get(1).map(|f| s.spawn(f));
                let first = pair[0]();
                let mut texts = vec![first];
                if let Some(later) = later {
                    texts.push(later.join().unwrap_or_default());
                }
                texts
            });
            for text in texts {
                self.out.push_str(&text);
                if self.out.len() >= FLUSH_AT {
                    self.flush();
                }
            }
        }
        self.out.push('\n');
        indent(&mut self.out, level);
        self.out.push(']');
        true
    }

    fn node(&mut self, id: NodeId, level: Level) {
        let plan = self.plan;
        let Some(node) = plan.node(id) else {
            self.out.push_str("NULL");
            return;
        };
        let name = plan.name(id);
        if self.written.get(id.index()).copied().unwrap_or(true) {
            match name {
                Some(name) => {
                    self.out.push_str("USE ");
                    self.out.push_str(name);
                }
                // Not reached: a node met twice is shared, and shared nodes all have names.
                None => self.out.push_str("NULL"),
            }
            return;
        }
        if let Some(name) = name {
            self.out.push_str("DEF ");
            self.out.push_str(name);
            self.out.push(' ');
        }
        self.mark_written(id);
        self.out.push_str(&node.type_name);
        let entries = plan.entries(id, node);
        if entries.is_empty() {
            self.out.push_str(" {}");
            return;
        }
        self.out.push_str(" {\n");
        self.tasks.push(Task::Close(level));
        let inner = level.next();
        let first = self.tasks.len();
        self.tasks
            .extend(entries.into_iter().map(|e| Task::Entry(e, inner)));
        self.tasks[first..].reverse();
    }

    fn mark_written(&mut self, id: NodeId) {
        if let Some(w) = self.written.get_mut(id.index()) {
            *w = true;
        }
    }

    fn entry(&mut self, entry: Entry<'p>, level: Level) {
        let out = &mut self.out;
        indent(out, level);
        let value = match &entry {
            Entry::Event(d) => {
                push_declaration(out, d);
                out.push('\n');
                return;
            }
            Entry::Declared(d, value) => {
                push_declaration(out, d);
                out.push(' ');
                (d.name.as_str(), value.as_ref())
            }
            Entry::Field(name, value) => {
                out.push_str(name);
                out.push(' ');
                (*name, *value)
            }
            Entry::Verbatim(text) => {
                out.push_str(text);
                out.push('\n');
                return;
            }
        };
        let (name, value) = value;
        match value {
            FieldValue::SFNode(None) => out.push_str("NULL\n"),
            FieldValue::SFNode(Some(child)) => {
                let child = *child;
                self.tasks.push(Task::Newline);
                self.tasks.push(Task::Node(child, level));
            }
            FieldValue::MFNode(children) => {
                let count = self.plan.scene.nodes.len();
                let valid = |c: &&NodeId| c.index() < count;
                if !children.iter().any(|c| c.index() < count) {
                    out.push_str("[]\n");
                    return;
                }
                out.push_str("[\n");
                self.tasks.push(Task::CloseList(level));
                let inner = level.next();
                for &child in children.iter().rev().filter(valid) {
                    self.tasks.push(Task::Newline);
                    self.tasks.push(Task::Node(child, inner));
                    self.tasks.push(Task::Indent(inner));
                }
            }
            _ => {
                if !self.big_array(name, value, level) {
                    let out = &mut self.out;
                    let col = line_width(out);
                    push_value(out, name, value, col, level);
                }
                self.out.push('\n');
            }
        }
    }
}

/// `field SFNode target`, `eventIn SFTime touch`.
fn push_declaration(out: &mut String, d: &Declaration) {
    out.push_str(d.access.keyword());
    out.push(' ');
    out.push_str(d.ty.name());
    out.push(' ');
    out.push_str(&d.name);
}

fn indent(out: &mut String, level: Level) {
    for _ in 0..level.0 {
        out.push_str("  ");
    }
}

/// Columns on the last line of `out`.
fn line_width(out: &str) -> usize {
    let bytes = out.as_bytes();
    bytes.len() - bytes.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1)
}

/// A value that holds no node, at column `col` of a line of level `level`.
fn push_value(out: &mut String, name: &str, value: &FieldValue, col: usize, level: Level) {
    match value {
        FieldValue::SFBool(b) => out.push_str(if *b { "TRUE" } else { "FALSE" }),
        FieldValue::SFColor(v) | FieldValue::SFVec3f(v) => push_floats(out, v),
        FieldValue::SFFloat(v) => push_f32(out, *v),
        FieldValue::SFImage(image) => push_image(out, image, col, level),
        FieldValue::SFInt32(v) => push_i32(out, *v),
        FieldValue::SFRotation(v) => push_floats(out, v),
        FieldValue::SFString(s) => quote(out, s),
        FieldValue::SFTime(v) => push_f64(out, *v),
        FieldValue::SFVec2f(v) => push_floats(out, v),
        FieldValue::MFColor(v) | FieldValue::MFVec3f(v) => mf(
            out,
            v,
            col,
            level,
            true,
            |o, t| push_floats(o, t),
            |_| false,
        ),
        FieldValue::MFFloat(v) => mf(out, v, col, level, false, |o, x| push_f32(o, *x), |_| false),
        FieldValue::MFInt32(v) => {
            let faces = name.ends_with("Index");
            if faces && v.len() > WIDTH / 2 {
                return mf_faces(out, v, level);
            }
            mf(
                out,
                v,
                col,
                level,
                false,
                |o, x| push_i32(o, *x),
                |x| faces && *x == -1,
            )
        }
        FieldValue::MFRotation(v) => mf(
            out,
            v,
            col,
            level,
            true,
            |o, t| push_floats(o, t),
            |_| false,
        ),
        FieldValue::MFString(v) => mf_string(out, v, col, level),
        FieldValue::MFTime(v) => mf(out, v, col, level, false, |o, x| push_f64(o, *x), |_| false),
        FieldValue::MFVec2f(v) => mf(
            out,
            v,
            col,
            level,
            true,
            |o, t| push_floats(o, t),
            |_| false,
        ),
        FieldValue::X3d(v) => out.push_str(&v.classic()),
        // Node values are the printer's business (they are tasks, not text).
        FieldValue::SFNode(_) | FieldValue::MFNode(_) => out.push_str("NULL"),
    }
}

fn push_floats(out: &mut String, v: &[f32]) {
    for (i, x) in v.iter().enumerate() {
        if i > 0 {
            out.push(' ');
        }
        push_f32(out, *x);
    }
}

/// Packs items into lines of at most [`WIDTH`] columns (an item longer than a line gets a line
/// of its own), continuation lines indented by `newline`.
struct Wrap {
    /// `\n` and the indentation of a continuation line.
    newline: String,
    col: usize,
    line_empty: bool,
}

impl Wrap {
    fn new(level: Level, col: usize, line_empty: bool) -> Wrap {
        let mut newline = String::with_capacity(1 + level.width());
        newline.push('\n');
        indent(&mut newline, level);
        Wrap {
            newline,
            col,
            line_empty,
        }
    }

    /// Write one item with `write`, after a space or at the start of a new line.
    fn item(&mut self, out: &mut String, write: impl FnOnce(&mut String)) {
        let start = out.len();
        if !self.line_empty {
            out.push(' ');
        }
        write(out);
        let added = out.len() - start;
        if !self.line_empty && self.col + added > WIDTH {
            // It does not fit: the space before it becomes a line break. Only the item moves.
            out.replace_range(start..start + 1, &self.newline);
            self.col = self.newline.len() - 1 + added - 1;
        } else {
            self.col += added;
        }
        self.line_empty = false;
    }

    fn break_line(&mut self, out: &mut String) {
        out.push_str(&self.newline);
        self.col = self.newline.len() - 1;
        self.line_empty = true;
    }
}

/// An MF list of numbers or number tuples. `tuples`: items are separated by `, ` (a comma after
/// each but the last). `breaks_after`: end the line after this item (the `-1` of a face).
fn mf<T>(
    out: &mut String,
    items: &[T],
    col: usize,
    level: Level,
    tuples: bool,
    write: impl Fn(&mut String, &T),
    breaks_after: impl Fn(&T) -> bool,
) {
    let Some((last, init)) = items.split_last() else {
        out.push_str("[]");
        return;
    };
    // On one line when it fits (and holds at most one face): `[ 0 0 0, 1 0 0 ]`.
    if items.len() <= WIDTH / 2 && !init.iter().any(&breaks_after) {
        let start = out.len();
        out.push_str("[ ");
        for (i, item) in items.iter().enumerate() {
            if i > 0 {
                out.push_str(if tuples { ", " } else { " " });
            }
            write(out, item);
        }
        out.push_str(" ]");
        if col + out.len() - start <= WIDTH {
            return;
        }
        out.truncate(start);
    }
    out.push('[');
    let mut wrap = Wrap::new(level.next(), 0, true);
    wrap.break_line(out);
    for item in init {
        wrap.item(out, |o| {
            write(o, item);
            if tuples {
                o.push(',');
            }
        });
        if breaks_after(item) {
            wrap.break_line(out);
        }
    }
    wrap.item(out, |o| write(o, last));
    out.push('\n');
    indent(out, level);
    out.push(']');
}

/// A long `*Index` list, one face per line: the common case of big meshes, written without the
/// general wrapping machinery (a face too long for a line is wrapped like any list).
fn mf_faces(out: &mut String, items: &[i32], level: Level) {
    out.reserve(items.len() * 8);
    out.push('[');
    faces_into(out, items, level.next());
    out.push('\n');
    indent(out, level);
    out.push(']');
}

/// The faces of an `*Index` list, each on a new line at `level`.
fn faces_into(out: &mut String, items: &[i32], level: Level) {
    let mut indent_text = String::new();
    indent(&mut indent_text, level);
    let faces = items.split_inclusive(|&x| x == -1);
    let mut buffer = itoa::Buffer::new();
    for face in faces {
        out.push('\n');
        let start = out.len();
        out.push_str(&indent_text);
        for (i, x) in face.iter().enumerate() {
            if i > 0 {
                out.push(' ');
            }
            out.push_str(buffer.format(*x));
        }
        if out.len() - start > WIDTH {
            // Rare: a face longer than a line.
            out.truncate(start - 1);
            let mut wrap = Wrap::new(level, 0, true);
            wrap.break_line(out);
            for x in face {
                wrap.item(out, |o| push_i32(o, *x));
            }
        }
    }
}

/// Items per chunk of a big array.
const CHUNK: usize = 1 << 17;

/// Formatters of the chunks of `items`, in order.
fn chunked<'v, T: Sync>(
    items: &'v [T],
    format: impl Fn(&[T]) -> String + Sync + Copy + 'v,
) -> Vec<Box<dyn Fn() -> String + Sync + 'v>> {
    items
        .chunks(CHUNK)
        .map(|c| Box::new(move || format(c)) as Box<dyn Fn() -> String + Sync + 'v>)
        .collect()
}

/// Formatters of the chunks of a big `*Index` list, cut after a `-1` so no face is split.
fn face_chunks<'v>(items: &'v [i32], level: Level) -> Vec<Box<dyn Fn() -> String + Sync + 'v>> {
    let mut chunks: Vec<Box<dyn Fn() -> String + Sync + 'v>> = Vec::new();
    let mut rest = items;
    while !rest.is_empty() {
        let end = rest[CHUNK.min(rest.len()) - 1..]
            .iter()
            .position(|&x| x == -1)
            .map_or(rest.len(), |p| CHUNK.min(rest.len()) + p);
        let (chunk, tail) = rest.split_at(end);
        chunks.push(Box::new(move || {
            let mut out = String::with_capacity(chunk.len() * 9);
            faces_into(&mut out, chunk, level);
            out
        }));
        rest = tail;
    }
    chunks
}

/// One chunk of a big list: a new line, then the items packed into lines of 80 columns.
fn chunk_text<T>(
    items: &[T],
    level: Level,
    tuples: bool,
    write: impl Fn(&mut String, &T),
) -> String {
    let mut out = String::with_capacity(items.len() * 12);
    let mut wrap = Wrap::new(level, 0, true);
    wrap.break_line(&mut out);
    for item in items {
        wrap.item(&mut out, |o| {
            write(o, item);
            if tuples {
                o.push(',');
            }
        });
    }
    out
}

/// An MFString: on one line when short and without line breaks, else one string per line.
fn mf_string(out: &mut String, items: &[String], col: usize, level: Level) {
    if items.is_empty() {
        out.push_str("[]");
        return;
    }
    let one_line = col + 3 + items.iter().map(|s| s.len() + 3).sum::<usize>() <= WIDTH
        && !items.iter().any(|s| s.contains(['\n', '\r']));
    if one_line {
        out.push('[');
        for s in items {
            out.push(' ');
            quote(out, s);
        }
        out.push_str(" ]");
        return;
    }
    out.push_str("[\n");
    for s in items {
        indent(out, level.next());
        quote(out, s);
        out.push('\n');
    }
    indent(out, level);
    out.push(']');
}

/// `width height components` and the pixels in hex, `2 * components` digits each (more when a
/// pixel has bits above its components, so that nothing is lost).
fn push_image(out: &mut String, image: &Image, col: usize, level: Level) {
    let start = out.len();
    push_i32(out, image.width as i32);
    out.push(' ');
    push_i32(out, image.height as i32);
    out.push(' ');
    push_i32(out, image.components as i32);
    let digits = 2 * image.components.clamp(1, 4) as usize;
    let mut wrap = Wrap::new(level.next(), col + out.len() - start, false);
    for &pixel in &image.pixels {
        wrap.item(out, |o| push_hex(o, pixel, digits));
    }
}

fn push_hex(out: &mut String, v: u32, min_digits: usize) {
    const HEX: &[u8; 16] = b"0123456789ABCDEF";
    let needed = (8 - v.leading_zeros() as usize / 4).max(min_digits);
    out.push_str("0x");
    for i in (0..needed).rev() {
        out.push(char::from(HEX[(v >> (4 * i)) as usize & 0xF]));
    }
}

/// Bitwise equality for floats (so `-0` is not taken for the default `0`), `==` otherwise.
fn same(a: &FieldValue, b: &FieldValue) -> bool {
    fn bits(a: &[f32], b: &[f32]) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
    }
    fn bits64(a: &[f64], b: &[f64]) -> bool {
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
fn is_id_char(c: char) -> bool {
    !matches!(
        c,
        '\0'..=' ' | '"' | '#' | '\'' | ',' | '.' | '[' | '\\' | ']' | '{' | '}' | '\x7f'
    )
}

/// Whether `s` can be written as a DEF name: an Id (A.3) that is not a keyword (4.3.1).
fn is_id(s: &str) -> bool {
    vrml_parser::is_name(s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{ExternProtoDecl, Field, Route};
    use vrml_parser::{AccessKind, FieldType};

    /// Add a built-in node as the resolver leaves it: the given values (the rest default).
    fn add(
        scene: &mut Scene,
        ty: &str,
        name: Option<&str>,
        set: Vec<(&'static str, FieldValue)>,
    ) -> NodeId {
        let iface = nodes::builtin(ty).unwrap();
        let mut node = Node {
            name: name.map(String::from),
            ..Node::builtin(iface)
        };
        for (field, value) in set {
            node.set(Cow::Borrowed(field), value);
        }
        push(scene, node)
    }

    fn push(scene: &mut Scene, node: Node) -> NodeId {
        scene.nodes.push(node);
        NodeId::new(scene.nodes.len() - 1)
    }

    fn children(ids: &[NodeId]) -> FieldValue {
        FieldValue::MFNode(ids.to_vec())
    }

    fn route(from: NodeId, from_field: &'static str, to: NodeId, to_field: &'static str) -> Route {
        Route {
            from,
            from_field: Cow::Borrowed(from_field),
            to,
            to_field: Cow::Borrowed(to_field),
        }
    }

    /// Write with default options, check that the output parses, and that writing is
    /// deterministic.
    fn written(scene: &Scene) -> String {
        written_with(scene, &WriteOptions::default())
    }

    fn written_with(scene: &Scene, options: &WriteOptions) -> String {
        let text = write(scene, options);
        if let Err(e) = vrml_parser::parse(&text) {
            panic!(
                "output does not parse: {}\n{text}",
                e.render(&text, "out.wrl")
            );
        }
        assert_eq!(write(scene, options), text);
        text
    }

    #[test]
    fn write_shared_node_is_def_then_use() {
        let mut s = Scene::default();
        let red = add(
            &mut s,
            "Material",
            None,
            vec![("diffuseColor", FieldValue::SFColor([1.0, 0.0, 0.0]))],
        );
        let look = add(
            &mut s,
            "Appearance",
            None,
            vec![("material", FieldValue::SFNode(Some(red)))],
        );
        let bx = add(&mut s, "Box", None, vec![]);
        let ball = add(
            &mut s,
            "Sphere",
            None,
            vec![("radius", FieldValue::SFFloat(2.5))],
        );
        let a = add(
            &mut s,
            "Shape",
            None,
            vec![
                ("appearance", FieldValue::SFNode(Some(look))),
                ("geometry", FieldValue::SFNode(Some(bx))),
            ],
        );
        let b = add(
            &mut s,
            "Shape",
            None,
            vec![
                ("appearance", FieldValue::SFNode(Some(look))),
                ("geometry", FieldValue::SFNode(Some(ball))),
            ],
        );
        let group = add(&mut s, "Group", None, vec![("children", children(&[a, b]))]);
        s.roots.push(group);
        assert_eq!(
            written(&s),
            "#VRML V2.0 utf8
Group {
  children [
    Shape {
      appearance DEF _1 Appearance {
        material Material {
          diffuseColor 1 0 0
        }
      }
      geometry Box {}
    }
    Shape {
      appearance USE _1
      geometry Sphere {
        radius 2.5
      }
    }
  ]
}
"
        );
    }

    #[test]
    fn write_names_kept_when_unique_and_renamed_when_not() {
        let mut s = Scene::default();
        // Two different shared nodes both named A, and an unshared node named A_2: the second
        // A may not become A_2.
        let a1 = add(&mut s, "Box", Some("A"), vec![]);
        let a2 = add(&mut s, "Sphere", Some("A"), vec![]);
        let other = add(&mut s, "Cone", Some("A_2"), vec![]);
        let solo = add(&mut s, "Cylinder", Some("Solo"), vec![]);
        let lone_a = add(&mut s, "Sphere", Some("A"), vec![]);
        let shape = |s: &mut Scene, g| {
            add(
                s,
                "Shape",
                None,
                vec![("geometry", FieldValue::SFNode(Some(g)))],
            )
        };
        let roots = [
            shape(&mut s, a1),
            shape(&mut s, lone_a),
            shape(&mut s, a2),
            shape(&mut s, a1),
            shape(&mut s, a2),
            shape(&mut s, other),
            shape(&mut s, solo),
        ];
        s.roots.extend(roots);
        let text = written(&s);
        let geometry: Vec<&str> = text
            .lines()
            .filter_map(|l| l.trim().strip_prefix("geometry "))
            .collect();
        assert_eq!(
            geometry,
            [
                "DEF A Box {}",
                // Unshared and its name is taken by a node that needs it: written without.
                "Sphere {}",
                "DEF A_3 Sphere {}",
                "USE A",
                "USE A_3",
                // Neither shared nor routed: no name, whatever it had.
                "Cone {}",
                "Cylinder {}",
            ]
        );
    }

    #[test]
    fn write_routed_nodes_get_names_and_routes_come_last() {
        let mut s = Scene::default();
        let clock = add(
            &mut s,
            "TimeSensor",
            Some("Clock"),
            vec![("loop", FieldValue::SFBool(true))],
        );
        let mover = add(
            &mut s,
            "PositionInterpolator",
            None,
            vec![
                ("key", FieldValue::MFFloat(vec![0.0, 1.0])),
                (
                    "keyValue",
                    FieldValue::MFVec3f(vec![[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),
                ),
            ],
        );
        let moved = add(&mut s, "Transform", None, vec![]);
        s.roots.extend([clock, mover, moved]);
        s.routes
            .push(route(clock, "fraction_changed", mover, "set_fraction"));
        s.routes
            .push(route(mover, "value_changed", moved, "set_translation"));
        assert_eq!(
            written(&s),
            "#VRML V2.0 utf8
DEF Clock TimeSensor {
  loop TRUE
}
DEF _1 PositionInterpolator {
  key [ 0 1 ]
  keyValue [ 0 0 0, 0 1 0 ]
}
DEF _2 Transform {}
ROUTE Clock.fraction_changed TO _1.set_fraction
ROUTE _1.value_changed TO _2.set_translation
"
        );
    }

    #[test]
    fn write_defaults_left_out_unless_kept() {
        let mut s = Scene::default();
        let bx = add(&mut s, "Box", None, vec![]);
        let v = add(
            &mut s,
            "Viewpoint",
            None,
            vec![
                ("description", FieldValue::SFString("front".into())),
                // Given, but equal to the default: left out all the same.
                ("jump", FieldValue::SFBool(true)),
                // -0 is not the default 0.
                ("position", FieldValue::SFVec3f([-0.0, 0.0, 10.0])),
            ],
        );
        let shape = add(
            &mut s,
            "Shape",
            None,
            vec![("geometry", FieldValue::SFNode(Some(bx)))],
        );
        s.roots.extend([shape, v]);
        assert_eq!(
            written(&s),
            "#VRML V2.0 utf8
Shape {
  geometry Box {}
}
Viewpoint {
  position -0 0 10
  description \"front\"
}
"
        );
        let all = written_with(
            &s,
            &WriteOptions {
                keep_defaults: true,
            },
        );
        assert!(
            all.contains("  geometry Box {\n    size 2 2 2\n  }\n"),
            "{all}"
        );
        assert!(all.contains("  appearance NULL\n"), "{all}");
        assert!(
            all.contains("  fieldOfView 0.785398\n  jump TRUE\n"),
            "{all}"
        );
        assert!(all.contains("  orientation 0 0 1 0\n"), "{all}");
    }

    fn decl(access: AccessKind, ty: FieldType, name: &str) -> Declaration {
        Declaration {
            access,
            ty,
            name: name.into(),
        }
    }

    #[test]
    fn write_script_declarations_then_builtin_fields() {
        let mut s = Scene::default();
        let target = add(&mut s, "Transform", Some("T"), vec![]);
        let script = NodeId::new(s.nodes.len());
        let decls = vec![
            decl(AccessKind::EventIn, FieldType::SFTime, "touch"),
            decl(AccessKind::Field, FieldType::SFNode, "target"),
            decl(AccessKind::Field, FieldType::SFNode, "me"),
            decl(AccessKind::Field, FieldType::SFFloat, "speed"),
            // A declared field without a value in the node still gets one written.
            decl(AccessKind::Field, FieldType::MFInt32, "none"),
            decl(AccessKind::EventOut, FieldType::SFBool, "done"),
        ];
        let field = |name: &'static str, value| Field {
            name: Cow::Borrowed(name),
            value,
        };
        push(
            &mut s,
            Node {
                type_name: Cow::Borrowed("Script"),
                kind: NodeKind::Script(decls),
                name: None,
                fields: vec![
                    field(
                        "url",
                        FieldValue::MFString(vec![
                            "javascript:\nfunction touch(v, t) {\n  done = \"yes\";\n}".into(),
                        ]),
                    ),
                    field("directOutput", FieldValue::SFBool(true)),
                    field("mustEvaluate", FieldValue::SFBool(false)),
                    field("target", FieldValue::SFNode(Some(target))),
                    field("me", FieldValue::SFNode(Some(script))),
                    field("speed", FieldValue::SFFloat(1.5)),
                ],
                location: None,
                extensions: Vec::new(),
            },
        );
        s.roots.extend([target, script]);
        assert_eq!(
            written(&s),
            "#VRML V2.0 utf8
DEF T Transform {}
DEF _1 Script {
  eventIn SFTime touch
  field SFNode target USE T
  field SFNode me USE _1
  field SFFloat speed 1.5
  field MFInt32 none []
  eventOut SFBool done
  url [
    \"javascript:
function touch(v, t) {
  done = \\\"yes\\\";
}\"
  ]
  directOutput TRUE
}
"
        );
    }

    #[test]
    fn write_hidden_nodes_under_a_switch_that_shows_none() {
        let mut s = Scene::default();
        let bx = add(&mut s, "Box", None, vec![]);
        let shape = add(
            &mut s,
            "Shape",
            None,
            vec![("geometry", FieldValue::SFNode(Some(bx)))],
        );
        let clock = add(&mut s, "TimeSensor", None, vec![]);
        let stray = add(
            &mut s,
            "TimeSensor",
            None,
            vec![("loop", FieldValue::SFBool(true))],
        );
        let lonely = add(&mut s, "ScalarInterpolator", None, vec![]);
        s.roots.push(shape);
        s.hidden.extend([clock, shape]);
        // A route end that is nowhere else goes under the Switch too.
        s.routes
            .push(route(stray, "fraction_changed", lonely, "set_fraction"));
        let text = written(&s);
        assert_eq!(
            text,
            "#VRML V2.0 utf8
DEF _1 Shape {
  geometry Box {}
}
Switch {
  choice [
    TimeSensor {}
    USE _1
    DEF _2 TimeSensor {
      loop TRUE
    }
    DEF _3 ScalarInterpolator {}
  ]
}
ROUTE _2.fraction_changed TO _3.set_fraction
"
        );
        let all = written_with(
            &s,
            &WriteOptions {
                keep_defaults: true,
            },
        );
        assert!(all.contains("  ]\n  whichChoice -1\n}\n"), "{all}");
    }

    #[test]
    fn write_unloaded_externproto_and_its_instances_but_not_unused_ones() {
        let mut s = Scene::default();
        s.extern_protos.push(ExternProtoDecl {
            name: "Torus".into(),
            interface: vec![
                decl(AccessKind::Field, FieldType::SFFloat, "inner"),
                decl(AccessKind::ExposedField, FieldType::MFVec3f, "points"),
                decl(AccessKind::EventIn, FieldType::SFTime, "spin"),
            ],
            urls: vec![
                "urn:inet:example.org:Torus".into(),
                "torus.wrl#Torus".into(),
            ],
            location: None,
        });
        s.extern_protos.push(ExternProtoDecl {
            name: "Empty".into(),
            interface: vec![],
            urls: vec![],
            location: None,
        });
        let field = |name: &'static str, value| Field {
            name: Cow::Borrowed(name),
            value,
        };
        let torus = push(
            &mut s,
            Node {
                type_name: Cow::Borrowed("Torus"),
                kind: NodeKind::ExternProto(0),
                name: None,
                fields: vec![field("inner", FieldValue::SFFloat(0.0))],
                location: None,
                extensions: Vec::new(),
            },
        );
        let shape = add(
            &mut s,
            "Shape",
            None,
            vec![("geometry", FieldValue::SFNode(Some(torus)))],
        );
        s.roots.push(shape);
        assert_eq!(
            written(&s),
            "#VRML V2.0 utf8
EXTERNPROTO Torus [
  field SFFloat inner
  exposedField MFVec3f points
  eventIn SFTime spin
] [ \"urn:inet:example.org:Torus\" \"torus.wrl#Torus\" ]
Shape {
  geometry Torus {
    inner 0
  }
}
"
        );
    }

    #[test]
    fn write_unknown_nodes_fields_as_kept_and_their_names_avoided() {
        let mut s = Scene::default();
        let shared = add(&mut s, "WorldInfo", None, vec![]);
        let body = vec![
            Kept::Text("size 1 2   3".into()),
            Kept::Text("field SFNode inner DEF _1 Foo {}".into()),
            Kept::Field(Field {
                name: Cow::Borrowed("info"),
                value: FieldValue::SFNode(Some(shared)),
            }),
        ];
        let blob = push(
            &mut s,
            Node {
                type_name: Cow::Borrowed("Blob"),
                kind: NodeKind::Unknown { body },
                name: None,
                fields: vec![],
                location: None,
                extensions: Vec::new(),
            },
        );
        let group = add(&mut s, "Group", None, vec![("children", children(&[blob]))]);
        s.roots.extend([group, shared, blob]);
        // `_1` is DEFined by the kept text: the generated names skip it. The node in the kept
        // field is named and written like any other, its first occurrence a DEF.
        assert_eq!(
            written(&s),
            "#VRML V2.0 utf8
Group {
  children [
    DEF _2 Blob {
      size 1 2   3
      field SFNode inner DEF _1 Foo {}
      info DEF _3 WorldInfo {}
    }
  ]
}
USE _3
USE _2
"
        );
    }

    #[test]
    fn write_lists_wrap_at_80_columns_and_faces_break_after_minus_one() {
        let mut s = Scene::default();
        let points: Vec<[f32; 3]> = (0..12)
            .map(|i| [i as f32 * 0.5, 0.0 - i as f32, 0.125])
            .collect();
        let coord = add(
            &mut s,
            "Coordinate",
            None,
            vec![("point", FieldValue::MFVec3f(points))],
        );
        let mut index = Vec::new();
        for f in 0..3 {
            index.extend([f, f + 1, f + 2, -1]);
        }
        // A face too long for one line wraps inside.
        index.extend(100..130);
        index.push(-1);
        let ifs = add(
            &mut s,
            "IndexedFaceSet",
            None,
            vec![
                ("coord", FieldValue::SFNode(Some(coord))),
                ("coordIndex", FieldValue::MFInt32(index)),
                ("creaseAngle", FieldValue::SFFloat(0.5)),
            ],
        );
        let shape = add(
            &mut s,
            "Shape",
            None,
            vec![("geometry", FieldValue::SFNode(Some(ifs)))],
        );
        s.roots.push(shape);
        let text = written(&s);
        assert_eq!(
            text,
            "#VRML V2.0 utf8
Shape {
  geometry IndexedFaceSet {
    coord Coordinate {
      point [
        0 0 0.125, 0.5 -1 0.125, 1 -2 0.125, 1.5 -3 0.125, 2 -4 0.125,
        2.5 -5 0.125, 3 -6 0.125, 3.5 -7 0.125, 4 -8 0.125, 4.5 -9 0.125,
        5 -10 0.125, 5.5 -11 0.125
      ]
    }
    coordIndex [
      0 1 2 -1
      1 2 3 -1
      2 3 4 -1
      100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117
      118 119 120 121 122 123 124 125 126 127 128 129 -1
    ]
    creaseAngle 0.5
  }
}
"
        );
        assert!(text.lines().all(|l| l.len() <= WIDTH));
    }

    #[test]
    fn write_numbers_without_brackets_room_and_small_lists_inline() {
        let mut s = Scene::default();
        let one_face = add(
            &mut s,
            "IndexedLineSet",
            None,
            vec![("coordIndex", FieldValue::MFInt32(vec![0, 1, 2, -1]))],
        );
        let floats: Vec<f32> = (0..40).map(|i| i as f32 / 8.0).collect();
        let ints: Vec<i32> = (0..30).map(|i| i * 1000).collect();
        let elevation = add(
            &mut s,
            "ElevationGrid",
            None,
            vec![("height", FieldValue::MFFloat(floats))],
        );
        let switch = add(
            &mut s,
            "Switch",
            None,
            vec![
                ("choice", children(&[])),
                ("whichChoice", FieldValue::SFInt32(3)),
            ],
        );
        let pixel = add(
            &mut s,
            "PixelTexture",
            None,
            vec![(
                "image",
                FieldValue::SFImage(Image {
                    width: 2,
                    height: 2,
                    components: 3,
                    pixels: vec![0xFF0000, 0xFF00, 0, 0xFFFFFF],
                }),
            )],
        );
        let grey = add(
            &mut s,
            "PixelTexture",
            None,
            vec![(
                "image",
                FieldValue::SFImage(Image {
                    width: 1,
                    height: 2,
                    components: 1,
                    pixels: vec![0x7, 0xFF],
                }),
            )],
        );
        let nav = add(
            &mut s,
            "NavigationInfo",
            None,
            vec![(
                "type",
                FieldValue::MFString(vec!["FLY".into(), "ANY".into()]),
            )],
        );
        let ts = add(
            &mut s,
            "TimeSensor",
            None,
            vec![("startTime", FieldValue::SFTime(1_700_000_000.25))],
        );
        let shape = add(
            &mut s,
            "Shape",
            None,
            vec![("geometry", FieldValue::SFNode(Some(one_face)))],
        );
        let shape2 = add(
            &mut s,
            "Shape",
            None,
            vec![("geometry", FieldValue::SFNode(Some(elevation)))],
        );
        s.roots
            .extend([shape, shape2, switch, pixel, grey, nav, ts]);
        let text = written(&s);
        assert!(text.contains("    coordIndex [ 0 1 2 -1 ]\n"), "{text}");
        assert!(
            text.contains(
                "    height [
      0 0.125 0.25 0.375 0.5 0.625 0.75 0.875 1 1.125 1.25 1.375 1.5 1.625 1.75
      1.875 2 2.125 2.25 2.375 2.5 2.625 2.75 2.875 3 3.125 3.25 3.375 3.5 3.625
      3.75 3.875 4 4.125 4.25 4.375 4.5 4.625 4.75 4.875
    ]
"
            ),
            "{text}"
        );
        assert!(text.contains("Switch {\n  whichChoice 3\n}\n"), "{text}");
        assert!(
            text.contains("  image 2 2 3 0xFF0000 0x00FF00 0x000000 0xFFFFFF\n"),
            "{text}"
        );
        assert!(text.contains("  image 1 2 1 0x07 0xFF\n"), "{text}");
        assert!(text.contains("  type [ \"FLY\" \"ANY\" ]\n"), "{text}");
        assert!(text.contains("  startTime 1700000000.25\n"), "{text}");
        let _ = ints;
    }

    #[test]
    fn write_strings_escape_quotes_and_backslashes_and_keep_newlines() {
        let mut s = Scene::default();
        let strings = vec![
            "say \"hi\"".to_string(),
            "C:\\path\\".into(),
            "two\nlines".into(),
            "".into(),
            "#not a comment".into(),
        ];
        let info = add(
            &mut s,
            "WorldInfo",
            None,
            vec![
                ("info", FieldValue::MFString(strings.clone())),
                ("title", FieldValue::SFString("a \\\" b".into())),
            ],
        );
        s.roots.push(info);
        let text = written(&s);
        assert_eq!(
            text,
            "#VRML V2.0 utf8
WorldInfo {
  info [
    \"say \\\"hi\\\"\"
    \"C:\\\\path\\\\\"
    \"two
lines\"
    \"\"
    \"#not a comment\"
  ]
  title \"a \\\\\\\" b\"
}
"
        );
        // The parser reads the strings back as they were.
        let doc = vrml_parser::parse(&text).unwrap();
        let mut found = Vec::new();
        collect_strings(&doc.statements, &mut found);
        let mut expected = strings;
        expected.push("a \\\" b".into());
        assert_eq!(found, expected);
    }

    fn collect_strings(statements: &[vrml_parser::Statement<'_>], found: &mut Vec<String>) {
        use vrml_parser::{BodyElement, NodeStatement, Statement, Value};
        fn value(v: &Value<'_>, found: &mut Vec<String>) {
            match v {
                Value::String(t) => found.push(vrml_parser::write::unquote(t.text)),
                Value::List(list) => list.items.iter().for_each(|i| value(i, found)),
                _ => {}
            }
        }
        for st in statements {
            if let Statement::Node(NodeStatement::Node(node)) = st {
                for e in &node.body {
                    if let BodyElement::Field { value: v, .. } = e {
                        value(v, found);
                    }
                }
            }
        }
    }

    #[test]
    fn write_invalid_or_keyword_names_are_replaced() {
        let mut s = Scene::default();
        let a = add(&mut s, "WorldInfo", Some("USE"), vec![]);
        let b = add(&mut s, "WorldInfo", Some("1st"), vec![]);
        let c = add(&mut s, "WorldInfo", Some("has space"), vec![]);
        let d = add(&mut s, "WorldInfo", Some("ok-2+"), vec![]);
        s.roots.extend([a, a, b, c, c, d]);
        assert_eq!(
            written(&s),
            "#VRML V2.0 utf8
DEF _1 WorldInfo {}
USE _1
WorldInfo {}
DEF _2 WorldInfo {}
USE _2
WorldInfo {}
"
        );
    }

    #[test]
    fn write_ids_outside_the_arena_are_skipped() {
        let mut s = Scene::default();
        let bad = NodeId::new(99);
        let shape = add(
            &mut s,
            "Shape",
            None,
            vec![("geometry", FieldValue::SFNode(Some(bad)))],
        );
        let group = add(
            &mut s,
            "Group",
            None,
            vec![("children", children(&[bad, shape]))],
        );
        s.roots.extend([bad, group]);
        s.hidden.push(bad);
        s.routes.push(route(bad, "x", shape, "y"));
        assert_eq!(
            written(&s),
            "#VRML V2.0 utf8
Group {
  children [
    Shape {
      geometry NULL
    }
  ]
}
"
        );
    }

    #[test]
    fn write_deep_scene_without_recursion() {
        let mut s = Scene::default();
        let mut inner = add(&mut s, "WorldInfo", None, vec![]);
        let depth = 2000;
        for _ in 0..depth {
            inner = add(
                &mut s,
                "Group",
                None,
                vec![("children", children(&[inner]))],
            );
        }
        s.roots.push(inner);
        // A recursive printer would need far more than this stack for 2000 levels.
        let text = std::thread::Builder::new()
            .stack_size(128 << 10)
            .spawn(move || write(&s, &WriteOptions::default()))
            .unwrap()
            .join()
            .unwrap();
        assert_eq!(text.matches("Group {").count(), depth);
        assert!(text.ends_with("\n  ]\n}\n"));
    }

    #[test]
    fn write_non_finite_floats_as_finite_numbers() {
        let mut s = Scene::default();
        let t = add(
            &mut s,
            "Transform",
            None,
            vec![("scale", FieldValue::SFVec3f([f32::INFINITY, f32::NAN, 1.0]))],
        );
        s.roots.push(t);
        assert!(written(&s).contains("  scale 3.4028235e38 0 1\n"));
    }

    #[test]
    fn write_round_trip_through_resolve_is_idempotent() {
        let source = r#"#VRML V2.0 utf8
PROTO Blinker [ exposedField SFTime cycle 2 field SFColor tint 1 0 0 ] {
  Shape { appearance Appearance { material DEF Mat Material { diffuseColor IS tint } } }
  DEF Clock TimeSensor { cycleInterval IS cycle loop TRUE }
  DEF Logic Script {
    eventIn SFFloat tick
    eventOut SFColor color
    field SFNode target USE Mat
    field SFNode me USE Logic
    url "javascript:
      function tick(f) { color = new SFColor(f, f, f); }"
  }
  ROUTE Clock.fraction_changed TO Logic.tick
  ROUTE Logic.color TO Mat.set_diffuseColor
}
EXTERNPROTO Missing [ field SFFloat size ] [ "nowhere.wrl#Missing" ]
DEF Top Transform {
  translation 0 -0 1e-9
  children [
    Blinker {}
    Blinker { cycle 4 tint 0 0.5 1 }
    DEF A Shape {
      geometry IndexedFaceSet {
        coord DEF C Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0 ] }
        coordIndex [ 0 1 2 -1 0 2 3 -1 ]
      }
    }
    Transform { children USE A }
    Missing { size 3 }
  ]
}
DEF A Transform {}
ROUTE Top.translation_changed TO A.set_translation
"#;
        let document = vrml_parser::parse(source).unwrap();
        let first = crate::resolve(&document, &Default::default())
            .unwrap()
            .scene;
        let text = written(&first);
        let again = vrml_parser::parse(&text).unwrap();
        let second = crate::resolve(&again, &Default::default()).unwrap().scene;
        assert_eq!(written(&second), text);
        // The two nodes named A both need their name: the second is renamed.
        assert!(text.contains("DEF A Shape {"), "{text}");
        assert!(text.contains("DEF A_2 Transform {}"), "{text}");
        assert!(
            text.contains("ROUTE Top.translation_changed TO A_2.set_translation"),
            "{text}"
        );
        assert!(
            text.contains("EXTERNPROTO Missing [\n  field SFFloat size\n] ["),
            "{text}"
        );
        assert!(text.contains("field SFNode me USE Logic\n"), "{text}");
        let keep = WriteOptions {
            keep_defaults: true,
        };
        let all = written_with(&first, &keep);
        let again = vrml_parser::parse(&all).unwrap();
        let third = crate::resolve(&again, &Default::default()).unwrap().scene;
        assert_eq!(written_with(&third, &keep), all);
    }

    /// Throughput on a mesh of a million points and two million triangles; run with
    /// `cargo test --release -p vrml-runtime write_speed -- --ignored --nocapture`.
    #[test]
    #[ignore]
    fn write_speed_of_a_big_mesh() {
        let n = 1000usize;
        let mut s = Scene::default();
        let mut seed = 1u32;
        let points: Vec<[f32; 3]> = (0..n * n)
            .map(|i| {
                seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
                let h = (seed >> 8) as f32 / (1u32 << 24) as f32;
                [
                    (i % n) as f32 / n as f32,
                    h * 0.3,
                    (i / n) as f32 / n as f32,
                ]
            })
            .collect();
        let mut index = Vec::with_capacity(8 * n * n);
        for r in 0..n as i32 - 1 {
            for c in 0..n as i32 - 1 {
                let a = r * n as i32 + c;
                index.extend([
                    a,
                    a + 1,
                    a + n as i32,
                    -1,
                    a + 1,
                    a + n as i32 + 1,
                    a + n as i32,
                    -1,
                ]);
            }
        }
        let coord = add(
            &mut s,
            "Coordinate",
            None,
            vec![("point", FieldValue::MFVec3f(points))],
        );
        let ifs = add(
            &mut s,
            "IndexedFaceSet",
            None,
            vec![
                ("coord", FieldValue::SFNode(Some(coord))),
                ("coordIndex", FieldValue::MFInt32(index)),
            ],
        );
        let shape = add(
            &mut s,
            "Shape",
            None,
            vec![("geometry", FieldValue::SFNode(Some(ifs)))],
        );
        s.roots.push(shape);
        let mut text = String::new();
        // The best of a few runs: the machine may be busy with other work.
        let mut secs = f64::INFINITY;
        for _ in 0..7 {
            let start = std::time::Instant::now();
            text = write(&s, &WriteOptions::default());
            secs = secs.min(start.elapsed().as_secs_f64());
        }
        println!(
            "wrote {:.1} MB in {:.3} s: {:.0} MB/s",
            text.len() as f64 / 1e6,
            secs,
            text.len() as f64 / 1e6 / secs
        );
        assert!(vrml_parser::parse(&text).is_ok());
    }
}
