//! The XML encoding (ISO/IEC 19776-1), written with `quick-xml`'s writer: it escapes attribute
//! values (`&`, `<`, `>`, both quotes, and tab, LF and CR as character references, so that
//! attribute-value normalization keeps them), writes CDATA sections split at `]]>`, and keeps
//! the element nesting and indentation. What is X3D's own is here: which field is an attribute
//! and which a child element, MFString quoting (19776-1 5.15: each string in `"`, with `\"`
//! and `\\`), `containerField` only where the default is wrong (4.3.5), prototypes
//! (4.3.7 to 4.3.10), ROUTEs (4.3.11) and Script code in CDATA (4.3.13).

use crate::model::{
    Declaration, ExternProto, Field, Init, Item, Node, NodeKind, NodeRef, Proto, Route, Statement,
    Value, X3d, X3dStatement,
};
use crate::names;
use quick_xml::Writer;
use quick_xml::events::{BytesCData, BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use std::borrow::Cow;
use std::io::{self, Write};

/// The X3D version written: 3.3 (ISO/IEC 19775-1:2013), which every X3D browser reads.
const VERSION: &str = "3.3";
const DOCTYPE: &str =
    r#"X3D PUBLIC "ISO//Web3D//DTD X3D 3.3//EN" "http://www.web3d.org/specifications/x3d-3.3.dtd""#;
const SCHEMA: &str = "http://www.web3d.org/specifications/x3d-3.3.xsd";
const XSD_NAMESPACE: &str = "http://www.w3.org/2001/XMLSchema-instance";

/// Write `x3d` as an X3D XML document.
pub(crate) fn write(x3d: &X3d<'_>, out: &mut dyn Write) -> io::Result<()> {
    let mut xml = Xml {
        w: Writer::new_with_indent(out, b' ', 2),
    };
    xml.document(x3d)?;
    xml.w.get_mut().write_all(b"\n")
}

struct Xml<'w> {
    w: Writer<&'w mut dyn Write>,
}

/// Prototypes and ROUTEs written inside node bodies, which XML writes beside the node instead.
#[derive(Default)]
struct Hoisted<'m, 'a> {
    before: Vec<&'m Statement<'a>>,
    after: Vec<&'m Statement<'a>>,
}

impl<'w> Xml<'w> {
    fn document(&mut self, x3d: &X3d<'_>) -> io::Result<()> {
        self.w
            .write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        self.w
            .write_event(Event::DocType(BytesText::from_escaped(DOCTYPE)))?;
        let mut root = BytesStart::new("X3D");
        root.push_attribute(("profile", x3d.profile.name()));
        root.push_attribute(("version", VERSION));
        root.push_attribute(("xmlns:xsd", XSD_NAMESPACE));
        root.push_attribute(("xsd:noNamespaceSchemaLocation", SCHEMA));
        self.w.write_event(Event::Start(root))?;
        let units: Vec<&X3dStatement<'_>> = x3d
            .statements
            .iter()
            .filter_map(|s| match s {
                Statement::X3d(x) if x.keyword == "UNIT" => Some(x),
                _ => None,
            })
            .collect();
        if !x3d.components.is_empty() || !x3d.meta.is_empty() || !units.is_empty() {
            self.start(BytesStart::new("head"))?;
            for c in &x3d.components {
                let mut e = BytesStart::new("component");
                e.push_attribute(("name", c.name.as_str()));
                e.push_attribute(("level", c.level.to_string().as_str()));
                self.w.write_event(Event::Empty(e))?;
            }
            for unit in units {
                if let [category, name, factor] = &unit.words[..] {
                    let mut e = BytesStart::new("unit");
                    e.push_attribute(("category", &*xml_chars(category)));
                    e.push_attribute(("name", &*xml_chars(name)));
                    e.push_attribute(("conversionFactor", &*xml_chars(factor)));
                    self.w.write_event(Event::Empty(e))?;
                }
            }
            for (name, content) in &x3d.meta {
                let mut e = BytesStart::new("meta");
                e.push_attribute(("name", &*xml_chars(name)));
                e.push_attribute(("content", &*xml_chars(content)));
                self.w.write_event(Event::Empty(e))?;
            }
            self.end("head")?;
        }
        self.start(BytesStart::new("Scene"))?;
        self.statements(&x3d.statements)?;
        self.end("Scene")?;
        self.end("X3D")
    }

