"""Table tests of the Prolog reader: terms, error rows, positions, resync, deep terms."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from iras.logic.errors import PrologError, PrologSyntaxError
from iras.logic.ops import OpTable
from iras.logic.reader import Reader, read_term_from_text
from iras.logic.terms import PString, Struct, Var, deref


def canon(t) -> str:
    """Write a term in plain functional notation (independent of the writer module)."""
    out: list[str] = []
    names: dict[int, str] = {}
    stack = [t]
    while stack:
        x = stack.pop()
        if isinstance(x, tuple):  # literal text marker
            out.append(x[0])
            continue
        x = deref(x)
        if type(x) is Var:
            out.append(names.setdefault(id(x), f"_{len(names)}"))
        elif type(x) is Struct:
            out.append(repr(x.name) + "(")
            stack.append((")",))
            for i, a in reversed(list(enumerate(x.args))):
                stack.append(a)
                if i:
                    stack.append((",",))
        elif type(x) is str:
            out.append(repr(x))
        elif type(x) is PString:
            out.append(f"$str{x.value!r}")
        else:
            out.append(repr(x))
    return "".join(out)


def c(text: str) -> str:
    return canon(read_term_from_text(text, ops=OpTable())[0])


TERMS = [
    ("foo.", "'foo'"),
    ("'hello world'.", "'hello world'"),
    ("[].", "'[]'"),
    ("'[]'.", "'[]'"),
    ("{}.", "'{}'"),
    ("f(a, b).", "'f'('a','b')"),
    ("=..(a, b).", "'=..'('a','b')"),
    ("a =.. b.", "'=..'('a','b')"),
    ("\\+ a.", "'\\\\+'('a')"),
    ("- 1.", "'-'(1)"),
    ("-1.", "-1"),
    ("-(1).", "'-'(1)"),
    ("- (1).", "'-'(1)"),
    ("-(-(1)).", "'-'('-'(1))"),
    ("- -1.", "'-'(-1)"),
    ("- - a.", "'-'('-'('a'))"),
    ("1 - -1.", "'-'(1,-1)"),
    ("a-1.", "'-'('a',1)"),
    ("a - 1.", "'-'('a',1)"),
    ("-a.", "'-'('a')"),
    ("- 1.5.", "'-'(1.5)"),
    ("-1.5.", "-1.5"),
    ("f(a, -).", "'f'('a','-')"),
    ("[-].", "'.'('-','[]')"),
    ("[-|T].", "'.'('-',_0)"),
    ("a = \\+ .", "'='('a','\\\\+')"),
    ("\\+ (a,b).", "'\\\\+'(','('a','b'))"),
    ("\\+(a,b).", "'\\\\+'('a','b')"),
    ("(a :- b, c).", "':-'('a',','('b','c'))"),
    ("{a,b}.", "'{}'(','('a','b'))"),
    ("'{}'(x).", "'{}'('x')"),
    ("[a|b].", "'.'('a','b')"),
    ("[a,b|c].", "'.'('a','.'('b','c'))"),
    ("p :- \\+ q, !.", "':-'('p',','('\\\\+'('q'),'!'))"),
    (":- dynamic foo/1.", "':-'('dynamic'('/'('foo',1)))"),
    (":- dynamic(foo/1).", "':-'('dynamic'('/'('foo',1)))"),
    ("a :- b ; c -> d.", "':-'('a',';'('b','->'('c','d')))"),
    ("a *-> b.", "'*->'('a','b')"),
    ("1 + 2 * 3.", "'+'(1,'*'(2,3))"),
    ("(1 + 2) * 3.", "'*'('+'(1,2),3)"),
    ("1 - 2 - 3.", "'-'('-'(1,2),3)"),
    ("2 ^ 3 ^ 4.", "'^'(2,'^'(3,4))"),
    ("a:b:c.", "':'('a',':'('b','c'))"),
    ("X = Y.", "'='(_0,_1)"),
    ("f(X, _, _, X).", "'f'(_0,_1,_2,_0)"),
    ("a =@= b.", "'=@='('a','b')"),
    ("a \\=@= b.", "'\\\\=@='('a','b')"),
    ("1 << 2 >> 3.", "'>>'('<<'(1,2),3)"),
    ("X is 2 ** 3.", "'is'(_0,'**'(2,3))"),
    ("a --> b, c.", "'-->'('a',','('b','c'))"),
    ("?- a.", "'?-'('a')"),
    ("(a | b).", "'|'('a','b')"),
    ("f(;, '|', !).", "'f'(';','|','!')"),
    ("f(',').", "'f'(',')"),
    ("- (-).", "'-'('-')"),
    ("\\ 1.", "'\\\\'(1)"),
    ("f(:- a).", "'f'(':-'('a'))"),
    ("X = dynamic.", "'='(_0,'dynamic')"),
    ("- = x.", "'='('-','x')"),
    ("f(- =).", "'f'('-'('='))"),
    ("[\\+ =, a].", "'.'('\\\\+'('='),'.'('a','[]'))"),
    ("- =(a, b).", "'-'('='('a','b'))"),
    ("[a, b, c].", "'.'('a','.'('b','.'('c','[]')))"),
    ("'\\n'.", "'\\n'"),
    ("'it''s'.", "\"it's\""),
    ("'\\x41\\\\101\\'.", "'AA'"),
    ("'a\\\nb'.", "'ab'"),
    ("'\\a\\b\\f\\v\\0\\\\\\\\'\\\"\\`\\t'.", repr("\a\b\f\v\0\\'\"`\t")),
    ("0'a.", "97"),
    ("0'''.", "39"),
    ("0''.", "39"),
    ("0'\\n.", "10"),
    ("0' .", "32"),
    ("0'\\\\.", "92"),
    ("0x1F.", "31"),
    ("0o17.", "15"),
    ("0b101.", "5"),
    ("123456789012345678901234567890.", "123456789012345678901234567890"),
    ("1.0e10.", "10000000000.0"),
    ("1.5E-3.", "0.0015"),
    ("1.0Inf.", "inf"),
    ("\"ab\".", "'.'(97,'.'(98,'[]'))"),
    ("`ab`.", "'.'(97,'.'(98,'[]'))"),
    ("\"\".", "'[]'"),
    ("f(a) /* comment */ .", "'f'('a')"),
    ("f(a). % comment", "'f'('a')"),
    ("f(a).%comment", "'f'('a')"),
    ("f(a)./* comment */", "'f'('a')"),
    ("X = '.'.", "'='(_0,'.')"),
    ("X =.. b.", "'=..'(_0,'b')"),
    ("f(a)", "'f'('a')"),
    ("a. ", "'a'"),
    ("'hello'(1).", "'hello'(1)"),
    ("[](1).", "'[]'(1)"),
    ("foo(A+Roger, A+_).", "'foo'('+'(_0,_1),'+'(_0,_2))"),
    ("f(x) :- g((a, b)).", "':-'('f'('x'),'g'(','('a','b')))"),
    ("f(a;b).", "'f'(';'('a','b'))"),
    ("f(a :- b, c).", "'f'(':-'('a','b'),'c')"),
    ("[a :- b, c | d].", "'.'(':-'('a','b'),'.'('c','d'))"),
    ("f(a, :- b, c).", "'f'('a',':-'('b'),'c')"),
    ("f(a = b :- c).", "'f'(':-'('='('a','b'),'c'))"),
    ("a , b.", "','('a','b')"),
    ("'\\e\\s'.", repr("\x1b ")),
    ("X = 'Ł'.", "'='(_0,'Ł')"),
    ("Ł = 1.", "'='(_0,1)"),
    ("écrit(1).", "'écrit'(1)"),
    ("$ a.", "'$'('a')"),
    ("a = '$VAR'(1).", "'='('a','$VAR'(1))"),
]


@pytest.mark.parametrize("text,expected", TERMS)
def test_read_term(text, expected):
    assert c(text) == expected


ERRORS = [
    # (text, message fragment, line, column)
    ("foo(", "unexpected end of file, expected a term", 1, 5),
    ("foo(a b).", "operator expected", 1, 7),
    ("a = b = c.", "operator priority clash", 1, 7),
    ("f(a,).", "unexpected ')', expected a term", 1, 5),
    ("a).", "unbalanced ')'", 1, 2),
    ("a].", "unbalanced ']'", 1, 2),
    ("'abc", "unterminated quoted atom", 1, 1),
    ("\"abc", "unterminated string", 1, 1),
    ("f(a]", "unexpected ']', expected ',' or ')'", 1, 4),
    ("a :- b :- c.", "operator priority clash", 1, 8),
    ("[a|b,c].", "expected ']'", 1, 5),
    ("f(a, b", "unexpected end of file, expected ',' or ')'", 1, 7),
    ("x.\n\nf(1, 2]", "expected ',' or ')'", 3, 7),
    ("'\\q'.", "undefined escape sequence", 1, 1),
    ("1.e5.", "operator expected", 1, 2),
    ("/* open", "unterminated block comment", 1, 1),
    ("foo bar.", "operator expected", 1, 5),
    ("f(a) g.", "operator expected", 1, 6),
    ("(a.", "expected ')'", 1, 3),
    ("{a.", "expected '}'", 1, 3),
    ("[a.", "expected ',', '|' or ']'", 1, 3),
    ("X = .", "unexpected end of clause, expected a term", 1, 5),
    ("2 ** 3 ** 4.", "operator priority clash", 1, 8),
    ("[,a].", "unexpected ',', expected a term", 1, 2),
]


@pytest.mark.parametrize("text,message,line,column", ERRORS)
def test_syntax_errors(text, message, line, column):
    with pytest.raises(PrologSyntaxError) as info:
        list(Reader().read_clauses(text, path="t.pl"))
    e = info.value
    assert message in e.message
    assert (e.path, e.line, e.column) == ("t.pl", line, column)
    assert e.source_line == text.split("\n")[line - 1]
    assert str(e).startswith(f"t.pl:{line}:{column}: error: ")


def test_clause_needs_final_dot():
    with pytest.raises(PrologSyntaxError, match="unexpected end of file, expected '.'"):
        list(Reader().read_clauses("foo"))
    assert Reader().read_term("foo")[0] == "foo"


def test_read_term_rejects_a_second_term():
    with pytest.raises(PrologSyntaxError):
        Reader().read_term("a. b.")


def test_read_term_at_eof_gives_end_of_file():
    assert Reader().read_term("  % nothing\n")[0] == "end_of_file"


def test_syntax_error_term_is_iso():
    with pytest.raises(PrologError) as info:
        Reader().read_term("f(")
    t = info.value.term
    assert t.name == "error" and t.args[0].name == "syntax_error"


def test_resync_collects_every_error():
    text = "a(1).\nb(.\nc(3).\nd(4 4).\ne(5).\nf(\"x).\ng(7).\n"
    errors: list = []
    items = list(Reader().read_clauses(text, path="k.pl", errors=errors))
    assert [it.term.name for it in items] == ["a", "c", "e", "g"]
    assert [(e.line, e.column) for e in errors] == [(2, 3), (4, 5), (6, 3)]


def test_positions_and_variables():
    text = "% head\nfoo(X, Y, _,\n    _Z, X) :-\n  bar(Y).\nbaz.\n"
    items = list(Reader().read_clauses(text))
    first, second = items
    assert (first.line, first.column, first.end_line, first.end_column) == (2, 1, 4, 9)
    assert list(first.varnames) == ["X", "Y", "_Z"]
    assert first.singletons == ["_Z"]
    assert first.term.args[0].args[0] is first.varnames["X"]
    assert (second.line, second.column) == (5, 1)
    assert second.varnames == {} and second.singletons == []


def test_iso_singletons_example():
    item = Reader().read_item("foo(A+Roger, A+_).")
    assert list(item.varnames) == ["A", "Roger"]
    assert item.singletons == ["Roger"]


@pytest.mark.parametrize("mode,expected", [
    ("codes", "'.'(97,'.'(98,'[]'))"),
    ("chars", "'.'('a','.'('b','[]'))"),
    ("atom", "'ab'"),
    ("string", "$str'ab'"),
])
def test_double_quotes_flag(mode, expected):
    t, _ = Reader(flags={"double_quotes": mode}).read_term('"ab".')
    assert canon(t) == expected


def test_op_directive_takes_effect_for_later_clauses():
    ops = OpTable()
    r = Reader(ops=ops)
    out = []
    for item in r.read_clauses(":- op(700, xfx, ===>).\na ===> b.\n"):
        t = item.term
        if type(t) is Struct and t.name == ":-" and len(t.args) == 1:
            d = t.args[0]
            ops.add(*d.args)
        out.append(canon(t))
    assert out[1] == "'===>'('a','b')"


def test_user_defined_postfix_and_prefix_ops():
    ops = OpTable()
    ops.add(200, "xf", "++")
    ops.add(700, "fx", "say")
    assert canon(Reader(ops=ops).read_term("a ++ .")[0]) == "'++'('a')"
    assert canon(Reader(ops=ops).read_term("say hello.")[0]) == "'say'('hello')"


def test_negative_numbers_and_floats():
    assert read_term_from_text("-0.0.")[0] == 0.0
    assert math.isnan(read_term_from_text("1.5NaN.")[0])
    assert read_term_from_text("- 1")[0].name == "-"
    assert read_term_from_text("-0x10.")[0] == -16
    assert read_term_from_text("-0'a.")[0] == -97


def test_long_list_and_deep_term_under_low_recursion_limit():
    n = 100_000
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(300)
    try:
        lst, _ = read_term_from_text("[" + ",".join(map(str, range(n))) + "].")
        deep, _ = read_term_from_text("f(" * n + "a" + ")" * n + ".")
        prefix, _ = read_term_from_text("- " * n + "a.")
        chain, _ = read_term_from_text("^".join(["a"] * n) + ".")
        curly, _ = read_term_from_text("{" * 1000 + "a" + "}" * 1000 + ".")
    finally:
        sys.setrecursionlimit(old)
    count, t = 0, lst
    while type(t) is Struct:
        assert t.args[0] == count
        count, t = count + 1, t.args[1]
    assert count == n and t == "[]"
    depth, t = 0, deep
    while type(t) is Struct:
        depth, t = depth + 1, t.args[0]
    assert depth == n and t == "a"
    for term, name in ((prefix, "-"), (chain, "^"), (curly, "{}")):
        depth, t = 0, term
        while type(t) is Struct:
            assert t.name == name
            depth, t = depth + 1, t.args[-1]
        assert depth >= 999 and t == "a"


@pytest.mark.slow
def test_one_megabyte_of_facts_reads_in_seconds():
    import time

    text = "".join(f"fact({i}, abc_{i}, \"str\", [1,2,3], 'Q a', f(X, -3.5)).\n"
                   for i in range(20000))
    assert len(text) > 1_000_000
    t0 = time.process_time()  # CPU time: other jobs on the machine do not count
    n = sum(1 for _ in Reader().read_clauses(text))
    assert n == 20000
    assert time.process_time() - t0 < 8.0  # about 2 s on one core of the CI machine


CONFORMANCE = Path(__file__).resolve().parents[2] / "../shared/conformance/inriasuite"


@pytest.mark.skipif(not CONFORMANCE.is_dir(), reason="conformance suite not present")
def test_inria_suite_reads_without_syntax_errors():
    files = sorted(p for p in CONFORMANCE.rglob("*")
                   if p.is_file() and p.name != "README" and p.suffix != ".txt")
    assert len(files) > 50
    total = 0
    for path in files:
        ops = OpTable()
        ops.add(200, "xfx", "<--")  # the suite driver's operator for expected bindings
        errors: list = []
        text = path.read_text(encoding="utf-8")
        items = list(Reader(ops=ops).read_clauses(text, str(path), errors=errors))
        if path.name == "template":  # the file is a blank template: "[,success]."
            assert len(errors) == 2
            continue
        assert errors == [], errors[0].located()
        for item in items:
            t = item.term
            assert type(t) is Struct and t.name == "." and len(t.args) == 2, (path, item.line)
        total += len(items)
    assert total > 700


def test_read_clauses_is_lazy_and_raises_at_the_bad_clause():
    it = Reader().read_clauses("a. b. c(. d.", path="lazy.pl")
    assert next(it).term == "a"
    assert next(it).term == "b"
    with pytest.raises(PrologSyntaxError) as info:
        next(it)
    assert (info.value.line, info.value.column) == (1, 9)


def test_op_table_copy_is_independent():
    ops = OpTable()
    other = ops.copy()
    other.add(700, "xfx", "===>")
    assert "===>" in other.infix and "===>" not in ops.infix
    ops.add(0, "yfx", "-")
    assert "-" not in ops.infix and other.infix["-"] == (500, "yfx")
    with pytest.raises(PrologSyntaxError):
        Reader(ops=ops).read_term("a - b")

_FRAGMENTS = ["f(", ")", "(", "[", "]", "{", "}", ",", "|", ".", " ", "\n", "a", "X", "_",
              "-", "- ", "1", "0'", "'", '"', "`", ":-", "\\+", "=", "%", "/*", "*/", "0x",
              "1.5", "e", "!", ";", "'q'", "dynamic", "op", "\\", "\t"]


@settings(max_examples=500, deadline=None, derandomize=True)
@given(st.lists(st.sampled_from(_FRAGMENTS), max_size=25).map("".join))
def test_arbitrary_text_gives_terms_or_syntax_errors(text):
    errors: list = []
    for item in Reader().read_clauses(text, path="fuzz.pl", errors=errors):
        assert item.line >= 1 and item.column >= 1
    for e in errors:
        assert isinstance(e, PrologSyntaxError) and e.line >= 1 and e.column >= 1
    try:
        Reader().read_term(text)
    except PrologSyntaxError:
        pass
