//! Splice expansion: replace just the native nodes (TriangleGrid, FractMountain) of a document by
//! the geometry they generate, and leave every other byte of the file as it was: comments,
//! formatting, other PROTOs, Scripts, ROUTEs.
//!
//! Each native node is built on its own in a scene, through the scene API (its fields typed
//! from the syntax tree, over the defaults of the file's PROTO declaration of its type, if
//! any), generated, written by the resolved printer and put in place of the node's text,
//! re-indented to where it stands. A `DEF` before it stays, so USEs of
//! it still work. Declarations of natives that no instance uses any more are removed. A native
//! whose fields are IS-connected inside a PROTO body cannot be generated in place (its values
//! come from each instance): it is left as it is, with a warning.

use crate::error::{Diagnostic, ResolveError};
use crate::native::wiring::{NativeKind, interface, native_kind, native_urn};
use crate::scene::{Location, NodeId, Scene, SourceId};
use crate::{Options, WriteOptions};
use vrml_parser::Code;
use vrml_parser::{
    BodyElement, DeclarationInit, Document, Node, NodeStatement, Severity, Span, Statement, Token,
    Value,
};

/// The result of [`splice`].
#[derive(Clone, Debug)]
pub struct Spliced {
    /// The document with the natives expanded.
    pub text: String,
    /// How many native nodes were replaced.
    pub replaced: usize,
    /// What was left alone and why.
    pub warnings: Vec<Diagnostic>,
}

/// Expand the native nodes of the kinds in `only` in place. A document without natives comes
/// back byte for byte.
pub fn splice(
    document: &Document<'_>,
    options: &Options<'_>,
    only: &[NativeKind],
) -> Result<Spliced, ResolveError> {
    let mut s = Splicer {
        document,
        options,
        only,
        names: Vec::new(),
        edits: Vec::new(),
        warnings: Vec::new(),
        errors: Vec::new(),
        kept: Vec::new(),
    };
    s.collect_names(&document.statements);
    if options.natives {
        s.statements(&document.statements);
    }
    s.remove_unused_declarations();
    if !s.errors.is_empty() {
        return Err(ResolveError {
            errors: s.errors,
            warnings: s.warnings,
            sources: Vec::new(),
        });
    }
    let replaced = s.edits.iter().filter(|e| !e.1.is_empty()).count();
    let mut edits = s.edits;
    edits.sort_by_key(|(span, _)| span.start);
    let source = document.source;
    let mut text =
        String::with_capacity(source.len() + edits.iter().map(|e| e.1.len()).sum::<usize>());
    let mut at = 0;
    for (span, replacement) in &edits {
        text.push_str(&source[at..span.start]);
        text.push_str(replacement);
        at = span.end;
    }
    text.push_str(&source[at..]);
    Ok(Spliced {
        text,
        replaced,
        warnings: s.warnings,
    })
}

struct Splicer<'d, 's, 'o> {
    document: &'d Document<'s>,
    options: &'o Options<'o>,
    only: &'o [NativeKind],
    /// Node type names that denote a native, with their kind and declaration (if declared).
    names: Vec<(&'s str, NativeKind, Option<&'d Statement<'s>>)>,
    /// Byte ranges of the source and what replaces them.
    edits: Vec<(Span, String)>,
    warnings: Vec<Diagnostic>,
    errors: Vec<Diagnostic>,
    /// Native type names with an instance that stays (so its declaration stays too).
    kept: Vec<&'s str>,
}