    fn start(&mut self, e: BytesStart<'_>) -> io::Result<()> {
        self.w.write_event(Event::Start(e))
    }

    fn end(&mut self, name: &str) -> io::Result<()> {
        self.w.write_event(Event::End(BytesEnd::new(name)))
    }

    fn comment(&mut self, text: &str) -> io::Result<()> {
        let text = comment_text(text);
        self.w
            .write_event(Event::Comment(BytesText::from_escaped(text)))
    }

    fn statements(&mut self, statements: &[Statement<'_>]) -> io::Result<()> {
        for statement in statements {
            match statement {
                Statement::Node(node) => {
                    let mut hoisted = Hoisted::default();
                    hoist_ref(node, &mut hoisted);
                    for s in &hoisted.before {
                        self.statements(std::slice::from_ref(*s))?;
                    }
                    self.node_ref(node, None)?;
                    for s in &hoisted.after {
                        self.statements(std::slice::from_ref(*s))?;
                    }
                }
                Statement::Proto(proto) => {
                    // A PROTO written in a node of an interface default is declared in the
                    // scope of the PROTO statement: before it.
                    let mut hoisted = Hoisted::default();
                    for decl in &proto.interface {
                        if let Init::Value(value) = &decl.init {
                            for node in value.nodes() {
                                hoist_ref(node, &mut hoisted);
                            }
                        }
                    }
                    for s in &hoisted.before {
                        self.statements(std::slice::from_ref(*s))?;
                    }
                    self.proto(proto)?;
                }
                Statement::ExternProto(extern_proto) => self.extern_proto(extern_proto)?,
                Statement::Route(route) => self.route(route)?,
                Statement::Comment(text) => self.comment(text)?,
                Statement::X3d(x3d) => self.x3d_statement(x3d)?,
            }
        }
        Ok(())
    }

    /// IMPORT and EXPORT (19776-1 4.3.12); UNIT went to the head.
    fn x3d_statement(&mut self, x3d: &X3dStatement<'_>) -> io::Result<()> {
        let words: Vec<&str> = x3d
            .words
            .iter()
            .map(|w| &**w)
            .filter(|w| *w != ".")
            .collect();
        let element = match (&*x3d.keyword, &words[..]) {
            ("IMPORT", [inline, exported, "AS", local]) => Some((
                "IMPORT",
                vec![
                    ("inlineDEF", *inline),
                    ("importedDEF", *exported),
                    ("AS", *local),
                ],
            )),
            ("IMPORT", [inline, exported]) => Some((
                "IMPORT",
                vec![("inlineDEF", *inline), ("importedDEF", *exported)],
            )),
            ("EXPORT", [local, "AS", name]) => {
                Some(("EXPORT", vec![("localDEF", *local), ("AS", *name)]))
            }
            ("EXPORT", [local]) => Some(("EXPORT", vec![("localDEF", *local)])),
            ("UNIT", _) => return Ok(()),
            _ => None,
        };
        match element {
            Some((name, attributes)) => {
                let mut e = BytesStart::new(name);
                for (key, value) in attributes {
                    e.push_attribute((key, &*xml_chars(value)));
                }
                self.w.write_event(Event::Empty(e))
            }
            None => self.comment(&format!("{} {}", x3d.keyword, words.join(" "))),
        }
    }

    fn route(&mut self, route: &Route<'_>) -> io::Result<()> {
        let mut e = BytesStart::new("ROUTE");
        e.push_attribute(("fromNode", &*xml_chars(&route.from_node)));
        e.push_attribute(("fromField", &*xml_chars(&route.from_field)));
        e.push_attribute(("toNode", &*xml_chars(&route.to_node)));
        e.push_attribute(("toField", &*xml_chars(&route.to_field)));
        self.w.write_event(Event::Empty(e))
    }

    fn proto(&mut self, proto: &Proto<'_>) -> io::Result<()> {
        let mut e = BytesStart::new("ProtoDeclare");
        e.push_attribute(("name", &*xml_chars(&proto.name)));
        self.start(e)?;
        if !proto.interface.is_empty() {
            self.start(BytesStart::new("ProtoInterface"))?;
            for decl in &proto.interface {
                self.declaration(decl)?;
            }
            self.end("ProtoInterface")?;
        }
        self.start(BytesStart::new("ProtoBody"))?;
        self.statements(&proto.body)?;
        self.end("ProtoBody")?;
        self.end("ProtoDeclare")
    }

    fn extern_proto(&mut self, extern_proto: &ExternProto<'_>) -> io::Result<()> {
        let mut e = BytesStart::new("ExternProtoDeclare");
        e.push_attribute(("name", &*xml_chars(&extern_proto.name)));
        e.push_attribute(("url", &*xml_chars(&mfstring(&extern_proto.urls))));
        if extern_proto.interface.is_empty() {
            return self.w.write_event(Event::Empty(e));
        }
        self.start(e)?;
        for decl in &extern_proto.interface {
            self.declaration(decl)?;
        }
        self.end("ExternProtoDeclare")
    }

    /// `<field accessType type name value>`, node values as its children.
    fn declaration(&mut self, decl: &Declaration<'_>) -> io::Result<()> {
        for c in &decl.comments {
            self.comment(c)?;
        }
        let mut e = BytesStart::new("field");
        e.push_attribute(("accessType", decl.access.keyword()));
        e.push_attribute(("type", &*xml_chars(&decl.type_name)));
        e.push_attribute(("name", &*xml_chars(&decl.name)));
        match &decl.init {
            Init::Value(value) if value.is_nodes() => {
                if value.nodes().is_empty() {
                    return self.w.write_event(Event::Empty(e));
                }
                self.start(e)?;
                for node in value.nodes() {
                    // Inside <field> and <fieldValue> the parent is known: no containerField.
                    self.node_ref(node, None)?;
                }
                self.end("field")
            }
            Init::Value(value) => {
                if let Some(text) = attribute(value) {
                    push_value(&mut e, "value", &text);
                }
                self.w.write_event(Event::Empty(e))
            }
            Init::None | Init::Is(_) => self.w.write_event(Event::Empty(e)),
        }
    }

    /// A node or USE standing in field `container` of its parent (`None`: a root, or inside a
    /// `<field>`/`<fieldValue>`).
    fn node_ref(&mut self, node: &NodeRef<'_>, container: Option<&str>) -> io::Result<()> {
        match node {
            NodeRef::Use {
                name,
                type_name,
                kind,
            } => {
                let mut e = element(type_name, *kind);
                e.push_attribute(("USE", &*xml_chars(name)));
                push_container(&mut e, type_name, *kind, container);
                self.w.write_event(Event::Empty(e))
            }
            NodeRef::Node(node) => {
                stacker::maybe_grow(64 * 1024, 1024 * 1024, || self.node(node, container))
            }
        }
    }

    fn node(&mut self, node: &Node<'_>, container: Option<&str>) -> io::Result<()> {
        let mut e = element(&node.type_name, node.kind);
        if let Some(def) = &node.def {
            e.push_attribute(("DEF", &*xml_chars(def)));
        }
        push_container(&mut e, &node.type_name, node.kind, container);
        let code = match node.kind {
            NodeKind::Script => script_code(node),
            _ => None,
        };
        if node.kind != NodeKind::ProtoInstance {
            for (name, text) in attributes(node, code.is_some()) {
                push_value(&mut e, name, &text);
            }
        }
        let connects = connections(node);
        let has_content = !connects.is_empty()
            || code.is_some()
            || node.items.iter().any(|item| match item {
                Item::Field(f) => {
                    node.kind == NodeKind::ProtoInstance || !f.value.nodes().is_empty()
                }
                Item::Comment(_) | Item::Declaration(_) => true,
                Item::Is { .. } | Item::Statement(_) => false,
            });
        if !has_content {
            return self.w.write_event(Event::Empty(e));
        }
        let element_name = e.name().as_ref().to_owned();
        self.start(e)?;
        // A Script's declarations come first: an IS can only connect a field once it is
        // declared (Castle Game Engine reads them in order).
        for item in &node.items {
            if let Item::Declaration(decl) = item {
                self.declaration(decl)?;
            }
        }
        // 19776-1 4.3.8: the IS element comes before the node's child nodes.
        if !connects.is_empty() {
            self.start(BytesStart::new("IS"))?;
            for (field, target) in connects {
                let mut c = BytesStart::new("connect");
                c.push_attribute(("nodeField", &*xml_chars(field)));
                c.push_attribute(("protoField", &*xml_chars(target)));
                self.w.write_event(Event::Empty(c))?;
            }
            self.end("IS")?;
        }
        for item in &node.items {
            match item {
                Item::Comment(text) => self.comment(text)?,
                Item::Declaration(_) => {}
                Item::Field(field) if node.kind == NodeKind::ProtoInstance => {
                    self.field_value(field)?
                }
                Item::Field(field) => {
                    for child in field.value.nodes() {
                        self.node_ref(child, Some(&field.name))?;
                    }
                }
                Item::Is { .. } | Item::Statement(_) => {}
            }
        }
        if let Some(code) = code {
            self.w.write_indent()?;
            for section in BytesCData::escaped(&xml_chars(code)) {
                self.w.write_event(Event::CData(section))?;
            }
        }
        self.end(&element_name)
    }

    /// `<fieldValue name value>` of a prototype instance (19776-1 4.3.10).
    fn field_value(&mut self, field: &Field<'_>) -> io::Result<()> {
        let mut e = BytesStart::new("fieldValue");
        e.push_attribute(("name", &*xml_chars(&field.name)));
        if field.value.is_nodes() {
            if field.value.nodes().is_empty() {
                return self.w.write_event(Event::Empty(e));
            }
            self.start(e)?;
            for node in field.value.nodes() {
                self.node_ref(node, None)?;
            }
            return self.end("fieldValue");
        }
        if let Some(text) = attribute(&field.value) {
            e.push_attribute(("value", &*xml_chars(&text)));
        }
        self.w.write_event(Event::Empty(e))
    }
}

/// The start tag of a node: its type, or `<ProtoInstance name=…>`.
fn element(type_name: &str, kind: NodeKind) -> BytesStart<'static> {
    match kind {
        NodeKind::ProtoInstance => {
            let mut e = BytesStart::new("ProtoInstance");
            e.push_attribute(("name", &*xml_chars(type_name)));
            e
        }
        _ => BytesStart::new(xml_chars(type_name).into_owned()),
    }
}

