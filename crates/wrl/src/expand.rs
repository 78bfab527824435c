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
    let document = match vrml_parser::parse_with(&input.text, &options) {
        Ok(document) => document,
        Err(error) => {
            eprint!("{}", error.render(&input.text, &input.name));
            return Outcome::Errors;
        }
    };
    let resolved = match resolve(&input, &document, &args.resolve) {
        Ok(resolved) => resolved,
        Err(e) => {
            report(&input, &e.errors, &e.sources);
            report(&input, &e.warnings, &e.sources);
            return Outcome::Errors;
        }
    };
    report(&input, &resolved.warnings, &resolved.sources);
    let text = vrml_runtime::write(
        &resolved.scene,
        &WriteOptions {
            keep_defaults: args.keep_defaults,
        },
    );
    match io::write(args.output.as_deref(), &text) {
        Ok(()) => Outcome::Clean,
        Err(outcome) => outcome,
    }
}
