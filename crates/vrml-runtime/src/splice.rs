//! Splice expansion: replace just the native nodes (TriangleGrid, FractMountain) of a document by
//! the geometry they generate, and leave every other byte of the file as it was: comments,
//! formatting, other PROTOs, Scripts, ROUTEs.
//!
//! Each native node is resolved on its own (with the file's PROTO or EXTERNPROTO declaration of
//! its type, so the file's defaults hold), generated, written by the resolved printer and put in
//! place of the node's text, re-indented to where it stands. A `DEF` before it stays, so USEs of
//! it still work. Declarations of natives that no instance uses any more are removed. A native
//! whose fields are IS-connected inside a PROTO body cannot be generated in place (its values
//! come from each instance): it is left as it is, with a warning.

use crate::error::{Diagnostic, ResolveError};
use crate::native::wiring::{NativeKind, native_kind, native_urn};
use crate::scene::{Location, Scene, SourceId};
use crate::value::FieldValue;
use crate::{Options, WriteOptions};
use vrml_parser::{BodyElement, Document, Node, NodeStatement, Severity, Span, Statement, Value};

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
        if let Some((_, declaration)) = native.filter(|(k, _)| self.only.contains(k)) {
            self.expand(node, declaration);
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
    fn expand(&mut self, node: &'d Node<'s>, declaration: Option<&'d Statement<'s>>) {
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
            self.warnings.push(Diagnostic {
                severity: Severity::Warning,
                message,
                location: self.at(node.type_name.span()),
                labels: Vec::new(),
            });
            return;
        }
        // The node alone, with the file's declaration of its type (for the defaults it declares).
        let mut mini = String::from("#VRML V2.0 utf8\n");
        if let Some(d) = declaration {
            let text = d.to_string();
            let trimmed = text.trim_start_matches(|c: char| c.is_whitespace() || c == ',');
            mini.push_str(strip_leading_comments(trimmed));
            mini.push('\n');
        }
        mini.push_str("Shape { geometry ");
        mini.push_str(&self.document.source[span.start..span.end]);
        mini.push_str(" }\n");
        let expanded = vrml_parser::parse(&mini)
            .map_err(|e| e.to_string())
            .and_then(|doc| {
                crate::resolve(
                    &doc,
                    &Options {
                        loader: None,
                        ..*self.options
                    },
                )
                .map_err(|e| e.to_string())
            })
            .and_then(|resolved| {
                geometry_text(resolved.scene).ok_or_else(|| "nothing was generated".to_string())
            });
        match expanded {
            Ok(text) => {
                let indent = line_indent(self.document.source, span.start);
                self.edits.push((span, reindent(&text, indent)));
            }
            Err(message) => {
                let message = format!("cannot expand this {}: {message}", node.type_name());
                self.errors.push(Diagnostic {
                    severity: Severity::Error,
                    message,
                    location: self.at(node.type_name.span()),
                    labels: Vec::new(),
                });
            }
        }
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

/// The declaration text without the comment lines before it.
fn strip_leading_comments(text: &str) -> &str {
    let mut rest = text;
    while rest.starts_with('#') {
        rest = rest.find('\n').map_or("", |i| &rest[i + 1..]).trim_start();
    }
    rest
}

/// The generated geometry node of the mini scene `Shape { geometry ... }`, as the resolved
/// printer writes it (without the header line).
fn geometry_text(mut scene: Scene) -> Option<String> {
    let shape = scene.node(*scene.roots.first()?);
    let Some(FieldValue::SFNode(Some(geometry))) = shape.field("geometry") else {
        return None;
    };
    scene.roots = vec![*geometry];
    scene.hidden.clear();
    scene.routes.clear();
    let text = crate::write(&scene, &WriteOptions::default());
    Some(
        text.split_once('\n')
            .map_or("", |(_, rest)| rest)
            .trim_end()
            .to_string(),
    )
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
