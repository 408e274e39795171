"""Fixed obstacles standing on the table: the [[obstacles]] rows of kb/cell.toml.

Each row is a box (`size` = [x, y] footprint, turned by `yaw_deg`) or a post (a cylinder of
`radius`), standing on the table top at (x, y), `height` tall. The cell builds them; the motion
planner (iras.motion) keeps the arm and the held part clear of them; vision does not mistake
them for parts.

What the data is:
  Obstacle = record: name, shape ("box" | "post"), x, y, height, size, radius, yaw_deg
"""

from __future__ import annotations

from dataclasses import dataclass

from iras.kb import schema as S

SHAPES = ("box", "post")
OBSTACLE = {"name": S.Field("str"), "shape": S.Field("str", choices=SHAPES),
            "position": S.Field("vec", 2), "height": S.Field("pos"),
            "size": S.Field("vec", 2, "pos", required=False),
            "radius": S.Field("pos", required=False),
            "yaw_deg": S.Field("num", required=False),
            "color": S.Field("vec", 4, "unit", required=False)}
GREY = (0.55, 0.35, 0.25, 1.0)


@dataclass(frozen=True)
class Obstacle:
    """A box or a post standing on the table top."""
    name: str
    shape: str
    x: float
    y: float
    height: float
    size: tuple[float, float] = (0.0, 0.0)
    radius: float = 0.0
    yaw_deg: float = 0.0
    color: tuple[float, ...] = GREY


def read_obstacles(f, table) -> tuple[Obstacle, ...]:
    """Return the checked [[obstacles]] rows of cell.toml (f: its TomlFile), or raise."""
    rows = S.check_rows(f, "obstacles", f.node("obstacles", []), OBSTACLE)
    out, seen = [], set()
    for i, r in enumerate(rows):
        key = f"obstacles[{i}]"
        name = r["name"]
        if name in seen:
            raise f.error(f"{key}.name", f"obstacle '{name}' is named twice")
        seen.add(name)
        need = "size" if r["shape"] == "box" else "radius"
        if need not in r:
            raise f.error(key, f"a {r['shape']} obstacle needs '{need}'")
        x, y = (float(v) for v in r["position"])
        if not (table.x_range[0] <= x <= table.x_range[1]
                and table.y_range[0] <= y <= table.y_range[1]):
            raise f.error(f"{key}.position", f"({x}, {y}) is not on the table")
        out.append(Obstacle(name, r["shape"], x, y, float(r["height"]),
                            tuple(float(v) for v in r.get("size", (0.0, 0.0))),
                            float(r.get("radius", 0.0)), float(r.get("yaw_deg", 0.0)),
                            tuple(float(v) for v in r.get("color", GREY))))
    return tuple(out)
