//! The classic VRML encoding (ISO/IEC 19776-2): VRML97's syntax with X3D's header (4.2.2:
//! `#X3D V3.3 utf8`), `PROFILE`/`COMPONENT`/`META` statements (4.3.2 to 4.3.4) and access
//! types (`inputOutput` for `exposedField`, ...). Written in the canonical layout: one field per
//! line, two spaces per level, long number lists wrapped at 80 columns between their tuples.

use crate::model::{
    Declaration, ExternProto, Field, Init, Item, Node, NodeRef, Proto, Route, Statement, Value, X3d,
};
use std::io::{self, Write};
use vrml_parser::write::{Level, quote};

/// Stack left before a deeper node grows it, and how much it grows by.
const STACK_RED_ZONE: usize = 64 * 1024;
const STACK_GROWTH: usize = 1024 * 1024;

/// Where a long MF value wraps.
const WIDTH: usize = 80;

/// Write `x3d` in the classic VRML encoding.
pub(crate) fn write(x3d: &X3d<'_>, out: &mut dyn Write) -> io::Result<()> {
    let mut c = Classic {
        out,
        buf: String::with_capacity(1 << 16),
    };
    c.buf.push_str("#X3D V3.3 utf8\n");
    c.buf.push_str("PROFILE ");
    c.buf.push_str(x3d.profile.name());
    c.buf.push('\n');
    for component in &x3d.components {
        c.buf.push_str(&format!(
            "COMPONENT {}:{}\n",
            component.name, component.level
        ));
    }
    for (name, content) in &x3d.meta {
        c.buf.push_str("META ");
        quote(&mut c.buf, name);
        c.buf.push(' ');
        quote(&mut c.buf, content);
        c.buf.push('\n');
    }
    c.buf.push('\n');
    c.statements(&x3d.statements, Level(0))?;
    c.flush()
}

struct Classic<'w> {
    out: &'w mut dyn Write,
    buf: String,
}

