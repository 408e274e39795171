"""Hook specification of the rules pytest plugin: who builds the engine a rule test runs in.

The plugin (iras.dsl.pytest_plugin) collects and runs the tests; the session they run in (the
rule set, the kb and the planner's plan/2) is built above this package, by iras.session (the
`iras_session` pytest11 entry point), so that iras.dsl never imports iras.planning.
"""

from __future__ import annotations

import pytest


@pytest.hookspec(firstresult=True)
def pytest_iras_session(folder, kb):
    """Return an engine with the rule set of `folder`, the kb (True: the package's, else a
    folder), the geometry predicates and plan/2, plan/3, plan_text/2; None to pass."""
