"""The engine's compiled core (iras.logic.core): which build runs, and the pure-Python fallback."""

from __future__ import annotations

import importlib.machinery
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from iras.logic import core

REPO = Path(__file__).resolve().parents[2]

PROBE = (
    "import iras.logic as l, iras.logic.machine as m\n"
    "e = l.Engine()\n"
    "e.consult_text('app([],L,L). app([H|T],L,[H|R]) :- app(T,L,R).')\n"
    "n = sum(1 for _ in e.query('app(X, Y, [1,2,3])'))\n"
    "print(l.compiled(), m.__file__.endswith('.py'), n, l.core.describe())\n"
)


def probe(**env_extra) -> list[str]:
    env = {k: v for k, v in os.environ.items() if k != "IRAS_PURE"}
    env.update(env_extra)
    env["PYTHONPATH"] = str(REPO) + os.pathsep + env.get("PYTHONPATH", "")
    out = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True,
                         env=env, timeout=120, check=True)
    return out.stdout.split(maxsplit=3)


def test_the_fallback_imports_and_runs_as_python():
    compiled, from_source, n, line = probe(IRAS_PURE="1")
    assert (compiled, from_source, n) == ("False", "True", "4")
    assert line.strip() == "engine core: pure Python (IRAS_PURE)"


def test_a_fresh_build_runs_compiled():
    """Where setup.py built the core (CI sets IRAS_REQUIRE_COMPILED=1), it is the one in use."""
    built = all(core.extension_file(n) is not None for n in core.CORE)
    if not built and not os.environ.get("IRAS_REQUIRE_COMPILED"):
        pytest.skip("the compiled core is not built here (pip install -e . builds it)")
    compiled, from_source, n, line = probe()
    assert (compiled, from_source, n) == ("True", "False", "4"), line


def fake_build(folder: Path, name: str = "machine") -> None:
    (folder / f"{name}.py").write_text("X = 1\n")
    (folder / f"{name}.pxd").write_text("cdef object X\n")
    ext = importlib.machinery.EXTENSION_SUFFIXES[0]
    (folder / f"{name}{ext}").write_bytes(b"")


@pytest.mark.parametrize("case, expected", [
    ("fresh", "compiled"),
    ("edited .py", "stale build"),
    ("edited .pxd", "stale build"),
    ("edited cimported .pxd", "stale build"),      # hotpath.pxd's inline body is in machine's C
    ("no stamp", "stale build"),
    ("no extension", "not built"),
    ("IRAS_PURE", "IRAS_PURE"),
])
def test_status_rows(tmp_path, monkeypatch, case, expected):
    monkeypatch.delenv("IRAS_PURE", raising=False)
    fake_build(tmp_path)
    if case != "no stamp":
        (tmp_path / "core_stamp.json").write_text(
            json.dumps({"machine": core.source_hash("machine", tmp_path)}))
    if case == "edited .py":
        (tmp_path / "machine.py").write_text("X = 2\n")
    elif case == "edited .pxd":
        (tmp_path / "machine.pxd").write_text("cdef int X\n")
    elif case == "edited cimported .pxd":
        (tmp_path / "hotpath.pxd").write_text("cdef inline int Y()\n")
    elif case == "no extension":
        for p in tmp_path.glob("machine.*"):
            if p.suffix not in (".py", ".pxd"):
                p.unlink()
    elif case == "IRAS_PURE":
        monkeypatch.setenv("IRAS_PURE", "1")
    assert core.status_of("machine", tmp_path) == expected


def test_a_broken_stamp_reads_as_no_stamp(tmp_path):
    (tmp_path / "core_stamp.json").write_text("{not json")
    assert core.read_stamp(tmp_path / "core_stamp.json") == {}
    assert core.read_stamp(tmp_path / "missing.json") == {}


def test_setup_builds_the_modules_core_lists():
    setup_py = load_setup()
    assert tuple(setup_py.CORE) == core.CORE
    assert setup_py.source_hash("machine") == core.source_hash("machine")
    for name in core.CORE:
        assert (core.HERE / f"{name.replace('.', '/')}.py").exists(), name


def load_setup():
    """setup.py as a module (it runs setup() only as __main__)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("iras_setup_py", REPO / "setup.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize("fails, stamped", [(None, True), ("iras.logic.machine", False),
                                            ("all", False)])
def test_the_stamp_is_written_only_when_every_extension_built(tmp_path, monkeypatch, fails,
                                                              stamped):
    """A module that fails to compile keeps its old extension file: with no stamp left that
    file is refused (stale build), as test_status_rows' "no stamp" row shows."""
    from setuptools import Distribution, Extension
    from setuptools.command.build_ext import build_ext

    setup_py = load_setup()
    stamp = tmp_path / "core_stamp.json"
    stamp.write_text(json.dumps({"machine": "old", "terms": "old"}))  # the previous build's
    monkeypatch.setattr(setup_py, "STAMP", stamp)
    monkeypatch.setattr(setup_py, "HASHES", {"machine": "m1", "terms": "t1"})
    exts = [Extension(f"iras.logic.{n}", [f"{n}.c"]) for n in ("terms", "machine")]

    def fake_build(cmd, ext):
        if fails in (ext.name, "all"):
            raise OSError("the compiler failed")

    monkeypatch.setattr(build_ext, "build_extension", fake_build)
    if fails == "all":
        monkeypatch.setattr(build_ext, "run", lambda cmd: (_ for _ in ()).throw(OSError("cc")))
    else:
        monkeypatch.setattr(build_ext, "run",
                            lambda cmd: [cmd.build_extension(e) for e in cmd.extensions])
    cmd = setup_py.OptionalBuildExt(Distribution({"ext_modules": exts}))
    cmd.inplace = 1
    cmd.ensure_finalized()
    cmd.run()
    if stamped:
        assert json.loads(stamp.read_text()) == {"terms": "t1", "machine": "m1"}
    else:
        assert not stamp.exists()
