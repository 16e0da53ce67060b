#!/usr/bin/env bash
# Run every libFuzzer target for a bounded time (make fuzz, make fuzz-ci).
#   run-fuzz.sh BUILD_DIR SECONDS_PER_TARGET
# Each target starts from its seed corpus fuzz/corpus/<target>/ (read only)
# plus what earlier runs found in BUILD_DIR/corpus/<target>/. A crash, a
# sanitizer report, a timeout (10 s per input) or running out of memory
# (2 GB) stops the run with exit 1 and leaves the input in
# BUILD_DIR/artifacts/; reproduce with BUILD_DIR/<target> FILE.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?build folder}
seconds=${2:?seconds per target}
targets=(fuzz_poly_reader fuzz_json_reader fuzz_mesh)
# FUZZ_SEED fixes libFuzzer's seed (make fuzz-ci sets 1, so CI explores the same way each run; 0 = random).
seed=${FUZZ_SEED:-0}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for t in "${targets[@]}"; do
  mkdir -p "$build/corpus/$t" "$build/artifacts"
  echo "== $t: $seconds s"
  if ! "$build/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
       -print_final_stats=1 -seed="$seed" -artifact_prefix="$build/artifacts/$t-" \
       "$build/corpus/$t" "fuzz/corpus/$t" > "$build/$t.log" 2>&1; then
    echo "FAILED: $t (log: $build/$t.log, inputs: $build/artifacts/)"
    tail -40 "$build/$t.log"
    status=1
  else
    grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$build/$t.log" | tr '\n' ' '
    echo
  fi
done
exit $status
