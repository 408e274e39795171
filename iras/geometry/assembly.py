"""The assembly's roles, read from the kb: which part is inserted into which holder (the mates),
and which part is fixtured in which fixture (the fixturing entries).

Code that must tell the parts apart asks here by role (the inserted part, the holder, the
fixtured part) instead of naming them.

What the data is:
  Pose = NDArray   # 4x4 homogeneous transform, a_from_b
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from iras.errors import KbError
from iras.geometry.transforms import from_xyz_rpy_deg


@dataclass(frozen=True, eq=False)
class Mate:
    """One [mates.NAME] entry: the inserted part's pose in the holder and the insertion."""
    name: str
    holder: str
    inserted: str
    holder_from_inserted: np.ndarray      # the mated pose (Sec. VII MateTM)
    mate_vector: np.ndarray               # insertion direction, holder frame, unit
    approach_distance: float
    clearance: float


@dataclass(frozen=True)
class Fixturing:
    """One [fixturing.NAME] entry: a part held in a fixture by two contact face pairs."""
    name: str
    part: str
    fixture: str
    contact_face_pairs: tuple[tuple[str, str], ...]
    placement_gap: float


def _mate(kb, name: str) -> Mate:
    m = kb.mates[name]
    holder, inserted = m["holder"], m["inserted"]
    # the kb names the mated pose after its two parts: <holder>_from_<inserted>
    key = f"{holder}_from_{inserted}"
    xyzrpy = m.get(key, m.get("holder_from_inserted"))
    if xyzrpy is None:
        raise KbError(f"mates.{name}: missing key '{key}'")
    v = np.asarray(m["mate_vector"], dtype=float)
    return Mate(name, holder, inserted, from_xyz_rpy_deg(xyzrpy), v / np.linalg.norm(v),
                float(m.get("approach_distance", 0.05)), float(m.get("clearance", 0.0)))


def mates(kb) -> list[Mate]:
    """Return every mate of the kb, in name order."""
    return [_mate(kb, n) for n in sorted(kb.mates)]


def mate(kb, name: str | None = None) -> Mate:
    """Return the named mate, or with no name the kb's only one (a KbError if there are more)."""
    if name is not None:
        if name not in kb.mates:
            raise KbError(f"unknown mate '{name}' (known: {', '.join(sorted(kb.mates))})")
        return _mate(kb, name)
    if len(kb.mates) != 1:
        raise KbError(f"expected one mate in the kb, found {len(kb.mates)}: name it")
    return _mate(kb, next(iter(kb.mates)))


def mate_of(kb, inserted: str) -> Mate:
    """Return the mate that inserts `inserted` (a KbError if none does)."""
    for m in mates(kb):
        if m.inserted == inserted:
            return m
    raise KbError(f"no mate inserts '{inserted}'")


def companions(kb, m: Mate) -> list[tuple[str, np.ndarray]]:
    """Return (inserted part, holder_from_inserted) of every other mate into m's holder: the
    parts that may stand in the holder already when m is made (an insertion keeps clear of
    them whichever order the plan takes)."""
    return [(o.inserted, o.holder_from_inserted) for o in mates(kb)
            if o.holder == m.holder and o.name != m.name]


MAX_CHAIN = 8     # mates a chain may run through down to its fixtured foot


@dataclass(frozen=True, eq=False)
class ChainFoot:
    """Where a part stands in a chain of mates: the fixtured part at its foot, the part's pose
    in the foot's frame, and the parts between them (foot first, the part itself excluded)."""
    foot: str
    foot_from_part: np.ndarray
    below: tuple[str, ...]


def chain_foot(kb, part: str) -> ChainFoot:
    """Return the chain of mates from `part` down to the fixtured part it is mated onto (the
    part itself, if the kb fixtures it); a KbError if none is within MAX_CHAIN mates."""
    fixed = {f.part for f in fixturings(kb)}
    by_inserted = {m.inserted: m for m in mates(kb)}
    T, below, at = np.eye(4), [], part
    for _ in range(MAX_CHAIN + 1):
        if at in fixed:
            return ChainFoot(at, T, tuple(reversed(below)))
        m = by_inserted.get(at)
        if m is None:
            raise KbError(f"'{part}' is neither fixtured nor mated onto a fixtured part")
        T = m.holder_from_inserted @ T
        at = m.holder
        below.append(at)
    raise KbError(f"'{part}': no fixtured part within {MAX_CHAIN} mates (do its mates run in a "
                  "circle?)")


def fixturings(kb) -> list[Fixturing]:
    """Return every fixturing entry of the kb, in name order."""
    out = []
    for name in sorted(kb.fixturing):
        fx = kb.fixturing[name]
        out.append(Fixturing(name, fx["part"], fx["fixture"],
                             tuple(tuple(p) for p in fx.get("contact_face_pairs", ())),
                             float(fx.get("placement_gap", 0.0))))
    return out


def fixturing(kb, part: str | None = None, fixture: str | None = None) -> Fixturing:
    """Return the fixturing entry of `part` (in `fixture`); with no part, the holder's of the
    kb's mate, or the kb's only entry."""
    found = [f for f in fixturings(kb)
             if (part is None or f.part == part) and (fixture is None or f.fixture == fixture)]
    if part is None and len(found) > 1 and kb.mates:
        holder = mate(kb).holder
        found = [f for f in found if f.part == holder]
    if len(found) != 1:
        what = " in ".join(x for x in (part, fixture) if x) or "the kb"
        raise KbError(f"expected one fixturing entry for {what}, found {len(found)}")
    return found[0]


def fixtured_part(kb, fixture: str | None = None) -> str:
    """Return the part the kb fixtures (in `fixture`)."""
    return fixturing(kb, fixture=fixture).part
