"""The lock file pins every dependency the project declares, and the install commands use it."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _name(req: str) -> str:
    return re.split(r"[\s<>=!~\[;]", req, maxsplit=1)[0].lower().replace("_", "-")


def _pins() -> dict[str, str]:
    pins = {}
    for line in (ROOT / "constraints.txt").read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            name, sep, version = line.partition("==")
            assert sep, f"constraints.txt: '{line}' is not an exact pin (name==version)"
            pins[_name(name)] = version
    return pins


def test_every_declared_dependency_is_pinned():
    meta = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    extras = meta["optional-dependencies"]
    declared = list(meta["dependencies"]) + list(extras["test"]) + list(extras["ray"])
    pins = _pins()
    missing = [r for r in declared if _name(r) not in pins]
    assert not missing, f"not pinned in constraints.txt: {missing}"


def test_the_install_commands_use_the_lock_file():
    readme = (ROOT / "README.md").read_text()
    ci = (ROOT / ".ci" / "run").read_text()
    installs = [ln for ln in readme.splitlines() + ci.splitlines() if "pip install" in ln
                and "-e " in ln]
    assert len(installs) >= 3
    assert all("-c constraints.txt" in ln for ln in installs), installs
