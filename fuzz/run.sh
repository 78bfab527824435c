#!/usr/bin/env bash
# fuzz/run.sh TARGET [SECONDS]: run one fuzz target (parse, resolve, splice, roundtrip), or
# `all` of them one after the other, for SECONDS each (default 60), seeded with the fixtures and
# ../shared/corpus (when present).
# cargo-fuzz wants a nightly compiler for its flags; RUSTC_BOOTSTRAP=1 lets the stable one
# accept them. Crashes land in fuzz/artifacts/TARGET/; keep each as a regression fixture.
set -euo pipefail
cd "$(dirname "$0")"
target="${1:?usage: fuzz/run.sh parse|resolve|splice|roundtrip|all [SECONDS]}"
seconds="${2:-60}"
if [ "$target" = all ]; then
  # Each target in turn, SECONDS each; stops at the first one that finds a crash.
  for t in parse resolve splice roundtrip; do
    "./$(basename "$0")" "$t" "$seconds"
  done
  exit 0
fi
command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz
seeds="corpus/$target"
mkdir -p "$seeds"
if [ -z "$(ls -A "$seeds")" ]; then
  find ../fixtures -name '*.wrl' -size -64k -exec cp {} "$seeds/" \; 2>/dev/null || true
  if [ -d ../../shared/corpus ]; then
    i=0
    find ../../shared/corpus -name '*.wrl' -size -32k | while read -r f; do
      i=$((i + 1)); cp "$f" "$seeds/corpus-$i.wrl"
    done
  fi
fi
RUSTC_BOOTSTRAP=1 cargo fuzz run -O "$target" "$seeds" -- -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 -timeout=10
