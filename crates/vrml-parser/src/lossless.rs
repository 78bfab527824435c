//! The lossless printer: every token's trivia and text, in order, deciding nothing, so
//! `parse(s)?.to_string() == s`.
//!
//! The walk pushes slices straight into a `String` (no `fmt` machinery per token: files of
//! small tokens print several times faster that way); `Display` forwards to it.

use crate::tree::*;
use std::fmt::{self, Display, Formatter};

/// Appending a piece of the tree, as written, to a string.
trait Write {
    fn write(&self, out: &mut String);
}

impl Write for Token<'_> {
    #[inline]
    fn write(&self, out: &mut String) {
        out.push_str(self.pre);
        out.push_str(self.text);
    }
}

impl<T: Write> Write for [T] {
    fn write(&self, out: &mut String) {
        for item in self {
            item.write(out);
        }
    }
}

impl<T: Write + ?Sized> Write for Box<T> {
    fn write(&self, out: &mut String) {
        (**self).write(out)
    }
}

impl Write for Document<'_> {
    fn write(&self, out: &mut String) {
        out.push_str(self.header);
        self.statements.write(out);
        out.push_str(self.end);
    }
}

impl Write for Statement<'_> {
    fn write(&self, out: &mut String) {
        match self {
            Statement::Node(n) => n.write(out),
            Statement::Proto(p) => p.write(out),
            Statement::ExternProto(p) => p.write(out),
            Statement::Route(r) => r.write(out),
            Statement::X3d(x) => {
                x.keyword.write(out);
                x.tokens.write(out);
            }
        }
    }
}

impl Write for NodeStatement<'_> {
    fn write(&self, out: &mut String) {
        match self {
            NodeStatement::Node(n) => n.write(out),
            NodeStatement::Def { def, name, node } => {
                def.write(out);
                name.write(out);
                node.write(out);
            }
            NodeStatement::Use { use_, name } => {
                use_.write(out);
                name.write(out);
            }
        }
    }
}

impl Write for Node<'_> {
    fn write(&self, out: &mut String) {
        self.type_name.write(out);
        self.open.write(out);
        self.body.write(out);
        self.close.write(out);
    }
}

impl Write for BodyElement<'_> {
    fn write(&self, out: &mut String) {
        match self {
            BodyElement::Field { name, value } => {
                name.write(out);
                value.write(out);
            }
            BodyElement::Is { name, is, target } => [*name, *is, *target].write(out),
            BodyElement::Declaration(d) => d.write(out),
            BodyElement::Route(r) => r.write(out),
            BodyElement::Proto(p) => p.write(out),
            BodyElement::ExternProto(p) => p.write(out),
        }
    }
}

impl Write for Declaration<'_> {
    fn write(&self, out: &mut String) {
        [self.access_token, self.type_token, self.name].write(out);
        match &self.init {
            DeclarationInit::None => {}
            DeclarationInit::Value(v) => v.write(out),
            DeclarationInit::Is { is, target } => [*is, *target].write(out),
        }
    }
}

impl Write for Proto<'_> {
    fn write(&self, out: &mut String) {
        [self.keyword, self.name, self.open_interface].write(out);
        self.interface.write(out);
        [self.close_interface, self.open_body].write(out);
        self.body.write(out);
        self.close_body.write(out);
    }
}

impl Write for ExternProto<'_> {
    fn write(&self, out: &mut String) {
        [self.keyword, self.name, self.open_interface].write(out);
        self.interface.write(out);
        self.close_interface.write(out);
        self.urls.write(out);
    }
}

impl Write for Route<'_> {
    fn write(&self, out: &mut String) {
        [
            self.keyword,
            self.from_node,
            self.from_dot,
            self.from_field,
            self.to,
            self.to_node,
            self.to_dot,
            self.to_field,
        ]
        .write(out);
    }
}

impl Write for Value<'_> {
    fn write(&self, out: &mut String) {
        match self {
            Value::Numbers(t)
            | Value::String(t)
            | Value::Bool(t)
            | Value::Null(t)
            | Value::Word(t) => t.write(out),
            Value::Node(n) => n.write(out),
            Value::List(list) => {
                list.open.write(out);
                list.items.write(out);
                list.close.write(out);
            }
        }
    }
}

impl Document<'_> {
    /// The lossless text, in a `String` sized for it up front (what `to_string()` gives too).
    pub fn write_lossless(&self) -> String {
        let mut out = String::with_capacity(self.source.len());
        self.write(&mut out);
        out
    }
}

/// `Display` for the tree types: the same walk, into the formatter.
macro_rules! display {
    ($($t:ident),*) => {$(
        impl Display for $t<'_> {
            fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
                let mut out = String::new();
                self.write(&mut out);
                f.write_str(&out)
            }
        }
    )*};
}

display!(
    Token,
    Statement,
    NodeStatement,
    Node,
    BodyElement,
    Declaration,
    Proto,
    ExternProto,
    Route,
    Value
);

impl Display for Document<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        f.write_str(&self.write_lossless())
    }
}
