//! The canonical printer behind `wrl fmt`: one statement or field per line, two-space
//! indentation, numbers as written and wrapped to [`WIDTH`](crate::write::layout::WIDTH)
//! columns by the fit rule shared with the resolved printer ([`crate::write::layout`]),
//! comments kept.
//!
//! The form is a function of the syntax tree, its comments and its blank lines only, so printing
//! is idempotent: the output of a second pass equals the first. Layout rules:
//! * a node is `Type {`, its body one level deeper, `}`; an empty body is `Type {}`;
//! * a list that fits on its line and holds no node and no comment stays on one line
//!   (`[ 1 2 3 ]`); otherwise `[`, its items one level deeper, `]`;
//! * numbers keep their spelling. A run is cut into groups at commas and at the author's line
//!   breaks (so `x y z,` tuples stay together), and the groups are packed greedily into lines;
//! * a comment at the end of a line stays at the end of that line; a comment on its own line stays
//!   on its own line before what followed it; one blank line is kept where the author left any.

use crate::lexer::{scan_number, skip_trivia};
use crate::tree::*;
use crate::write::Level;
use crate::write::layout::fits;

/// The canonical form of a document.
pub fn canonical(document: &Document<'_>) -> String {
    let mut p = Printer {
        out: String::with_capacity(document.source.len() + document.source.len() / 4),
        level: Level(0),
        col: 0,
        trailing: None,
        queued: Vec::new(),
        blank_ok: false,
    };
    p.out.push_str(&header(document.header));
    p.col = 1;
    p.blank_ok = true;
    for statement in &document.statements {
        p.statement(statement);
    }
    p.end_comments(document.end);
    p.finish_line();
    p.out
}

/// `#VRML V2.0 utf8` plus whatever comment the author put after it; a BOM and a missing or
/// different encoding word are normalised (the printer always writes utf8, 4.2.2).
fn header(line: &str) -> String {
    let line = line.trim_start_matches('\u{FEFF}').trim_end();
    let rest = line
        .strip_prefix("#VRML")
        .map(str::trim_start)
        .and_then(|r| r.strip_prefix("V2.0"))
        .map(str::trim_start)
        .unwrap_or("");
    let rest = rest.strip_prefix("utf8").map_or(rest, str::trim_start);
    if rest.is_empty() {
        "#VRML V2.0 utf8".into()
    } else {
        format!("#VRML V2.0 utf8 {rest}")
    }
}

/// One comment in a stretch of trivia.
struct Comment<'s> {
    text: &'s str,
    /// Line breaks between the previous token (or comment) and this comment.
    newlines_before: usize,
}

/// The comments of a stretch of trivia, and the line breaks after the last one.
fn comments(pre: &str) -> (Vec<Comment<'_>>, usize) {
    let mut list = Vec::new();
    let mut newlines = 0;
    let bytes = pre.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'\n' => newlines += 1,
            b'\r' if bytes.get(i + 1) != Some(&b'\n') => newlines += 1,
            b'#' => {
                let end = pre[i..].find(['\n', '\r']).map_or(pre.len(), |e| i + e);
                list.push(Comment {
                    text: pre[i..end].trim_end(),
                    newlines_before: newlines,
                });
                newlines = 0;
                i = end;
                continue;
            }
            _ => {}
        }
        i += 1;
    }
    (list, newlines)
}

struct Printer<'s> {
    out: String,
    level: Level,
    /// Columns used on the current line; 0 when nothing is on it yet.
    col: usize,
    /// A comment to write at the end of the current line.
    trailing: Option<String>,
    /// Own-line comments met in the middle of a line, written before the next line.
    queued: Vec<&'s str>,
    /// Whether a blank line may be written here (not right after an opening `{` or `[`).
    blank_ok: bool,
}

impl<'s> Printer<'s> {
    fn push(&mut self, s: &str) {
        self.out.push_str(s);
        match s.rfind('\n') {
            Some(i) => self.col = s[i + 1..].chars().count(),
            None => {
                self.col += if s.is_ascii() {
                    s.len()
                } else {
                    s.chars().count()
                }
            }
        }
    }

    fn add_trailing(&mut self, text: &str) {
        match &mut self.trailing {
            Some(t) => {
                t.push(' ');
                t.push_str(text);
            }
            None => self.trailing = Some(text.to_string()),
        }
    }

