#!/usr/bin/env bash
# Configures (once) and builds one CMake preset: scripts/build.sh PRESET [TARGET...]. Installs missing packages first.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
preset=${1:?usage: scripts/build.sh PRESET [TARGET...]}
shift
"$here/scripts/install-deps.sh"
cd "$here"
if [ ! -f "build/$preset/build.ninja" ]; then
  cmake --preset "$preset" >/dev/null
fi
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build --preset "$preset" "${targets[@]}"
