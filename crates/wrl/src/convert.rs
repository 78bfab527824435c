//! `wrl convert FILE -o OUT [--expand]`: the scene in another format, chosen by OUT's
//! extension. Each format family is one arm of [`Format`]; the input is read, parsed and
//! resolved once here (its errors stop the conversion), then the arm writes.
//!
//! X3D is written from the document (or the resolved scene with `--expand`). The mesh formats
//! (glTF, OBJ, STL, PLY) are written from the scene with its Inline worlds grafted in
//! (`vrml_runtime::inline`), tessellated once (`vrml_geometry::tessellate`, `--segments` and
//! `--stacks` as in `wrl stats`); the syntax tree is dropped before tessellating, since nothing
//! after resolving needs it. Textures are read through the same sandboxed loader as Inlines.

use crate::io::{Input, InputArgs};
use crate::report::{ReportArgs, Reporter};
use crate::resolve::{ResolveArgs, loader, location, resolve, resolve_world};
use crate::tessellate::{Failure, GeometryArgs, release, tessellate};
use crate::{Outcome, io};
use std::path::Path;
use vrml_export::gltf::Container;
use vrml_runtime::{Diagnostic, Resolved};
use vrml_x3d::Encoding;

/// Arguments of `wrl convert`.
#[derive(clap::Args)]
pub struct Args {
    /// The file to convert (`-` reads standard input).
    file: String,
    /// Where to write, atomically; the extension chooses the format: `.x3d` (X3D XML
    /// encoding), `.x3dv` (X3D classic VRML encoding), `.x3dz` / `.x3dvz` (the same,
    /// gzip-compressed), `.glb` / `.gltf` (glTF 2.0, binary or JSON), `.obj` (Wavefront OBJ,
    /// with its materials in OUT's name with `.mtl`, written beside it), `.stl` (binary STL),
    /// `.ply` (binary little-endian PLY with vertex colours). The mesh formats hold the
    /// triangles, lines and points of every Shape in world space (Inline worlds included).
    #[arg(short, long, value_name = "OUT")]
    output: String,
    /// X3D only: write the flattened scene (PROTOs expanded, natives generated, as `wrl
    /// expand`) instead of the scene as written (PROTOs, DEF/USE, ROUTEs and comments kept).
    #[arg(long)]
    expand: bool,
    /// Mesh formats: how to tessellate.
    #[command(flatten)]
    geometry: GeometryArgs,
    #[command(flatten)]
    input: InputArgs,
    #[command(flatten)]
    resolve: ResolveArgs,
    #[command(flatten)]
    report: ReportArgs,
}

/// The output formats, by extension.
enum Format {
    /// X3D, ISO/IEC 19776-1 or -2.
    X3d { encoding: Encoding, gzip: bool },
    /// Triangles, lines and points in world space.
    Mesh(Mesh),
}

/// The formats written from the tessellated scene.
#[derive(Clone, Copy)]
enum Mesh {
    Gltf(Container),
    Obj,
    Stl,
    Ply,
}

impl Format {
    fn from_path(path: &str) -> Option<Format> {
        let extension = path.rsplit_once('.')?.1.to_ascii_lowercase();
        let x3d = |encoding, gzip| Some(Format::X3d { encoding, gzip });
        match extension.as_str() {
            "x3d" => x3d(Encoding::Xml, false),
            "x3dz" => x3d(Encoding::Xml, true),
            "x3dv" => x3d(Encoding::Classic, false),
            "x3dvz" => x3d(Encoding::Classic, true),
            "glb" => Some(Format::Mesh(Mesh::Gltf(Container::Binary))),
            "gltf" => Some(Format::Mesh(Mesh::Gltf(Container::Json))),
            "obj" => Some(Format::Mesh(Mesh::Obj)),
            "stl" => Some(Format::Mesh(Mesh::Stl)),
            "ply" => Some(Format::Mesh(Mesh::Ply)),
            _ => None,
        }
    }
}

