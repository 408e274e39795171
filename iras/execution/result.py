"""What an execution run returns, and how the execution planner's parts signal each other.

ExecResult (the record iras demo reports), ExecutionFailed (the planner gave up, with the
reason), REPLANNED (an action's handler changed the plan instead of running it).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from iras.execution.constraints import Arc


@dataclass
class ExecResult:
    """What happened: executed actions, counts, times and, on failure, the reason."""

    ok: bool
    executed: list[str] = field(default_factory=list)
    sensing_requests: int = 0
    regrasps: dict[str, int] = field(default_factory=dict)
    replans: int = 0
    planning_cpu_seconds: float = 0.0
    planning_seconds: float = 0.0
    execution_seconds: float = 0.0
    failure: str | None = None
    arcs: list[Arc] = field(default_factory=list)
    log: list[str] = field(default_factory=list)
    touching: list[str] = field(default_factory=list)
    # every separating push (iras.execution.separating): the part, the other, the push's start,
    # direction and distance, and the gap vision measured afterwards (mm)
    separations: list[dict] = field(default_factory=list)
    separation_limit: list[str] = field(default_factory=list)  # parts that hit MAX_PUSHES
    # every re-clamping of a clamped holder after a jam (iras.execution.reclamping): the part,
    # the fixture, the occasion, the action run (None: the rules have none) and whether it ran
    reclamps: list[dict] = field(default_factory=list)
    # every uncertainty check before an action (iras.execution.uncertain.UncertaintyRecord):
    # the Template's term, the condition, its SUP/INF bound, the tolerance and the verdict
    uncertainty: list = field(default_factory=list)
    # every remedy of a failed check (iras.execution.remedies.RemedyRecord), --uncertainty on
    remedies: list = field(default_factory=list)


class ExecutionFailed(Exception):
    """The execution planner gave up; the message says why."""


REPLANNED = object()  # an action's handler changed the plan instead of running: schedule again
