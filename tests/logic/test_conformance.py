"""The INRIA ISO-Prolog conformance suite, run on the iras engine.

Reads every case file of ../shared/conformance/inriasuite (each case `[Goal, Expected].`),
runs each goal with inference and time limits on one Engine per file (some files assert
clauses in early cases and use them later), and compares:
  success / failure       at least one / no solution
  a list of substitutions the solutions, as a multiset, up to variable renaming
  unexpected_ball(B)      the goal throws B
  any other term F        the goal throws error(F', _) with F' an instance of F
The per-file table is printed and written to docs/conformance.md.
"""

from __future__ import annotations

import math
import re
import time
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from iras.logic.builtins.order import compare_terms
from iras.logic.terms import Struct, Var, deref, list_to_python

REPO = Path(__file__).resolve().parents[2]
SUITE = REPO.parent / "shared/conformance/inriasuite"
DOC = REPO / "docs/conformance.md"

MAX_INFERENCES = 2_000_000
TIMEOUT = 10.0
MAX_SOLUTIONS = 50

# Files not run, each with its reason.
SKIP = {
    "README": "not a case file",
    "template": "an empty template, not valid Prolog",
    "halt": "halt/0,1 would end the test process; the expected answers are impl_defined",
    "file_manip": "stream I/O (seek/at/get_char on a file); the suite marks it not implemented",
    "current_input": "streams",
    "current_output": "streams",
    "io/at_end_of_stream": "streams",
    "io/char_conversion": "char_conversion/2 is not provided (I/O)",
    "io/read_term": "reading from streams",
    "io/read_term_syntax_error.txt": "input data of io/read_term, not a case file",
    "functor-bis": "a self-test of the original driver with deliberately wrong expectations",
    "from_catch-and-throw": "the only case is commented out in the file",
}

# Single cases whose expectation depends on an implementation limit we choose differently.
DEVIATIONS = {
    ("atom_codes", 11): "65536 is a valid code here (Unicode up to 0x10FFFF, as in SWI)",
    ("number_codes", 14): "65536 is a valid code here (Unicode up to 0x10FFFF, as in SWI)",
    ("arg", 10): "arg/3 enumerates when N is unbound (as SWI does) instead of raising",
    ("unicode/arg", 4): "arg/3 enumerates when N is unbound (as SWI does) instead of raising",
    ("current_prolog_flag", 1): "the debug flag is false/true as in SWI, not ISO's off/on",
    ("current_prolog_flag", 4): "the debug flag is false/true as in SWI, not ISO's off/on",
    ("extra/setup_call_catcher_cleanup", 2): "member/2's last solution is deterministic "
                                              "(first-argument indexing, as in SWI), so "
                                              "Catcher is already exit and var(Catcher) fails "
                                              "for A = b; SWI answers A = a only",
    ("extra/setup_call_catcher_cleanup", 5): "the exception is re-thrown after the cleanup "
                                              "(Catcher = exception(egg)), as in SWI; the case "
                                              "expects it swallowed",
    ("arith/arith_multiply_divide", 6): "int/int gives an int when exact (SWI, prefer_rationals "
                                         "false): 140/14 = 10, not 10.0",
}

# Minimal stand-ins for predicates of the original driver that some cases mention by name.
HARNESS = r"""
run_tests(_).
dog.
file(_).
file(_, _).
vars_in_term(T, Vs) :- term_variables(T, Vs0), Vs0 == Vs.
already_appears(A, [B|_]) :- A == B, !.
already_appears(A, [_|T]) :- already_appears(A, T).
delmemb(_, [], []).
delmemb(E, [X|T], R) :- E == X, !, delmemb(E, T, R).
delmemb(E, [X|T], [X|R]) :- delmemb(E, T, R).
"""


@dataclass
class FileResult:
    """Pass figures of one case file; `failures` lists (case number, goal text, reason)."""

    name: str
    total: int = 0
    passed: int = 0
    deviations: int = 0
    failures: list = field(default_factory=list)


def case_files() -> list[str]:
    return sorted(str(p.relative_to(SUITE)) for p in SUITE.rglob("*") if p.is_file())


def read_cases(path: Path, flags: dict | None = None):
    """Yield (number, term, varnames, text) for each case; syntax errors as (number, None, msg).

    Reading is lazy and uses `flags` as it is when each case is read, so a case that sets
    double_quotes affects how the following cases are read (as with the original driver).
    """
    from iras.logic.ops import OpTable
    from iras.logic.reader import Reader

    text = path.read_text(encoding="utf-8")
    errors: list = []
    ops = OpTable()
    ops.set(700, "xfx", "<--")  # the suite's substitution operator
    reader = Reader(ops=ops, flags=flags if flags is not None else {"double_quotes": "codes"})
    n = 0
    for item in reader.read_clauses(text, path=str(path), errors=errors):
        n += 1
        yield n, item.term, item.varnames, _line_text(text, item.line)
    for e in errors:
        n += 1
        yield n, None, {}, str(e)


