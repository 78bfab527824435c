//! Low-level encoders shared by every printer.
