#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Configures (once) and builds one CMake preset: scripts/build.sh PRESET [TARGET...]. Installs missing packages first.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
preset=${1:?usage: scripts/build.sh PRESET [TARGET...]}
shift
"$here/scripts/install-deps.sh"
cd "$here"
# Paths relative to the checkout, so that ccache serves a fresh clone in another folder from the same cache.
export CCACHE_BASEDIR="$here" CCACHE_NOHASHDIR=true
if [ ! -f "build/$preset/build.ninja" ]; then
  cmake --preset "$preset" >/dev/null
fi
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build --preset "$preset" "${targets[@]}"
