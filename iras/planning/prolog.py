"""Planning as a predicate of the logic engine (the REPL's `?- plan(Goal, Plan).`).

  plan(+Goal, -Plan)            Goal: a goal name of kb/goals.pl or a goal term
  plan(+Goal, +Options, -Plan)  Options: [rules(Path)] to plan with another rule set (a rule
                                file with init/1 and goal/2 clauses plans its own problems)
  plan_text(+Goal, -Text)       the Fig. 14 layout as an atom

Plan = plan(Actions, PriorTo, Variables):
  Actions   [action(a1, locate(block, pos_2)), ...]
  PriorTo   [prior_to(a1, a2), ...]
  Variables [grasp_1-[peg_g1, ...], pos_1-unknown, ...]
Planning variables appear in the terms as atoms named like the Variables keys.
"""

from __future__ import annotations

from iras.logic.terms import Struct, mklist
from iras.planning.plan import TaskPlan
from iras.planning.pterm import PStruct, PVar


def _term(t):
    if isinstance(t, PVar):
        return t.name
    if isinstance(t, PStruct):
        return Struct(t.name, tuple(_term(a) for a in t.args))
    return t


def plan_term(plan: TaskPlan) -> Struct:
    """Return plan(Actions, PriorTo, Variables) for a TaskPlan."""
    actions = mklist(Struct("action", (a.id, _term(a.term))) for a in plan.actions)
    prior = mklist(Struct("prior_to", (x, y)) for x, y in plan.prior_to)
    variables = mklist(Struct("-", (v.name, "unknown" if v.values is None
                                    else mklist(_term(x) for x in v.values)))
                       for v in plan.variables)
    return Struct("plan", (actions, prior, variables))


def _plan(goal, options=()) -> TaskPlan:
    from iras.planning.api import plan_assembly, plan_example

    rules = None
    for o in options or ():
        if isinstance(o, Struct) and o.name == "rules" and len(o.args) == 1:
            rules = path_text(o.args[0])
    if rules is not None:
        from iras.dsl.loader import load_rules
        from iras.planning.problem import clause_facts

        rs = load_rules(rules, check=False)
        if clause_facts(rs, "init", 1):
            return plan_example(rs, goal)
    return plan_assembly(goal, rules_dir=rules)


def path_text(t) -> str:
    """The text of a path option: an atom, a string, or a code or character list ("path"
    under double_quotes=codes)."""
    from iras.logic.errors import type_error
    from iras.logic.terms import PString, deref, list_to_python

    t = deref(t)
    if isinstance(t, str):
        return t
    if type(t) is PString:
        return t.value
    items = list_to_python(t) if type(t) is Struct else None
    if items is not None:
        items = [deref(x) for x in items]
        if all(type(x) is int and 0 <= x < 0x110000 for x in items):
            return "".join(chr(x) for x in items)
        if all(isinstance(x, str) and len(x) == 1 for x in items):
            return "".join(items)
    raise type_error("text", t)


def register_planning(engine, rules=None) -> None:
    """Register plan/2, plan/3 and plan_text/2 in an Engine; `rules`: the rule folder plan/2
    uses (default: rules/)."""
    default = [Struct("rules", (str(rules),))] if rules is not None else ()

    def with_default(options):
        options = list(options or ())
        given = any(isinstance(o, Struct) and o.name == "rules" for o in options)
        return options if given else [*options, *default]

    engine.register("plan", 2, lambda g, p: plan_term(_plan(g, default)))
    engine.register("plan", 3, lambda g, o, p: plan_term(_plan(g, with_default(o))))
    engine.register("plan_text", 2, lambda g, t: _plan(g, default).format())
