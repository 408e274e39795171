"""PDDL in and out: the parser's located errors, the translation's fragment, plans, export."""

from __future__ import annotations

from pathlib import Path

import pytest

from iras.pddl.api import import_pddl, ipc_text, plan_pddl, simulate, steps_of
from iras.pddl.parser import PddlError, read_domain, read_problem, read_text

ROOT = Path(__file__).resolve().parents[2]
BENCH = ROOT / "bench" / "pddl"

BW = (BENCH / "blocksworld" / "domain.pddl").read_text(encoding="utf-8")
SUSSMAN = """(define (problem sussman) (:domain blocksworld)
  (:objects a b c - block)
  (:init (clear c) (clear b) (ontable a) (ontable b) (on c a) (handempty))
  (:goal (and (on a b) (on b c))))
"""


def files(tmp_path: Path, domain: str, problem: str) -> tuple[Path, Path]:
    d, p = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
    d.write_text(domain, encoding="utf-8")
    p.write_text(problem, encoding="utf-8")
    return d, p


ERRORS = [
    # text, line, column, what the message says
    ("(define (domain d)\n  (:action a :parameters (?x)\n", 2, 3, "unexpected end of file"),
    ("(define (domain d) (:requirements :strips :fluents))", 1, 43,
     "requirement :fluents is not supported"),
    ("(define (domain d)\n  (:predicates (p ?x) #))", 2, 23, "unexpected character '#'"),
    ("(define (domain d) (:action a :effect (and (p) (q)) :precondition (p)))", 1, 53,
     "unexpected ':precondition'"),
    ("(define (problem p) (:domain d) (:init (p ?x)))", 1, 43, "unexpected '?x'"),
    ("(define (domain d) (:action a :precondition (not (and (p) (q))) :effect (p)))", 1, 50,
     "negated conjunction"),
]


@pytest.mark.parametrize("text, line, column, message", ERRORS)
def test_errors_are_located_with_a_caret(text, line, column, message):
    with pytest.raises(PddlError) as e:
        read_text(text, "x.pddl")
    err = e.value
    assert message in err.message
    assert (err.path, err.line, err.column) == ("x.pddl", line, column)
    shown = str(err).splitlines()
    assert shown[0].startswith(f"x.pddl:{line}:{column}: error:") and shown[-1].strip() == "^"


def test_a_problem_is_not_a_domain(tmp_path):
    _, p = files(tmp_path, BW, SUSSMAN)
    with pytest.raises(PddlError, match="not a PDDL domain file"):
        read_domain(p)
    assert read_problem(p).name == "sussman"


def test_sussman_from_pddl_is_planned_and_valid(tmp_path):
    d, p = files(tmp_path, BW, SUSSMAN)
    plan, names = plan_pddl(d, p)
    text = ipc_text(plan, names)
    assert text.splitlines()[0] == "(unstack c a)" and text.endswith("; cost = 6 (unit cost)\n")
    imp = import_pddl(d, p)
    assert simulate(imp.domain, imp.problem, steps_of(plan, names)) is None


FRAGMENT = """(define (domain frag)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types place thing - object robot - thing)
  (:constants home - place)
  (:predicates (at ?r - robot ?p - place) (visited ?p - place) (road ?a ?b - place))
  (:action go
    :parameters (?r - robot ?from ?to - place)
    :precondition (and (at ?r ?from) (road ?from ?to) (not (= ?from ?to))
                       (not (visited ?to)))
    :effect (and (at ?r ?to) (visited ?to) (not (at ?r ?from)))))
"""

FRAG_ROWS = [
    # init, goal, plan length (None: no plan)
    ("(at r1 home) (road home a) (road a b)", "(at r1 b)", 2),
    # the only road to b is a loop at a: (not (= ?from ?to)) refuses it
    ("(at r1 home) (road home a) (road a a)", "(visited a)", 1),
    # b already visited: (not (visited ?to)) forbids going there
    ("(at r1 home) (road home b) (visited b)", "(at r1 b)", None),
    # a negative goal: leave home
    ("(at r1 home) (road home a)", "(not (at r1 home))", 1),
]


@pytest.mark.parametrize("init, goal, length", FRAG_ROWS)
def test_typing_negative_preconditions_and_equality(tmp_path, init, goal, length):
    from iras.planning.errors import PlanningError
    from iras.planning.planner import Limits

    prob = (f"(define (problem t) (:domain frag) (:objects a b - place r1 - robot)\n"
            f"  (:init {init}) (:goal (and {goal})))")
    d, p = files(tmp_path, FRAGMENT, prob)
    if length is None:
        with pytest.raises(PlanningError):
            plan_pddl(d, p, Limits(max_seconds=10))
        return
    plan, names = plan_pddl(d, p, Limits(max_seconds=10))
    assert len(plan.actions) == length
    imp = import_pddl(d, p)
    assert simulate(imp.domain, imp.problem, steps_of(plan, names)) is None


