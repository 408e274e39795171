"""Errors of the task planner."""

from __future__ import annotations

from iras.errors import IrasError


class PlanningError(IrasError):
    """No plan: says which goal cannot be achieved and why, or which search limit was hit."""

    def __init__(self, message: str, goal: str | None = None, reason: str = "", **kw):
        super().__init__(message, **kw)
        self.goal = goal
        self.reason = reason
