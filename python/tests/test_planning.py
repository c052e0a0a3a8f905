# SPDX-License-Identifier: BSD-3-Clause
"""mrs.plan and mrs.check_plan: moves as arrays that replay to the goal, the bound, the tool's JSON, and the
checker's property (a generated plan is accepted, a tampered one refused)."""

import json
import re
import subprocess

import numpy as np
import pytest

import mrs

try:
    from hypothesis import given, settings, strategies as st
except ImportError:
    given = None


def replay(start, moves):
    """The cells after the moves, replayed with numpy alone (module index -> cell)."""
    cells = start.cells.copy()
    for module, fx, fy, fz, tx, ty, tz, kind in moves:
        assert (cells[module] == (fx, fy, fz)).all()
        assert kind in (0, 1)
        cells[module] = (tx, ty, tz)
    return cells


def placed(goal, placement):
    return goal.cells @ placement["rotation"].T + placement["translation"]


def test_a_chair_becomes_a_table_by_checked_moves():
    start, goal = mrs.generate("chair", 30), mrs.generate("table", 30)
    p = mrs.plan(start, goal, placement="overlap")
    assert p.status == "solved" and p.verified
    assert p.moves.shape == (len(p), 8) and p.moves.dtype == np.int64
    assert len(p) >= p.bound > 0
    assert p.actions.sum() == len(p)
    end = replay(start, p.moves)
    target = placed(goal, p.placement)
    # Every goal module's placed cell ends holding its assigned start module, which has its functions.
    for g, s in enumerate(p.assignment):
        assert (end[s] == target[g]).all()
        assert set(goal.functions[g]) <= set(start.functions[s])
    assert mrs.check_plan(start, goal, p).ok
    assert mrs.check_plan(start, goal, p.moves, placement=p.placement, assignment=p.assignment).ok
    assert mrs.check_plan(start, goal, p.to_json()).ok


def test_parallel_steps_cover_every_move_once_and_are_checked():
    start, goal = mrs.generate("chair", 30), mrs.generate("table", 30)
    p = mrs.plan(start, goal, placement="overlap", parallel=True)
    assert p.status == "solved" and p.steps is not None
    assert sorted(np.concatenate(p.steps).tolist()) == list(range(len(p)))
    assert len(p.steps) >= p.makespan_bound
    assert mrs.check_plan(start, goal, p).ok


def test_the_json_is_the_tools(tmp_path, tool):
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    mrs.generate("polycube", 60, seed=1).to_file(str(a))
    mrs.generate("polycube", 60, seed=2).to_file(str(b))
    run = subprocess.run([tool, "plan", str(a), str(b), "--json"], capture_output=True, text=True)
    theirs = json.loads(run.stdout)
    ours = mrs.plan(mrs.Design.from_file(str(a)), mrs.Design.from_file(str(b))).json()
    for d in [ours, theirs] + ours["attempts"] + theirs["attempts"]:
        d.pop("seconds")
    assert ours == theirs


def test_the_parallel_json_is_the_tools(tmp_path, tool):
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    mrs.generate("chair", 40).to_file(str(a))
    mrs.generate("table", 40).to_file(str(b))
    run = subprocess.run([tool, "plan", str(a), str(b), "--parallel", "--json"], capture_output=True, text=True)
    theirs = json.loads(run.stdout)
    ours = mrs.plan(mrs.Design.from_file(str(a)), mrs.Design.from_file(str(b)), parallel=True).json()
    assert "makespan_ratio" in theirs
    for d in [ours, theirs] + ours["attempts"] + theirs["attempts"]:
        d.pop("seconds")
        if "note" in d:
            d["note"] = re.sub(r"\d+\.\d+ s\b", "(time) s", d["note"])  # the notes time their parts
    assert ours == theirs


def test_bad_inputs_raise_input_errors():
    with pytest.raises(mrs.InputError, match="modules"):
        mrs.plan(mrs.generate("chair", 30), mrs.generate("chair", 40))
    with pytest.raises(mrs.InputError, match="cell"):
        mrs.plan(mrs.generate("tree", 30), mrs.generate("tree", 30))
    with pytest.raises(mrs.InputError, match="unknown placement"):
        mrs.plan(mrs.generate("chair", 30), mrs.generate("table", 30), placement="anywhere")
    far = mrs.Design(cells=mrs.generate("chain", 30).cells + [10**6, 0, 0])
    with pytest.raises(mrs.InputError, match="far from the start"):
        mrs.plan(mrs.generate("chain", 30), far)


def tamper(moves, how, rng, n):
    moves = moves.copy()
    k = rng.integers(len(moves))
    if how == "drop":
        return np.delete(moves, k, axis=0)            # the goal is no longer reached (or a later move breaks)
    if how == "teleport":
        moves[k, 4:7] += (0, 0, 7)                    # not a slide nor a convex transition
        return moves
    if how == "wrong-module":
        moves[k, 0] = (moves[k, 0] + 1 + rng.integers(n - 1)) % n
        return moves                                   # another module: it is not on the move's `from` cell
    if how == "swap" and len(moves) > 1:
        j = (k + 1) % len(moves)
        if (moves[k] == moves[j]).all():
            return None
        moves[[k, j]] = moves[[j, k]]
        return moves
    return None


