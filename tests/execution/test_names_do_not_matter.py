"""Action names do not matter (issue 13, item 5): the rules with every action renamed drive the
same run, primitive for primitive, as the shipped ones."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
RENAME = {"pickup": "grab", "fixture": "clamp_in", "assemble": "mate", "putdown": "set_down",
          "locate": "find", "unfixture": "release"}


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


def test_the_copy_renames_every_action(tmp_path):
    from iras.dsl.loader import load_rules

    names = {a.name for a in load_rules(renamed_rules(tmp_path / "r")).actions}
    assert names == set(RENAME.values())


@pytest.mark.parametrize("seed", [7])
def test_renamed_actions_run_the_same_primitives(tmp_path, seed):
    from iras.execution.demo import run_demo

    shipped = run_demo(seed, pictures=False, quiet=True)
    renamed = run_demo(seed, pictures=False, quiet=True, rules=renamed_rules(tmp_path / "r"))
    assert shipped["success"] and renamed["success"], (shipped["failure"], renamed["failure"])
    assert renamed["primitives"] == shipped["primitives"]
    assert len(renamed["primitives"]) > 20
    # the same actions, under their new names
    swap = lambda s: re.sub(r"^(\w+)\(", lambda m: RENAME.get(m.group(1), m.group(1)) + "(", s)
    assert renamed["actions"] == [swap(a) for a in shipped["actions"]]
