//! `wrl`: check, format, expand, convert and edit VRML97 files, count what they draw, and
//! generate fractal mountains.
//!
//! Exit codes, for every subcommand: 0 when all is well (warnings allowed), 1 when an input has
//! an error, 2 on a usage or I/O error.

// One `unsafe` call, in `malloc` (the allocator's setting); nothing else may use it.
#![deny(unsafe_code)]

mod check;
mod convert;
mod expand;
mod fmt;
mod io;
mod malloc;
mod mountain;
mod render;
mod report;
mod resolve;
mod set;
mod stats;
mod tessellate;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Check, format and expand VRML97 (.wrl) files.
#[derive(Parser)]
#[command(name = "wrl", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Check files: syntax, node types, field values, DEF/USE, PROTOs, EXTERNPROTOs, ROUTEs.
    ///
    /// Prints every error and warning as `path:line:col: error: message` with the source line
    /// (the first 10 of each kind per file, then how many more; --all-diagnostics shows all),
    /// or with --message-format json one JSON object per line on standard output. Reads .wrl,
    /// .wrl.gz and .wrz (gzip is recognised by its content); bytes that are not UTF-8 are kept,
    /// with a warning, or decoded with --encoding. Exits 0 when every file is clean (warnings
    /// allowed), 1 when any has an error, 2 on usage and I/O errors.
    Check(check::Args),
    /// Write the resolved scene: PROTOs and EXTERNPROTOs expanded, native TriangleGrid and
    /// FractMountain generated, defaults left out, DEF names only where a node is shared or routed.
    ///
    /// Writes to standard output, or to OUT atomically (gzip-compressed when OUT ends in .gz or
    /// .wrz, any case). EXTERNPROTO files are read only from the input's directory tree (or
    /// --root), never from the network; one that cannot be loaded is kept, with a warning.
    Expand(expand::Args),
    /// Write a complete scene with a fractal mountain: viewpoint, navigation, lights, sky and the
    /// generated geometry (or, with --keep, the tiny scene with its FractMountain node).
    ///
    /// The defaults make a handsome mountain; the same seed gives the same bytes on every machine.
    /// Every number is checked first: a value out of range is a usage error naming the flag.
    Mountain(mountain::Args),
    /// Print files in the canonical form: one field per line, two-space indentation, numbers
    /// as written and wrapped to 80 columns, comments kept.
    ///
    /// One file goes to standard output, or to OUT atomically (gzip-compressed when OUT ends in
    /// .gz or .wrz, any case). With --check, writes nothing, names each file that is not in
    /// canonical form and exits 1 if there is one; with --write, formats each file in place.
    Fmt(fmt::Args),
    /// Draw the scene into a PNG file with the software renderer: no GPU, no display.
    ///
    /// The camera is the first Viewpoint (or --viewpoint, or the spec's default viewer), with
    /// --fit framing the whole world; lighting follows the VRML97 model (4.14), with textures
    /// read from the input's directory tree (or --root), Background and Fog.
    Render(render::Args),
    /// Set fields of DEF'd nodes and change nothing else: comments, formatting, PROTOs stay
    /// byte for byte.
    ///
    /// Each NAME is a DEF name of the file's top level (the last DEF of it), VALUE a field value
    /// in VRML syntax: `wrl set scene.wrl T.translation='1 2 3' M.diffuseColor='1 0 0'`. A
    /// value replaces the old value's bytes; a field not given yet is added on its own line,
    /// indented like the node's fields. The edited file is resolved: a value of the wrong type
    /// or count, an unknown field, any error the file did not have, exits 1 and writes nothing.
    /// Writes to standard output, to OUT (gzip when it ends in .gz or .wrz), or with
    /// --in-place replaces FILE; files are written atomically, bytes that are not UTF-8 kept.
    Set(set::Args),
    /// Print what a scene holds and draws: node counts by type, Shapes, triangles, line
    /// segments, points, total surface area and bounding box in world space, and what was
    /// skipped and why.
    ///
    /// Geometry is tessellated as ISO/IEC 14772-1 clause 6 defines it (Cone, Cylinder and
    /// Sphere with --segments facets around). Warnings about bad geometry go to standard error.
    /// With --json, the keys `nodes`, `triangles`, `segments`, `points`, `area` and `bbox` are
    /// a stable contract.
    Stats(stats::Args),
    /// Write a file in another format, chosen by the output's extension: X3D XML (.x3d),
    /// X3D classic VRML (.x3dv), gzipped (.x3dz, .x3dvz); glTF 2.0 (.glb, .gltf), Wavefront
    /// OBJ with its MTL beside it (.obj), binary STL (.stl), binary PLY with vertex colours
    /// (.ply).
    ///
    /// The file is checked first (its errors stop the conversion). For X3D, by default the
    /// scene is written as the file has it: PROTOs, EXTERNPROTOs, DEF/USE, ROUTEs and comments
    /// kept; with --expand, the flattened scene of `wrl expand`. The mesh formats hold every
    /// Shape's triangles (and, where the format can, lines and points) in world space, Inline
    /// worlds included, tessellated as `wrl stats` does (--segments, --stacks); what a format
    /// cannot hold is a warning.
    Convert(convert::Args),
}

/// How a run ended, most serious last.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Outcome {
    /// Nothing wrong.
    Clean = 0,
    /// An input has errors (or is not formatted, for `fmt --check`).
    Errors = 1,
    /// A usage or I/O error.
    Failed = 2,
}

fn main() -> ExitCode {
    malloc::keep_freed_memory();
    let cli = Cli::parse();
    let outcome = match cli.command {
        Command::Check(args) => check::run(&args),
        Command::Fmt(args) => fmt::run(&args),
        Command::Expand(args) => expand::run(&args),
        Command::Mountain(args) => mountain::run(&args),
        Command::Render(args) => render::run(&args),
        Command::Set(args) => set::run(&args),
        Command::Stats(args) => stats::run(&args),
        Command::Convert(args) => convert::run(&args),
    };
    ExitCode::from(outcome as u8)
}
