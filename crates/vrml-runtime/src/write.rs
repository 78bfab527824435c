//! The resolved printer (in progress).
use crate::Scene;
/// Options of [`write`].
#[derive(Clone, Debug, Default)]
pub struct WriteOptions {
    /// Write fields equal to their defaults too.
    pub keep_defaults: bool,
}
/// Write a scene as VRML97 text.
pub fn write(_scene: &Scene, _options: &WriteOptions) -> String {
    String::new()
}
