//! The syntax-tree front end: a VRML97 document into the X3D model, keeping what the file wrote:
//! DEF/USE, PROTO, EXTERNPROTO, IS, ROUTEs, number spelling, comments.
//!
//! VRML cannot be read without field types (A.1.2), and neither can it be written as X3D: an
//! MFString is quoted in XML where an SFString is not, TRUE is `true`, nodes go to child
//! elements. The types come from the built-in interfaces ([`vrml_runtime::nodes`]) and from the
//! document's own PROTO, EXTERNPROTO and Script declarations, looked up by scope as the
//! resolver does (4.8.4: a prototype body sees the prototypes declared before it outside; DEF
//! names are per body). Fields of unknown node types keep their values as written.

use crate::model::{
    Declaration, ExternProto, Field, Init, Item, Node, NodeKind, NodeRef, Proto, Route, Statement,
    Value, X3d, X3dStatement,
};
use crate::names;
use crate::profile::Needs;
use crate::text;
use crate::{Converted, Options};
use std::borrow::Cow;
use std::collections::{HashMap, HashSet};
use std::rc::Rc;
use vrml_parser as syntax;
use vrml_parser::{AccessKind, Code, FieldType, Severity, Token};
use vrml_runtime::nodes::{self, NodeInterface};
use vrml_runtime::{Diagnostic, Location, SourceId};

/// Convert `document` (see the crate docs).
pub(crate) fn convert<'s>(document: &syntax::Document<'s>, options: &Options) -> Converted<'s> {
    let mut c = Convert {
        comments: options.comments,
        frames: vec![Frame::default()],
        needs: Needs::default(),
        warnings: Vec::new(),
        warned_types: HashSet::new(),
        meta: Vec::new(),
        components: Vec::new(),
    };
    let mut statements = Vec::new();
    if options.comments
        && let Some(comment) = text::header_comment(document.header)
    {
        statements.push(Statement::Comment(Cow::Borrowed(comment)));
    }
    for statement in &document.statements {
        c.statement(statement, &mut statements);
    }
    c.comments_into(document.end, &mut statements, Statement::Comment);
    for (name, level) in std::mem::take(&mut c.components) {
        c.needs.add(&name, level);
    }
    let (profile, components) = c.needs.choose();
    Converted {
        x3d: X3d {
            profile,
            components,
            meta: c.meta,
            statements,
        },
        warnings: c.warnings,
    }
}

/// The members of a PROTO or EXTERNPROTO, for typing its instances' fields.
#[derive(Debug, Default)]
struct Interface<'s> {
    members: Vec<Member<'s>>,
    /// A PROTO written under another name (see [`names::prototype`]).
    renamed: bool,
}

#[derive(Debug)]
struct Member<'s> {
    access: AccessKind,
    /// `None` for a type VRML97 does not have (an X3D type such as SFDouble).
    ty: Option<FieldType>,
    name: &'s str,
    /// Connected by IS to a Script's url inside the body: its strings are Script urls.
    script_url: bool,
}

/// What a DEF name names, for USE in XML (the element repeats the node's type) and for ROUTE
/// field names (renamed by the node's type).
#[derive(Clone, Debug)]
struct Def<'s> {
    type_name: &'s str,
    kind: NodeKind,
    /// An instance of a renamed PROTO.
    renamed: bool,
    /// The SFInt32 eventIns (and exposedFields) its body declares (a Script's): a ROUTE from
    /// `LOD.level_changed` to one of them means X3D's SFInt32 event, whose name stays.
    int_inputs: Vec<&'s str>,
}

/// One scope: the file, or one prototype body (4.6.2, 4.8.4).
#[derive(Default)]
struct Frame<'s> {
    /// PROTOs and EXTERNPROTOs declared so far in this scope.
    types: Vec<(&'s str, Rc<Interface<'s>>)>,
    /// DEF names bound so far in this scope.
    defs: HashMap<&'s str, Def<'s>>,
    /// Interface members of the prototype being declared that a Script's url is IS-connected to.
    script_urls: Vec<&'s str>,
}

