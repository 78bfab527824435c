//! The X3D scene both encoders write: plain data, already in X3D's vocabulary (renamed fields,
//! access types, `ecmascript:`), so that the XML and the classic writer make no decisions about
//! meaning, only about spelling. Strings borrow from the VRML source where they can.

use crate::profile::{Component, Profile};
use std::borrow::Cow;

/// An X3D scene: header and statements.
#[derive(Clone, Debug, PartialEq)]
pub struct X3d<'a> {
    /// The profile (19775-1 clause 4.5.3 and Annexes A to F).
    pub profile: Profile,
    /// Components beyond the profile (`COMPONENT` statements, `<component>` elements).
    pub components: Vec<Component>,
    /// `META` statements: name and content.
    pub meta: Vec<(Cow<'a, str>, Cow<'a, str>)>,
    /// The scene's statements, in order.
    pub statements: Vec<Statement<'a>>,
}

/// A statement of a scene or of a prototype body.
#[derive(Clone, Debug, PartialEq)]
pub enum Statement<'a> {
    /// A node or a USE.
    Node(NodeRef<'a>),
    /// `PROTO` / `<ProtoDeclare>`.
    Proto(Box<Proto<'a>>),
    /// `EXTERNPROTO` / `<ExternProtoDeclare>`.
    ExternProto(Box<ExternProto<'a>>),
    /// `ROUTE` / `<ROUTE>`.
    Route(Route<'a>),
    /// A comment (the text after `#`).
    Comment(Cow<'a, str>),
    /// An X3D statement the VRML97 file already had (`UNIT`, `IMPORT`, `EXPORT`): its keyword
    /// and the words after it, as written.
    X3d(X3dStatement<'a>),
}

/// `UNIT`, `IMPORT` or `EXPORT` as written in the source.
#[derive(Clone, Debug, PartialEq)]
pub struct X3dStatement<'a> {
    /// The keyword.
    pub keyword: Cow<'a, str>,
    /// The words after it.
    pub words: Vec<Cow<'a, str>>,
}

/// A node statement: a node (perhaps DEF'd) or a USE of one.
#[derive(Clone, Debug, PartialEq)]
pub enum NodeRef<'a> {
    /// A node written here.
    Node(Box<Node<'a>>),
    /// `USE name`: in XML the element repeats the type of the DEF'd node (19776-1 4.3.4).
    Use {
        /// The DEF name.
        name: Cow<'a, str>,
        /// The type of the node it names (for a prototype instance, the prototype's name).
        type_name: Cow<'a, str>,
        /// What the node is.
        kind: NodeKind,
    },
}

/// What a node is, for the encodings that write kinds differently.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NodeKind {
    /// A standard node (its type name is the X3D element name).
    Builtin,
    /// A Script node: its declarations are `<field>` elements, its inline code CDATA.
    Script,
    /// An instance of a PROTO or EXTERNPROTO: `<ProtoInstance>` with `<fieldValue>`s.
    ProtoInstance,
    /// A node type neither standard nor declared, kept as written.
    Unknown,
}

/// A node written in place.
#[derive(Clone, Debug, PartialEq)]
pub struct Node<'a> {
    /// The type name (the prototype's name for an instance).
    pub type_name: Cow<'a, str>,
    /// What the node is.
    pub kind: NodeKind,
    /// Its DEF name.
    pub def: Option<Cow<'a, str>>,
    /// Fields, IS connections, declarations and comments, in source order.
    pub items: Vec<Item<'a>>,
}

/// One element of a node body.
#[derive(Clone, Debug, PartialEq)]
pub enum Item<'a> {
    /// `name value`.
    Field(Field<'a>),
    /// `name IS target` (inside a prototype body): `<connect nodeField protoField>`.
    Is {
        /// The node's field (X3D name).
        field: Cow<'a, str>,
        /// The prototype's interface field.
        target: Cow<'a, str>,
    },
    /// A Script's interface declaration.
    Declaration(Declaration<'a>),
    /// A comment.
    Comment(Cow<'a, str>),
    /// A ROUTE, PROTO or EXTERNPROTO written inside the node body. The classic encoding keeps
    /// it in place; XML moves it out to the enclosing statement list (ROUTEs after the node,
    /// prototypes before it), which is the same scope.
    Statement(Statement<'a>),
}

/// A field and its value.
#[derive(Clone, Debug, PartialEq)]
pub struct Field<'a> {
    /// The field's X3D name.
    pub name: Cow<'a, str>,
    /// The value.
    pub value: Value<'a>,
}

/// A field value, typed as far as the converter knows the field's type.
#[derive(Clone, Debug, PartialEq)]
pub enum Value<'a> {
    /// SFBool.
    Bool(bool),
    /// MFBool (an X3D type, read with `allow_x3d`).
    Bools(Vec<bool>),
    /// Any numeric type: the numbers as written (or shortest round-trip text when computed),
    /// separated by single spaces, `, ` between the elements of an MF value of tuples.
    Numbers {
        /// The text.
        text: Cow<'a, str>,
        /// An MF type (the classic encoding brackets it).
        mf: bool,
    },
    /// SFString, unescaped.
    String(Cow<'a, str>),
    /// MFString, each unescaped.
    Strings(Vec<Cow<'a, str>>),
    /// SFNode: `None` is NULL.
    Node(Option<NodeRef<'a>>),
    /// MFNode.
    Nodes(Vec<NodeRef<'a>>),
    /// A value whose type is not known (a field of an unknown node type), as written, with
    /// comments and line breaks turned into spaces.
    Verbatim(Cow<'a, str>),
}

impl<'a> Value<'a> {
    /// The nodes in this value.
    pub fn nodes(&self) -> &[NodeRef<'a>] {
        match self {
            Value::Node(Some(node)) => std::slice::from_ref(node),
            Value::Nodes(nodes) => nodes,
            _ => &[],
        }
    }

    /// Whether the value holds nodes (SFNode or MFNode), even none.
    pub fn is_nodes(&self) -> bool {
        matches!(self, Value::Node(_) | Value::Nodes(_))
    }
}

/// The four access types of X3D (19775-1 4.4.2.2), the VRML97 access kinds renamed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Access {
    /// VRML97 `field`.
    InitializeOnly,
    /// VRML97 `exposedField`.
    InputOutput,
    /// VRML97 `eventIn`.
    InputOnly,
    /// VRML97 `eventOut`.
    OutputOnly,
}

impl Access {
    /// The X3D keyword.
    pub fn keyword(self) -> &'static str {
        match self {
            Access::InitializeOnly => "initializeOnly",
            Access::InputOutput => "inputOutput",
            Access::InputOnly => "inputOnly",
            Access::OutputOnly => "outputOnly",
        }
    }

    /// Whether a member of this access type has a value in a file.
    pub fn has_value(self) -> bool {
        matches!(self, Access::InitializeOnly | Access::InputOutput)
    }
}

impl From<vrml_parser::AccessKind> for Access {
    /// VRML97 to X3D (19775-1 4.4.2.2): field, exposedField, eventIn, eventOut become
    /// initializeOnly, inputOutput, inputOnly, outputOnly.
    fn from(kind: vrml_parser::AccessKind) -> Access {
        match kind {
            vrml_parser::AccessKind::Field => Access::InitializeOnly,
            vrml_parser::AccessKind::ExposedField => Access::InputOutput,
            vrml_parser::AccessKind::EventIn => Access::InputOnly,
            vrml_parser::AccessKind::EventOut => Access::OutputOnly,
        }
    }
}

/// An interface declaration (PROTO, EXTERNPROTO, Script).
#[derive(Clone, Debug, PartialEq)]
pub struct Declaration<'a> {
    /// Comments written before it.
    pub comments: Vec<Cow<'a, str>>,
    /// Its access type.
    pub access: Access,
    /// Its field type's name (`SFVec3f`).
    pub type_name: Cow<'a, str>,
    /// Its name.
    pub name: Cow<'a, str>,
    /// Its initial value, or the interface field it is connected to (Script declarations in a
    /// prototype body).
    pub init: Init<'a>,
}

/// What follows a declaration's name.
#[derive(Clone, Debug, PartialEq)]
pub enum Init<'a> {
    /// Nothing (events, EXTERNPROTO members).
    None,
    /// An initial value.
    Value(Value<'a>),
    /// `IS target`.
    Is(Cow<'a, str>),
}

/// `PROTO Name [ interface ] { body }`.
#[derive(Clone, Debug, PartialEq)]
pub struct Proto<'a> {
    /// Its name.
    pub name: Cow<'a, str>,
    /// Its interface.
    pub interface: Vec<Declaration<'a>>,
    /// Its body.
    pub body: Vec<Statement<'a>>,
}

/// `EXTERNPROTO Name [ interface ] urls`.
#[derive(Clone, Debug, PartialEq)]
pub struct ExternProto<'a> {
    /// Its name.
    pub name: Cow<'a, str>,
    /// Its interface (no values).
    pub interface: Vec<Declaration<'a>>,
    /// Its URLs.
    pub urls: Vec<Cow<'a, str>>,
}

/// `ROUTE from.field TO to.field`, with X3D field names.
#[derive(Clone, Debug, PartialEq)]
pub struct Route<'a> {
    /// Source node's DEF name.
    pub from_node: Cow<'a, str>,
    /// Source field.
    pub from_field: Cow<'a, str>,
    /// Destination node's DEF name.
    pub to_node: Cow<'a, str>,
    /// Destination field.
    pub to_field: Cow<'a, str>,
}
