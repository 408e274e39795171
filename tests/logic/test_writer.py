"""Writer tables (write, writeq, write_canonical, max_depth) and the writeq/read round trip."""

from __future__ import annotations

import sys

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from iras.logic.ops import OpTable
from iras.logic.reader import Reader
from iras.logic.terms import Blob, PString, Struct, Var, deref, mklist
from iras.logic.writer import atom_needs_quotes, format_float, term_to_text


def read(text: str, ops: OpTable | None = None):
    return Reader(ops=ops or OpTable()).read_term(text)


def variant_key(t) -> str:
    """Plain functional text of a term with variables numbered by first occurrence."""
    out: list[str] = []
    names: dict[int, str] = {}
    stack = [t]
    while stack:
        x = stack.pop()
        if isinstance(x, tuple):
            out.append(x[0])
            continue
        x = deref(x)
        if type(x) is Var:
            out.append(names.setdefault(id(x), f"_{len(names)}"))
        elif type(x) is Struct:
            out.append(repr(x.name) + "(")
            stack.append((")",))
            for i in range(len(x.args) - 1, -1, -1):
                stack.append(x.args[i])
                if i:
                    stack.append((",",))
        elif type(x) is float:
            out.append("f" + x.hex())
        else:
            out.append(f"{type(x).__name__}:{x!r}")
    return "".join(out)


WRITEQ = [
    ("1+2", "1+2"),
    ("a:-b,c", "a:-b,c"),
    ("(a:-b):-c", "(a:-b):-c"),
    ("X is 1+2", "A is 1+2"),
    ("-(1)", "-(1)"),
    ("-(-1)", "- -1"),
    ("-(-(1))", "- -(1)"),
    ("1-(-1)", "1- -1"),
    ("1-(-(1))", "1- -(1)"),
    ("-a", "-a"),
    ("-(-(a))", "- -a"),
    ("-(1+2)", "-(1+2)"),
    ("-(1^2)", "- 1^2"),
    ("(-1)^2", "-1^2"),
    ("\\+ (a,b)", "\\+ (a,b)"),
    ("\\+a", "\\+a"),
    ("f((a,b))", "f((a,b))"),
    ("f((a:-b))", "f((a:-b))"),
    ("[(a:-b)]", "[(a:-b)]"),
    ("[a,b|c]", "[a,b|c]"),
    ("{a,b}", "{a,b}"),
    ("'{}'(x)", "{x}"),
    ("'{}'(x,y)", "'{}'(x,y)"),
    ("'[]'(x)", "'[]'(x)"),
    ("[]", "[]"),
    ("{}", "{}"),
    ("'hello world'", "'hello world'"),
    ("'\\n'", "'\\n'"),
    ("'\\\\'", "\\"),
    ("'it''s'", "'it\\'s'"),
    ("''", "''"),
    ("'ABC'", "'ABC'"),
    ("'.'", "'.'"),
    ("'/*'", "'/*'"),
    ("f(',', '|', ;, !)", "f(',','|',;,!)"),
    ("f(-)", "f(-)"),
    ("[-]", "[-]"),
    ("a = \\+", "a=(\\+)"),
    ("(-) = a", "(-)=a"),
    ("- (-)", "-(-)"),
    ("p :- \\+ q, !", "p:- \\+q,!"),
    ("a- (b:-c)", "a-(b:-c)"),
    ("1-2-3", "1-2-3"),
    ("1-(2-3)", "1-(2-3)"),
    ("2^3^4", "2^3^4"),
    ("(2^3)^4", "(2^3)^4"),
    ("a rem b", "a rem b"),
    (":- dynamic foo/1", ":-dynamic foo/1"),
    ("(a|b)", "a|b"),
    ("f((a|b))", "f((a|b))"),
    ("f(a;b)", "f((a;b))"),
    ("- =(a,b,c)", "- =(a,b,c)"),
    ("f('$VAR'(0), '$VAR'(25), '$VAR'(26), '$VAR'(53))", "f(A,Z,A1,B2)"),
    ("'$VAR'('Foo')", "Foo"),
    ("1.0", "1.0"),
    ("1.5e-7", "1.5e-7"),
    ("1.0e22", "1.0e22"),
    ("-0.0", "-0.0"),
    ("123456789012345678901234567890", "123456789012345678901234567890"),
    ("'\\x1\\'", "'\\x1\\'"),
    ("'\\t'", "'\\t'"),
    ("écrit", "écrit"),
    ("'Écrit'", "'Écrit'"),
]


@pytest.mark.parametrize("text,expected", WRITEQ)
def test_writeq(text, expected):
    t, names = read(text)
    assert term_to_text(t, quoted=True, var_names={v: n for n, v in
                                                   zip("ABC", names.values())}) == expected


