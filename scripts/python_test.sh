#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The Python package's test: builds and installs mrs into a fresh venv with `pip install --no-build-isolation .`
# (Debian's numpy, pytest, hypothesis and setuptools seen through --system-site-packages; --no-index: nothing is
# fetched), checks that `cmake --install` installs an importable package too, then runs python/tests/ with pytest
# from a scratch folder against the installed package (not the source tree, not the build tree). The tool
# (build/release/cli/mrs, built here) is used to compare messages and JSON. Prints pytest's summary or fails.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$here/scripts/build.sh" release mrs mrs_python >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 -m venv --system-site-packages "$work/venv"
# The wheel's module comes from build/release (setup.py), built above: the install only copies it.
"$work/venv/bin/pip" install --quiet --no-build-isolation --no-index --no-deps "$here"
# cmake --install of the same build tree into a prefix: the package lands in the prefix's site-packages.
cmake --install "$here/build/release" --component python --prefix "$work/prefix" >/dev/null
site=$(cd "$work/prefix" && find . -path '*/site-packages/mrs/__init__.py' | head -1)
test -n "$site" || { echo "python: cmake --install put no package mrs into $work/prefix"; exit 1; }
(cd "$work" && PYTHONPATH="$work/prefix/$(dirname "$(dirname "$site")")" /usr/bin/python3 -c \
  "import mrs, sys; assert '$work/prefix' in mrs.__file__, mrs.__file__; print('python: cmake --install gives', mrs.__file__)")
cd "$work"
MRS_EXPECT_INSTALLED=1 MRS_SOURCE_DIR="$here" MRS_TOOL="$here/build/release/cli/mrs" \
  "$work/venv/bin/python" -m pytest -q -p no:cacheprovider --rootdir "$work" "$here/python/tests" "$@"
