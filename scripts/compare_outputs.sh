#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Byte-identical behaviour of two `mrs` binaries on the bench instances, timing stripped:
#   scripts/compare_outputs.sh OLD_MRS NEW_MRS [WORKDIR]
# Runs `mrs plan` (every planner, --place best, --parallel), `mrs embed`, `mrs cluster`, `mrs convert` and
# `mrs view` with each binary on random polycubes (`mrs generate polycube --modules N --seed S`) and on the
# catalogue designs, normalises what depends on the clock (JSON keys naming seconds, times written into notes),
# and diffs the two outputs of every run. Prints one line per differing run and a summary; exit 0 when every run
# is identical, 1 otherwise. Make a baseline binary first, e.g. at the commit before a change:
#   git worktree add /tmp/base HEAD~1 && (cd /tmp/base && bash scripts/build.sh release mrs) &&
#   cp /tmp/base/build/release/cli/mrs /tmp/mrs-old
set -uo pipefail
old=${1:?usage: scripts/compare_outputs.sh OLD_MRS NEW_MRS [WORKDIR]}
new=${2:?usage: scripts/compare_outputs.sh OLD_MRS NEW_MRS [WORKDIR]}
work=${3:-$(mktemp -d)}
mkdir -p "$work/in" "$work/old" "$work/new"
old=$(realpath "$old")
new=$(realpath "$new")

# What depends on the clock: every JSON value under a key that names seconds or a time, and any "<number> s" /
# "<number> ms" / "<number>s" written into a note or a text report.
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3  # not a version manager's shim: seconds a call on a loaded machine
normalise() {
  "$py" -c '
import json, re, sys
text = sys.stdin.read()
clock = re.compile(r"\b\d+(\.\d+)?(e-?\d+)?\s?(s|ms|seconds)\b")
def scrub(v):
    if isinstance(v, dict):
        return {k: ("<time>" if re.search(r"seconds|time|elapsed|_ms$|_s$", k) else scrub(x)) for k, x in v.items()}
    if isinstance(v, list):
        return [scrub(x) for x in v]
    if isinstance(v, str):
        return clock.sub("<time>", v)
    return v
try:
    print(json.dumps(scrub(json.loads(text)), indent=1))
except ValueError:
    text = re.sub(r"(\"[a-z_]*seconds\"\s*:\s*)[-+0-9.e]+", r"\1<time>", text)
    sys.stdout.write(clock.sub("<time>", text))
'
}

runs=0
differ=0
# run NAME ARGS...: runs `mrs ARGS` with both binaries in $work/in (files named there), stdout and exit code kept.
# An argument OUT/... names an output file: each binary writes its own copy, compared too.
run() {
  local name=$1
  shift
  local side bin a f
  for side in old new; do
    bin=$old
    [ "$side" = new ] && bin=$new
    local args=()
    for a in "$@"; do args+=("${a//OUT\//$work/$side/$name.}"); done
    (cd "$work/in" && "$bin" "${args[@]}" >"$work/$side/$name.out" 2>"$work/$side/$name.err"
     echo "exit $?" >"$work/$side/$name.rc")
    sed -i "s|$bin|mrs|g" "$work/$side/$name.out" "$work/$side/$name.err"  # --help's usage line names the binary
    for f in "$work/$side/$name".*; do
      case $f in *.raw | *.rc | *.norm) continue ;; esac
      normalise <"$f" >"$f.norm"
    done
  done
  runs=$((runs + 1))
  for f in "$work/old/$name".*; do
    case $f in *.norm | *.rc) ;; *) continue ;; esac
    local g=$work/new/${f#"$work/old/"}
    if ! cmp -s "$f" "$g"; then
      echo "DIFFERS: $name (${f#"$work/old/"}): diff $f $g"
      differ=$((differ + 1))
    fi
  done
}

gen() { (cd "$work/in" && "$old" generate "$@"); }

