#!/usr/bin/env bash
# convert-vs-check.sh [ROUNDS] [OTHER_WRL]
#   The issue's speed test of `wrl convert -o x.glb` (README, Geometry): the 75 MB mesh of
#   `gen_mesh.py --vertices 1000000` converted to a new .glb file, against `wrl check` of it in
#   the same round. Each round runs the check, this build's conversion, OTHER_WRL's conversion
#   when given (another build, for an A/B comparison), and the check again; the figure is the
#   median over the rounds of (conversion / first check of the round). Wall times, from
#   /usr/bin/time, so that page faults and the file write count as a user sees them.
#   Env: MESH=path (made once with gen_mesh.py when absent, default $TMPDIR/wrl-mesh1m.wrl).
set -euo pipefail
ROUNDS="${1:-30}"
OTHER="${2:-}"
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
TMP="${TMPDIR:-/tmp}"
MESH="${MESH:-$TMP/wrl-mesh1m.wrl}"
WRL="$ROOT/target/release/wrl"
(cd "$ROOT" && cargo build --release -q -p wrl)
if [ ! -f "$MESH" ]; then
  python3 "$ROOT/../shared/peers/bench/gen_mesh.py" --vertices 1000000 "$MESH"
fi
OUT="$(mktemp -d "$TMP/wrl-convert-vs-check.XXXXXX")"
trap 'rm -rf "$OUT"' EXIT
wall() { /usr/bin/time -f "%e" -o "$OUT/time" "$@" >/dev/null 2>&1; cat "$OUT/time"; }
for i in $(seq 1 "$ROUNDS"); do
  rm -f "$OUT"/*.glb
  c=$(wall "$WRL" check "$MESH")
  a=$(wall "$WRL" convert "$MESH" -o "$OUT/this$i.glb")
  b=-
  [ -n "$OTHER" ] && b=$(wall "$OTHER" convert "$MESH" -o "$OUT/other$i.glb")
  d=$(wall "$WRL" check "$MESH")
  echo "$c $a $b $d"
done | python3 -c '
import statistics as s, sys
rows = [l.split() for l in sys.stdin if l.strip()]
med = lambda xs: s.median(xs)
check = [float(r[0]) for r in rows] + [float(r[3]) for r in rows]
print(f"{len(rows)} rounds; wrl check median {med(check):.3f} s")
for col, name in [(1, "this build"), (2, "other build")]:
    if rows[0][col] == "-":
        continue
    conv = [float(r[col]) for r in rows]
    ratio = med([float(r[col]) / float(r[0]) for r in rows])
    print(f"{name}: convert -o x.glb median {med(conv):.3f} s, {ratio:.2f}x the check of its round")
'
