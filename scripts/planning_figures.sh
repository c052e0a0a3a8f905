#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Figures of the planning benchmark: time and moves / lower bound against module count for each planner on random
# polycube pairs, from Google Benchmark JSON (median aggregates) written by
#   mrs_planning_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
#     --benchmark_format=json --benchmark_out=planning_bench.json
# Usage: scripts/planning_figures.sh planning_bench.json OUT_DIR
# Writes OUT_DIR/planning_time.svg, OUT_DIR/planning_ratio.svg and OUT_DIR/planning_random.dat.
set -euo pipefail
input=${1:?usage: planning_figures.sh BENCH.json OUT_DIR}
out=${2:?usage: planning_figures.sh BENCH.json OUT_DIR}
mkdir -p "$out"
python3 - "$input" "$out/planning_random.dat" <<'PY'
import json, sys
data = json.load(open(sys.argv[1]))
rows = {}
for b in data["benchmarks"]:
    if b.get("aggregate_name") != "median" or not b["run_name"].startswith("random/"):
        continue
    parts = b["run_name"].split("/"); planner, n = parts[1], parts[2]
    rows.setdefault(planner, []).append((int(n), b["real_time"] / 1000.0, b.get("ratio", 0.0), b.get("success", 0.0)))
with open(sys.argv[2], "w") as f:
    for planner in sorted(rows):
        f.write(f"# {planner}\n# modules seconds ratio success\n")
        for n, t, r, s in sorted(rows[planner]):
            f.write(f"{n} {t} {r} {s}\n")
        f.write("\n\n")
    f.write("# planners: " + " ".join(sorted(rows)) + "\n")
PY
planners=$(sed -n 's/^# planners: //p' "$out/planning_random.dat")
plot_cmd() {  # $1 column
  local cmd="" i=0
  for p in $planners; do
    cmd+="${cmd:+, }'$out/planning_random.dat' index $i using 1:$1 with linespoints title '$p'"
    i=$((i + 1))
  done
  echo "$cmd"
}
gnuplot <<GP
set terminal svg size 640,400 dynamic
set output '$out/planning_time.svg'
set title 'Planning time on random polycube pairs (median of 5)'
set xlabel 'modules'; set ylabel 'seconds'; set logscale xy; set key top left
plot $(plot_cmd 2)
set output '$out/planning_ratio.svg'
set title 'Moves / lower bound on random polycube pairs'
unset logscale; set logscale x; set ylabel 'moves / lower bound'; set yrange [0:*]
plot $(plot_cmd 3)
GP
echo "wrote $out/planning_time.svg $out/planning_ratio.svg"
