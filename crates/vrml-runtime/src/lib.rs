//! VRML97 runtime (work in progress).
pub mod native;
pub mod nodes;