/// Convert one file.
pub fn run(args: &Args) -> Outcome {
    let Some(format) = Format::from_path(&args.output) else {
        eprintln!(
            "wrl: cannot tell the format of `{}` from its extension (.x3d, .x3dv, .x3dz, .x3dvz, .glb, .gltf, .obj, .stl, .ply)",
            args.output
        );
        return Outcome::Failed;
    };
    if args.expand && matches!(format, Format::Mesh(_)) {
        eprintln!(
            "wrl: --expand is for X3D output; `{}` is written from the tessellated scene",
            args.output
        );
        return Outcome::Failed;
    }
    let options = args.input.options();
    let mut reporter = Reporter::new(&args.report);
    let mut input = match io::read(&args.file, &options, &mut reporter) {
        Ok(input) => input,
        Err(outcome) => return outcome,
    };
    let (document, found) = match input.parse(&options, &mut reporter) {
        Ok(parsed) => parsed,
        Err(outcome) => return outcome,
    };
    let main = (input.name.as_str(), input.text.as_str());
    if let Format::Mesh(mesh) = format {
        let (resolved, inlined) = match resolve_world(&input, &document, &args.resolve, &options) {
            Ok(world) => world,
            Err(e) => return reporter.unresolved(main, &found, &e),
        };
        // The syntax tree has done its work: the scene owns everything the writers need, and a
        // big mesh's tree is worth freeing before the meshes are built.
        drop(document);
        let all = found.iter().chain(&resolved.warnings).chain(&inlined);
        reporter.report(main, &resolved.sources, all);
        if inlined.iter().any(|d| d.is_error()) {
            return Outcome::Errors;
        }
        let outcome = write_mesh(args, mesh, &mut input, &options, &resolved, &mut reporter);
        // Nor the scene (see `write_mesh`).
        std::mem::forget(resolved);
        return outcome;
    }
    let x3d_options = vrml_x3d::Options::default();
    // The conversion as written reads the syntax tree, not the resolved scene: it runs beside
    // the check (a big file's resolve and conversion each take a core), and is dropped if the
    // check fails.
    let (resolved, converted) = std::thread::scope(|s| {
        let converted =
            (!args.expand).then(|| s.spawn(|| vrml_x3d::convert(&document, &x3d_options)));
        let resolved = resolve(&input, &document, &args.resolve, &options);
        let converted =
            converted.map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)));
        (resolved, converted)
    });
    let resolved = match resolved {
        Ok(resolved) => resolved,
        Err(e) => return reporter.unresolved(main, &found, &e),
    };
    match format {
        Format::Mesh(_) => unreachable!("written above"),
        Format::X3d { encoding, gzip } => {
            let (x3d, warnings) = match converted {
                None => (vrml_x3d::flatten(&resolved.scene, &x3d_options), Vec::new()),
                Some(converted) => (converted.x3d, converted.warnings),
            };
            let all = found.iter().chain(&resolved.warnings).chain(&warnings);
            reporter.report(main, &resolved.sources, all);
            // X3D is UTF-8: bytes kept from an input in another encoding are not given back.
            let output = io::Output {
                path: Some(&args.output),
                keep: false,
                gzip,
            };
            match output.stream(|w| vrml_x3d::write_to(&x3d, encoding, w)) {
                Ok(()) => Outcome::Clean,
                Err(outcome) => outcome,
            }
        }
    }
}

/// Tessellate the resolved scene and write it in a mesh format. The input's text is let go
/// of meanwhile ([`release`]).
fn write_mesh(
    args: &Args,
    format: Mesh,
    input: &mut Input,
    parse: &vrml_parser::Options,
    resolved: &Resolved,
    reporter: &mut Reporter,
) -> Outcome {
    let released = release(input);
    let input = &*input;
    let mut warnings: Vec<Diagnostic> = Vec::new();
    let show = |reporter: &mut Reporter, warnings: &[Diagnostic]| {
        if !warnings.is_empty() {
            let text = released.text(input, parse);
            reporter.report((&input.name, &text), &resolved.sources, warnings);
        }
    };
    let scene = &resolved.scene;
    let mut tessellation = match tessellate(scene, &args.geometry) {
        Ok(t) => t,
        Err(Failure::At(d)) => {
            show(reporter, std::slice::from_ref(&d));
            return Outcome::Errors;
        }
        Err(Failure::Scene(message)) => {
            eprintln!("{}: error: {message}", input.name);
            return Outcome::Errors;
        }
    };
    warnings.append(&mut tessellation.warnings);
    let loader = loader(input, &args.resolve);
    let location = location(input);
    let options = vrml_export::Options {
        loader: Some(&loader),
        location: &location,
        ..vrml_export::Options::default()
    };
    let output = io::Output {
        path: Some(&args.output),
        keep: false,
        gzip: false,
    };
    // The writers' own error (a format too small for the scene) goes out as an I/O error of the
    // output, named with it.
    let mut report = vrml_export::Report::default();
    let mut mtl_text = Vec::new();
    let mtl_path = Path::new(&args.output).with_extension("mtl");
    let written = output.stream(|w| {
        let result = match format {
            Mesh::Gltf(container) => {
                vrml_export::gltf::write(scene, &tessellation, &options, container, w)
            }
            Mesh::Stl => vrml_export::write_stl(scene, &tessellation, w),
            Mesh::Ply => vrml_export::write_ply(scene, &tessellation, w),
            Mesh::Obj => {
                let name = mtl_path.file_name().unwrap_or_default().to_string_lossy();
                let folder = output_folder(&args.output);
                let mtl = vrml_export::Mtl {
                    name: &name,
                    folder: &folder,
                    out: &mut mtl_text,
                };
                vrml_export::write_obj(scene, &tessellation, &options, w, mtl)
            }
        };
        match result {
            Ok(r) => {
                report = r;
                Ok(())
            }
            Err(vrml_export::Error::Io(e)) => Err(e),
            Err(e) => Err(std::io::Error::other(e.to_string())),
        }
    });
    warnings.append(&mut report.warnings);
    // The process ends next: a big scene's meshes are not worth freeing piece by piece (as
    // `check` leaves its scene), unless warnings are to be shown, which may read the input
    // again.
    if warnings.is_empty() {
        std::mem::forget(tessellation);
    } else {
        drop(tessellation);
    }
    show(reporter, &warnings);
    if let Err(outcome) = written {
        return outcome;
    }
    if let Mesh::Obj = format {
        // The materials, beside the OBJ (small: one entry per Appearance), also atomically.
        let mtl_name = mtl_path.to_string_lossy();
        let mtl = io::Output {
            path: Some(&mtl_name),
            keep: false,
            gzip: false,
        };
        if let Err(outcome) = mtl.stream(|w| w.write_all(&mtl_text)) {
            return outcome;
        }
    }
    Outcome::Clean
}

/// The absolute folder `output` is written to, for texture paths relative to it (empty when
/// it cannot be found: the paths are then absolute).
fn output_folder(output: &str) -> String {
    let folder = match Path::new(output).parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    std::fs::canonicalize(folder)
        .map(|p| p.to_string_lossy().into_owned())
        .unwrap_or_default()
}