CANONICAL = [
    ("1+2", "+(1,2)"),
    ("a:-b,c", ":-(a,','(b,c))"),
    ("[a,b]", "[a,b]"),
    ("'$VAR'(1)", "'$VAR'(1)"),
    ("{a}", "{a}"),
    ("-(1)", "-(1)"),
    ("- a", "-(a)"),
    ("'hello world'(x)", "'hello world'(x)"),
    ("f(A, B, A)", "f(A,B,A)"),
]


@pytest.mark.parametrize("text,expected", CANONICAL)
def test_write_canonical(text, expected):
    t, names = read(text)
    assert term_to_text(t, quoted=True, ignore_ops=True, numbervars=False,
                        var_names=names) == expected


WRITE = [
    ("'hello world'", "hello world"),
    ("'it''s'", "it's"),
    ("f('A', b)", "f(A,b)"),
    ("'\\n'", "\n"),
    ("X = Y", "_G=_G"),
    ("'$VAR'(3)", "D"),
    ("a:b:c", "a:b:c"),
]


@pytest.mark.parametrize("text,expected", WRITE)
def test_write(text, expected):
    t, _ = read(text)
    out = term_to_text(t)
    if expected == "_G=_G":
        assert out.startswith("_G") and "=_G" in out
    else:
        assert out == expected


def test_pstring_blob_and_var_names():
    assert term_to_text(PString('a"b')) == 'a"b'
    assert term_to_text(PString('a"b'), quoted=True) == '"a\\"b"'
    assert term_to_text(Blob(object())).startswith("<blob object")
    v = Var()
    assert term_to_text(v) == f"_G{v.serial}"
    assert term_to_text(Struct("f", (v,)), var_names={"X": v}) == "f(X)"


def test_max_depth():
    t, _ = read("[1,2,3,4,5,6]")
    assert term_to_text(t, max_depth=3) == "[1,2,3|...]"
    t, _ = read("f(g(h(i(j))))")
    assert term_to_text(t, max_depth=2) == "f(g(...))"


@pytest.mark.parametrize("value,text", [
    (1.0, "1.0"), (0.1, "0.1"), (1e16, "1.0e16"), (1.5e-7, "1.5e-7"), (-2.5, "-2.5"),
    (float("inf"), "1.0Inf"), (float("-inf"), "-1.0Inf"), (1e300, "1.0e300"),
])
def test_format_float(value, text):
    assert format_float(value) == text
    assert read(text)[0] == value


@pytest.mark.parametrize("atom,quote", [
    ("abc", False), ("aBc_1", False), ("[]", False), ("!", False), (";", False),
    ("{}", False), ("+", False), ("=..", False), ("\\", False), (",", True), ("|", True),
    ("A", True), ("_a", True), ("1a", True), ("a b", True), ("", True), (".", True),
    ("/*", True), ("é", False),
])
def test_atom_quoting(atom, quote):
    assert atom_needs_quotes(atom) is quote


def test_deep_and_long_terms_under_low_recursion_limit():
    n = 100_000
    deep = "a"
    for _ in range(n):
        deep = Struct("f", (deep,))
    lst = mklist(range(n))
    ops = "a"
    for _ in range(n):
        ops = Struct("-", (ops, 1))
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(300)
    try:
        t1 = term_to_text(deep)
        t2 = term_to_text(lst)
        t3 = term_to_text(ops)
        back = Reader().read_term(t1)[0]
    finally:
        sys.setrecursionlimit(old)
    assert t1 == "f(" * n + "a" + ")" * n
    assert t2 == "[" + ",".join(map(str, range(n))) + "]"
    assert t3 == "a" + "-1" * n
    depth = 0
    while type(back) is Struct:
        depth, back = depth + 1, back.args[0]
    assert depth == n


# -- the writeq / read round trip ------------------------------------------------------------

AWKWARD_ATOMS = [
    "a", "foo", "[]", "{}", "!", ";", ",", "|", "-", "+", "\\", "\\+", ":-", "=", "=..", "'",
    "''", "", " ", "a b", "A", "_x", "é", "Ω", ".", "/*", "%", "\n", "\t", "\\n", "\x01",
    "dynamic", "is", "mod", "$", "?", "*->", "-->", "^", "**", "'\"`", "0", "end_of_file",
]
OP_NAMES = [",", ";", "|", "->", ":-", "=", "-", "+", "*", "^", "**", "\\+", "is", "mod", ":",
            "dynamic", "?-", "\\", "$", "?", "=..", "-->", "rem", "xor", "@<"]


