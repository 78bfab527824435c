//! Lossless edits of a document, in the spirit of toml_edit: set a field's value (or add the
//! field), remove a field, remove a node, rename a DEF; each changes only the bytes it must.
//!
//! ```
//! let source = "#VRML V2.0 utf8
//! DEF Lamp Transform {  # a lamp
//!   translation 0 1 0  # above the table
//!   children Shape { geometry Sphere { radius 0.1 } }
//! }
//! ";
//! let document = vrml_parser::parse(source).unwrap();
//! let lamp = document.find_def("Lamp").unwrap();
//! let mut edits = vrml_parser::Edits::new(&document);
//! edits.set_field(lamp.node, "translation", "0 2 0").unwrap(); // replaces the value's bytes
//! edits.set_field(lamp.node, "scale", "2 2 2").unwrap(); // a new line, indented like the others
//! edits.rename_def(&lamp, "Light").unwrap();
//! assert_eq!(edits.apply(), "#VRML V2.0 utf8
//! DEF Light Transform {  # a lamp
//!   translation 0 2 0  # above the table
//!   children Shape { geometry Sphere { radius 0.1 } }
//!   scale 2 2 2
//! }
//! ");
//! ```
//!
//! # Design
//! An edit is a list of [`Splice`]s: byte ranges of the source and the text that replaces
//! them. [`Edits`] collects the splices of several edits of one parsed [`Document`] and checks
//! each against the others as it comes (two edits of the same bytes are an error, except that
//! setting a field again replaces the earlier value); [`Edits::apply`] writes the new text in
//! one pass. Every byte outside the splices is copied from the source, so comments, formatting,
//! PROTOs and everything else stay as they were by construction, not by care. The tree is
//! never changed: it borrows the source, and an editable tree (toml_edit's `DocumentMut`)
//! would need owned tokens and decor throughout, doubling the tree types and the memory of a
//! 50 MB file, to change a few bytes of it. The price: edits address the document as parsed;
//! to edit the result again, parse it again. Edits know the syntax only; whether a value has
//! the field's type is for the resolver (`vrml_runtime::resolve` the result, as `wrl set` does).
//!
//! # Layout
//! * A new value replaces the old value's bytes; the trivia around it stays.
//! * An added field goes on a line of its own after the node's last element, indented like the
//!   node's last element that starts a line, or, when none does, one indentation step deeper
//!   than the node's line (the step is the file's most frequent one, two spaces when nothing is
//!   indented), with the file's line terminator. Comments after the last element stay on their
//!   line. When the node's `}` stands on the line of its last element (a node written on one
//!   line), the `}` moves to a line of its own, indented like the node's line:
//!   ```text
//!   DEF T Transform { children [] }   =>   DEF T Transform { children []
//!                                            translation 1 2 3
//!                                          }
//!   ```
//! * A removed field or node takes its line with it when it stands alone on it; otherwise the
//!   spaces between it and what stands before it go with it.
//! * A space is put between a new text and a neighbour it would run into (`children[]` set to
//!   `USE X`), and where a removal would join two words.

mod layout;
mod names;

use crate::tree::*;
use crate::{AccessKind, FieldType, Options, ParseError, is_name};
pub use names::Def;
use names::Names;