@pytest.mark.parametrize("family, n", [("blocksworld", 4), ("gripper", 2), ("gripper", 3),
                                       ("chain", 3)])
def test_bench_files_plan_validly(family, n):
    d, p = BENCH / family / "domain.pddl", BENCH / family / f"p{n:02d}.pddl"
    plan, names = plan_pddl(d, p)
    imp = import_pddl(d, p)
    assert simulate(imp.domain, imp.problem, steps_of(plan, names)) is None


def test_simulate_catches_a_bad_plan(tmp_path):
    d, p = files(tmp_path, BW, SUSSMAN)
    imp = import_pddl(d, p)
    bad = [("pick-up", "a")]
    assert "(clear a) does not hold" in simulate(imp.domain, imp.problem, bad)


def test_cli_plan_pddl_ipc_and_errors(tmp_path, capsys):
    from iras.plancli import main

    d, p = files(tmp_path, BW, SUSSMAN)
    assert main(["--pddl", str(d), str(p), "--ipc"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert len(out) == 7 and out[-1] == "; cost = 6 (unit cost)"
    assert main(["sussman", "--pddl", str(d), str(p)]) == 2
    assert "not both" in capsys.readouterr().err
    assert main(["--ipc", "sussman"]) == 2
    d.write_text("(define (domain blocksworld)\n  (:predicates (p)", encoding="utf-8")
    assert main(["--pddl", str(d), str(p)]) == 2
    err = capsys.readouterr().err
    assert f"{d}:2:3: error: unexpected end of file" in err and "Traceback" not in err


def test_import_writes_a_rule_set_that_plans(tmp_path, capsys):
    from iras.pddl.cli import main as pddl_main
    from iras.plancli import main as plan_main

    d, p = files(tmp_path, BW, SUSSMAN)
    out = tmp_path / "out"
    assert pddl_main(["import", str(d), str(p), "-o", str(out)]) == 0
    assert sorted(f.name for f in out.iterdir()) == ["blocksworld.rules", "sussman.rules"]
    capsys.readouterr()
    assert plan_main(["sussman", "--rules", str(out)]) == 0
    assert "Task plan for sussman: 6 actions" in capsys.readouterr().out


def test_export_round_trips_through_pddl(tmp_path):
    from iras.pddl.cli import main as pddl_main

    assert pddl_main(["export", "--rules", str(ROOT / "rules/examples/blocks"), "--goal",
                      "sussman", "-o", str(tmp_path)]) == 0
    dom = (tmp_path / "domain.pddl").read_text(encoding="utf-8")
    assert "Left out: compute steps, geometric and kinematic constraints" in dom
    plan, names = plan_pddl(tmp_path / "domain.pddl", tmp_path / "problem.pddl")
    imp = import_pddl(tmp_path / "domain.pddl", tmp_path / "problem.pddl")
    assert len(plan.actions) == 6
    assert simulate(imp.domain, imp.problem, steps_of(plan, names)) is None


def test_export_of_the_shipped_rules_is_a_domain_that_reads(tmp_path):
    from iras.pddl.cli import main as pddl_main

    assert pddl_main(["export", "-o", str(tmp_path)]) == 0
    d = read_domain(tmp_path / "domain.pddl")
    assert {a.name for a in d.actions} >= {"pickup", "fixture", "assemble", "locate"}
    assert pddl_main(["export", "--goal", "peg_in_hole", "-o", str(tmp_path)]) == 2


def test_fuzzed_files_read_or_fail_located():
    """300 seeded mutations (deleted, doubled, swapped characters, truncation) of the bench
    files: each reads, or raises a located PddlError; never another exception."""
    import random

    rng = random.Random(16)
    texts = [f.read_text(encoding="utf-8") for f in sorted(BENCH.glob("*/*.pddl"))[:12]]
    for _ in range(300):
        t = rng.choice(texts)
        i = rng.randrange(len(t))
        kind = rng.randrange(4)
        if kind == 0:
            t = t[:i] + t[i + 1:]
        elif kind == 1:
            t = t[:i] + t[i] * 2 + t[i:]
        elif kind == 2:
            t = t[:i]
        else:
            t = t[:i] + rng.choice("()?-:;#x \n") + t[i:]
        try:
            read_text(t, "f.pddl")
        except PddlError as e:
            assert e.path == "f.pddl" and e.line is not None and e.line >= 1, str(e)
