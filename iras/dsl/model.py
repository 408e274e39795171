"""The records a .rules file loads into (paper Fig. 5: an action is a Rule plus a Template).

What the data is:
  Term   = iras.logic.terms.Term   # every goal, constraint and list entry is an engine term
  Span   = where a piece of a .rules file is: path, line, column (1-based), end line, end column

All terms of one action share one variable namespace (`Action.varnames`), so the Rule's
`ActionId`, `OkGrasps`... are the same Var objects the Template's preconditions mention.
The planner copies an action (renames its variables) each time it posts it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from iras.logic.terms import Term, Var


@dataclass(frozen=True)
class Span:
    path: str
    line: int
    column: int
    end_line: int = 0
    end_column: int = 0

    def __str__(self) -> str:
        return f"{self.path}:{self.line}:{self.column}"


@dataclass(frozen=True)
class Compute:
    """One computation step of a Rule: a call that binds the named outputs.

    `label` keeps the paper's free text ("compute the valid grasps for the fixture operation").
    """

    label: str
    goal: Term                     # the call, e.g. fixture_grasps(Object, Fixture, OkGrasps)
    outputs: tuple[Var, ...]       # the variables listed under the label
    span: Span


@dataclass(frozen=True)
class Precondition:
    """goal(G, ActionId, Conditions, GeometricConstraints, KinematicConstraints)."""

    goal_id: Term
    action_id: Term
    conditions: tuple[Term, ...]
    geometric: tuple[Term, ...]
    kinematic: tuple[Term, ...]
    span: Span


@dataclass(frozen=True)
class UncertaintyCheck:
    """uncertainty-check(Kind, Args): parsed and carried into plans, evaluated later (Sec. VI)."""

    kind: Term
    args: tuple[Term, ...]
    span: Span


@dataclass(frozen=True)
class Action:
    """An IRAS action: the Rule (how to instantiate and constrain) and the Template (STRIPS part)."""

    name: str                                  # the action name's functor, e.g. "fixture"
    satisfies: Term                            # Rule: to satisfy the goal
    identifiers: tuple[Var, ...]               # Rule: generate unique identifiers for
    computations: tuple[Compute, ...]          # Rule: compute ... steps, in order
    geometric_constraints: tuple[Term, ...]    # Rule: add to the constraint network
    action_id: Term                            # Template: action id
    action_term: Term                          # Template: action name, e.g. fixture(O, F, C, P, FP)
    preconditions: tuple[Precondition, ...]
    uncertainty_checks: tuple[UncertaintyCheck, ...]
    add_list: tuple[Term, ...]
    delete_list: tuple[Term, ...]
    varnames: dict[str, Var] = field(compare=False)
    span: Span = field(compare=False)
    description: str = ""
    # Template: execution: the motion primitives that carry the action out, e.g.
    # open_gripper(Grasp), each naming the action's variables (iras.execution.primitives)
    execution: tuple[Term, ...] = ()
    # where each piece is, for located messages: ("satisfies",), ("action_id",),
    # ("action_term",), ("identifier", i), ("geometric", i), ("add", i), ("delete", i)
    spans: dict = field(default_factory=dict, compare=False, repr=False)
    # preconditions that are neither goal/5 nor uncertainty-check(...): (term, span)
    bad_preconditions: tuple = field(default=(), compare=False, repr=False)
    # variable name -> spans of each occurrence (singleton and unbound-variable checks)
    var_uses: dict = field(default_factory=dict, compare=False, repr=False)


@dataclass(frozen=True)
class RuleTest:
    """A test block in a .rules/.pl file: `test(Name) :- Body.` (plunit style)."""

    name: str
    body: Term
    span: Span
    options: tuple = ()            # test(Name, Options): fail, throws(E) (plunit style)


@dataclass(frozen=True)
class RuleSet:
    """Everything one or more .rules files define."""

    actions: tuple[Action, ...]
    clauses: tuple[tuple[Term, Span], ...]     # ordinary Prolog clauses for helper predicates
    tests: tuple[RuleTest, ...]
    paths: tuple[str, ...]
    digest: str = ""                           # hash of the source text (plan cache key)
    sources: dict = field(default_factory=dict, compare=False, repr=False)  # path -> text
    warnings: tuple = field(default=(), compare=False, repr=False)         # checker Problems

    def action(self, name: str) -> Action:
        for a in self.actions:
            if a.name == name:
                return a
        raise KeyError(name)

    def achievers(self, functor: str, arity: int) -> list[Action]:
        """Return the actions whose add list has an entry with this functor."""
        from iras.logic.terms import Struct, deref

        out = []
        for a in self.actions:
            for t in a.add_list:
                t = deref(t)
                key = (t.name, len(t.args)) if type(t) is Struct else (t, 0)
                if key == (functor, arity):
                    out.append(a)
                    break
        return out
