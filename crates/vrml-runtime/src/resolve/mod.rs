//! The single semantic pass: syntax tree in, [`Scene`] out.
//!
//! One walk over the statements in file order does everything, because VRML's rules are all
//! "at this point in the file": a DEF name binds from its DEF on (4.6.2), a PROTO is usable once
//! its definition is complete (4.8), a ROUTE names nodes defined before it. The walk keeps a
//! [`Scope`] per file, per PROTO body and per PROTO field default: its DEF names and, inside a
//! PROTO body, the interface that IS refers to. The node types visible are one stack
//! ([`Types`]), since a scope sees exactly the types defined before it in the scopes around it.
//!
//! A PROTO is lowered once, where it is defined, into a [`Template`](template::Template): its
//! body resolved into an arena of its own, with IS recorded as slots. An instance copies the
//! template and fills the slots with its values (`proto.rs`, `template.rs`).
//!
//! Errors are collected, not thrown: the walk goes on after an error so that one run reports
//! every error in the file (a node that fails is left out, a field that fails keeps its default).

mod budget;
mod defs;
mod extensions;
mod externproto;
mod fields;
mod kept;
mod native;
mod node;
mod proto;
mod route;
mod template;
mod x3d;

use crate::error::{Diagnostic, ResolveError, Source};
use crate::native::wiring::NativeKind;
use crate::scene::{Location, Node, NodeId, Route, Scene, SourceId};
use crate::{Options, Resolved};
pub(crate) use externproto::urls;
use proto::{InstanceInfo, IsEnv, TypeDef};
pub(crate) use route::event_name;
use std::collections::{HashMap, HashSet};
use std::rc::Rc;
use typed_arena::Arena as TextArena;
use vrml_parser::Code;
use vrml_parser::{Document, NodeStatement, Severity, Span, Statement};

/// Resolve a parsed document into a scene. `options.loader` fetches EXTERNPROTO files, relative
/// to `options.location` (the document's own location as the loader understands it).
pub fn resolve(document: &Document<'_>, options: &Options<'_>) -> Result<Resolved, ResolveError> {
    let texts = TextArena::new();
    let documents = TextArena::new();
    let mut r = Resolver {
        options,
        scene: Scene::default(),
        diagnostics: Vec::new(),
        texts: &texts,
        documents: &documents,
        sources: Vec::new(),
        libraries: HashMap::new(),
        reading: Vec::new(),
        types: Types::default(),
        lowering: Vec::new(),
        saved: Vec::new(),
        pending: None,
        arena: 0,
        arenas: 1,
        route_set: HashSet::new(),
        instances: Vec::new(),
        made: 0,
        node_budget_reported: false,
        def_sites: defs::DefSites::default(),
        imported: Vec::new(),
    };
    let mut scope = Scope::file(SourceId(0), Rc::from(options.location), 0);
    let roots = r.statements(&document.statements, &mut scope, true);
    r.scene.roots = roots;
    r.scene.defs = scope
        .defs
        .iter()
        .map(|(name, binding)| (name.to_string(), binding.node))
        .collect();
    r.check_cycles();
    r.label_unbound();
    let Resolver {
        scene,
        diagnostics: mut warnings,
        sources,
        ..
    } = r;
    let strict = options.strict;
    // The errors taken out in place: the warnings stay where they are (a file may have
    // hundreds of thousands), not copied into a second vector.
    let mut errors: Vec<Diagnostic> = warnings
        .extract_if(.., |d| d.is_error() || strict)
        .collect();
    for d in &mut errors {
        d.severity = Severity::Error;
    }
    if errors.is_empty() {
        Ok(Resolved {
            scene,
            warnings,
            sources,
        })
    } else {
        Err(ResolveError {
            errors,
            warnings,
            sources,
        })
    }
}

/// A DEF name's meaning: the node (for a PROTO instance, the node it expanded to) and, for an
/// instance, what its interface events are connected to, through which ROUTEs are rewired.
#[derive(Clone)]
pub(crate) struct Binding<'a> {
    pub node: NodeId,
    pub instance: Option<Rc<InstanceInfo<'a>>>,
}

