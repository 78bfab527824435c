//! The lossless syntax tree.
//!
//! Every piece of source text belongs to exactly one [`Token`]: its `text`, or the trivia
//! (whitespace, commas, `#` comments) in its `pre`. Writing the tokens in order gives the file back
//! byte for byte (see `lossless.rs`). The tree knows the grammar of Annex A but not the meaning of
//! node types or field types: a field value is kept as the atoms it is written with, and a run of
//! numbers is one token however long it is, so a 50 MB coordinate array costs a few words here.

use crate::{AccessKind, FieldType};

/// A byte range `start..end` in the source text.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Span {
    /// First byte.
    pub start: usize,
    /// One past the last byte.
    pub end: usize,
}

impl Span {
    /// The span `start..end`.
    pub fn new(start: usize, end: usize) -> Span {
        Span { start, end }
    }

    /// The smallest span covering both.
    pub fn to(self, other: Span) -> Span {
        Span::new(self.start.min(other.start), self.end.max(other.end))
    }
}

/// One significant token with the trivia that precedes it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Token<'s> {
    /// Whitespace, commas and comments before the token (4.2.2: commas are whitespace).
    pub pre: &'s str,
    /// The token itself. For a number run, the text from the first number to the end of the last,
    /// including the trivia between them.
    pub text: &'s str,
    /// Byte offset of `text` in the source.
    pub offset: usize,
}

impl<'s> Token<'s> {
    /// The span of `text`.
    pub fn span(&self) -> Span {
        Span::new(self.offset, self.offset + self.text.len())
    }
}

/// A parsed file: header line, statements and the trivia after the last statement.
#[derive(Clone, Debug, PartialEq)]
pub struct Document<'s> {
    /// The source the tree borrows from.
    pub source: &'s str,
    /// The first line, without its line terminator (a UTF-8 byte order mark, if any, included).
    pub header: &'s str,
    /// The top-level statements in file order.
    pub statements: Vec<Statement<'s>>,
    /// Trivia after the last statement (the header's line terminator when the file is empty).
    pub end: &'s str,
    /// Harmless deviations from the spec that were accepted (see [`crate::Warning`]).
    pub warnings: Vec<crate::Warning>,
}

/// A statement (A.2): a node statement, a prototype declaration or a ROUTE.
#[derive(Clone, Debug, PartialEq)]
pub enum Statement<'s> {
    /// `Type { … }`, `DEF name Type { … }` or `USE name`.
    Node(NodeStatement<'s>),
    /// `PROTO Name [ … ] { … }`.
    Proto(Box<Proto<'s>>),
    /// `EXTERNPROTO Name [ … ] urls`.
    ExternProto(Box<ExternProto<'s>>),
    /// `ROUTE a.b TO c.d`.
    Route(Box<Route<'s>>),
    /// An X3D statement in a VRML97 file, kept verbatim with a warning.
    X3d(X3dStatement<'s>),
}

/// `PROFILE`, `COMPONENT`, `UNIT`, `META`, `IMPORT` or `EXPORT`: X3D classic-encoding statements
/// that X3D-era tools write under a VRML97 header. They are not VRML97; the parser keeps them so
/// that nothing is lost, and warns.
#[derive(Clone, Debug, PartialEq)]
pub struct X3dStatement<'s> {
    /// The statement keyword.
    pub keyword: Token<'s>,
    /// The tokens that follow it, in order.
    pub tokens: Vec<Token<'s>>,
}

/// A node statement (A.2 `nodeStatement`).
#[derive(Clone, Debug, PartialEq)]
pub enum NodeStatement<'s> {
    /// A node without a name.
    Node(Node<'s>),
    /// `DEF name node`.
    Def {
        /// The `DEF` keyword.
        def: Token<'s>,
        /// The node name.
        name: Token<'s>,
        /// The node.
        node: Node<'s>,
    },
    /// `USE name`.
    Use {
        /// The `USE` keyword.
        use_: Token<'s>,
        /// The node name.
        name: Token<'s>,
    },
}

impl<'s> NodeStatement<'s> {
    /// The node this statement writes, if it is not a USE.
    pub fn node(&self) -> Option<&Node<'s>> {
        match self {
            NodeStatement::Node(node) | NodeStatement::Def { node, .. } => Some(node),
            NodeStatement::Use { .. } => None,
        }
    }

    /// The first token of the statement.
    pub fn first(&self) -> &Token<'s> {
        match self {
            NodeStatement::Node(node) => &node.type_name,
            NodeStatement::Def { def, .. } => def,
            NodeStatement::Use { use_, .. } => use_,
        }
    }

    /// The bytes of the statement, from its first token to the end of its last (no trivia
    /// before it).
    pub fn span(&self) -> Span {
        match self {
            NodeStatement::Node(node) | NodeStatement::Def { node, .. } => {
                self.first().span().to(node.close.span())
            }
            NodeStatement::Use { use_, name } => use_.span().to(name.span()),
        }
    }
}

/// `Type { body }` (A.3 `node`). Script nodes are nodes like any other here; their interface
/// declarations are [`BodyElement::Declaration`]s.
#[derive(Clone, Debug, PartialEq)]
pub struct Node<'s> {
    /// The node type name.
    pub type_name: Token<'s>,
    /// `{`
    pub open: Token<'s>,
    /// Fields, IS connections, declarations, ROUTEs and prototypes, in order.
    pub body: Vec<BodyElement<'s>>,
    /// `}`
    pub close: Token<'s>,
}

