"""`iras demo` / `iras batch`: every option checked before any work (issue 17 item 1).

No simulation: run_demo / run_batch are replaced by functions that fail the test if called; a
refusal is one line on stderr naming the option, exit status 2, and nothing created.
"""

from __future__ import annotations

import argparse
import os

import pytest

from iras import cliargs
from iras.cli import main
from iras.execution import batch, demo
from iras.execution.faults import Nudge, Slip
from iras.kb.faults import FAULT_KINDS, fault_table, part_names, resolve_fault


@pytest.fixture
def no_work(monkeypatch):
    """Make any start of a demo or a batch fail the test."""
    def forbidden(*a, **kw):
        raise AssertionError("work started although an option was refused")
    monkeypatch.setattr(demo, "run_demo", forbidden)
    monkeypatch.setattr(batch, "run_batch", forbidden)
    monkeypatch.setattr(batch, "_run_one", forbidden)


def refused(argv, capsys, option):
    """Run `iras ARGV`; assert rc 2 and one stderr line naming `option`; return that line."""
    rc = main(argv)
    err = capsys.readouterr().err
    assert rc == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert f"argument {option}:" in lines[0] and "Traceback" not in err
    return lines[0]


# (argv, option, a piece of the message) -- each row one "Why" line of issue 17 item 1
REFUSED = [
    (["demo", "--seed", "-1"], "--seed", "0..4294967295, got -1"),
    (["demo", "--seed", "seven"], "--seed", "non-negative integer"),
    (["demo", "--seed", str(2**32)], "--seed", "got 4294967296"),
    (["demo", "--fault", "bogus"], "--fault", "unknown fault 'bogus'"),
    (["demo", "--fault", "nudge:nothing"], "--fault", "unknown part 'nothing'"),
    (["demo", "--fault", "kick:peg"], "--fault", "unknown fault kind 'kick'"),
    (["demo", "--rules", "/no/such/folder"], "--rules", "no such folder"),
    (["demo", "--goal", "peg_on_table"], "--goal", "unknown goal 'peg_on_table' (kb/goals.pl"),
    (["batch", "--goal", "peg_on_table"], "--goal", "unknown goal"),
    (["batch", "--seeds", "1-2", "--fault", "bogus"], "--fault", "unknown fault 'bogus'"),
    (["batch", "--seeds", "1-1000000000000"], "--seeds", "got 1000000000000"),
    (["batch", "--seeds", "0-10000"], "--seeds", "at most 10000 seeds in one batch (0-10000 has 10001)"),
    (["batch", "--seeds", "1-6000,7000-12000"], "--seeds", "has 11001"),
    (["batch", "--seeds", "-3"], "--seeds", "non-negative"),
    (["batch", "--seeds", "5-3"], "--seeds", "empty range"),
    (["batch", "--seeds", "1-x"], "--seeds", "got 'x'"),
    (["batch", "--seeds", ","], "--seeds", "no seeds"),
    (["batch", "--workers", "0"], "--workers", "got 0"),
    (["batch", "--workers", str(cliargs.cores() + 1)], "--workers", "the CPUs here"),
    (["batch", "--workers", "two"], "--workers", "got 'two'"),
    (["batch", "--rules", "/no/such/folder"], "--rules", "no such folder"),
    (["demo", "--planner", "astar"], "--planner", "invalid choice: 'astar'"),
    (["batch", "--planner", "astar"], "--planner", "invalid choice: 'astar'"),
]


@pytest.mark.parametrize("argv, option, piece", REFUSED, ids=[" ".join(r[0]) for r in REFUSED])
def test_a_bad_option_is_refused_in_one_line_before_any_work(argv, option, piece, capsys,
                                                               no_work, tmp_path):
    out = tmp_path / "out"
    line = refused(argv + ["--out", str(out)], capsys, option)
    assert piece in line
    assert not out.exists()          # the out folder is made only once every option is good


def test_out_that_is_a_file_is_refused_and_the_file_kept(tmp_path, capsys, no_work):
    somefile = tmp_path / "somefile"
    somefile.write_text("x\n")
    for cmd in ("demo", "batch"):
        line = refused([cmd, "--out", str(somefile)], capsys, "--out")
        assert "is a file, not a folder" in line
        assert somefile.read_text() == "x\n"
        line = refused([cmd, "--out", str(somefile / "sub")], capsys, "--out")
        assert "cannot write there" in line


def test_an_unwritable_out_folder_is_refused(tmp_path, capsys, no_work, monkeypatch):
    locked = tmp_path / "locked"
    locked.mkdir()
    real = cliargs.tempfile.NamedTemporaryFile

    def no_write(*a, dir=None, **kw):      # root may write anywhere: refuse as a mode 555 would
        if dir is not None and os.path.samefile(dir, locked):
            raise PermissionError(13, "Permission denied")
        return real(*a, dir=dir, **kw)
    monkeypatch.setattr(cliargs.tempfile, "NamedTemporaryFile", no_write)
    for cmd in ("demo", "batch"):
        line = refused([cmd, "--out", str(locked)], capsys, "--out")
        assert "cannot write there (Permission denied)" in line
        assert list(locked.iterdir()) == []


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into a mode 555 folder")
def test_a_read_only_out_folder_is_refused(tmp_path, capsys, no_work):
    locked = tmp_path / "locked"
    locked.mkdir()
    locked.chmod(0o555)
    try:
        assert "cannot write there" in refused(["demo", "--out", str(locked)], capsys, "--out")
    finally:
        locked.chmod(0o755)


