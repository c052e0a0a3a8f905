# SPDX-License-Identifier: BSD-3-Clause
"""mrs.cluster, mrs.decide and mrs.sweep against what the tool prints, and invariants of their answers."""

import json
import subprocess

import numpy as np
import pytest

import mrs


def test_every_module_joins_a_nearest_clique_and_cliques_head_their_own_cluster():
    d = mrs.generate("chair", 60)
    r = mrs.cluster(d, n=3, N=3, T=6)
    assert len(r.cliques) >= 1 and r.verified
    assert r.cluster_of.shape == (60,)
    for k, q in enumerate(r.cliques):
        assert r.cluster_of[q] == k and r.hops_to_clique[q] == 0 and r.intra_parent[q] == q
    assert (r.hops_to_clique >= 0).all()
    # Each intra-cluster tree spans its cluster.
    for k, t in enumerate(r.intra_trees):
        assert sorted(t["members"].tolist()) == np.flatnonzero(r.cluster_of == k).tolist()


def test_clusters_are_the_tools(tmp_path, tool):
    path = tmp_path / "c.json"
    mrs.generate("table", 50).to_file(str(path))
    run = subprocess.run([tool, "cluster", str(path), "--n", "2", "--N", "2", "--T", "4", "--json"],
                         capture_output=True, text=True, check=True)
    theirs = json.loads(run.stdout)
    ours = mrs.cluster(mrs.Design.from_file(str(path)), n=2, N=2, T=4)
    assert ours.cliques.tolist() == theirs["cliques"]  # labels are 0..n-1 here
    assert ours.energy_note == theirs["energy_note"].replace("--energy", "energy=")


def test_actions_from_a_plan_move_cliques_away_from_busy_modules():
    start, goal = mrs.generate("chair", 30), mrs.generate("table", 30)
    p = mrs.plan(start, goal, placement="overlap")
    r = mrs.cluster(start, T=0, actions=p.actions)
    busy = set(np.flatnonzero(p.actions > 0).tolist())
    assert r.fallback or not busy & set(r.cliques.tolist())
    with pytest.raises(mrs.InputError):
        mrs.cluster(start, actions=[1, 2, 3])


def test_decide_reads_csv_or_arrays_and_agrees_with_the_tool(repo, tool, tmp_path):
    csv = repo / "docs" / "examples" / "readings.csv"
    config = repo / "docs" / "examples" / "decision.json"
    ours = mrs.decide(str(csv), config=str(config))
    run = subprocess.run([tool, "decide", str(csv), "--config", str(config), "--json"], capture_output=True,
                         text=True, check=True)
    assert ours == json.loads(run.stdout)
    # The same readings given as arrays decide the same morphologies.
    lines = csv.read_text().split("\n")
    names = [n.strip().strip('"') for n in lines[0].split(",")]
    rows = np.array([[float(x) for x in line.split(",")] for line in lines[1:] if line.strip()])
    arrays = mrs.decide({n: rows[:, i] for i, n in enumerate(names)}, config=json.loads(config.read_text()))
    assert [p["decision"] for p in arrays["periods"]] == [p["decision"] for p in ours["periods"]]
    assert arrays["totals"] == ours["totals"]
    with pytest.raises(mrs.InputError, match="expected"):
        mrs.decide({names[0]: [1.0, 2.0], names[1]: [1.0]}, config=str(config))


def test_a_sweep_gives_one_ok_line_per_job_and_resumes(tmp_path):
    campaign = {
        "format": "mrs-campaign-1", "name": "py", "kind": "embed", "params": {"super": "polycube-tree"},
        "grid": [{"sub": ["contraction"], "sub_modules": [10], "super_modules": [40, 80], "algorithm": ["set"],
                  "seed": {"from": 1, "to": 2}}],
    }
    out = mrs.sweep(campaign, jobs=2)
    assert out["total"] == 4 and out["ran"] == 4 and out["failed"] == 0
    assert {r["status"] for r in out["results"]} == {"ok"}
    assert all(r["answer"] == "yes" and r["counters"]["verified"] for r in out["results"])
    path = tmp_path / "r.jsonl"
    mrs.sweep(campaign, output=str(path), jobs=1)
    again = mrs.sweep(campaign, output=str(path), resume=True)
    assert again["skipped"] == 4 and again["ran"] == 0 and len(again["results"]) == 4
    with pytest.raises(mrs.InputError):
        mrs.sweep(campaign, output=str(path))  # an existing results file without resume
    with pytest.raises(mrs.InputError):
        mrs.sweep(dict(campaign, kind="nothing"))
