"""The separating push: which way, from where and how far to push a part away from another.

Parts thrown together can come to rest touching, the paper's own failure case: vision cannot
split their blob with confidence and the gripper fingers would close on both. The separating
action (rules/separate.rules) pushes one part away with the closed gripper; this module chooses
the push from the parts' LOCATED poses (vision's estimates, never the simulator's) and the kb
models: each part's outline on the table is the convex hull of its model's points at its pose.
The direction is the one nearest "straight away from the other part" (a fan of candidates, up
to 90 degrees off it) whose fingers can get behind the part without meeting the other one (a
part cannot be pushed straight away from a part it touches: the fingers would have to stand
between them), whose pushed outline stays inside the workspace and clear of the fixtures, and
which opens the gap to at least TARGET_GAP; the push starts FINGER_CLEAR behind the outline.

What the data is:
  Outline = NDArray   # (n, 2) convex polygon, counter-clockwise, world x, y (m)
  Pose    = NDArray   # 4x4 world_from_object
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

TARGET_GAP = 0.030       # m: the gap between the outlines the push should open
SLACK = 0.010            # m pushed beyond the computed travel (a pushed part lags the fingers)
FINGER_CLEAR = 0.022     # m: the fingers' axis starts this far behind the outline
MAX_TRAVEL = 0.10        # m: the longest push considered
STEP = 0.002             # m: travel resolution
FAN_DEG = (0, 15, -15, 30, -30, 45, -45, 60, -60, 75, -75, 90, -90)  # about "straight away"
FINGERS = 0.020          # m: the closed fingers' square footprint (pad width, two thicknesses)
FINGER_MARGIN = 0.004    # m: the fingers' path stays this far from the other part
EDGE_MARGIN = 0.04       # m: the pushed outline stays this far inside the workspace
FIXTURE_MARGIN = 0.04    # m: ... and this far from a fixture's base plate
SAMPLE = 0.002           # m between points sampled along an outline's edges


@dataclass(frozen=True)
class Push:
    """A chosen push, or why there is none (ok False, reason set)."""

    ok: bool
    start: tuple[float, float] = (0.0, 0.0)      # the fingers' axis where the push begins
    direction: tuple[float, float] = (0.0, 0.0)  # unit, world x, y
    distance: float = 0.0                        # m the fingers travel from `start`
    gap_before: float = 0.0                      # m between the outlines now
    gap_after: float = 0.0                       # m expected once the part moved
    reason: str = ""


def part_points(part, world_from_object: np.ndarray) -> np.ndarray:
    """Return (n, 2) world x, y of points of a kb part's model at a pose (its corners, or
    its end circles for a cylinder)."""
    T = np.asarray(world_from_object, dtype=float)
    if T.shape != (4, 4) or not np.all(np.isfinite(T)):
        raise ValueError(f"expected a finite 4x4 pose, got shape {T.shape}")
    if part.solid == "cylinder":
        r, h = float(part.radius), float(part.length)
        a = np.linspace(0.0, 2 * np.pi, 24, endpoint=False)
        ring = np.stack([r * np.cos(a), r * np.sin(a)], axis=1)
        local = np.vstack([np.column_stack([ring, np.full(24, z)]) for z in (-h / 2, h / 2)])
    else:
        sx, sy, sz = (float(v) / 2 for v in part.size)
        local = np.array([[x, y, z] for x in (-sx, sx) for y in (-sy, sy) for z in (-sz, sz)])
    return (local @ T[:3, :3].T + T[:3, 3])[:, :2]


def hull(points: np.ndarray) -> np.ndarray:
    """Return the convex hull of (n, 2) points, counter-clockwise (monotone chain)."""
    pts = sorted({(round(float(x), 9), round(float(y), 9)) for x, y in points})
    if len(pts) < 3:
        return np.asarray(pts, dtype=float)

    def chain(seq):
        out: list = []
        for p in seq:
            while len(out) >= 2 and ((out[-1][0] - out[-2][0]) * (p[1] - out[-2][1])
                                     - (out[-1][1] - out[-2][1]) * (p[0] - out[-2][0])) <= 0:
                out.pop()
            out.append(p)
        return out

    lower, upper = chain(pts), chain(reversed(pts))
    return np.asarray(lower[:-1] + upper[:-1], dtype=float)


def outline(part, world_from_object: np.ndarray) -> np.ndarray:
    """Return a part's outline on the table at a pose (convex, counter-clockwise)."""
    return hull(part_points(part, world_from_object))


def _edge_samples(poly: np.ndarray) -> np.ndarray:
    nxt = np.roll(poly, -1, axis=0)
    out = []
    for a, b in zip(poly, nxt, strict=True):
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / SAMPLE)))
        t = np.arange(n)[:, None] / n
        out.append(a + t * (b - a))
    return np.vstack(out)