impl Classic<'_> {
    /// Hand what is buffered to the writer once it is big (output can be hundreds of MB).
    fn maybe_flush(&mut self) -> io::Result<()> {
        if self.buf.len() >= 1 << 20 {
            self.flush()?;
        }
        Ok(())
    }

    fn flush(&mut self) -> io::Result<()> {
        self.out.write_all(self.buf.as_bytes())?;
        self.buf.clear();
        Ok(())
    }

    fn line(&mut self, level: Level, text: &str) {
        self.buf.push_str(&level.to_string());
        self.buf.push_str(text);
        self.buf.push('\n');
    }

    fn comment(&mut self, level: Level, text: &str) {
        self.buf.push_str(&level.to_string());
        self.buf.push('#');
        self.buf.push_str(text);
        self.buf.push('\n');
    }

    fn statements(&mut self, statements: &[Statement<'_>], level: Level) -> io::Result<()> {
        for statement in statements {
            self.statement(statement, level)?;
        }
        Ok(())
    }

    fn statement(&mut self, statement: &Statement<'_>, level: Level) -> io::Result<()> {
        match statement {
            Statement::Node(node) => {
                self.buf.push_str(&level.to_string());
                self.node_ref(node, level)?;
                self.buf.push('\n');
            }
            Statement::Proto(proto) => self.proto(proto, level)?,
            Statement::ExternProto(extern_proto) => self.extern_proto(extern_proto, level),
            Statement::Route(route) => self.route(route, level),
            Statement::Comment(text) => self.comment(level, text),
            Statement::X3d(x3d) => {
                let words: Vec<&str> = x3d.words.iter().map(|w| &**w).collect();
                self.line(level, &format!("{} {}", x3d.keyword, words.join(" ")));
            }
        }
        self.maybe_flush()
    }

    fn route(&mut self, route: &Route<'_>, level: Level) {
        self.line(
            level,
            &format!(
                "ROUTE {}.{} TO {}.{}",
                route.from_node, route.from_field, route.to_node, route.to_field
            ),
        );
    }

    fn proto(&mut self, proto: &Proto<'_>, level: Level) -> io::Result<()> {
        self.buf.push_str(&format!("{level}PROTO {} [", proto.name));
        self.interface(&proto.interface, level)?;
        self.buf.push_str("]\n");
        self.line(level, "{");
        self.statements(&proto.body, level.next())?;
        self.line(level, "}");
        Ok(())
    }

    fn extern_proto(&mut self, extern_proto: &ExternProto<'_>, level: Level) {
        self.buf
            .push_str(&format!("{level}EXTERNPROTO {} [", extern_proto.name));
        // An EXTERNPROTO interface has no values, hence no nodes: writing cannot fail.
        let _ = self.interface(&extern_proto.interface, level);
        self.buf.push_str("]\n");
        self.buf.push_str(&level.next().to_string());
        self.strings(&extern_proto.urls, level.next());
        self.buf.push('\n');
    }

    /// The declarations of an interface, after its `[`, one per line.
    fn interface(&mut self, interface: &[Declaration<'_>], level: Level) -> io::Result<()> {
        if interface.is_empty() {
            return Ok(());
        }
        self.buf.push('\n');
        for decl in interface {
            self.declaration(decl, level.next())?;
        }
        self.buf.push_str(&level.to_string());
        Ok(())
    }

    fn declaration(&mut self, decl: &Declaration<'_>, level: Level) -> io::Result<()> {
        for c in &decl.comments {
            self.comment(level, c);
        }
        self.buf.push_str(&format!(
            "{level}{} {} {}",
            decl.access.keyword(),
            decl.type_name,
            decl.name
        ));
        match &decl.init {
            Init::None => {}
            Init::Is(target) => self.buf.push_str(&format!(" IS {target}")),
            Init::Value(value) => {
                self.buf.push(' ');
                self.value(value, level)?;
            }
        }
        self.buf.push('\n');
        Ok(())
    }

    /// A node statement, from the current column (no indentation before, no newline after).
    fn node_ref(&mut self, node: &NodeRef<'_>, level: Level) -> io::Result<()> {
        match node {
            NodeRef::Use { name, .. } => {
                self.buf.push_str("USE ");
                self.buf.push_str(name);
                Ok(())
            }
            // Nesting is bounded by the parser (512) or the scene; the stack may still be small.
            NodeRef::Node(node) => {
                stacker::maybe_grow(STACK_RED_ZONE, STACK_GROWTH, || self.node(node, level))
            }
        }
    }

    fn node(&mut self, node: &Node<'_>, level: Level) -> io::Result<()> {
        if let Some(def) = &node.def {
            self.buf.push_str("DEF ");
            self.buf.push_str(def);
            self.buf.push(' ');
        }
        self.buf.push_str(&node.type_name);
        if node.items.is_empty() {
            self.buf.push_str(" { }");
            return Ok(());
        }
        self.buf.push_str(" {\n");
        let inner = level.next();
        for item in &node.items {
            match item {
                Item::Field(field) => self.field(field, inner)?,
                Item::Is { field, target } => self.line(inner, &format!("{field} IS {target}")),
                Item::Declaration(decl) => self.declaration(decl, inner)?,
                Item::Comment(text) => self.comment(inner, text),
                Item::Statement(statement) => self.statement(statement, inner)?,
            }
            self.maybe_flush()?;
        }
        self.buf.push_str(&level.to_string());
        self.buf.push('}');
        Ok(())
    }

    fn field(&mut self, field: &Field<'_>, level: Level) -> io::Result<()> {
        self.buf.push_str(&level.to_string());
        self.buf.push_str(&field.name);
        self.buf.push(' ');
        self.value(&field.value, level)?;
        self.buf.push('\n');
        Ok(())
    }

    /// A value after its field name, at the field's level.
    fn value(&mut self, value: &Value<'_>, level: Level) -> io::Result<()> {
        match value {
            Value::Bool(b) => self.buf.push_str(if *b { "TRUE" } else { "FALSE" }),
            Value::Bools(bools) => {
                self.buf.push('[');
                for b in bools {
                    self.buf.push_str(if *b { " TRUE" } else { " FALSE" });
                }
                self.buf.push_str(" ]");
            }
            Value::Numbers { text, mf: false } => self.buf.push_str(text),
            Value::Numbers { text, mf: true } => self.numbers(text, level),
            Value::String(s) => quote(&mut self.buf, s),
            Value::Strings(strings) => self.strings(strings, level),
            Value::Verbatim(text) => self.buf.push_str(text),
            Value::Node(None) => self.buf.push_str("NULL"),
            Value::Node(Some(node)) => self.node_ref(node, level)?,
            Value::Nodes(nodes) if nodes.is_empty() => self.buf.push_str("[ ]"),
            Value::Nodes(nodes) => {
                self.buf.push_str("[\n");
                for node in nodes {
                    self.buf.push_str(&level.next().to_string());
                    self.node_ref(node, level.next())?;
                    self.buf.push('\n');
                    self.maybe_flush()?;
                }
                self.buf.push_str(&level.to_string());
                self.buf.push(']');
            }
        }
        Ok(())
    }

    /// `[ numbers ]`, wrapped between elements when longer than a line.
    fn numbers(&mut self, text: &str, level: Level) {
        if text.is_empty() {
            self.buf.push_str("[ ]");
            return;
        }
        if text.len() + level.width() < WIDTH - 16 {
            self.buf.push_str("[ ");
            self.buf.push_str(text);
            self.buf.push_str(" ]");
            return;
        }
        let inner = level.next();
        let indent = inner.to_string();
        self.buf.push_str("[\n");
        let tuples = text.contains(", ");
        let mut line = 0;
        // Break at ", " between tuples, or at a space between scalars.
        let separator = if tuples { ", " } else { " " };
        for (i, element) in text.split(separator).enumerate() {
            if line == 0 {
                self.buf.push_str(&indent);
                line = inner.width();
            } else if line + separator.len() + element.len() > WIDTH {
                self.buf.push_str(separator.trim_end());
                self.buf.push('\n');
                self.buf.push_str(&indent);
                line = inner.width();
            } else {
                self.buf.push_str(separator);
                line += separator.len();
            }
            let _ = i;
            self.buf.push_str(element);
            line += element.len();
        }
        self.buf.push('\n');
        self.buf.push_str(&level.to_string());
        self.buf.push(']');
    }

    fn strings(&mut self, strings: &[std::borrow::Cow<'_, str>], level: Level) {
        let long = strings.iter().map(|s| s.len() + 3).sum::<usize>() + level.width() > WIDTH
            || strings.iter().any(|s| s.contains('\n'));
        if strings.len() == 1 && !long {
            quote(&mut self.buf, &strings[0]);
            return;
        }
        if !long {
            self.buf.push_str("[ ");
            for (i, s) in strings.iter().enumerate() {
                if i > 0 {
                    self.buf.push(' ');
                }
                quote(&mut self.buf, s);
            }
            self.buf.push_str(" ]");
            return;
        }
        self.buf.push_str("[\n");
        for s in strings {
            self.buf.push_str(&level.next().to_string());
            quote(&mut self.buf, s);
            self.buf.push('\n');
        }
        self.buf.push_str(&level.to_string());
        self.buf.push(']');
    }
}
