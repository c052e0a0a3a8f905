# SPDX-License-Identifier: BSD-3-Clause
"""docs/python.md runs: its ```python blocks, executed in order in one namespace, from the repository root (as
the tutorial says)."""

import re


def test_the_tutorial_runs(repo, monkeypatch, capsys):
    text = (repo / "docs" / "python.md").read_text()
    blocks = re.findall(r"^```python\n(.*?)^```", text, flags=re.S | re.M)
    assert len(blocks) >= 8
    monkeypatch.chdir(repo)
    namespace = {"__name__": "tutorial"}
    for i, block in enumerate(blocks):
        exec(compile(block, f"docs/python.md, python block {i + 1}", "exec"), namespace)  # noqa: S102
    printed = capsys.readouterr().out
    assert "<mrs.Design 'chair': 30 modules" in printed
    assert "\nyes " in "\n" + printed and "solved" in printed