/// Why an edit cannot be made. Spans are byte ranges of the edited document, except in
/// [`EditError::Value`], whose error points into the value text.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum EditError {
    /// The value text is not one VRML value (with nothing else around it but trivia).
    #[error("the value is not one VRML value: {0}")]
    Value(ParseError),
    /// A field or DEF name that VRML97 does not accept (A.3 Id, not a reserved word).
    #[error("`{0}` is not a VRML name (letters, digits, `_` and a few more; not a reserved word)")]
    Name(String),
    /// `remove_field` of a field the node does not give.
    #[error("this {node} gives no field `{field}` to remove")]
    NoField {
        /// The field.
        field: String,
        /// The node type.
        node: String,
        /// The node's type name.
        span: Span,
    },
    /// The field is connected to the enclosing PROTO's interface (`name IS target`): its value
    /// comes from each instance.
    #[error(
        "field `{field}` is connected by IS to `{target}`: its value comes from each instance of the PROTO"
    )]
    IsConnected {
        /// The field.
        field: String,
        /// The interface member.
        target: String,
        /// The IS connection.
        span: Span,
    },
    /// `remove_field` of a member declared in a Script node's interface: removing it would
    /// change the interface, not a value.
    #[error(
        "`{field}` is declared in this Script's interface; removing the declaration is not removing a value"
    )]
    Declared {
        /// The member.
        field: String,
        /// The declaration.
        span: Span,
    },
    /// A member declared as an event, which has no value in a file.
    #[error("`{field}` is declared as an {access}: events take no value in a file")]
    Event {
        /// The member.
        field: String,
        /// eventIn or eventOut.
        access: AccessKind,
        /// The declaration.
        span: Span,
    },
    /// A node, statement or DEF that is not part of the document being edited.
    #[error("this node or statement is not part of the document being edited")]
    NotInDocument,
    /// The edit changes bytes that an earlier edit changes.
    #[error("this edit changes bytes that an earlier edit changes")]
    Overlap {
        /// The bytes this edit would change.
        span: Span,
        /// The bytes the earlier edit changes.
        earlier: Span,
    },
    /// Removing the node would leave a USE or ROUTE that names a DEF inside it.
    #[error("DEF `{name}` in this node is still used (by a USE or ROUTE outside it)")]
    StillUsed {
        /// The DEF name.
        name: String,
        /// The USE or ROUTE name that uses it.
        span: Span,
    },
    /// Renaming to a name that the scope already DEFs or uses.
    #[error(
        "`{name}` is already a DEF name in this scope (or used in it): renaming would change what its USEs and ROUTEs name"
    )]
    NameTaken {
        /// The new name.
        name: String,
        /// Where the scope already has it.
        span: Span,
    },
}

impl EditError {
    /// Where in the document the problem is, if it is in the document.
    pub fn span(&self) -> Option<Span> {
        match self {
            EditError::NoField { span, .. }
            | EditError::IsConnected { span, .. }
            | EditError::Declared { span, .. }
            | EditError::Event { span, .. }
            | EditError::Overlap { span, .. }
            | EditError::StillUsed { span, .. }
            | EditError::NameTaken { span, .. } => Some(*span),
            EditError::Value(_) | EditError::Name(_) | EditError::NotInDocument => None,
        }
    }
}

/// Bytes `span` of the source replaced by `text` (an insertion when `span` is empty).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Splice {
    /// The bytes replaced.
    pub span: Span,
    /// What replaces them.
    pub text: String,
}

/// A splice made by an edit, with what a later edit of the same field replaces.
#[derive(Clone, Debug)]
struct Made {
    splice: Splice,
    /// `(offset of the node's '{', field)` for the value of a field that was set.
    field: Option<(usize, String)>,
}

/// Fields added to one node, laid out when the edits are applied.
#[derive(Clone, Debug)]
struct Addition<'d, 's> {
    node: &'d Node<'s>,
    /// Where the new lines go (see [`Edits::addition_span`]).
    span: Span,
    /// `(name, value)` in the order added.
    fields: Vec<(String, String)>,
}

/// Edits of one parsed document, applied together by [`Edits::apply`]. See the module docs for
/// the layout rules and why edits are splices of the source rather than changes of the tree.
#[derive(Debug)]
pub struct Edits<'d, 's> {
    document: &'d Document<'s>,
    made: Vec<Made>,
    additions: Vec<Addition<'d, 's>>,
    /// The document's DEFs and references, found on first need.
    names: Option<Names<'d, 's>>,
}

impl<'d, 's> Edits<'d, 's> {
    /// No edits yet of `document`.
    pub fn new(document: &'d Document<'s>) -> Edits<'d, 's> {
        Edits {
            document,
            made: Vec::new(),
            additions: Vec::new(),
            names: None,
        }
    }

