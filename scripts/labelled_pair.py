#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes a labelled random pair: polycube N seed S into seed S+1, 5 % wheel and 5 % sense at random places
(Python's random.Random(S)), the same counts in start and goal. Usage: labelled_pair.py MRS N S OUTDIR"""
import json, random, subprocess, sys, os
mrs, n, s, out = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
os.makedirs(out, exist_ok=True)
rng = random.Random(s)
k = max(1, n * 5 // 100)
for name, seed in (("a", s), ("b", s + 1)):
    path = f"{out}/{name}.json"
    subprocess.run([mrs, "generate", "polycube", "--modules", str(n), "--seed", str(seed), "-o", path], check=True)
    d = json.load(open(path))
    picks = rng.sample(range(n), 2 * k)
    for i in picks[:k]:
        d["modules"][i]["functions"] = ["wheel"]
    for i in picks[k:]:
        d["modules"][i]["functions"] = ["sense"]
    json.dump(d, open(path, "w"))
print(f"{out}/a.json {out}/b.json")