# Instances: random polycubes and the catalogue designs, the sizes of the bench (planning_bench.cpp, README tables).
for n in 8 30 120; do
  for s in 1 2; do gen polycube --modules "$n" --seed "$s" -o "poly$n-$s.json"; done
done
designs=(chair table cane boat wheel snake mtran-chair stroller wall)
for d in "${designs[@]}"; do
  gen "$d" --modules 40 -o "$d-40.json"
  gen "$d" --modules 120 -o "$d-120.json"
done
gen chain --modules 12 -o chain12.json
gen polycube-tree --modules 60 --seed 3 -o ptree60.json

# Planning: every planner on small pairs, auto and greedy on larger ones, placements, parallel steps.
for n in 8 30; do
  for p in auto astar greedy complete ompl; do
    [ "$p" = astar ] && [ "$n" -gt 8 ] && continue
    run "plan-$p-poly$n" plan "poly$n-1.json" "poly$n-2.json" --planner "$p" --json -o "OUT/plan.json"
  done
done
run plan-auto-poly120 plan poly120-1.json poly120-2.json --json
run plan-text-poly30 plan poly30-1.json poly30-2.json
run plan-best-poly30 plan poly30-1.json poly30-2.json --place best --json
run plan-overlap-poly120 plan poly120-1.json poly120-2.json --place overlap --json
run plan-nearest-poly120 plan poly120-1.json poly120-2.json --planner greedy --rounds nearest --json
run plan-ompl-greedy-poly30 plan poly30-1.json poly30-2.json --planner ompl --ompl-planner LatticeGreedy --json
for i in "${!designs[@]}"; do
  from=${designs[$i]}
  to=${designs[$(((i + 1) % ${#designs[@]}))]}
  run "plan-$from-$to-40" plan "$from-40.json" "$to-40.json" --json -o "OUT/plan.json"
  # Parallel steps on two of the pairs (table -> cane alone takes minutes of packing).
  case $from in chair | wheel) run "plan-parallel-$from-$to-40" plan "$from-40.json" "$to-40.json" --parallel --json ;; esac
done
run plan-parallel-poly120 plan poly120-1.json poly120-2.json --parallel --json
run plan-parallel-text-poly30 plan poly30-1.json poly30-2.json --parallel
for command in plan embed cluster convert view sweep; do run "help-$command" "$command" --help; done
# A goal with fewer modules (controller::form, then plan_fewer).
run plan-fewer-chair plan chair-120.json table-40.json --json

# Embedding: catalogue pairs, trees, polycubes; every non-tree algorithm on one pair.
for d in "${designs[@]}"; do run "embed-$d-40-in-chair-120" embed "$d-40.json" chair-120.json --json; done
run embed-chain-in-ptree embed chain12.json ptree60.json --json
run embed-poly8-in-poly120 embed poly8-1.json poly120-1.json --json
for algorithm in auto exact placement monomorphism stretch topological spanning; do
  run "embed-$algorithm-table-in-chair" embed table-40.json chair-120.json --algorithm "$algorithm" --json
done
run embed-text-snake embed snake-40.json snake-120.json

# Clustering, with and without a plan's actions.
for d in chair poly120-1; do
  f=$d.json
  [ "$d" = chair ] && f=chair-40.json
  run "cluster-$d" cluster "$f" --json
done
cp "$work/old/plan-chair-table-40.plan.json" "$work/in/chair-table.plan.json" 2>/dev/null
run cluster-chair-plan cluster chair-40.json --plan chair-table.plan.json --json

# Exchange formats and the viewer.
for to in mrs cubeslider pathfinder; do run "convert-$to-chair" convert chair-40.json --to "$to" -o -; done
run convert-scen-chair convert chair-40.json --to scen --plan chair-table.plan.json -o -
run view-chair view chair-40.json -o "OUT/view.html"
run view-chair-plan view chair-40.json --plan chair-table.plan.json -o "OUT/view.html"

echo "$runs runs, $differ differing outputs (old $old, new $new, outputs in $work)"
[ "$differ" -eq 0 ]
