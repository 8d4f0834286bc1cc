"""Fixtures of the OAC tests (helpers live in ``oac_helpers``)."""

from __future__ import annotations

import pytest

from oac_helpers import Workspace


@pytest.fixture
def workspace(tmp_path) -> Workspace:
    """A temporary folder with the shipped library and scene copied into it."""
    return Workspace(tmp_path)
