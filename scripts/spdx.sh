#!/usr/bin/env bash
# SPDX licence lines: every C++ source and header, CMake file, shell and Python script of the project carries
# "SPDX-License-Identifier: BSD-3-Clause" (the LICENSE file) in its first lines.
#
#   scripts/spdx.sh          list the files that lack it; exit 1 if any (ctest: project.spdx_lines)
#   scripts/spdx.sh --add    add it (after a shebang line, if any) to the files that lack it
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
line="SPDX-License-Identifier: BSD-3-Clause"
missing=()
while IFS= read -r f; do
  [[ -f $f ]] || continue
  head -n 3 "$f" | grep -q "$line" || missing+=("$f")
done < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.cmake' '*CMakeLists.txt' '*.sh' '*.py' '*.in' 2>/dev/null ||
         find . -path ./build -prune -o \( -name '*.cpp' -o -name '*.hpp' -o -name '*.cmake' -o -name CMakeLists.txt \
           -o -name '*.sh' -o -name '*.py' \) -print)
if [[ ${1:-} != --add ]]; then
  if ((${#missing[@]})); then
    printf 'no SPDX line in the first 3 lines (scripts/spdx.sh --add adds it): %s\n' "${missing[@]}" >&2
    exit 1
  fi
  echo "every source file has its SPDX line"
  exit 0
fi
for f in "${missing[@]}"; do
  case $f in
    *.cpp|*.hpp|*.h) comment="// $line" ;;
    *.in) case $f in *.hpp.in|*.h.in) comment="// $line" ;; *) comment="# $line" ;; esac ;;
    *) comment="# $line" ;;
  esac
  tmp=$(mktemp)
  if head -n 1 "$f" | grep -q '^#!'; then
    { head -n 1 "$f"; echo "$comment"; tail -n +2 "$f"; } > "$tmp"
  else
    { echo "$comment"; cat "$f"; } > "$tmp"
  fi
  chmod --reference="$f" "$tmp"
  mv "$tmp" "$f"
  echo "added: $f"
done
