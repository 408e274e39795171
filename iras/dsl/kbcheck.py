"""Check the atoms of a rule set that name kb things against the kb (`iras check`).

A kb thing is a part, a stable pose class, a grasp, a fixture, a table region or a mate. An
argument position names one when the vocabulary says so (TYPED: the kb facts, the geometry
predicates and the state fluents, by name/arity), or when a helper predicate passes it on to
such a position (`upright_class(P, C) :- stable_pose(P, C).`), or when a clause or action
uses the same variable in both (`upright_class(O, C), in_pose_class(Pos, C)`): the kinds flow
to a fixpoint. Each atom found in a typed position of a call, a fact, an action's lists and
constraints, or a goal/init fact of the rule set must be one the kb has, else an error names
the kind and what the kb has ("unknown pose class peg_upright (peg has peg_up, ...)").
"""

from __future__ import annotations

import difflib
import re

from iras.dsl.errors import Problem
from iras.dsl.model import RuleSet
from iras.logic.terms import Struct, Term, Var, deref

Key = tuple[str, int]

PART, POSE_CLASS, GRASP, FIXTURE, REGION, MATE = ("part", "pose class", "grasp", "fixture",
                                                  "table region", "mate")

TYPED: dict[Key, dict[int, str]] = {
    ("part", 1): {0: PART}, ("shape", 2): {0: PART}, ("face", 4): {0: PART},
    ("stable_pose", 2): {0: PART, 1: POSE_CLASS}, ("stable_pose", 3): {0: PART, 1: POSE_CLASS},
    ("stable_classes", 2): {0: PART}, ("grasp", 3): {0: PART, 1: GRASP},
    ("fixture", 1): {0: FIXTURE}, ("fixture_face", 4): {0: FIXTURE},
    ("contact_face_pairs", 3): {0: PART, 1: FIXTURE}, ("mate", 4): {0: MATE, 1: PART, 2: PART},
    ("mate_faces", 2): {0: MATE}, ("table_region", 3): {0: REGION},
    ("fixture_pose", 5): {0: PART, 1: FIXTURE}, ("fixture_grasps", 3): {0: PART, 1: FIXTURE},
    ("mate_grasps", 3): {0: PART, 1: MATE}, ("grasps", 2): {0: PART},
    ("stable_class", 2): {0: PART, 1: POSE_CLASS}, ("in_pose_class", 2): {1: POSE_CLASS},
    ("reachable", 3): {0: GRASP}, ("mate_reachable", 4): {0: GRASP},
    ("holding", 3): {0: PART, 1: GRASP}, ("available", 2): {0: FIXTURE},
    ("fixtured", 5): {0: PART, 1: FIXTURE}, ("located", 2): {0: PART},
    ("on_table", 2): {0: PART}, ("at", 2): {0: PART},
}

_CONTROL = {(",", 2), (";", 2), ("->", 2), ("*->", 2), ("\\+", 1), ("findall", 3),
            ("forall", 2), ("once", 1), ("ignore", 1), ("call", 1)}


def kb_names(kb=None) -> dict[str, set[str]]:
    """The kb's names by kind, from its facts (iras.kb.facts)."""
    from iras.geometry.grasps import grasp_facts
    from iras.kb.facts import kb_facts
    from iras.kb.loader import get_kb

    out: dict[str, set[str]] = {k: set() for k in (PART, POSE_CLASS, GRASP, FIXTURE, REGION,
                                                   MATE)}
    for t in kb_facts(kb) + grasp_facts(kb if kb is not None else get_kb()):
        t = deref(t)
        if type(t) is not Struct:
            continue
        for i, kind in TYPED.get((t.name, len(t.args)), {}).items():
            if t.name in ("part", "stable_pose", "grasp", "fixture", "table_region", "mate"):
                a = deref(t.args[i])
                if isinstance(a, str):
                    out[kind].add(a)
    return out


def _calls(body: Term):
    """Yield the goals of a clause body, through the control constructs."""
    stack = [body]
    while stack:
        g = deref(stack.pop())
        if type(g) is Struct:
            key = (g.name, len(g.args))
            if key == ("findall", 3):
                stack.append(g.args[1])          # the goal (not the template or the list)
            elif key in _CONTROL:
                stack.extend(g.args)
            else:
                yield g


class _Unit:
    """One clause or action: its terms in typed use (calls, facts, lists) with their place."""

    def __init__(self, terms: list[Term], head: Term | None, where) -> None:
        self.terms, self.head, self.where = terms, head, where


