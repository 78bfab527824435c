//! Shared by `check` and `expand`: resolving a parsed file with the file loader.

use crate::io::Input;
use std::path::{Path, PathBuf};
use vrml_runtime::{Diagnostic, FileLoader, Options, ResolveError, Resolved};

/// Options for the resolver that the commands share.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct ResolveArgs {
    /// Turn every warning of the resolver into an error (those of reading and parsing, such as
    /// bytes that are not UTF-8, stay warnings).
    #[arg(long)]
    pub strict: bool,
    /// The directory tree EXTERNPROTO files may be read from (default: the input file's
    /// directory). Nothing outside it is read, and nothing is fetched from the network.
    #[arg(long, value_name = "DIR", value_parser = existing_dir)]
    pub root: Option<PathBuf>,
    /// Do not let the native TriangleGrid and FractMountain take over nodes of those names.
    #[arg(long)]
    pub no_natives: bool,
    /// Read X3D content in VRML97 files with a warning instead of an error, and keep it: X3D
    /// field types and access keywords in PROTO, EXTERNPROTO and Script declarations,
    /// exposedField in a Script, fields an EXTERNPROTO does not declare, NULL in MFNode lists,
    /// IMPORT/EXPORT and ROUTEs to IMPORTed nodes, X3D's SFInt32 LOD.level_changed.
    #[arg(long)]
    pub allow_x3d: bool,
}

/// `--root`: a folder that exists (anything else is a usage error, not a warning per URL).
fn existing_dir(value: &str) -> Result<PathBuf, String> {
    let path = PathBuf::from(value);
    match std::fs::metadata(&path) {
        Ok(meta) if meta.is_dir() => Ok(path),
        Ok(_) => Err(format!("`{value}` is not a folder")),
        Err(e) => Err(format!("`{value}`: {e}")),
    }
}

/// The loader for the files `input` refers to (EXTERNPROTOs, Inlines, textures): the input's
/// directory tree, or `--root`.
pub fn loader(input: &Input, args: &ResolveArgs) -> FileLoader {
    let path = Path::new(&input.name);
    let root = args.root.clone().unwrap_or_else(|| match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    });
    FileLoader::new(root)
}

/// The location the loader resolves `input`'s relative URLs against: its canonical path, as
/// the loader names the files it reads (so that an Inline of the file itself is seen as the
/// cycle it is), or nothing for standard input.
pub fn location(input: &Input) -> String {
    match std::fs::canonicalize(&input.name) {
        Ok(p) if input.name != "<stdin>" => p.to_string_lossy().into_owned(),
        _ => String::new(),
    }
}

/// The resolver's options for `args`, with `loader`, at `location`.
fn options<'a>(
    args: &ResolveArgs,
    loader: &'a FileLoader,
    location: &'a str,
    parse: &vrml_parser::Options,
) -> Options<'a> {
    Options {
        strict: args.strict,
        natives: !args.no_natives,
        allow_x3d: args.allow_x3d,
        loader: Some(loader),
        location,
        parse: *parse,
        ..Options::default()
    }
}

/// Resolve `document` (read from `input` with `parse`); loaded files are read with the same
/// parser options.
pub fn resolve(
    input: &Input,
    document: &vrml_parser::Document,
    args: &ResolveArgs,
    parse: &vrml_parser::Options,
) -> Result<Resolved, ResolveError> {
    let loader = loader(input, args);
    let location = location(input);
    vrml_runtime::resolve(document, &options(args, &loader, &location, parse))
}

/// Resolve `document` and read its Inline worlds into it (`vrml_runtime::inline`), with the same
/// loader: the scene as one world, and what reading the Inlines found.
pub fn resolve_world(
    input: &Input,
    document: &vrml_parser::Document,
    args: &ResolveArgs,
    parse: &vrml_parser::Options,
) -> Result<(Resolved, Vec<Diagnostic>), ResolveError> {
    let loader = loader(input, args);
    let location = location(input);
    let options = options(args, &loader, &location, parse);
    let mut resolved = vrml_runtime::resolve(document, &options)?;
    let found = vrml_runtime::inline(&mut resolved, &options);
    Ok((resolved, found))
}
