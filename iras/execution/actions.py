"""The execution planner's view of a task plan: its actions with their planning variables.

The task plan (iras.planning.plan.TaskPlan) names its actions by term, e.g.
`pickup(block, grasp_2, pos_2)`; here each becomes an `ExecAction` that says which part it moves
and which planning variables stand for its grasp and poses. Actions the execution planner adds
(regrasp chains, re-sensing) are ExecActions too, with their values bound when posted.

What the data is:
  VarName = str        # a planning variable of the task plan ("grasp_2", "pos_2") or one the
                       # execution planner adds ("grasp_4", "pos_4"), as in Fig. 14(c)
"""

from __future__ import annotations

from dataclasses import dataclass, field

from iras.planning.plan import TaskPlan
from iras.planning.pterm import PStruct, PVar, text

KINDS = ("locate", "pickup", "putdown", "fixture", "unfixture", "assemble")


@dataclass
class ExecAction:
    """One action to execute: its kind, the part, and the planning variables it uses."""

    id: str
    kind: str
    part: str
    grasp: str | None = None         # the grasp variable
    pos: str | None = None           # the pose the part is taken from / put at
    fpos: str | None = None          # fixture: the pose after clamping (FTm)
    holder: str | None = None        # assemble: the fixtured part
    fixture: str | None = None
    origin: str = "task plan"        # "task plan" | "regrasp" | "recovery"
    why: str = ""                    # narration: why the execution planner added it
    term: str = ""                   # the action term as text

    def describe(self, values: dict) -> str:
        def show(v: str | None) -> str:
            if v is None:
                return "_"
            val = values.get(v)
            return v if val is None or not isinstance(val, str) else f"{v}={val}"

        if self.kind == "locate":
            return f"locate({self.part})"
        if self.kind in ("pickup", "putdown"):
            return f"{self.kind}({self.part}, {show(self.grasp)}, {self.pos})"
        if self.kind == "fixture":
            return f"fixture({self.part}, {self.fixture}, {self.pos}, {self.fpos})"
        if self.kind == "unfixture":
            return f"unfixture({self.part}, {self.fixture})"
        return f"assemble({self.part}, {self.holder}, {show(self.grasp)})"


@dataclass
class ExecPlan:
    """The task plan as the execution planner keeps it: actions by id, variables, label sets."""

    actions: dict[str, ExecAction] = field(default_factory=dict)
    prior_to: list[tuple[str, str]] = field(default_factory=list)
    labels: dict[str, list[str]] = field(default_factory=dict)    # grasp variable -> names


def _arg(t, i):
    return t.args[i] if isinstance(t, PStruct) and len(t.args) > i else None


def _name(x) -> str | None:
    """The planning-variable name of an argument, or the constant's text."""
    if isinstance(x, PVar):
        return x.name
    if x is None:
        return None
    return text(x)


def _atom(x) -> str:
    return x if isinstance(x, str) else text(x)


def from_task_plan(plan: TaskPlan) -> ExecPlan:
    """Read the task plan's actions into ExecActions (the task plan itself is not changed)."""
    out = ExecPlan()
    for a in plan.actions:
        t = a.term
        kind = a.name
        if kind not in KINDS:
            raise ValueError(f"the execution planner does not know action '{kind}' ({a.text})")
        part = _atom(_arg(t, 0))
        ea = ExecAction(a.id, kind, part, term=a.text)
        if kind == "locate":
            ea.pos = _name(_arg(t, 1))
        elif kind in ("pickup", "putdown"):
            ea.grasp, ea.pos = _name(_arg(t, 1)), _name(_arg(t, 2))
        elif kind == "fixture":
            ea.fixture = _atom(_arg(t, 1))
            ea.pos, ea.fpos = _name(_arg(t, 3)), _name(_arg(t, 4))
            ea.grasp = _fixture_grasp_var(plan, a.id)
        elif kind == "unfixture":
            ea.fixture = _atom(_arg(t, 1))
            ea.grasp, ea.fpos = _name(_arg(t, 2)), _name(_arg(t, 3))
        elif kind == "assemble":
            ea.holder = _atom(_arg(t, 1))
            ea.grasp = _name(_arg(t, 2))
        out.actions[a.id] = ea
    out.prior_to = [tuple(p) for p in plan.prior_to]  # type: ignore[misc]
    for v in plan.variables:
        if v.values is not None and v.name.startswith("grasp"):
            out.labels[v.name] = [_atom(x) for x in v.values]
    return out


def _fixture_grasp_var(plan: TaskPlan, action_id: str) -> str | None:
    """The grasp variable of a fixture action: the one in its holding(...) precondition."""
    for pre in plan.action(action_id).preconditions:
        if isinstance(pre, PStruct) and pre.name == "holding" and len(pre.args) >= 2:
            return _name(pre.args[1])
    for link in plan.rationale:
        c = link.condition
        if link.consumer == action_id and isinstance(c, PStruct) and c.name == "holding":
            return _name(c.args[1])
    return None
