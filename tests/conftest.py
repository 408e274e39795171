"""Every test starts with the package's kb as the process's kb (iras.kb.use_root): a test that
builds a session in a project folder with its own kb/ must not leave it to the next test."""

from __future__ import annotations

import pytest


@pytest.fixture(autouse=True)
def _package_kb():
    yield
    from iras.kb import use_root

    use_root(None)
