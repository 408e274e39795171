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
            rules = str(o.args[0])
    if rules is not None:
        from iras.dsl.loader import load_rules
        from iras.planning.problem import clause_facts

        rs = load_rules(rules, check=False)
        if clause_facts(rs, "init", 1):
            return plan_example(rs, goal)
    return plan_assembly(goal, rules_dir=rules)


def register_planning(engine) -> None:
    """Register plan/2, plan/3 and plan_text/2 in an Engine."""
    engine.register("plan", 2, lambda g, p: plan_term(_plan(g)))
    engine.register("plan", 3, lambda g, o, p: plan_term(_plan(g, o)))
    engine.register("plan_text", 2, lambda g, t: _plan(g).format())
