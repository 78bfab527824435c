//! `wrl fmt FILE|- [-o OUT] [--check]`

use crate::{Outcome, io};
use vrml_parser::Options;

/// Arguments of `wrl fmt`.
#[derive(clap::Args)]
pub struct Args {
    /// The file to format (`-` reads standard input).
    file: String,
    /// Where to write (default: standard output); `.gz` / `.wrz` are gzip-compressed.
    #[arg(short, long, value_name = "OUT")]
    output: Option<String>,
    /// Write nothing; exit 1 when the file is not in canonical form.
    #[arg(long)]
    check: bool,
    /// Read a file whose text is not UTF-8 by replacing the bad bytes.
    #[arg(long)]
    lossy: bool,
}

/// Format one file.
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
    let pretty = vrml_parser::canonical(&document);
    if args.check {
        if pretty == input.text {
            return Outcome::Clean;
        }
        eprintln!(
            "{}: not in canonical form (run `wrl fmt` on it)",
            input.name
        );
        return Outcome::Errors;
    }
    match io::write(args.output.as_deref(), &pretty) {
        Ok(()) => Outcome::Clean,
        Err(outcome) => outcome,
    }
}
