"""Semantic checks of a RuleSet: every problem, located, errors and warnings.

Checked: unknown predicates in calls (compute steps, constraints, clause and test bodies) with a
"did you mean", arity mismatches, conditions no action achieves, variables in the add list,
delete list or action name that nothing binds, malformed preconditions, identifiers and outputs
that are not variables, duplicate action names, an add list that cannot satisfy the action's
own goal, and singleton variables (a warning).
"""

from __future__ import annotations

import difflib
import re
from functools import lru_cache

from iras.dsl.errors import Problem
from iras.dsl.model import Action, RuleSet, Span
from iras.dsl.show import key_of, show
from iras.dsl.vocabulary import ACTION_FACTS, FOREIGN, KB_FACTS, STATE
from iras.logic.terms import Struct, Var, deref, term_vars
from iras.logic.unify import bind, undo_to

Key = tuple[str, int]

# control constructs whose arguments are goals: name/arity -> indexes of goal arguments
_META: dict[Key, tuple[int, ...]] = {
    (",", 2): (0, 1), (";", 2): (0, 1), ("->", 2): (0, 1), ("*->", 2): (0, 1),
    ("\\+", 1): (0,), ("call", 1): (0,), ("once", 1): (0,), ("ignore", 1): (0,),
    ("findall", 3): (1,), ("findall", 4): (1,), ("forall", 2): (0, 1), ("catch", 3): (0, 2),
    ("bagof", 3): (1,), ("setof", 3): (1,), ("aggregate_all", 3): (1,),
}
# their goal argument may be Var^Goal (the variables bagof/setof do not group by)
_CARETED: frozenset[Key] = frozenset({("bagof", 3), ("setof", 3), ("aggregate_all", 3)})


@lru_cache(maxsize=1)
def _engine_known() -> frozenset:
    """Predicates of a plain engine: built-ins, control constructs and the library."""
    try:
        from iras.logic import Engine

        e = Engine()
        return frozenset(engine_predicates(e))
    except Exception:  # the engine is not usable: fall back on the built-in registry
        from iras.logic.builtins import registry

        return frozenset(registry.DET) | frozenset(registry.NONDET) | frozenset(registry.CONTROL)


def engine_predicates(engine) -> set[Key]:
    """Return the (name, arity) of every predicate the engine can run."""
    out = set()
    for key, p in engine.m.db.preds.items():
        if p.defined or p.dynamic or p.builtin or p.foreign or p.kind != 0:
            out.add(key)
    return out


def known_predicates(rs: RuleSet, engine=None) -> set[Key]:
    """Return every callable name/arity for `rs`: engine, vocabulary, kb facts, clauses."""
    known = set(_engine_known())
    if engine is not None:
        known |= engine_predicates(engine)
    known |= set(FOREIGN) | set(KB_FACTS) | set(ACTION_FACTS)
    for term, _span in rs.clauses:
        t = deref(term)
        if type(t) is Struct and t.name == ":-" and len(t.args) == 1:
            known |= set(_declared(t.args[0]))
            continue
        head = deref(t.args[0]) if type(t) is Struct and t.name == ":-" else t
        k = key_of(head)
        if k is not None:
            known.add(k)
    return known


def _declared(d) -> list[Key]:
    """Return the predicates a `dynamic`/`discontiguous` directive declares."""
    d = deref(d)
    out: list[Key] = []
    if type(d) is Struct and d.name in ("dynamic", "discontiguous", "multifile") \
            and len(d.args) == 1:
        stack = [d.args[0]]
        while stack:
            x = deref(stack.pop())
            if type(x) is Struct and x.name in (",", ".") and len(x.args) == 2:
                stack.extend(x.args)
            elif type(x) is Struct and x.name == "/" and len(x.args) == 2:
                n, a = deref(x.args[0]), deref(x.args[1])
                if type(n) is str and type(a) is int:
                    out.append((n, a))
    return out


