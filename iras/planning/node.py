"""A node of the search space of plans, as Sec. IV defines it.

  GoalStack        the pending goals (topmost first)
  PlannedActions   the steps posted so far (0 is the initial state, 1 the final goal)
  two networks     the variable network (codesignation, label sets, geometric and pending
                   kinematic constraints) and the prior_to partial order over the steps
  satisfied goals  with the rationale: which action satisfied each goal (causal links)

The node is one mutable object searched depth first: every change is recorded on the trail and
undone to a mark on backtracking, so a node on the search stack is (node state, trail mark).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from iras.logic.terms import Struct, Term, deref
from iras.logic.unify import push_undo
from iras.planning.codesig import Store
from iras.planning.network import Checker, Order, VarNetwork

INIT, FINISH = 0, 1


@dataclass
class Step:
    """One planned action: the renamed template and what its Rule produced."""

    index: int
    name: str                       # action name ("fixture"); "init"/"finish" for 0 and 1
    term: Term                      # the action term, e.g. fixture(O, F, C, P, FP)
    action_id: Term                 # bound to a generated identifier
    adds: tuple[Term, ...]
    deletes: tuple[Term, ...]
    preconds: tuple[tuple[Term, Term], ...] = ()       # (condition, goal id)
    uncertainty: tuple[tuple[Term, tuple[Term, ...]], ...] = ()
    varnames: dict[int, str] = field(default_factory=dict)   # id(Var) -> template var name
    sensing: bool = False           # a sensory request (locate) inserted for an unknown pose
    action: Any = None
    varobjs: list = field(default_factory=list)               # (Var, template var name)
    delete_functors: Any = None     # cached frozenset of the delete list's functors
    rule: Any = None                # the renamed Rule: satisfies, identifiers, computes, ...


@dataclass(frozen=True)
class OpenGoal:
    """A goal on the GoalStack: a condition some step needs."""

    term: Term
    consumer: int
    goal_id: Term
    after: tuple[int, ...] = ()     # white knight: its establisher must follow these steps
    depth: int = 0
    f: tuple = ()                   # (name, arity) of the condition

    def __post_init__(self) -> None:
        t = deref(self.term)
        object.__setattr__(self, "f", (t.name, len(t.args)) if type(t) is Struct else (t, 0))


@dataclass(frozen=True, eq=False)
class CausalLink:
    """producer --term--> consumer: the rationale for one satisfied goal."""

    producer: int
    term: Term
    consumer: int
    goal_id: Term


@dataclass(frozen=True)
class Threat:
    link: CausalLink
    step: int
    delete: Term


class Node:
    """The partial plan under refinement (mutable, trail-undone)."""

    def __init__(self, checker: Checker | None = None) -> None:
        self.trail: list = []
        self.store = Store(self.trail)
        self.network = VarNetwork(self.store, checker)
        self.order = Order(self.trail)
        self.steps: list[Step] = []
        self.goals: tuple[OpenGoal, ...] = ()            # GoalStack, topmost last
        self.links: tuple[CausalLink, ...] = ()          # satisfied goals with their rationale
        self.live: set[int] = set()                      # id() of the links in self.links
        self.threats: tuple[Threat, ...] = ()
        self.notes: tuple[tuple[str, Any], ...] = ()     # ordering / separation reasons
        self.sensed: tuple[int, ...] = ()
        self.adds_by_functor: dict[tuple, list] = {}     # (name, arity) -> [(step, add)]

    def mark(self) -> int:
        return len(self.trail)

    def set(self, attr: str, value: Any) -> None:
        """Replace an attribute, recording the old value on the trail."""
        old = getattr(self, attr)
        setattr(self, attr, value)
        push_undo(self.trail, lambda: setattr(self, attr, old))

    def add_step(self, step: Step) -> None:
        self.steps.append(step)
        push_undo(self.trail, self.steps.pop)
        self.order.add_node()
        for a in step.adds:
            t = deref(a)
            f = (t.name, len(t.args)) if type(t) is Struct else (t, 0)
            lst = self.adds_by_functor.setdefault(f, [])
            lst.append((step, a))
            push_undo(self.trail, lst.pop)

    def add_link(self, link: CausalLink) -> None:
        self.set("links", self.links + (link,))
        self.live.add(id(link))
        push_undo(self.trail, lambda: self.live.discard(id(link)))

    def remove_link(self, link: CausalLink) -> None:
        self.set("links", tuple(x for x in self.links if x is not link))
        self.live.discard(id(link))
        push_undo(self.trail, lambda: self.live.add(id(link)))

    def push_goal(self, g: OpenGoal) -> None:
        self.set("goals", self.goals + (g,))

    def note(self, kind: str, data: Any) -> None:
        self.set("notes", self.notes + ((kind, data),))

    def order_add(self, a: int, b: int, reason: object) -> bool:
        return self.order.add(a, b, reason)
