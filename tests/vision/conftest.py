"""Shared fixtures: one simulated cell and one locator for the rendered tests of this folder."""

import pytest


@pytest.fixture(scope="session")
def kb():
    from iras.kb import get_kb
    return get_kb()


@pytest.fixture(scope="session")
def cell(kb):
    from iras.cell import Cell
    c = Cell(kb)
    yield c
    c.close()


@pytest.fixture(scope="session")
def locator(kb):
    from iras.vision.locator import VisionLocator
    return VisionLocator(kb)
