# SPDX-License-Identifier: BSD-3-Clause
"""Designs: numpy cells, files and JSON round trips, the catalogue."""

import subprocess

import numpy as np
import pytest

import mrs


def test_a_generated_chair_has_its_cells_as_an_n_by_3_integer_array():
    chair = mrs.generate("chair", 30)
    assert len(chair) == 30 and chair.module_count == 30
    assert chair.cells.shape == (30, 3) and chair.cells.dtype == np.int64
    assert len({tuple(c) for c in chair.cells}) == 30
    assert chair.is_connected and chair.has_cells
    # Face links: every link joins cells at L1 distance 1, and there are as many as face-adjacent pairs.
    d = np.abs(chair.cells[chair.links[:, 0]] - chair.cells[chair.links[:, 1]]).sum(axis=1)
    assert (d == 1).all()
    adjacent = sum(1 for i in range(30) for j in range(i + 1, 30)
                   if np.abs(chair.cells[i] - chair.cells[j]).sum() == 1)
    assert chair.link_count == adjacent
    assert sum(1 for f in chair.functions if "sense" in f) == 1


def test_json_and_file_round_trips_give_the_same_design(tmp_path):
    for kind, n in [("table", 40), ("tree", 25), ("polycube-tree", 60)]:
        d = mrs.generate(kind, n, seed=3)
        assert mrs.Design.from_json(d.to_json()) == d
        path = tmp_path / f"{kind}.json"
        d.to_file(str(path))
        assert mrs.Design.from_file(str(path)) == d


def test_a_design_from_its_own_arrays_equals_it():
    d = mrs.generate("mtran-chair", 50)
    again = mrs.Design(cells=d.cells, functions=d.functions, name=d.name)
    assert again == d
    tree = mrs.generate("tree", 20, seed=5)
    assert tree.cells is None
    assert mrs.Design(modules=20, links=tree.links, name="tree", functions=tree.functions) == tree


def test_the_file_written_by_the_tool_is_read_as_the_same_design(tmp_path, tool):
    path = tmp_path / "p.json"
    subprocess.run([tool, "generate", "polycube", "--modules", "200", "--seed", "4", "-o", str(path)], check=True)
    assert mrs.Design.from_file(str(path)) == mrs.generate("polycube", 200, seed=4)


def test_labels_and_indices():
    d = mrs.Design(cells=[[0, 0, 0], [1, 0, 0]], labels=["a", 7], functions=[["sense"], []])
    assert d.labels == ["a", 7]
    assert d.index_of("a") == 0 and d.index_of(7) == 1 and d.index_of("7") is None
    assert d.functions == [["sense"], []]


def test_every_catalogue_kind_is_listed_and_generates_its_count():
    for row in mrs.kinds():
        n = max(row["min_modules"], 50)
        assert len(mrs.generate(row["name"], n)) == n
    with pytest.raises(mrs.InputError):
        mrs.generate("chair", 5)
