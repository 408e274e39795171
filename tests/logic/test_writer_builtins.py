"""The text I/O built-ins (iras/logic/builtins/io.py) run through the Engine."""

from __future__ import annotations

import io
import sys

import pytest

from iras.logic.builtins.io import StringSink, capture_output, check_sink, unify_sink
from iras.logic.engine import Engine
from iras.logic.errors import PrologError
from iras.logic.terms import PString, Struct, Var


@pytest.fixture(scope="module")
def engine():
    return Engine(output=StringSink())


def out_of(engine, goal: str) -> str:
    buf = StringSink()
    engine.output = buf
    assert engine.once(goal) is not None, goal
    return buf.getvalue()


OUTPUT = [
    ("write(f(X, 'a b', \"s\"))", "f(_G,a b,[115])"),
    ("writeq(f('A', 'a b', [1,2|T]))", "f('A','a b',[1,2|_G])"),
    ("print('$VAR'(3))", "D"),
    ("writeq('$VAR'(27))", "B1"),
    ("write_canonical(f(1+2, '$VAR'(1), \"ab\"))", "f(+(1,2),'$VAR'(1),[97,98])"),
    ("write_term(f('A', 1+2), [quoted(true), ignore_ops(true)])", "f('A',+(1,2))"),
    ("write_term([1,2,3,4,5], [max_depth(2)])", "[1,2|...]"),
    ("write_term(a, [fullstop(true), nl(true)])", "a.\n"),
    ("write_term(f(X, Y), [variable_names(['X'=X, 'Y'=Y])])", "f(X,Y)"),
    ("write_term(f(a, [b, c]), [spacing(next_argument)])", "f(a, [b, c])"),
    ("X = 1_000_000, write(X)", "1000000"),
    ("write_term('$VAR'(1), [numbervars(false), quoted(true)])", "'$VAR'(1)"),
    ("write(user_output, hi)", "hi"),
    ("nl", "\n"),
    ("nl(user_output)", "\n"),
    ("tab(1+2), put_char(x)", "   x"),
    ("format(\"~w-~a~n\", [x, y])", "x-y\n"),
    ("format('plain')", "plain"),
    ("format(user_output, \"~d\", [7])", "7"),
    ("format(atom(A), \"~q\", ['A b']), write(A)", "'A b'"),
    ("format(string(S), \"~w\", [x]), string(S), write(S)", "x"),
    ("format(codes(C), \"ab\", []), write(C)", "[97,98]"),
    ("format(codes(C, T), \"ab\", []), T = [99], atom_codes(A, C), write(A)", "abc"),
    ("format(chars(C), \"ab\", []), write(C)", "[a,b]"),
    ("term_to_atom(f(X, 'Y', 1+2), A), write(A)", "f(_G,'Y',1+2)"),
    ("term_to_atom(T, 'foo(X, bar, X)'), T = foo(a, B, C), write(C)", "a"),
    ("op(700, xfx, ===>), X = ===>(a, b), writeq(X)", "a===>b"),
    ("op(200, xfy, ^^), writeq(^^(a, ^^(b, c)))", "a^^b^^c"),
    ("op(0, xfx, ===>), writeq(===>(a, b))", "===>(a,b)"),
    ("findall(P-T, current_op(P, T, -), L), msort(L, M), write(M)", "[200-fy,500-yfx]"),
    ("findall(N, current_op(1200, xfx, N), L), msort(L, M), write(M)", "[-->,:-,=>]"),
    ("(current_op(P, xfy, ',') -> write(P) ; write(none))", "1000"),
    ("read_term_from_atom('f(X, Y, X)', T, [variable_names(V)]), length(V, N), write(N)", "2"),
]


@pytest.mark.parametrize("goal,expected", OUTPUT)
def test_output(engine, goal, expected):
    text = out_of(engine, goal)
    if "_G" in expected:
        import re

        text = re.sub(r"_G\d+", "_G", text)
    assert text == expected


