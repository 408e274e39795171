"""Explanations name the printed actions: every id in --why, --json and --dot is a plan id."""

import json
import re

import pytest

from iras.planning.api import plan_example
from iras.plancli import main
from iras.planning.examples import example_rules
from iras.planning.explain import orderings_json, resolution, to_dot, why
from iras.planning.plan import Ordering
from iras.planning.pterm import text

EXAMPLES = [("blocks", "sussman"), ("assembly", "clamp2")]


@pytest.fixture(scope="module", params=EXAMPLES, ids=[g for _, g in EXAMPLES])
def plan(request):
    rules, goal = request.param
    return plan_example(example_rules(rules), goal)


def test_each_clobberer_deletes_the_clobbered_condition(plan):
    resolved = [o for o in orderings_json(plan) if "clobberer" in o]
    assert resolved, "these plans need threat resolutions"
    texts = {r.producer + r.consumer + text(r.condition) for r in plan.rationale}
    for o in resolved:
        clobberer, link = plan.action(o["clobberer"]), o["link"]
        assert link["condition"] in {text(d) for d in clobberer.deletes}, o["reason"]
        # the protected link is one of the plan's causal links
        assert link["producer"] + link["consumer"] + link["condition"] in texts, o["reason"]
        if o["kind"] == "promotion":          # consumer before the clobberer
            assert (o["before"], o["after"]) == (link["consumer"], o["clobberer"])
        elif o["kind"] == "demotion":         # clobberer before the producer
            assert (o["before"], o["after"]) == (o["clobberer"], link["producer"])


def test_every_id_in_why_is_a_printed_id(plan):
    ids = {a.id for a in plan.actions} | {"init", "goal"}
    words = set(re.findall(r"\ba\d+\b", why(plan)))
    assert words <= ids
    dot = to_dot(plan)
    assert set(re.findall(r'"(a\d+)"', dot)) <= ids


def test_arc_sources_name_the_posting_action(peg_plan):
    plan = peg_plan
    goal_ids = {r.goal_id: r.consumer for r in plan.rationale}
    ids = {a.id for a in plan.actions}
    assert plan.arcs
    for c in plan.arcs:
        aid = c.source if c.source in ids else goal_ids[c.source]
        # the arc constrains a planning variable of the action that posted it
        assert set(c.variables) & set(re.findall(r"\w+", plan.action(aid).text)), (c, aid)


@pytest.mark.parametrize("reason, fields", [
    ("promotion: a3 clobbers on(a, b) (link init -> a2)",
     {"kind": "promotion", "clobberer": "a3",
      "link": {"producer": "init", "condition": "on(a, b)", "consumer": "a2"}}),
    ("white knight: a4 clobbers clear(x) (link a1 -> a6)",
     {"kind": "white knight", "clobberer": "a4",
      "link": {"producer": "a1", "condition": "clear(x)", "consumer": "a6"}}),
    ("causal link", {"kind": "causal link"}),
    ("", {"kind": "unknown"}),
])
def test_resolution_fields(reason, fields):
    assert resolution(Ordering("a1", "a2", reason)) == fields


def test_cli_json_has_structured_orderings(capsys):
    assert main(["clamp2", "--rules", "rules/examples/assembly/assembly.rules", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    kinds = {o["kind"] for o in d["orderings"]}
    assert {"causal link", "promotion"} <= kinds
    ids = {a["id"] for a in d["actions"]} | {"init", "goal"}
    for o in d["orderings"]:
        if "clobberer" in o:
            assert {o["clobberer"], o["link"]["producer"], o["link"]["consumer"]} <= ids