    /// End the current line, with its trailing comment.
    fn finish_line(&mut self) {
        if let Some(t) = self.trailing.take() {
            self.out.push(' ');
            self.out.push_str(&t);
        }
        if self.col > 0 {
            self.out.push('\n');
            self.col = 0;
        }
    }

    fn blank(&mut self) {
        if self.blank_ok && !self.out.ends_with("\n\n") {
            self.out.push('\n');
        }
    }

    /// Indentation for the current level at the start of a line.
    fn indent(&mut self) {
        for _ in 0..self.level.0 {
            self.out.push_str("  ");
        }
        self.col += self.level.width();
    }

    /// ASCII text (numbers) on the current line.
    fn push_ascii(&mut self, s: &str) {
        self.out.push_str(s);
        self.col += s.len();
    }

    fn comment_line(&mut self, text: &str) {
        self.indent();
        self.push(text);
        self.finish_line();
        self.blank_ok = true;
    }

    /// Start a new line with `token` at the current level.
    fn line(&mut self, token: &Token<'s>) {
        self.line_text(token.pre, token.text);
    }

    fn line_text(&mut self, pre: &'s str, text: &str) {
        let newlines_after = self.break_line(pre);
        if newlines_after >= 2 {
            self.blank();
        }
        self.indent();
        self.push(text);
        self.blank_ok = true;
    }

    /// End the current line before what follows `pre`: a comment that stood on the same line as
    /// what came before goes to the end of that line, the others (and any queued) on lines of
    /// their own. Returns the line breaks after the last comment.
    fn break_line(&mut self, pre: &'s str) -> usize {
        let (list, newlines_after) = comments(pre);
        let mut own = list.as_slice();
        if let Some(first) = list.first()
            && first.newlines_before == 0
            && self.col > 0
        {
            self.add_trailing(first.text);
            own = &list[1..];
        }
        self.finish_line();
        for text in std::mem::take(&mut self.queued) {
            self.comment_line(text);
        }
        for c in own {
            if c.newlines_before >= 2 {
                self.blank();
            }
            self.comment_line(c.text);
        }
        newlines_after
    }

    /// Continue the current line with `token`, after a space when `space`.
    fn inline(&mut self, token: &Token<'s>, space: bool) {
        self.inline_comments(token.pre);
        if space {
            self.push(" ");
        }
        self.push(token.text);
    }

    /// Comments in trivia met in the middle of a line: the first one, if it was on the same line
    /// as what precedes it, goes to the end of this line; the others to lines before the next one.
    fn inline_comments(&mut self, pre: &'s str) {
        if !pre.contains('#') {
            return;
        }
        let (list, _) = comments(pre);
        for (i, c) in list.iter().enumerate() {
            if i == 0 && c.newlines_before == 0 {
                self.add_trailing(c.text);
            } else {
                self.queued.push(c.text);
            }
        }
    }

    fn end_comments(&mut self, pre: &'s str) {
        self.break_line(pre);
    }

    /// The closing token of a block, back at the outer level.
    fn close(&mut self, token: &Token<'s>) {
        self.level = Level(self.level.0 - 1);
        self.line(token);
    }

    fn open(&mut self, token: &Token<'s>) {
        self.inline(token, true);
        self.level = self.level.next();
        self.blank_ok = false;
    }

    fn statement(&mut self, statement: &Statement<'s>) {
        match statement {
            Statement::Node(n) => self.node_statement(n, true),
            Statement::Proto(p) => self.proto(p),
            Statement::ExternProto(p) => self.externproto(p),
            Statement::Route(r) => self.route(r),
            Statement::X3d(x) => {
                self.line(&x.keyword);
                let mut glue = false;
                for t in &x.tokens {
                    let dot = t.text == ".";
                    self.inline(t, !(dot || glue));
                    glue = dot;
                }
            }
        }
    }

    /// A node statement, on a new line (`own_line`) or after a field name.
    fn node_statement(&mut self, statement: &NodeStatement<'s>, own_line: bool) {
        let first = statement.first();
        if own_line {
            self.line(first)
        } else {
            self.inline(first, true)
        }
        match statement {
            NodeStatement::Node(node) => self.node_rest(node),
            NodeStatement::Def { name, node, .. } => {
                self.inline(name, true);
                self.inline(&node.type_name, true);
                self.node_rest(node);
            }
            NodeStatement::Use { name, .. } => self.inline(name, true),
        }
    }

