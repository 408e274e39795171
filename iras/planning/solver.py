"""How the planner runs a Rule's compute steps and checks geometric constraints: the engine.

The engine binds variables on its own trail and undoes them when the query closes, so the
planner asks for a resolved copy of the goal and unifies that copy into the plan on the
planner's own trail (iras.logic.unify): backtracking in the planner then undoes it too.
"""

from __future__ import annotations

import re
from typing import Protocol

from iras.logic.errors import PrologError
from iras.logic.terms import Struct, Term, deref
from iras.planning.errors import PlanningError
from iras.planning.pterm import snapshot, text


class Solver(Protocol):
    def solve(self, goal: Term) -> Term | None:
        """Return the goal instantiated by its first solution, or None when it fails."""

    def check(self, goal: Term) -> bool:
        """Return whether a ground goal holds."""


def goal_text(t: Term) -> str:
    return text(snapshot(t, lambda v: "_"))


class EngineSolver:
    """Solve compute steps with an iras.logic Engine (geometry predicates registered in it)."""

    def __init__(self, engine, max_inferences: int = 2_000_000) -> None:
        self.engine = engine
        self.max_inferences = max_inferences
        self.calls = 0

    def solve(self, goal: Term) -> Term | None:
        self.calls += 1
        try:
            it = self.engine.solve(goal, max_inferences=self.max_inferences)
            try:
                for sol in it:
                    return sol
                return None
            finally:
                it.close()
        except PrologError as exc:
            g = deref(goal)
            name = f"{g.name}/{len(g.args)}" if type(g) is Struct else str(g)
            msg = str(exc)
            m = re.search(r"foreign_error\(([^,]+),'((?:[^'\\]|\\.)*)'", msg)
            if m:
                msg = f"{m.group(1)}: " + m.group(2).replace("\\'", "'")
            raise PlanningError(f"{goal_text(goal)} raised {msg}", goal=name,
                                reason=msg) from None

    def check(self, goal: Term) -> bool:
        return self.solve(goal) is not None


class NoSolver:
    """For rule sets without compute steps (blocks world, the geometry-free chain)."""

    def solve(self, goal: Term) -> Term | None:
        raise PlanningError(f"compute step {goal_text(goal)} needs an engine",
                            reason="no engine given")

    def check(self, goal: Term) -> bool:
        return self.solve(goal) is not None
