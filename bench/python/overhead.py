#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""What a Python call costs over the C++ call, on the two scale targets:

- embedding: the (2000, 4000) tree pair of bench/embedding_bench.cpp (super = random_polycube_tree(4000, 5000),
  sub = random_contraction(super, 2000, 18000), exact two-pass SET, time limit 20 s), against its Google Benchmark
  `embed/set/yes/m1=2000/m2=4000/ts=0`;
- planning: the 4000-module pair (polycube seed 1 into seed 2, goal as given, planner auto), against
  bench/planning_bench.cpp's `scale/polycube4000-seed1-seed2/as-given`.

The two sides alternate, one run each per round (so a change of load hits both), and the medians of the wall
times are compared: Python's is the whole call (`mrs.embed(...)` / `mrs.plan(...)`, arguments and answer
included), C++'s the benchmark's real time of the same library call. Both come from the same build tree, so
they run the same objects. Out of CI (minutes); `--rounds 1 --only embed` is a smoke run.

  python3 bench/python/overhead.py --build build/release --rounds 5 [--json out.json]

Run it with the Python whose `import mrs` is the package of that build tree (a venv after
`pip install --no-build-isolation .`, or PYTHONPATH=build/release/python).
"""

import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

import mrs

CASES = {
    "embed": ("mrs_embedding_bench", "^embed/set/yes/m1=2000/m2=4000/ts=0/"),
    "plan": ("mrs_planning_bench", "^scale/polycube4000-seed1-seed2/as-given/iterations"),
}


def cpp_seconds(build, case):
    binary, name = CASES[case]
    out = subprocess.run([str(Path(build) / "bench" / binary), f"--benchmark_filter={name}",
                          "--benchmark_format=json"], capture_output=True, text=True, check=True)
    runs = [b for b in json.loads(out.stdout)["benchmarks"] if b.get("run_type") == "iteration"]
    if len(runs) != 1:
        raise SystemExit(f"{binary}: expected one run of {name}, found {len(runs)}")
    unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[runs[0]["time_unit"]]
    return runs[0]["real_time"] * unit


def python_call(case):
    if case == "embed":
        sup = mrs.generate("polycube-tree", 4000, seed=1000 + 4000)
        sub = mrs.random_contraction(sup, 2000, seed=7 * 2000 + 4000)
        return lambda: mrs.embed(sub, sup, algorithm="set", time_limit=20.0, seed=1)
    start, goal = mrs.generate("polycube", 4000, seed=1), mrs.generate("polycube", 4000, seed=2)
    return lambda: mrs.plan(start, goal)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", default="build/release", help="the build tree of the benchmarks and the module")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--only", choices=sorted(CASES), action="append")
    parser.add_argument("--json", help="also write the figures to this file")
    args = parser.parse_args()
    report = {}
    for case in args.only or sorted(CASES):
        call = python_call(case)
        py, cpp, library = [], [], []
        for _ in range(args.rounds):
            cpp.append(cpp_seconds(args.build, case))
            t0 = time.perf_counter()
            answer = call()
            py.append(time.perf_counter() - t0)
            library.append(answer.seconds)
            ok = answer.answer == "yes" if case == "embed" else answer.status == "solved"
            if not ok:
                raise SystemExit(f"{case}: unexpected answer {answer!r}")
        m_py, m_cpp = statistics.median(py), statistics.median(cpp)
        # The binding's own cost, free of the load's noise between processes: the call's wall time minus the
        # seconds the library measured inside it (same process, same run).
        binding = statistics.median(p - l for p, l in zip(py, library))
        report[case] = {"python_s": py, "cpp_s": cpp, "library_seconds_field": library, "median_python_s": m_py,
                        "median_cpp_s": m_cpp, "overhead_percent": 100.0 * (m_py - m_cpp) / m_cpp,
                        "median_binding_s": binding, "binding_percent": 100.0 * binding / statistics.median(library)}
        print(f"{case:6s} python median {m_py:.4f} s  C++ median {m_cpp:.4f} s  overhead "
              f"{report[case]['overhead_percent']:+.1f} %  ({args.rounds} rounds; python {', '.join(f'{x:.3f}' for x in py)}; "
              f"C++ {', '.join(f'{x:.3f}' for x in cpp)}); around the library's own seconds: "
              f"{1000 * binding:.2f} ms ({report[case]['binding_percent']:.2f} %)", flush=True)
    if args.json:
        Path(args.json).write_text(json.dumps(report, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
