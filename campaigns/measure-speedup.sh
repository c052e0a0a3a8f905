#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Measures `mrs sweep --jobs 2` against `--jobs 1` on a campaign (default: the thesis' chapter 5 grid): REPS
# alternating runs of each into fresh files, then the median wall times, their ratio and the load average.
# Usage: campaigns/measure-speedup.sh [CAMPAIGN] [REPS]   (Release build: scripts/build.sh release mrs)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
campaign=${1:-$here/campaigns/thesis-ch5-embedding.json}
reps=${2:-5}
tool=${MRS_TOOL:-$here/build/release/cli/mrs}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
declare -a one two
for ((r = 0; r < reps; ++r)); do
  for j in 1 2; do
    start=$(date +%s.%N)
    "$tool" sweep "$campaign" -o "$work/r.jsonl" --jobs "$j" --quiet
    end=$(date +%s.%N)
    rm -f "$work/r.jsonl"
    t=$(awk -v a="$start" -v b="$end" 'BEGIN {printf "%.3f", b - a}')
    if [ "$j" = 1 ]; then one+=("$t"); else two+=("$t"); fi
  done
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
m1=$(median "${one[@]}"); m2=$(median "${two[@]}")
echo "campaign $(basename "$campaign"), $reps runs each: --jobs 1 median ${m1} s, --jobs 2 median ${m2} s," \
     "ratio $(awk -v a="$m1" -v b="$m2" 'BEGIN {printf "%.2f", b / a}'); $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
