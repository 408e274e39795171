"""What the engine's compiled core is built from: its modules and the hash of their sources.

No import of iras here: setup.py loads this file by its path, before the package can be
imported, so the build and iras.logic.core hash the sources one way.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

CORE = ("terms", "database", "unify", "clausevm", "machine", "control", "compile",
        "builtins.termops", "builtins.typecheck", "builtins.arith", "builtins.order")
HERE = Path(__file__).resolve().parent


def source_hash(name: str, folder: Path = HERE) -> str:
    """sha256 of a core module's .py and .pxd (the inputs of its extension), and of every .pxd
    under `folder`: a cimported declaration (hotpath.pxd's inline deref) is compiled into each
    module that cimports it, so editing one makes those builds stale too."""
    h = hashlib.sha256()
    for suffix in (".py", ".pxd"):
        p = folder / f"{name.replace('.', '/')}{suffix}"
        if p.exists():
            h.update(p.read_bytes())
        h.update(b"\0")
    for p in sorted(folder.rglob("*.pxd")):
        h.update(p.relative_to(folder).as_posix().encode() + b"\0" + p.read_bytes() + b"\0")
    return h.hexdigest()
