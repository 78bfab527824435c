//! Values on lines: SF values on the field's line, MF values on one line when they fit or
//! packed into lines one level deeper, faces of `*Index` lists one a line, strings one a line,
//! SFImage pixels in hex. The width and the packer are the canonical printer's
//! (`vrml_parser::write::layout`), so both printers break lines alike.

use crate::value::{FieldValue, Image};
use vrml_parser::write::layout::{WIDTH, Wrap, fits};
use vrml_parser::write::{Level, push_f32, push_f64, push_i32, quote};

pub(super) fn indent(out: &mut String, level: Level) {
    for _ in 0..level.0 {
        out.push_str("  ");
    }
}

/// Columns on the last line of `out`.
pub(super) fn line_width(out: &str) -> usize {
    let bytes = out.as_bytes();
    bytes.len() - bytes.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1)
}

/// A value that holds no node, at column `col` of a line of level `level`.
pub(super) fn push_value(
    out: &mut String,
    name: &str,
    value: &FieldValue,
    col: usize,
    level: Level,
) {
    match value {
        FieldValue::SFBool(b) => out.push_str(if *b { "TRUE" } else { "FALSE" }),
        FieldValue::SFColor(v) | FieldValue::SFVec3f(v) => push_floats(out, v),
        FieldValue::SFFloat(v) => push_f32(out, *v),
        FieldValue::SFImage(image) => push_image(out, image, col, level),
        FieldValue::SFInt32(v) => push_i32(out, *v),
        FieldValue::SFRotation(v) => push_floats(out, v),
        FieldValue::SFString(s) => quote(out, s),
        FieldValue::SFTime(v) => push_f64(out, *v),
        FieldValue::SFVec2f(v) => push_floats(out, v),
        FieldValue::MFColor(v) | FieldValue::MFVec3f(v) => mf(
            out,
            v,
            col,
            level,
            true,
            |o, t| push_floats(o, t),
            |_| false,
        ),
        FieldValue::MFFloat(v) => mf(out, v, col, level, false, |o, x| push_f32(o, *x), |_| false),
        FieldValue::MFInt32(v) => {
            let faces = name.ends_with("Index");
            if faces && v.len() > WIDTH / 2 {
                return mf_faces(out, v, level);
            }
            mf(
                out,
                v,
                col,
                level,
                false,
                |o, x| push_i32(o, *x),
                |x| faces && *x == -1,
            )
        }
        FieldValue::MFRotation(v) => mf(
            out,
            v,
            col,
            level,
            true,
            |o, t| push_floats(o, t),
            |_| false,
        ),
        FieldValue::MFString(v) => mf_string(out, v, col, level),
        FieldValue::MFTime(v) => mf(out, v, col, level, false, |o, x| push_f64(o, *x), |_| false),
        FieldValue::MFVec2f(v) => mf(
            out,
            v,
            col,
            level,
            true,
            |o, t| push_floats(o, t),
            |_| false,
        ),
        FieldValue::X3d(v) => out.push_str(&v.classic()),
        // Node values are the printer's business (they are tasks, not text).
        FieldValue::SFNode(_) | FieldValue::MFNode(_) => out.push_str("NULL"),
    }
}

pub(super) fn push_floats(out: &mut String, v: &[f32]) {
    for (i, x) in v.iter().enumerate() {
        if i > 0 {
            out.push(' ');
        }
        push_f32(out, *x);
    }
}

