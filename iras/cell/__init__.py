"""The simulated work cell (PyBullet). Only this package imports pybullet."""

import os as _os
import sys as _sys


def _quiet_import_pybullet() -> None:
    """Import pybullet with file descriptor 2 silenced (it prints its build time there)."""
    if "pybullet" in _sys.modules:
        return
    try:
        _sys.stderr.flush()
        saved = _os.dup(2)
    except (OSError, ValueError):
        import pybullet
        return
    devnull = _os.open(_os.devnull, _os.O_WRONLY)
    try:
        _os.dup2(devnull, 2)
        import pybullet  # noqa: F401
    finally:
        _os.dup2(saved, 2)
        _os.close(saved)
        _os.close(devnull)


_quiet_import_pybullet()

from iras.cell.scene import Cell

__all__ = ["Cell"]
