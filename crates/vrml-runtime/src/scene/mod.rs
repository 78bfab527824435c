//! The resolved scene: an arena of typed nodes, the roots of the transformation hierarchy, and
//! routes bound to `(node, event)`; see the crate docs for what it guarantees.
//!
//! The data is read through methods ([`Scene::roots`], [`Scene::node`], [`Scene::children`],
//! [`Scene::find_def`], [`Node::field`]) and changed only through checked edits
//! ([`Scene::set_field`], [`Scene::add_node`], [`Scene::add_route`]; see `edit`), so that no
//! edit can make [`write`](crate::write()) print text that does not read back as the same scene.
//! [`NodeId`]s cannot be made outside this crate: each one was handed out by a scene.

mod edit;
mod members;
mod walk;
mod x3d;

pub(crate) use members::{Dir, MemberRef, find};
pub use walk::{Edge, Visit, Walk, local_matrix};
pub use x3d::{RouteEnd, X3dStatement};

use crate::nodes::NodeInterface;
use crate::value::FieldValue;
use std::borrow::Cow;
use std::collections::HashMap;
use vrml_parser::{AccessKind, FieldType, Span};

/// A member or field name: borrowed from the built-in table, or owned (Script and PROTO
/// declarations, unknown nodes).
pub type Name = Cow<'static, str>;

/// A node of a [`Scene`]: a typed handle that only a scene hands out (there is no public way
/// to make one from a number), so an id always names a node that some scene made. Ids are
/// dense, from 0, in the order the nodes were made: [`NodeId::index`] suits side tables.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId(u32);

impl NodeId {
    /// The id of arena slot `index` (inside this crate only: ids are not forged outside).
    pub(crate) fn new(index: usize) -> NodeId {
        NodeId(u32::try_from(index).expect("node counts are limited far below u32::MAX"))
    }

    /// The index of the node in its scene's arena, for side tables (`vec[id.index()]`).
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// Which source text a span points into: 0 is the file that was resolved, `n` is entry `n - 1`
/// of the files the EXTERNPROTO loader read (`Resolved::sources`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct SourceId(pub u32);

/// A place in a source: which file, which bytes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Location {
    /// The file.
    pub source: SourceId,
    /// The bytes.
    pub span: Span,
}

/// A resolved scene: an arena of nodes (a USE is the same [`NodeId`] under two parents), the
/// roots, the hidden nodes of PROTO instances, the routes, and the top-level DEF names.
#[derive(Clone, Debug, Default)]
pub struct Scene {
    /// Every node, shared ones once.
    pub(crate) nodes: Vec<Node>,
    /// The root nodes of the file, in file order.
    pub(crate) roots: Vec<NodeId>,
    /// Nodes that exist and run but are not rendered (see [`Scene::hidden`]).
    pub(crate) hidden: Vec<NodeId>,
    /// Routes, bound and rewired through IS; each `(from, to)` pair once (4.10.2).
    pub(crate) routes: Vec<Route>,
    /// EXTERNPROTOs that could not be loaded.
    pub(crate) extern_protos: Vec<ExternProtoDecl>,
    /// The top-level scope's DEF names at the end of the file.
    pub(crate) defs: HashMap<String, NodeId>,
    /// The Groups that stand where Inline nodes were (see [`Scene::inlined`]).
    pub(crate) inlined: Vec<NodeId>,
    /// X3D statements kept with `allow_x3d` (see [`Scene::x3d_statements`]).
    pub(crate) x3d: Vec<X3dStatement>,
}

