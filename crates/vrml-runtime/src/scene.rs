//! The resolved scene: an arena of typed nodes, the roots of the transformation hierarchy, and
//! routes bound to `(node, field)`. Plain data; see the crate docs for what it guarantees.

use crate::nodes::NodeInterface;
use crate::value::FieldValue;
use std::borrow::Cow;
use vrml_parser::{AccessKind, FieldType, Span};

/// A member or field name: borrowed from the built-in table, or owned (Script and PROTO
/// declarations, unknown nodes).
pub type Name = Cow<'static, str>;

/// The index of a node in [`Scene::nodes`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId(pub u32);

impl NodeId {
    /// The index as `usize`.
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

/// A resolved scene.
#[derive(Clone, Debug, Default)]
pub struct Scene {
    /// Every node, shared ones once (a USE is the same `NodeId` under two parents).
    pub nodes: Vec<Node>,
    /// The root nodes of the file, in file order (they are the transformation hierarchy's roots).
    pub roots: Vec<NodeId>,
    /// Nodes that exist and run but are not rendered: the nodes after the first in each PROTO
    /// body (4.8.3), e.g. Scripts, TimeSensors and interpolators of expanded instances. The
    /// printer keeps them alive under a `Switch { whichChoice -1 }`.
    pub hidden: Vec<NodeId>,
    /// Routes, bound and rewired through IS; each `(from, to)` pair once (4.10.2).
    pub routes: Vec<Route>,
    /// EXTERNPROTOs that could not be loaded: their declarations are kept and their instances
    /// are [`NodeKind::ExternProto`] nodes.
    pub extern_protos: Vec<ExternProtoDecl>,
    /// Fields VRML97 does not define but browsers do (X3D's `metadata`, Castle Game Engine's
    /// extensions), given on built-in nodes, and printed back in their node, so nothing is lost.
    /// Each one was warned about.
    pub extension_fields: Vec<(NodeId, Kept)>,
}

/// One node of the scene.
#[derive(Clone, Debug)]
pub struct Node {
    /// The node type name as the output writes it (the built-in name for built-ins and expanded
    /// natives, the declared name otherwise).
    pub type_name: Name,
    /// What the node is.
    pub kind: NodeKind,
    /// The DEF name it had in its file, if any (the printer keeps it when it is unique).
    pub name: Option<String>,
    /// The values of the node's fields and exposedFields, in interface order, with defaults
    /// filled in for those the file did not give.
    pub fields: Vec<Field>,
    /// Where it came from; `None` for nodes made by expansion (natives).
    pub location: Option<Location>,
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

/// A field value of a node.
#[derive(Clone, Debug, PartialEq)]
pub struct Field {
    /// The field's name.
    pub name: Name,
    /// Its value.
    pub value: FieldValue,
    /// Whether the file gave it (false: the default filled in).
    pub given: bool,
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
    /// The node `id`.
    pub fn node(&self, id: NodeId) -> &Node {
        &self.nodes[id.index()]
    }
}

impl Node {
    /// The value of field `name`, if the node has one.
    pub fn field(&self, name: &str) -> Option<&FieldValue> {
        self.fields
            .iter()
            .find(|f| f.name == name)
            .map(|f| &f.value)
    }
}
