"""Property: every plan the planner returns is valid in every linearisation (soundness).

Random blocks-world problems with three or four blocks; the planner may give up within its
limits (it is not asserted complete), but whatever it returns must pass the validator.
"""

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from iras.logic.terms import Struct, mklist
from iras.planning.api import plan_problem
from iras.planning.errors import PlanningError
from iras.planning.examples import example_rules
from iras.planning.planner import Limits, Problem
from iras.planning.validate import validate


def S(name, *args):
    return Struct(name, tuple(args))


@st.composite
def towers(draw, blocks):
    order = draw(st.permutations(blocks))
    cuts = draw(st.lists(st.booleans(), min_size=len(blocks) - 1, max_size=len(blocks) - 1))
    out, cur = [], [order[0]]
    for b, cut in zip(order[1:], cuts):
        if cut:
            out.append(cur)
            cur = [b]
        else:
            cur.append(b)
    out.append(cur)
    return out


def facts(ts):
    out = []
    for t in ts:
        out.append(S("ontable", t[0]))
        out += [S("on", t[i + 1], t[i]) for i in range(len(t) - 1)]
        out.append(S("clear", t[-1]))
    return out


@settings(max_examples=25, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_returned_plans_are_valid(data):
    blocks = ["a", "b", "c", "d"][:data.draw(st.sampled_from([3, 4]))]
    init = tuple(facts(data.draw(towers(blocks)))) + ("handempty",)
    goal = tuple(f for f in facts(data.draw(towers(blocks))) if f.name == "on")
    if not goal:
        return
    problem = Problem("random", goal, init, mklist(goal))
    try:
        plan = plan_problem(example_rules("blocks"), problem, None,
                            Limits(max_nodes=1500, max_seconds=10))
    except PlanningError as exc:
        assert "limit" in str(exc)
        return
    v = validate(plan)
    assert v.ok, v.reason
