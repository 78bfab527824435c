//! `wrl convert FILE -o OUT [--expand]`: the scene in another format, chosen by OUT's
//! extension. Each format family is one arm of [`Format`]; the input is read, parsed and
//! resolved once here (its errors stop the conversion), then the arm writes.

use crate::io::InputArgs;
use crate::report::{ReportArgs, Reporter};
use crate::resolve::{ResolveArgs, resolve};
use crate::{Outcome, io};
use vrml_x3d::Encoding;

/// Arguments of `wrl convert`.
#[derive(clap::Args)]
pub struct Args {
    /// The file to convert (`-` reads standard input).
    file: String,
    /// Where to write, atomically; the extension chooses the format: `.x3d` (X3D XML
    /// encoding), `.x3dv` (X3D classic VRML encoding), `.x3dz` / `.x3dvz` (the same,
    /// gzip-compressed).
    #[arg(short, long, value_name = "OUT")]
    output: String,
    /// Write the flattened scene (PROTOs expanded, natives generated, as `wrl expand`) instead
    /// of the scene as written (PROTOs, DEF/USE, ROUTEs and comments kept).
    #[arg(long)]
    expand: bool,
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
            _ => None,
        }
    }
}

/// Convert one file.
pub fn run(args: &Args) -> Outcome {
    let Some(format) = Format::from_path(&args.output) else {
        eprintln!(
            "wrl: cannot tell the format of `{}` from its extension (.x3d, .x3dv, .x3dz, .x3dvz)",
            args.output
        );
        return Outcome::Failed;
    };
    let options = args.input.options();
    let mut reporter = Reporter::new(&args.report);
    let input = match io::read(&args.file, &options, &mut reporter) {
        Ok(input) => input,
        Err(outcome) => return outcome,
    };
    let (document, found) = match input.parse(&options, &mut reporter) {
        Ok(parsed) => parsed,
        Err(outcome) => return outcome,
    };
    let main = (input.name.as_str(), input.text.as_str());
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
        Err(e) => {
            let all = found.iter().chain(&e.errors).chain(&e.warnings);
            reporter.report(main, &e.sources, all);
            return Outcome::Errors;
        }
    };
    match format {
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
