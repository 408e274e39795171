"""The Python API: Engine.consult/consult_text/query/once/register/assertz/solve, output."""

from __future__ import annotations

import io
import time

import pytest

from iras.logic import Blob, Engine, PrologError, PrologSyntaxError, Struct, Var

APP = "app([],L,L). app([H|T],L,[H|R]) :- app(T,L,R)."


def test_query_is_lazy_and_converts(engine):
    engine.consult_text(APP)
    sols = engine.query("app(X, Y, [1,2])")
    first = next(sols)
    assert first == {"X": [], "Y": [1, 2]}
    assert [s["X"] for s in sols] == [[1], [1, 2]]


def test_query_values_are_python_or_terms(engine):
    sol = engine.once("X = 3, Y = 2.5, Z = foo, L = [a, [1, b], []], T = f(A, b), U = _")
    assert sol["X"] == 3 and sol["Y"] == 2.5 and sol["Z"] == "foo"
    assert sol["L"] == ["a", [1, "b"], []]
    assert type(sol["T"]) is Struct and sol["T"].name == "f"
    assert type(sol["T"].args[0]) is Var and sol["T"].args[0] is sol["A"]
    assert type(sol["U"]) is Var


def test_solutions_survive_backtracking(engine):
    sols = list(engine.query("member(X, [f(A), g(B)]), A = 1, B = 2"))
    assert [str(s["X"].name) for s in sols] == ["f", "g"]
    assert sols[0]["X"].args[0] == 1


def test_once_and_closing(engine):
    engine.consult_text(APP)
    assert engine.once("member(X, [a,b])") == {"X": "a"}
    assert engine.once("fail") is None
    gen = engine.query("member(X, [1,2,3])")
    assert next(gen) == {"X": 1}
    gen.close()  # discarding the rest leaves the engine usable
    assert engine.once("app(X, [b], [a,b])") == {"X": ["a"]}


def test_interleaved_queries(engine):
    g1 = engine.query("member(X, [1,2,3])")
    g2 = engine.query("member(Y, [a,b,c])")
    out = []
    for _ in range(3):
        out.append(next(g1)["X"])
        out.append(next(g2)["Y"])
    assert out == [1, "a", 2, "b", 3, "c"]


def test_nested_query_from_foreign(engine):
    engine.consult_text("double(X, Y) :- Y is 2*X.")
    engine.register("via_python", 2, lambda x, _out: engine.once(f"double({x}, Y)")["Y"])
    assert engine.once("via_python(21, R)") == {"R": 42}
    assert [s["R"] for s in engine.query("member(X, [1,2]), via_python(X, R)")] == [2, 4]


def test_register_det_conventions(engine):
    engine.register("add", 3, lambda a, b, _out: a + b)
    engine.register("is_pos", 1, lambda x: x > 0)
    engine.register("nothing", 1, lambda x: None)
    engine.register("pair", 2, lambda x, _out: (x, [x]))
    engine.register("blob_of", 2, lambda x, _out: {"k": x})
    engine.register("py_len", 2, lambda lst, _out: len(lst))
    assert engine.once("add(2, 3, X)") == {"X": 5}
    assert engine.once("add(2, 3, 5)") == {}
    assert engine.once("add(2, 3, 6)") is None
    assert engine.once("is_pos(3)") == {} and engine.once("is_pos(-3)") is None
    assert engine.once("nothing(1)") is None
    assert engine.once("pair(a, X)") == {"X": ["a", ["a"]]}
    sol = engine.once("blob_of(7, B), blob_of(7, C)")
    assert sol["B"] == {"k": 7} and sol["B"] is not sol["C"]
    assert engine.once("py_len([a, [b, c], d], N)") == {"N": 3}
    assert engine.once("blob_of(1, B), py_len([B], N)") == {"B": {"k": 1}, "N": 1}


def test_register_nondet_and_raw(engine):
    def count_to(n, _out):
        yield from range(1, n + 1)

    engine.register("count_to", 2, count_to, nondet=True)
    assert [s["X"] for s in engine.query("count_to(3, X)")] == [1, 2, 3]
    assert engine.once("count_to(3, 2)") == {}

    def raw_between(m, lo, hi, x):
        from iras.logic.terms import deref

        for i in range(deref(lo), deref(hi) + 1):
            if m.unify(x, i):
                yield

    engine.register("rb", 3, raw_between, nondet=True, raw=True)
    assert [s["X"] for s in engine.query("rb(1, 3, X), X > 1")] == [2, 3]
    engine.register("raw_det", 1, lambda m, x: m.unify(x, "ok"), raw=True)
    assert engine.once("raw_det(X)") == {"X": "ok"}