def _units(rs: RuleSet) -> list[_Unit]:
    units = []
    for term, span in rs.clauses:
        t = deref(term)
        if type(t) is Struct and t.name == ":-" and len(t.args) == 2:
            units.append(_Unit(list(_calls(t.args[1])), deref(t.args[0]), span))
        elif type(t) is Struct and t.name == ":-":
            continue
        else:
            inner = [t]
            if type(t) is Struct and t.name in ("init", "goal") and t.args:
                inner += list(_calls(t.args[-1]))          # init(F), goal(Name, G)
            units.append(_Unit(inner, t, span))
    for a in rs.actions:
        terms = [a.satisfies, *a.add_list, *a.delete_list, *a.geometric_constraints]
        terms += [c.goal for c in a.computations]
        for p in a.preconditions:
            terms += [*p.conditions, *p.geometric, *p.kinematic]
        units.append(_Unit(terms, None, a.span))
    return units


def infer_kinds(rs: RuleSet) -> dict[Key, dict[int, str]]:
    """TYPED extended with the rule set's helper predicates, to a fixpoint."""
    typed = {k: dict(v) for k, v in TYPED.items()}
    units = _units(rs)
    for _ in range(20):
        changed = False
        for u in units:
            var_kind: dict[int, str] = {}
            heads = [u.head] if u.head is not None else []
            for t in heads + u.terms:
                if type(t) is not Struct:
                    continue
                for i, kind in typed.get((t.name, len(t.args)), {}).items():
                    a = deref(t.args[i])
                    if type(a) is Var:
                        var_kind.setdefault(id(a), kind)
            for t in heads + u.terms:
                if type(t) is not Struct:
                    continue
                slot = typed.setdefault((t.name, len(t.args)), {})
                for i, a in enumerate(t.args):
                    a = deref(a)
                    if type(a) is Var and id(a) in var_kind and i not in slot:
                        slot[i] = var_kind[id(a)]
                        changed = True
        if not changed:
            break
    return {k: v for k, v in typed.items() if v}


def check_kb_atoms(rs: RuleSet, names: dict[str, set[str]] | None = None) -> list[Problem]:
    """Return an error for each atom in a kb-typed position that the kb does not have."""
    names = names if names is not None else kb_names()
    typed = infer_kinds(rs)
    out: list[Problem] = []
    seen: set = set()
    for u in _units(rs):
        for t in ([u.head] if u.head is not None else []) + u.terms:
            if type(t) is not Struct:
                continue
            for i, kind in typed.get((t.name, len(t.args)), {}).items():
                a = deref(t.args[i])
                if not isinstance(a, str) or a in names.get(kind, ()) or not names.get(kind):
                    continue
                key = (u.where.path, u.where.line, a, kind)
                if key in seen:
                    continue
                seen.add(key)
                out.append(_problem(rs, u.where, a, kind, names[kind], t))
    return out


def _problem(rs: RuleSet, span, atom: str, kind: str, known: set[str], t: Struct) -> Problem:
    close = difflib.get_close_matches(atom, sorted(known), n=1)
    hint = f"; did you mean {close[0]}?" if close else \
        f" (the kb has {', '.join(sorted(known)[:8])}{', ...' if len(known) > 8 else ''})"
    line, col, src = _locate(rs, span, atom)
    return Problem("error", f"unknown {kind} {atom} in {t.name}/{len(t.args)}: not in the "
                   f"kb{hint}", span.path, line, col, src)


def _locate(rs: RuleSet, span, atom: str) -> tuple[int, int, str | None]:
    """The atom's own line and column at or after the span's start, else the span's."""
    text = rs.sources.get(span.path)
    if text is None:
        return span.line, span.column, None
    lines = text.splitlines()
    pat = re.compile(r"(?<![A-Za-z0-9_])" + re.escape(atom) + r"(?![A-Za-z0-9_])")
    end = span.end_line if getattr(span, "end_line", None) else len(lines)
    for n in range(span.line, min(end, len(lines)) + 1):
        m = pat.search(lines[n - 1], span.column - 1 if n == span.line else 0)
        if m is not None and not lines[n - 1].lstrip().startswith("%"):
            return n, m.start() + 1, lines[n - 1]
    return span.line, span.column, lines[span.line - 1] if span.line <= len(lines) else None
