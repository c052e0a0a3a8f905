#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The documentation check (docs/README.md, "API reference"), run by CI:
#   1. the API reference: Doxygen (Debian's doxygen, installed through scripts/install-deps.sh when missing) over
#      the public headers, into build/doxygen/html; any warning fails;
#   2. links: every relative link of docs/, README.md and the layer READMEs names a file that exists, and an anchor
#      (#section) names a heading of that file (GitHub's rule: lower case, punctuation dropped, spaces as hyphens);
#   3. self-containment: no source, header, README, test, script or CMake file cites a text outside the repository
#      (the project's former specification or style guide, or work items by number) instead of a docs/ page. Only
#      docs/history/ may name work items.
#
#   scripts/docs_check.sh            all three; exit 1 on a warning, a broken link or a citation
#   scripts/docs_check.sh --no-api   the link and citation checks alone (no doxygen needed)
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

if ! python3 - <<'PY'
import glob, os, re, sys
def anchors(path):
    found = set()
    fence = False
    for line in open(path, encoding='utf-8'):
        if line.startswith('```'):
            fence = not fence
        m = None if fence else re.match(r'^#+\s+(.*)', line)
        if m:
            found.add(re.sub(r'[^\w\- ]', '', m.group(1).strip().lower()).replace(' ', '-'))
    return found
files = glob.glob('docs/**/*.md', recursive=True) + glob.glob('*/README.md') + ['README.md']
bad = []
for f in files:
    for m in re.finditer(r'\]\(([^)\s]+)\)', open(f, encoding='utf-8').read()):
        link = m.group(1)
        if re.match(r'^[a-z]+:', link):
            continue
        path, _, anchor = link.partition('#')
        target = os.path.normpath(os.path.join(os.path.dirname(f), path)) if path else f
        if not os.path.exists(target):
            bad.append(f'{f}: {link}: no such file')
        elif anchor and target.endswith('.md') and anchor not in anchors(target):
            bad.append(f'{f}: {link}: no such heading')
if bad:
    print('\n'.join(bad), file=sys.stderr)
sys.exit(1 if bad else 0)
PY
then
  echo "docs: broken links (above)" >&2
  status=1
else
  echo "docs: every relative link resolves"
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