    /// Set field `name` of `node` to `value` (VRML text: `1 2 3`, `[ "a" "b" ]`, `USE X`,
    /// `Box { }`). When the node gives the field (the last time, if several: the last wins),
    /// the value's bytes are replaced; a Script's declared field gets a new initial value;
    /// otherwise the field is added on a line of its own. Setting the same field again replaces
    /// the earlier edit. Only the syntax is checked: `value` must be exactly one value.
    pub fn set_field(
        &mut self,
        node: &'d Node<'s>,
        name: &str,
        value: &str,
    ) -> Result<(), EditError> {
        self.owned(node)?;
        if !is_name(name) {
            return Err(EditError::Name(name.to_string()));
        }
        let value = value_text(value)?;
        let given = node
            .body
            .iter()
            .rev()
            .find(|e| element_name(e) == Some(name));
        let span = match given {
            Some(BodyElement::Field { value: old, .. }) => old.span(),
            Some(BodyElement::Declaration(d)) => match &d.init {
                DeclarationInit::Value(old) => old.span(),
                DeclarationInit::Is { target, .. } => {
                    return Err(is_connected(name, target, d.span()));
                }
                DeclarationInit::None => {
                    return Err(EditError::Event {
                        field: name.to_string(),
                        access: d.access,
                        span: d.span(),
                    });
                }
            },
            Some(element @ BodyElement::Is { target, .. }) => {
                return Err(is_connected(name, target, element.span()));
            }
            _ => return self.add_field(node, name, value),
        };
        let key = (node.open.offset, name.to_string());
        let splice = self.separated(span, value);
        if let Some(earlier) = self
            .made
            .iter_mut()
            .find(|m| m.field.as_ref() == Some(&key))
        {
            earlier.splice = splice;
            return Ok(());
        }
        self.check(splice.span)?;
        self.made.push(Made {
            splice,
            field: Some(key),
        });
        Ok(())
    }

    fn add_field(&mut self, node: &'d Node<'s>, name: &str, value: &str) -> Result<(), EditError> {
        let at = node.open.offset;
        if let Some(addition) = self.additions.iter_mut().find(|a| a.node.open.offset == at) {
            match addition.fields.iter_mut().find(|(n, _)| n == name) {
                Some(field) => field.1 = value.to_string(),
                None => addition.fields.push((name.to_string(), value.to_string())),
            }
            return Ok(());
        }
        let span = self.addition_span(node);
        self.check(span)?;
        self.additions.push(Addition {
            node,
            span,
            fields: vec![(name.to_string(), value.to_string())],
        });
        Ok(())
    }

    /// Remove every `name value` of field `name` from `node` (all of them: with the last one
    /// gone an earlier one would count again), each with its line when it stands alone on it.
    pub fn remove_field(&mut self, node: &'d Node<'s>, name: &str) -> Result<(), EditError> {
        self.owned(node)?;
        let fields: Vec<Span> = node
            .body
            .iter()
            .filter(|e| matches!(e, BodyElement::Field { name: n, .. } if n.text == name))
            .map(BodyElement::span)
            .collect();
        if fields.is_empty() {
            return Err(
                match node.body.iter().find(|e| element_name(e) == Some(name)) {
                    Some(element @ BodyElement::Is { target, .. }) => {
                        is_connected(name, target, element.span())
                    }
                    Some(BodyElement::Declaration(d)) => EditError::Declared {
                        field: name.to_string(),
                        span: d.span(),
                    },
                    _ => EditError::NoField {
                        field: name.to_string(),
                        node: node.type_name().to_string(),
                        span: node.type_name.span(),
                    },
                },
            );
        }
        let splices: Vec<Splice> = fields.into_iter().map(|s| self.removal(s)).collect();
        self.push_all(splices)
    }

    /// Remove a node statement (`Type { … }`, `DEF name Type { … }` or `USE name`) wherever it
    /// stands: a statement of the file or of a PROTO body, an item of a list, or a field value.
    /// A field whose value is the node goes with it (the field is back to its default); in a
    /// declaration, which must keep a value, the node becomes `NULL` (SFNode) or `[]`
    /// (MFNode). Refused when a USE or ROUTE outside the node names a DEF inside it.
    pub fn remove_node(&mut self, statement: &'d NodeStatement<'s>) -> Result<(), EditError> {
        let place = find_place(self.document, statement).ok_or(EditError::NotInDocument)?;
        let span = statement.span();
        let names = self.names();
        let inside = |s: Span| span.start <= s.start && s.end <= span.end;
        for r in &names.refs {
            let Some(def) = r.def else { continue };
            if inside(names.defs[def].name.span()) && !inside(r.token.span()) {
                return Err(EditError::StillUsed {
                    name: r.token.text.to_string(),
                    span: r.token.span(),
                });
            }
        }
        let splice = match place {
            Place::Item => self.removal(span),
            Place::Field(element) => self.removal(element.span()),
            Place::Declaration(d) => {
                let empty = match d.field_type {
                    FieldType::MFNode => "[]",
                    _ => "NULL",
                };
                self.separated(span, empty)
            }
        };
        self.push_all(vec![splice])
    }

