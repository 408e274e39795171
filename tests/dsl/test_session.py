"""session(): kb facts, goals.pl and the rules in one Engine, answering questions."""

from __future__ import annotations

import pytest

from iras.dsl import session
from iras.dsl.vocabulary import ACTION_FACTS, KB_FACTS


@pytest.fixture(scope="module")
def eng():
    return session()


def count(e, goal: str) -> int:
    return sum(1 for _ in e.query(goal))


@pytest.mark.parametrize("key", sorted(KB_FACTS), ids=lambda k: f"{k[0]}/{k[1]}")
def test_every_kb_predicate_has_facts(eng, key):
    name, arity = key
    if name == "grasp":
        pytest.importorskip("iras.geometry.grasps")
    args = ", ".join(["_"] * arity)
    assert count(eng, f"{name}({args})") >= 1


@pytest.mark.parametrize("key", sorted(ACTION_FACTS), ids=lambda k: f"{k[0]}/{k[1]}")
def test_every_action_predicate_has_facts(eng, key):
    name, arity = key
    args = ", ".join(["_"] * arity)
    assert count(eng, f"{name}({args})") >= 1


# (goal, number of solutions)
ROWS = [
    ("stable_pose(peg, P)", 3),
    ("stable_pose(block, P)", 6),
    ("stable_pose(block, block_s6, f6)", 1),
    ("face(block, F, _, _)", 6),
    ("part(P)", 6),          # block, peg; twin_block, small_peg, large_peg (goal two_pegs); lid (chain3)
    ("fixture(F)", 1),
    ("fiducial(block, F, _)", 6),
    ("fixture_face(clamp, F, _, _)", 3),
    ("action(N, _)", 9),
    ("adds(fixture, _)", 3),
    ("deletes(fixture, _)", 3),
    ("precondition(fixture, _)", 2),
    ("computes(fixture, _, _, _)", 3),
    ("satisfies(N, holding(_, _, _))", 1),
    ("adds(N, holding(_, _, _))", 2),
    ("action(weld, _)", 0),
    ("stable_pose(peg, block_s1)", 0),
]


@pytest.mark.parametrize("goal,n", ROWS, ids=[r[0] for r in ROWS])
def test_questions(eng, goal, n):
    assert count(eng, goal) == n


def test_grasp_facts_are_the_geometry_grasp_set(eng):
    G = pytest.importorskip("iras.geometry.grasps")
    names = sorted(eng.query("grasp(block, G, _)"), key=lambda s: s["G"])
    assert [s["G"] for s in names] == sorted(g.name for g in G.grasps("block"))


def test_goal_agrees_with_the_kb(eng):
    from iras.kb import get_kb

    kb = get_kb()
    sol = eng.once("goal(peg_in_hole, assembled(_, gripper_held_object(I), fixtured_object(H),"
                   " mate_faces(MF), mate_transform([X, Y, Z, R, P, W]),"
                   " mate_vector([A, B, C]), fixture(F), contact_face_pairs(CF)))")
    assert sol is not None
    mate = kb.mates["peg_in_hole"]
    assert (sol["I"], sol["H"]) == (mate["inserted"], mate["holder"])
    assert [sol[k] for k in "XYZRPW"] == pytest.approx(mate["block_from_peg"])
    assert [sol[k] for k in "ABC"] == pytest.approx(mate["mate_vector"])
    pairs = [(t.args[0], t.args[1]) for t in sol["MF"]]
    assert pairs == [tuple(p) for p in mate["mate_faces"]]
    fx = kb.fixturing["block_in_clamp"]
    assert sol["F"] == fx["fixture"]
    assert [(t.args[0], t.args[1]) for t in sol["CF"]] == [tuple(p) for p in
                                                          fx["contact_face_pairs"]]


def test_session_keeps_the_ruleset(eng):
    assert min(a.name for a in eng.ruleset.actions) == "assemble"


def test_session_without_rules_or_kb():
    from iras.logic import PrologError

    e = session(rules=False, kb=False, geometry=False)
    assert e.ruleset is None
    with pytest.raises(PrologError):   # no kb: part/1 does not exist
        e.once("part(_)")


def test_load_kb_facts_into_a_plain_engine():
    from iras.kb.facts import load_kb_facts
    from iras.logic import Engine

    e = Engine()
    n = load_kb_facts(e)
    assert n > 50
    assert e.once("table_region(putdown, [X0, X1], [Y0, Y1]), X0 < X1, Y0 < Y1") is not None
    assert e.once("initial_state(peg_in_hole, S), memberchk(gripper(open), S)") is not None


def test_load_rules_from_prolog(tmp_path):
    from dsl_cases import MINI

    (tmp_path / "release.rules").write_text(MINI, encoding="utf-8")
    e = session(rules=False, geometry=False)
    assert e.once(f"load_rules('{tmp_path}')") is not None
    assert e.once("action(release, release(_)), adds(release, gripper(open))") is not None