def _line_text(text: str, line: int) -> str:
    lines = text.splitlines()
    return lines[line - 1].strip() if 0 < line <= len(lines) else "?"


# ---- comparison ------------------------------------------------------------------------------

def _num_eq(a, b) -> bool:
    if type(a) is not type(b):
        return False
    if type(a) is float:
        return a == b or math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12)
    return a == b


def match(pattern, term, bindings: dict, two_way: bool) -> bool:
    """One-way matching (pattern variables bind) or variant check (`two_way`), iterative."""
    back: dict = {}
    stack = [(pattern, term)]
    while stack:
        p, t = stack.pop()
        p, t = deref(p), deref(t)
        if type(p) is Var:
            if id(p) in bindings:
                if compare_terms(bindings[id(p)], t) != 0:
                    return False
            else:
                if two_way:
                    if type(t) is not Var or id(t) in back:
                        return False
                    back[id(t)] = p
                bindings[id(p)] = t
            continue
        if two_way and type(t) is Var:
            return False
        if type(p) is Struct:
            if type(t) is not Struct or p.name != t.name or len(p.args) != len(t.args):
                return False
            stack.extend(zip(p.args, t.args))
        elif type(p) in (int, float):
            if not _num_eq(p, t):
                return False
        elif type(p) is not type(t) or p != t:
            return False
    return True


def expected_substitutions(expected, names: dict, all_names: dict | None = None):
    """Return a list of tuples (one value per goal variable) from [[X <-- v, ...], ...]."""
    subs = list_to_python(expected)
    if subs is None:
        return None
    named = {id(v) for v in all_names.values()} if all_names else set()
    out = []
    for s in subs:
        items = list_to_python(s)
        if items is None:
            return None
        given = {}
        for it in items:
            it = deref(it)
            if not (type(it) is Struct and it.name == "<--" and len(it.args) == 2):
                return None
            v = deref(it.args[0])
            val = deref(it.args[1])
            # `N <-- _` (an anonymous variable) means: any value
            given[id(v)] = ANY if type(val) is Var and id(val) not in named else val
        out.append(tuple(given.get(id(v), v) for v in names.values()))
    return out


ANY = Struct("$any", ("$any",))


def same_multiset(got: list, want: list) -> bool:
    want = list(want)
    for g in got:
        for i, w in enumerate(want):
            w = tuple(gv if wv is ANY else wv for wv, gv in zip(w, g))
            if match(Struct("s", w), Struct("s", g), {}, two_way=True):
                del want[i]
                break
        else:
            return False
    return not want


# ---- running one case ------------------------------------------------------------------------

def run_case(engine, goal, expected, varnames) -> str | None:
    """Return None when the case passes, else a short reason."""
    from iras.logic.errors import PrologError

    expected = deref(expected)
    goal_vars = {n: v for n, v in varnames.items() if _occurs(v, goal)}
    subs = expected_substitutions(expected, goal_vars, varnames) if type(expected) is Struct else None
    want_solutions = subs is not None or expected == "[]"
    limit = (len(subs) + 1) if subs is not None else 1
    got: list = []
    try:
        for sol in solve(engine, goal, goal_vars):
            got.append(tuple(sol[n] for n in goal_vars))
            if len(got) >= limit:
                break
    except PrologError as e:
        ball = e.term
        if expected in ("success", "failure") or want_solutions:
            return f"raised {_text(ball)}"
        if type(expected) is Struct and expected.name == "unexpected_ball" and len(expected.args) == 1:
            return None if match(expected.args[0], ball, {}, two_way=False) else f"raised {_text(ball)}"
        b = deref(ball)
        if type(b) is Struct and b.name == "error" and len(b.args) == 2:
            if match(expected, b.args[0], {}, two_way=False):
                return None
        return f"raised {_text(ball)}, expected {_text(expected)}"
    if expected == "success":
        return None if got else "failed, expected success"
    if expected == "failure":
        return None if not got else "succeeded, expected failure"
    if subs is None:
        return f"no exception, expected {_text(expected)}"
    if same_multiset(got, subs):
        return None
    return f"solutions {_text_sols(goal_vars, got)}, expected {_text_sols(goal_vars, subs)}"


def _occurs(v, t) -> bool:
    stack = [t]
    while stack:
        x = deref(stack.pop())
        if x is v:
            return True
        if type(x) is Struct:
            stack.extend(x.args)
    return False


def _text(t) -> str:
    try:
        from iras.logic.writer import term_to_text

        return term_to_text(t, quoted=True)
    except Exception:  # noqa: BLE001 - the writer may be missing while work is in progress
        return repr(t)


def _text_sols(goal_vars, sols) -> str:
    names = list(goal_vars)
    return "[" + "; ".join(", ".join(f"{n}={_text(v)}" for n, v in zip(names, s)) for s in sols) + "]"


