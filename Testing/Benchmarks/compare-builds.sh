#!/usr/bin/env bash
# Runs the same benchmark from two builds alternately in one session (A, B, A, B, ...), so that a
# before/after ratio is measured on the same machine state; the first build against itself
# (run k against run k+1) is the A/A control. Usage:
#   Testing/Benchmarks/compare-builds.sh BEFORE_BIN_DIR AFTER_BIN_DIR ROUNDS OUT_DIR BENCH [ARGS...]
# e.g. compare-builds.sh /tmp/before/bin build/release/bin 3 /tmp/cmp vtkshading-bench-rays
# Each run's output goes to OUT_DIR/BENCH.{before,after}.K.txt; the figures are read from there.
# Benchmarks that render (vtkshading-bench-pass) need a display: run the script under xvfb-run -a.
set -euo pipefail
before=$1 after=$2 rounds=$3 out=$4 bench=$5
shift 5
mkdir -p "$out"
for ((k = 1; k <= rounds; ++k)); do
  for side in before after; do
    dir=$before
    [ "$side" = after ] && dir=$after
    echo "compare-builds: $bench $side round $k" >&2
    "$dir/$bench" "$@" >"$out/$bench.$side.$k.txt" 2>&1
  done
done
echo "compare-builds: outputs in $out" >&2