/// One node of the scene, read through its methods.
#[derive(Clone, Debug)]
pub struct Node {
    /// The node type name as the output writes it (the built-in name for built-ins and expanded
    /// natives, the declared name otherwise).
    pub(crate) type_name: Name,
    /// What the node is.
    pub(crate) kind: NodeKind,
    /// The DEF name it had in its file, if any.
    pub(crate) name: Option<String>,
    /// The values of the node's fields and exposedFields, in interface order, with defaults
    /// filled in for those the file did not give.
    pub(crate) fields: Vec<Field>,
    /// Fields VRML97 does not define but browsers do (X3D's `metadata`, Castle Game Engine's
    /// extensions), given on a built-in node, kept so that nothing is lost; each one was warned
    /// about.
    pub(crate) extensions: Vec<Kept>,
    /// Where it came from; `None` for nodes made by expansion (natives) or by edits.
    pub(crate) location: Option<Location>,
}

/// What a node is.
#[derive(Clone, Debug)]
pub enum NodeKind {
    /// One of the 54 standard nodes.
    Builtin(&'static NodeInterface),
    /// A Script node with the author's interface declarations (in order; the built-in `url`,
    /// `directOutput` and `mustEvaluate` are ordinary fields of the node).
    Script(Vec<Declaration>),
    /// An instance of an EXTERNPROTO that could not be loaded (index into
    /// [`Scene::extern_protos`]): it keeps the fields the file gave.
    ExternProto(usize),
    /// A node type that is neither standard nor declared: kept and warned about. Its fields
    /// are kept as written, except that node values are resolved (see [`Kept`]).
    Unknown {
        /// Its body, in order.
        body: Vec<Kept>,
    },
}

/// A field VRML97 does not define (of an unknown node type, or a browser extension of a
/// standard node), kept so that nothing is lost. A value of nodes is resolved like any node
/// value, so DEF and USE work across it and the printer names its nodes like any others; any
/// other value is text as written, since its type is not known.
#[derive(Clone, Debug)]
pub enum Kept {
    /// `name value` as written (or an interface declaration, for an unknown node type).
    Text(String),
    /// A field whose value is nodes (SFNode or MFNode), or the value of an interface member
    /// that an IS in a PROTO body gave it.
    Field(Field),
}

/// An interface member declared in a file (Script node, EXTERNPROTO).
#[derive(Clone, Debug, PartialEq)]
pub struct Declaration {
    /// field, exposedField, eventIn, eventOut.
    pub access: AccessKind,
    /// The type.
    pub ty: FieldType,
    /// The name.
    pub name: String,
}

/// A field given a value, by the file (or an IS, an edit, an expansion).
#[derive(Clone, Debug, PartialEq)]
pub struct Field {
    /// The field's name.
    pub name: Name,
    /// Its value.
    pub value: FieldValue,
}

/// `ROUTE from.from_field TO to.to_field`, with the exact member names (`set_`/`_changed` forms
/// of exposedFields resolved: `from_field` is an eventOut or exposedField, `to_field` an eventIn
/// or exposedField).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Route {
    /// Source node.
    pub from: NodeId,
    /// Its eventOut (or exposedField) name.
    pub from_field: Name,
    /// Destination node.
    pub to: NodeId,
    /// Its eventIn (or exposedField) name.
    pub to_field: Name,
}

/// An EXTERNPROTO that could not be loaded, kept for the output.
#[derive(Clone, Debug, PartialEq)]
pub struct ExternProtoDecl {
    /// Its name in the file.
    pub name: String,
    /// Its interface.
    pub interface: Vec<Declaration>,
    /// Its URL list, as given.
    pub urls: Vec<String>,
    /// Where it is declared (its name), when it comes from a file.
    pub location: Option<Location>,
}

impl Scene {
    /// The root nodes, in file order: the roots of the transformation hierarchy (4.4.2).
    pub fn roots(&self) -> &[NodeId] {
        &self.roots
    }

    /// The node `id`. Panics when `id` comes from a bigger scene (ids are only handed out by
    /// scenes, so within one scene every id is valid); [`Scene::get`] does not.
    pub fn node(&self, id: NodeId) -> &Node {
        &self.nodes[id.index()]
    }

    /// The node `id`, or `None` when `id` comes from another, bigger scene.
    pub fn get(&self, id: NodeId) -> Option<&Node> {
        self.nodes.get(id.index())
    }

