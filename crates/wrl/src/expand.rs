//! `wrl expand FILE|- [-o OUT]`: the resolved, flattened scene.

use crate::resolve::{ResolveArgs, report, resolve};
use crate::{Outcome, io};
use vrml_parser::Options;
use vrml_runtime::WriteOptions;

/// Arguments of `wrl expand`.
#[derive(clap::Args)]
pub struct Args {
    /// The file to expand (`-` reads standard input).
    file: String,
    /// Where to write (default: standard output); `.gz` / `.wrz` are gzip-compressed.
    #[arg(short, long, value_name = "OUT")]
    output: Option<String>,
    /// Write fields equal to their defaults too.
    #[arg(long)]
    keep_defaults: bool,
    /// Expand only these native node types (`FractMountain`, `TriangleGrid`, comma-separated)
    /// and leave every other byte of the file as it was.
    #[arg(long, value_delimiter = ',', value_name = "TYPES")]
    only: Vec<String>,
    /// Read a file whose text is not UTF-8 by replacing the bad bytes.
    #[arg(long)]
    lossy: bool,
    #[command(flatten)]
    resolve: ResolveArgs,
}

/// Expand one file.
pub fn run(args: &Args) -> Outcome {
    let options = Options {
        lossy_utf8: args.lossy,
        ..Options::default()
    };
    let input = match io::read(&args.file, &options) {
        Ok(input) => input,
        Err(outcome) => return outcome,
    };
    let document = match input.parse(&options) {
        Ok(document) => document,
        Err(outcome) => return outcome,
    };
    if !args.only.is_empty() {
        return splice(&input, &document, args);
    }
    let resolved = match resolve(&input, &document, &args.resolve) {
        Ok(resolved) => resolved,
        Err(e) => {
            report(&input, &e.errors, &e.sources);
            report(&input, &e.warnings, &e.sources);
            return Outcome::Errors;
        }
    };
    report(&input, &resolved.warnings, &resolved.sources);
    let options = WriteOptions {
        keep_defaults: args.keep_defaults,
    };
    match io::stream(args.output.as_deref(), |w| {
        vrml_runtime::write_to(&resolved.scene, &options, w)
    }) {
        Ok(()) => Outcome::Clean,
        Err(outcome) => outcome,
    }
}

/// `--only`: the natives expanded in place, the rest of the file untouched.
fn splice(input: &io::Input, document: &vrml_parser::Document, args: &Args) -> Outcome {
    let mut kinds = Vec::new();
    for name in &args.only {
        match name.as_str() {
            "FractMountain" => kinds.push(vrml_runtime::NativeKind::FractMountain),
            "TriangleGrid" => kinds.push(vrml_runtime::NativeKind::TriangleGrid),
            other => {
                eprintln!("wrl: --only takes FractMountain and TriangleGrid, not `{other}`");
                return Outcome::Failed;
            }
        }
    }
    let options = vrml_runtime::Options {
        strict: args.resolve.strict,
        ..vrml_runtime::Options::default()
    };
    match vrml_runtime::splice(document, &options, &kinds) {
        Ok(spliced) => {
            report(input, &spliced.warnings, &[]);
            match io::write(args.output.as_deref(), &spliced.text) {
                Ok(()) => Outcome::Clean,
                Err(outcome) => outcome,
            }
        }
        Err(e) => {
            report(input, &e.errors, &e.sources);
            Outcome::Errors
        }
    }
}
