"""Types and ranges of the kb's values, and the schemas of its free-form tables.

A value kind is one of KINDS; a list kind `vec` takes a length `n` (None: any, at least one
item) and an item kind. A table schema maps each key to a Field; keys a schema does not name
are left alone (other modules may read them), but a key it names must have its kind.
Every failure is a located KbError (file:line: key: message) from the TomlFile.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from iras.kb.tomlfile import TomlFile

KINDS = ("num", "pos", "nonneg", "unit", "angle_step", "int_pos", "str", "bool", "vec", "range",
         "table", "pairs", "nonzero_vec", "point")


@dataclass(frozen=True)
class Field:
    kind: str
    n: int | None = None           # vec: the length (None: any, at least one item)
    item: str = "num"              # vec: the kind of each item
    required: bool = True
    choices: tuple[str, ...] = ()  # str / vec of str: the allowed values


def check(f: TomlFile, dotted: str, value: Any, kind: str, n: int | None = None,
          item: str = "num", choices: tuple[str, ...] = ()) -> Any:
    """Return `value` converted to its kind (numbers as floats, lists as tuples), or raise."""
    if kind in ("num", "pos", "nonneg", "unit", "angle_step"):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise f.error(dotted, f"expected a number, got {value!r}")
        v = float(value) if isinstance(value, float) or abs(value) < 2 ** 1023 else math.inf
        if not math.isfinite(v):
            raise f.error(dotted, f"expected a finite number, got {value!r}")
        if kind == "pos" and v <= 0:
            raise f.error(dotted, f"expected a positive number, got {value!r}")
        if kind == "nonneg" and v < 0:
            raise f.error(dotted, f"expected a number >= 0, got {value!r}")
        if kind == "unit" and not 0.0 <= v <= 1.0:
            raise f.error(dotted, f"expected a number in [0, 1], got {value!r}")
        if kind == "angle_step" and not 0.0 < v <= 360.0:
            raise f.error(dotted, f"expected a step in (0, 360] degrees, got {value!r}")
        return v
    if kind == "int_pos":
        if isinstance(value, bool) or not isinstance(value, int) or value <= 0:
            raise f.error(dotted, f"expected a positive integer, got {value!r}")
        return value
    if kind == "str":
        if not isinstance(value, str):
            raise f.error(dotted, f"expected a string, got {value!r}")
        if choices and value not in choices:
            raise f.error(dotted, f"expected one of {', '.join(choices)}, got {value!r}")
        return value
    if kind == "bool":
        if not isinstance(value, bool):
            raise f.error(dotted, f"expected true or false, got {value!r}")
        return value
    if kind in ("vec", "nonzero_vec"):
        what = f"{n} " if n is not None else ""
        noun = {"str": "strings", "point": "[x, y, z] points"}.get(item, "numbers")
        if not isinstance(value, list) or (n is not None and len(value) != n) or not value:
            raise f.error(dotted, f"expected a list of {what}{noun}, got {value!r}")
        out = tuple(check(f, dotted, x, item, choices=choices) for x in value)
        if kind == "nonzero_vec" and not any(out):
            raise f.error(dotted, "expected a non-zero vector")
        return out
    if kind == "point":
        return check(f, dotted, value, "vec", 3)
    if kind == "range":
        v = check(f, dotted, value, "vec", 2)
        if v[0] >= v[1]:
            raise f.error(dotted, f"expected [low, high] with low < high, got {value!r}")
        return v
    if kind == "table":
        if not isinstance(value, dict):
            raise f.error(dotted, f"expected a table, got {value!r}")
        return value
    if kind == "pairs":
        what = f"{n} " if n is not None else ""
        if not isinstance(value, list) or not value or (n is not None and len(value) != n) or \
                not all(isinstance(p, list) and len(p) == 2 and all(isinstance(x, str) for x in p)
                        for p in value):
            raise f.error(dotted, f"expected a list of {what}[name, name] pairs, got {value!r}")
        return tuple((a, b) for a, b in value)
    raise ValueError(f"unknown kind {kind!r}")


def check_table(f: TomlFile, dotted: str, table: Any, schema: dict[str, Field]) -> dict:
    """Check a free-form table against its schema; return it unchanged (raw TOML values)."""
    check(f, dotted, table, "table")
    for key, fld in schema.items():
        if key not in table:
            if fld.required:
                raise f.error(f"{dotted}.{key}", "missing key")
            continue
        check(f, f"{dotted}.{key}", table[key], fld.kind, fld.n, fld.item, fld.choices)
    return table


def check_rows(f: TomlFile, name: str, rows: Any, schema: dict[str, Field]) -> tuple[dict, ...]:
    """Check an array of tables ([[name]]) row by row."""
    if not isinstance(rows, list):
        raise f.error(name, f"expected an array of tables [[{name}]]")
    for i, row in enumerate(rows):
        check_table(f, f"{name}[{i}]", row, schema)
    return tuple(rows)


# ---- the free-form tables -----------------------------------------------------------------

LINKS = {"pedestal_radius": Field("pos", required=False),
         "upper_arm_radius": Field("pos", required=False),
         "forearm_radius": Field("pos", required=False),
         "wrist_radius": Field("pos", required=False),
         "link_mass": Field("vec", 6, "pos", required=False)}

GRASPING = {       # by solid family (iras.kb.solids)
    "box": {
        "face_pairs": Field("pairs"), "offsets": Field("vec", None, "num"),
        "tip_depths": Field("vec", None, "pos"),
        "approach_angles_deg": Field("vec", None, "num"),
        "hole_margin": Field("nonneg", required=False),
        "face_margin": Field("nonneg", required=False),
        "placement_yaw_step_deg": Field("angle_step", required=False)},
    "cylinder": {
        "axis_angles_deg": Field("vec", None, "num"), "heights": Field("vec", None, "num"),
        "approaches": Field("vec", None, "str",
                            choices=("side+", "side-", "end_top", "end_bottom")),
        "side_tip_depths": Field("vec", None, "pos"), "end_tip_depths": Field("vec", None, "pos"),
        "placement_yaw_step_deg": Field("angle_step", required=False)},
}

_VIEW = {"width": Field("int_pos"), "height": Field("int_pos"), "fov_deg": Field("pos"),
         "near": Field("pos"), "far": Field("pos")}
CAMERAS = {
    "overhead": {"position": Field("vec", 3), "target": Field("vec", 3),
                 "up": Field("nonzero_vec", 3), **_VIEW},
    "gripper": {"offset": Field("vec", 3), "view_height": Field("pos"), **_VIEW},
}

LIGHT = {"direction": Field("nonzero_vec", 3, required=False)}
BIN = {"name": Field("str"), "pose": Field("vec", 3), "size": Field("vec", 3, "pos")}
TOOL = {"name": Field("str"), "kind": Field("str")}

MATE = {"holder": Field("str"), "inserted": Field("str"),
        # the mated pose: <holder>_from_<inserted> (the shipped block_from_peg) or, for any
        # pair, holder_from_inserted (iras.geometry.assembly reads either); `hole` names the
        # holder's hole it goes in
        "block_from_peg": Field("vec", 6, required=False),
        "holder_from_inserted": Field("vec", 6, required=False), "hole": Field("str", required=False),
        "mate_vector": Field("nonzero_vec", 3), "approach_distance": Field("pos", required=False),
        "mate_faces": Field("pairs", required=False), "clearance": Field("nonneg", required=False)}

# a part is fixtured by exactly two contact face pairs (Sec. V)
FIXTURING = {"part": Field("str"), "fixture": Field("str"),
             "contact_face_pairs": Field("pairs", 2),
             "placement_gap": Field("nonneg", required=False)}


def check_camera(f: TomlFile, name: str, params: Any) -> dict:
    """Check one [cameras.NAME] table (a known camera against its schema, any: the view)."""
    dotted = f"cameras.{name}"
    check_table(f, dotted, params, CAMERAS.get(name, _VIEW))
    if float(params["far"]) <= float(params["near"]):
        raise f.error(f"{dotted}.far", f"expected far > near ({params['near']}), "
                                       f"got {params['far']!r}")
    if not float(params["fov_deg"]) < 180.0:
        raise f.error(f"{dotted}.fov_deg", f"expected a field of view below 180 degrees, "
                                           f"got {params['fov_deg']!r}")
    return params