/// An MF list of numbers or number tuples. `tuples`: items are separated by `, ` (a comma after
/// each but the last). `breaks_after`: end the line after this item (the `-1` of a face).
pub(super) fn mf<T>(
    out: &mut String,
    items: &[T],
    col: usize,
    level: Level,
    tuples: bool,
    write: impl Fn(&mut String, &T),
    breaks_after: impl Fn(&T) -> bool,
) {
    let Some((last, init)) = items.split_last() else {
        out.push_str("[]");
        return;
    };
    // On one line when it fits (and holds at most one face): `[ 0 0 0, 1 0 0 ]`.
    if items.len() <= WIDTH / 2 && !init.iter().any(&breaks_after) {
        let start = out.len();
        out.push_str("[ ");
        for (i, item) in items.iter().enumerate() {
            if i > 0 {
                out.push_str(if tuples { ", " } else { " " });
            }
            write(out, item);
        }
        out.push_str(" ]");
        if fits(col, out.len() - start) {
            return;
        }
        out.truncate(start);
    }
    out.push('[');
    let mut wrap = Wrap::new(level.next(), 0, true);
    wrap.break_line(out);
    for item in init {
        wrap.item(out, |o| {
            write(o, item);
            if tuples {
                o.push(',');
            }
        });
        if breaks_after(item) {
            wrap.break_line(out);
        }
    }
    wrap.item(out, |o| write(o, last));
    out.push('\n');
    indent(out, level);
    out.push(']');
}

/// A long `*Index` list, one face per line: the common case of big meshes, written without the
/// general wrapping machinery (a face too long for a line is wrapped like any list).
pub(super) fn mf_faces(out: &mut String, items: &[i32], level: Level) {
    out.reserve(items.len() * 8);
    out.push('[');
    faces_into(out, items, level.next());
    out.push('\n');
    indent(out, level);
    out.push(']');
}

/// The faces of an `*Index` list, each on a new line at `level`.
pub(super) fn faces_into(out: &mut String, items: &[i32], level: Level) {
    let mut indent_text = String::new();
    indent(&mut indent_text, level);
    let faces = items.split_inclusive(|&x| x == -1);
    let mut buffer = itoa::Buffer::new();
    for face in faces {
        out.push('\n');
        let start = out.len();
        out.push_str(&indent_text);
        for (i, x) in face.iter().enumerate() {
            if i > 0 {
                out.push(' ');
            }
            out.push_str(buffer.format(*x));
        }
        if !fits(0, out.len() - start) {
            // Rare: a face longer than a line.
            out.truncate(start - 1);
            let mut wrap = Wrap::new(level, 0, true);
            wrap.break_line(out);
            for x in face {
                wrap.item(out, |o| push_i32(o, *x));
            }
        }
    }
}

/// An MFString: on one line when short and without line breaks, else one string per line.
pub(super) fn mf_string(out: &mut String, items: &[String], col: usize, level: Level) {
    if items.is_empty() {
        out.push_str("[]");
        return;
    }
    let one_line = fits(col + 3, items.iter().map(|s| s.len() + 3).sum::<usize>())
        && !items.iter().any(|s| s.contains(['\n', '\r']));
    if one_line {
        out.push('[');
        for s in items {
            out.push(' ');
            quote(out, s);
        }
        out.push_str(" ]");
        return;
    }
    out.push_str("[\n");
    for s in items {
        indent(out, level.next());
        quote(out, s);
        out.push('\n');
    }
    indent(out, level);
    out.push(']');
}

/// `width height components` and the pixels in hex, `2 * components` digits each (more when a
/// pixel has bits above its components, so that nothing is lost).
pub(super) fn push_image(out: &mut String, image: &Image, col: usize, level: Level) {
    let start = out.len();
    push_i32(out, image.width as i32);
    out.push(' ');
    push_i32(out, image.height as i32);
    out.push(' ');
    push_i32(out, image.components as i32);
    let digits = 2 * image.components.clamp(1, 4) as usize;
    let mut wrap = Wrap::new(level.next(), col + out.len() - start, false);
    for &pixel in &image.pixels {
        wrap.item(out, |o| push_hex(o, pixel, digits));
    }
}

pub(super) fn push_hex(out: &mut String, v: u32, min_digits: usize) {
    const HEX: &[u8; 16] = b"0123456789ABCDEF";
    let needed = (8 - v.leading_zeros() as usize / 4).max(min_digits);
    out.push_str("0x");
    for i in (0..needed).rev() {
        out.push(char::from(HEX[(v >> (4 * i)) as usize & 0xF]));
    }
}
