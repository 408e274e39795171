"""An Engine with the cell loaded: geometry predicates, kb facts, kb/goals.pl and the rules.

    e = session()                         # rules/ and kb/
    e.once("action(fixture, A)")
    e.once("adds(fixture, available(F, no))")

Actions become facts (their variables shared within each fact):
  action(Name, ActionTerm)              satisfies(Name, Goal)
  adds(Name, Term)                      deletes(Name, Term)
  precondition(Name, Conditions)        precondition(Name, GoalId, Conds, Geometric, Kinematic)
  uncertainty_check(Name, Kind, Args)   computes(Name, Label, Outputs, Call)
  identifiers(Name, Vars)               geometric_constraint(Name, Constraint)
  action_def(Name, rule(Goal, Identifiers, [compute(Label, Outputs, Call)...], Constraints),
             template(ActionId, ActionTerm, Preconditions, AddList, DeleteList))
where Preconditions holds the goal/5 terms and uncertainty_check(Kind, Args) terms.
`load_rules(+Path)` loads more .rules files (a file or a folder) from Prolog.

Which rules/ and kb/ a command uses (`find_project`): the current folder's when it has both
rules/ and kb/ (a project folder), else the package's; --rules / --kb override either.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from iras.dsl.model import Action, RuleSet
from iras.logic.terms import Struct, Term, mklist


@dataclass(frozen=True)
class Project:
    """The rules/ and kb/ folders a session loads, and how each was found."""

    rules: Path
    kb: Path
    rules_from: str          # "--rules" | "project folder" | "package"
    kb_from: str


def package_folders() -> tuple[Path, Path]:
    """The package's own rules/ and kb/ (next to the iras package)."""
    from iras.dsl.loader import default_rules_dir
    from iras.kb.loader import package_root

    return default_rules_dir(), package_root()


def find_project(rules: str | Path | None = None, kb: str | Path | None = None,
                 cwd: str | Path | None = None) -> Project:
    """The folders a session loads: `rules`/`kb` when given, else the current folder's rules/
    and kb/ when it has both, else the package's."""
    here = Path(cwd) if cwd is not None else Path.cwd()
    pkg_rules, pkg_kb = package_folders()
    local = (here / "rules").is_dir() and (here / "kb").is_dir()
    where = "project folder" if local else "package"
    r = Path(rules).resolve() if rules is not None else \
        ((here / "rules").resolve() if local else pkg_rules)
    k = Path(kb).resolve() if kb is not None else ((here / "kb").resolve() if local else pkg_kb)
    return Project(r, k, "--rules" if rules is not None else where,
                   "--kb" if kb is not None else where)


def _s(name: str, *args) -> Struct:
    return Struct(name, tuple(args))


def action_facts(a: Action) -> list[Term]:
    """Return the facts describing one action (see the module docstring)."""
    n = a.name
    computes = [_s("compute", c.label, mklist(c.outputs), c.goal) for c in a.computations]
    pre: list[Term] = [_s("goal", p.goal_id, p.action_id, mklist(p.conditions),
                          mklist(p.geometric), mklist(p.kinematic)) for p in a.preconditions]
    pre += [_s("uncertainty_check", u.kind, mklist(u.args)) for u in a.uncertainty_checks]
    out: list[Term] = [
        _s("action", n, a.action_term),
        _s("satisfies", n, a.satisfies),
        _s("identifiers", n, mklist(a.identifiers)),
        _s("action_def", n,
           _s("rule", a.satisfies, mklist(a.identifiers), mklist(computes),
              mklist(a.geometric_constraints)),
           _s("template", a.action_id, a.action_term, mklist(pre), mklist(a.add_list),
              mklist(a.delete_list))),
    ]
    out += [_s("adds", n, t) for t in a.add_list]
    out += [_s("deletes", n, t) for t in a.delete_list]
    for p in a.preconditions:
        out.append(_s("precondition", n, mklist(p.conditions)))
        out.append(_s("precondition", n, p.goal_id, mklist(p.conditions), mklist(p.geometric),
                      mklist(p.kinematic)))
    out += [_s("uncertainty_check", n, u.kind, mklist(u.args)) for u in a.uncertainty_checks]
    out += [_s("computes", n, c.label, mklist(c.outputs), c.goal) for c in a.computations]
    out += [_s("geometric_constraint", n, g) for g in a.geometric_constraints]
    return out


_ACTION_PREDS = ("action/2", "satisfies/2", "identifiers/2", "action_def/3", "adds/2",
                 "deletes/2", "precondition/2", "precondition/5", "uncertainty_check/3",
                 "computes/4", "geometric_constraint/2")


def load_ruleset(engine, rs: RuleSet) -> None:
    """Add a rule set's clauses, directives and action facts to `engine`."""
    for term, _span in rs.clauses:
        if type(term) is Struct and term.name == ":-" and len(term.args) == 1:
            engine.solve_once(term.args[0])
        else:
            engine.add_clause(term, copy=True)
    decl = ", ".join(_ACTION_PREDS)
    engine.solve_once(engine.parse_goal(f"dynamic(({decl}))")[0])
    for a in rs.actions:
        for t in action_facts(a):
            engine.assertz(t)


def register_load_rules(engine) -> None:
    """Register load_rules(+Path): load a .rules file or folder into the engine (the REPL)."""

    def load(path) -> bool:
        from iras.dsl.loader import load_rules

        rs = load_rules(Path(str(path)), engine=engine)
        load_ruleset(engine, rs)
        return True

    engine.register("load_rules", 1, load)


def register_geometry(engine) -> bool:
    """Register the geometry module's foreign predicates; False when it is not there yet."""
    try:
        from iras.geometry.predicates import register_geometry as reg
    except ImportError:
        return False
    reg(engine)
    from iras.uncertainty.predicates import register_uncertainty  # Sec. VI: uncertainty_bound/4

    register_uncertainty(engine)
    return True


def session(rules: RuleSet | str | Path | list | None | bool = None,
            kb: bool | str | Path = True, geometry: bool = True, engine=None):
    """Return an Engine with geometry predicates, kb facts, goals.pl and the rule set loaded.

    `rules`: a RuleSet, a path (file or folder) or list of paths, None for rules/, False for
    none. `kb`: True for the package's kb/, a folder for another, False for none. The rule set
    is kept as `engine.ruleset`.
    """
    if engine is None:
        from iras.logic import Engine

        engine = Engine()
    if geometry:
        engine.geometry_loaded = register_geometry(engine)
    register_load_rules(engine)
    if kb is not False:
        from iras.geometry.grasps import grasp_facts
        from iras.kb.facts import load_kb_facts
        from iras.kb.loader import get_kb

        the_kb = get_kb() if kb is True else get_kb(kb)
        load_kb_facts(engine, None if kb is True else the_kb)
        for t in grasp_facts(the_kb):
            engine.add_clause(t)
    rs = None
    if rules is not False:
        if isinstance(rules, RuleSet):
            rs = rules
        else:
            from iras.dsl.loader import load_rules

            rs = load_rules(rules, engine=engine)
        load_ruleset(engine, rs)
    engine.ruleset = rs
    return engine