/// `containerField`, where the node's default is not the field it stands in.
fn push_container(
    e: &mut BytesStart<'_>,
    type_name: &str,
    kind: NodeKind,
    container: Option<&str>,
) {
    let Some(container) = container else { return };
    // A prototype instance's default is `children`, but readers that cannot load its
    // declaration (an EXTERNPROTO not found) know no default at all: always written.
    let default = match kind {
        NodeKind::ProtoInstance => "",
        NodeKind::Unknown => "children",
        NodeKind::Builtin | NodeKind::Script => names::default_container(type_name),
    };
    if container != default {
        e.push_attribute(("containerField", &*xml_chars(container)));
    }
}

/// The node's fields that are attributes: every value that is not nodes, the last of a field
/// given twice (VRML97 leaves that undefined; the resolver takes the last, and XML does not
/// allow an attribute twice). A Script's url leaves out the inline code that goes to CDATA.
fn attributes<'m>(node: &'m Node<'_>, code_in_cdata: bool) -> Vec<(&'m str, Cow<'m, str>)> {
    let mut out: Vec<(&str, Cow<'_, str>)> = Vec::new();
    for item in &node.items {
        let Item::Field(field) = item else { continue };
        let text = if code_in_cdata && field.name == "url" {
            match &field.value {
                Value::Strings(urls) if urls.len() > 1 => {
                    Some(Cow::Owned(mfstring(&urls[..urls.len() - 1])))
                }
                _ => None,
            }
        } else {
            attribute(&field.value)
        };
        let Some(text) = text else {
            out.retain(|(name, _)| *name != field.name);
            continue;
        };
        match out.iter_mut().find(|(name, _)| *name == field.name) {
            Some(slot) => slot.1 = text,
            None => out.push((&field.name, text)),
        }
    }
    out
}

