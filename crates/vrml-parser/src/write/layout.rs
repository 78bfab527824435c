//! The line layout shared by the canonical printer (`wrl fmt`) and the runtime's resolved
//! printer: the width lines are packed to, the rule that decides whether a piece fits, and the
//! packer of number groups.
//!
//! Both printers pack greedily: a piece goes on the current line after a space when the line
//! stays within [`WIDTH`] columns, else it starts the next line. The canonical printer packs
//! the groups an author wrote (`x y z,` tuples, cut at commas and line breaks) and keeps their
//! spelling; the resolved printer packs the numbers and tuples it formats with [`Wrap`].

use super::Level;

/// Lines are packed to this many columns.
pub const WIDTH: usize = 80;

/// Whether `len` more columns fit on a line that has `col` columns already.
#[inline]
pub fn fits(col: usize, len: usize) -> bool {
    col + len <= WIDTH
}

/// Packs items into lines of at most [`WIDTH`] columns (an item longer than a line gets a line
/// of its own), continuation lines at one indentation level, writing into a `String`.
///
/// ```
/// use vrml_parser::write::{Level, layout::Wrap};
/// let mut out = String::from("  point [");
/// let mut wrap = Wrap::new(Level(2), 0, true);
/// wrap.break_line(&mut out);
/// for i in 0..30 {
///     wrap.item(&mut out, |o| o.push_str(&format!("{i}.5,")));
/// }
/// assert!(out.lines().all(|l| l.len() <= 80));
/// assert_eq!(out.lines().nth(1).unwrap(), "    0.5, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5, 8.5, 9.5, 10.5, 11.5, 12.5, 13.5,");
/// ```
#[derive(Clone, Debug)]
pub struct Wrap {
    /// `\n` and the indentation of a continuation line.
    newline: String,
    col: usize,
    line_empty: bool,
}

impl Wrap {
    /// A packer whose continuation lines are at `level`, starting at column `col` of a line
    /// that already holds something unless `line_empty`.
    pub fn new(level: Level, col: usize, line_empty: bool) -> Wrap {
        let mut newline = String::with_capacity(1 + level.width());
        newline.push('\n');
        for _ in 0..level.0 {
            newline.push_str("  ");
        }
        Wrap {
            newline,
            col,
            line_empty,
        }
    }

    /// Write one item with `write`, after a space or at the start of a new line.
    #[inline]
    pub fn item(&mut self, out: &mut String, write: impl FnOnce(&mut String)) {
        let start = out.len();
        if !self.line_empty {
            out.push(' ');
        }
        write(out);
        let added = out.len() - start;
        if !self.line_empty && !fits(self.col, added) {
            // It does not fit: the space before it becomes a line break. Only the item moves.
            out.replace_range(start..start + 1, &self.newline);
            self.col = self.newline.len() - 1 + added - 1;
        } else {
            self.col += added;
        }
        self.line_empty = false;
    }

    /// End the line here; the next item starts a continuation line.
    pub fn break_line(&mut self, out: &mut String) {
        out.push_str(&self.newline);
        self.col = self.newline.len() - 1;
        self.line_empty = true;
    }
}
