"""The kb as the geometry modules see it: iras.kb.get_kb() for the default root, looked up once.

(get_kb() resolves the default root path on every call, which costs about half a millisecond;
the geometry's inner loops ask for the kb thousands of times.)
"""

from __future__ import annotations

from iras.kb import Kb
from iras.kb import get_kb as _get_kb

_DEFAULT: list[Kb] = []


def get_kb(root=None) -> Kb:
    """Return the kb (the default one cached for the process)."""
    if root is not None:
        return _get_kb(root)
    if not _DEFAULT:
        _DEFAULT.append(_get_kb())
    return _DEFAULT[0]


def reset() -> None:
    """Forget the cached default kb (tests that rewrite kb files)."""
    _DEFAULT.clear()