/// The Script's inline code that goes to CDATA (19776-1 4.3.13: the CDATA content is the url
/// field's last entry): its url's last entry, when that is inline code. Code elsewhere in the
/// url stays in the attribute, so that the order of preference is kept.
fn script_code<'m>(node: &'m Node<'_>) -> Option<&'m str> {
    let url = node.items.iter().rev().find_map(|item| match item {
        Item::Field(f) if f.name == "url" => Some(&f.value),
        _ => None,
    })?;
    let last = match url {
        Value::Strings(urls) => urls.last()?,
        Value::String(url) => url,
        _ => return None,
    };
    names::is_inline_code(last).then_some(&**last)
}

/// `(nodeField, protoField)` for every IS of the node, Script declarations' included.
fn connections<'m>(node: &'m Node<'_>) -> Vec<(&'m str, &'m str)> {
    node.items
        .iter()
        .filter_map(|item| match item {
            Item::Is { field, target } => Some((&**field, &**target)),
            Item::Declaration(Declaration {
                name,
                init: Init::Is(target),
                ..
            }) => Some((&**name, &**target)),
            _ => None,
        })
        .collect()
}

/// The attribute text of a value that is not nodes (19776-1 clause 5).
fn attribute<'m>(value: &'m Value<'_>) -> Option<Cow<'m, str>> {
    Some(match value {
        Value::Bool(true) => Cow::Borrowed("true"),
        Value::Bool(false) => Cow::Borrowed("false"),
        Value::Bools(bools) => Cow::Owned(
            bools
                .iter()
                .map(|b| if *b { "true" } else { "false" })
                .collect::<Vec<_>>()
                .join(" "),
        ),
        Value::Numbers { text, .. } => Cow::Borrowed(&**text),
        Value::String(s) => Cow::Borrowed(&**s),
        Value::Strings(strings) => Cow::Owned(mfstring(strings)),
        Value::Verbatim(text) => verbatim(text),
        Value::Node(_) | Value::Nodes(_) => return None,
    })
}

