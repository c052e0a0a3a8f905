#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Peak memory of every `mrs` subcommand: each runs once under /usr/bin/time -v on a 4000-module input (a 4000-row
# readings file for decide), and cluster also on 64,000 modules; prints the peak resident set size per command and fails
# when one exceeds its bound (256 MiB; 1 GiB for cluster on 64,000).
#   scripts/peak_memory.sh [MRS_BINARY]          (default build/release/cli/mrs; build it with
#                                                 scripts/build.sh release mrs)
# Not part of CI by default: it takes a few minutes (plan and embed run to their time limits) and measures the
# machine as much as the code. The scenario, mission and demo commands plan every transition, which takes many
# minutes at 4000 modules; they run at MRS_PEAK_SCENARIO_MODULES modules (default 100).
# Exit codes 0, 1 (embed: no) and 3 (undecided at a time limit) count as a run; anything else is a failure.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mrs=${1:-$here/build/release/cli/mrs}
scenario_modules=${MRS_PEAK_SCENARIO_MODULES:-100}
[ -x "$mrs" ] || { echo "peak_memory: no mrs binary at $mrs (scripts/build.sh release mrs)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "peak_memory: /usr/bin/time is missing (scripts/install-deps.sh installs 'time')" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# Inputs.
"$mrs" generate polycube --modules 4000 --seed 1 -o pc4000.json
"$mrs" generate polycube-tree --modules 4000 --seed 1 -o pt4000.json
"$mrs" generate chair --modules 4000 -o chair4000.json
"$mrs" generate table --modules 4000 -o table4000.json
"$mrs" generate polycube --modules 64000 --seed 1 -o pc64000.json
awk 'BEGIN { print "temperature,humidity,salinity";
             for (t = 0; t < 4000; ++t) printf "%.1f,%.1f,%.3f\n", 20 + 3 * sin(t / 48), 35 - 4 * sin(t / 48), 34.5 + 0.2 * cos(t / 97) }' \
  > readings4000.csv

kib_256m=$((256 * 1024))
kib_1g=$((1024 * 1024))
failed=0
printf '%-64s %5s %9s %11s %11s\n' command exit seconds "peak MiB" "bound MiB"
# measure BOUND_KIB ARGS...: runs mrs ARGS under /usr/bin/time -v and checks its peak RSS against the bound.
measure() {
  local bound=$1
  shift
  local status=0
  /usr/bin/time -v -o time.txt "$mrs" "$@" > out.txt 2> err.txt || status=$?
  local peak seconds
  peak=$(awk -F': ' '/Maximum resident set size/ { print $2 }' time.txt)
  seconds=$(awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, p, ":"); s = 0; for (i = 1; i <= n; ++i) s = s * 60 + p[i]; print s }' time.txt)
  local verdict=ok
  if [ "$status" -ne 0 ] && [ "$status" -ne 1 ] && [ "$status" -ne 3 ]; then
    verdict="FAILED: $(head -c 200 err.txt | tr '\n' ' ')"
    failed=1
  elif [ "${peak:-0}" -gt "$bound" ]; then
    verdict="OVER THE BOUND"
    failed=1
  fi
  printf '%-64s %5s %9s %11.1f %11.0f  %s\n' "mrs $*" "$status" "$seconds" "$(awk -v k="${peak:-0}" 'BEGIN { print k / 1024 }')" \
    "$((bound / 1024))" "$verdict"
}

measure $kib_256m generate polycube --modules 4000 --seed 1 -o generated.json
measure $kib_256m show pc4000.json
measure $kib_256m show --json pc4000.json
measure $kib_256m show --dot pc4000.json
measure $kib_256m render pc4000.json -o pc4000.svg
measure $kib_256m embed pt4000.json pc4000.json --time-limit 20
measure $kib_256m decide readings4000.csv
measure $kib_256m decide readings4000.csv --json
measure $kib_256m plan chair4000.json table4000.json --time-limit 20
measure $kib_256m cluster pc4000.json --energy 20
measure $kib_256m cluster pc4000.json --energy 20 --actions 3 --json
measure $kib_256m scenario sensing
measure $kib_256m scenario roombots --modules "$scenario_modules"
measure $kib_256m scenario mtran --modules "$scenario_modules"
measure $kib_256m mission sensing
measure $kib_256m mission roombots --modules "$scenario_modules"
measure $kib_256m mission mtran --modules "$scenario_modules"
measure $kib_256m demo --quick -o demo-report
measure $kib_1g cluster pc64000.json --energy 20
measure $kib_1g cluster pc64000.json --energy 20 --actions 3 --json

if [ "$failed" -ne 0 ]; then
  echo "peak_memory: a command failed or exceeded its bound" >&2
  exit 1
fi
echo "peak_memory: every command within its bound"
