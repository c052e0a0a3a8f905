# SPDX-License-Identifier: BSD-3-Clause
"""mrs.embed and mrs.check_embedding: answers, witnesses, certificates, the tool's JSON, and the checker's
property (a generated witness is accepted, a tampered one refused)."""

import json
import subprocess

import numpy as np
import pytest

import mrs

try:
    from hypothesis import given, settings, strategies as st
except ImportError:  # python3-hypothesis is optional: the properties are then skipped
    given = None


def test_a_small_chair_embeds_in_a_large_one_with_a_checked_witness():
    sub, sup = mrs.generate("chair", 30), mrs.generate("chair", 100)
    r = mrs.embed(sub, sup)
    assert r.answer == "yes" and r.embeds is True and r.verified and bool(r)
    assert r.mapping.shape == (30,) and len(set(r.mapping.tolist())) == 30
    assert len(r.paths) == sub.link_count
    for a, b, path in r.paths:
        assert path[0] == r.mapping[a] and path[-1] == r.mapping[b]
    # Functions are kept: every sub module's functions are among its image's.
    for i, f in enumerate(sub.functions):
        assert set(f) <= set(sup.functions[r.mapping[i]])
    assert mrs.check_embedding(sub, sup, r.mapping, r.paths).ok
    assert mrs.check_embedding(sub, sup, r)
    assert r.stats["seconds"] >= 0 and r.stage in {"placement", "stretch", "monomorphism", "topological", "exact"}


def test_a_larger_design_does_not_embed_and_its_no_is_checked():
    big, small = mrs.generate("chair", 100), mrs.generate("chair", 30)
    r = mrs.embed(big, small)
    assert r.answer == "no" and r.embeds is False and r.mapping is None
    assert r.certificate is not None and r.stage == "necessary"
    assert mrs.check_embedding(big, small, r).ok
    assert mrs.check_embedding(big, small, r.json()).ok


def test_trees_are_decided_by_set_with_the_counters_of_the_cost_model():
    sup = mrs.generate("polycube-tree", 300, seed=2)
    sub = mrs.random_contraction(sup, 80, seed=9)
    r = mrs.embed(sub, sup, algorithm="set")
    assert r.answer == "yes" and r.stage == "set" and r.stats["iterations"] == 1 and r.stats["messages"] > 0


def test_the_json_is_the_tools(tmp_path, tool):
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    mrs.generate("table", 40).to_file(str(a))
    mrs.generate("table", 120).to_file(str(b))
    run = subprocess.run([tool, "embed", str(a), str(b), "--json"], capture_output=True, text=True)
    ours = mrs.embed(mrs.Design.from_file(str(a)), mrs.Design.from_file(str(b))).json()
    theirs = json.loads(run.stdout)
    for d in (ours, theirs):
        d["stats"].pop("seconds")
    assert ours == theirs


def test_bad_parameters_raise_input_errors():
    d = mrs.generate("chair", 30)
    with pytest.raises(mrs.InputError, match="unknown algorithm"):
        mrs.embed(d, d, algorithm="magic")
    with pytest.raises(mrs.InputError, match="not a tree"):
        mrs.embed(d, d, algorithm="set")
    with pytest.raises(mrs.InputError, match="time limit"):
        mrs.embed(d, d, time_limit=-1)


def tampered(witness_mapping, paths, how, rng):
    """A copy of the witness broken in one way the checker must notice."""
    mapping = np.array(witness_mapping)
    paths = [(a, b, np.array(p)) for a, b, p in paths]
    if how == "collide" and len(mapping) > 1:
        i, j = rng.choice(len(mapping), size=2, replace=False)
        mapping[i] = mapping[j]                        # not injective
    elif how == "drop-path" and paths:
        paths.pop(rng.integers(len(paths)))           # a link without a path
    elif how == "cut-path" and paths:
        k = rng.integers(len(paths))
        a, b, p = paths[k]
        paths[k] = (a, b, p[:-1] if len(p) > 1 else np.array([p[0], p[0]]))  # no longer ends at the image of b
    else:
        return None
    return mapping, paths


if given is not None:
    @settings(max_examples=25, deadline=None)
    @given(st.integers(20, 200), st.integers(0, 10**6), st.sampled_from(["collide", "drop-path", "cut-path"]),
           st.integers(0, 2**32 - 1))
    def test_the_checker_accepts_generated_witnesses_and_refuses_tampered_ones(n, seed, how, salt):
        sup = mrs.generate("polycube-tree", n, seed=seed)
        sub = mrs.random_contraction(sup, max(2, n // 3), seed=seed + 1)
        r = mrs.embed(sub, sup)
        assert r.answer == "yes"
        assert mrs.check_embedding(sub, sup, r.mapping, r.paths).ok
        broken = tampered(r.mapping, r.paths, how, np.random.default_rng(salt))
        if broken is not None:
            verdict = mrs.check_embedding(sub, sup, *broken)
            assert not verdict.ok and verdict.reason
