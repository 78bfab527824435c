//! What the test suites of every crate of the workspace share: where `../shared` (the corpus
//! and the peers) is, the corpus's expectations (`EXPECT.tsv`), where the installed peers
//! live, and how a test that cannot run says so. A dev-dependency only, never published: the
//! crates' own test folders cannot reach the root `tests/common` without a path include, and
//! each had grown its own copy of these lookups.
//!
//! A test that needs something absent prints `SKIPPED: ...` (through [`report`], which the
//! harness does not capture) and returns; it never passes silently.

use std::path::{Path, PathBuf};

/// Print a line that shows in the test run's output even when the harness captures output
/// (it captures the print macros, not direct writes): corpus counts and skips must be seen.
pub fn report(line: &str) {
    use std::io::Write;
    let _ = writeln!(std::io::stderr(), "{line}");
}

/// `../shared` beside the workspace (the corpus, the peers' scripts, the spec digests), as a
/// canonical path when it exists: tests compare paths below it (which corpus repository a file
/// is in), and a path spelt with `..` would not match the same folder spelt another way.
pub fn shared() -> PathBuf {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared");
    std::fs::canonicalize(&path).unwrap_or(path)
}

/// The shared corpus, or `None` with a `SKIPPED` line naming `what` did not run.
pub fn corpus(what: &str) -> Option<PathBuf> {
    let root = shared().join("corpus");
    if root.join("EXPECT.tsv").is_file() {
        Some(root)
    } else {
        report(&format!(
            "SKIPPED: ../shared/corpus is absent; {what} did not run"
        ));
        None
    }
}

/// One row of `EXPECT.tsv`.
pub struct Expect {
    /// The file, relative to the corpus.
    pub path: String,
    /// `valid`, `invalid`, `unknown-nodes`, ...
    pub expect: String,
    /// Why, in words (for invalid files, OpenVRML's message where it has one).
    pub reason: String,
}

/// The rows of the corpus's `EXPECT.tsv`.
pub fn expectations(corpus: &Path) -> Vec<Expect> {
    let text = std::fs::read_to_string(corpus.join("EXPECT.tsv")).expect("EXPECT.tsv is readable");
    text.lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let mut cols = l.split('\t');
            Expect {
                path: cols.next().unwrap_or_default().to_string(),
                expect: cols.next().unwrap_or_default().to_string(),
                reason: cols.next().unwrap_or_default().to_string(),
            }
        })
        .collect()
}

/// The corpus files expected to be one of `kinds` (`valid`, `unknown-nodes`...), in the
/// table's order.
pub fn files(corpus: &Path, kinds: &[&str]) -> Vec<String> {
    expectations(corpus)
        .into_iter()
        .filter(|e| kinds.contains(&e.expect.as_str()))
        .map(|e| e.path)
        .collect()
}

/// Where `../shared/peers/install.sh` installed the peers: `WRL_PEERS_HOME`, else
/// `~/.cache/wrl-peers`.
pub fn peers_home() -> Option<PathBuf> {
    std::env::var_os("WRL_PEERS_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache/wrl-peers")))
}

/// The peers' Python (with numpy and Pillow, for the picture comparisons), if installed.
pub fn peers_python() -> Option<PathBuf> {
    peers_home()
        .map(|h| h.join("venv/bin/python"))
        .filter(|p| p.is_file())
}
