# SPDX-License-Identifier: BSD-3-Clause
"""The package under test is the installed one, and its errors are the tool's."""

import os
import subprocess

import numpy as np
import pytest

import mrs


def test_the_package_is_imported_from_an_installation_not_the_source_tree(repo):
    where = os.path.realpath(mrs.__file__)
    if os.environ.get("MRS_EXPECT_INSTALLED") == "1":
        assert "site-packages" in where or "dist-packages" in where, where
        assert not where.startswith(os.path.realpath(repo / "python")), where
    assert mrs.__version__.count(".") == 2


def test_input_error_is_a_value_error_with_the_tools_message(tmp_path, tool):
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "mrs-design-1", "modules": [{"id": 0, "cell": [0, 0]}]}')
    with pytest.raises(mrs.InputError) as caught:
        mrs.Design.from_file(str(bad))
    assert isinstance(caught.value, ValueError)
    run = subprocess.run([tool, "show", str(bad)], capture_output=True, text=True)
    assert run.returncode == 2
    assert run.stderr.strip() == "mrs: " + str(caught.value)
    assert caught.value.source == str(bad)
    assert caught.value.position in str(caught.value)


def test_an_unknown_kind_raises_the_message_of_mrs_generate(tool):
    with pytest.raises(mrs.InputError) as caught:
        mrs.generate("no-such-kind", 10)
    run = subprocess.run([tool, "generate", "no-such-kind", "--modules", "10"], capture_output=True, text=True)
    assert run.returncode == 2
    # The tool writes the message on one line (a newline as the two characters \\n), at most 1000 characters.
    shown = str(caught.value).replace("\n", "\\n")
    assert run.stderr.startswith("mrs: " + shown[:900])


def test_errors_of_arrays_name_the_offending_entry():
    with pytest.raises(mrs.InputError, match=r"modules\[1\]"):
        mrs.Design(cells=np.array([[0, 0, 0], [0, 0, 0]]))
    with pytest.raises(mrs.InputError, match="integers"):
        mrs.Design(cells=np.array([[0.5, 0, 0]]))
    with pytest.raises(mrs.InputError, match=r"links\[0\]\[1\]"):
        mrs.Design(modules=2, links=[[0, 5]])
