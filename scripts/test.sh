#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The whole test suite (README's test command): installs missing Debian packages, builds the release preset and
# runs every unit, property and fuzz-corpus replay test, plus a short benchmark smoke run.
# Property tests run a fixed number of cases (RC_PARAMS); rapidcheck prints the seed of every property.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
preset=${MRS_TEST_PRESET:-release}
"$here/scripts/build.sh" "$preset"
export RC_PARAMS=${RC_PARAMS:-"max_success=100 verbose_progress=0"}
echo "mrs: running tests of preset $preset with RC_PARAMS=\"$RC_PARAMS\""
cd "$here"
ctest --preset "$preset" -j2 --timeout 900 "$@"
