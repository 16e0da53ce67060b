#!/usr/bin/env bash
# Two-thread speed-up of two quadsplit binaries, measured interleaved so that
# host noise hits both alike: for each case, N rounds of (T1, T2) x (A, B),
# best of N of time_s mesh + smooth and of the whole run (read + mesh +
# smooth + write) from --report, and the median of mesh + smooth (on a loaded
# machine the best of N is often one lucky run).
#   bash bench/two-thread-ab.sh A_BINARY B_BINARY [N] [CASE ...]
# Cases default to the 10^6 scale inputs of ../shared/cases/scale (square_1e6
# two_holes_1e6). Run it alone in an own autogroup (sched_autogroup gives any
# other job a core): setsid bash bench/two-thread-ab.sh ...
set -euo pipefail
A=$1; B=$2; N=${3:-5}; shift $(( $# >= 3 ? 3 : $# ))
CASES=("$@"); [ ${#CASES[@]} -gt 0 ] || CASES=(square_1e6 two_holes_1e6)
ROOT=$(cd "$(dirname "$0")/.." && pwd)
SCALE=${SCALE_DIR:-$ROOT/../shared/cases/scale}
echo -19 > /proc/$$/autogroup 2>/dev/null || true
TMP=$(mktemp -d); trap 'rm -rf "$TMP"' EXIT
for c in "${CASES[@]}"; do
  for _ in $(seq "$N"); do for t in 1 2; do for bin in A B; do
    exe=${!bin}
    "$exe" "$SCALE/$c.poly" -o "$TMP/o.msh" --report "$TMP/r.json" --threads "$t" > /dev/null
    /usr/bin/python3 -c "import json,sys;r=json.load(open(sys.argv[1]));x=r['time_s'];print('$c $bin $t', x['mesh']+x['smooth'], sum(x.values()))" "$TMP/r.json"
  done; done; done
done > "$TMP/runs.txt"
/usr/bin/python3 - "$TMP/runs.txt" <<'PY'
import collections, statistics, sys
best = collections.defaultdict(lambda: [float("inf")] * 2)
runs = collections.defaultdict(list)
for line in open(sys.argv[1]):
    c, b, t, ms, total = line.split()
    k = (c, b, t)
    best[k] = [min(x, float(y)) for x, y in zip(best[k], (ms, total))]
    runs[k].append(float(ms))
for c in dict.fromkeys(k[0] for k in best):
    for b in "AB":
        one, two = best[(c, b, "1")], best[(c, b, "2")]
        m1, m2 = statistics.median(runs[(c, b, "1")]), statistics.median(runs[(c, b, "2")])
        print(f"{c} {b}: mesh+smooth {one[0]:.3f} / {two[0]:.3f} s = {one[0] / two[0]:.2f}x | "
              f"whole run {one[1]:.3f} / {two[1]:.3f} s = {one[1] / two[1]:.2f}x | "
              f"median mesh+smooth {m1:.3f} / {m2:.3f} s = {m1 / m2:.2f}x")
PY
