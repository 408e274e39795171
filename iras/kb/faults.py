"""The demo's kb entries: its default goal ([demo]) and the named faults ([faults.NAME]) of cell.toml.

`iras demo --fault NAME` takes a name of the [faults] table; `--fault KIND:PART` any fault kind
on any kb part. Read straight from cell.toml (not through the Kb record) so that the CLI can
check a fault before the rest of the kb or the simulator is loaded.

What the data is:
  FaultSpec(name, kind, part)   # kind: one of FAULT_KINDS; part: a part of kb/parts.toml
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path

from iras.errors import KbError

# what a fault does (iras.execution.faults implements each): nudge = the part is pushed and
# turned after it was located; slip = the grasp slips after the lift and the part falls
FAULT_KINDS = ("nudge", "slip")


@dataclass(frozen=True)
class FaultSpec:
    """One fault to inject: what happens (kind) to which part."""

    name: str
    kind: str
    part: str


def _root(root: str | Path | None) -> Path:
    from iras.kb.loader import default_root

    return Path(root) if root is not None else default_root()


def _toml(path: Path) -> dict:
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise KbError(f"{path}: cannot read: {exc.strerror}") from None
    except UnicodeDecodeError:
        raise KbError(f"{path}: not UTF-8 text") from None
    except tomllib.TOMLDecodeError as exc:
        raise KbError(f"{path}: {exc}") from None


def part_names(root: str | Path | None = None) -> list[str]:
    """Return the part names of kb/parts.toml."""
    path = _root(root) / "parts.toml"
    parts = _toml(path).get("parts")
    if not isinstance(parts, dict):
        raise KbError(f"{path}: parts: expected a [parts.NAME] table")
    return sorted(parts)


def fault_table(root: str | Path | None = None) -> dict[str, FaultSpec]:
    """Return the named faults of cell.toml's [faults] table, each checked."""
    path = _root(root) / "cell.toml"
    table = _toml(path).get("faults", {})
    if not isinstance(table, dict):
        raise KbError(f"{path}: faults: expected a table of [faults.NAME] tables")
    parts = part_names(root)
    out: dict[str, FaultSpec] = {}
    for name, entry in table.items():
        where = f"{path}: faults.{name}"
        if not isinstance(entry, dict):
            raise KbError(f"{where}: expected a table with kind and part")
        kind, part = entry.get("kind"), entry.get("part")
        if kind not in FAULT_KINDS:
            raise KbError(f"{where}.kind: {kind!r} is not a fault kind "
                          f"(expected one of {', '.join(FAULT_KINDS)})")
        if part not in parts:
            raise KbError(f"{where}.part: {part!r} is not a kb part (known: {', '.join(parts)})")
        out[name] = FaultSpec(name, kind, part)
    return out


def resolve_fault(text: str, root: str | Path | None = None) -> FaultSpec:
    """Return the fault `text` names: a [faults] entry, or KIND:PART; else raise a KbError."""
    text = text.strip()
    if ":" in text:
        kind, _, part = text.partition(":")
        if kind not in FAULT_KINDS:
            raise KbError(f"unknown fault kind '{kind}' (expected one of {', '.join(FAULT_KINDS)})")
        parts = part_names(root)
        if part not in parts:
            raise KbError(f"unknown part '{part}' in fault '{text}' (known: {', '.join(parts)})")
        return FaultSpec(text, kind, part)
    table = fault_table(root)
    if text not in table:
        names = ", ".join(table) or "none"
        raise KbError(f"unknown fault '{text}' (the kb names: {names}; or KIND:PART with KIND "
                      f"one of {', '.join(FAULT_KINDS)})")
    return table[text]


def goal_names() -> list[str]:
    """Return the goal names kb/goals.pl defines (its goal(Name, Goal) clauses)."""
    from iras.kb.facts import goals_terms
    from iras.logic.terms import Struct, deref

    names = []
    for t in goals_terms():
        t = deref(t)
        if type(t) is Struct and t.name == ":-" and len(t.args) == 2:   # goal(N, G) :- Body
            t = deref(t.args[0])
        if type(t) is Struct and t.name == "goal" and len(t.args) == 2:
            name = deref(t.args[0])
            if isinstance(name, str):
                names.append(name)
    return names


def demo_goal(root: str | Path | None = None) -> str:
    """Return the goal `iras demo` assembles by default (cell.toml [demo] goal)."""
    path = _root(root) / "cell.toml"
    goal = _toml(path).get("demo", {}).get("goal")
    if not isinstance(goal, str) or not goal:
        raise KbError(f"{path}: demo.goal: expected a goal name of goals.pl")
    return goal