impl Binding<'_> {
    pub fn node(node: NodeId) -> Self {
        Binding {
            node,
            instance: None,
        }
    }
}

/// The node types defined so far, as one stack: a scope sees the entries from its floor up (a
/// file read as an EXTERNPROTO library sees none of the file that loads it), and a PROTO body's
/// own definitions are popped when the body ends. A lookup is a hash probe, so a file of 50,000
/// PROTOs costs linear time.
#[derive(Default)]
pub(crate) struct Types<'a> {
    /// Each definition with the entry it shadows (the previous one of the same name).
    entries: Vec<(&'a str, TypeDef<'a>, Option<usize>)>,
    /// The newest entry of each name.
    newest: HashMap<&'a str, usize>,
}

impl<'a> Types<'a> {
    /// The newest definition of `name` at or above `floor`.
    fn find(&self, name: &str, floor: usize) -> Option<&TypeDef<'a>> {
        let &i = self.newest.get(name)?;
        (i >= floor).then(|| &self.entries[i].1)
    }

    /// The names visible above `floor`, newest first.
    fn names(&self, floor: usize) -> impl Iterator<Item = &'a str> + '_ {
        self.entries[floor.min(self.entries.len())..]
            .iter()
            .rev()
            .map(|(name, ..)| *name)
    }

    fn push(&mut self, name: &'a str, def: TypeDef<'a>) {
        let previous = self.newest.insert(name, self.entries.len());
        self.entries.push((name, def, previous));
    }

    fn len(&self) -> usize {
        self.entries.len()
    }

    /// Forget the definitions made since the stack was `len` long.
    fn truncate(&mut self, len: usize) {
        while self.entries.len() > len {
            let Some((name, _, previous)) = self.entries.pop() else {
                break;
            };
            match previous {
                Some(i) => self.newest.insert(name, i),
                None => self.newest.remove(name),
            };
        }
    }
}

/// One naming scope (4.6.2): a file, a PROTO body, or a PROTO field default.
pub(crate) struct Scope<'a, 'e> {
    /// The file the statements come from.
    pub source: SourceId,
    /// Its location, the base for relative EXTERNPROTO URLs.
    pub location: Rc<str>,
    /// The first entry of [`Types`] this scope sees.
    pub types_floor: usize,
    pub defs: HashMap<&'a str, Binding<'a>>,
    /// For a PROTO's field default: the DEFs visible where the PROTO is defined, which are
    /// nodes outside the template (Castle and other browsers allow these USEs).
    pub outer: Option<&'e HashMap<&'a str, Binding<'a>>>,
    /// Inside a PROTO body: the interface, for IS.
    pub is: Option<&'e mut IsEnv<'a>>,
    /// How many EXTERNPROTO files enclose this scope.
    pub extern_depth: usize,
}

impl<'a, 'e> Scope<'a, 'e> {
    fn file(source: SourceId, location: Rc<str>, types_floor: usize) -> Scope<'a, 'e> {
        Scope {
            source,
            location,
            types_floor,
            defs: HashMap::new(),
            outer: None,
            is: None,
            extern_depth: 0,
        }
    }

    pub fn at(&self, span: Span) -> Location {
        Location {
            source: self.source,
            span,
        }
    }
}

/// What an arena being filled with a PROTO's template holds besides its nodes.
#[derive(Default)]
pub(crate) struct Pending {
    /// Natives whose fields may come from IS: generated when an instance has its values.
    pub natives: Vec<(NodeId, NativeKind)>,
    /// Nodes standing for nodes outside the template (USE in a field default of a DEF made
    /// before the PROTO): `(local, outside, the arena outside is in)`.
    pub externals: Vec<(NodeId, NodeId, u32)>,
}

/// An arena put aside while a PROTO is lowered into a fresh one.
pub(crate) struct Saved {
    nodes: Vec<Node>,
    hidden: Vec<NodeId>,
    routes: Vec<Route>,
    route_set: HashSet<Route>,
    pending: Option<Pending>,
    arena: u32,
}

