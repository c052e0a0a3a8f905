# SPDX-License-Identifier: BSD-3-Clause
"""Shared fixtures of the Python tests: the repository (for docs/ and example files) and, when available, the
`mrs` tool, to compare messages and JSON with it (MRS_TOOL, else build/release/cli/mrs)."""

import os
import shutil
from pathlib import Path

import pytest

REPO = Path(os.environ.get("MRS_SOURCE_DIR", Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def repo():
    return REPO


@pytest.fixture(scope="session")
def tool():
    candidate = os.environ.get("MRS_TOOL") or str(REPO / "build" / "release" / "cli" / "mrs")
    if not (os.path.isfile(candidate) and os.access(candidate, os.X_OK)):
        candidate = shutil.which("mrs")
    if not candidate:
        pytest.skip("the mrs tool is not built (set MRS_TOOL)")
    return candidate
