"""The digest of the planner's own code, so a changed planner never reuses an old plan.

It hashes the source bytes of every module the task planner runs: iras/planning, iras/dsl and
iras/logic, and iras/geometry and iras/kb, whose predicates and facts the planner's engine calls
(label sets such as the usable grasps come from them): Python files, the Lark grammars and the
engine's Prolog library, walked in a fixed order with each file's relative path. (Not to be confused with iras.planning.codesig, the
codesignation store of planning variables.)
"""

from __future__ import annotations

import hashlib
from functools import lru_cache
from pathlib import Path

PACKAGES = ("planning", "dsl", "logic", "geometry", "kb")
SUFFIXES = (".py", ".lark", ".pl")


def package_root() -> Path:
    """Return the iras package folder."""
    return Path(__file__).resolve().parents[1]


def code_digest(root: str | Path | None = None) -> str:
    """Return a hash of the planner's source files under `root` (default: this iras package)."""
    root = Path(root) if root is not None else package_root()
    h = hashlib.sha256()
    for pkg in PACKAGES:
        for p in sorted((root / pkg).rglob("*")):
            if p.suffix in SUFFIXES and p.is_file() and "__pycache__" not in p.parts:
                h.update(p.relative_to(root).as_posix().encode() + b"\x00")
                h.update(p.read_bytes() + b"\x00")
    return h.hexdigest()[:16]


@lru_cache(maxsize=1)
def planner_code_digest() -> str:
    """Return the digest of the running planner's code (computed once per process)."""
    return code_digest()
