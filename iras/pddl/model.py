"""PDDL domains and problems as frozen records (the fragment iras reads: STRIPS, :typing,
:negative-preconditions, :equality).

What the data is:
  Atom      (predicate, args): args are object names or variables ("?x"), lower case
  Literal   an Atom and its sign (positive True)
  Equality  (left, right, positive): (= ?x ?y) or (not (= ?x ?y))
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Atom:
    predicate: str
    args: tuple[str, ...] = ()

    def text(self) -> str:
        return "(" + " ".join((self.predicate, *self.args)) + ")"


@dataclass(frozen=True)
class Equality:
    left: str
    right: str
    positive: bool = True


@dataclass(frozen=True)
class Condition:
    """A conjunction of literals and (in)equalities (a goal description)."""

    positive: tuple[Atom, ...] = ()
    negative: tuple[Atom, ...] = ()
    equalities: tuple[Equality, ...] = ()


@dataclass(frozen=True)
class Action:
    name: str
    parameters: tuple[tuple[str, str], ...]      # (?var, type); type "object" when untyped
    precondition: Condition
    add: tuple[Atom, ...]
    delete: tuple[Atom, ...]
    line: int = 0


@dataclass(frozen=True)
class Domain:
    name: str
    requirements: tuple[str, ...]
    types: dict[str, str]                         # type -> its parent type ("object" at top)
    constants: tuple[tuple[str, str], ...]        # (name, type)
    predicates: dict[str, tuple[tuple[str, str], ...]]   # name -> typed parameters
    actions: tuple[Action, ...]
    path: str = ""

    def supertypes(self, t: str) -> list[str]:
        """`t` and its ancestors, nearest first (object last)."""
        out, seen = [], set()
        while t and t not in seen:
            out.append(t)
            seen.add(t)
            t = self.types.get(t, "object" if t != "object" else "")
        return out


@dataclass(frozen=True)
class Problem:
    name: str
    domain: str
    objects: tuple[tuple[str, str], ...]          # (name, type)
    init: tuple[Atom, ...]
    goal: Condition
    path: str = ""
    requirements: tuple[str, ...] = field(default=())
