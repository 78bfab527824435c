//! EXTERNPROTO (4.9): the implementation is loaded on first use through the [`crate::Loader`],
//! URL by URL (4.5.2), and checked against the declared interface. What cannot be loaded stays
//! in the scene, declaration and instances, with a warning naming every URL tried.

use super::proto::{ProtoDef, TypeDef};
use super::{Binding, Resolver, Scope};
use crate::error::Source;
use crate::load::split_fragment;
use crate::native::wiring::{NativeKind, native_urn};
use crate::scene::{Declaration, ExternProtoDecl, Node, NodeKind, SourceId};
use std::borrow::Cow;
use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;
use vrml_parser::Code;
use vrml_parser::{self as syntax, AccessKind, FieldType, Span, Statement, Token, Value};

/// The end of the reason given for a URL whose file is being read already.
const CYCLE: &str = ": EXTERNPROTO files that load each other (a cycle)";

/// An EXTERNPROTO declaration and what became of it.
pub(crate) struct ExternDef<'a> {
    pub name: &'a str,
    pub name_span: Span,
    pub interface: Vec<(AccessKind, FieldType, &'a str)>,
    pub urls: Vec<String>,
    pub source: SourceId,
    pub location: Rc<str>,
    pub extern_depth: usize,
    pub state: RefCell<State<'a>>,
}

#[derive(Clone)]
pub(crate) enum State<'a> {
    /// Not needed yet: loading waits for the first instance.
    Unresolved,
    Loaded(Rc<ProtoDef<'a>>),
    Native(NativeKind),
    /// Could not be loaded: index into `Scene::extern_protos`.
    Unloaded(usize),
}

