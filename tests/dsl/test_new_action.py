"""Adding an action is editing a .rules file: no Python changes (load, check, query)."""

from __future__ import annotations

from pathlib import Path

import pytest

from iras.dsl import RuleSemanticError, load_rules, session

ROOT = Path(__file__).resolve().parents[2]

SLIDE = """\
% slide a part across the table to a new pose in the same stable pose class
Rule:
    to satisfy the goal:
        on_table(Object, NewPos)
    generate unique identifiers for:
        ActionId, G1, G2
    retrieve the stable pose classes of the object:
        Classes
        by stable_class(Object, Classes)
    add to the constraint network the geometric constraints:
        in_pose_class(NewPos, Classes)
Template:
action id:
    ActionId
action name:
    slide(Object, Pos, NewPos)
preconditions:
    goal(G1, ActionId, [ located(Object, Pos) ], [], [])
    goal(G2, ActionId, [ gripper(closed) ], [], [ reachable(slide, Pos, NewPos) ])
add list:
    on_table(Object, NewPos)
    located(Object, NewPos)
delete list:
    on_table(Object, Pos)
    located(Object, Pos)

Prolog:
test(slide_keeps_the_part_located) :-
    adds(slide, located(_, _)).
"""


@pytest.fixture
def rules_dir(tmp_path: Path) -> Path:
    for f in (ROOT / "rules").glob("*.rules"):
        (tmp_path / f.name).write_text(f.read_text(encoding="utf-8"), encoding="utf-8")
    (tmp_path / "slide.rules").write_text(SLIDE, encoding="utf-8")
    return tmp_path


def test_slide_action_loads_checks_and_answers(rules_dir):
    rs = load_rules(rules_dir)
    assert sorted(a.name for a in rs.actions) == ["assemble", "assemble_onto", "fixture",
                                                 "locate", "pickup", "push", "putdown", "reclamp",
                                                 "slide", "unfixture"]
    assert rs.warnings == ()
    slide = rs.action("slide")
    assert [c.label for c in slide.computations] == [
        "retrieve the stable pose classes of the object"]
    assert {a.name for a in rs.achievers("on_table", 2)} == {"putdown", "slide"}
    assert [t.name for t in rs.tests] == ["slide_keeps_the_part_located"]
    e = session(rules=rs)
    sol = e.once("action(slide, slide(O, P, N)), adds(slide, on_table(O2, N2))")
    assert sol is not None
    assert e.once("precondition(slide, _, [gripper(closed)], [], [reachable(slide, _, _)])") \
        is not None
    assert e.once("action_def(slide, rule(on_table(O, N), _, _, _), template(_, slide(O, _, N),"
                  " _, _, _))") is not None
    assert e.once("action(slide, slide(a, b))") is None


def test_a_second_fixture_is_a_located_duplicate(rules_dir):
    src = (ROOT / "rules/fixture.rules").read_text(encoding="utf-8")
    (rules_dir / "fixture2.rules").write_text(src, encoding="utf-8")
    with pytest.raises(RuleSemanticError) as ei:
        load_rules(rules_dir)
    (p,) = [p for p in ei.value.problems if "duplicate" in p.message]
    assert p.path.endswith("fixture2.rules") and p.line == 23


def test_a_renamed_second_fixture_is_fine(rules_dir):
    src = (ROOT / "rules/fixture.rules").read_text(encoding="utf-8")
    src = src.replace("    fixture( Object,", "    fixture_tight( Object,")
    (rules_dir / "fixture2.rules").write_text(src, encoding="utf-8")
    rs = load_rules(rules_dir)
    assert {a.name for a in rs.achievers("fixtured", 5)} == {"fixture", "fixture_tight"}