class Checker:
    """Collect the problems of one RuleSet."""

    def __init__(self, rs: RuleSet, engine=None):
        self.rs = rs
        self.known = known_predicates(rs, engine)
        self.by_name: dict[str, set[int]] = {}
        for n, a in self.known:
            self.by_name.setdefault(n, set()).add(a)
        self.problems: list[Problem] = []

    # -- reporting ---------------------------------------------------------------------------
    def report(self, severity: str, message: str, span: Span) -> None:
        src = self.rs.sources.get(span.path)
        line = None
        if src is not None:
            lines = src.splitlines()
            line = lines[span.line - 1] if 0 < span.line <= len(lines) else None
        self.problems.append(Problem(severity, message, span.path, span.line, span.column, line))

    def locate(self, span: Span, word: str) -> Span:
        """Return the span of the first occurrence of `word` inside `span`, else `span`."""
        src = self.rs.sources.get(span.path)
        if src is None:
            return span
        lines = src.splitlines()
        for ln in range(span.line, (span.end_line or span.line) + 1):
            if not 0 < ln <= len(lines):
                break
            text = lines[ln - 1]
            start = span.column - 1 if ln == span.line else 0
            m = re.compile(r"(?<![A-Za-z0-9_])" + re.escape(word) + r"(?![A-Za-z0-9_])"
                           ).search(text, start)
            if m:
                return Span(span.path, ln, m.start() + 1, ln, m.end() + 1)
        return span

    # -- predicates --------------------------------------------------------------------------
    def call(self, goal, span: Span, what: str) -> None:
        """Check that a goal (walking control constructs) calls known predicates."""
        stack = [goal]
        while stack:
            g = deref(stack.pop())
            if type(g) is Var:
                continue
            k = key_of(g)
            if k is None:
                self.report("error", f"{what}: {show(g)} is not callable", span)
                continue
            if k == ("^", 2):
                inner = key_of(deref(g.args[1]))
                name = inner[0] if inner else "^"
                self.report("error", f"{what}: ^/2 called as a goal (V^{name}(...)): V^Goal "
                            "is only the goal of bagof/3, setof/3 or aggregate_all/3 "
                            "(elsewhere ^/2 is no predicate)", self.locate(span, name))
                continue
            if k in _META:
                for i in _META[k]:
                    a = deref(g.args[i])
                    while k in _CARETED and key_of(a) == ("^", 2):
                        a = deref(a.args[1])
                    stack.append(a)
                continue
            if k[0] == "call" and k[1] > 1:
                continue
            if k not in self.known:
                self.unknown(k, span, what)

    def plain(self, goal, span: Span, what: str) -> bool:
        """Check that a compute step or a constraint calls one predicate (no control)."""
        k = key_of(goal)
        if k is None or k in _META or k == ("call", k[1]):
            self.report("error", f"{what}: must call one predicate, not {show(goal)}", span)
            return False
        return True

    def primitive(self, t, span, a) -> None:
        """Check an execution entry: a registered motion primitive, its arity, and arguments
        that are the action's variables (they are bound by name)."""
        from iras.dsl.vocabulary import PRIMITIVES

        t = deref(t)
        name = t.name if type(t) is Struct else t if isinstance(t, str) else None
        args = t.args if type(t) is Struct else ()
        kinds = PRIMITIVES.get(name) if name is not None else None
        if kinds is None:
            self.report("error", f"execution: {show(t, a.varnames)} is not a registered motion "
                        f"primitive (known: {', '.join(PRIMITIVES)})", span)
            return
        if len(args) != len(kinds):
            self.report("error", f"execution: {name} takes {len(kinds)} argument(s) (the "
                        f"action's variables), not {len(args)}", span)
        for x in args:
            if not isinstance(deref(x), Var):
                self.report("error", f"execution: the arguments of {name} must be the action's "
                            f"variables, not {show(x, a.varnames)}", span)

    def fluent(self, t, span: Span, where: str) -> bool:
        """Check that an add or delete list entry is a fluent term (callable, no control)."""
        k = key_of(t)
        if k is None or k in _META:
            self.report("error", f"an entry of the {where} must be a fluent such as "
                        f"gripper(open), not {show(t)}", span)
            return False
        return True

    def unknown(self, k: Key, span: Span, what: str) -> None:
        name, arity = k
        where = self.locate(span, name)
        others = sorted(self.by_name.get(name, ()))
        if others:
            alts = " or ".join(f"{name}/{a}" for a in others)
            self.report("error", f"{what}: {name}/{arity} has the wrong number of arguments "
                        f"(known: {alts})", where)
            return
        close = difflib.get_close_matches(name, list(self.by_name), n=1, cutoff=0.75)
        hint = ""
        if close:
            arities = sorted(self.by_name[close[0]])
            a = arity if arity in arities else arities[0]
            hint = f"; did you mean {close[0]}/{a}?"
        self.report("error", f"{what}: unknown predicate {name}/{arity}{hint}", where)

    # -- actions -----------------------------------------------------------------------------
    def run(self) -> list[Problem]:
        seen: dict[str, Action] = {}
        fluents = set(STATE)
        for a in self.rs.actions:
            for t in a.add_list:
                k = key_of(t)
                if k is not None:
                    fluents.add(k)
        fluents |= self.initial_fluents()
        self.fluents = fluents
        self.fluent_names: dict[str, set[int]] = {}
        for n, ar in fluents:
            self.fluent_names.setdefault(n, set()).add(ar)
        for a in self.rs.actions:
            if a.name in seen:
                first = seen[a.name].span
                self.report("error", f"duplicate action '{a.name}' (first defined at "
                            f"{first.path}:{first.line})", a.spans.get(("action_term",), a.span))
            else:
                seen[a.name] = a
            self.action(a)
        for term, span in self.rs.clauses:
            t = deref(term)
            if type(t) is Struct and t.name == ":-" and len(t.args) == 2:
                self.call(t.args[1], span, "in a clause body")
            elif type(t) is Struct and t.name == ":-" and len(t.args) == 1:
                if not _declared(t.args[0]):
                    self.call(t.args[0], span, "in a directive")
        for test in self.rs.tests:
            self.call(test.body, test.span, f"in test {test.name}")
        return self.problems

    def initial_fluents(self) -> set[Key]:
        """Return the fluents of the initial states in kb/goals.pl (if it reads)."""
        from iras.kb.facts import goals_terms

        out: set[Key] = set()
        try:
            terms = goals_terms()
        except Exception:
            return out
        from iras.logic.terms import list_to_python

        for t in terms:
            t = deref(t)
            if type(t) is Struct and t.name == "initial_state" and len(t.args) == 2:
                for f in list_to_python(t.args[1]) or ():
                    k = key_of(f)
                    if k is not None:
                        out.add(k)
        return out

    def action(self, a: Action) -> None:
        names = {id(v): n for n, v in a.varnames.items()}
        sp = a.spans

        def var_name(v) -> str:
            return names.get(id(v), show(v))

        # shapes --------------------------------------------------------------------------
        if type(deref(a.action_id)) is not Var:
            self.report("error", f"action id must be a variable, not {show(a.action_id)}",
                        sp.get(("action_id",), a.span))
        if key_of(a.action_term) is None or key_of(a.action_term) in _META:
            self.report("error", f"action name must be a callable term, not "
                        f"{show(a.action_term)}", sp.get(("action_term",), a.span))
        if key_of(a.satisfies) is None:
            self.report("error", f"the goal to satisfy must be a callable term, not "
                        f"{show(a.satisfies)}", sp.get(("satisfies",), a.span))
        for i, v in enumerate(a.identifiers):
            if type(deref(v)) is not Var:
                self.report("error", f"an identifier must be a variable, not {show(v)}",
                            sp.get(("identifier", i), a.span))
        for i, c in enumerate(a.computations):
            out_spans = sp.get(("compute_outputs", i), [])
            call_vars = {id(v) for v in term_vars(c.goal)}
            for j, o in enumerate(c.outputs):
                osp = out_spans[j] if j < len(out_spans) else c.span
                if type(deref(o)) is not Var:
                    self.report("error", f"an output of '{c.label}' must be a variable, not "
                                f"{show(o)}", osp)
                elif id(deref(o)) not in call_vars:
                    self.report("error", f"output {var_name(deref(o))} of '{c.label}' is not an "
                                f"argument of the call {show(c.goal, a.varnames)}", osp)
            if self.plain(c.goal, c.span, f"in '{c.label}'"):
                self.call(c.goal, c.span, f"in '{c.label}'")
        for term, span, why in a.bad_preconditions:
            self.report("error", why, span)
        ident_ids = {id(deref(v)) for v in a.identifiers}
        for p in a.preconditions:
            if deref(p.action_id) is not deref(a.action_id):
                self.report("error", f"the second argument of goal/5 must be the action id "
                            f"{show(a.action_id, a.varnames)}, not {show(p.action_id, a.varnames)}",
                            p.span)
            gid = deref(p.goal_id)
            if type(gid) is not Var:
                self.report("error", f"a goal id must be a variable, not {show(gid)}", p.span)
            elif id(gid) not in ident_ids:
                self.report("warning", f"goal id {var_name(gid)} is not among the generated "
                            f"identifiers", self.locate(p.span, var_name(gid)))
        # calls and constraints -----------------------------------------------------------
        for i, g in enumerate(a.geometric_constraints):
            gsp = sp.get(("geometric", i), a.span)
            if self.plain(g, gsp, "a geometric constraint"):
                self.call(g, gsp, "in a geometric constraint")
        for p in a.preconditions:
            for g in p.geometric:
                if self.plain(g, p.span, "a geometric constraint"):
                    self.call(g, p.span, "in a geometric constraint")
            for g in p.kinematic:
                if self.plain(g, p.span, "a kinematic constraint"):
                    self.call(g, p.span, "in a kinematic constraint")
            for c in p.conditions:
                self.condition(c, p.span)
        for i, t in enumerate(a.add_list):
            self.fluent(t, sp.get(("add", i), a.span), "add list")
        for i, t in enumerate(a.delete_list):
            dsp = sp.get(("delete", i), a.span)
            if self.fluent(t, dsp, "delete list"):
                self.condition(t, dsp, "deleted fluent")
        # bound variables -----------------------------------------------------------------
        bound: set[int] = {id(v) for v in term_vars(a.satisfies)}
        bound |= {id(deref(v)) for v in a.identifiers}
        for c in a.computations:
            bound |= {id(deref(o)) for o in c.outputs}
        for p in a.preconditions:
            bound |= {id(v) for v in term_vars(Struct("p", (p.goal_id, p.action_id) +
                                                  p.conditions + p.geometric + p.kinematic))}
        for u in a.uncertainty_checks:
            bound |= {id(v) for v in term_vars(Struct("u", (u.kind,) + u.args))}
        parts = [("action name", a.action_term, sp.get(("action_term",), a.span))]
        parts += [("add list", t, sp.get(("add", i), a.span)) for i, t in enumerate(a.add_list)]
        parts += [("delete list", t, sp.get(("delete", i), a.span))
                  for i, t in enumerate(a.delete_list)]
        parts += [("execution", t, sp.get(("execution", i), a.span))
                  for i, t in enumerate(a.execution)]
        for i, t in enumerate(a.execution):
            self.primitive(t, sp.get(("execution", i), a.span), a)
        for where, t, span in parts:
            for v in term_vars(t):
                if id(v) not in bound:
                    n = var_name(v)
                    self.report("error", f"variable {n} in the {where} is bound by nothing (not "
                                f"in the goal, the identifiers, a compute step's outputs or the "
                                f"preconditions)", self.locate(span, n))
                    bound.add(id(v))
        # the action must satisfy its own goal --------------------------------------------
        if key_of(a.satisfies) is not None and not any(can_unify(t, a.satisfies)
                                                       for t in a.add_list):
            self.report("error", f"no entry of the add list unifies with the goal "
                        f"{show(a.satisfies, a.varnames)} the action is to satisfy",
                        sp.get(("satisfies",), a.span))
        # singletons ----------------------------------------------------------------------
        for name, uses in a.var_uses.items():
            if len(uses) == 1 and not name.startswith("_"):
                self.report("warning", f"singleton variable {name} in action '{a.name}' "
                            f"(write _{name} if that is meant)", uses[0])

    def condition(self, c, span: Span, what: str = "condition") -> None:
        k = key_of(c)
        if k is None or k in _META:
            self.report("error", f"a {what} must be a fluent such as gripper(open), not "
                        f"{show(c)}", span)
            return
        if k in self.fluents:
            return
        name, arity = k
        where = self.locate(span, name)
        if name in self.fluent_names:
            alts = " or ".join(f"{name}/{x}" for x in sorted(self.fluent_names[name]))
            self.report("error", f"{what} {name}/{arity} has the wrong number of arguments "
                        f"(known: {alts})", where)
            return
        close = difflib.get_close_matches(name, list(self.fluent_names), n=1, cutoff=0.75)
        hint = f"; did you mean {close[0]}/{sorted(self.fluent_names[close[0]])[0]}?" \
            if close else ""
        self.report("error", f"{what} {name}/{arity}: no action adds it and it is not a "
                    f"state fact{hint}", where)


