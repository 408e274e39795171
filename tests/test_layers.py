"""Dependencies point one way: the import graph of iras/, read with ast (nothing is imported).

Vision sits below execution: it receives images and camera poses and never imports
iras.execution (issue 12); the cell (the simulated world) imports neither. Only iras/cell
imports pybullet, only iras/vision imports cv2.
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "iras"


def imports(path: Path) -> list[tuple[int, str]]:
    """Return (line, module) for every import in a file, function-level ones included."""
    tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.append((node.lineno, node.module))
            out += [(node.lineno, f"{node.module}.{a.name}") for a in node.names]
    return out


def offenders(folder: str, forbidden: str) -> list[str]:
    """Return 'file:line: module' for every import of `forbidden` (or below) under `folder`."""
    out = []
    for path in sorted((ROOT / folder).rglob("*.py")):
        for line, mod in imports(path):
            if mod == forbidden or mod.startswith(forbidden + "."):
                out.append(f"{path.relative_to(ROOT)}:{line}: {mod}")
    return sorted(set(out))


# (folder, module it must not import)
RULES = [
    ("iras/vision", "iras.execution"),
    ("iras/vision", "pybullet"),
    ("iras/cell", "iras.execution"),
    ("iras/cell", "iras.vision"),
    ("iras/geometry", "iras.execution"),
    ("iras/geometry", "pybullet"),
    ("iras/logic", "iras.execution"),
    ("iras/motion", "pybullet"),
    ("iras/motion", "iras.cell"),
    ("iras/motion", "iras.execution"),
    ("iras/motion", "iras.vision"),
    ("iras/dsl", "iras.execution"),       # the primitives' signatures are the vocabulary's
    ("iras/kb", "iras.cell"),             # `iras kb build` drives the cell from iras/derive
    ("iras/kb", "iras.vision"),
    ("iras/kb", "iras.geometry"),         # the grasp facts are the geometry's (a session adds them)
    ("iras/planning", "iras.pddl"),       # PDDL is read above the planner (iras/plancli.py)
]


@pytest.mark.parametrize("folder, forbidden", RULES)
def test_no_upward_import(folder, forbidden):
    bad = offenders(folder, forbidden)
    assert not bad, f"{folder} imports {forbidden}:\n" + "\n".join(bad)


def test_only_the_cell_imports_pybullet_and_only_vision_cv2():
    for mod, home in (("pybullet", "iras/cell"), ("cv2", "iras/vision")):
        bad = [o for o in offenders("iras", mod) if not o.startswith(home)]
        assert not bad, f"{mod} outside {home}:\n" + "\n".join(bad)


def test_the_check_sees_an_upward_import(tmp_path, monkeypatch):
    # error row: a file that imports execution from inside a function is found
    pkg = tmp_path / "iras" / "vision"
    pkg.mkdir(parents=True)
    (pkg / "bad.py").write_text("def f():\n    from iras.execution.steps import MoveHome\n",
                                encoding="utf-8")
    monkeypatch.setattr(sys.modules[__name__], "ROOT", tmp_path)
    assert offenders("iras/vision", "iras.execution") == [
        "iras/vision/bad.py:2: iras.execution.steps",
        "iras/vision/bad.py:2: iras.execution.steps.MoveHome"]
