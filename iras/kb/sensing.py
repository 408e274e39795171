"""The sensing error levels of kb/sensing.toml (issue 15): what the simulated sensors add.

`level(name)` returns one level's figures (a SensingLevel); `names()` the levels in file order;
`default_name()` the level used when no `--sensing` is given. A bad file or an unknown name is
a KbError (file:line:col: key: message for the file).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from pathlib import Path

from iras.errors import KbError
from iras.kb.tomlfile import TomlFile

FILE = "sensing.toml"


@dataclass(frozen=True)
class SensingLevel:
    """One level's error figures (units in kb/sensing.toml; all zero: the ideal sensors)."""
    name: str
    pixel_sigma: float = 0.0      # grey levels
    blur_sigma: float = 0.0       # pixels
    k1: float = 0.0               # radial distortion, normalised image coordinates
    k2: float = 0.0
    camera_mm: float = 0.0        # the camera's pose error since calibration (sigma)
    camera_deg: float = 0.0
    light_gain: float = 0.0       # fraction
    light_deg: float = 0.0
    encoder_deg: float = 0.0
    force_n: float = 0.0
    torque_nm: float = 0.0
    width_step_mm: float = 0.0

    @property
    def ideal(self) -> bool:
        """True when every figure is zero: the sensors are exact (today's cell, bit for bit)."""
        return all(getattr(self, f.name) == 0.0 for f in fields(self) if f.name != "name")

    @property
    def lens_distorted(self) -> bool:
        return self.k1 != 0.0 or self.k2 != 0.0


FIGURES = tuple(f.name for f in fields(SensingLevel) if f.name != "name")
SIGNED = ("k1", "k2")             # the lens coefficients may be negative; the rest may not


def _path(root: str | Path | None) -> Path:
    from iras.kb.loader import default_root

    return (Path(root) if root is not None else default_root()) / FILE


def _read(root: str | Path | None) -> tuple[TomlFile, dict[str, SensingLevel], str]:
    f = TomlFile(_path(root))
    levels_node = f.node("levels")
    if not isinstance(levels_node, dict) or not levels_node:
        raise f.error("levels", "expected tables [levels.NAME]")
    levels = {}
    for name, table in levels_node.items():
        key = f"levels.{name}"
        if not isinstance(table, dict):
            raise f.error(key, "expected a table")
        unknown = sorted(set(table) - set(FIGURES))
        if unknown:
            raise f.error(f"{key}.{unknown[0]}",
                          f"unknown figure (known: {', '.join(FIGURES)})")
        values = {}
        for fig in FIGURES:
            v = f.node(f"{key}.{fig}")
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise f.error(f"{key}.{fig}", f"expected a finite number, got {v!r}")
            if fig not in SIGNED and v < 0:
                raise f.error(f"{key}.{fig}", f"expected >= 0, got {v}")
            values[fig] = float(v)
        levels[name] = SensingLevel(name, **values)
    default = f.node("default")
    if default not in levels:
        raise f.error("default", f"is {default!r}, not a level (known: {', '.join(levels)})")
    return f, levels, default


def names(root: str | Path | None = None) -> list[str]:
    """Return the level names of kb/sensing.toml, in file order."""
    return list(_read(root)[1])


def default_name(root: str | Path | None = None) -> str:
    """Return the level used when no --sensing is given (kb/sensing.toml `default`)."""
    return _read(root)[2]


def level(name: str | None = None, root: str | Path | None = None) -> SensingLevel:
    """Return a level's figures (None: the default level); KbError for an unknown name."""
    _, levels, default = _read(root)
    name = default if name is None else name
    if name not in levels:
        raise KbError(f"unknown sensing level '{name}' (known: {', '.join(levels)})")
    return levels[name]