def _occurs(v: Var, t) -> bool:
    stack = [t]
    while stack:
        x = deref(stack.pop())
        if x is v:
            return True
        if type(x) is Struct:
            stack.extend(x.args)
    return False


def can_unify(a, b) -> bool:
    """Return whether `a` and `b` unify with the occurs check, leaving no bindings."""
    trail: list = []
    stack = [(a, b)]
    ok = True
    while stack and ok:
        x, y = stack.pop()
        x, y = deref(x), deref(y)
        if x is y:
            continue
        if type(x) is not Var and type(y) is Var:
            x, y = y, x
        if type(x) is Var:
            if _occurs(x, y):
                ok = False
            else:
                bind(x, y, trail)
        elif type(x) is Struct and type(y) is Struct:
            if x.name != y.name or len(x.args) != len(y.args):
                ok = False
            else:
                stack.extend(zip(x.args, y.args))
        elif type(x) is not type(y) or x != y:
            ok = False
    undo_to(trail, 0)
    return ok


def check_ruleset(rs: RuleSet, engine=None) -> list[Problem]:
    """Return every problem of `rs`, errors and warnings, in file order."""
    problems = Checker(rs, engine).run()
    order = {p: i for i, p in enumerate(rs.paths)}
    return sorted(problems, key=lambda p: (order.get(p.path, 99), p.line, p.column))
