//! VRML97 parser (work in progress).
mod types;
pub use types::{AccessKind, FieldType};
