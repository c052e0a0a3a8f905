#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds the fuzz preset (clang + libFuzzer) and runs every fuzz target for SECONDS (default 30) on a scratch copy
# of its seed corpus, with its dictionary when present. Prints the executions of each run. A finding fails.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-30}
"$here/scripts/build.sh" fuzz mrs_fuzz_targets
cd "$here"
# The CLI-level target drives a built tool: the sanitizer build's when there is one (CI builds it first), else the
# release build's (built here when missing).
if [ -z "${MRS_FUZZ_TOOL:-}" ]; then
  if [ -x build/asan-ubsan/cli/mrs ]; then export MRS_FUZZ_TOOL=$here/build/asan-ubsan/cli/mrs
  else "$here/scripts/build.sh" release mrs >/dev/null; export MRS_FUZZ_TOOL=$here/build/release/cli/mrs; fi
fi
status=0
for binary in build/fuzz/fuzz/*/fuzz_*; do
  [ -x "$binary" ] || continue
  name=$(basename "$binary"); name=${name#fuzz_}
  corpus=$(mktemp -d)
  cp -r "fuzz/$name/corpus/." "$corpus/" 2>/dev/null || true
  dict=()
  [ -f "fuzz/$name/dict" ] && dict=(-dict="fuzz/$name/dict")
  echo "fuzz $name: ${seconds}s"
  if ! "$binary" "${dict[@]}" -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="build/fuzz/$name-" \
        "$corpus" > "build/fuzz/$name.log" 2>&1; then
    echo "fuzz $name: FINDING (see build/fuzz/$name.log)"; tail -40 "build/fuzz/$name.log"; status=1
  fi
  grep -E "stat::number_of_executed_units" "build/fuzz/$name.log" | sed "s/^/  $name: /" || true
  rm -rf "$corpus"
done
exit $status
