"""Shared fixtures: one planning context (engine + geometry + rules) per test session."""

import pytest


@pytest.fixture(scope="session")
def ctx():
    from iras.planning.api import context

    return context()


@pytest.fixture(scope="session")
def peg_plan(ctx):
    from iras.planning.api import plan_assembly

    return plan_assembly("peg_in_hole", cache=False)
