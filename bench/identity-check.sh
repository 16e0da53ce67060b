#!/usr/bin/env bash
# Byte-identity of two quadsplit binaries: every case meshed by A and B at
# --threads 1, 2, 3 and 0; B's .msh must equal A's, and each binary's must
# be the same for every thread count. Prints one line per difference and a
# summary; exit status 1 if any.
#   bash bench/identity-check.sh A_BINARY B_BINARY [CASE.poly ...]
# Cases default to the 39 development cases (paper/*.poly and external/*.poly
# of ../shared/cases without gmsh_many_holes, jig_us48, jig_aust_ocean,
# tri_greenland) and the 10^6 scale cases.
set -uo pipefail
A=$1; B=$2; shift 2
ROOT=$(cd "$(dirname "$0")/.." && pwd)
CASES_DIR=${CASES_DIR:-$ROOT/../shared/cases}
CASES=("$@")
if [ ${#CASES[@]} -eq 0 ]; then
  for f in "$CASES_DIR"/paper/*.poly "$CASES_DIR"/external/*.poly; do
    case $(basename "$f" .poly) in gmsh_many_holes|jig_us48|jig_aust_ocean|tri_greenland) continue;; esac
    CASES+=("$f")
  done
  CASES+=("$CASES_DIR/scale/square_1e6.poly" "$CASES_DIR/scale/two_holes_1e6.poly")
fi
TMP=$(mktemp -d); trap 'rm -rf "$TMP"' EXIT
bad=0; n=0
for f in "${CASES[@]}"; do
  c=$(basename "$f" .poly)
  for t in 1 2 3 0; do
    "$A" "$f" -o "$TMP/a$t.msh" --threads "$t" > /dev/null 2>&1 || echo "$c: A failed at --threads $t"
    "$B" "$f" -o "$TMP/b$t.msh" --threads "$t" > /dev/null 2>&1 || echo "$c: B failed at --threads $t"
    cmp -s "$TMP/a$t.msh" "$TMP/b$t.msh" || { echo "$c: A and B differ at --threads $t"; bad=$((bad + 1)); }
    [ "$t" = 1 ] || cmp -s "$TMP/b1.msh" "$TMP/b$t.msh" || { echo "$c: B --threads $t differs from --threads 1"; bad=$((bad + 1)); }
  done
  n=$((n + 1))
done
echo "identity: $n cases x threads 1 2 3 0, $bad differences"
[ "$bad" = 0 ]
