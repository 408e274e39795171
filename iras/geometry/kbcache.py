"""The kb as the geometry modules see it: iras.kb.get_kb() for the default root, looked up once.

(get_kb() resolves the default root path on every call, which costs about half a millisecond;
the geometry's inner loops ask for the kb thousands of times.)
"""

from __future__ import annotations

from pathlib import Path

from iras.kb import Kb
from iras.kb import get_kb as _get_kb
from iras.kb.loader import default_root

_DEFAULT: list[tuple[Path, Kb]] = []


def get_kb(root=None) -> Kb:
    """Return the kb (the default one cached for the process, following iras.kb.use_root)."""
    if root is not None:
        return _get_kb(root)
    here = default_root()       # the same Path object until use_root changes it
    if not _DEFAULT or _DEFAULT[0][0] is not here:
        _DEFAULT[:] = [(here, _get_kb(here))]
    return _DEFAULT[0][1]


def reset() -> None:
    """Forget the cached default kb (tests that rewrite kb files)."""
    _DEFAULT.clear()
