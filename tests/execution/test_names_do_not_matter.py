"""Names do not matter (issue 13, item 5): the rules with every action renamed, or with the
Template variables renamed, drive the same run, primitive for primitive, as the shipped ones.
The execution planner binds a variable by what it is (its kind and the fluent it fills), and
each primitive takes the values of the variables its call names."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
RENAME = {"pickup": "grab", "fixture": "clamp_in", "assemble": "mate", "putdown": "set_down",
          "locate": "find", "unfixture": "release", "push": "shove",
          "assemble_onto": "mate_onto", "reclamp": "square_up"}


def renamed_rules(dst: Path) -> Path:
    """Copy rules/ to dst with every action renamed (its action name and uncertainty kind)."""
    shutil.copytree(ROOT / "rules", dst, ignore=shutil.ignore_patterns("examples"))
    for path in dst.glob("*.rules"):
        text = path.read_text(encoding="utf-8")
        for old, new in RENAME.items():
            text = re.sub(rf"(action name:\s*){old}\(", rf"\g<1>{new}(", text)
            text = text.replace(f"uncertainty-check({old},", f"uncertainty-check({new},")
        path.write_text(text, encoding="utf-8")
    return dst


# Template variables, renamed in every .rules file of the copy (whole words, case-sensitive)
VARIABLES = {"Grasp": "Hold", "Pos": "Where", "Object": "Thing", "FPos": "Clamped",
             "Holder": "Base", "Inserted": "Moved", "MateVector": "Along", "MateTm": "Rel",
             "Fixture": "Vise"}


def renamed_variables(dst: Path) -> Path:
    """Copy rules/ to dst with the Template variables renamed."""
    shutil.copytree(ROOT / "rules", dst, ignore=shutil.ignore_patterns("examples"))
    for path in dst.glob("*.rules"):
        text = path.read_text(encoding="utf-8")
        for old, new in VARIABLES.items():
            text = re.sub(rf"(?<![A-Za-z0-9_]){old}(?![A-Za-z0-9_])", new, text)
        path.write_text(text, encoding="utf-8")
    return dst


@pytest.fixture(scope="module")
def shipped():
    from iras.execution.demo import run_demo

    return run_demo(7, pictures=False, quiet=True)


def test_the_copy_renames_every_action(tmp_path):
    from iras.dsl.loader import load_rules

    names = {a.name for a in load_rules(renamed_rules(tmp_path / "r")).actions}
    assert names == set(RENAME.values())


def test_the_copy_renames_the_variables(tmp_path):
    from iras.dsl.loader import load_rules

    rs = load_rules(renamed_variables(tmp_path / "r"))
    pick = next(a for a in rs.actions if "Hold" in a.varnames and "Where" in a.varnames
                and not any(n in a.varnames for n in VARIABLES))
    assert pick.execution


def test_renamed_actions_run_the_same_primitives(tmp_path, shipped):
    from iras.execution.demo import run_demo

    renamed = run_demo(7, pictures=False, quiet=True, rules=renamed_rules(tmp_path / "r"))
    assert shipped["success"] and renamed["success"], (shipped["failure"], renamed["failure"])
    assert renamed["primitives"] == shipped["primitives"]
    assert len(renamed["primitives"]) > 20
    # the same actions, under their new names
    swap = lambda s: re.sub(r"^(\w+)\(", lambda m: RENAME.get(m.group(1), m.group(1)) + "(", s)
    assert renamed["actions"] == [swap(a) for a in shipped["actions"]]


def test_renamed_variables_run_the_same_primitives(tmp_path, shipped):
    """Grasp -> Hold, Pos -> Where, ...: the same run, each primitive given the values of the
    variables its call names under their new names."""
    from iras.execution.demo import run_demo

    renamed = run_demo(7, pictures=False, quiet=True, rules=renamed_variables(tmp_path / "r"))
    assert renamed["success"], renamed["failure"]
    back = {new: old for old, new in VARIABLES.items()}
    unname = lambda p: re.sub(r"[A-Za-z_]\w*", lambda m: back.get(m.group(0), m.group(0)), p)
    assert any("Hold" in p for p in renamed["primitives"])
    assert [unname(p) for p in renamed["primitives"]] == shipped["primitives"]
    # the planning variables are named after the Template's (pos_2 is where_2 now)
    stems = {f"{new.lower()}_": f"{old.lower()}_" for old, new in VARIABLES.items()}
    restem = lambda s: re.sub(r"\b([a-z]+_)(?=\d)", lambda m: stems.get(m.group(1), m.group(1)), s)
    assert [restem(a) for a in renamed["actions"]] == shipped["actions"]
