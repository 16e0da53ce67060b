#!/usr/bin/env bash
# make demo: mesh a bundled example and write the mesh, a picture and a quality summary.
set -euo pipefail
build=${1:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
out=$root/out
mkdir -p "$out"
example=$root/examples/two_holes.json
"$root/$build/quadsplit" mesh "$example" -o "$out/demo.msh" --report "$out/demo_report.json"
"$root/$build/quadsplit" mesh "$example" -o "$out/demo.svg"
"$root/$build/quadsplit" mesh "$example" -o "$out/demo.vtu"
"$root/$build/quadsplit" mesh "$example" -o "$out/demo.png"
echo
echo "quality summary ($out/demo_report.json):"
cat "$out/demo_report.json"
echo
echo "wrote: $(cd "$out" && ls demo.* | tr '\n' ' ')in $out"