pub(crate) struct Resolver<'a, 'o> {
    pub options: &'o Options<'o>,
    /// The scene being made; while a PROTO is lowered its nodes, hidden nodes and routes are
    /// the template's (the scene's own are in `saved`).
    pub scene: Scene,
    pub diagnostics: Vec<Diagnostic>,
    /// Texts of loaded EXTERNPROTO files, and their syntax trees: they live as long as the pass.
    pub texts: &'a TextArena<String>,
    pub documents: &'a TextArena<Document<'a>>,
    /// Loaded files, for diagnostics (SourceId n is entry n - 1).
    pub sources: Vec<Source>,
    /// Each loaded file once, by location: its top-level PROTOs, in order.
    pub libraries: HashMap<String, Vec<Rc<proto::ProtoDef<'a>>>>,
    /// Files being read as libraries right now (a file met again while it is read is a cycle).
    pub reading: Vec<String>,
    /// The node types defined so far.
    pub types: Types<'a>,
    /// The PROTOs being lowered, innermost last (a body that names its own PROTO is
    /// recursive), each with the deepest PROTO instance met in it so far.
    pub lowering: Vec<(&'a str, usize)>,
    /// The arenas put aside by the PROTOs being lowered, the scene's own first.
    pub saved: Vec<Saved>,
    /// `Some` while the current arena is a PROTO's template.
    pub pending: Option<Pending>,
    /// Which arena is current (0: the scene's), and the next number for a template's.
    pub arena: u32,
    pub arenas: u32,
    pub route_set: HashSet<Route>,
    /// The instances being made, innermost last, for "in this instance" labels.
    pub instances: Vec<Location>,
    /// Nodes made so far, in the scene and in templates (`Options::max_nodes`).
    pub made: usize,
    pub node_budget_reported: bool,
    /// Where each DEF name was given, for errors about names not in scope.
    pub def_sites: defs::DefSites<'a>,
    /// The names X3D IMPORT statements have made so far (ROUTEs may name them).
    pub imported: Vec<&'a str>,
}

impl<'a> Resolver<'a, '_> {
    pub fn error(&mut self, code: Code, location: Location, message: String) {
        self.error_with(code, location, message, Vec::new());
    }

    pub fn error_with(
        &mut self,
        code: Code,
        location: Location,
        message: String,
        labels: Vec<(Location, String)>,
    ) {
        self.report(Diagnostic {
            severity: Severity::Error,
            code,
            message,
            location,
            labels,
        });
    }

    pub fn warn(&mut self, code: Code, location: Location, message: String) {
        self.warn_with(code, location, message, Vec::new());
    }

    pub fn warn_with(
        &mut self,
        code: Code,
        location: Location,
        message: String,
        labels: Vec<(Location, String)>,
    ) {
        self.report(Diagnostic {
            severity: Severity::Warning,
            code,
            message,
            location,
            labels,
        });
    }

    /// Keep a diagnostic. One found while an instance is made (a native's fields that came
    /// from the instance's values) also points at the instance.
    fn report(&mut self, mut diagnostic: Diagnostic) {
        if let Some(&at) = self.instances.last()
            && at != diagnostic.location
        {
            diagnostic.labels.push((at, "in this instance".to_string()));
        }
        self.diagnostics.push(diagnostic);
    }

