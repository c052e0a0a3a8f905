#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The consumer test: installs the release build into a temporary prefix, then configures, builds and runs
# tests/consumer/ (a project outside the tree: find_package(mrs), link mrs::embedding and mrs::campaign, decide a pair,
# check the witness, run one oracle-embed job) against it. Prints "1 passed, 0 failed" or fails.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$here/scripts/build.sh" release >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$here/build/release" --prefix "$work/prefix" >/dev/null
test -f "$work/prefix/lib/cmake/mrs/mrsConfig.cmake"
test -f "$work/prefix/include/mrs/version.hpp"
if find "$work/prefix" -name '*.cmake' -print0 | xargs -0 grep -q mrs_warnings; then
  echo "consumer: the install exports the warnings target"; exit 1
fi
cmake -S "$here/tests/consumer" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" >/dev/null
if "$work/build/consumer"; then echo "consumer: 1 passed, 0 failed"; else echo "consumer: 0 passed, 1 failed"; exit 1; fi
