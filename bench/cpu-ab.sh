#!/usr/bin/env bash
# User and system CPU seconds (all threads, /usr/bin/time) of two quadsplit
# binaries, interleaved: for each case and thread count, N rounds of (A, B),
# the median of each. CPU time is what a loaded machine's timings hide least:
# with the same mesh, less CPU is less work (e.g. fewer fresh pages zeroed
# by the kernel, counted as system time).
#   bash bench/cpu-ab.sh A_BINARY B_BINARY [N] [CASE ...]
set -euo pipefail
A=$1; B=$2; N=${3:-5}; shift $(( $# >= 3 ? 3 : $# ))
CASES=("$@"); [ ${#CASES[@]} -gt 0 ] || CASES=(square_1e6 two_holes_1e6)
ROOT=$(cd "$(dirname "$0")/.." && pwd)
SCALE=${SCALE_DIR:-$ROOT/../shared/cases/scale}
TMP=$(mktemp -d); trap 'rm -rf "$TMP"' EXIT
for c in "${CASES[@]}"; do
  for _ in $(seq "$N"); do for t in 1 2; do for bin in A B; do
    /usr/bin/time -f "$c $bin $t %U %S" -a -o "$TMP/runs.txt" "${!bin}" "$SCALE/$c.poly" -o "$TMP/o.msh" --threads "$t" > /dev/null
  done; done; done
done
/usr/bin/python3 - "$TMP/runs.txt" <<'PY'
import collections, statistics, sys
runs = collections.defaultdict(list)
for line in open(sys.argv[1]):
    c, b, t, u, s = line.split()
    runs[(c, b, t)].append((float(u), float(s)))
for (c, b, t), v in sorted(runs.items()):
    u = statistics.median(x[0] for x in v); s = statistics.median(x[1] for x in v)
    print(f"{c} {b} --threads {t}: user {u:.2f} s, sys {s:.2f} s, total {u + s:.2f} s (median of {len(v)})")
PY
