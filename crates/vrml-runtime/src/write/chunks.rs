//! Chunked threads: a big array (a mesh of millions of points) is formatted in chunks, two at a
//! time on two threads (one when [`WriteOptions::threads`](super::WriteOptions) is 1), and
//! handed to the sink as they come. Inside a chunk the layout is the one of small lists.

use crate::value::FieldValue;
use vrml_parser::write::layout::Wrap;
use vrml_parser::write::{Level, push_f32, push_i32};

use super::body::{FLUSH_AT, Printer};
use super::layout::{faces_into, indent, push_floats};

/// MF values with more items than this are written in chunks, formatted on both cores.
pub(super) const BIG: usize = 1 << 16;

impl Printer<'_, '_> {
    /// A big MF value (more than [`BIG`] items): `[`, then chunks of items, each starting on a
    /// line of its own, formatted two at a time on two threads and handed to the sink as they
    /// come, then `]`. Inside a chunk the layout is the one of small lists.
    pub(super) fn big_array(&mut self, name: &str, value: &FieldValue, level: Level) -> bool {
        let inner = level.next();
        let faces = name.ends_with("Index");
        let chunks: Vec<Box<dyn Fn() -> String + Sync + '_>> = match value {
            FieldValue::MFVec3f(v) | FieldValue::MFColor(v) if v.len() > BIG => {
                chunked(v, |c| chunk_text(c, inner, true, |o, t| push_floats(o, t)))
            }
            FieldValue::MFVec2f(v) if v.len() > BIG => {
                chunked(v, |c| chunk_text(c, inner, true, |o, t| push_floats(o, t)))
            }
            FieldValue::MFRotation(v) if v.len() > BIG => {
                chunked(v, |c| chunk_text(c, inner, true, |o, t| push_floats(o, t)))
            }
            FieldValue::MFFloat(v) if v.len() > BIG => {
                chunked(v, |c| chunk_text(c, inner, false, |o, x| push_f32(o, *x)))
            }
            FieldValue::MFInt32(v) if v.len() > BIG && faces => face_chunks(v, inner),
            FieldValue::MFInt32(v) if v.len() > BIG => {
                chunked(v, |c| chunk_text(c, inner, false, |o, x| push_i32(o, *x)))
            }
            _ => return false,
        };
        self.out.push('[');
        let two = crate::workers::threads(self.plan.threads) > 1;
        for pair in chunks.chunks(if two { 2 } else { 1 }) {
            let texts: Option<Vec<String>> = std::thread::scope(|s| {
                let later = pair
                    .get(1)
                    .and_then(|f| crate::workers::spawn(s, "wrl-write", f).map(|h| (f, h)));
                let mut texts = vec![pair[0]()];
                match later {
                    Some((_, later)) => texts.push(later.join().ok()?),
                    // No thread could be made: format the chunk here.
                    None => texts.extend(pair.get(1).map(|f| f())),
                }
                Some(texts)
            });
            // Formatting numbers panicked on the worker (a bug of this crate): the write fails
            // with an error that says so, rather than give a file with a chunk missing.
            let Some(texts) = texts else {
                self.failed.get_or_insert_with(|| {
                    std::io::Error::other(
                        "a worker thread formatting a big array panicked (a bug of vrml-runtime); nothing more is written",
                    )
                });
                return true;
            };
            for text in texts {
                self.out.push_str(&text);
                if self.out.len() >= FLUSH_AT {
                    self.flush();
                }
            }
        }
        self.out.push('\n');
        indent(&mut self.out, level);
        self.out.push(']');
        true
    }
}

/// Items per chunk of a big array.
pub(super) const CHUNK: usize = 1 << 17;

/// Formatters of the chunks of `items`, in order.
pub(super) fn chunked<'v, T: Sync>(
    items: &'v [T],
    format: impl Fn(&[T]) -> String + Sync + Copy + 'v,
) -> Vec<Box<dyn Fn() -> String + Sync + 'v>> {
    items
        .chunks(CHUNK)
        .map(|c| Box::new(move || format(c)) as Box<dyn Fn() -> String + Sync + 'v>)
        .collect()
}

/// Formatters of the chunks of a big `*Index` list, cut after a `-1` so no face is split.
pub(super) fn face_chunks<'v>(
    items: &'v [i32],
    level: Level,
) -> Vec<Box<dyn Fn() -> String + Sync + 'v>> {
    let mut chunks: Vec<Box<dyn Fn() -> String + Sync + 'v>> = Vec::new();
    let mut rest = items;
    while !rest.is_empty() {
        let end = rest[CHUNK.min(rest.len()) - 1..]
            .iter()
            .position(|&x| x == -1)
            .map_or(rest.len(), |p| CHUNK.min(rest.len()) + p);
        let (chunk, tail) = rest.split_at(end);
        chunks.push(Box::new(move || {
            let mut out = String::with_capacity(chunk.len() * 9);
            faces_into(&mut out, chunk, level);
            out
        }));
        rest = tail;
    }
    chunks
}

/// One chunk of a big list: a new line, then the items packed into lines of 80 columns.
pub(super) fn chunk_text<T>(
    items: &[T],
    level: Level,
    tuples: bool,
    write: impl Fn(&mut String, &T),
) -> String {
    let mut out = String::with_capacity(items.len() * 12);
    let mut wrap = Wrap::new(level, 0, true);
    wrap.break_line(&mut out);
    for item in items {
        wrap.item(&mut out, |o| {
            write(o, item);
            if tuples {
                o.push(',');
            }
        });
    }
    out
}
