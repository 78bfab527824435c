//! The library's own threads: how many a pass may use ([`Options::threads`](crate::Options)),
//! and the one way they are spawned, so that `threads: 1` provably spawns none.
//!
//! Two passes use a second thread, and only on big arrays: typing converts the second half of
//! a big number run, the resolved printer formats every other chunk of a big array. Both are
//! scoped threads, joined before the pass goes on. A worker that panics (a bug of this crate)
//! makes its pass fail with an error that says so, never a value or text with a part missing.

use std::thread::{Scope, ScopedJoinHandle};

/// The threads a pass may use for the setting `threads` (0: what the machine has).
pub(crate) fn threads(threads: usize) -> usize {
    match threads {
        0 => std::thread::available_parallelism().map_or(1, |n| n.get()),
        n => n,
    }
}

#[cfg(test)]
thread_local! {
    /// Workers spawned from this thread, for the tests of `threads: 1`.
    static SPAWNED: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
    /// Make the workers spawned from this thread panic, for the tests of what a panicking
    /// worker gives.
    pub(crate) static PANIC: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Workers spawned from the calling thread so far (tests only).
#[cfg(test)]
pub(crate) fn spawned() -> usize {
    SPAWNED.with(|s| s.get())
}

/// Run `work` on a worker thread named `name` in `scope`; `None` when the system refuses a
/// thread (the caller then does the work itself).
pub(crate) fn spawn<'scope, T: Send + 'scope>(
    scope: &'scope Scope<'scope, '_>,
    name: &str,
    work: impl FnOnce() -> T + Send + 'scope,
) -> Option<ScopedJoinHandle<'scope, T>> {
    #[cfg(test)]
    SPAWNED.with(|s| s.set(s.get() + 1));
    #[cfg(test)]
    let work = {
        let panic = PANIC.with(|p| p.get());
        move || {
            assert!(!panic, "a worker panics, as the test asked");
            work()
        }
    };
    std::thread::Builder::new()
        .name(name.to_string())
        .spawn_scoped(scope, work)
        .ok()
}