    /// Rename `def` and every USE and ROUTE that names it (in its scope, up to the next DEF of
    /// the same name) to `new_name`. Refused when `new_name` is not a name, or is already
    /// DEF'd or used in the scope (the rename would change what those name).
    pub fn rename_def(&mut self, def: &Def<'d, 's>, new_name: &str) -> Result<(), EditError> {
        if !is_name(new_name) {
            return Err(EditError::Name(new_name.to_string()));
        }
        let names = self.names();
        let index = names.index_of(def).ok_or(EditError::NotInDocument)?;
        if def.name.text == new_name {
            return Ok(());
        }
        let frame = names.def_frames[index];
        let taken = names
            .defs
            .iter()
            .zip(&names.def_frames)
            .filter(|(d, _)| d.name.text == new_name)
            .map(|(d, &f)| (d.name.span(), f))
            .chain(
                names
                    .refs
                    .iter()
                    .filter(|r| r.token.text == new_name)
                    .map(|r| (r.token.span(), r.frame)),
            )
            .find(|&(_, f)| names.related(f, frame));
        if let Some((span, _)) = taken {
            return Err(EditError::NameTaken {
                name: new_name.to_string(),
                span,
            });
        }
        let splices = std::iter::once(def.name.span())
            .chain(
                names
                    .refs
                    .iter()
                    .filter(|r| r.def == Some(index))
                    .map(|r| r.token.span()),
            )
            .map(|span| Splice {
                span,
                text: new_name.to_string(),
            })
            .collect();
        self.push_all(splices)
    }

    /// The splices of all edits so far, in source order (fields added to a node laid out as
    /// one insertion): what [`Edits::apply`] writes.
    pub fn splices(&self) -> Vec<Splice> {
        let source = self.document.source;
        let mut unit = None;
        let mut all: Vec<Splice> = self.made.iter().map(|m| m.splice.clone()).collect();
        for addition in &self.additions {
            let node = addition.node;
            let last_line = node
                .body
                .iter()
                .rev()
                .map(|e| e.span().start)
                .find(|&at| layout::starts_line(source, at));
            let node_indent = layout::indentation(source, node.type_name.offset);
            let indent = match last_line {
                Some(at) => layout::indentation(source, at).to_string(),
                None => {
                    let unit = unit.get_or_insert_with(|| layout::indent_unit(source));
                    format!("{node_indent}{unit}")
                }
            };
            let eol = layout::eol(source);
            let mut text = String::new();
            for (name, value) in &addition.fields {
                text.push_str(eol);
                text.push_str(&indent);
                text.push_str(name);
                text.push(' ');
                text.push_str(value);
            }
            if addition.span.end == node.close.offset {
                // The `}` was on the line of the last element: it gets a line of its own.
                text.push_str(eol);
                text.push_str(node_indent);
            }
            all.push(Splice {
                span: addition.span,
                text,
            });
        }
        // Stable: of two insertions at one place, the earlier edit first.
        all.sort_by_key(|s| (s.span.start, s.span.end));
        all
    }

    /// The edited text: the source with every splice applied, every other byte as it was.
    pub fn apply(&self) -> String {
        let source = self.document.source;
        let splices = self.splices();
        let grow: usize = splices.iter().map(|s| s.text.len()).sum();
        let mut out = String::with_capacity(source.len() + grow);
        let mut at = 0;
        for splice in &splices {
            out.push_str(&source[at..splice.span.start]);
            out.push_str(&splice.text);
            at = splice.span.end;
        }
        out.push_str(&source[at..]);
        out
    }

    fn names(&mut self) -> &Names<'d, 's> {
        let document = self.document;
        self.names.get_or_insert_with(|| Names::of(document))
    }

