#!/usr/bin/env bash
# Mesh every shared test case with the CLI and judge each mesh independently.
#
#   scripts/check-shared-cases.sh [CLI] [OUT_DIR]
#
# CLI defaults to build/quadsplit under the repository root. Cases are
# ../shared/cases/paper/*.poly and ../shared/cases/external/*.poly beside the
# repository; each is meshed as `CLI mesh CASE -o OUT.msh --report R.json`
# under `timeout 60` and judged by ../shared/tools/qmcheck.py (--require-ccw;
# exit 1 means it found problems, anything else that it could not judge).
# Prints one line per case and "N passed, M failed"; exits 1 if any failed.
# Meshes, reports and logs go to OUT_DIR (kept) or to a temporary folder
# (removed at the end).
#
# A developer tool, not part of ctest: ../shared is not in users' clones.
set -uo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
cli=${1:-$root/build/quadsplit}
shared=$root/../shared
python=/usr/bin/python3
judge_limit=600  # seconds for qmcheck, which is slow on the largest meshes

if [ ! -d "$shared/cases" ]; then
  echo "no $shared/cases beside the repository: nothing to check"
  exit 0
fi
if [ ! -x "$cli" ]; then
  echo "error: CLI '$cli' is not an executable (build it, or pass its path)" >&2
  exit 2
fi
if ! "$python" -c 'import numpy, meshio' 2>/dev/null; then
  echo "error: qmcheck needs numpy and meshio for $python (scripts/install-deps.sh test)" >&2
  exit 2
fi

if [ $# -ge 2 ]; then
  out=$2
  mkdir -p "$out"
else
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
fi

# quads, min SJ and mean SJ from a CLI report ("-" for what is missing).
report_figures() {
  "$python" - "$1" <<'EOF' 2>/dev/null || echo "- - -"
import json, sys
r = json.load(open(sys.argv[1]))
q = r.get("quality", {})
fmt = lambda v: "-" if v is None else f"{v:.3f}"
print(r.get("quads", "-"), fmt(q.get("min_scaled_jacobian")), fmt(q.get("mean_scaled_jacobian")))
EOF
}

# The first failure qmcheck listed in its JSON result.
first_failure() {
  "$python" -c 'import json, sys; print(json.load(open(sys.argv[1]))["failures"][0])' "$1" 2>/dev/null
}

passed=0
failed=0
printf '%-34s %5s %8s %7s %7s %8s  %s\n' case exit quads SJmin SJmean seconds verdict
for case in "$shared"/cases/paper/*.poly "$shared"/cases/external/*.poly; do
  [ -e "$case" ] || continue
  name=$(basename "$(dirname "$case")")/$(basename "$case" .poly)
  stem=$out/${name//\//_}
  start=$(date +%s%N)
  # The braces keep bash's own "Killed" notices out of the table.
  { timeout 60 "$cli" mesh "$case" -o "$stem.msh" --report "$stem.json" >"$stem.log" 2>&1; } 2>/dev/null
  code=$?
  ms=$((($(date +%s%N) - start) / 1000000))
  seconds=$(printf '%d.%02d' $((ms / 1000)) $((ms % 1000 / 10)))
  verdict=PASS
  if [ "$code" -eq 124 ]; then
    verdict="FAIL: timed out after 60 s"
  elif [ "$code" -ne 0 ]; then
    last=$(tail -n 1 "$stem.log")
    verdict="FAIL: ${last:-quadsplit exit $code, no message}"
  else
    { timeout "$judge_limit" "$python" "$shared/tools/qmcheck.py" "$stem.msh" --poly "$case" --require-ccw \
        --quiet --json "$stem.qmcheck.json" >>"$stem.log" 2>&1; } 2>/dev/null
    judged=$?
    if [ "$judged" -eq 1 ]; then
      verdict="FAIL: qmcheck: $(first_failure "$stem.qmcheck.json")"
    elif [ "$judged" -ne 0 ]; then
      verdict="FAIL: qmcheck exit $judged (124: over ${judge_limit} s, 137: killed)"
    fi
  fi
  read -r quads sj_min sj_mean <<<"$( [ "$code" -eq 0 ] && report_figures "$stem.json" || echo "- - -")"
  printf '%-34s %5s %8s %7s %7s %8s  %s\n' "$name" "$code" "$quads" "$sj_min" "$sj_mean" "$seconds" "$verdict"
  if [ "$verdict" = PASS ]; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
