//! The resolved printer: a [`Scene`] back to VRML97 text. See [`write()`] for the layout and the
//! naming rules.
//!
//! Writing is two passes: a plan (which nodes are written, in which order, how often each is met,
//! the names: [`plan`]) and the text ([`body`]), one loop over a stack of tasks rather than a
//! recursion, so that a deep scene cannot overflow the stack. Values are laid out on lines by
//! [`layout`] with the packer that the canonical printer shares (`vrml_parser::write::layout`);
//! big arrays are formatted in chunks, on two threads unless [`WriteOptions::threads`] is 1
//! ([`chunks`]). The text goes into one `String` whose size is reserved up front; numbers are
//! formatted straight into it by the shared encoders of `vrml_parser::write`, without
//! allocating.

mod body;
mod chunks;
mod layout;
mod plan;
#[cfg(test)]
mod tests;

use crate::scene::Scene;
use body::{FLUSH_AT, Printer, Task, push_declaration};
use layout::{indent, line_width, mf_string};
use plan::Plan;
use vrml_parser::write::Level;

/// Options of [`write()`].
#[derive(Clone, Debug, Default)]
pub struct WriteOptions {
    /// Write fields equal to their defaults too (default false: leave them out).
    pub keep_defaults: bool,
    /// Threads the printer may use, as [`Options::threads`](crate::Options::threads) (default
    /// 0: what the machine has; 1: no thread is spawned). Only arrays of more than 65,536
    /// items use a second one; the text is the same either way.
    pub threads: usize,
}

/// Write a scene as VRML97 text that `vrml_parser::parse` reads and [`resolve`](crate::resolve)
/// turns back into the same scene. The output depends on the scene and the options only, and
/// writing it again after reading it back gives the same text.
///
/// ```
/// let source = "#VRML V2.0 utf8\nShape { geometry DEF B Box { size 1 1 1 } }\nShape { geometry USE B }\n";
/// let document = vrml_parser::parse(source).unwrap();
/// let scene = vrml_runtime::resolve(&document, &Default::default()).unwrap().scene;
/// let text = vrml_runtime::write(&scene, &Default::default());
/// assert_eq!(
///     text,
///     "#VRML V2.0 utf8\nShape {\n  geometry DEF B Box {\n    size 1 1 1\n  }\n}\nShape {\n  geometry USE B\n}\n"
/// );
/// ```
///
/// # Layout
/// * `#VRML V2.0 utf8`, then the root nodes in order, the hidden nodes (see below) and last the
///   ROUTEs, so that every ROUTE comes after both of its nodes (4.6). An unloaded EXTERNPROTO
///   with instances is declared just before the root that holds its first instance.
/// * A node is `Type {`, one field per line two spaces deeper, `}`; without fields `Type {}`.
/// * SF values stay on the field's line. MF values are `[]` when empty and `[ a b ]` on the
///   field's line when that fits in 80 columns; otherwise `[`, the items packed into lines of 80
///   columns one level deeper, `]`. Tuples (MFVec3f, MFColor, MFRotation, MFVec2f) are separated
///   by commas (`x y z, x y z`). In an MFInt32 field whose name ends in `Index` (coordIndex,
///   colorIndex...) a line ends after each `-1`, so that each face is a line. MFString and MFNode
///   put one item per line (MFNode always in brackets). An SFImage is `width height components`
///   and the pixels in hex, `2 * components` digits each (`0xFF0000` is a red RGB pixel, `0x80`
///   a grey one-component pixel), wrapped like numbers.
/// * Floats are the shortest text that reads back to the same value
///   ([`push_f32`](vrml_parser::write::push_f32)); strings keep their line breaks.
/// * Fields equal to the built-in default are left out, unless [`WriteOptions::keep_defaults`].
///   A Script writes its declarations first, in order (`eventIn SFTime touch`,
///   `field SFNode target USE T`; a declared field always has its value), then `url`,
///   `directOutput` and `mustEvaluate` like built-in fields. An instance of an unloaded
///   EXTERNPROTO writes the fields its file gave. A node of unknown type, and a browser
///   extension field, write their [`Kept`](crate::Kept) fields in order: text as it was written, one field a
///   line, and node values like any others.
///
/// # Names
/// A node gets a DEF name where one is needed: where it is shared (met more than once from the
/// roots, the hidden nodes and SFNode/MFNode fields) or is the end of a ROUTE. Its first
/// occurrence in print order is `DEF name`, the later ones `USE name` (so a Script field may
/// point back at its own Script). A node keeps the name it had in its file when that name is
/// unique among the names written; a node that needs a name but has none, or whose name another
/// node took first in print order, gets a generated one (`Name_2`, `Name_3`... or `_1`, `_2`...)
/// that equals no node's own name and no word of a kept text. A node that is neither
/// shared nor routed is written without a name: the flat scene has no use for it. Names that are
/// not valid Ids (A.3) or are keywords are replaced like missing ones.
///
/// # Hidden nodes
/// [`Scene::hidden`] nodes exist and run but are not rendered (4.8.3), so they are written as
/// the choices of a `Switch` that shows none (`whichChoice -1`, its default, so the Switch reads
/// back as an ordinary one and writes the same). It gets no name: nothing refers to it. A ROUTE
/// end that is neither a root, nor below one, nor hidden goes there too, so that every ROUTE
/// has its nodes. `choice` holds children nodes only (Table 4.3), so a hidden node of another
/// type stands in a holder of its own that gives it a field of its type: a geometry in
/// `Shape { geometry … }`; an Appearance in `Shape { appearance … }`; a Material, texture or
/// TextureTransform in `Shape { appearance Appearance { material … } }` (`texture`,
/// `textureTransform`); a Coordinate, Color, Normal or TextureCoordinate in
/// `Shape { geometry IndexedFaceSet { coord … } }` (`color`, `normal`, `texCoord`), which has
/// no faces; a FontStyle in `Shape { geometry Text { fontStyle … } }`, which has no strings; an
/// AudioClip in `Sound { source … }`. Nothing of them is shown or heard: the Switch shows none.
///
/// # Limits
/// Node ids outside [`Scene::nodes`] are left out (NULL in an SFNode, skipped in an MFNode,
/// the ROUTE dropped). A kept text is not read (only an unknown node's interface declarations
/// can hold nodes as text): a `USE` in one of a node outside that had to be renamed no longer
/// finds it. Infinities and NaN, which VRML cannot spell, are written
/// as the largest finite value and `0`.
pub fn write(scene: &Scene, options: &WriteOptions) -> String {
    let mut bytes = Vec::new();
    // Writing into a Vec fails only when a worker thread panicked, a bug of this crate: with
    // no error in this signature, that panic goes on here rather than give text with a part
    // missing ([`write_to`] returns it as an error). The printer writes only str pieces.
    if let Err(e) = write_to(scene, options, &mut bytes) {
        panic!("vrml_runtime::write: {e}");
    }
    String::from_utf8(bytes).unwrap_or_default()
}

