//! The lossless printer: `Display` writes every token's trivia and text in order and decides
//! nothing, so `parse(s)?.to_string() == s`.

use crate::tree::*;
use std::fmt::{self, Display, Formatter, Write};

impl Display for Token<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        f.write_str(self.pre)?;
        f.write_str(self.text)
    }
}

impl Display for Document<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        f.write_str(self.header)?;
        for s in &self.statements {
            s.fmt(f)?;
        }
        f.write_str(self.end)
    }
}

impl Display for Statement<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        match self {
            Statement::Node(n) => n.fmt(f),
            Statement::Proto(p) => p.fmt(f),
            Statement::ExternProto(p) => p.fmt(f),
            Statement::Route(r) => r.fmt(f),
            Statement::X3d(x) => {
                x.keyword.fmt(f)?;
                x.tokens.iter().try_for_each(|t| t.fmt(f))
            }
        }
    }
}

impl Display for NodeStatement<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        match self {
            NodeStatement::Node(n) => n.fmt(f),
            NodeStatement::Def { def, name, node } => write!(f, "{def}{name}{node}"),
            NodeStatement::Use { use_, name } => write!(f, "{use_}{name}"),
        }
    }
}

impl Display for Node<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        write!(f, "{}{}", self.type_name, self.open)?;
        for element in &self.body {
            element.fmt(f)?;
        }
        self.close.fmt(f)
    }
}

impl Display for BodyElement<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        match self {
            BodyElement::Field { name, value } => write!(f, "{name}{value}"),
            BodyElement::Is { name, is, target } => write!(f, "{name}{is}{target}"),
            BodyElement::Declaration(d) => d.fmt(f),
            BodyElement::Route(r) => r.fmt(f),
            BodyElement::Proto(p) => p.fmt(f),
            BodyElement::ExternProto(p) => p.fmt(f),
        }
    }
}

impl Display for Declaration<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        write!(f, "{}{}{}", self.access_token, self.type_token, self.name)?;
        match &self.init {
            DeclarationInit::None => Ok(()),
            DeclarationInit::Value(v) => v.fmt(f),
            DeclarationInit::Is { is, target } => write!(f, "{is}{target}"),
        }
    }
}

fn interface(
    f: &mut Formatter<'_>,
    open: &Token,
    decls: &[Declaration],
    close: &Token,
) -> fmt::Result {
    open.fmt(f)?;
    for d in decls {
        d.fmt(f)?;
    }
    close.fmt(f)
}

impl Display for Proto<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        write!(f, "{}{}", self.keyword, self.name)?;
        interface(
            f,
            &self.open_interface,
            &self.interface,
            &self.close_interface,
        )?;
        self.open_body.fmt(f)?;
        for s in &self.body {
            s.fmt(f)?;
        }
        self.close_body.fmt(f)
    }
}

impl Display for ExternProto<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        write!(f, "{}{}", self.keyword, self.name)?;
        interface(
            f,
            &self.open_interface,
            &self.interface,
            &self.close_interface,
        )?;
        self.urls.fmt(f)
    }
}

impl Display for Route<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}{}{}{}{}{}{}{}",
            self.keyword,
            self.from_node,
            self.from_dot,
            self.from_field,
            self.to,
            self.to_node,
            self.to_dot,
            self.to_field
        )
    }
}

impl Display for Value<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        match self {
            Value::Numbers(t)
            | Value::String(t)
            | Value::Bool(t)
            | Value::Null(t)
            | Value::Word(t) => t.fmt(f),
            Value::Node(n) => n.fmt(f),
            Value::List(list) => {
                list.open.fmt(f)?;
                for item in &list.items {
                    item.fmt(f)?;
                }
                list.close.fmt(f)
            }
        }
    }
}

impl Document<'_> {
    /// The lossless text, written into a `String` sized for it up front (the fast path behind
    /// `to_string()`, which would grow the buffer step by step).
    pub fn write_lossless(&self) -> String {
        let mut out = String::with_capacity(self.source.len());
        let _ = write!(out, "{self}");
        out
    }
}
