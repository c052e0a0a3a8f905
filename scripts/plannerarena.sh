#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Runs ompl::tools::Benchmark over OMPL's planners and ours (bench/planning_ompl_bench.cpp) and turns its logs into
# Planner Arena's SQLite database with the converter Debian ships in ompl-demos (ompl_benchmark_statistics).
#   scripts/plannerarena.sh [OUT_DIR] [-- extra mrs_planning_ompl_bench options, e.g. --sizes 6,8 --time 10]
# Then: `plannerarena` (Debian's ompl-plannerarena, R/Shiny) and load OUT_DIR/mrs-planners.db, or upload it to
# plannerarena.org. Exit 2 when the converter is missing (apt-get install ompl-demos).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${1:-$here/build/plannerarena}
[ $# -gt 0 ] && shift
[ "${1:-}" = "--" ] && shift
converter=$(command -v ompl_benchmark_statistics || command -v ompl_benchmark_statistics.py || true)
if [ -z "$converter" ]; then
  echo "plannerarena.sh: ompl_benchmark_statistics not found; install Debian's ompl-demos" >&2
  exit 2
fi
bench=$here/build/release/bench/mrs_planning_ompl_bench
if [ ! -x "$bench" ]; then
  "$here/scripts/build.sh" release mrs_planning_ompl_bench
fi
mkdir -p "$out/logs"
rm -f "$out"/logs/*.log "$out/mrs-planners.db"
"$bench" --logs "$out/logs" "$@" | tee "$out/table.md"
python3 "$converter" -d "$out/mrs-planners.db" "$out"/logs/*.log
echo "Planner Arena database: $out/mrs-planners.db (open with plannerarena)"
