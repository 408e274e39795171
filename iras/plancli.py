"""`iras plan GOAL_OR_FILE [--json] [--dot FILE] [--png FILE] [--why] [--rules DIR]`, or
`iras plan --pddl DOMAIN PROBLEM [--ipc]`.

The command sits above both iras.planning and iras.pddl (its --pddl form reads the problem with
iras.pddl, whose translation uses the planner), so the planner imports nothing of PDDL.

GOAL_OR_FILE is a goal name of kb/goals.pl (peg_in_hole) or a file holding a goal term (or a
`goal(Name, Goal).` clause, which names the plan; an `initial_state(Name, Facts).` clause there
replaces the kb's initial state). With --rules naming a rule file or folder that carries its own
`init/1` facts (rules/examples/), the goal is one of its `goal/2` names or a goal term there.
The rules and kb are the current folder's when it has both rules/ and kb/, else the package's
(iras.dsl.session.find_project); --rules and --kb override. The rule set is checked against
the kb first (as `iras check` does): an unknown pose class, part or grasp is refused.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from iras.errors import IrasError
from iras.planning.errors import PlanningError


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="iras plan", description=__doc__.splitlines()[0])
    p.add_argument("goal", nargs="?",
                   help="goal name (kb/goals.pl or the rules' goal/2) or a goal file")
    p.add_argument("--pddl", nargs=2, metavar=("DOMAIN", "PROBLEM"),
                   help="plan a PDDL problem (STRIPS, typing, negative preconditions, equality)")
    p.add_argument("--ipc", action="store_true",
                   help="with --pddl: print the linearised plan in the IPC plan format")
    p.add_argument("--json", action="store_true", help="print the plan as JSON")
    p.add_argument("--dot", metavar="FILE", help="write the picture as Graphviz text")
    p.add_argument("--png", metavar="FILE", help="render the picture with Graphviz dot")
    p.add_argument("--why", action="store_true", help="explain goals and orderings")
    p.add_argument("--rules", metavar="DIR",
                   help="rule file or folder (default: ./rules with ./kb, else the package's)")
    p.add_argument("--kb", metavar="DIR",
                   help="kb folder (default: ./kb with ./rules, else the package's)")
    p.add_argument("--no-cache", action="store_true", help="plan even if a cached plan exists")
    p.add_argument("--validate", action="store_true",
                   help="simulate every linearisation and report")
    return p


def _goal_arg(arg: str):
    """Return (goal name or term, name, initial state or None): a name as given, or a term
    read from a file with the file's initial_state/2 for it (or its only one)."""
    path = Path(arg)
    if not path.is_file():
        return arg, arg, None
    from iras.logic.reader import Reader
    from iras.logic.terms import Struct, deref

    try:
        items = list(Reader().read_clauses(path.read_text(encoding="utf-8"), str(path)))
    except OSError as exc:
        raise PlanningError(f"cannot read goal file: {exc.strerror}", path=str(path)) from None
    if not items:
        raise PlanningError("goal file holds no term", path=str(path))
    terms = [deref(it.term) for it in items]
    states = {deref(x.args[0]): x.args[1] for x in terms
              if type(x) is Struct and x.name == "initial_state" and len(x.args) == 2}
    goals = [x for x in terms if type(x) is Struct and x.name == "goal" and len(x.args) == 2]
    t, name = (goals[0] if goals else terms[0]), path.stem
    if goals:
        n = deref(t.args[0])
        name = n if isinstance(n, str) else name
        t = t.args[1]
    state = states.get(name, next(iter(states.values())) if len(states) == 1 else None)
    init = None
    if state is not None:
        from iras.logic.terms import list_to_python

        init = list_to_python(deref(state))
        if init is None:
            raise PlanningError("initial_state/2: the facts are not a list", path=str(path))
    return t, name, init


def _plan(args):
    from iras.planning.api import plan_assembly, plan_example

    if args.pddl:
        from iras.pddl.api import plan_pddl

        plan, args.pddl_names = plan_pddl(*args.pddl)
        return plan

    from iras.dsl.session import find_project, package_folders
    from iras.planning.api import check_kb_names

    goal, name, init = _goal_arg(args.goal)
    from iras.kb import use_root

    project = find_project(args.rules, args.kb)
    pkg_rules, pkg_kb = package_folders()
    kb_dir = None if project.kb == pkg_kb else project.kb
    use_root(project.kb)      # the geometry predicates read the same kb as the facts
    if args.rules:
        from iras.dsl.loader import load_rules
        from iras.planning.problem import clause_facts

        rules = load_rules(args.rules, check=False)
        if clause_facts(rules, "init", 1):
            check_kb_names(rules, kb_dir)
            return plan_example(rules, goal, name=name, init=init)
    rules_dir = None if project.rules == pkg_rules else project.rules
    return plan_assembly(goal, rules_dir=rules_dir, cache=not args.no_cache, name=name,
                         init=init, kb_dir=kb_dir)


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    bad = _bad_output(args)
    if bad is None and (args.goal is None) == (args.pddl is None):
        bad = "give a goal, or --pddl DOMAIN PROBLEM (not both)"
    if bad is None and args.ipc and not args.pddl:
        bad = "--ipc needs --pddl DOMAIN PROBLEM"
    if bad:
        print(f"iras plan: {bad}", file=sys.stderr)
        return 2
    try:
        plan = _plan(args)
        if args.dot:
            from iras.planning.explain import to_dot

            Path(args.dot).write_text(to_dot(plan), encoding="utf-8")
        if args.ipc:
            from iras.pddl.api import ipc_text

            print(ipc_text(plan, args.pddl_names), end="")
        elif args.json:
            d = plan.to_dict()
            from iras.planning.explain import orderings_json

            d["orderings"] = orderings_json(plan)
            if args.why:
                from iras.planning.explain import why

                d["why"] = why(plan)
            print(json.dumps(d, indent=2))
        else:
            print(plan.format())
            print(f"planning: {plan.planning_seconds * 1000:.1f} ms, "
                  f"{plan.stats.get('nodes', '?')} nodes")
            if args.why:
                from iras.planning.explain import why

                print(why(plan))
        if args.png:
            from iras.planning.explain import write_png

            write_png(plan, args.png)
        if args.validate:
            from iras.planning.validate import validate

            v = validate(plan)
            msg = (f"valid: all {v.linearisations} linearisations reach the goal" if v.ok
                   else f"INVALID: {v.reason}")
            print(msg, file=sys.stderr if args.json else sys.stdout)
            if not v.ok:
                return 1
    except IrasError as exc:
        print(f"iras plan: {exc}", file=sys.stderr)
        return 2
    return 0


def _bad_output(args) -> str | None:
    """Return why a --dot/--png file cannot be written (or --png has no Graphviz), before any
    planning; None when they can."""
    import shutil

    from iras import cliargs

    for option in ("dot", "png"):
        if getattr(args, option):
            why = cliargs.out_file_problem(Path(getattr(args, option)))
            if why:
                return f"--{option}: {why}"
    if args.png and shutil.which("dot") is None:
        return "--png: cannot write PNG: Graphviz 'dot' is not on PATH (use --dot FILE)"
    return None


if __name__ == "__main__":
    sys.exit(main())