    /// How many nodes the arena holds (reachable or not).
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether the arena holds no node.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Every node of the arena with its id, in the order they were made.
    pub fn nodes(&self) -> impl ExactSizeIterator<Item = (NodeId, &Node)> + '_ {
        self.nodes
            .iter()
            .enumerate()
            .map(|(i, node)| (NodeId::new(i), node))
    }

    /// Nodes that exist and run but are not rendered: the nodes after the first in each PROTO
    /// body (4.8.3), e.g. Scripts, TimeSensors and interpolators of expanded instances. The
    /// printer keeps them alive under a `Switch` that shows none (those that are not children
    /// nodes in a holder of their type, see [`write`](crate::write())).
    pub fn hidden(&self) -> &[NodeId] {
        &self.hidden
    }

    /// The routes, bound to `(node, event)` and rewired through IS; each pair once (4.10.2).
    pub fn routes(&self) -> &[Route] {
        &self.routes
    }

    /// EXTERNPROTOs that could not be loaded: their declarations are kept, and their instances
    /// are [`NodeKind::ExternProto`] nodes indexing this list.
    pub fn extern_protos(&self) -> &[ExternProtoDecl] {
        &self.extern_protos
    }

    /// The node that the file's top-level scope binds to `name` at the end of the file (4.6.2:
    /// the last DEF of that name wins). For a DEF'd PROTO instance that is the node it
    /// expanded to; names DEF'd inside PROTO bodies or inlined files never match.
    pub fn find_def(&self, name: &str) -> Option<NodeId> {
        self.defs.get(name).copied()
    }

    /// The Group nodes that stand where Inline nodes were, once [`inline`](crate::inline())
    /// has read their worlds: what is below one of them comes from an inlined file. (Bindable
    /// nodes there, Viewpoint, Background, Fog, NavigationInfo, are not bound by the file that
    /// inlines them, 4.6.10 and 6.25.)
    pub fn inlined(&self) -> &[NodeId] {
        &self.inlined
    }

    /// The top-level DEF names and their nodes (see [`Scene::find_def`]), in no set order.
    pub fn defs(&self) -> impl Iterator<Item = (&str, NodeId)> + '_ {
        self.defs.iter().map(|(name, &id)| (name.as_str(), id))
    }

    /// Every node held by a field of node `id`, in field order (duplicates kept: `[USE A USE
    /// A]` gives `A` twice), including the nodes of kept fields (unknown node types, browser
    /// extensions). This is the scene's one notion of edge: the printer, the cycle check and
    /// [`Scene::walk`] all follow it ([`Scene::edges`] says which field each child is in).
    pub fn children(&self, id: NodeId) -> impl Iterator<Item = NodeId> + '_ {
        self.edges(id).map(|edge| edge.child)
    }
}

impl Node {
    /// The node type name: the built-in name for built-ins and expanded natives, the declared
    /// name for unloaded EXTERNPROTO instances and unknown node types.
    pub fn type_name(&self) -> &str {
        &self.type_name
    }

    /// The DEF name the node had in its file, if any. (The printer writes a name only where the
    /// node is shared or routed, and makes names unique.)
    pub fn def_name(&self) -> Option<&str> {
        self.name.as_deref()
    }

    /// The node as messages name it: its type and DEF name (`Shape "Hull"`), or its type alone.
    ///
    /// ```
    /// let document = vrml_parser::parse("#VRML V2.0 utf8\nDEF Hull Shape {} Group {}").unwrap();
    /// let scene = vrml_runtime::resolve(&document, &Default::default()).unwrap().scene;
    /// let [hull, group] = [0, 1].map(|i| scene.node(scene.roots()[i]).label());
    /// assert_eq!((hull.as_str(), group.as_str()), ("Shape \"Hull\"", "Group"));
    /// ```
    pub fn label(&self) -> String {
        match self.def_name() {
            Some(def) => format!("{} \"{def}\"", self.type_name()),
            None => self.type_name().to_string(),
        }
    }

