//! Node bodies: the printer's loop over a stack of tasks (a node, a field line, a closing
//! brace), which writes each node as `DEF n Type { ... }`, `Type {}` or `USE n` and hands the
//! text to the sink a megabyte at a time.

use crate::scene::{Declaration, NodeId};
use crate::value::FieldValue;
use vrml_parser::write::Level;

use super::layout::{indent, line_width, push_value};
use super::plan::{Entry, Plan};

/// The printer hands its text to the sink when it holds this many bytes.
pub(super) const FLUSH_AT: usize = 1 << 20;

/// One step of the printer. The printer is a loop over a stack of these instead of a recursion
/// over the node graph, so depth costs heap, not stack.
pub(super) enum Task<'a> {
    /// A node at the cursor: `DEF n Type { ... }`, `Type {}`, `USE n`. The level is the one of
    /// the line it starts on.
    Node(NodeId, Level),
    /// One line of a node body.
    Entry(Entry<'a>, Level),
    /// The `}` of a body, on its own line.
    Close(Level),
    /// The `]` of an MFNode list, on its own line, and the end of that line.
    CloseList(Level),
    /// Indentation at the start of a line.
    Indent(Level),
    /// The end of a line.
    Newline,
}

pub(super) struct Printer<'p, 'a> {
    pub(super) plan: &'p Plan<'a>,
    /// Whether each node has been written (its DEF is behind, so the next one is a USE).
    pub(super) written: Vec<bool>,
    /// Text not yet handed to the sink.
    pub(super) out: String,
    pub(super) tasks: Vec<Task<'p>>,
    pub(super) sink: &'p mut dyn std::io::Write,
    /// The first error of the sink; writing stops sending once there is one.
    pub(super) failed: Option<std::io::Error>,
}

impl<'p> Printer<'p, '_> {
    /// Write `task` (a root: a node on its own line) and all it leads to.
    pub(super) fn run(&mut self, task: Task<'p>) {
        self.tasks.push(Task::Newline);
        self.tasks.push(task);
        while let Some(task) = self.tasks.pop() {
            match task {
                Task::Node(id, level) => self.node(id, level),
                Task::Entry(entry, level) => self.entry(entry, level),
                Task::Close(level) => {
                    indent(&mut self.out, level);
                    self.out.push('}');
                }
                Task::CloseList(level) => {
                    indent(&mut self.out, level);
                    self.out.push_str("]\n");
                }
                Task::Indent(level) => indent(&mut self.out, level),
                Task::Newline => {
                    self.out.push('\n');
                    // At a line's end, so that column counts never span a flush.
                    if self.out.len() >= FLUSH_AT {
                        self.flush();
                    }
                }
            }
        }
    }

    /// Hand the text so far to the sink.
    pub(super) fn flush(&mut self) {
        if self.failed.is_none()
            && let Err(e) = self.sink.write_all(self.out.as_bytes())
        {
            self.failed = Some(e);
        }
        self.out.clear();
    }

    pub(super) fn node(&mut self, id: NodeId, level: Level) {
        let plan = self.plan;
        let Some(node) = plan.node(id) else {
            self.out.push_str("NULL");
            return;
        };
        let name = plan.name(id);
        if self.written.get(id.index()).copied().unwrap_or(true) {
            match name {
                Some(name) => {
                    self.out.push_str("USE ");
                    self.out.push_str(name);
                }
                // Not reached: a node met twice is shared, and shared nodes all have names.
                None => self.out.push_str("NULL"),
            }
            return;
        }
        if let Some(name) = name {
            self.out.push_str("DEF ");
            self.out.push_str(name);
            self.out.push(' ');
        }
        self.mark_written(id);
        self.out.push_str(&node.type_name);
        let entries = plan.entries(id, node);
        if entries.is_empty() {
            self.out.push_str(" {}");
            return;
        }
        self.out.push_str(" {\n");
        self.tasks.push(Task::Close(level));
        let inner = level.next();
        let first = self.tasks.len();
        self.tasks
            .extend(entries.into_iter().map(|e| Task::Entry(e, inner)));
        self.tasks[first..].reverse();
    }

    pub(super) fn mark_written(&mut self, id: NodeId) {
        if let Some(w) = self.written.get_mut(id.index()) {
            *w = true;
        }
    }

    pub(super) fn entry(&mut self, entry: Entry<'p>, level: Level) {
        let out = &mut self.out;
        indent(out, level);
        let value = match &entry {
            Entry::Event(d) => {
                push_declaration(out, d);
                out.push('\n');
                return;
            }
            Entry::Declared(d, value) => {
                push_declaration(out, d);
                out.push(' ');
                (d.name.as_str(), value.as_ref())
            }
            Entry::Field(name, value) => {
                out.push_str(name);
                out.push(' ');
                (*name, *value)
            }
            Entry::Verbatim(text) => {
                out.push_str(text);
                out.push('\n');
                return;
            }
        };
        let (name, value) = value;
        match value {
            FieldValue::SFNode(None) => out.push_str("NULL\n"),
            FieldValue::SFNode(Some(child)) => {
                let child = *child;
                self.tasks.push(Task::Newline);
                self.tasks.push(Task::Node(child, level));
            }
            FieldValue::MFNode(children) => {
                let count = self.plan.len();
                let valid = |c: &&NodeId| c.index() < count;
                if !children.iter().any(|c| c.index() < count) {
                    out.push_str("[]\n");
                    return;
                }
                out.push_str("[\n");
                self.tasks.push(Task::CloseList(level));
                let inner = level.next();
                for &child in children.iter().rev().filter(valid) {
                    self.tasks.push(Task::Newline);
                    self.tasks.push(Task::Node(child, inner));
                    self.tasks.push(Task::Indent(inner));
                }
            }
            _ => {
                if !self.big_array(name, value, level) {
                    let out = &mut self.out;
                    let col = line_width(out);
                    push_value(out, name, value, col, level);
                }
                self.out.push('\n');
            }
        }
    }
}

/// `field SFNode target`, `eventIn SFTime touch`.
pub(super) fn push_declaration(out: &mut String, d: &Declaration) {
    out.push_str(d.access.keyword());
    out.push(' ');
    out.push_str(d.ty.name());
    out.push(' ');
    out.push_str(&d.name);
}