impl<'s> Node<'s> {
    /// The node type name as written.
    pub fn type_name(&self) -> &'s str {
        self.type_name.text
    }

    /// The bytes of the node, from its type name to its `}`.
    pub fn span(&self) -> Span {
        self.type_name.span().to(self.close.span())
    }
}

/// One element of a node body (A.3 `nodeBodyElement`, `scriptBodyElement`).
#[derive(Clone, Debug, PartialEq)]
pub enum BodyElement<'s> {
    /// `name value`.
    Field {
        /// The field name.
        name: Token<'s>,
        /// The value.
        value: Value<'s>,
    },
    /// `name IS interfaceName` (legal only inside a PROTO body, which the resolver checks).
    Is {
        /// The body member.
        name: Token<'s>,
        /// `IS`
        is: Token<'s>,
        /// The interface member it is connected to.
        target: Token<'s>,
    },
    /// `eventIn T name`, `field T name value`, ... (Script bodies; other nodes are told off by the
    /// resolver, but X3D-style unknown nodes use them too, so the syntax keeps them).
    Declaration(Box<Declaration<'s>>),
    /// A ROUTE inside a node body.
    Route(Box<Route<'s>>),
    /// A PROTO inside a node body.
    Proto(Box<Proto<'s>>),
    /// An EXTERNPROTO inside a node body.
    ExternProto(Box<ExternProto<'s>>),
}

impl BodyElement<'_> {
    /// The bytes of the element, from its first token to the end of its last.
    pub fn span(&self) -> Span {
        match self {
            BodyElement::Field { name, value } => name.span().to(value.span()),
            BodyElement::Is { name, target, .. } => name.span().to(target.span()),
            BodyElement::Declaration(d) => d.span(),
            BodyElement::Route(r) => r.keyword.span().to(r.to_field.span()),
            BodyElement::Proto(p) => p.keyword.span().to(p.close_body.span()),
            BodyElement::ExternProto(e) => e.keyword.span().to(e.urls.span()),
        }
    }
}

/// An interface declaration: in a PROTO or EXTERNPROTO interface, or in a Script body.
#[derive(Clone, Debug, PartialEq)]
pub struct Declaration<'s> {
    /// The access keyword (`field`, `exposedField`, `eventIn`, `eventOut`, or X3D's
    /// `initializeOnly`, `inputOutput`, `inputOnly`, `outputOnly`).
    pub access_token: Token<'s>,
    /// The access kind it names.
    pub access: AccessKind,
    /// The field type token.
    pub type_token: Token<'s>,
    /// The field type it names; an X3D type (`SFDouble`, [`FieldType::is_x3d`]) comes with a
    /// parser warning, and the resolver reads it only with `allow_x3d`.
    pub field_type: FieldType,
    /// The member name.
    pub name: Token<'s>,
    /// The initial value or IS connection, if written.
    pub init: DeclarationInit<'s>,
}

impl Declaration<'_> {
    /// The bytes of the declaration, from its access keyword to the end of its value or name.
    pub fn span(&self) -> Span {
        let end = match &self.init {
            DeclarationInit::None => self.name.span(),
            DeclarationInit::Value(value) => value.span(),
            DeclarationInit::Is { target, .. } => target.span(),
        };
        self.access_token.span().to(end)
    }
}