def test_foreign_exceptions_become_prolog_errors(engine):
    def boom(x):
        raise ValueError("bad value")

    engine.register("boom", 1, boom)
    sol = engine.once("catch(boom(1), error(foreign_error(P, M), _), true)")
    assert str(sol["P"].args[0]) == "boom" and sol["P"].args[1] == 1
    assert "bad value" in sol["M"]
    with pytest.raises(PrologError) as info:
        engine.once("boom(1)")
    assert "bad value" in str(info.value)
    assert engine.once("X = 1") == {"X": 1}

    def typed(x):
        from iras.logic.errors import type_error

        raise type_error("integer", x)

    engine.register("typed", 1, typed)
    sol = engine.once("catch(typed(a), error(E, context(P, _)), true)")
    assert str(sol["E"].name) == "type_error" and str(sol["P"].args[0]) == "typed"


def test_recursion_and_memory_errors_are_resource_errors(engine):
    def deep(x):
        def f(n):
            return f(n + 1)
        return f(0)

    def mem(x):
        raise MemoryError()

    engine.register("deep_py", 1, deep)
    engine.register("mem_py", 1, mem)
    assert engine.once("catch(deep_py(1), error(resource_error(R), _), true)") == {
        "R": "recursion"}
    assert engine.once("catch(mem_py(1), error(resource_error(R), _), true)") == {
        "R": "memory"}


def test_consult_file_and_syntax_errors(tmp_path, engine):
    good = tmp_path / "good.pl"
    good.write_text("p(1).\np(2).\n:- initialization(assertz(inited)).\n:- dynamic inited/0.\n")
    engine.consult(str(good))
    assert [s["X"] for s in engine.query("p(X)")] == [1, 2]
    assert engine.once("inited") == {}
    bad = tmp_path / "bad.pl"
    bad.write_text("q(1).\nq(2 .\nq(3).\nr(a b).\nq(4).\n")
    with pytest.raises(PrologSyntaxError) as info:
        engine.consult(str(bad))
    err = info.value
    assert err.path == str(bad) and err.line == 2 and err.column is not None
    assert len(err.errors) == 2 and err.errors[1].line == 4
    assert str(bad) + ":2:" in str(err)
    # every good clause is loaded
    assert [s["X"] for s in engine.query("q(X)")] == [1, 3, 4]


def test_reconsult_replaces_clauses(tmp_path, engine):
    f = tmp_path / "kb.pl"
    f.write_text("v(1).\n")
    engine.consult(str(f))
    f.write_text("v(2).\n")
    engine.consult(str(f))
    assert [s["X"] for s in engine.query("v(X)")] == [2]


def test_consult_text_reports_all_errors_after_loading(engine):
    with pytest.raises(PrologSyntaxError) as info:
        engine.consult_text("a(1).\na(.\na(2).\n")
    assert engine.once("findall(X, a(X), L)")["L"] == [1, 2]
    assert info.value.line == 2


def test_assertz_from_python_and_solve(engine):
    x = Var()
    engine.assertz(Struct("edge", ("a", "b")))
    engine.assertz(Struct(":-", (Struct("path", (x, Var())), Struct("edge", (x, Var())))))
    goal = Struct("edge", ("a", Var()))
    sols = list(engine.solve(goal))
    assert len(sols) == 1 and sols[0].args[1] == "b"
    # the caller's goal term is left unbound after the query
    assert type(goal.args[1]) is Var and goal.args[1].ref is None
    y = Var()
    rows = list(engine.query_terms(Struct("path", ("a", y)), {"Y": y}))
    assert len(rows) == 1 and type(rows[0]["Y"]) is Var


def test_output_capture(engine):
    buf = io.StringIO()
    engine.output = buf
    engine.once("write(hello), nl")
    assert buf.getvalue() == "hello\n"
    assert engine.m.out is buf


def test_halt_does_not_kill_the_engine(engine):
    from iras.logic import PrologHalt

    with pytest.raises(PrologHalt):
        engine.once("halt")
    assert engine.once("X = 1") == {"X": 1}


def test_engine_startup_is_fast():
    Engine()  # the library is parsed once per process
    t0 = time.perf_counter()
    for _ in range(5):
        Engine()
    per = (time.perf_counter() - t0) / 5
    assert per < 0.25, per


def test_blobs_round_trip(engine):
    obj = object()
    engine.register("give", 1, lambda _out: Blob(obj))
    engine.register("same", 2, lambda a, b: a is b)
    assert engine.once("give(X), give(Y), same(X, Y)")["X"] is obj