/// A value of unknown type as an attribute: without its brackets; one string unquoted (an
/// SFString, most likely; X3D browsers read an unquoted MFString as one string too).
fn verbatim(text: &str) -> Cow<'_, str> {
    let text = text.trim();
    let inner = text
        .strip_prefix('[')
        .and_then(|t| t.strip_suffix(']'))
        .unwrap_or(text)
        .trim();
    let single = inner.len() >= 2
        && inner.starts_with('"')
        && inner.ends_with('"')
        && !inner[1..inner.len() - 1]
            .replace("\\\\", "")
            .replace("\\\"", "")
            .contains('"');
    if single {
        Cow::Owned(vrml_parser::write::unquote(inner))
    } else {
        Cow::Borrowed(inner)
    }
}

/// An MFString attribute: each string in double quotes, `"` and `\` escaped with a backslash
/// (19776-1 5.15); the XML escaping of the whole comes after.
fn mfstring(strings: &[Cow<'_, str>]) -> String {
    let mut out = String::new();
    for (i, s) in strings.iter().enumerate() {
        if i > 0 {
            out.push(' ');
        }
        vrml_parser::write::quote(&mut out, s);
    }
    out
}

/// Push attribute `name="text"`. Field values are most of a big file (a coordinate array is
/// one attribute of tens of megabytes), and nearly all need nothing done: such a value is
/// checked in one pass over its bytes and written as it is; any other goes through
/// [`xml_chars`] and the writer's escaping.
fn push_value(e: &mut BytesStart<'_>, name: &str, text: &str) {
    // Bytes that need neither escaping (`<>&'"`, tab, LF, CR and other C0 controls) nor
    // replacement (0xEF may start U+FFFE or U+FFFF).
    let plain = text
        .bytes()
        .all(|b| b >= 0x20 && !matches!(b, b'<' | b'>' | b'&' | b'\'' | b'"' | 0xEF));
    if plain {
        e.push_attribute(quick_xml::events::attributes::Attribute {
            key: quick_xml::name::QName(name),
            value: Cow::Borrowed(text),
        });
    } else {
        e.push_attribute((name, &*xml_chars(text)));
    }
}

/// Text XML 1.0 can hold (2.2 Char): C0 controls other than tab, LF and CR, and the
/// noncharacters U+FFFE and U+FFFF, become U+FFFD.
fn xml_chars(s: &str) -> Cow<'_, str> {
    let bad = |c: char| matches!(c, '\u{0}'..='\u{8}' | '\u{b}' | '\u{c}' | '\u{e}'..='\u{1f}' | '\u{fffe}' | '\u{ffff}');
    if s.chars().any(bad) {
        Cow::Owned(
            s.chars()
                .map(|c| if bad(c) { '\u{fffd}' } else { c })
                .collect(),
        )
    } else {
        Cow::Borrowed(s)
    }
}

