//! Loading EXTERNPROTO files (in progress).
/// A loaded file.
#[derive(Clone, Debug)]
pub struct Loaded {
    /// Where it was found (the key for caching and cycles, and the base for its own relative URLs).
    pub location: String,
    /// Its bytes.
    pub bytes: Vec<u8>,
}
/// Why a URL could not be loaded.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct LoadError(pub String);
/// Fetches the files EXTERNPROTO URLs name.
pub trait Loader {
    /// Load `url` relative to `base` (the location of the referring file).
    fn load(&self, base: &str, url: &str) -> Result<Loaded, LoadError>;
}
/// The default loader: local files under one directory.
#[derive(Clone, Debug)]
pub struct FileLoader {
    /// The directory tree it may read.
    pub root: std::path::PathBuf,
}
impl Loader for FileLoader {
    fn load(&self, _base: &str, url: &str) -> Result<Loaded, LoadError> {
        Err(LoadError(format!("not implemented: {url}")))
    }
}
