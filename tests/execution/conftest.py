"""Fixtures shared by the execution tests."""

from __future__ import annotations

import pytest


@pytest.fixture()
def fresh_cell():
    """A cell of its own for one test (a test that changes its physics or leaves parts moved)."""
    from iras.cell import Cell

    c = Cell()
    yield c
    c.close()