if given is not None:
    @settings(max_examples=25, deadline=None)
    @given(st.integers(6, 60), st.integers(0, 10**6), st.sampled_from(["drop", "teleport", "wrong-module", "swap"]),
           st.integers(0, 2**32 - 1))
    def test_the_checker_accepts_generated_plans_and_refuses_tampered_ones(n, seed, how, salt):
        start, goal = mrs.generate("polycube", n, seed=seed), mrs.generate("polycube", n, seed=seed + 1)
        p = mrs.plan(start, goal, placement="overlap", time_limit=20)
        if p.status != "solved":
            return
        assert mrs.check_plan(start, goal, p.moves, placement=p.placement).ok
        assert mrs.check_plan(start, goal, p).ok
        if len(p) == 0:
            return
        broken = tamper(p.moves, how, np.random.default_rng(salt), n)
        if broken is None:
            return
        if how == "swap":
            # Two moves exchanged may still be a valid plan; the checker must agree with a numpy replay that
            # judges only what it can (the modules on their `from` cells).
            try:
                replay(start, broken)
            except AssertionError:
                assert not mrs.check_plan(start, goal, broken, placement=p.placement).ok
            return
        verdict = mrs.check_plan(start, goal, broken, placement=p.placement, assignment=p.assignment,
                                 actions=p.actions)
        assert not verdict.ok and verdict.reason


def test_a_plan_file_written_by_the_tool_is_checked_and_a_tampered_one_refused(tmp_path, tool):
    a, b, out = tmp_path / "a.json", tmp_path / "b.json", tmp_path / "plan.json"
    mrs.generate("chair", 30).to_file(str(a))
    mrs.generate("table", 30).to_file(str(b))
    subprocess.run([tool, "plan", str(a), str(b), "--place", "overlap", "-o", str(out)], check=True,
                   capture_output=True)
    start, goal = mrs.Design.from_file(str(a)), mrs.Design.from_file(str(b))
    assert mrs.check_plan(start, goal, out.read_text()).ok
    doc = json.loads(out.read_text())
    doc["moves"][3]["to"][2] += 5
    verdict = mrs.check_plan(start, goal, doc)
    assert not verdict.ok and verdict.failed_step == 3


def strip_seconds(d):
    d.pop("seconds")
    return d


def test_a_30_module_target_is_formed_inside_a_100_module_robot(tmp_path, tool):
    robot, target = mrs.generate("chair", 100), mrs.generate("table", 30)
    p = mrs.plan(robot, target)
    assert isinstance(p, mrs.FewerPlanResult)
    assert p.status == "solved" and p.verified and not p.already_embedded
    assert len(p) >= p.bound > 0 and p.moves.shape == (len(p), 8)
    # The moves replay to the final configuration, and the target embeds in it by the returned witness.
    end = replay(robot, p.moves)
    assert (end == p.final.cells).all()
    assert mrs.check_embedding(target, p.final, p.mapping, p.paths).ok
    assert mrs.embed(target, p.final).answer == "yes"
    # The assigned modules stand on the placed target cells, with the target's functions.
    where = placed(target, p.placement)
    for g, s in enumerate(p.assignment):
        assert (end[s] == where[g]).all()
        assert set(target.functions[g]) <= set(robot.functions[s])
    # The JSON is the tool's, key for key (timing aside).
    a, b = tmp_path / "robot.json", tmp_path / "target.json"
    robot.to_file(str(a))
    target.to_file(str(b))
    run = subprocess.run([tool, "plan", str(a), str(b), "--json"], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    theirs = json.loads(run.stdout, object_pairs_hook=dict)
    assert strip_seconds(p.json()) == strip_seconds(theirs)
    assert list(json.loads(p.to_json())) == list(json.loads(run.stdout))
    assert p.json()["fewer_modules"] == {"robot": 100, "target": 30, "already_embedded": False,
                                         "placements_tried": p.placements_tried}


def test_an_already_embedded_target_takes_no_move(tmp_path, tool):
    robot, target = mrs.generate("chair", 100), mrs.generate("chair", 30)
    p = mrs.plan(robot, target)
    assert p.status == "solved" and p.already_embedded and len(p) == 0 and p.bound == 0
    assert p.embedding_answer == "yes" and p.json()["answered_by"] == "embedding"
    assert mrs.check_embedding(target, robot, p.mapping, p.paths).ok
    assert (p.final.cells == robot.cells).all()
    a, b = tmp_path / "robot.json", tmp_path / "target.json"
    robot.to_file(str(a))
    target.to_file(str(b))
    run = subprocess.run([tool, "plan", str(a), str(b), "--json"], capture_output=True, text=True)
    assert strip_seconds(p.json()) == strip_seconds(json.loads(run.stdout))


def test_a_goal_with_fewer_modules_refuses_what_it_cannot_honour():
    robot, target = mrs.generate("chair", 100), mrs.generate("chair", 30)
    with pytest.raises(mrs.InputError, match="parallel"):
        mrs.plan(robot, target, parallel=True)
    with pytest.raises(mrs.InputError, match="expected 1 to 30 modules"):
        mrs.plan(target, robot)
    with pytest.raises(mrs.InputError, match="unknown OMPL planner"):
        mrs.plan(robot, target, ompl_planner="Nope")
