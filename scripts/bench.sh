#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Runs the Google Benchmark programs in Release on one core (taskset), 5 repetitions, medians, JSON output:
#   scripts/bench.sh [LAYER...] [-- EXTRA BENCHMARK FLAGS]     e.g. scripts/bench.sh graph -- --benchmark_filter=Parse
# Results go to bench-results/<layer>.json (not committed). Benchmarks never run in CI beyond the smoke test.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
layers=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do layers+=("$1"); shift; done
[ "${1:-}" = "--" ] && shift
"$here/scripts/build.sh" release
cd "$here"
mkdir -p bench-results
[ ${#layers[@]} -gt 0 ] || layers=(graph embedding embedding_peer decision planning clustering controller)
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
for layer in "${layers[@]}"; do
  binary=build/release/bench/mrs_${layer}_bench
  [ -x "$binary" ] || { echo "no benchmark for $layer"; continue; }
  echo "== $layer =="
  taskset -c 0 "$binary" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_out="bench-results/$layer.json" --benchmark_out_format=json "$@"
done
