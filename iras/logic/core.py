"""Which build of the engine's core runs: the Cython extension modules or the pure-Python source.

What the data is:
  CORE   = tuple of module names under iras.logic that setup.py compiles with Cython
           ("builtins.termops" is iras/logic/builtins/termops.py)
  stamp  = core_stamp.json beside them: {module: sha256 of its .py and .pxd, and of every
           .pxd of the core (one may be cimported)} at build time (iras.logic.core_sources)

The .py files stay the source; a compiled module is used only when its extension file exists
and was built from the .py/.pxd as they are now (an edited module runs as Python until it is
rebuilt: `pip install -e .`). IRAS_PURE=1 in the environment runs every core module as Python.
Python's import system would otherwise take a stale extension before the source, so a meta-path
finder loads the source of each core module that must not run compiled.
"""

from __future__ import annotations

import importlib.machinery
import importlib.util
import json
import os
import sys
from pathlib import Path

from iras.logic.core_sources import CORE, HERE, source_hash

STAMP = HERE / "core_stamp.json"


def extension_file(name: str, folder: Path = HERE) -> Path | None:
    """The built extension module of `name` beside its source, or None."""
    for suffix in importlib.machinery.EXTENSION_SUFFIXES:
        p = folder / f"{name.replace('.', '/')}{suffix}"
        if p.exists():
            return p
    return None


def status_of(name: str, folder: Path = HERE, stamp: dict | None = None) -> str:
    """'compiled', or why the module runs as Python ('IRAS_PURE', 'not built', 'stale build')."""
    if os.environ.get("IRAS_PURE"):
        return "IRAS_PURE"
    if extension_file(name, folder) is None:
        return "not built"
    if stamp is None:
        stamp = read_stamp(folder / STAMP.name)
    if stamp.get(name) != source_hash(name, folder):
        return "stale build"
    return "compiled"


def read_stamp(path: Path = STAMP) -> dict:
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


class _SourceFinder:
    """Meta-path finder: the listed iras.logic modules load from their .py source."""

    def __init__(self, names: set[str]):
        self.names = names

    def find_spec(self, fullname, path=None, target=None):
        if fullname not in self.names:
            return None
        rel = fullname[len("iras.logic."):].replace(".", "/")
        return importlib.util.spec_from_file_location(fullname, HERE / f"{rel}.py")


# all or nothing: a compiled module takes the extension types of the others (machine's Var is
# terms' C type), so one module that must run as Python makes them all run as Python
_stamp = read_stamp()
STATUS = {n: status_of(n, stamp=_stamp) for n in CORE}
if any(s != "compiled" for s in STATUS.values()):
    sys.meta_path.insert(0, _SourceFinder({f"iras.logic.{n}" for n in CORE}))


def compiled() -> bool:
    """Whether every core module of the engine runs as a compiled (Cython) extension."""
    import importlib

    for n in CORE:
        mod = importlib.import_module(f"iras.logic.{n}")
        if str(getattr(mod, "__file__", "")).endswith(".py"):
            return False
    return True


def describe() -> str:
    """One line for reports: which core runs, and why not compiled where it is not."""
    if compiled():
        return "engine core: compiled (Cython)"
    why = sorted({s for s in STATUS.values() if s != "compiled"})
    return f"engine core: pure Python ({', '.join(why)})"


__all__ = ["CORE", "STATUS", "compiled", "describe", "source_hash"]
