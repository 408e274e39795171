"""Syntax errors: located (line, column), saying what was found and what was expected."""

from __future__ import annotations

import pytest
from dsl_cases import MINI

from iras.dsl import RuleSyntaxError, load_rules


def edit(line_no: int, new: str) -> str:
    lines = MINI.splitlines()
    lines[line_no - 1] = new
    return "\n".join(lines) + "\n"


# (source, line, column, text the first message must contain)
ROWS = [
    (edit(2, "    to satisfy the gaol:"), 2, 5,
     "'to satisfy the gaol:' is not a section header; did you mean 'to satisfy the goal:'?"),
    (edit(1, "Rules:"), 1, 1, "'Rules:' is not a section header; did you mean 'Rule:'?"),
    (edit(3, "        gripper(open"), 4, 5, "expected ')'"),
    (edit(3, "        gripper(open]"), 3, 21, "unexpected ']', expected ')'"),
    (edit(12, "    goal(G1, ActionId, [holding(Object, Grasp, Location), [], [])"), 12, 65,
     "unexpected ')', expected ']'"),
    (edit(6, "Templat:"), 6, 1, "did you mean 'Template:'?"),
    (edit(13, "add lst:"), 13, 1, "did you mean 'add list:'?"),
    (edit(8, "    ActionId."), 8, 13, "unexpected '.'"),
    (edit(10, "    release(Object) foo"), 10, 21, "operator expected"),
    (edit(5, "        ActionId, G1,"), 6, 1, "expected"),
    (edit(3, "        gripper('open)"), 3, 17, "'"),
    ("foo(X) :- bar(X)\n" + MINI, 2, 1, "expected"),
    ("Rule:\n    to satisfy the goal:\n        g\n", 4, 1, ("expected 'generate unique "
     "identifiers for:'")),
    ("Prolog:\nfoo(X) :- bar(X.\n", 2, 16, "expected"),
    ("Prolog:\nfoo(X) :- X = 'abc.\n", 2, 15, ""),
]


@pytest.mark.parametrize("src,line,col,msg", ROWS, ids=[str(i) for i in range(len(ROWS))])
def test_syntax_error_is_located(src, line, col, msg):
    with pytest.raises(RuleSyntaxError) as ei:
        load_rules(text=src, name="t.rules")
    e = ei.value
    assert (e.path, e.line, e.column) == ("t.rules", line, col), str(e)
    assert msg in e.message, str(e)
    text = str(e)
    assert text.startswith(f"t.rules:{line}:{col}: error: ")
    assert "Traceback" not in text and "lark" not in text.lower()


def test_unclosed_bracket_points_at_the_bracket_too():
    with pytest.raises(RuleSyntaxError) as ei:
        load_rules(text=edit(3, "        gripper(open"), name="t.rules")
    where = [(p.line, p.column) for p in ei.value.problems]
    assert (3, 16) in where, where
    assert "never closed" in str(ei.value)


def test_clause_without_end_points_at_the_clause():
    with pytest.raises(RuleSyntaxError) as ei:
        load_rules(text="foo(X) :- bar(X)\n" + MINI, name="t.rules")
    assert [(p.line, p.column) for p in ei.value.problems] == [(2, 1), (1, 1)]
    assert "does not end with '.'" in ei.value.problems[1].message


def test_every_bad_term_is_reported():
    src = edit(3, "        gripper(open) x").replace("    gripper(closed)", "    gripper(,)")
    with pytest.raises(RuleSyntaxError) as ei:
        load_rules(text=src, name="t.rules")
    assert [p.line for p in ei.value.problems] == [3, 16]


def test_caret_under_the_column():
    with pytest.raises(RuleSyntaxError) as ei:
        load_rules(text=edit(3, "        gripper(open]"), name="t.rules")
    lines = str(ei.value).splitlines()
    assert lines[1] == "          gripper(open]"
    assert lines[2].index("^") == lines[1].index("]")


@pytest.mark.parametrize("src", [
    MINI,
    MINI.replace("    to satisfy the goal:\n        gripper(open)",
                 "    to satisfy the goal: gripper(open)"),
    MINI.replace("\n", "\r\n"),
    MINI.replace("Template:", "% a comment\n\nTemplate:  % another\n"),
    MINI.replace("delete list:\n    gripper(closed)\n    holding(Object, Grasp, Location)\n",
                 "delete list: gripper(closed), holding(Object,\n  Grasp, Location)\n"),
    MINI.rstrip("\n"),
    "/* a block comment */\n" + MINI,
    "Prolog:\nhelper(X) :-\n    X = 'Rule:',\n    true.\n" + MINI,
    MINI + "Prolog:\ntest(t) :- true.\n",
])
def test_layout_variants_read(src):
    rs = load_rules(text=src, name="t.rules")
    assert [a.name for a in rs.actions] == ["release"]