/// [`write()`] into an `io::Write`, a megabyte at a time: a scene with millions of points (an
/// expanded mountain) is never held twice, as a scene and as one big string.
pub fn write_to(
    scene: &Scene,
    options: &WriteOptions,
    sink: &mut dyn std::io::Write,
) -> std::io::Result<()> {
    let plan = Plan::new(scene, options);
    let mut out = String::with_capacity(plan.size.min(FLUSH_AT * 2));
    out.push_str("#VRML V2.0 utf8\n");
    let mut printer = Printer {
        plan: &plan,
        written: vec![false; plan.len()],
        out,
        tasks: Vec::new(),
        sink,
        failed: None,
    };
    // Only the unloaded EXTERNPROTOs that have instances, each before its first one: one met
    // only in a PROTO nobody instantiated has no place in a flat scene.
    for (position, &root) in scene.roots.iter().enumerate() {
        for &i in plan.extern_before.get(position).into_iter().flatten() {
            push_externproto(&mut printer.out, &scene.extern_protos[i]);
        }
        if printer.plan.node(root).is_some() {
            printer.run(Task::Node(root, Level(0)));
        }
    }
    if let Some(uses) = plan.extern_before.get(scene.roots.len()) {
        for &i in uses {
            push_externproto(&mut printer.out, &scene.extern_protos[i]);
        }
    }
    if let Some(switch) = printer.plan.switch {
        printer.run(Task::Node(switch, Level(0)));
    }
    let Printer {
        mut out,
        sink,
        failed,
        ..
    } = printer;
    if let Some(e) = failed {
        return Err(e);
    }
    for route in &scene.routes {
        let (Some(from), Some(to)) = (plan.name(route.from), plan.name(route.to)) else {
            // An end outside the arena: there is no node to name.
            continue;
        };
        out.push_str("ROUTE ");
        out.push_str(from);
        out.push('.');
        out.push_str(&route.from_field);
        out.push_str(" TO ");
        out.push_str(to);
        out.push('.');
        out.push_str(&route.to_field);
        out.push('\n');
    }
    for statement in &scene.x3d {
        if let Some(line) = statement.classic(|id| plan.name(id)) {
            out.push_str(&line);
            out.push('\n');
        }
    }
    sink.write_all(out.as_bytes())
}

/// `EXTERNPROTO Name [ interface ] [ urls ]` on lines of their own.
fn push_externproto(out: &mut String, decl: &crate::scene::ExternProtoDecl) {
    out.push_str("EXTERNPROTO ");
    out.push_str(&decl.name);
    if decl.interface.is_empty() {
        out.push_str(" []");
    } else {
        out.push_str(" [\n");
        for d in &decl.interface {
            indent(out, Level(1));
            push_declaration(out, d);
            out.push('\n');
        }
        out.push(']');
    }
    out.push(' ');
    let col = line_width(out);
    mf_string(out, &decl.urls, col, Level(0));
    out.push('\n');
}
