#!/usr/bin/env bash
# Prints a Markdown table of quadsplit's quality on the paper-like reference
# domains of ../shared/cases/paper (a developer tool: ../shared is not in
# users' clones).   scripts/paper-quality-table.sh [CLI]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cli=${1:-$root/build/quadsplit}
cases=$root/../shared/cases/paper
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| case | quads | min SJ | mean SJ | min angle | max angle | irregular interior vertices | seconds (mesh + smooth) |"
echo "|---|---|---|---|---|---|---|---|"
for c in "$cases"/*.poly; do
  b=$(basename "$c" .poly)
  "$cli" mesh "$c" -o "$tmp/$b.msh" --report "$tmp/$b.json" > /dev/null
  /usr/bin/python3 - "$tmp/$b.json" "$b" <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); q = r["quality"]; t = r["time_s"]
print(f"| {sys.argv[2]} | {r['quads']} | {q['min_scaled_jacobian']:.3f} | {q['mean_scaled_jacobian']:.3f} | "
      f"{q['min_angle_deg']:.1f} | {q['max_angle_deg']:.1f} | {100*q['irregular_vertex_fraction']:.1f} % | "
      f"{t['mesh'] + t['smooth']:.3f} |")
PY
done