/// What follows the name in a declaration.
#[derive(Clone, Debug, PartialEq)]
pub enum DeclarationInit<'s> {
    /// Nothing: events, and every member of an EXTERNPROTO interface.
    None,
    /// A value: fields and exposedFields of PROTO and Script interfaces.
    Value(Value<'s>),
    /// `IS name`: Script members inside a PROTO body.
    Is {
        /// `IS`
        is: Token<'s>,
        /// The interface member.
        target: Token<'s>,
    },
}

/// `PROTO Name [ declarations ] { body }` (A.2 `proto`).
#[derive(Clone, Debug, PartialEq)]
pub struct Proto<'s> {
    /// `PROTO`
    pub keyword: Token<'s>,
    /// The new node type's name.
    pub name: Token<'s>,
    /// `[`
    pub open_interface: Token<'s>,
    /// The interface.
    pub interface: Vec<Declaration<'s>>,
    /// `]`
    pub close_interface: Token<'s>,
    /// `{`
    pub open_body: Token<'s>,
    /// The body: prototypes, then the first node, then any statements.
    pub body: Vec<Statement<'s>>,
    /// `}`
    pub close_body: Token<'s>,
}

/// `EXTERNPROTO Name [ declarations ] urls` (A.2 `externproto`).
#[derive(Clone, Debug, PartialEq)]
pub struct ExternProto<'s> {
    /// `EXTERNPROTO`
    pub keyword: Token<'s>,
    /// The node type's local name.
    pub name: Token<'s>,
    /// `[`
    pub open_interface: Token<'s>,
    /// The interface (no values).
    pub interface: Vec<Declaration<'s>>,
    /// `]`
    pub close_interface: Token<'s>,
    /// The URL list, an MFString value.
    pub urls: Value<'s>,
}

/// `ROUTE from.eventOut TO to.eventIn` (A.2 `routeStatement`).
#[derive(Clone, Debug, PartialEq)]
pub struct Route<'s> {
    /// `ROUTE`
    pub keyword: Token<'s>,
    /// Source node name.
    pub from_node: Token<'s>,
    /// `.`
    pub from_dot: Token<'s>,
    /// Source eventOut.
    pub from_field: Token<'s>,
    /// `TO`
    pub to: Token<'s>,
    /// Destination node name.
    pub to_node: Token<'s>,
    /// `.`
    pub to_dot: Token<'s>,
    /// Destination eventIn.
    pub to_field: Token<'s>,
}

/// A field value as written. The parser does not know field types (A.1.2 says VRML cannot be
/// parsed without them; we defer that to the resolver), so a value is the maximal run of atoms
/// that can start one: a number run, a string, a keyword, a node statement, or a bracketed list.
#[derive(Clone, Debug, PartialEq)]
pub enum Value<'s> {
    /// One or more numbers and the trivia between them, as one token.
    Numbers(Token<'s>),
    /// A quoted string, quotes and escapes included.
    String(Token<'s>),
    /// `TRUE` or `FALSE`.
    Bool(Token<'s>),
    /// `NULL`.
    Null(Token<'s>),
    /// A node statement (an SFNode value, or a one-node MFNode value).
    Node(Box<NodeStatement<'s>>),
    /// `[ items ]`. Items are never lists themselves: VRML97 has no nested lists.
    List(List<'s>),
    /// A bare word inside a list (`keyTypes [ HERMITE ]` of some browsers' extension nodes).
    /// Not a VRML97 value; kept with a warning so unknown nodes survive.
    Word(Token<'s>),
}

impl<'s> Value<'s> {
    /// The first token of the value.
    pub fn first(&self) -> &Token<'s> {
        match self {
            Value::Numbers(t)
            | Value::String(t)
            | Value::Bool(t)
            | Value::Null(t)
            | Value::Word(t) => t,
            Value::Node(n) => n.first(),
            Value::List(list) => &list.open,
        }
    }

    /// The bytes of the value, from its first token to the end of its last (no trivia before
    /// it; a number run's trivia between numbers included).
    pub fn span(&self) -> Span {
        match self {
            Value::Numbers(t)
            | Value::String(t)
            | Value::Bool(t)
            | Value::Null(t)
            | Value::Word(t) => t.span(),
            Value::Node(n) => n.span(),
            Value::List(list) => list.open.span().to(list.close.span()),
        }
    }
}

/// `[ items ]`.
#[derive(Clone, Debug, PartialEq)]
pub struct List<'s> {
    /// `[`
    pub open: Token<'s>,
    /// The items: numbers, strings, keywords and node statements.
    pub items: Vec<Value<'s>>,
    /// `]`
    pub close: Token<'s>,
}
