"""A primitive takes the values of the action variables its call names, of the kinds it declares
(issue 13): a swapped call fails `iras check` and, run anyway, the step."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from iras.execution.primitives import PARAMS, PRIMITIVES, bind_args
from iras.execution.steps import Call, GraspValue, Value

ROOT = Path(__file__).resolve().parents[2]
G = GraspValue("part_a", "g1", np.eye(4), 0.03)
P = np.eye(4)
BOUND = {"Hold": Value("grasp", G), "Where": Value("pose", P), "Thing": Value("part", "part_a")}
OWN = {"grasp": Value("grasp", G), "pose": Value("pose", P)}

# (call, values or the error's words)
BIND = [
    (Call("move_above", ("Hold", "Where")), (G, P)),
    (Call("look", ("Thing",)), ("part_a",)),
    (Call("move_above", ("Where", "Hold")), "argument 1 of move_above is a grasp, but Where is a pose"),
    (Call("descend", ("Hold", "Thing")), "argument 2 of descend is a pose, but Thing is a part"),
    (Call("lower", ("Elsewhere",)), "Elsewhere is not bound by the action"),
    (Call("move_above"), (G, P)),                 # no arguments: the step's own values by kind
    (Call("release"), ()),
]


@pytest.mark.parametrize("call, want", BIND, ids=[c.text for c, _ in BIND])
def test_a_call_takes_the_values_of_the_variables_it_names(call, want):
    values, why = bind_args(call, PARAMS[call.name], BOUND, OWN)
    if isinstance(want, str):
        assert values == () and why is not None and want in why
    else:
        assert why is None and len(values) == len(want)
        assert all(v is w for v, w in zip(values, want, strict=True))


def test_every_declared_primitive_is_registered_with_that_arity():
    for name, kinds in PARAMS.items():
        assert PRIMITIVES[name].arity == len(kinds), name


def _copy(tmp_path: Path) -> Path:
    dst = tmp_path / "rules"
    shutil.copytree(ROOT / "rules", dst, ignore=shutil.ignore_patterns("examples"))
    return dst


def swapped(tmp_path: Path) -> Path:
    """rules/ with pickup's move_above(Grasp, Pos) written move_above(Pos, Grasp)."""
    dst = _copy(tmp_path)
    for path in dst.glob("*.rules"):
        text = path.read_text(encoding="utf-8")
        if "move_above(Grasp, Pos)" in text:
            path.write_text(text.replace("move_above(Grasp, Pos)", "move_above(Pos, Grasp)"),
                            encoding="utf-8")
            return dst
    raise AssertionError("no move_above(Grasp, Pos) in rules/")


def test_iras_check_rejects_swapped_arguments(tmp_path):
    from iras.dsl.check import check_path

    problems, _ = check_path(swapped(tmp_path))
    errors = [p for p in problems if p.severity == "error"]
    assert [p.message for p in errors] == [
        "execution: argument 1 of move_above is a grasp, but Pos is a pose",
        "execution: argument 2 of move_above is a pose, but Grasp is a grasp"]
    first = errors[0]
    assert first.source_line[first.column - 1:].startswith("Pos, Grasp)")


def test_the_shipped_rules_give_every_primitive_argument_its_kind():
    from iras.dsl.check import check_primitive_args
    from iras.dsl.loader import load_rules

    assert check_primitive_args(load_rules(ROOT / "rules")) == []


def test_a_variable_of_no_known_kind_is_a_warning(tmp_path):
    from iras.dsl.check import check_primitive_args
    from iras.dsl.loader import load_rules

    dst = _copy(tmp_path)
    shutil.copy(ROOT / "tests/execution/present/present.rules", dst)
    probs = check_primitive_args(load_rules(dst))
    assert probs and {p.severity for p in probs} == {"warning"}
    assert all("View no kind" in p.message for p in probs)


def test_a_swapped_call_run_anyway_fails_its_step_visibly(tmp_path):
    from iras.execution.demo import run_demo

    out = run_demo(7, pictures=False, quiet=True, rules=swapped(tmp_path))
    assert not out["success"]
    assert "bad_argument: move_above(Pos, Grasp): argument 1 of move_above is a grasp, but " \
           "Pos is a pose" in out["failure"]
