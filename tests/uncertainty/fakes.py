"""Stand-ins for the execution planner around iras.execution.uncertain.run_checked: what the
checks and the remedies use of it (engine, kb, values, world, result, monitor, effects, log),
with a monitor that records each step and answers it as the test says."""

from __future__ import annotations

import contextlib
from dataclasses import dataclass

from iras.execution.result import ExecResult
from iras.execution.world import World
from iras.kb import get_kb


@dataclass
class FakeAction:
    kind: str
    part: str = "block"

    def describe(self, values):
        return f"{self.kind}({self.part})"


class FakePlanner:
    """The ExecutionPlanner as run_checked and the remedies see it: `effects` maps an action
    kind to its Template's (add, delete) lists; `monitor` runs the steps."""

    def __init__(self, engine, monitor, effects: dict):
        self.engine, self.kb = engine, get_kb()
        self.values, self.world = {}, World.initial(["block", "peg"])
        self.result, self.monitor, self.lines = ExecResult(ok=False), monitor, []
        self.effects = effects
        self._arm_home = True

    def _effects(self, kind):
        return self.effects[kind]

    def log(self, line):
        self.lines.append(line)

    @contextlib.contextmanager
    def _planning(self):
        yield