impl<'d, 's> Splicer<'d, 's, '_> {
    /// The native type names: the natives' own, and EXTERNPROTOs naming a native URN.
    fn collect_names(&mut self, statements: &'d [Statement<'s>]) {
        for statement in statements {
            let (name, urls) = match statement {
                Statement::Proto(p) => (p.name.text, None),
                Statement::ExternProto(e) => (e.name.text, Some(&e.urls)),
                _ => continue,
            };
            let by_urn =
                urls.and_then(|u| crate::resolve::urls(u).iter().find_map(|u| native_urn(u)));
            if let Some(kind) = by_urn.or_else(|| native_kind(name)) {
                self.names.push((name, kind, Some(statement)));
            }
        }
        for name in ["TriangleGrid", "FractMountain"] {
            if !self.names.iter().any(|(n, _, _)| *n == name) {
                self.names
                    .push((name, native_kind(name).expect("a native name"), None));
            }
        }
    }

    fn statements(&mut self, statements: &'d [Statement<'s>]) {
        for statement in statements {
            match statement {
                Statement::Node(n) => self.node_statement(n),
                Statement::Proto(p) => self.statements(&p.body),
                _ => {}
            }
        }
    }

    fn node_statement(&mut self, statement: &'d NodeStatement<'s>) {
        if let Some(node) = statement.node() {
            self.node(node);
        }
    }

    fn node(&mut self, node: &'d Node<'s>) {
        let native = self
            .names
            .iter()
            .find(|(n, _, _)| *n == node.type_name())
            .map(|&(_, k, d)| (k, d));
        if let Some((kind, declaration)) = native.filter(|(k, _)| self.only.contains(k)) {
            self.expand(node, kind, declaration);
            return;
        }
        if native.is_some() {
            self.kept.push(node.type_name());
        }
        for element in &node.body {
            match element {
                BodyElement::Field { value, .. } => self.value(value),
                BodyElement::Proto(p) => self.statements(&p.body),
                _ => {}
            }
        }
    }

    fn value(&mut self, value: &'d Value<'s>) {
        match value {
            Value::Node(n) => self.node_statement(n),
            Value::List(list) => list.items.iter().for_each(|v| self.value(v)),
            _ => {}
        }
    }

    fn at(&self, span: Span) -> Location {
        Location {
            source: SourceId(0),
            span,
        }
    }

    /// Generate one native node and queue its replacement.
    fn expand(
        &mut self,
        node: &'d Node<'s>,
        kind: NativeKind,
        declaration: Option<&'d Statement<'s>>,
    ) {
        let span = node.type_name.span().to(node.close.span());
        if node
            .body
            .iter()
            .any(|e| matches!(e, BodyElement::Is { .. }))
        {
            self.kept.push(node.type_name());
            let message = format!(
                "this {} is IS-connected inside a PROTO body: its values come from each instance, so it is left as it is",
                node.type_name()
            );
            self.warn(Code::Native, node.type_name.span(), message);
            return;
        }
        let mut scene = Scene::default();
        let iface = interface(kind);
        let id = scene
            .add_node(iface.name)
            .expect("a native is made by add_node");
        // The file's PROTO declaration of the type: its defaults replace the native's.
        if let Some(Statement::Proto(p)) = declaration {
            for d in &p.interface {
                if let DeclarationInit::Value(value) = &d.init {
                    self.give(&mut scene, id, &d.name, value);
                }
            }
        }
        for element in &node.body {
            if let BodyElement::Field { name, value } = element {
                self.give(&mut scene, id, name, value);
            }
        }
        if !self.errors.is_empty() {
            return;
        }
        match scene.expand_natives(self.options.max_points) {
            Ok(_) => {
                scene.roots = vec![id];
                let text = crate::write(&scene, &WriteOptions::default());
                let text = text
                    .split_once('\n')
                    .map_or("", |(_, rest)| rest)
                    .trim_end();
                let indent = line_indent(self.document.source, span.start);
                self.edits.push((span, reindent(text, indent)));
            }
            Err(e) => {
                let message = format!("cannot expand this {}: {e}", node.type_name());
                self.error(Code::Native, node.type_name.span(), message);
            }
        }
    }

    /// Type `name value` as the native's field and set it on node `id`.
    fn give(&mut self, scene: &mut Scene, id: NodeId, name: &Token<'s>, value: &Value<'s>) {
        let node_type = scene.node(id).type_name().to_string();
        let Some(member) = scene.node(id).interface().and_then(|i| i.member(name.text)) else {
            self.error(
                Code::UnknownField,
                name.span(),
                format!("{node_type} has no field `{}`", name.text),
            );
            return;
        };
        if !member.access.has_value() {
            self.error(
                Code::EventValue,
                name.span(),
                format!("`{}` is an event of {node_type}, not a field", name.text),
            );
            return;
        }
        match crate::typing::type_value(member.ty, value, self.options.threads) {
            Ok(typed) => {
                for (message, span) in typed.warnings {
                    self.warn(Code::LenientValue, span, message);
                }
                if let Err(e) = scene.set_field(id, member.name, typed.value) {
                    self.error(Code::BadValue, name.span(), e.to_string());
                }
            }
            Err(e) => self.error(Code::BadValue, e.span, e.message),
        }
    }

    fn warn(&mut self, code: Code, span: Span, message: String) {
        let location = self.at(span);
        self.warnings.push(Diagnostic {
            severity: Severity::Warning,
            code,
            message,
            location,
            labels: Vec::new(),
        });
    }

    fn error(&mut self, code: Code, span: Span, message: String) {
        let location = self.at(span);
        self.errors.push(Diagnostic {
            severity: Severity::Error,
            code,
            message,
            location,
            labels: Vec::new(),
        });
    }

    /// Remove the declarations of natives that no instance uses any more.
    fn remove_unused_declarations(&mut self) {
        for &(name, kind, declaration) in &self.names {
            let Some(statement) = declaration else {
                continue;
            };
            if !self.only.contains(&kind) || self.kept.contains(&name) {
                continue;
            }
            if let Some(span) = statement_span(statement) {
                self.edits.push((span, String::new()));
            }
        }
    }
}

/// The bytes of a PROTO or EXTERNPROTO statement, from its keyword to its end.
fn statement_span(statement: &Statement<'_>) -> Option<Span> {
    match statement {
        Statement::Proto(p) => Some(p.keyword.span().to(p.close_body.span())),
        Statement::ExternProto(e) => {
            let end = match &e.urls {
                Value::String(t) => t.span(),
                Value::List(list) => list.close.span(),
                other => other.first().span(),
            };
            Some(e.keyword.span().to(end))
        }
        _ => None,
    }
}

/// The indentation of the line holding byte `at`.
fn line_indent(source: &str, at: usize) -> &str {
    let start = source[..at].rfind(['\n', '\r']).map_or(0, |i| i + 1);
    let line = &source[start..at];
    &line[..line.len() - line.trim_start_matches([' ', '\t']).len()]
}

/// `text` with every line but the first indented by `indent`.
fn reindent(text: &str, indent: &str) -> String {
    let mut out = String::with_capacity(text.len() + text.len() / 8);
    for (i, line) in text.split('\n').enumerate() {
        if i > 0 {
            out.push('\n');
            if !line.is_empty() {
                out.push_str(indent);
            }
        }
        out.push_str(line);
    }
    out
}
