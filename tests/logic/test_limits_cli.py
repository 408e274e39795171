"""The command line never exhausts the machine: default limits for `iras query` and `iras
repl`, refused limit values, the stack_limit flag (resource_error(memory)), limits inside
between/3, and Ctrl-C in the REPL (a child process sent SIGINT, bounded waits)."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from iras.logic import Engine, PrologError, repl, repl_limits
from iras.logic.machine import LimitExceeded

REPO = Path(__file__).resolve().parents[2]

# (argv, one line of stderr contains) -- every refusal is one line, rc 2, before any work
REFUSED = [
    (["--timeout", "nan", "true"], "argument --timeout: seconds must be 0 (no limit) or more"),
    (["--timeout", "-1", "true"], "argument --timeout"),
    (["--timeout", "soon", "true"], "argument --timeout: expected seconds"),
    (["--limit", "0", "true"], "argument --limit: must be at least 1"),
    (["--limit", "-2", "true"], "argument --limit"),
    (["--max-inferences", "-5", "true"], "argument --max-inferences"),
    (["--max-inferences", "lots", "true"], "argument --max-inferences: expected an integer"),
    (["--stack-limit", "12Q", "true"], "argument --stack-limit"),
    (["--stack-limit", "-1", "true"], "argument --stack-limit"),
]


@pytest.mark.parametrize("argv,needle", REFUSED)
def test_bad_limit_values_refused_in_one_line(argv, needle, capsys):
    with pytest.raises(SystemExit) as exc:
        repl.query_main(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert needle in err and err.count("\n") == 1, err


@pytest.mark.parametrize("text,value", [("0", None), ("inf", None), ("2.5", 2.5)])
def test_timeout_zero_means_none(text, value):
    assert repl_limits.seconds(text) == value


@pytest.mark.parametrize("text,value", [("0", None), ("1024", 1024), ("512M", 512 << 20),
                                        ("2G", 2 << 30), ("64k", 64 << 10)])
def test_stack_limit_sizes(text, value):
    assert repl_limits.size(text) == value


def test_defaults_are_set_when_no_option_is_given():
    ap = repl_limits.Parser(prog="t")
    repl_limits.add_limit_options(ap)
    limits = repl_limits.limits_from_args(ap.parse_args([]))
    assert limits == repl_limits.Limits(repl_limits.DEFAULT_TIMEOUT,
                                        repl_limits.DEFAULT_MAX_INFERENCES,
                                        repl_limits.DEFAULT_STACK_LIMIT)
    assert limits.timeout and limits.max_inferences and limits.stack_limit == 1 << 30


def test_query_with_default_time_limit_stops_a_loop(monkeypatch, capsys):
    monkeypatch.setattr(repl_limits, "DEFAULT_TIMEOUT", 0.5)
    t = time.monotonic()
    rc = repl.query_main(["assertz((p :- p)), p"])
    assert rc == 2 and time.monotonic() - t < 10
    err = capsys.readouterr().err
    assert err == ("iras query: time limit of 0.5 s reached (raise it with --timeout SECONDS,"
                   " 0 for none)\n")


def test_query_with_default_inference_limit(monkeypatch, capsys):
    monkeypatch.setattr(repl_limits, "DEFAULT_MAX_INFERENCES", 20_000)
    assert repl.query_main(["assertz((p :- p)), p"]) == 2
    assert "inference limit of 20,000 reached" in capsys.readouterr().err


def test_query_timeout_zero_lifts_the_limit(capsys):
    assert repl.query_main(["--timeout", "0", "--max-inferences", "0", "--limit", "2",
                            "between(1, inf, X)"]) == 0
    assert capsys.readouterr().out == "X = 1\nX = 2\n"


def test_repl_reports_the_limit_in_one_line_and_goes_on():
    proc = subprocess.run([sys.executable, "-m", "iras.cli", "repl", "--bare", "--timeout", "1"],
                          input="assertz((p :- p)).\np.\nX = 1.\n", capture_output=True,
                          text=True, timeout=60, cwd=REPO, check=False)
    assert proc.returncode == 0
    assert ("Warning: p: time limit of 1 s reached (raise it with --timeout SECONDS, 0 for "
            "none)\n") in proc.stdout
    assert "X = 1." in proc.stdout.split("time limit")[1]


def test_stack_limit_flag_ends_a_growing_recursion_with_a_catchable_error():
    e = Engine()
    e.consult_text("q :- q, x. x.")
    assert e.once("current_prolog_flag(stack_limit, L)")["L"] == 1 << 30
    sol = e.once("set_prolog_flag(stack_limit, 30000000), "
                 "catch(q, error(resource_error(R), _), true)", timeout=60)
    assert sol["R"] == "memory"
    with pytest.raises(PrologError) as exc:
        e.once("set_prolog_flag(stack_limit, 30000000), q", timeout=60)
    assert "resource_error(memory)" in str(exc.value)
    # the memory is given back: the next goal runs
    assert e.once("set_prolog_flag(stack_limit, 30000000), numlist(1, 1000, L)") is not None


@pytest.mark.parametrize("value,error", [("-1", "domain_error"), ("big", "type_error")])
def test_stack_limit_flag_values(value, error):
    with pytest.raises(PrologError) as exc:
        Engine().once(f"set_prolog_flag(stack_limit, {value})")
    assert error in str(exc.value)


def test_limits_reach_the_redo_of_between():
    e = Engine()
    e.once("set_prolog_flag(stack_limit, 300000000)")  # a safety net if the timeout failed
    t = time.monotonic()
    with pytest.raises(LimitExceeded):
        e.once("findall(X, between(1, inf, X), _)", timeout=1.0)
    assert time.monotonic() - t < 5


def _wait_for(path: Path, needle: str, seconds: float) -> str:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        text = path.read_text()
        if needle in text:
            return text
        time.sleep(0.05)
    raise AssertionError(f"{needle!r} not seen in {seconds} s: {path.read_text()!r}")


@pytest.mark.parametrize("goal", ["p.", "between(1, inf, X), fail.",
                                  "forall(between(1, inf, X), atom_length(abc, _))."])
def test_ctrl_c_interrupts_the_goal_and_the_repl_goes_on(tmp_path, goal):
    out, err = tmp_path / "out", tmp_path / "err"
    with out.open("w") as fo, err.open("w") as fe:
        proc = subprocess.Popen([sys.executable, "-m", "iras.cli", "repl", "--bare",
                                 "--timeout", "0"], stdin=subprocess.PIPE, stdout=fo,
                                stderr=fe, text=True, cwd=REPO)
        try:
            proc.stdin.write(f"assertz((p :- p)).\n{goal}\n")
            proc.stdin.flush()
            _wait_for(out, "true.", 30)
            time.sleep(0.5)  # the goal is running now
            proc.send_signal(signal.SIGINT)
            _wait_for(out, "% Execution Aborted", 10)
            proc.stdin.write("X = 1.\n")
            proc.stdin.close()
            assert proc.wait(timeout=30) == 0
        finally:
            if proc.poll() is None:
                proc.kill()
                proc.wait()
    text, errors = out.read_text(), err.read_text()
    assert "X = 1." in text.split("% Execution Aborted")[1]
    assert "Exception ignored" not in errors and "Traceback" not in errors, errors


# built-ins that would make one huge term refuse it up front, within the stack_limit
HUGE = ["length(L, 1000000000)", "numlist(1, 1000000000, L)", "X is 2**(2**40)",
        "X is 2^(2**40)", "X is 1 << (2**40)"]


@pytest.mark.parametrize("goal", HUGE)
def test_huge_results_are_refused_before_they_are_built(goal):
    e = Engine()
    t = time.monotonic()
    sol = e.once(f"catch({goal}, error(resource_error(R), _), true)", timeout=30)
    assert sol["R"] == "memory" and time.monotonic() - t < 5


def test_ordinary_sizes_still_work():
    e = Engine()
    sol = e.once("length(L, 100000), numlist(1, 100000, M), X is 2**100000, Y is 1 << 4000")
    assert len(sol["L"]) == 100000 and sol["X"] == 2**100000 and sol["Y"] == 1 << 4000
