#!/usr/bin/env bash
# scripts/x3d-corpus.sh [REPORT.tsv]
#   The whole-corpus run of tests/x3d_corpus.rs: every valid corpus file converted to .x3d and
#   .x3dv, loaded in Castle's tovrmlx3d and X_ITE, rendered by view3dscene beside the original.
#   Release build; a line per file on stderr; the report (default target/x3d-corpus.tsv) has
#   one row per file: path, ok | known | fail, details. Takes about an hour on 2 cores.
#   Env: X3D_CORPUS_JOBS (default 2), X3D_CORPUS_PEERS (e.g. castle,xite: skip the renders).
set -eu
cd "$(dirname "$0")/.."
report="${1:-target/x3d-corpus.tsv}"
mkdir -p "$(dirname "$report")"
X3D_CORPUS=all X3D_CORPUS_REPORT="$(realpath -m "$report")" \
  cargo test --release --test x3d_corpus -- --nocapture
echo "report: $report"
