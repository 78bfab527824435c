//! `wrl check FILE...`

use crate::{Outcome, io};
use vrml_parser::Options;

/// Arguments of `wrl check`.
#[derive(clap::Args)]
pub struct Args {
    /// Files to check (`-` reads standard input).
    #[arg(required = true)]
    files: Vec<String>,
    /// Read files whose text is not UTF-8 (Latin-1, Shift-JIS) by replacing the bad bytes.
    #[arg(long)]
    lossy: bool,
}

/// Check every file, print its diagnostics, return the worst outcome.
pub fn run(args: &Args) -> Outcome {
    let options = Options {
        lossy_utf8: args.lossy,
        ..Options::default()
    };
    let mut worst = Outcome::Clean;
    for path in &args.files {
        let outcome = match io::read(path, &options) {
            Err(outcome) => outcome,
            Ok(input) => match vrml_parser::parse_with(&input.text, &options) {
                Ok(document) => {
                    for warning in &document.warnings {
                        eprint!("{}", warning.render(&input.text, &input.name));
                    }
                    Outcome::Clean
                }
                Err(error) => {
                    eprint!("{}", error.render(&input.text, &input.name));
                    Outcome::Errors
                }
            },
        };
        worst = worst.max(outcome);
    }
    worst
}