    /// Whether `node` is part of this document (its braces are bytes of its source).
    fn owned(&self, node: &Node<'_>) -> Result<(), EditError> {
        let source = self.document.source;
        let base = source.as_ptr() as usize;
        let within = |t: &Token<'_>| {
            let at = t.text.as_ptr() as usize;
            at >= base && at - base == t.offset && t.offset + t.text.len() <= source.len()
        };
        if within(&node.open) && within(&node.close) {
            Ok(())
        } else {
            Err(EditError::NotInDocument)
        }
    }

    /// An error when `span` changes bytes an earlier edit changes (touching is fine; an
    /// insertion conflicts with a change around it).
    fn check(&self, span: Span) -> Result<(), EditError> {
        let earlier = self
            .made
            .iter()
            .map(|m| m.splice.span)
            .chain(self.additions.iter().map(|a| a.span))
            .find(|&other| overlaps(span, other));
        match earlier {
            Some(earlier) => Err(EditError::Overlap { span, earlier }),
            None => Ok(()),
        }
    }

    /// Check every splice against the earlier edits and each other, then keep them all, or none.
    fn push_all(&mut self, splices: Vec<Splice>) -> Result<(), EditError> {
        for (i, splice) in splices.iter().enumerate() {
            self.check(splice.span)?;
            if let Some(other) = splices[..i].iter().find(|o| overlaps(o.span, splice.span)) {
                return Err(EditError::Overlap {
                    span: splice.span,
                    earlier: other.span,
                });
            }
        }
        self.made.extend(splices.into_iter().map(|splice| Made {
            splice,
            field: None,
        }));
        Ok(())
    }

    /// Where new fields of `node` go: just before the line terminator that ends the line of
    /// its last element (or of its `{`), so a comment there stays on that line; or, when the
    /// `}` stands on that line, over the spaces before the `}` (which moves to its own line).
    fn addition_span(&self, node: &Node<'_>) -> Span {
        let source = self.document.source;
        let anchor = node
            .body
            .last()
            .map_or(node.open.span().end, |e| e.span().end);
        let gap = &source[anchor..node.close.offset];
        match gap.find(['\n', '\r']) {
            Some(i) => Span::new(anchor + i, anchor + i),
            None => {
                let spaces = gap.len() - gap.trim_end_matches([' ', '\t']).len();
                Span::new(node.close.offset - spaces, node.close.offset)
            }
        }
    }

    /// The splice that removes `span` (a field, a statement or a list item) with the layout
    /// around it: the whole line when it stands alone on it; the spaces after it when it starts
    /// its line (a comment after it stays, where it was); else the spaces before it.
    fn removal(&self, span: Span) -> Splice {
        let source = self.document.source;
        let bytes = source.as_bytes();
        let mut end = span.end;
        while end < bytes.len() && matches!(bytes[end], b' ' | b'\t') {
            end += 1;
        }
        let line_ends = end == bytes.len() || matches!(bytes[end], b'\n' | b'\r');
        let starts = layout::starts_line(source, span.start);
        let range = if starts && line_ends {
            let line = layout::line_start(source, span.start);
            Span::new(layout::previous_eol(source, line), end)
        } else if starts {
            Span::new(span.start, end)
        } else {
            let before = &source[..span.start];
            Span::new(before.trim_end_matches([' ', '\t']).len(), span.end)
        };
        self.separated(range, "")
    }

    /// `text` in place of `span`, with a space added on a side where it would run into its
    /// neighbour (for an empty `text`, where the two neighbours would run together).
    fn separated(&self, span: Span, text: &str) -> Splice {
        let bytes = self.document.source.as_bytes();
        let before = span.start.checked_sub(1).map(|i| bytes[i]);
        let after = bytes.get(span.end).copied();
        let mut out = String::with_capacity(text.len() + 2);
        match (text.as_bytes().first(), text.as_bytes().last()) {
            (Some(&first), Some(&last)) => {
                if before.is_some_and(|b| layout::glued(b, first)) {
                    out.push(' ');
                }
                out.push_str(text);
                if after.is_some_and(|a| layout::glued(last, a)) {
                    out.push(' ');
                }
            }
            _ => {
                if let (Some(b), Some(a)) = (before, after)
                    && layout::glued(b, a)
                {
                    out.push(' ');
                }
            }
        }
        Splice { span, text: out }
    }
}

/// Where a node statement stands, which decides how it is removed.
enum Place<'d, 's> {
    /// A statement of the file or of a PROTO body, or an item of a list.
    Item,
    /// The whole value of this field.
    Field(&'d BodyElement<'s>),
    /// The value of this declaration (Script, PROTO interface).
    Declaration(&'d Declaration<'s>),
}