def solve(engine, goal, goal_vars):
    """Iterate over the solutions of a goal term with the suite's limits (dicts name -> value)."""
    return engine.query_terms(goal, goal_vars, max_inferences=MAX_INFERENCES, timeout=TIMEOUT)


def new_engine():
    from iras.logic import Engine

    e = Engine()
    e.consult_text(HARNESS)
    return e


def run_file(name: str) -> FileResult:
    res = FileResult(name)
    engine = new_engine()
    flags = getattr(getattr(engine, "m", None), "flags", None)
    for n, term, varnames, text in read_cases(SUITE / name, flags):
        res.total += 1
        if (name, n) in DEVIATIONS:
            res.deviations += 1
            continue
        if term is None:
            res.failures.append((n, text, "syntax error"))
            continue
        items = list_to_python(term)
        if items is None or len(items) != 2:
            res.failures.append((n, text, "not a [Goal, Expected] case"))
            continue
        try:
            why = run_case(engine, items[0], items[1], varnames)
        except Exception as exc:  # noqa: BLE001 - a crash is a failed case, reported
            why = f"crash {type(exc).__name__}: {exc}"
        if why is None:
            res.passed += 1
        else:
            res.failures.append((n, text, why))
    return res


def run_suite() -> list[FileResult]:
    return [run_file(name) for name in case_files() if name not in SKIP]


def markdown_table(results: list[FileResult]) -> str:
    lines = ["# INRIA ISO conformance suite on the iras engine", "",
             "Generated by `pytest tests/logic/test_conformance.py -s` "
             "(cases: `[Goal, Expected].`; one Engine per file).", "",
             "| file | passed | total | % |", "|---|---:|---:|---:|"]
    tp = tt = 0
    for r in results:
        total = r.total - r.deviations
        tp, tt = tp + r.passed, tt + total
        pct = 100.0 * r.passed / total if total else 100.0
        lines.append(f"| {r.name} | {r.passed} | {total} | {pct:.0f} |")
    lines.append(f"| **all** | **{tp}** | **{tt}** | **{100.0 * tp / max(tt, 1):.1f}** |")
    lines += ["", "Skipped files:", ""]
    lines += [f"- `{k}`: {v}" for k, v in SKIP.items() if k != "README"]
    lines += ["", "Cases counted as deviations (not run):", ""]
    lines += [f"- `{f}` case {n}: {why}" for (f, n), why in DEVIATIONS.items()]
    fails = [(r.name, f) for r in results for f in r.failures]
    if fails:
        lines += ["", "Failing cases:", ""]
        lines += [f"- `{name}` #{n} `{text}`: {why}" for name, (n, text, why) in fails]
    return re.sub(r"_G\d+", "_", "\n".join(lines) + "\n")  # stable text across runs


# Each file's pass count must not fall below its recorded baseline (regression guard);
# files absent here must pass 100%.
# Remaining failures: none (the cases where we follow SWI instead are in DEVIATIONS).
BASELINE: dict[str, int] = {}


@pytest.fixture(scope="module")
def suite_results():
    if not SUITE.is_dir():
        pytest.skip(f"conformance suite not found at {SUITE}")
    pytest.importorskip("iras.logic.engine", reason="the engine has not landed")
    t0 = time.perf_counter()
    results = run_suite()
    dt = time.perf_counter() - t0
    table = markdown_table(results)
    DOC.parent.mkdir(exist_ok=True)
    DOC.write_text(table)
    print("\n" + "\n".join(f"{r.name:<40} {r.passed:>4}/{r.total - r.deviations:<4}" for r in results))
    print(f"suite ran in {dt:.1f} s")
    return results


def test_suite_files_read_without_syntax_errors():
    if not SUITE.is_dir():
        pytest.skip(f"conformance suite not found at {SUITE}")
    bad = []
    for name in case_files():
        if name in SKIP:
            continue
        for n, term, _, text in read_cases(SUITE / name):
            if term is None:
                bad.append((name, n, text))
    assert not bad


def test_conformance_no_regressions(suite_results):
    below = []
    for r in suite_results:
        need = BASELINE.get(r.name, r.total - r.deviations)
        if r.passed < need:
            below.append((r.name, r.passed, need, r.failures[:3]))
    assert not below, below


def test_comparison_helpers():
    a, b = Var(), Var()
    assert match(Struct("f", (a, a)), Struct("f", (b, b)), {}, two_way=True)
    assert not match(Struct("f", (a, a)), Struct("f", (1, 2)), {}, two_way=False)
    assert match(Struct("type_error", ("evaluable", Var())), Struct("type_error", ("evaluable", 3)), {},
                 two_way=False)
    assert not match(14.0, 14, {}, two_way=True)
    assert same_multiset([(1,), (2,)], [(2,), (1,)])
    assert not same_multiset([(1,), (1,)], [(2,), (1,)])
