#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# How late `--time-limit` ends: every embedding algorithm and planner that takes a limit runs on a large input at
# each limit of a grid, and the wall time of the whole command (process start, reading, search, answer) is compared
# with the limit. Prints a markdown table: the median of the runs per cell, ✗ where it is later than the target,
# 10 % or 50 ms past the limit, whichever is larger.
#   scripts/time_limits.sh [--mrs BINARY] [--limits "0.1 0.5 1 5"] [--runs 3] [--slack SECONDS]
# --slack S turns the table into a check: exit 1 when a median ends more than S seconds plus the limit late (CI's
# smoke run uses a generous S, since a shared machine's load is not the code's; the table is the measurement).
# Inputs: `mrs generate polycube --modules 1000 --seed 3` into `--modules 4000 --seed 1` (embed),
# polycube 4000 seed 1 -> seed 2 (plan), `generate chair|table --modules 100` (OMPL's planners, whose every
# state costs a labelled bound), polycube-tree 2000 into 4000 (the tree algorithms).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mrs=$here/build/release/cli/mrs
limits="0.1 0.5 1 5"
runs=3
slack=""
while [ $# -gt 0 ]; do
  case "$1" in
    --mrs) mrs=$2; shift 2 ;;
    --limits) limits=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --slack) slack=$2; shift 2 ;;
    *) echo "time_limits: unknown argument '$1' (expected --mrs, --limits, --runs or --slack)" >&2; exit 2 ;;
  esac
done
[ -x "$mrs" ] || { echo "time_limits: no mrs binary at $mrs (scripts/build.sh release mrs)" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$mrs" generate polycube --modules 1000 --seed 3 -o sub1000.json
"$mrs" generate polycube --modules 4000 --seed 1 -o a4000.json
"$mrs" generate polycube --modules 4000 --seed 2 -o b4000.json
"$mrs" generate polycube-tree --modules 2000 --seed 1 -o t2000.json
"$mrs" generate polycube-tree --modules 4000 --seed 2 -o t4000.json
"$mrs" generate chair --modules 100 -o chair100.json
"$mrs" generate table --modules 100 -o table100.json

rows=(
  "embed auto|embed sub1000.json a4000.json"
  "embed exact|embed sub1000.json a4000.json --algorithm exact"
  "embed monomorphism|embed sub1000.json a4000.json --algorithm monomorphism"
  "embed topological|embed sub1000.json a4000.json --algorithm topological"
  "embed stretch|embed sub1000.json a4000.json --algorithm stretch"
  "embed placement|embed sub1000.json a4000.json --algorithm placement"
  "embed fset (trees)|embed t2000.json t4000.json --algorithm fset"
  "embed set-naive (trees)|embed t2000.json t4000.json --algorithm set-naive"
  "plan auto|plan a4000.json b4000.json"
  "plan greedy|plan a4000.json b4000.json --planner greedy"
  "plan astar|plan a4000.json b4000.json --planner astar"
  "plan complete|plan a4000.json b4000.json --planner complete"
  "plan --place best|plan a4000.json b4000.json --place best"
)
for p in LatticeAStar LatticeGreedy RRT KPIECE1 EST SST PDST RRTConnect PRM; do
  rows+=("ompl $p|plan chair100.json table100.json --planner ompl --ompl-planner $p")
done

header="| run |"
rule="|---|"
for l in $limits; do header+=" $l s |"; rule+="---|"; done
echo "$header"
echo "$rule"
late=0
for row in "${rows[@]}"; do
  name=${row%%|*}
  args=${row#*|}
  line="| \`$name\` |"
  for l in $limits; do
    times=()
    for _ in $(seq "$runs"); do
      # Exit codes 0 (planned, yes), 1 (no) and 3 (undecided at the limit) are answers; anything else is a failure.
      set +e
      # shellcheck disable=SC2086
      /usr/bin/time -f %e -o t.txt "$mrs" $args --time-limit "$l" >/dev/null 2>err.txt
      rc=$?
      set -e
      if [ "$rc" != 0 ] && [ "$rc" != 1 ] && [ "$rc" != 3 ]; then
        echo "time_limits: '$name' at $l s exited $rc: $(tail -1 err.txt)" >&2
        exit 1
      fi
      times+=("$(tail -1 t.txt)")
    done
    median=$(printf '%s\n' "${times[@]}" | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')
    mark=$(awk -v t="$median" -v l="$l" 'BEGIN { m = l * 0.1; if (m < 0.05) m = 0.05; print (t > l + m) ? " ✗" : "" }')
    line+=" $median$mark |"
    if [ -n "$slack" ] && awk -v t="$median" -v l="$l" -v s="$slack" 'BEGIN { exit !(t > l + s) }'; then
      echo "time_limits: '$name' at $l s ended at $median s, more than $slack s late" >&2
      late=1
    fi
  done
  echo "$line"
done
exit "$late"