/// Find `wanted` (by address) in `document`.
fn find_place<'d, 's>(
    document: &'d Document<'s>,
    wanted: &NodeStatement<'_>,
) -> Option<Place<'d, 's>> {
    let is = |s: &NodeStatement<'_>| std::ptr::addr_eq(s, wanted);
    fn in_statements<'d, 's>(
        statements: &'d [Statement<'s>],
        is: &dyn Fn(&NodeStatement<'_>) -> bool,
    ) -> Option<Place<'d, 's>> {
        statements.iter().find_map(|s| match s {
            Statement::Node(n) if is(n) => Some(Place::Item),
            Statement::Node(n) => in_statement(n, is),
            Statement::Proto(p) => in_proto(p, is),
            _ => None,
        })
    }
    fn in_proto<'d, 's>(
        proto: &'d Proto<'s>,
        is: &dyn Fn(&NodeStatement<'_>) -> bool,
    ) -> Option<Place<'d, 's>> {
        proto
            .interface
            .iter()
            .find_map(|d| in_declaration(d, is))
            .or_else(|| in_statements(&proto.body, is))
    }
    fn in_declaration<'d, 's>(
        d: &'d Declaration<'s>,
        is: &dyn Fn(&NodeStatement<'_>) -> bool,
    ) -> Option<Place<'d, 's>> {
        match &d.init {
            DeclarationInit::Value(Value::Node(n)) if is(n) => Some(Place::Declaration(d)),
            DeclarationInit::Value(v) => in_value(v, is),
            _ => None,
        }
    }
    fn in_statement<'d, 's>(
        statement: &'d NodeStatement<'s>,
        is: &dyn Fn(&NodeStatement<'_>) -> bool,
    ) -> Option<Place<'d, 's>> {
        let node = statement.node()?;
        stacker::maybe_grow(32 * 1024, 1024 * 1024, || {
            node.body.iter().find_map(|e| match e {
                BodyElement::Field {
                    value: Value::Node(n),
                    ..
                } if is(n) => Some(Place::Field(e)),
                BodyElement::Field { value, .. } => in_value(value, is),
                BodyElement::Declaration(d) => in_declaration(d, is),
                BodyElement::Proto(p) => in_proto(p, is),
                _ => None,
            })
        })
    }
    fn in_value<'d, 's>(
        value: &'d Value<'s>,
        is: &dyn Fn(&NodeStatement<'_>) -> bool,
    ) -> Option<Place<'d, 's>> {
        match value {
            Value::Node(n) => in_statement(n, is),
            Value::List(list) => list.items.iter().find_map(|item| match item {
                Value::Node(n) if is(n) => Some(Place::Item),
                other => in_value(other, is),
            }),
            _ => None,
        }
    }
    in_statements(&document.statements, &is)
}

/// The name a body element gives a value or connection to.
fn element_name<'s>(element: &BodyElement<'s>) -> Option<&'s str> {
    match element {
        BodyElement::Field { name, .. } | BodyElement::Is { name, .. } => Some(name.text),
        BodyElement::Declaration(d) => Some(d.name.text),
        _ => None,
    }
}

fn is_connected(field: &str, target: &Token<'_>, span: Span) -> EditError {
    EditError::IsConnected {
        field: field.to_string(),
        target: target.text.to_string(),
        span,
    }
}

/// `value` without the trivia around it, once it is known to be exactly one value.
fn value_text(value: &str) -> Result<&str, EditError> {
    let parsed = crate::parse_value(value, &Options::default()).map_err(EditError::Value)?;
    let span = parsed.span();
    Ok(&value[span.start..span.end])
}

/// Whether two edits of `a` and `b` touch the same bytes: two ranges that share a byte, or an
/// insertion strictly inside a range. Ranges that only touch, and two insertions at one place,
/// do not.
fn overlaps(a: Span, b: Span) -> bool {
    let inside = |point: usize, range: Span| range.start < point && point < range.end;
    match (a.start == a.end, b.start == b.end) {
        (true, true) => false,
        (true, false) => inside(a.start, b),
        (false, true) => inside(b.start, a),
        (false, false) => a.start < b.end && b.start < a.end,
    }
}

#[cfg(test)]
mod tests;