def _inside(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Which points lie inside the convex counter-clockwise polygon."""
    nxt = np.roll(poly, -1, axis=0)
    e = nxt - poly                                         # (m, 2)
    rel = points[:, None, :] - poly[None, :, :]            # (n, m, 2)
    cross = e[None, :, 0] * rel[..., 1] - e[None, :, 1] * rel[..., 0]
    return np.all(cross >= 0.0, axis=1)


def gap(a: np.ndarray, b: np.ndarray) -> float:
    """Return the distance between two convex outlines (0 when they overlap or touch)."""
    return float(gaps_along(a, b, np.zeros(2), np.zeros(1))[0])


def gaps_along(a: np.ndarray, b: np.ndarray, d: np.ndarray, ts: np.ndarray) -> np.ndarray:
    """Return gap(a + t d, b) for every t of ts (one vectorised evaluation)."""
    sa, sb = _edge_samples(a), _edge_samples(b)
    shift = np.asarray(ts, dtype=float)[:, None] * np.asarray(d, dtype=float)   # (T, 2)
    moved = sa[None, :, :] + shift[:, None, :]                                   # (T, n, 2)
    n_t, n = moved.shape[:2]
    a_in_b = _inside(moved.reshape(-1, 2), b).reshape(n_t, n).any(axis=1)
    b_in_a = np.array([_inside(sb - sh, a).any() for sh in shift])
    dist = np.sqrt(((moved[:, :, None, :] - sb[None, None, :, :]) ** 2).sum(axis=3))
    out = dist.reshape(n_t, -1).min(axis=1)
    out[a_in_b | b_in_a] = 0.0
    return out


def _rect(cx: float, cy: float, yaw: float, sx: float, sy: float) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    corners = np.array([[-sx, -sy], [sx, -sy], [sx, sy], [-sx, sy]]) / 2
    return corners @ np.array([[c, s], [-s, c]]) + [cx, cy]


def obstacles(kb) -> list[tuple[str, np.ndarray]]:
    """Return the fixtures' base plates as outlines on the table (named)."""
    out = []
    for name, fx in sorted(kb.fixtures.items()):
        x, y, yaw_deg = (float(v) for v in fx.pose)
        sx, sy = float(fx.base_size[0]), float(fx.base_size[1])
        out.append((name, _rect(x, y, np.radians(yaw_deg), sx, sy)))
    return out


def _blocked(kb, poly: np.ndarray, start: np.ndarray) -> str:
    """Why the pushed outline (or the push's start) is not allowed ('' when it is)."""
    reg = kb.table.regions
    (x0, x1), (y0, y1) = reg["workspace_x"], reg["workspace_y"]
    pts = np.vstack([poly, start[None, :]])
    if (pts[:, 0].min() < x0 + EDGE_MARGIN or pts[:, 0].max() > x1 - EDGE_MARGIN
            or pts[:, 1].min() < y0 + EDGE_MARGIN or pts[:, 1].max() > y1 - EDGE_MARGIN):
        return "near the workspace's edge"
    for name, fx in obstacles(kb):
        if gap(poly, fx) < FIXTURE_MARGIN:
            return f"near the {name}"
    return ""


def _fingers_meet(start: np.ndarray, d: np.ndarray, length: float, other: np.ndarray) -> str:
    """Why the fingers' path from `start` along d meets the other part ('' when it does not)."""
    yaw = float(np.arctan2(d[1], d[0]))
    ss = np.arange(0.0, length + 1e-9, 0.005)
    g = gaps_along(_rect(start[0], start[1], yaw, FINGERS, FINGERS), other, d, ss)
    hit = np.nonzero(g < FINGER_MARGIN)[0]
    if hit.size:
        return f"the fingers would meet the other part {1000 * ss[hit[0]]:.0f} mm into the push"
    return ""


def choose_push(kb, part: str, pose: np.ndarray, other: str, other_pose: np.ndarray) -> Push:
    """Choose the push that moves `part` away from `other` (both at their located poses)."""
    a = outline(kb.part(part), pose)
    b = outline(kb.part(other), other_pose)
    g0 = gap(a, b)
    away = a.mean(axis=0) - b.mean(axis=0)
    if np.linalg.norm(away) < 1e-9:
        return Push(False, gap_before=g0, reason=f"{part} and {other} have the same centre")
    base = float(np.arctan2(away[1], away[0]))
    why = []
    for deg in FAN_DEG:
        ang = base + np.radians(deg)
        d = np.array([np.cos(ang), np.sin(ang)])
        ts = np.arange(STEP, MAX_TRAVEL + STEP / 2, STEP)
        enough = np.nonzero(gaps_along(a, b, d, ts) >= TARGET_GAP)[0]
        travel = float(ts[enough[0]]) if enough.size else None
        if travel is None:
            why.append(f"{deg:+d} deg: no gap of {1000 * TARGET_GAP:.0f} mm within "
                       f"{1000 * MAX_TRAVEL:.0f} mm")
            continue
        travel = min(travel + SLACK, MAX_TRAVEL)
        behind = float(np.max((a - a.mean(axis=0)) @ -d))    # the outline's extent behind
        start = a.mean(axis=0) - (behind + FINGER_CLEAR) * d
        moved = a + travel * d
        blocked = _fingers_meet(start, d, travel + FINGER_CLEAR, b) or _blocked(kb, moved, start)
        if blocked:
            why.append(f"{deg:+d} deg: {blocked}")
            continue
        return Push(True, (float(start[0]), float(start[1])), (float(d[0]), float(d[1])),
                    travel + FINGER_CLEAR, g0, gap(moved, b))
    return Push(False, gap_before=g0, reason=f"no push moves {part} away from {other}: "
                + "; ".join(why))


def located_gap(kb, part: str, pose: np.ndarray, other: str, other_pose: np.ndarray) -> float:
    """Return the gap between two parts' outlines at their located poses (m)."""
    return gap(outline(kb.part(part), pose), outline(kb.part(other), other_pose))