/// A node type as the converter knows it.
enum Type<'s> {
    Builtin(&'static NodeInterface),
    Proto(Rc<Interface<'s>>),
    Unknown,
}

struct Convert<'s> {
    /// Keep comments.
    comments: bool,
    frames: Vec<Frame<'s>>,
    needs: Needs,
    warnings: Vec<Diagnostic>,
    warned_types: HashSet<String>,
    meta: Vec<(Cow<'s, str>, Cow<'s, str>)>,
    components: Vec<(String, u8)>,
}

impl<'s> Convert<'s> {
    fn warn(&mut self, code: Code, token: &Token<'_>, message: String) {
        self.warnings.push(Diagnostic {
            severity: Severity::Warning,
            code,
            message,
            location: Location {
                source: SourceId(0),
                span: token.span(),
            },
            labels: Vec::new(),
        });
    }

    /// Push the comments of `trivia` as `make(comment)`.
    fn comments_into<T>(&self, trivia: &'s str, out: &mut Vec<T>, make: fn(Cow<'s, str>) -> T) {
        if self.comments && trivia.contains('#') {
            out.extend(text::comments(trivia).map(|c| make(Cow::Borrowed(c))));
        }
    }

    fn frame(&mut self) -> &mut Frame<'s> {
        self.frames
            .last_mut()
            .expect("the file's frame is never popped")
    }

    fn lookup(&self, type_name: &str) -> Type<'s> {
        for frame in self.frames.iter().rev() {
            if let Some((_, iface)) = frame.types.iter().rev().find(|(n, _)| *n == type_name) {
                return Type::Proto(iface.clone());
            }
        }
        match nodes::builtin(type_name) {
            Some(iface) => Type::Builtin(iface),
            None => Type::Unknown,
        }
    }

    fn statement(&mut self, statement: &syntax::Statement<'s>, out: &mut Vec<Statement<'s>>) {
        match statement {
            syntax::Statement::Node(node) => {
                let mut comments = Vec::new();
                let node = self.node_statement(node, &mut comments);
                out.extend(comments.into_iter().map(Statement::Comment));
                out.push(Statement::Node(node));
            }
            syntax::Statement::Proto(proto) => {
                self.comments_into(proto.keyword.pre, out, Statement::Comment);
                let proto = self.proto(proto);
                out.push(Statement::Proto(Box::new(proto)));
            }
            syntax::Statement::ExternProto(extern_proto) => {
                self.comments_into(extern_proto.keyword.pre, out, Statement::Comment);
                let extern_proto = self.extern_proto(extern_proto);
                out.push(Statement::ExternProto(Box::new(extern_proto)));
            }
            syntax::Statement::Route(route) => {
                self.comments_into(route.keyword.pre, out, Statement::Comment);
                out.push(Statement::Route(self.route(route)));
            }
            syntax::Statement::X3d(x3d) => {
                self.comments_into(x3d.keyword.pre, out, Statement::Comment);
                self.x3d_statement(x3d, out);
            }
        }
    }

    /// PROFILE, COMPONENT, META, UNIT, IMPORT, EXPORT written under a VRML97 header.
    fn x3d_statement(&mut self, x3d: &syntax::X3dStatement<'s>, out: &mut Vec<Statement<'s>>) {
        let words: Vec<&'s str> = x3d.tokens.iter().map(|t| t.text).collect();
        match x3d.keyword.text {
            // The converter declares the profile the scene needs (see `profile`).
            "PROFILE" => {}
            "COMPONENT" => {
                let joined = words.concat();
                let parsed = joined
                    .split_once(':')
                    .and_then(|(name, level)| Some((name.to_string(), level.parse().ok()?)));
                match parsed {
                    Some(component) => self.components.push(component),
                    None => self.warn(
                        Code::X3d,
                        &x3d.keyword,
                        format!("COMPONENT `{joined}` is not `name:level`: left out"),
                    ),
                }
            }
            "META" => {
                if let [name, content] = words[..] {
                    self.meta.push((unquote(name), unquote(content)));
                }
            }
            keyword => out.push(Statement::X3d(X3dStatement {
                keyword: Cow::Borrowed(keyword),
                words: words.into_iter().map(Cow::Borrowed).collect(),
            })),
        }
    }

    fn route(&mut self, route: &syntax::Route<'s>) -> Route<'s> {
        let rename = |c: &Self, node: &str, field: &'s str| -> &'s str {
            match c.frames.last().and_then(|f| f.defs.get(node)) {
                Some(def) if def.kind == NodeKind::Builtin => names::field(def.type_name, field),
                _ => field,
            }
        };
        // X3D's SFInt32 `LOD.level_changed` (what the resolver reads with `allow_x3d`) keeps its
        // name; VRML97's MFNode one becomes `children_changed`.
        let defs = self.frames.last().map(|f| &f.defs);
        let x3d_level = route.from_field.text == "level_changed"
            && defs
                .and_then(|d| d.get(route.from_node.text))
                .is_some_and(|d| d.type_name == "LOD")
            && defs
                .and_then(|d| d.get(route.to_node.text))
                .is_some_and(|d| d.int_inputs.contains(&route.to_field.text));
        let from_field = if x3d_level {
            route.from_field.text
        } else {
            rename(self, route.from_node.text, route.from_field.text)
        };
        Route {
            from_node: Cow::Borrowed(route.from_node.text),
            from_field: Cow::Borrowed(from_field),
            to_node: Cow::Borrowed(route.to_node.text),
            to_field: Cow::Borrowed(rename(self, route.to_node.text, route.to_field.text)),
        }
    }

    fn proto(&mut self, proto: &syntax::Proto<'s>) -> Proto<'s> {
        self.needs.add("Core", 2);
        let mut interface = Vec::new();
        let mut members = Vec::new();
        for decl in &proto.interface {
            members.push(member(decl));
            interface.push(self.declaration(decl, true));
        }
        self.frames.push(Frame::default());
        let mut body = Vec::new();
        for statement in &proto.body {
            self.statement(statement, &mut body);
        }
        let frame = self.frames.pop().expect("pushed above");
        for name in frame.script_urls {
            if let Some(m) = members.iter_mut().find(|m| m.name == name) {
                m.script_url = true;
            }
            if let Some(d) = interface.iter_mut().find(|d| d.name == name)
                && let Init::Value(value) = &mut d.init
            {
                script_urls(value);
            }
        }
        let name = self.prototype_name(&proto.name);
        let renamed = matches!(name, Cow::Owned(_));
        let iface = Rc::new(Interface { members, renamed });
        self.frame().types.push((proto.name.text, iface));
        Proto {
            name,
            interface,
            body,
        }
    }

    fn extern_proto(&mut self, extern_proto: &syntax::ExternProto<'s>) -> ExternProto<'s> {
        self.needs.add("Core", 2);
        let interface = extern_proto
            .interface
            .iter()
            .map(|d| self.declaration(d, true))
            .collect();
        let members = extern_proto.interface.iter().map(member).collect();
        let mut ignored = Vec::new();
        let urls = match self.value(Some(FieldType::MFString), &extern_proto.urls, &mut ignored) {
            Value::Strings(urls) => urls,
            _ => Vec::new(),
        };
        self.frame().types.push((
            extern_proto.name.text,
            Rc::new(Interface {
                members,
                renamed: false,
            }),
        ));
        // Not renamed: when its URL cannot be read, browsers (Castle) take the built-in node of
        // that name, which is how VRML97 files stand in for X3D nodes (white_dune's).
        ExternProto {
            name: Cow::Borrowed(extern_proto.name.text),
            interface,
            urls,
        }
    }

    /// An interface declaration (PROTO, EXTERNPROTO: `interface`; Script).
    fn declaration(&mut self, decl: &syntax::Declaration<'s>, interface: bool) -> Declaration<'s> {
        let mut comments = Vec::new();
        for t in [&decl.access_token, &decl.type_token, &decl.name] {
            self.comments_into(t.pre, &mut comments, |c| c);
        }
        let init = match &decl.init {
            syntax::DeclarationInit::None => Init::None,
            syntax::DeclarationInit::Is { target, .. } => Init::Is(Cow::Borrowed(target.text)),
            syntax::DeclarationInit::Value(value) => {
                // 4.6.2 does not say where a DEF in a PROTO interface default is visible;
                // like the resolver, only inside that default (digest A11). A Script's field
                // is in the scope of its node.
                let outer = interface.then(|| std::mem::take(&mut self.frame().defs));
                let mut inner = Vec::new();
                let value = self.value(Some(decl.field_type), value, &mut inner);
                if let Some(defs) = outer {
                    self.frame().defs = defs;
                }
                comments.extend(inner);
                Init::Value(value)
            }
        };
        Declaration {
            comments,
            access: decl.access.into(),
            type_name: Cow::Borrowed(decl.type_token.text),
            name: Cow::Borrowed(decl.name.text),
            init,
        }
    }

    /// A node statement; comments written around its head go to `comments`.
    fn node_statement(
        &mut self,
        statement: &syntax::NodeStatement<'s>,
        comments: &mut Vec<Cow<'s, str>>,
    ) -> NodeRef<'s> {
        match statement {
            syntax::NodeStatement::Use { use_, name } => {
                self.comments_into(use_.pre, comments, |c| c);
                self.comments_into(name.pre, comments, |c| c);
                let def = self
                    .frames
                    .last()
                    .and_then(|f| f.defs.get(name.text))
                    .cloned();
                let def = def.unwrap_or_else(|| {
                    let message = format!("USE `{}` names no DEF before it", name.text);
                    self.warn(Code::UndefinedName, name, message);
                    Def {
                        type_name: "Group",
                        kind: NodeKind::Builtin,
                        renamed: false,
                        int_inputs: Vec::new(),
                    }
                });
                NodeRef::Use {
                    name: Cow::Borrowed(name.text),
                    type_name: match def.renamed {
                        true => names::prototype(def.type_name),
                        false => Cow::Borrowed(def.type_name),
                    },
                    kind: def.kind,
                }
            }
            syntax::NodeStatement::Def { def, name, node } => {
                self.comments_into(def.pre, comments, |c| c);
                self.comments_into(name.pre, comments, |c| c);
                // 4.6.2: the name is in scope inside its own node already.
                let kind = self.kind(node.type_name());
                let int_inputs = node
                    .body
                    .iter()
                    .filter_map(|e| match e {
                        syntax::BodyElement::Declaration(d)
                            if d.field_type == FieldType::SFInt32
                                && matches!(
                                    d.access,
                                    AccessKind::EventIn | AccessKind::ExposedField
                                ) =>
                        {
                            Some(d.name.text)
                        }
                        _ => None,
                    })
                    .collect();
                let renamed = self.renamed(node.type_name());
                self.frame().defs.insert(
                    name.text,
                    Def {
                        type_name: node.type_name(),
                        kind,
                        renamed,
                        int_inputs,
                    },
                );
                let node = stacker::maybe_grow(64 * 1024, 1024 * 1024, || {
                    self.node(node, Some(name.text), comments)
                });
                NodeRef::Node(Box::new(node))
            }
            syntax::NodeStatement::Node(node) => {
                let node =
                    stacker::maybe_grow(64 * 1024, 1024 * 1024, || self.node(node, None, comments));
                NodeRef::Node(Box::new(node))
            }
        }
    }

    /// Whether `type_name` is a PROTO written under another name.
    fn renamed(&self, type_name: &str) -> bool {
        matches!(self.lookup(type_name), Type::Proto(iface) if iface.renamed)
    }

    fn kind(&self, type_name: &str) -> NodeKind {
        match self.lookup(type_name) {
            Type::Proto(_) => NodeKind::ProtoInstance,
            Type::Builtin(_) if type_name == "Script" => NodeKind::Script,
            Type::Builtin(_) => NodeKind::Builtin,
            Type::Unknown => NodeKind::Unknown,
        }
    }

    fn node(
        &mut self,
        node: &syntax::Node<'s>,
        def: Option<&'s str>,
        comments: &mut Vec<Cow<'s, str>>,
    ) -> Node<'s> {
        self.comments_into(node.type_name.pre, comments, |c| c);
        self.comments_into(node.open.pre, comments, |c| c);
        let type_name = node.type_name();
        let ty = self.lookup(type_name);
        let kind = self.kind(type_name);
        match &ty {
            Type::Builtin(iface) => self.needs.node(iface.name),
            Type::Proto(_) => {}
            Type::Unknown => self.unknown_type(&node.type_name),
        }
        // A Script's declarations type its fields wherever they stand in the body.
        let declared: Vec<(&'s str, Option<FieldType>)> = node
            .body
            .iter()
            .filter_map(|e| match e {
                syntax::BodyElement::Declaration(d) => Some((d.name.text, Some(d.field_type))),
                _ => None,
            })
            .collect();
        let mut items = Vec::new();
        let mut given = Vec::new();
        for element in &node.body {
            self.body_element(element, type_name, &ty, &declared, &mut items, &mut given);
        }
        self.comments_into(node.close.pre, &mut items, Item::Comment);
        if let Type::Builtin(_) = ty {
            for (field, default) in names::vrml97_defaults(type_name) {
                if !given.contains(field) {
                    items.push(Item::Field(Field {
                        name: Cow::Borrowed(field),
                        value: Value::Strings(default.iter().map(|s| Cow::Borrowed(*s)).collect()),
                    }));
                }
            }
        }
        Node {
            type_name: match &ty {
                Type::Proto(iface) if iface.renamed => names::prototype(type_name),
                _ => Cow::Borrowed(type_name),
            },
            kind,
            def: def.map(Cow::Borrowed),
            items,
        }
    }

    /// The name a prototype is written under ([`names::prototype`]), with a warning when it is
    /// not its own.
    fn prototype_name(&mut self, name: &Token<'s>) -> Cow<'s, str> {
        let written = names::prototype(name.text);
        if let Cow::Owned(new) = &written {
            let message = format!(
                "`{}` is an X3D built-in node, which a prototype cannot replace in X3D: written as `{new}`, with its instances",
                name.text
            );
            self.warn(Code::X3d, name, message);
        }
        written
    }

    fn unknown_type(&mut self, type_name: &Token<'_>) {
        if !self.warned_types.insert(type_name.text.to_string()) {
            return;
        }
        let message = match type_name.text {
            "FractMountain" | "TriangleGrid" => format!(
                "`{}` is a wrl native node that X3D browsers do not know: it is written as it is; \
                 convert with --expand to write its generated geometry",
                type_name.text
            ),
            name => format!(
                "`{name}` is neither a VRML97 node type nor declared: it is written as it is, \
                 its field values as written"
            ),
        };
        self.warn(Code::UnknownNode, type_name, message);
    }

    fn body_element(
        &mut self,
        element: &syntax::BodyElement<'s>,
        type_name: &'s str,
        ty: &Type<'s>,
        declared: &[(&'s str, Option<FieldType>)],
        items: &mut Vec<Item<'s>>,
        given: &mut Vec<&'s str>,
    ) {
        match element {
            syntax::BodyElement::Field { name, value } => {
                self.comments_into(name.pre, items, Item::Comment);
                let (field_type, script_url) = field_type(ty, type_name, declared, name.text);
                let x3d_name = match ty {
                    Type::Builtin(_) => names::field(type_name, name.text),
                    _ => name.text,
                };
                if let Some((component, level)) =
                    crate::profile::field_component(type_name, name.text)
                    && matches!(ty, Type::Builtin(_))
                {
                    self.needs.add(component, level);
                }
                let mut comments = Vec::new();
                let mut value = self.value(field_type, value, &mut comments);
                let script_url = script_url
                    || (type_name == "Script"
                        && matches!(ty, Type::Builtin(_))
                        && name.text == "url");
                if script_url {
                    script_urls(&mut value);
                }
                items.extend(comments.into_iter().map(Item::Comment));
                given.push(name.text);
                items.push(Item::Field(Field {
                    name: Cow::Borrowed(x3d_name),
                    value,
                }));
            }
            syntax::BodyElement::Is { name, target, .. } => {
                self.comments_into(name.pre, items, Item::Comment);
                if type_name == "Script" && name.text == "url" {
                    self.frame().script_urls.push(target.text);
                }
                let field = match ty {
                    Type::Builtin(_) => names::field(type_name, name.text),
                    _ => name.text,
                };
                items.push(Item::Is {
                    field: Cow::Borrowed(field),
                    target: Cow::Borrowed(target.text),
                });
            }
            syntax::BodyElement::Declaration(decl) => {
                let decl = self.declaration(decl, false);
                items.push(Item::Declaration(decl));
            }
            syntax::BodyElement::Route(route) => {
                self.comments_into(route.keyword.pre, items, Item::Comment);
                items.push(Item::Statement(Statement::Route(self.route(route))));
            }
            syntax::BodyElement::Proto(proto) => {
                self.comments_into(proto.keyword.pre, items, Item::Comment);
                let proto = self.proto(proto);
                items.push(Item::Statement(Statement::Proto(Box::new(proto))));
            }
            syntax::BodyElement::ExternProto(extern_proto) => {
                self.comments_into(extern_proto.keyword.pre, items, Item::Comment);
                let extern_proto = self.extern_proto(extern_proto);
                items.push(Item::Statement(Statement::ExternProto(Box::new(
                    extern_proto,
                ))));
            }
        }
    }

    /// A field value of type `ty` (`None`: not known, kept as written). Comments inside it go
    /// to `comments`.
    fn value(
        &mut self,
        ty: Option<FieldType>,
        value: &syntax::Value<'s>,
        comments: &mut Vec<Cow<'s, str>>,
    ) -> Value<'s> {
        use syntax::Value as V;
        let Some(ty) = ty else {
            return self.untyped(value, comments);
        };
        let typed = match (ty, value) {
            (FieldType::SFBool, V::Bool(t)) => Some(Value::Bool(t.text == "TRUE")),
            (FieldType::SFString, V::String(t)) => Some(Value::String(unquote(t.text))),
            (FieldType::MFString, V::String(t)) => Some(Value::Strings(vec![unquote(t.text)])),
            (FieldType::MFString, V::List(list)) => {
                let strings: Option<Vec<_>> = list
                    .items
                    .iter()
                    .map(|item| match item {
                        V::String(t) => {
                            self.comments_into(t.pre, comments, |c| c);
                            Some(unquote(t.text))
                        }
                        _ => None,
                    })
                    .collect();
                self.list_comments(list, comments);
                strings.map(Value::Strings)
            }
            (FieldType::SFNode, V::Null(_)) => Some(Value::Node(None)),
            (FieldType::SFNode, V::Node(statement)) => {
                Some(Value::Node(Some(self.node_statement(statement, comments))))
            }
            (FieldType::MFNode, V::Null(_)) => Some(Value::Nodes(Vec::new())),
            (FieldType::MFBool, V::Bool(t)) => Some(Value::Bools(vec![t.text == "TRUE"])),
            (FieldType::MFBool, V::List(list)) => {
                let bools: Option<Vec<bool>> = list
                    .items
                    .iter()
                    .map(|item| match item {
                        V::Bool(t) => Some(t.text == "TRUE"),
                        _ => None,
                    })
                    .collect();
                self.list_comments(list, comments);
                bools.map(Value::Bools)
            }
            (FieldType::MFNode, V::Node(statement)) => {
                Some(Value::Nodes(vec![self.node_statement(statement, comments)]))
            }
            (FieldType::MFNode, V::List(list)) => {
                let mut nodes = Vec::with_capacity(list.items.len());
                let mut ok = true;
                for item in &list.items {
                    match item {
                        V::Node(statement) => nodes.push(self.node_statement(statement, comments)),
                        // X3D-era writers put NULL in MFNode lists (read with `allow_x3d`); a
                        // list of nodes holds nodes only, so it is left out, as the resolver
                        // leaves it out.
                        V::Null(t) => {
                            let message = "NULL in an MFNode list: left out".to_string();
                            self.warn(Code::BadValue, t, message);
                        }
                        _ => ok = false,
                    }
                }
                self.list_comments(list, comments);
                ok.then_some(Value::Nodes(nodes))
            }
            (ty, V::Numbers(_) | V::List(_)) if is_numeric(ty) => self.numbers(ty, value, comments),
            _ => None,
        };
        typed.unwrap_or_else(|| {
            let first = value.first();
            let message = format!("this value is not a valid {ty}: written as it is");
            self.warn(Code::BadValue, first, message);
            self.untyped(value, comments)
        })
    }

    /// The comments before a list's items and its `]`.
    fn list_comments(&self, list: &syntax::List<'s>, comments: &mut Vec<Cow<'s, str>>) {
        self.comments_into(list.open.pre, comments, |c| c);
        self.comments_into(list.close.pre, comments, |c| c);
    }

    /// A numeric value: one number run, or a list of them.
    fn numbers(
        &mut self,
        ty: FieldType,
        value: &syntax::Value<'s>,
        comments: &mut Vec<Cow<'s, str>>,
    ) -> Option<Value<'s>> {
        let arity = arity(ty);
        let decimal = matches!(ty, FieldType::SFInt32 | FieldType::MFInt32);
        let mut found = Vec::new();
        let text = match value {
            syntax::Value::Numbers(t) => {
                self.comments_into(t.pre, comments, |c| c);
                text::numbers(t.text, arity, ty.is_mf(), decimal, &mut found)
            }
            syntax::Value::List(list) if ty.is_mf() => {
                self.list_comments(list, comments);
                let mut runs = Vec::new();
                for item in &list.items {
                    match item {
                        syntax::Value::Numbers(t) => {
                            self.comments_into(t.pre, comments, |c| c);
                            runs.push(t.text);
                        }
                        _ => return None,
                    }
                }
                match runs[..] {
                    [] => Cow::Borrowed(""),
                    [run] => text::numbers(run, arity, true, decimal, &mut found),
                    _ => {
                        let joined = runs.join(" ");
                        let mut inner = Vec::new();
                        let text = text::numbers(&joined, arity, true, decimal, &mut inner);
                        found.extend(runs.iter().flat_map(|r| text::comments(r)));
                        Cow::Owned(text.into_owned())
                    }
                }
            }
            _ => return None,
        };
        if self.comments {
            comments.extend(found.into_iter().map(Cow::Borrowed));
        }
        Some(Value::Numbers {
            text,
            mf: ty.is_mf(),
        })
    }

    /// A value whose type is not known: its kind is read off the syntax.
    fn untyped(
        &mut self,
        value: &syntax::Value<'s>,
        comments: &mut Vec<Cow<'s, str>>,
    ) -> Value<'s> {
        use syntax::Value as V;
        let mut found = Vec::new();
        let value = match value {
            V::Numbers(t) => Value::Numbers {
                text: text::numbers(t.text, 1, false, false, &mut found),
                mf: false,
            },
            V::String(t) => Value::String(unquote(t.text)),
            V::Bool(t) => Value::Bool(t.text == "TRUE"),
            V::Null(_) => Value::Node(None),
            V::Node(statement) => Value::Node(Some(self.node_statement(statement, comments))),
            V::Word(t) => Value::Verbatim(Cow::Borrowed(t.text)),
            V::List(list) => {
                self.list_comments(list, comments);
                let all = |f: fn(&V<'_>) -> bool| list.items.iter().all(f);
                if list.items.is_empty() {
                    Value::Numbers {
                        text: Cow::Borrowed(""),
                        mf: true,
                    }
                } else if all(|v| matches!(v, V::Node(_))) {
                    let mut nodes = Vec::with_capacity(list.items.len());
                    for item in &list.items {
                        if let V::Node(statement) = item {
                            nodes.push(self.node_statement(statement, comments));
                        }
                    }
                    Value::Nodes(nodes)
                } else if all(|v| matches!(v, V::String(_))) {
                    Value::Strings(
                        list.items
                            .iter()
                            .filter_map(|v| match v {
                                V::String(t) => Some(unquote(t.text)),
                                _ => None,
                            })
                            .collect(),
                    )
                } else if all(|v| matches!(v, V::Numbers(_))) {
                    let runs: Vec<&str> = list.items.iter().map(|v| v.first().text).collect();
                    let joined = runs.join(" ");
                    let text = text::numbers(&joined, 1, true, false, &mut Vec::new()).into_owned();
                    found.extend(runs.iter().flat_map(|r| text::comments(r)));
                    Value::Numbers {
                        text: Cow::Owned(text),
                        mf: true,
                    }
                } else {
                    Value::Verbatim(Cow::Owned(verbatim(value)))
                }
            }
        };
        if self.comments {
            comments.extend(found.into_iter().map(Cow::Borrowed));
        }
        value
    }
}

/// The interface member a declaration makes.
fn member<'s>(decl: &syntax::Declaration<'s>) -> Member<'s> {
    Member {
        access: decl.access,
        ty: Some(decl.field_type),
        name: decl.name.text,
        script_url: false,
    }
}

/// The type of field `name` of a node of type `ty` with Script declarations `declared`, and
/// whether its strings are Script urls (an instance's field IS-connected to one).
fn field_type(
    ty: &Type<'_>,
    type_name: &str,
    declared: &[(&str, Option<FieldType>)],
    name: &str,
) -> (Option<FieldType>, bool) {
    match ty {
        Type::Builtin(iface) => match iface.field(name) {
            Some(m) => (Some(m.ty), false),
            None if iface.name == "Script" => (
                declared
                    .iter()
                    .find(|(n, _)| *n == name)
                    .and_then(|(_, t)| *t),
                false,
            ),
            None => (None, false),
        },
        Type::Proto(iface) => match iface
            .members
            .iter()
            .find(|m| m.name == name && m.access.has_value())
        {
            Some(m) => (m.ty, m.script_url),
            None => (None, false),
        },
        // Not VRML97, but maybe an X3D node whose values X3D readers type (an MFString
        // must then be quoted in XML).
        Type::Unknown => (names::x3d_field_type(type_name, name), false),
    }
}

fn is_numeric(ty: FieldType) -> bool {
    !matches!(
        ty,
        FieldType::SFBool
            | FieldType::MFBool
            | FieldType::SFString
            | FieldType::MFString
            | FieldType::SFNode
            | FieldType::MFNode
    )
}

/// Numbers per element of a numeric type.
fn arity(ty: FieldType) -> usize {
    match ty {
        FieldType::SFVec2f | FieldType::MFVec2f => 2,
        FieldType::SFColor | FieldType::MFColor | FieldType::SFVec3f | FieldType::MFVec3f => 3,
        FieldType::SFRotation | FieldType::MFRotation => 4,
        // X3D types (`allow_x3d`); an MFImage's elements vary, so no commas inside it.
        ty if ty.is_x3d() => ty.x3d_arity().max(1),
        _ => 1,
    }
}

/// Rename the protocol of inline code in Script urls (`javascript:` to `ecmascript:`).
fn script_urls(value: &mut Value<'_>) {
    let urls: &mut [Cow<'_, str>] = match value {
        Value::Strings(urls) => urls,
        Value::String(url) => std::slice::from_mut(url),
        _ => return,
    };
    for url in urls {
        if let Some(renamed) = names::script_url(url) {
            *url = Cow::Owned(renamed);
        }
    }
}

/// The text of a string token without its quotes and escapes (5.9); borrowed when it has no
/// backslash.
fn unquote(token: &str) -> Cow<'_, str> {
    let inner = token
        .strip_prefix('"')
        .and_then(|t| t.strip_suffix('"'))
        .unwrap_or(token);
    if inner.contains('\\') {
        Cow::Owned(vrml_parser::write::unquote(token))
    } else {
        Cow::Borrowed(inner)
    }
}

/// A value of mixed kinds as written, comments and line breaks turned into single spaces.
fn verbatim(value: &syntax::Value<'_>) -> String {
    let mut out = String::new();
    let mut push = |text: &str| {
        if !out.is_empty() {
            out.push(' ');
        }
        out.push_str(text);
    };
    if let syntax::Value::List(list) = value {
        push("[");
        for item in &list.items {
            match item {
                syntax::Value::Numbers(t) => {
                    push(&text::numbers(t.text, 1, false, false, &mut Vec::new()))
                }
                other => push(other.first().text),
            }
        }
        push("]");
    } else {
        push(value.first().text);
    }
    out
}
