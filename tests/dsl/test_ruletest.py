"""plunit's options for rule tests (iras.dsl.ruletest): a table of tests and their outcomes."""

from __future__ import annotations

from pathlib import Path

import pytest

from iras.dsl.pytest_plugin import _load
from iras.session import pytest_iras_session

HOOK = type("Hook", (), {"pytest_iras_session": staticmethod(pytest_iras_session)})
from iras.dsl.ruletest import Runner, subgoal_positions

ROOT = Path(__file__).resolve().parents[2]

# name, source, passes?, what the message says (None: passes), the reported line
ROWS = [
    ("plain", "test(plain) :- member(a, [a]).", True, None, 1),
    ("fails", "test(fails) :-\n    atom(a),\n    atom(1),\n    true.", False,
     "subgoal 2 failed: atom(1)", 3),
    ("cond_false", "test(cond_false, true(X == 2)) :- X = 1.", False,
     "true(X==2) is false, with X = 1", 1),
    ("cond_true", "test(cond_true, true(X == 1)) :- X = 1.", True, None, 1),
    ("shorthand", "test(shorthand, X == 2) :- X = 1.", False, "true(X==2) is false", 1),
    ("throws_other", ("test(throws_other, throws(error(type_error(_, _), _))) :- "
     "atom_length(_, _)."), False, "which does not unify with error(type_error(", 1),
    ("throws_ok", ("test(throws_ok, throws(error(instantiation_error, _))) :- "
     "atom_length(_, _)."), True, None, 1),
    ("throws_none", "test(throws_none, throws(oops)) :- true.", False,
     "succeeded but should throw oops", 1),
    ("error_ok", "test(error_ok, error(instantiation_error)) :- atom_length(_, _).", True,
     None, 1),
    ("all_ok", "test(all_ok, all(X == [a, b])) :- member(X, [a, b]).", True, None, 1),
    ("all_bad", "test(all_bad, all(X == [a, c])) :- member(X, [a, b]).", False,
     "all(X == [a,c]) is false: the answers are [a,b]", 1),
    ("set_ok", "test(set_ok, set(X == [a, b])) :- member(X, [b, a, b]).", True, None, 1),
    ("fail_ok", "test(fail_ok, fail) :- atom(1).", True, None, 1),
    ("fail_bad", "test(fail_bad, fail) :- X = 1, atom(a).", False,
     "succeeded but should fail, with X = 1", 1),
    ("forall_bad", "test(forall_bad, forall(member(X, [1, 2, 3]))) :- X < 3.", False,
     "subgoal 1 failed: 3<3 (for X = 3)", 1),
    ("forall_ok", "test(forall_ok, forall(member(X, [1, 2]))) :- X < 3.", True, None, 1),
    ("unknown", "test(unknown, foo(1)) :- true.", False, "unknown test option foo(1)", 1),
    ("both", "test(both, [fail, throws(_)]) :- true.", False,
     "contradictory test options: fail and throws", 1),
    ("raised", "test(raised) :-\n    atom(a),\n    atom_length(_, _).", False,
     "subgoal 2 (atom_length(_", 3),
    ("setup", "test(setup, [setup(X = 2), true(Y == 3)]) :- Y is X + 1.", True, None, 1),
    ("condition", "test(condition, condition(fail)) :- fail.", True, None, 1),
    ("planner", "test(planner) :- plan(peg_in_hole, plan(A, _, _)), length(A, 6).", True,
     None, 1),
    ("kb", "test(kb) :- stable_pose(peg, peg_up).", True, None, 1),
]


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("ruletest")
    text = "".join(src + "\n" for _, src, *_ in ROWS)
    (tmp / "t.pl").write_text(text, encoding="utf-8")

    class Config:
        rootpath = ROOT
        hook = HOOK

    tests, make = _load(tmp / "t.pl", Config)
    runner = Runner(make())
    starts, line = {}, 1
    for name, src, *_ in ROWS:
        starts[name] = line
        line += src.count("\n") + 1
    return {t.name: runner.run(t) for t in tests}, starts


@pytest.mark.parametrize("name, src, ok, message, line", ROWS, ids=[r[0] for r in ROWS])
def test_option_table(outcomes, name, src, ok, message, line):
    got, starts = outcomes
    out = got[name]
    assert out.ok == ok, out.message
    if message is not None:
        assert message in out.message, out.message
        assert out.line == starts[name] + line - 1


def test_blocked_and_condition_skip_saying_why(outcomes):
    got, _ = outcomes
    assert got["condition"].skipped == "condition fail is false"


def test_a_choicepoint_left_warns_unless_nondet(tmp_path):
    (tmp_path / "t.pl").write_text("test(nd) :- member(_, [a, b]).\n"
                                   "test(nd_ok, nondet) :- member(_, [a, b]).\n"
                                   "test(gone, blocked(later)) :- fail.\n", encoding="utf-8")

    class Config:
        rootpath = ROOT
        hook = HOOK

    tests, make = _load(tmp_path / "t.pl", Config)
    runner = Runner(make())
    out = {t.name: runner.run(t) for t in tests}
    assert out["nd"].ok and "choicepoint" in out["nd"].warning
    assert out["nd_ok"].ok and not out["nd_ok"].warning
    assert out["gone"].skipped == "blocked: later"


@pytest.mark.parametrize("text, positions", [
    ("test(a) :- b, c.", [(1, 12), (1, 15)]),
    ("test(a) :-\n  f(x, y),\n  g('a,b', \"c,d\", 0',),\n  [1, 2] = _.",
     [(2, 3), (3, 3), (4, 3)]),
    ("test(a) :- ( b, c ; d ), % e, f\n  h.", [(1, 12), (2, 3)]),
    ("test(a, [x, y]) :- b /* , c */ , d.", [(1, 20), (1, 34)]),
])
def test_subgoal_positions(text, positions):
    assert subgoal_positions(text) == positions


def test_a_rules_file_test_plans_its_own_rule_set(tmp_path):
    src = (ROOT / "rules/examples/blocks/blocks.rules").read_text(encoding="utf-8")
    (tmp_path / "blocks.rules").write_text(
        src + "\nProlog:\ntest(sussman_in_six, true(N == 6)) :-\n"
              "    plan(sussman, plan(A, _, _)), length(A, N).\n"
              "test(wrong_length, true(N == 5)) :-\n"
              "    plan(sussman, plan(A, _, _)), length(A, N).\n", encoding="utf-8")

    class Config:
        rootpath = ROOT
        hook = HOOK

    tests, make = _load(tmp_path / "blocks.rules", Config)
    runner = Runner(make())
    out = {t.name: runner.run(t) for t in tests}
    assert out["sussman_in_six"].ok, out["sussman_in_six"].message
    assert not out["wrong_length"].ok
    assert "true(N==5) is false" in out["wrong_length"].message
    assert "N = 6" in out["wrong_length"].message