    /// `{ body }` of a node whose type name is already written.
    fn node_rest(&mut self, node: &Node<'s>) {
        if node.body.is_empty() && !node.close.pre.contains('#') {
            self.inline(&node.open, true);
            self.push("}");
            return;
        }
        self.open(&node.open);
        for element in &node.body {
            self.body_element(element);
        }
        self.close(&node.close);
    }

    fn body_element(&mut self, element: &BodyElement<'s>) {
        match element {
            BodyElement::Field { name, value } => {
                self.line(name);
                self.value(value);
            }
            BodyElement::Is { name, is, target } => {
                self.line(name);
                self.inline(is, true);
                self.inline(target, true);
            }
            BodyElement::Declaration(d) => self.declaration(d),
            BodyElement::Route(r) => self.route(r),
            BodyElement::Proto(p) => self.proto(p),
            BodyElement::ExternProto(p) => self.externproto(p),
        }
    }

    fn declaration(&mut self, d: &Declaration<'s>) {
        self.line(&d.access_token);
        self.inline(&d.type_token, true);
        self.inline(&d.name, true);
        match &d.init {
            DeclarationInit::None => {}
            DeclarationInit::Value(v) => self.value(v),
            DeclarationInit::Is { is, target } => {
                self.inline(is, true);
                self.inline(target, true);
            }
        }
    }

    fn interface(&mut self, open: &Token<'s>, decls: &[Declaration<'s>], close: &Token<'s>) {
        if decls.is_empty() && !close.pre.contains('#') {
            self.inline(open, true);
            self.push("]");
            return;
        }
        self.open(open);
        for d in decls {
            self.declaration(d);
        }
        self.close(close);
    }

    fn proto(&mut self, p: &Proto<'s>) {
        self.line(&p.keyword);
        self.inline(&p.name, true);
        self.interface(&p.open_interface, &p.interface, &p.close_interface);
        self.open(&p.open_body);
        for s in &p.body {
            self.statement(s);
        }
        self.close(&p.close_body);
    }

    fn externproto(&mut self, p: &ExternProto<'s>) {
        self.line(&p.keyword);
        self.inline(&p.name, true);
        self.interface(&p.open_interface, &p.interface, &p.close_interface);
        self.value(&p.urls);
    }

    fn route(&mut self, r: &Route<'s>) {
        self.line(&r.keyword);
        self.inline(&r.from_node, true);
        self.inline(&r.from_dot, false);
        self.inline(&r.from_field, false);
        self.inline(&r.to, true);
        self.inline(&r.to_node, true);
        self.inline(&r.to_dot, false);
        self.inline(&r.to_field, false);
    }

    /// A field value after its field name.
    fn value(&mut self, value: &Value<'s>) {
        match value {
            Value::Numbers(t) => {
                self.inline_comments(t.pre);
                self.level = self.level.next();
                self.numbers(t.text, true);
                self.level = Level(self.level.0 - 1);
            }
            Value::String(t) | Value::Bool(t) | Value::Null(t) | Value::Word(t) => {
                self.inline(t, true)
            }
            Value::Node(n) => self.node_statement(n, false),
            Value::List(list) => self.list(list),
        }
    }

    fn list(&mut self, list: &List<'s>) {
        if list.items.is_empty() && !list.close.pre.contains('#') {
            self.inline(&list.open, true);
            self.push("]");
            return;
        }
        if let Some(one_line) = self.one_line(list) {
            self.inline(&list.open, true);
            self.push(&one_line);
            self.push(" ]");
            return;
        }
        self.open(&list.open);
        for item in &list.items {
            match item {
                Value::Numbers(t) => {
                    self.line_text(t.pre, "");
                    self.numbers(t.text, false);
                }
                Value::Node(n) => self.node_statement(n, true),
                Value::String(t) | Value::Bool(t) | Value::Null(t) | Value::Word(t) => self.line(t),
                Value::List(_) => unreachable!("the parser never nests lists"),
            }
        }
        self.close(&list.close);
    }

    /// The items of `list` on one line, each after a space, when it has no node, no
    /// comment and no multi-line string, and fits in the line.
    fn one_line(&self, list: &List<'s>) -> Option<String> {
        if list.close.pre.contains('#') {
            return None;
        }
        let mut text = String::new();
        for item in &list.items {
            let t = match item {
                Value::Numbers(t) => {
                    let mut groups = Groups::new(t.text);
                    let mut buffer = String::new();
                    while let Some(comment) = groups.next(&mut buffer) {
                        // Stop early: a long run never fits, and runs can be huge.
                        if comment.is_some() || !fits(text.len(), buffer.len()) {
                            return None;
                        }
                        text.push(' ');
                        text.push_str(&buffer);
                    }
                    t
                }
                Value::String(t) | Value::Bool(t) | Value::Null(t) | Value::Word(t) => {
                    if t.text.contains(['\n', '\r']) {
                        return None;
                    }
                    text.push(' ');
                    text.push_str(t.text);
                    t
                }
                Value::Node(_) | Value::List(_) => return None,
            };
            if t.pre.contains('#') {
                return None;
            }
            if !fits(self.col + 3, text.len()) {
                return None;
            }
        }
        Some(text)
    }

    /// Pack a number run into lines at the current level. With `continues`, the first group may
    /// go on the current line (after a field name); continuation lines are one level deeper.
    fn numbers(&mut self, run: &'s str, continues: bool) {
        let mut at_start = !continues;
        let mut groups = Groups::new(run);
        let mut text = String::new();
        while let Some(comment) = groups.next(&mut text) {
            let space = usize::from(!at_start);
            if fits(self.col + space, text.len()) {
                // The group fits here.
                if !at_start {
                    self.push_ascii(" ");
                }
                self.push_ascii(&text);
            } else if !at_start && fits(self.level.width(), text.len()) {
                // It fits on a line of its own.
                self.finish_line();
                self.indent();
                self.push_ascii(&text);
            } else {
                // Longer than a line: wrap it number by number, starting here, so that a second
                // pass (which sees the lines this one wrote as groups) makes the same lines.
                let mut empty = at_start;
                for number in text.split(' ') {
                    if !empty && !fits(self.col + 1, number.len()) {
                        self.finish_line();
                        self.indent();
                        empty = true;
                    }
                    if !empty {
                        self.push_ascii(" ");
                    }
                    self.push_ascii(number);
                    empty = false;
                }
            }
            at_start = false;
            if let Some((comments, own_line)) = comment {
                let mut comments = comments.iter();
                if !own_line && let Some(first) = comments.next() {
                    self.add_trailing(first.text);
                }
                self.finish_line();
                for c in comments {
                    self.comment_line(c.text);
                }
                self.indent();
                at_start = true;
            }
        }
        if at_start && self.col == self.level.width() {
            // Nothing followed the last comment: drop the indentation just written.
            self.out.truncate(self.out.len() - self.col);
            self.col = 0;
        }
    }
}

