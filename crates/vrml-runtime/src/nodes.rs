//! Built-in node interfaces (in progress).