    /// What the node is: built-in, Script, unloaded EXTERNPROTO instance, unknown type.
    pub fn kind(&self) -> &NodeKind {
        &self.kind
    }

    /// The built-in interface of the node (Script included), if it is a built-in.
    pub fn interface(&self) -> Option<&'static NodeInterface> {
        match &self.kind {
            NodeKind::Builtin(iface) => Some(iface),
            NodeKind::Script(_) => crate::nodes::builtin("Script"),
            NodeKind::ExternProto(_) | NodeKind::Unknown { .. } => None,
        }
    }

    /// The value of field (or exposedField) `name`, if the node has one: the value the file
    /// gave (or an IS, an edit, an expansion), else the spec's default. Every field of a
    /// built-in node has a value; an unloaded EXTERNPROTO instance has those its file gave.
    pub fn field(&self, name: &str) -> Option<&FieldValue> {
        if let Some(field) = self.fields.iter().find(|f| f.name == name) {
            return Some(&field.value);
        }
        crate::defaults::field(self.interface()?, name)
    }

    /// Whether the file (or an IS, an edit, an expansion) gave field `name` a value.
    pub fn is_given(&self, name: &str) -> bool {
        self.fields.iter().any(|f| f.name == name)
    }

    /// The fields given a value (by the file, an IS, an edit or an expansion), in interface
    /// order (a Script's declared fields in declaration order); the others have their defaults,
    /// which [`Node::field`] and [`Node::values`] give.
    pub fn fields(&self) -> &[Field] {
        &self.fields
    }

    /// Every field with a value, given or default, in interface order (a Script: its declared
    /// fields, then `url`, `directOutput`, `mustEvaluate`): `(name, value, given)`.
    pub fn values(&self) -> impl Iterator<Item = (&str, &FieldValue, bool)> + '_ {
        let iface = self.interface();
        let declared = match &self.kind {
            NodeKind::Script(_) | NodeKind::ExternProto(_) => self.fields.as_slice(),
            _ => &[],
        };
        let declared = declared
            .iter()
            .filter(move |f| iface.is_none_or(|i| i.member(&f.name).is_none()))
            .map(|f| (&*f.name, &f.value, true));
        let builtin = iface
            .map_or(&[][..], |i| i.members)
            .iter()
            .filter(|m| m.access.has_value())
            .filter_map(move |m| {
                let given = self.fields.iter().find(|f| f.name == m.name);
                let value = given.map(|f| &f.value).or_else(|| m.default_value())?;
                Some((m.name, value, given.is_some()))
            });
        declared.chain(builtin)
    }

    /// Give field `name` the value `value`, keeping [`Node::fields`] in interface order;
    /// whether it had been given before. No checks: the resolver and the checked edits call it.
    pub(crate) fn set(&mut self, name: Name, value: FieldValue) -> bool {
        if let Some(field) = self.fields.iter_mut().find(|f| f.name == name) {
            field.value = value;
            return true;
        }
        let at = match self.interface() {
            Some(iface) => {
                let rank = |n: &str| iface.members.iter().position(|m| m.name == n);
                match rank(&name) {
                    Some(own) => self
                        .fields
                        .iter()
                        .position(|f| rank(&f.name).is_none_or(|r| r > own))
                        .unwrap_or(self.fields.len()),
                    None => self.fields.len(),
                }
            }
            None => self.fields.len(),
        };
        // Nodes hold a few fields: grow by one rather than by the doubling reserve.
        self.fields.reserve_exact(1);
        self.fields.insert(at, Field { name, value });
        false
    }

    /// Fields VRML97 does not define but browsers do, given on a built-in node and kept as
    /// written (X3D's `metadata`, Castle Game Engine's extensions).
    pub fn extensions(&self) -> &[Kept] {
        &self.extensions
    }

    /// Where the node was written; `None` for nodes made by expansion or by edits.
    pub fn location(&self) -> Option<Location> {
        self.location
    }
}