ERRORS = [
    ("write(foo, x)", "existence_error(stream,foo)"),
    ("write(_, x)", "instantiation_error"),
    ("write(f(x), x)", "domain_error(stream_or_alias,f(x))"),
    ("write_term(a, [bad(1)])", "domain_error(write_option,bad(1))"),
    ("write_term(a, [quoted(maybe)])", "domain_error(write_option,quoted(maybe))"),
    ("write_term(a, foo)", "type_error(list,foo)"),
    ("write_term(a, [_])", "instantiation_error"),
    ("put_char(ab)", "type_error(character,ab)"),
    ("put_char(_)", "instantiation_error"),
    ("format(\"~d\", [a])", "format('~d expects an integer argument')"),
    ("format(foo(_), \"x\", [])", "domain_error(output_sink,foo(_))"),
    ("format(nowhere, \"x\", [])", "existence_error(stream,nowhere)"),
    ("op(1201, xfx, foo)", "domain_error(operator_priority,1201)"),
    ("op(_, xfx, foo)", "instantiation_error"),
    ("op(700, yfy, foo)", "domain_error(operator_specifier,yfy)"),
    ("op(700, xfx, [a, 1])", "type_error(atom,1)"),
    ("op(700, xfx, 1)", "type_error(list,1)"),
    ("op(1000, xfy, ',')", "permission_error(modify,operator,',')"),
    ("op(700, xfx, '|')", "permission_error(create,operator,'|')"),
    ("op(1150, fx, '|')", "permission_error(create,operator,'|')"),
    ("op(700, xfx, [[]])", "permission_error(create,operator,[])"),
    ("op(700, xfx, '{}')", "permission_error(create,operator,{})"),
    ("current_op(1201, _, _)", "domain_error(operator_priority,1201)"),
    ("current_op(_, yfy, _)", "domain_error(operator_specifier,yfy)"),
    ("current_op(_, _, 1)", "type_error(atom,1)"),
    ("term_to_atom(T, 'foo(')", "syntax_error("),
    ("term_to_atom(_, _)", "instantiation_error"),
    ("read_term(user_output, T, [])", "permission_error(input,stream,user_output)"),
    ("read_term(T, [bad])", "domain_error(read_option,bad)"),
]


@pytest.mark.parametrize("goal,formal", ERRORS)
def test_errors(engine, goal, formal):
    from iras.logic.writer import term_to_text

    engine.output = StringSink()
    with pytest.raises(PrologError) as info:
        engine.once(goal)
    t = info.value.term
    assert t.name == "error"
    text = term_to_text(t.args[0], quoted=True)
    import re

    assert re.sub(r"_G\d+", "_", text).startswith(formal)


def test_op_1105_bar_is_allowed_and_infix_postfix_clash(engine):
    engine.output = StringSink()
    assert engine.once("op(1105, xfy, '|')") is not None
    assert engine.once("op(200, xf, zz)") is not None
    with pytest.raises(PrologError):
        engine.once("op(200, xfx, zz)")


def test_user_error_stream(engine, capsys):
    engine.output = StringSink()
    assert engine.once("write(user_error, oops), format(user_error, \"~w\", [x])") is not None
    assert capsys.readouterr().err == "oopsx"


def test_read_from_user_input(engine, monkeypatch):
    monkeypatch.setattr(sys, "stdin", io.StringIO("foo(X,\n Y, X). bar.\n'unterminated\n"))
    engine.m._stdin_buffer = ""
    sol = engine.once("read_term(T, [variable_names(V), singletons(S)]), "
                      "T = foo(A, B, C), length(V, NV), length(S, NS), read(U)")
    assert sol["NV"] == 2 and sol["NS"] == 1
    assert sol["U"] == "bar"
    with pytest.raises(PrologError) as info:
        engine.once("read(Z)")
    assert info.value.term.args[0].name == "syntax_error"
    assert engine.once("read(Z)")["Z"] == "end_of_file"


def test_read_syntax_errors_option_and_eof_without_dot(engine, monkeypatch, capsys):
    monkeypatch.setattr(sys, "stdin", io.StringIO("a b. good. bad(. next. last"))
    engine.m._stdin_buffer = ""
    assert engine.once("read_term(T, [syntax_errors(fail)])") is None
    assert engine.once("read_term(T, [syntax_errors(quiet)])")["T"] == "good"
    assert engine.once("read_term(T, [syntax_errors(dec10)])")["T"] == "next"
    err = capsys.readouterr().err
    assert "operator expected" in err and "expected a term" in err
    with pytest.raises(PrologError) as info:
        engine.once("read(T)")
    assert "expected '.'" in str(info.value.term.args[0].args[0])


def test_capture_helpers_and_sinks():
    class M:
        def __init__(self):
            self.out = StringSink()
            self.out_stack: list = []

        def unify(self, a, b):
            if isinstance(a, Var):
                a.ref = b
                return True
            return a == b

    m = M()
    base = m.out
    with capture_output(m) as buf:
        m.out.write("inside")
    assert buf.getvalue() == "inside" and m.out is base and m.out_stack == []
    v = Var()
    assert unify_sink(m, Struct("string", (v,)), "abc") and v.ref == PString("abc")
    with pytest.raises(PrologError):
        check_sink(Struct("file", ("x",)))
    with pytest.raises(PrologError):
        check_sink(Var())
    check_sink(Struct("codes", (Var(), Var())))
