#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The main job (README's demo command): installs missing Debian packages, builds the release preset and runs
# `mrs demo`, which writes its report and figures into ./mrs-report (or the folder given with -o).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$here/scripts/build.sh" release mrs
exec "$here/build/release/cli/mrs" demo "$@"
