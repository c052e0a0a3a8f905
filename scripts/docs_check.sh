#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The documentation check (docs/README.md, "API reference"), run by CI:
#   1. the API reference: Doxygen (Debian's doxygen, installed through scripts/install-deps.sh when missing) over
#      the public headers, into build/doxygen/html; any warning fails;
#   2. self-containment: no source, header, README, test, script or CMake file cites a text outside the repository
#      (the project's former specification or style guide, or work items by number) instead of a docs/ page. Only docs/history/
#      may name work items.
#
#   scripts/docs_check.sh            both checks; exit 1 on a warning or a citation
#   scripts/docs_check.sh --no-api   the citation check alone (no doxygen needed)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
status=0

if [[ ${1:-} != --no-api ]]; then
  command -v doxygen >/dev/null || bash scripts/install-deps.sh
  rm -rf build/doxygen
  mkdir -p build/doxygen
  doxygen docs/Doxyfile >build/doxygen/doxygen.out 2>&1 || { cat build/doxygen/doxygen.out >&2; exit 1; }
  # Doxygen writes warnings to WARN_LOGFILE; anything there, or on its standard error, is a failure.
  if [[ -s build/doxygen/warnings.log ]]; then
    echo "docs: doxygen warnings ($(wc -l <build/doxygen/warnings.log)):" >&2
    sed "s|$PWD/||" build/doxygen/warnings.log >&2
    status=1
  else
    echo "docs: API reference built without warnings: build/doxygen/html/index.html"
  fi
fi

# The patterns are split so that this file does not match itself.
spec='shared/'"SPEC"'|\<'"SPEC"'\>|\<'"STYLE"'\.md'
items='[Ii]ssues? #?[0-9]'
globs=('*.cpp' '*.hpp' '*.h' '*.md' '*.py' '*.sh' '*.txt' '*.json' '*.cmake' '*CMakeLists.txt' '*.in' '*.supp')
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  hits=$(git grep -n -I -E "$spec|$items" -- "${globs[@]}" ':!docs/history/' ':!build/' ':!scripts/docs_check.sh' || true)
else
  hits=$(grep -rn -I -E "$spec|$items" "${globs[@]/#/--include=}" --exclude-dir=build --exclude-dir=.git --exclude=docs_check.sh . |
         grep -v '^\./docs/history/' || true)
fi
if [[ -n $hits ]]; then
  echo "docs: citations of texts outside the repository (cite a docs/ section instead; work items only in docs/history/):" >&2
  echo "$hits" >&2
  status=1
else
  echo "docs: no citation outside the repository"
fi
exit $status