/// The groups of a number run, one at a time: numbers that stay on one line, cut at commas,
/// line breaks and comments. Streaming, with one reused buffer, because runs hold millions of
/// numbers.
struct Groups<'s> {
    run: &'s str,
    at: usize,
}

impl<'s> Groups<'s> {
    fn new(run: &'s str) -> Groups<'s> {
        Groups { run, at: 0 }
    }

    /// Write the next group into `text` (numbers one space apart, with the comma that ended the
    /// group if there was one). Returns the comments after it (and whether the first stood on
    /// its own line), or `None` when the run is done.
    #[allow(clippy::type_complexity)]
    fn next(&mut self, text: &mut String) -> Option<Option<(Vec<Comment<'s>>, bool)>> {
        let bytes = self.run.as_bytes();
        if self.at >= bytes.len() {
            return None;
        }
        text.clear();
        loop {
            let start = self.at;
            let end = scan_number(bytes, start).unwrap_or_else(|e| e);
            if !text.is_empty() {
                text.push(' ');
            }
            text.push_str(&self.run[start..end]);
            let next = skip_trivia(bytes, end);
            self.at = next;
            let gap = &self.run[end..next];
            if gap == " " {
                continue;
            }
            if has_comma(gap) {
                text.push(',');
            }
            if gap.contains('#') {
                let (list, _) = comments(gap);
                let own_line = list[0].newlines_before > 0;
                return Some(Some((list, own_line)));
            }
            if gap.contains([',', '\n', '\r']) || next == bytes.len() {
                return Some(None);
            }
        }
    }
}

/// Whether trivia holds a comma outside its comments (a comment runs to the end of its line, and
/// the commas in it are text).
fn has_comma(trivia: &str) -> bool {
    let mut in_comment = false;
    trivia.bytes().any(|b| {
        match b {
            b'#' => in_comment = true,
            b'\n' | b'\r' => in_comment = false,
            b',' if !in_comment => return true,
            _ => {}
        }
        false
    })
}
