"""Why an ordering or a posted constraint exists, recorded by the planner's step index.

The planner numbers steps in posting order (0 the initial state, 1 the goal); the plan prints
them as a1, a2, ... in a topological order. A reason therefore holds step indices and is named
by the printed ids only when the plan is extracted (`ordering_text`, `source_text`), so the
ids in --why, --json and --dot are the ones the plan prints.

Text forms (explain.resolution parses the first one back into fields):
  "promotion: a8 clobbers available(clamp) (link a10 -> a11)"
  "a4" / "g4_1"        (the action, or the precondition goal of a4, that posted an arc)
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

from iras.logic.terms import Term

StepIds = Callable[[int], str]          # planner step index -> printed action id


@dataclass(frozen=True)
class ThreatResolved:
    """An ordering that keeps `clobberer` from deleting `condition` of a causal link."""

    kind: str                   # "promotion" | "demotion" | "white knight"
    clobberer: int
    producer: int
    consumer: int
    condition: Term

    def __str__(self) -> str:        # planner-internal numbering (debugging only)
        return f"{self.kind}: step {self.clobberer} clobbers a link {self.producer} -> " \
               f"{self.consumer}"


@dataclass(frozen=True)
class PostedBy:
    """The step (and, for a precondition's constraint, its goal id) that posted an arc."""

    step: int
    goal: str = ""              # the goal id as generated ("g3_1") or as written in the rule

    def __str__(self) -> str:
        return f"step {self.step}" + (f" goal {self.goal}" if self.goal else "")


_GENERATED = re.compile(r"^g(\d+)_(\d+)$")


def goal_id_text(goal_id: str, step: int, sid: StepIds) -> str:
    """Rename a generated goal id of `step` (g<step-1>_<j>) after the step's printed id."""
    m = _GENERATED.match(goal_id)
    if m is None or int(m.group(1)) != step - 1:
        return goal_id                   # written in the rule, or not generated for this step
    printed = sid(step)
    num = printed.removeprefix("a")
    return f"g{num}_{m.group(2)}"


def ordering_text(reason: object, sid: StepIds, show: Callable[[Term], str]) -> str:
    """Return an ordering's reason with printed ids (`show` prints the condition)."""
    if isinstance(reason, ThreatResolved):
        return (f"{reason.kind}: {sid(reason.clobberer)} clobbers {show(reason.condition)} "
                f"(link {sid(reason.producer)} -> {sid(reason.consumer)})")
    return str(reason)


def source_text(source: object, sid: StepIds) -> str:
    """Return a posted constraint's source with printed ids."""
    if isinstance(source, PostedBy):
        # the execution planner maps a goal id to its consumer through the rationale links,
        # whose goal ids are renamed the same way
        if not source.goal:
            return sid(source.step)
        return goal_id_text(source.goal, source.step, sid)
    return str(source)