/// A comment's text as an XML comment can hold it: no `--` and no `-` at the end (XML 1.0
/// 2.5), one space either side.
fn comment_text(text: &str) -> String {
    let text = xml_chars(text.trim());
    let mut out = String::with_capacity(text.len() + 2);
    out.push(' ');
    for c in text.chars() {
        if c == '-' && out.ends_with('-') {
            out.push(' ');
        }
        out.push(c);
    }
    out.push(' ');
    out
}

fn hoist_ref<'m, 'a>(node: &'m NodeRef<'a>, hoisted: &mut Hoisted<'m, 'a>) {
    if let NodeRef::Node(node) = node {
        hoist(node, hoisted);
    }
}

/// Collect the prototypes and ROUTEs written inside `node`'s body and the bodies below it.
fn hoist<'m, 'a>(node: &'m Node<'a>, hoisted: &mut Hoisted<'m, 'a>) {
    for item in &node.items {
        match item {
            Item::Statement(s @ Statement::Route(_)) => hoisted.after.push(s),
            Item::Statement(s) => hoisted.before.push(s),
            Item::Field(field) => {
                for child in field.value.nodes() {
                    hoist_ref(child, hoisted);
                }
            }
            Item::Declaration(Declaration {
                init: Init::Value(value),
                ..
            }) => {
                for child in value.nodes() {
                    hoist_ref(child, hoisted);
                }
            }
            _ => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_cannot_close_early() {
        assert_eq!(comment_text("a -- b"), " a - - b ");
        assert_eq!(comment_text("---"), " - - - ");
        assert_eq!(comment_text("end-"), " end- ");
        assert_eq!(comment_text(" plain "), " plain ");
    }

    #[test]
    fn mfstring_quoting() {
        let strings = [
            Cow::Borrowed(r#"a"b"#),
            Cow::Borrowed(r"c\d"),
            Cow::Borrowed("e&<f"),
        ];
        assert_eq!(mfstring(&strings), r#""a\"b" "c\\d" "e&<f""#);
    }

    #[test]
    fn control_characters_are_replaced() {
        assert_eq!(xml_chars("a\u{1}b\tc"), "a\u{fffd}b\tc");
        assert!(matches!(xml_chars("plain\n"), Cow::Borrowed(_)));
    }
}
