//! Typing syntax values into field values (in progress).