impl<'a> Resolver<'a, '_> {
    /// `EXTERNPROTO Name [ interface ] urls`.
    pub fn define_externproto(
        &mut self,
        e: &'a syntax::ExternProto<'a>,
        scope: &mut Scope<'a, '_>,
    ) {
        let mut interface = Vec::new();
        for d in &e.interface {
            self.x3d_declaration(d, scope);
            interface.push((d.access, d.field_type, d.name.text));
        }
        let urls = urls(&e.urls);
        if urls.is_empty() {
            self.warn(
                Code::ExternProtoUnloaded,
                scope.at(e.name.span()),
                format!("EXTERNPROTO `{}` has no URL", e.name.text),
            );
        }
        let native = self
            .options
            .natives
            .then(|| urls.iter().find_map(|u| native_urn(u)))
            .flatten();
        let state = match native.or_else(|| {
            crate::native::wiring::native_kind(e.name.text).filter(|_| self.options.natives)
        }) {
            Some(kind) => State::Native(kind),
            None => State::Unresolved,
        };
        let def = ExternDef {
            name: e.name.text,
            name_span: e.name.span(),
            interface,
            urls,
            source: scope.source,
            // Relative URLs are resolved against the file the declaration is written in. For a
            // declaration inside a PROTO body, 4.5.3 says the file that instantiates the PROTO;
            // the defining file is what library authors expect and what browsers do, so that is
            // what this resolver does.
            location: scope.location.clone(),
            extern_depth: scope.extern_depth,
            state: RefCell::new(state),
        };
        self.types.push(e.name.text, TypeDef::Extern(Rc::new(def)));
    }

    /// An instance of an EXTERNPROTO: of its implementation once loaded, else kept as it is.
    pub fn extern_instance(
        &mut self,
        def: &Rc<ExternDef<'a>>,
        node: &'a syntax::Node<'a>,
        name: Option<&Token<'a>>,
        scope: &mut Scope<'a, '_>,
    ) -> Option<Binding<'a>> {
        let state = self.load_externproto(def);
        match state {
            State::Loaded(proto) => self.instance(&proto, node, name, scope),
            State::Native(kind) => self.native(kind, None, node, name, scope),
            State::Unloaded(index) => self.unloaded_instance(def, index, node, name, scope),
            State::Unresolved => None,
        }
    }

    fn load_externproto(&mut self, def: &ExternDef<'a>) -> State<'a> {
        let state = def.state.borrow().clone();
        if !matches!(state, State::Unresolved) {
            return state;
        }
        let mut tried = Vec::new();
        let mut found = None;
        for url in &def.urls {
            match self.try_url(def, url) {
                Ok(proto) => {
                    found = Some(proto);
                    break;
                }
                Err(reason) => tried.push(format!("`{url}`: {reason}")),
            }
        }
        let state = match found {
            Some(proto) => State::Loaded(proto),
            None => {
                let at = crate::Location {
                    source: def.source,
                    span: def.name_span,
                };
                let tried = if tried.is_empty() {
                    "no URL".to_string()
                } else {
                    tried.join("; ")
                };
                if tried.contains(CYCLE) {
                    // Files whose PROTOs instantiate each other: a recursive PROTO (4.8.3).
                    self.error(Code::ProtoRecursive, at, format!("EXTERNPROTO `{}` leads back to itself (tried {tried}): recursive PROTOs are illegal (4.8.3)", def.name));
                } else {
                    self.warn(Code::ExternProtoUnloaded,
                        at,
                        format!("EXTERNPROTO `{}` could not be loaded (tried {tried}); it and its instances are kept unexpanded", def.name),
                    );
                }
                self.scene.extern_protos.push(ExternProtoDecl {
                    name: def.name.to_string(),
                    interface: def
                        .interface
                        .iter()
                        .map(|&(access, ty, name)| Declaration {
                            access,
                            ty,
                            name: name.to_string(),
                        })
                        .collect(),
                    urls: def.urls.clone(),
                    location: Some(at),
                });
                State::Unloaded(self.scene.extern_protos.len() - 1)
            }
        };
        *def.state.borrow_mut() = state.clone();
        state
    }

    /// Load one URL and find its PROTO; `Err` says why not.
    fn try_url(&mut self, def: &ExternDef<'a>, url: &str) -> Result<Rc<ProtoDef<'a>>, String> {
        let (path, fragment) = split_fragment(url);
        let loader = self
            .options
            .loader
            .ok_or("no loader was given (Options::loader)")?;
        if def.extern_depth + 1 > self.options.max_externproto_depth {
            return Err(format!(
                "EXTERNPROTO files nested deeper than {} (Options::max_externproto_depth)",
                self.options.max_externproto_depth
            ));
        }
        // `#Name` alone names a PROTO of the same file.
        let location = if path.is_empty() && def.source.0 > 0 {
            self.sources[def.source.0 as usize - 1].name.clone()
        } else {
            let loaded = loader
                .load(&def.location, path)
                .map_err(|e| e.to_string())?;
            let location = loaded.location.clone();
            if !self.libraries.contains_key(&location) && !self.reading.contains(&location) {
                self.reading.push(location.clone());
                let depth = def.extern_depth + 1;
                let read = self.in_scene_arena(|r| r.read_library(loaded, depth));
                self.reading.pop();
                read?;
            }
            location
        };
        // The PROTO: the one named by the fragment, else the first (4.9.2). A file still being
        // read offers the PROTOs it has defined so far (a file may use its own PROTOs through
        // EXTERNPROTO); one it has not reached yet means the files load each other: a cycle.
        let protos = self
            .libraries
            .get(&location)
            .map(Vec::as_slice)
            .unwrap_or_default();
        let proto = match fragment {
            Some(f) => protos.iter().find(|p| p.name == f).cloned(),
            None => protos.first().cloned(),
        };
        if proto.is_none() && self.reading.contains(&location) {
            return Err(format!("{location} is still being read{CYCLE}"));
        }
        let proto = proto.ok_or_else(|| match fragment {
            Some(f) => format!("{location} has no PROTO `{f}`"),
            None => format!("{location} has no PROTO"),
        })?;
        // Every declared member must exist in the implementation with the same name and type
        // (4.9), and, more safely than the spec asks, an access kind the PROTO's provides (A12):
        // the same, or a field or event of an exposedField (which is a field with its two
        // events, 4.7), which files write (white_dune's CubeTexture: `field SFBool repeatS`
        // for the PROTO's exposedField) and view3dscene accepts. That one is warned about.
        let mut narrowed = Vec::new();
        for &(access, ty, name) in &def.interface {
            match proto.interface.iter().find(|m| m.name == name) {
                None => {
                    return Err(format!(
                        "PROTO `{}` in {location} has no member `{name}`",
                        proto.name
                    ));
                }
                Some(m)
                    if m.ty != ty
                        || !(m.access == access || m.access == AccessKind::ExposedField) =>
                {
                    return Err(format!(
                        "`{name}` is {access} {ty} in the EXTERNPROTO but {} {} in PROTO `{}` of {location}",
                        m.access, m.ty, proto.name
                    ));
                }
                Some(m) if m.access != access => narrowed.push((access, name)),
                Some(_) => {}
            }
        }
        for (access, name) in narrowed {
            let at = crate::Location {
                source: def.source,
                span: def.name_span,
            };
            self.warn(
                Code::ExternProtoAccess,
                at,
                format!("`{name}` is {access} in EXTERNPROTO `{}` and an exposedField in PROTO `{}` of {location}: compatible, used as {access}", def.name, proto.name),
            );
        }
        Ok(proto)
    }

    /// Read a loaded file as a PROTO library: its top-level PROTOs in order, each seeing the
    /// PROTOs, EXTERNPROTOs and DEFs before it in that file, as when the file is read alone.
    fn read_library(&mut self, loaded: crate::Loaded, extern_depth: usize) -> Result<(), String> {
        let decoded = vrml_parser::decode(&loaded.bytes, &self.options.parse)
            .map_err(|e| format!("cannot be read: {e}"))?;
        let not_utf8 = decoded.not_utf8;
        let text: &'a str = self.texts.alloc(decoded.text.into_owned());
        let document = vrml_parser::parse_with(text, &self.options.parse).map_err(|e| {
            let (line, col) = vrml_parser::line_col(text, e.span.start);
            format!("does not parse ({line}:{col}: {e})")
        })?;
        let document: &'a syntax::Document<'a> = self.documents.alloc(document);
        self.sources.push(Source {
            name: loaded.location.clone(),
            text: text.to_string(),
        });
        let source = SourceId(self.sources.len() as u32);
        // The library sees none of the types of the file that loads it, and its own types
        // are gone when it has been read (its PROTOs are kept in `libraries`).
        let mark = self.types.len();
        let mut scope = Scope {
            source,
            location: Rc::from(loaded.location.as_str()),
            types_floor: mark,
            defs: HashMap::new(),
            outer: None,
            is: None,
            extern_depth,
        };
        if let Some(warning) = not_utf8.and_then(|found| found.warning()) {
            self.warn(warning.code, scope.at(warning.span), warning.message);
        }
        // Filled as the file is read, so that its own later statements can use its PROTOs.
        self.libraries.insert(loaded.location.clone(), Vec::new());
        for statement in &document.statements {
            match statement {
                Statement::Proto(p) => {
                    self.define_proto(p, &mut scope);
                    if let Some(TypeDef::Proto(found)) = self.types.find(p.name.text, mark) {
                        let found = found.clone();
                        self.libraries
                            .entry(loaded.location.clone())
                            .or_default()
                            .push(found);
                    }
                }
                Statement::ExternProto(e) => self.define_externproto(e, &mut scope),
                // Its nodes are not part of the scene, but their DEFs may be used in PROTO
                // defaults (Castle does this); they are resolved and left out of the roots.
                Statement::Node(n) => {
                    self.node_statement(n, &mut scope);
                }
                Statement::Route(_) | Statement::X3d(_) => {}
            }
        }
        self.types.truncate(mark);
        Ok(())
    }

    /// An instance of an EXTERNPROTO that could not be loaded: its fields as given, typed by the
    /// declared interface.
    fn unloaded_instance(
        &mut self,
        def: &ExternDef<'a>,
        index: usize,
        node: &'a syntax::Node<'a>,
        name: Option<&Token<'a>>,
        scope: &mut Scope<'a, '_>,
    ) -> Option<Binding<'a>> {
        let at = scope.at(node.type_name.span());
        let id = self.add(
            Node {
                type_name: Cow::Owned(def.name.to_string()),
                kind: NodeKind::ExternProto(index),
                name: name.map(|n| n.text.to_string()),
                fields: Vec::new(),
                location: Some(at),
                extensions: Vec::new(),
            },
            at,
        )?;
        self.body(id, node, false, scope);
        Some(Binding {
            node: id,
            instance: None,
        })
    }
}

/// The URLs of an EXTERNPROTO (an MFString value: one string or a list of them).
pub(crate) fn urls(value: &Value<'_>) -> Vec<String> {
    match value {
        Value::String(t) => vec![vrml_parser::write::unquote(t.text)],
        Value::List(list) => list
            .items
            .iter()
            .filter_map(|v| match v {
                Value::String(t) => Some(vrml_parser::write::unquote(t.text)),
                _ => None,
            })
            .collect(),
        _ => Vec::new(),
    }
}
