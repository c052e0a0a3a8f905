#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
r"""Size rules of docs/style.md (rule 16): no function over N lines (default 120) and no file over M lines (default 700)
in the product source, that is every C++ file under */src and */include, cli/ and python/src; tests/, bench/,
fuzz/ and build/ are not product source.

    scripts/function_lengths.py [--max-lines 120] [--max-file-lines 700] [--top K] [PATH...]

Lists every function, method and lambda longer than the limit as `file:line: N lines  name`, longest first,
then every file over the file limit, and exits 1 if there is any (0 otherwise). --top K also prints the K longest
functions whatever their length. PATH narrows the scan to some files or folders.

How: a brace-matching scanner, not clang. `clang-14 -Xclang -ast-dump=json` was tried first and is exact, but
on this tree one translation unit (planning/src/ompl_planner.cpp, with OMPL and Boost) takes 115 s and writes
1.9 GB of JSON, so the whole tree would take over an hour. The scanner blanks comments, string, character and
raw-string literals and preprocessor lines, splits the rest into tokens, and classifies each `{` by what stands
before it:
  * `name(...) [const|noexcept|override|final|&|&&|-> type|: init-list] {` is a function or method body, unless
    `name` is a control keyword (if, for, while, switch, catch);
  * `[captures] {` or `[captures](...) [mutable|-> type] {` is a lambda body (a `[` after an identifier is an
    array subscript, not a capture);
  * anything else (namespace, class, enum, brace initialiser, plain block) is not a function.
A function's length counts its lines from the line of its name (a lambda's from its `[`) to its closing `}`,
both included; a function's length includes the lambdas and local classes in it, and each lambda is also
listed on its own. A file's length is its number of lines, as `wc -l` counts them.

Cross-check of the named functions (clang-tidy's check skips lambdas, and counts body lines only, so a line or two
fewer than here):
    run-clang-tidy-14 -p build/release -j 1 -quiet -checks='-*,readability-function-size' \
      -config='{CheckOptions: [{key: readability-function-size.LineThreshold, value: 120}]}' \
      -extra-arg=-Wno-unknown-warning-option -header-filter='/[a-z_]+/(src|include)/' '([a-z_]+/src/|cli/)'
"""
from __future__ import annotations

import argparse
import re
import sys
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SUFFIXES = {".cpp", ".hpp", ".h", ".cc", ".hh", ".ipp", ".inc"}
EXCLUDED_TOP = {"tests", "bench", "fuzz", "build", ".git"}
CONTROL = {"if", "for", "while", "switch", "catch"}
QUALIFIERS = {"const", "noexcept", "override", "final", "mutable", "constexpr", "volatile", "&", "&&", "try"}
QUALIFIERS_WITH_ARGS = {"noexcept", "decltype", "requires", "throw", "alignas"}
NOT_NAMES = {"return", "sizeof", "alignof", "decltype", "co_return", "co_yield", "throw", "case", "new", "delete",
             "static_assert", "typeid"}
TOKEN = re.compile(r"[A-Za-z_][A-Za-z_0-9]*|\d[\w.']*|->|::|&&|\|\||[^\s\w]")


@dataclass
class Function:
    path: str
    line: int
    length: int
    name: str


def product_files(paths: list[str]) -> list[Path]:
    """Every C++ file of the product source, or of the given paths."""
    roots = [ROOT / p for p in paths] if paths else [ROOT]
    found = []
    for root in roots:
        candidates = [root] if root.is_file() else root.rglob("*")
        for f in candidates:
            if not f.is_file() or f.suffix not in SUFFIXES:
                continue
            rel = f.relative_to(ROOT).parts
            if rel[0] in EXCLUDED_TOP:
                continue
            if rel[0] == "python":
                in_product = rel[1:2] == ("src",)
            else:
                in_product = rel[0] == "cli" or any(part in ("src", "include") for part in rel[1:-1])
            if in_product:
                found.append(f)
    return sorted(set(found))


