//! `wrl expand FILE|- [-o OUT]`: the resolved, flattened scene.

use crate::io::InputArgs;
use crate::report::{ReportArgs, Reporter};
use crate::resolve::{ResolveArgs, resolve, resolve_world};
use crate::{Outcome, io};
use vrml_runtime::{Diagnostic, WriteOptions};

/// Arguments of `wrl expand`.
#[derive(clap::Args)]
pub struct Args {
    /// The file to expand (`-` reads standard input).
    file: String,
    /// Where to write (default: standard output), atomically; `.gz` / `.wrz` (any case) are
    /// gzip-compressed.
    #[arg(short, long, value_name = "OUT")]
    output: Option<String>,
    /// Write fields equal to their defaults too.
    #[arg(long)]
    keep_defaults: bool,
    /// Write one self-contained file: each Inline node becomes a Group of its file's content
    /// (bboxCenter and bboxSize kept), read through the sandboxed loader, nested Inlines too
    /// (depth and cycles limited as for EXTERNPROTO); DEF names are made unique.
    #[arg(long)]
    inline: bool,
    /// Expand only these native node types (`FractMountain`, `TriangleGrid`, comma-separated)
    /// and leave every other byte of the file as it was.
    #[arg(long, value_delimiter = ',', value_name = "TYPES")]
    only: Vec<String>,
    #[command(flatten)]
    input: InputArgs,
    #[command(flatten)]
    resolve: ResolveArgs,
    #[command(flatten)]
    report: ReportArgs,
}

/// Expand one file.
pub fn run(args: &Args) -> Outcome {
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
    if !args.only.is_empty() {
        return splice(&input, &document, &found, args, &mut reporter);
    }
    let resolved = match args.inline {
        true => resolve_world(&input, &document, &args.resolve, &options),
        false => resolve(&input, &document, &args.resolve, &options).map(|r| (r, Vec::new())),
    };
    let (resolved, inlined) = match resolved {
        Ok(world) => world,
        Err(e) => return reporter.unresolved(main, &found, &e),
    };
    reporter.report(
        main,
        &resolved.sources,
        found.iter().chain(&resolved.warnings).chain(&inlined),
    );
    if inlined.iter().any(|d| d.is_error()) {
        return Outcome::Errors;
    }
    let options = WriteOptions {
        keep_defaults: args.keep_defaults,
        ..WriteOptions::default()
    };
    match input
        .output(args.output.as_deref())
        .stream(|w| vrml_runtime::write_to(&resolved.scene, &options, w))
    {
        Ok(()) => Outcome::Clean,
        Err(outcome) => outcome,
    }
}

/// `--only`: the natives expanded in place, the rest of the file untouched (bytes that are not
/// UTF-8 included).
fn splice(
    input: &io::Input,
    document: &vrml_parser::Document,
    found: &[Diagnostic],
    args: &Args,
    reporter: &mut Reporter,
) -> Outcome {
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
    let main = (input.name.as_str(), input.text.as_str());
    match vrml_runtime::splice(document, &options, &kinds) {
        Ok(spliced) => {
            reporter.report(main, &[], found.iter().chain(&spliced.warnings));
            match input.output(args.output.as_deref()).write(&spliced.text) {
                Ok(()) => Outcome::Clean,
                Err(outcome) => outcome,
            }
        }
        Err(e) => {
            reporter.report(main, &e.sources, found.iter().chain(&e.errors));
            Outcome::Errors
        }
    }
}