def _terms():
    var_pool = [Var() for _ in range(3)]
    leaves = st.one_of(
        st.sampled_from(AWKWARD_ATOMS),
        st.integers(min_value=-(10 ** 30), max_value=10 ** 30),
        st.floats(allow_nan=False, allow_infinity=True),
        st.sampled_from(var_pool),
        st.text(max_size=4).map(PString),
    )

    def extend(children):
        return st.one_of(
            st.tuples(st.sampled_from(OP_NAMES), children, children).map(
                lambda x: Struct(x[0], (x[1], x[2]))),
            st.tuples(st.sampled_from(OP_NAMES), children).map(
                lambda x: Struct(x[0], (x[1],))),
            st.tuples(st.sampled_from(AWKWARD_ATOMS), st.lists(children, min_size=1,
                                                                max_size=3)).map(
                lambda x: Struct(x[0], tuple(x[1]))),
            st.tuples(st.lists(children, max_size=3), children).map(lambda x: mklist(*x)),
            children.map(lambda x: Struct("{}", (x,))),
        )

    return st.recursive(leaves, extend, max_leaves=12)


@settings(max_examples=600, deadline=None, derandomize=True)
@given(_terms())
def test_writeq_read_round_trip(term):
    text = term_to_text(term, quoted=True, numbervars=False)
    back, _ = Reader(flags={"double_quotes": "string"}).read_term(text + " .")
    assert variant_key(back) == variant_key(term), text


@settings(max_examples=300, deadline=None, derandomize=True)
@given(_terms())
def test_write_canonical_read_round_trip(term):
    text = term_to_text(term, quoted=True, ignore_ops=True, numbervars=False)
    back, _ = Reader(flags={"double_quotes": "string"}).read_term(text + " .")
    assert variant_key(back) == variant_key(term), text


PORTRAY = [
    ("foo(a, [1,2], f(X, X), Y)", "foo(a, [1, 2], f(A, A), _).\n"),
    ("(a :- true)", "a.\n"),
    (":- dynamic foo/1", ":- dynamic foo/1.\n"),
    ("(foo(X, Y) :- bar(X), baz(Y))", "foo(A, B) :-\n    bar(A),\n    baz(B).\n"),
    ("(p(X) :- (q(X) -> r ; s, t), \\+ u)",
     "p(A) :-\n    (   q(A)\n    ->  r\n    ;   s,\n        t\n    ),\n    \\+u.\n"),
    ("(p :- (a ; b ; c))", "p :-\n    (   a\n    ;   b\n    ;   c\n    ).\n"),
    ("(p :- (a *-> b ; c))", "p :-\n    (   a\n    *-> b\n    ;   c\n    ).\n"),
    ("x = -", "x=(-).\n"),
]


@pytest.mark.parametrize("text,expected", PORTRAY)
def test_portray_clause(text, expected):
    from iras.logic.writer_clause import portray_clause_text

    t, _ = read(text)
    out = portray_clause_text(t)
    assert out == expected
    back, _ = read(out)
    assert portray_clause_text(back) == out  # reads back as the clause it shows


def test_spacing_next_argument():
    t, _ = read("f(a, [b, c|d], 'x y')")
    assert term_to_text(t, quoted=True, spacing=True) == "f(a, [b, c|d], 'x y')"


def _custom_ops() -> OpTable:
    ops = OpTable()
    ops.add(200, "xf", "++")
    ops.add(190, "yf", "!!!")
    ops.add(700, "xfx", "===>")
    ops.add(100, "fy", "say")
    ops.add(1200, "xfx", "<==")
    ops.add(300, "fx", "@@")
    ops.add(650, "yfx", "then")
    return ops


CUSTOM_NAMES = ["++", "!!!", "===>", "say", "<==", "@@", "then", "-", "=", ",", "|", ";"]


def _custom_terms():
    leaves = st.one_of(st.sampled_from(CUSTOM_NAMES + ["a", "[]", "B c"]),
                       st.integers(min_value=-3, max_value=3), st.just(Var()))
    return st.recursive(leaves, lambda ch: st.one_of(
        st.tuples(st.sampled_from(CUSTOM_NAMES), ch, ch).map(lambda x: Struct(x[0], x[1:])),
        st.tuples(st.sampled_from(CUSTOM_NAMES), ch).map(lambda x: Struct(x[0], x[1:])),
        st.lists(ch, min_size=1, max_size=2).map(mklist),
    ), max_leaves=10)


@settings(max_examples=400, deadline=None, derandomize=True)
@given(_custom_terms())
def test_round_trip_with_user_operators(term):
    ops = _custom_ops()
    text = term_to_text(term, quoted=True, ops=ops)
    back, _ = Reader(ops=ops).read_term(text + " .")
    assert variant_key(back) == variant_key(term), text
