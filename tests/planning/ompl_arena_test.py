#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Planner Arena step: Debian's converter (ompl-demos' ompl_benchmark_statistics) turns an OMPL
benchmark log written by mrs into Planner Arena's SQLite database, with one row per planner and per run, and our
own run properties (moves, checked, bound) as columns. Exit 77 (skipped) when the converter is not installed.

    ompl_arena_test.py LOG [CONVERTER]
"""
import os
import re
import shutil
import sqlite3
import subprocess
import sys
import tempfile


def main() -> int:
    log = sys.argv[1]
    converter = sys.argv[2] if len(sys.argv) > 2 else None
    converter = converter or shutil.which("ompl_benchmark_statistics") or shutil.which("ompl_benchmark_statistics.py")
    if not converter or not os.path.exists(converter):
        print("SKIP: ompl_benchmark_statistics not installed (Debian package ompl-demos)")
        return 77
    with open(log, encoding="utf-8") as f:
        text = f.read()
    # The planners and run counts the log states, read independently of the converter.
    blocks = re.findall(r"^(control_\w+|geometric_\w+)\n.*?^(\d+) runs$", text, re.S | re.M)
    want = {name: int(runs) for name, runs in blocks}
    assert want, "the log names no planner"
    with tempfile.TemporaryDirectory() as tmp:
        db = os.path.join(tmp, "arena.db")
        subprocess.run([sys.executable, converter, "-d", db, log], check=True, capture_output=True)
        con = sqlite3.connect(db)
        got = dict(con.execute("SELECT plannerConfigs.name, COUNT(*) FROM runs "
                               "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id GROUP BY plannerConfigs.name"))
        assert got == want, f"runs per planner: database {got}, log {want}"
        columns = {row[1] for row in con.execute("PRAGMA table_info(runs)")}
        for column in ("time", "solved", "moves", "checked", "bound"):
            assert column in columns, f"runs table lacks {column}: {sorted(columns)}"
        unchecked = con.execute("SELECT COUNT(*) FROM runs WHERE solved = 1 AND checked != 1").fetchone()[0]
        assert unchecked == 0, f"{unchecked} solved runs without a checked plan"
        experiments = [r[0] for r in con.execute("SELECT name FROM experiments")]
        assert len(experiments) == 1 and experiments[0].startswith("mrs-"), experiments
    print(f"ok: {len(want)} planners, {sum(want.values())} runs in Planner Arena's database")
    return 0


if __name__ == "__main__":
    sys.exit(main())