    /// Resolve statements in order; returns the nodes they make (the roots of this scope).
    /// `top`: these are a file's root statements, which must be children nodes (4.4.1).
    pub fn statements(
        &mut self,
        statements: &'a [Statement<'a>],
        scope: &mut Scope<'a, '_>,
        top: bool,
    ) -> Vec<NodeId> {
        let mut roots = Vec::new();
        for statement in statements {
            if self.exhausted() {
                break;
            }
            match statement {
                Statement::Node(ns) => {
                    if let Some(id) = self.node_statement(ns, scope) {
                        if top {
                            self.check_root(id, ns, scope);
                        }
                        roots.push(id);
                    }
                }
                Statement::Proto(p) => self.define_proto(p, scope),
                Statement::ExternProto(e) => self.define_externproto(e, scope),
                Statement::Route(r) => self.route(r, scope),
                Statement::X3d(x) => self.x3d_statement(x, scope),
            }
        }
        roots
    }

    /// `node`, `DEF name node` or `USE name`.
    pub fn node_statement(
        &mut self,
        statement: &'a NodeStatement<'a>,
        scope: &mut Scope<'a, '_>,
    ) -> Option<NodeId> {
        match statement {
            NodeStatement::Use { name, .. } => match self.lookup(scope, name.text) {
                Some(binding) => Some(binding.node),
                None => {
                    let hint = crate::suggest::did_you_mean(name.text, scope.defs.keys().copied());
                    let message = format!(
                        "USE `{}` names no node: there is no DEF `{}` before it in this scope{hint}",
                        name.text, name.text
                    );
                    self.unbound(scope.at(name.span()), name.text, message);
                    None
                }
            },
            NodeStatement::Node(node) => self.node(node, None, scope).map(|b| b.node),
            NodeStatement::Def { name, node, .. } => {
                let binding = self.node(node, Some(name), scope)?;
                let id = binding.node;
                scope.defs.insert(name.text, binding);
                self.def_sites.record(name.text, scope.at(name.span()));
                Some(id)
            }
        }
    }

    /// The transformation hierarchy must be acyclic (4.4.2): a node may not be its own
    /// ancestor through node fields. A Script's fields are not part of the hierarchy, so a Script
    /// holding itself (`DEF S Script { field SFNode me USE S }`) is fine. Iterative, so deep
    /// scenes cost heap, not stack.
    fn check_cycles(&mut self) {
        #[derive(Clone, Copy, PartialEq)]
        enum Mark {
            New,
            Open,
            Done,
        }
        let scene = &self.scene;
        let nodes = &scene.nodes;
        let children = |id: NodeId| -> Vec<NodeId> {
            scene
                .edges(id)
                .filter(|e| e.in_hierarchy(scene) && e.child.index() < nodes.len())
                .map(|e| e.child)
                .collect()
        };
        let mut mark = vec![Mark::New; nodes.len()];
        let mut cycles = Vec::new();
        let starts: Vec<NodeId> = self
            .scene
            .roots
            .iter()
            .chain(&self.scene.hidden)
            .copied()
            .collect();
        for start in starts {
            if mark[start.index()] != Mark::New {
                continue;
            }
            let mut stack = vec![(start, children(start), 0usize)];
            mark[start.index()] = Mark::Open;
            while let Some((id, kids, next)) = stack.last_mut() {
                let Some(&child) = kids.get(*next) else {
                    mark[id.index()] = Mark::Done;
                    stack.pop();
                    continue;
                };
                *next += 1;
                match mark[child.index()] {
                    Mark::Open => cycles.push(child),
                    Mark::Done => {}
                    Mark::New => {
                        mark[child.index()] = Mark::Open;
                        let grandchildren = children(child);
                        stack.push((child, grandchildren, 0));
                    }
                }
            }
        }
        for id in cycles {
            let node = &self.scene.nodes[id.index()];
            let name = node
                .name
                .as_deref()
                .map_or(String::new(), |n| format!(" `{n}`"));
            let message = format!(
                "the {}{name} contains itself: a cycle in the transformation hierarchy (4.4.2)",
                node.type_name
            );
            let location = node.location.unwrap_or_default();
            self.error(Code::Cycle, location, message);
        }
    }

    /// Root nodes shall be children nodes (4.4.1).
    fn check_root(&mut self, id: NodeId, statement: &NodeStatement<'a>, scope: &Scope<'a, '_>) {
        if let Some(class) = self.class_of(id)
            && !crate::nodes::fits(class, crate::nodes::NodeClass::CHILDREN)
        {
            let node = &self.scene.nodes[id.index()];
            let message = format!(
                "a {} node cannot be a root node: the root nodes of a file must be children nodes (4.4.1)",
                node.type_name
            );
            self.warn(
                Code::NodeContext,
                scope.at(statement.first().span()),
                message,
            );
        }
    }

    /// The class of a resolved node for context checks; `None` when unknown (unknown node types,
    /// unloaded EXTERNPROTOs), which are not checked.
    pub fn class_of(&self, id: NodeId) -> Option<crate::nodes::NodeClass> {
        self.scene.class_of(id)
    }

    /// The binding of DEF name `name` in `scope`: its own DEFs, then (in a PROTO's field
    /// default) those where the PROTO is defined, through a stand-in node of the template.
    pub fn lookup(&mut self, scope: &Scope<'a, '_>, name: &str) -> Option<Binding<'a>> {
        if let Some(binding) = scope.defs.get(name) {
            return Some(binding.clone());
        }
        let outside = scope.outer?.get(name)?.node;
        Some(Binding::node(self.external(outside)))
    }

    /// The template's stand-in for node `outside` of the arena around it.
    fn external(&mut self, outside: NodeId) -> NodeId {
        let Some(saved) = self.saved.last() else {
            return outside;
        };
        let Some(node) = saved.nodes.get(outside.index()) else {
            return outside;
        };
        let (type_name, kind, location) =
            (node.type_name.clone(), node.kind.clone(), node.location);
        let arena = saved.arena;
        self.stand_in(outside, arena, type_name, kind, location)
    }

    /// The current arena's node for node `outside` of arena `arena`: itself when that arena is
    /// current, else a stand-in (made once per arena), which the template's instances map on.
    pub fn stand_in(
        &mut self,
        outside: NodeId,
        arena: u32,
        type_name: crate::Name,
        kind: crate::NodeKind,
        location: Option<Location>,
    ) -> NodeId {
        if arena == self.arena {
            return outside;
        }
        if let Some(&(local, ..)) = self
            .pending
            .as_ref()
            .and_then(|p| p.externals.iter().find(|e| e.1 == outside && e.2 == arena))
        {
            return local;
        }
        let local = self.scene.push(Node {
            type_name,
            kind,
            name: None,
            fields: Vec::new(),
            extensions: Vec::new(),
            location,
        });
        if let Some(pending) = self.pending.as_mut() {
            pending.externals.push((local, outside, arena));
        }
        local
    }

    /// Put the current arena aside and start a template's.
    pub fn enter_template(&mut self) {
        let saved = Saved {
            nodes: std::mem::take(&mut self.scene.nodes),
            hidden: std::mem::take(&mut self.scene.hidden),
            routes: std::mem::take(&mut self.scene.routes),
            route_set: std::mem::take(&mut self.route_set),
            pending: self.pending.replace(Pending::default()),
            arena: self.arena,
        };
        self.saved.push(saved);
        self.arena = self.arenas;
        self.arenas += 1;
    }

    /// End the template's arena (returning it) and go back to the one put aside.
    pub fn leave_template(&mut self) -> (Vec<Node>, Vec<NodeId>, Vec<Route>, Pending) {
        let saved = self.saved.pop().expect("entered before");
        let nodes = std::mem::replace(&mut self.scene.nodes, saved.nodes);
        let hidden = std::mem::replace(&mut self.scene.hidden, saved.hidden);
        let routes = std::mem::replace(&mut self.scene.routes, saved.routes);
        self.route_set = saved.route_set;
        self.arena = saved.arena;
        let pending = std::mem::replace(&mut self.pending, saved.pending);
        (nodes, hidden, routes, pending.unwrap_or_default())
    }

    /// Run `f` with the scene's own arena current, also while a PROTO is lowered: an
    /// EXTERNPROTO library's top-level nodes belong to the scene (they may be USEd in the
    /// library's PROTO defaults), not to the template that happened to need the library.
    pub fn in_scene_arena<R>(&mut self, f: impl FnOnce(&mut Self) -> R) -> R {
        if self.saved.is_empty() {
            return f(self);
        }
        self.swap_with_scene_arena();
        let result = f(self);
        self.swap_with_scene_arena();
        result
    }

    fn swap_with_scene_arena(&mut self) {
        let first = &mut self.saved[0];
        std::mem::swap(&mut self.scene.nodes, &mut first.nodes);
        std::mem::swap(&mut self.scene.hidden, &mut first.hidden);
        std::mem::swap(&mut self.scene.routes, &mut first.routes);
        std::mem::swap(&mut self.route_set, &mut first.route_set);
        std::mem::swap(&mut self.pending, &mut first.pending);
        std::mem::swap(&mut self.arena, &mut first.arena);
    }

    /// Whether the current arena is a PROTO's template.
    pub fn in_template(&self) -> bool {
        self.pending.is_some()
    }
}