def test_a_good_out_folder_is_created_and_probed_without_leaving_files(tmp_path, monkeypatch):
    seen = {}

    def fake_run_demo(seed, out, **kw):
        seen.update(seed=seed, out=out, files=sorted(out.iterdir()), **kw)
        return {"success": True, "wall_seconds": 1.0, "planning_cpu_seconds": 0.1,
                "regrasps": {}, "replans": 0}
    monkeypatch.setattr(demo, "run_demo", fake_run_demo)
    out = tmp_path / "a" / "b"
    assert main(["demo", "--seed", "0", "--out", str(out), "--fault", "nudge:peg",
                 "--goal", "peg_in_hole"]) == 0
    assert seen["out"] == out and seen["files"] == [] and seen["seed"] == 0
    assert seen["fault"] == "nudge:peg" and seen["goal"] == "peg_in_hole"


def test_argparse_exits_keep_their_status_through_the_cli(capsys):
    assert main(["batch", "--help"]) == 0
    assert "--seeds" in capsys.readouterr().out
    assert main(["demo", "--no-such-option"]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1


def test_seeds_are_counted_before_any_list_is_built():
    assert cliargs.seeds("1-3,5, 9-10") == [1, 2, 3, 5, 9, 10]
    assert cliargs.seeds("7") == [7] and cliargs.seeds("3-3,3") == [3]
    assert len(cliargs.seeds(f"1-{cliargs.MAX_SEEDS}")) == cliargs.MAX_SEEDS
    with pytest.raises(argparse.ArgumentTypeError, match="at most"):
        cliargs.seeds(f"0-{cliargs.MAX_SEED}")     # 4e9 seeds: refused by counting, at once
    with pytest.raises(argparse.ArgumentTypeError, match="comma-separated"):
        cliargs.seeds(",".join(["1"] * (cliargs.MAX_RANGE_PARTS + 1)))


def test_workers_never_exceed_the_runs(monkeypatch, tmp_path):
    """--workers 2 with one seed to run starts one process (and a single run none at all)."""
    made = []

    class FakePool:
        def __init__(self, n):
            made.append(n)

        def imap_unordered(self, fn, jobs):
            return (fake_report(job[0]) for job in jobs)

        def close(self):
            pass

        def terminate(self):
            pass

    def fake_report(seed):
        return {"seed": seed, "success": True, "regrasps": {}, "replans": 0}
    monkeypatch.setattr(batch, "_pool", lambda workers, ray: (FakePool(workers), False))
    monkeypatch.setattr(batch, "_run_one", lambda job: fake_report(job[0]))
    batch.run_batch([1, 2, 3], workers=2, progress=False)
    batch.run_batch([1, 2], workers=2, progress=False)
    batch.run_batch([4], workers=2, progress=False)           # one run: in this process
    assert made == [2, 2]


def test_ray_is_refused_up_front_when_not_installed(monkeypatch, capsys, no_work):
    monkeypatch.setattr(batch, "ray_available", lambda: False)
    assert "pip install 'iras[ray]'" in refused(["batch", "--ray", "auto"], capsys, "--ray")


# the kb's fault table: names to (kind, part); KIND:PART for any kind and part
def test_the_named_faults_come_from_the_kb_and_build_their_injectors():
    table = fault_table()
    assert set(table) >= {"nudge", "slip", "nudge_peg", "slip_peg"}    # the README's names
    for name, spec in table.items():
        (fault,) = demo.make_faults(name, 3).faults
        assert isinstance(fault, {"nudge": Nudge, "slip": Slip}[spec.kind])
        assert fault.part == spec.part
    parts = part_names()
    for kind in FAULT_KINDS:
        for part in parts:
            (fault,) = demo.make_faults(f"{kind}:{part}", 3).faults
            assert fault.part == part and resolve_fault(f"{kind}:{part}").kind == kind
    # seeded: the same seed pushes the same way
    assert demo.make_faults("nudge", 5).faults == demo.make_faults("nudge", 5).faults
    assert demo.make_faults("nudge", 5).faults != demo.make_faults("nudge", 6).faults


def test_a_fault_of_the_kb_table_is_checked_against_the_kb(tmp_path):
    import shutil

    from iras.errors import KbError
    from iras.kb import default_root

    root = tmp_path / "kb"
    shutil.copytree(default_root(), root)
    cell = root / "cell.toml"
    cell.write_text(cell.read_text() + '\n[faults.kick]\nkind = "kick"\npart = "peg"\n')
    with pytest.raises(KbError, match=r"faults.kick.kind: 'kick' is not a fault kind"):
        fault_table(root)
    cell.write_text(cell.read_text().replace('kind = "kick"\npart = "peg"',
                                             'kind = "nudge"\npart = "anvil"'))
    with pytest.raises(KbError, match=r"faults.kick.part: 'anvil' is not a kb part"):
        resolve_fault("nudge", root)


# the other subcommands' options of the same kind (argparse's usage block, then the error line)
OTHERS = [
    (["cell", "throw", "--seed", "-1"], "--seed", "got -1"),
    (["cell", "throw", "--seed", "1", "--png", "/no/such/folder/x.png"], "--png", "no folder"),
    (["plan", "peg_in_hole", "--dot", "/no/such/folder/x.dot"], "--dot", "no folder"),
    (["plan", "peg_in_hole", "--json", "--dot", "."], "--dot", "is a folder, not a file"),
]


@pytest.mark.parametrize("argv, option, piece", OTHERS, ids=[" ".join(r[0]) for r in OTHERS])
def test_other_subcommands_refuse_bad_options_before_work(argv, option, piece, capsys,
                                                          monkeypatch):
    import iras.plancli as plan_cli

    def forbidden(*a, **kw):
        raise AssertionError("work started although an option was refused")
    monkeypatch.setattr(plan_cli, "_plan", forbidden)
    monkeypatch.setattr("iras.cell.Cell", forbidden)
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert f"{option}: " in err[-1] and piece in err[-1]
    assert not any("Traceback" in ln for ln in err)


def test_run_demo_and_run_batch_check_the_fault_before_any_work(tmp_path, monkeypatch):
    from iras.errors import KbError

    def forbidden(*a, **kw):
        raise AssertionError("the cell started although the fault is unknown")
    monkeypatch.setattr("iras.cell.Cell", forbidden)
    monkeypatch.setattr(batch, "_run_one", forbidden)
    with pytest.raises(KbError, match="unknown fault 'bogus'"):
        demo.run_demo(2, tmp_path / "demo", quiet=True, fault="bogus")
    with pytest.raises(KbError, match="unknown fault 'bogus'"):
        batch.run_batch([1, 2], workers=1, out=tmp_path / "batch", options={"fault": "bogus"},
                        progress=False)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("argv, option, piece", [
    (["vision", "train", "--seed", "-1"], "--seed", "got -1"),
    (["vision", "train", "--per-class", "0"], "--per-class", "got 0"),
    (["vision", "locate", "--seed", "-5"], "--seed", "got -5"),
    (["vision", "locate", "--seed", "1", "--out", "__FILE__"], "--out", "is a file, not a folder"),
])
def test_vision_refuses_bad_options_before_the_cell_starts(argv, option, piece, capsys,
                                                           monkeypatch, tmp_path):
    def forbidden(*a, **kw):
        raise AssertionError("the cell started although an option was refused")
    monkeypatch.setattr("iras.cell.Cell", forbidden)
    somefile = tmp_path / "somefile"
    somefile.write_text("x\n")
    argv = [str(somefile) if a == "__FILE__" else a for a in argv]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert f"argument {option}: " in err[-1] and piece in err[-1]


def test_a_ray_address_where_nothing_listens_is_refused_at_once(monkeypatch, capsys, no_work):
    """ray.init on such an address waits for minutes; the CLI probes the port first."""
    import socket

    monkeypatch.setattr(batch, "ray_available", lambda: True)
    with socket.socket() as s:                 # a port that was free a moment ago
        s.bind(("127.0.0.1", 0))
        free = s.getsockname()[1]
    line = refused(["batch", "--ray", f"127.0.0.1:{free}"], capsys, "--ray")
    assert f"no Ray cluster answers at 127.0.0.1:{free}" in line
    for bad in ("nonsense", "ray://host:", "host:99999"):
        assert "expected auto, local, HOST:PORT" in refused(["batch", "--ray", bad], capsys,
                                                            "--ray")
    with socket.socket() as s:                 # something listens: the probe lets it through
        s.bind(("127.0.0.1", 0))
        s.listen()
        assert batch.ray_address_problem(f"ray://127.0.0.1:{s.getsockname()[1]}") is None
    assert batch.ray_address_problem("auto") is None and batch.ray_address_problem("local") is None


@pytest.mark.parametrize("planner", ["prm", "ompl_rrtconnect"])
def test_the_planner_option_reaches_the_run_and_its_settings(planner, monkeypatch, tmp_path):
    """--planner goes to run_demo (which hands it to the ArmPlanner) and into a batch's
    settings, so a batch folder of another planner is not resumed as this one."""
    seen = {}

    def fake_run_demo(seed, out_dir=None, **kw):
        seen.update(kw)
        return {"seed": seed, "success": True, "wall_seconds": 0.0, "planning_cpu_seconds": 0.0,
                "regrasps": {}, "replans": 0}
    monkeypatch.setattr(demo, "run_demo", fake_run_demo)
    assert main(["demo", "--seed", "1", "--planner", planner, "--out", str(tmp_path)]) == 0
    assert seen["planner"] == planner
    assert batch.run_settings(None, {"planner": planner})["planner"] == planner
    assert "planner" not in batch.run_settings(None, {})