def blank(text: str) -> str:
    """The text with comments, literals and preprocessor lines replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    at_line_start = True

    def keep_newlines(s: str) -> str:
        return "".join(c if c == "\n" else " " for c in s)

    while i < n:
        c = text[i]
        if at_line_start and c == "#":
            j = i
            while j < n and text[j] != "\n":
                j += 2 if text[j] == "\\" and j + 1 < n else 1
            out.append(keep_newlines(text[i:j]))
            i = j
            continue
        if c == "\n":
            at_line_start = True
            out.append(c)
            i += 1
            continue
        if c in " \t\r":
            out.append(c)
            i += 1
            continue
        at_line_start = False
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(keep_newlines(text[i:j]))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(keep_newlines(text[i:j]))
            i = j
        elif c == "R" and text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")
                                                        or text[i - 2:i] in ("u8",) or text[i - 1] in "LuU"):
            m = re.match(r'R"([^(\s]{0,16})\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            end = text.find(")" + m.group(1) + '"', i + m.end())
            end = n if end < 0 else end + len(m.group(1)) + 2
            out.append(keep_newlines(text[i:end]))
            i = end
        elif c == '"' or (c == "'" and not _is_digit_separator(text, i)):
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(keep_newlines(text[i:j + 1]))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def _is_digit_separator(text: str, i: int) -> bool:
    """Whether the quote at i separates digits (1'000) rather than opening a character literal."""
    j = i
    while j > 0 and (text[j - 1].isalnum() or text[j - 1] in "_.'"):
        j -= 1
    return j < i and text[j].isdigit()


def tokens(text: str) -> list[tuple[str, int]]:
    """(token, line) for every token of the blanked text."""
    result = []
    line = 1
    pos = 0
    for m in TOKEN.finditer(text):
        line += text.count("\n", pos, m.start())
        pos = m.start()
        result.append((m.group(), line))
    return result


def functions_in(path: Path) -> list[Function]:
    """Every function, method and lambda body defined in one file."""
    toks = tokens(blank(path.read_text(encoding="utf-8", errors="replace")))
    words = [t for t, _ in toks]
    partner = _match_brackets(words)
    found = []
    for i, t in enumerate(words):
        if t != "{" or i not in partner:
            continue
        head = _function_head(words, partner, i)
        if head is None:
            continue
        start, name = head
        end_line = toks[partner[i]][1]
        found.append(Function(str(path.relative_to(ROOT)), toks[start][1], end_line - toks[start][1] + 1, name))
    return found


def _match_brackets(words: list[str]) -> dict[int, int]:
    """Index of the partner of every (), [] and {} that has one."""
    partner: dict[int, int] = {}
    stacks: dict[str, list[int]] = {"(": [], "[": [], "{": []}
    closing = {")": "(", "]": "[", "}": "{"}
    for i, t in enumerate(words):
        if t in stacks:
            stacks[t].append(i)
        elif t in closing and stacks[closing[t]]:
            j = stacks[closing[t]].pop()
            partner[i], partner[j] = j, i
    return partner


def _function_head(words: list[str], partner: dict[int, int], brace: int) -> tuple[int, str] | None:
    """(index of the name or capture token, name) if the `{` at brace opens a function or lambda body."""
    j = brace - 1
    while j >= 0:
        t = words[j]
        if t in QUALIFIERS:
            j -= 1
        elif t == "]":
            return _lambda_head(words, partner, j)
        elif t == ")" and j in partner:
            k = partner[j]
            before = words[k - 1] if k > 0 else ""
            if before in QUALIFIERS_WITH_ARGS:
                j = k - 2
                continue
            if before in (":", ",") or (before and _is_name(before) and k >= 2 and words[k - 2] in (":", ",")):
                # A member initialiser `name_(x)` of a constructor's init list.
                j = _skip_init_list(words, partner, j)
                if j is None:
                    return None
                continue
            return _call_head(words, partner, k)
        elif t == "}" and j in partner:
            # `name_{x}` in a constructor's init list.
            k = partner[j]
            if k >= 2 and _is_name(words[k - 1]) and words[k - 2] in (":", ","):
                j = _skip_init_list(words, partner, j)
                if j is None:
                    return None
                continue
            return None
        else:
            arrow = _trailing_return_arrow(words, partner, j)
            if arrow is None:
                return None
            j = arrow - 1
    return None


def _skip_init_list(words: list[str], partner: dict[int, int], j: int) -> int | None:
    """From the last item of a constructor's init list, the index of the `)` closing its parameters."""
    while j >= 0:
        if words[j] in (")", "}") and j in partner:
            k = partner[j]
            j = k - 1
            # Skip the member's (possibly qualified, possibly templated) name.
            while j >= 0 and (_is_name(words[j]) or words[j] in ("::", "<", ">", ",", "...")) \
                    and words[j] not in (":", ","):
                j -= 1
            if j < 0:
                return None
            if words[j] == ",":
                j -= 1
                continue
            if words[j] == ":":
                return j - 1
            return None
        return None
    return None


def _trailing_return_arrow(words: list[str], partner: dict[int, int], j: int) -> int | None:
    """The index of `->` of a trailing return type that ends at j, if there is one."""
    steps = 0
    while j >= 0 and steps < 80:
        t = words[j]
        if t in (";", "{", "}", "="):
            return None
        if t == "->":
            return j
        if t in (")", "]") and j in partner:
            j = partner[j]
        j -= 1
        steps += 1
    return None


def _is_name(t: str) -> bool:
    return bool(re.fullmatch(r"[A-Za-z_]\w*", t))


def _call_head(words: list[str], partner: dict[int, int], paren: int) -> tuple[int, str] | None:
    """Classifies `X(...) {` by what X is: a function's name, a lambda's captures, a keyword, an operator."""
    before = words[paren - 1] if paren > 0 else ""
    if before == "]":
        return _lambda_head(words, partner, paren - 1)
    if before == ">":
        # `f<T>(...)` (an explicit specialisation) or `[]<typename T>(...)` (a templated lambda).
        depth, j = 0, paren - 1
        while j >= 0:
            depth += {">": 1, "<": -1}.get(words[j], 0)
            if depth == 0:
                break
            j -= 1
        if j > 0 and words[j - 1] == "]":
            return _lambda_head(words, partner, j - 1)
        if j > 0 and _is_name(words[j - 1]):
            return j - 1, words[j - 1]
        return None
    for back in (1, 2, 3):
        if paren - back >= 0 and words[paren - back] == "operator":
            return paren - back, "operator" + "".join(words[paren - back + 1:paren])
    if not _is_name(before) or before in CONTROL or before in NOT_NAMES:
        return None
    if before == "constexpr" and paren >= 2 and words[paren - 2] == "if":
        return None
    name = before
    j = paren - 2
    while j >= 1 and words[j] == "::" and _is_name(words[j - 1]):
        name = words[j - 1] + "::" + name
        j -= 2
    if j >= 0 and words[j] == "~":
        name = "~" + name
    return paren - 1, name


def _lambda_head(words: list[str], partner: dict[int, int], close: int) -> tuple[int, str] | None:
    """`[captures]` ending at close opens a lambda unless the `[` follows a name (a subscript)."""
    if close not in partner:
        return None
    k = partner[close]
    before = words[k - 1] if k > 0 else ""
    if before == "operator":
        return k - 1, "operator[]"
    if (_is_name(before) and before not in NOT_NAMES) or before in ("]", ")"):
        return None
    return k, "lambda"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--max-lines", type=int, default=120, help="longest function allowed (default 120)")
    ap.add_argument("--max-file-lines", type=int, default=700, help="longest file allowed (default 700)")
    ap.add_argument("--top", type=int, default=0, help="also print the K longest functions")
    ap.add_argument("paths", nargs="*", help="files or folders to scan (default: the product source)")
    args = ap.parse_args()

    files = product_files(args.paths)
    functions = [f for path in files for f in functions_in(path)]
    functions.sort(key=lambda f: (-f.length, f.path, f.line))
    long_functions = [f for f in functions if f.length > args.max_lines]
    long_files = []
    for path in files:
        with open(path, "rb") as fh:
            n = fh.read().count(b"\n")
        if n > args.max_file_lines:
            long_files.append((n, str(path.relative_to(ROOT))))
    long_files.sort(reverse=True)

    print(f"{len(files)} files, {len(functions)} functions and lambdas scanned")
    print(f"{len(long_functions)} functions over {args.max_lines} lines:")
    for f in long_functions:
        print(f"  {f.path}:{f.line}: {f.length} lines  {f.name}")
    print(f"{len(long_files)} files over {args.max_file_lines} lines:")
    for n, p in long_files:
        print(f"  {p}: {n} lines")
    if args.top:
        print(f"the {args.top} longest functions:")
        for f in functions[:args.top]:
            print(f"  {f.path}:{f.line}: {f.length} lines  {f.name}")
    return 1 if long_functions or long_files else 0


if __name__ == "__main__":
    sys.exit(main())
