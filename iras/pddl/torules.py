"""PDDL -> .rules: a domain as IRAS actions, a problem as init/1 facts and a goal/2 clause.

Each PDDL action becomes one Rule + Template: the Rule satisfies the action's first add
effect (the planner also uses it for the others), the Template's preconditions are the
positive literals, its add and delete lists the effects. The rest of the fragment compiles
away:
  :typing        a parameter whose type is not implied by a precondition gets a condition
                 Type(X); the problem's init holds Type(o) for each object of the type and
                 its ancestors (either-types: a type per union, either_a_b)
  :negative-preconditions  (not (p ...)) becomes not_p(...); every action that adds p deletes
                 not_p and every action that deletes p adds not_p; the init holds not_p of
                 each type-correct tuple not in the initial state
  :equality      (= ?x ?y) a constraint X = Y, (not (= ?x ?y)) a constraint X \\== Y (the
                 planner's codesignation and separation)
Names: lower case, '-' becomes '_' (Names.pddl_of turns them back for the IPC plan).
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass, field

from iras.pddl.model import Action, Atom, Domain, Problem
from iras.pddl.parser import PddlError

_PLAIN = re.compile(r"^[a-z][a-zA-Z0-9_]*$")
_RESERVED = {"is", "mod", "rem", "xor", "not", "rdiv", "div", "init", "goal", "true", "fail",
             "false", "call", "dynamic"}


@dataclass
class Names:
    """PDDL names <-> Prolog atoms and variables."""

    atoms: dict[str, str] = field(default_factory=dict)       # pddl -> prolog
    back: dict[str, str] = field(default_factory=dict)        # prolog -> pddl

    def atom(self, name: str, kind: str = "") -> str:
        got = self.atoms.get(name)
        if got is not None:
            return got
        a = name.replace("-", "_")
        if not _PLAIN.match(a) or a in _RESERVED or (kind == "pred" and a.startswith("not_")):
            a = "p_" + re.sub(r"[^a-zA-Z0-9_]", "_", a)
        base, k = a, 1
        while a in self.back:
            k += 1
            a = f"{base}_{k}"
        self.atoms[name], self.back[a] = a, name
        return a

    @staticmethod
    def var(v: str) -> str:
        core = re.sub(r"[^a-zA-Z0-9_]", "_", v.lstrip("?"))
        return "V_" + core

    def pddl_of(self, atom: str) -> str:
        return self.back.get(atom, atom)


def _arg(n: Names, a: str) -> str:
    return n.var(a) if a.startswith("?") else n.atom(a)


def _atom(n: Names, at: Atom, negated: bool = False) -> str:
    p = n.atom(at.predicate, "pred")
    name = "not_" + p if negated else p
    if not at.args:
        return name
    return f"{name}({', '.join(_arg(n, a) for a in at.args)})"


def _type_pred(n: Names, t: str) -> str:
    if t.startswith("either:"):
        return "either_" + "_".join(n.atom(x) for x in t[7:].split("|"))
    return n.atom(t, "type")


class Translation:
    """One domain (and optionally a problem) translated; the text pieces and the names."""

    def __init__(self, domain: Domain) -> None:
        self.domain = domain
        self.names = Names()
        self.negated = sorted({a.predicate for act in domain.actions
                               for a in act.precondition.negative})
        self.used_types: set[str] = set()

    # -- the domain ------------------------------------------------------------------------
    def implied(self, act: Action, var: str, t: str) -> bool:
        """Whether a positive precondition's declared argument type already implies `t`."""
        d = self.domain
        for at in act.precondition.positive:
            decl = d.predicates.get(at.predicate)
            if decl is None:
                continue
            for i, a in enumerate(at.args):
                if a == var and i < len(decl) and t in d.supertypes(decl[i][1]):
                    return True
        return False

    def action_text(self, act: Action) -> str:
        n = self.names
        add = list(act.add)
        if not add:
            return f"% {act.name}: no add effect, never needed by a backward planner (left out)\n"
        conds = [_atom(n, a) for a in act.precondition.positive]
        conds += [_atom(n, a, negated=True) for a in act.precondition.negative]
        mentioned = {x for a in act.precondition.positive for x in a.args}
        for v, t in act.parameters:
            if t == "object" and v in mentioned:
                continue
            if t != "object" and self.implied(act, v, t):
                continue
            self.used_types.add(t)
            conds.append(f"{_type_pred(n, t)}({n.var(v)})")
        geo = []
        for e in act.precondition.equalities:
            op = "=" if e.positive else "\\=="
            geo.append(f"{_arg(n, e.left)} {op} {_arg(n, e.right)}")
        adds = [_atom(n, a) for a in add]
        dels = [_atom(n, a) for a in act.delete]
        adds += [_atom(n, a, negated=True) for a in act.delete if a.predicate in self.negated]
        dels += [_atom(n, a, negated=True) for a in add if a.predicate in self.negated]
        params = ", ".join(n.var(v) for v, _ in act.parameters)
        term = n.atom(act.name) + (f"({params})" if params else "")
        out = [f"% PDDL action {act.name} ({self.domain.path or 'domain'}:{act.line})",
               "Rule:", "    to satisfy the goal:", f"        {adds[0]}",
               "    generate unique identifiers for:", "        Id, G", "Template:",
               "action id:", "    Id", "action name:", f"    {term}", "preconditions:",
               f"    goal(G, Id, [{', '.join(conds)}], [{', '.join(geo)}], [])",
               "add list:", "    " + ", ".join(adds)]
        if dels:
            out += ["delete list:", "    " + ", ".join(dels)]
        return "\n".join(out) + "\n"

    def domain_text(self) -> str:
        d = self.domain
        head = [f"% The PDDL domain {d.name} as IRAS actions (iras pddl import).",
                "% Requirements: " + " ".join(d.requirements), ""]
        return "\n".join(head) + "\n".join(self.action_text(a) for a in d.actions)

    # -- the problem -----------------------------------------------------------------------
    def objects(self, problem: Problem) -> list[tuple[str, str]]:
        return list(self.domain.constants) + list(problem.objects)

    def init_atoms(self, problem: Problem) -> list[str]:
        n, d = self.names, self.domain
        out = [_atom(n, a) for a in problem.init]
        objs = self.objects(problem)
        by_type: dict[str, list[str]] = {}
        for o, t in objs:
            for s in d.supertypes(t):
                by_type.setdefault(s, []).append(o)
        for t in sorted(self.used_types):
            members = ([o for x in t[7:].split("|") for o in by_type.get(x, [])]
                       if t.startswith("either:") else by_type.get(t, []))
            out += [f"{_type_pred(n, t)}({n.atom(o)})" for o in dict.fromkeys(members)]
        have = set(problem.init)
        for p in self.negated:
            decl = d.predicates.get(p)
            if decl is None:
                raise PddlError(f"negated predicate {p} is not declared in :predicates",
                                d.path)
            pools = [by_type.get(t, []) if not t.startswith("either:") else
                     [o for x in t[7:].split("|") for o in by_type.get(x, [])]
                     for _, t in decl]
            count = 1
            for pool in pools:
                count *= max(len(pool), 1)
            if count > 200_000:
                raise PddlError(f"(not ({p} ...)) needs {count} complement facts: too many",
                                d.path)
            for args in itertools.product(*pools):
                if Atom(p, tuple(args)) not in have:
                    out.append(_atom(n, Atom(p, tuple(args)), negated=True))
        return out

    def goal_terms(self, problem: Problem) -> list[str]:
        n = self.names
        g = problem.goal
        for e in g.equalities:
            if (e.left == e.right) != e.positive:
                raise PddlError(f"the goal's (= {e.left} {e.right}) can never hold", problem.path)
        missing = [a.predicate for a in g.negative if a.predicate not in self.negated]
        if missing:          # a negated goal predicate no precondition negates: complement it
            self.negated = sorted(set(self.negated) | set(missing))
        return [_atom(n, a) for a in g.positive] + [_atom(n, a, negated=True)
                                                     for a in g.negative]

    def problem_text(self, problem: Problem) -> str:
        goal = self.goal_terms(problem)
        init = self.init_atoms(problem)
        name = self.names.atom(problem.name)
        lines = [f"% The PDDL problem {problem.name} (iras pddl import): init/1 and goal/2.",
                 *(f"init({a})." for a in init)]
        body = ", ".join(goal) if goal else "true"
        lines.append(f"goal({name}, ({body})).")
        return "\n".join(lines) + "\n"


def translate(domain: Domain, problem: Problem | None = None) -> tuple[str, str, Names]:
    """Return (the domain's .rules text, the problem's .rules text or '', the names)."""
    tr = Translation(domain)
    if problem is not None:
        tr.goal_terms(problem)            # a negated goal predicate needs its complement first
    dom = tr.domain_text()
    prob = tr.problem_text(problem) if problem is not None else ""
    return dom, prob, tr.names
