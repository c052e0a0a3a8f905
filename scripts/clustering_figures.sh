#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The clustering layer's figures and measurements:
#   1. `mrs scenario roombots -o OUT`: the Roombots scenario for μ = 30, 50, 100 — SVG figures like the thesis'
#      Fig. 4.3–4.6 and OUT/roombots.md (the table beside the thesis' numbers);
#   2. the clustering benchmark (Release, one core, 5 repetitions, medians) and a log-log least-squares fit of
#      time and packets against μ, written to OUT/bench.md and OUT/clustering_bench.json.
# Usage: scripts/clustering_figures.sh [BUILD_DIR (Release, MRS_BUILD_BENCH=ON)] [OUT_DIR]
set -euo pipefail
build=${1:-build/release}
out=${2:-clustering-figures}
mkdir -p "$out"

"$build/cli/mrs" scenario roombots -o "$out" | tee "$out/scenario.txt"

core=${MRS_BENCH_CORE:-0}
taskset -c "$core" "$build/bench/mrs_clustering_bench" --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true --benchmark_format=json > "$out/clustering_bench.json"

python3 - "$out/clustering_bench.json" "$out/bench.md" <<'PY'
import json, math, sys
from collections import defaultdict
data = json.load(open(sys.argv[1]))
rows = defaultdict(dict)
for b in data["benchmarks"]:
    if b.get("aggregate_name") != "median" or "/" not in b["run_name"]:
        continue
    family, size = b["run_name"].split("/")[:2]
    rows[family][int(size)] = b
def fit(points):
    xs = [math.log(x) for x, _ in points]; ys = [math.log(y) for _, y in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
unit = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
md = ["## Clustering benchmark (medians of 5 repetitions, Release, one core)", "",
      "| benchmark | μ | time (ms) | packets | packets / module |", "|---|---|---|---|---|"]
fits = []
for family in sorted(rows):
    pts_t, pts_p = [], []
    for mu in sorted(rows[family]):
        b = rows[family][mu]
        ms = b["real_time"] * unit[b["time_unit"]]
        packets = b.get("packets")
        md.append(f"| {family} | {mu} | {ms:.3f} | {'' if packets is None else int(packets)} | "
                  f"{'' if packets is None else round(packets / mu, 2)} |")
        pts_t.append((mu, ms))
        if packets: pts_p.append((mu, packets))
    line = f"- {family}: time ∝ μ^{fit(pts_t):.2f}"
    if pts_p: line += f", packets ∝ μ^{fit(pts_p):.2f}"
    fits.append(line)
md += ["", "Fitted exponents (least squares on log-log, all sizes):", ""] + fits + [""]
open(sys.argv[2], "w").write("\n".join(md))
print("\n".join(md))
PY
