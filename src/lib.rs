//! Shared helpers for the integration tests and benchmarks of the wrl workspace.
//! The library code lives in `crates/`; this package only holds `tests/` and `benches/`.
