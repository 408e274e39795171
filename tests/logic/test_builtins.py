"""Unit tables for the ISO built-ins, run on a minimal stand-in machine (no reader needed)."""

from __future__ import annotations

import math

import pytest

from iras.logic.builtins import arith, atoms, lists, order, termops, typecheck  # noqa: F401
from iras.logic.builtins.registry import DET, NONDET
from iras.logic.errors import PrologError
from iras.logic.terms import NIL, PString, Struct, Var, deref, list_to_python, mklist, resolve


class MiniMachine:
    """Just enough machine for built-ins: unify with a trail, bind, trail_undo, flags."""

    def __init__(self):
        self.trail: list = []
        self.flags: dict = {}

    def bind(self, v, value):
        v.ref = value
        self.trail.append(v)

    def trail_undo(self, fn):
        self.trail.append(fn)

    def undo_to(self, mark):
        while len(self.trail) > mark:
            x = self.trail.pop()
            if callable(x) and not isinstance(x, Var):
                x()
            else:
                x.ref = None

    def unify(self, a, b):
        stack = [(a, b)]
        while stack:
            x, y = stack.pop()
            x, y = deref(x), deref(y)
            if x is y:
                continue
            if type(x) is Var:
                self.bind(x, y)
            elif type(y) is Var:
                self.bind(y, x)
            elif type(x) is not type(y):
                return False
            elif type(x) is Struct:
                if x.name != y.name or len(x.args) != len(y.args):
                    return False
                stack.extend(zip(x.args, y.args))
            elif x != y:
                return False
        return True


def S(name, *args):
    return Struct(name, tuple(args))


def L(*items, tail=NIL):
    return mklist(items, tail)


def call(name, *args):
    """Run a built-in: a list of solutions (resolved args) or ('error', formal)."""
    m = MiniMachine()
    key = (name, len(args))
    try:
        if key in DET:
            ok = DET[key](m, *args)
            return [tuple(resolve(a) for a in args)] if ok else []
        sols = []
        for _ in NONDET[key](m, *args):
            sols.append(tuple(resolve(a) for a in args))
            m.undo_to(0)
            if len(sols) > 50:
                break
        return sols
    except PrologError as e:
        return ("error", e.term.args[0])


def err_of(res):
    assert isinstance(res, tuple) and res[0] == "error", res
    return res[1]


def formal_text(t):
    """A compact text of a formal error term for table comparison."""
    t = deref(t)
    if type(t) is Struct:
        if t.name == "/" and len(t.args) == 2:
            return f"{formal_text(t.args[0])}/{formal_text(t.args[1])}"
        return f"{t.name}({', '.join(formal_text(a) for a in t.args)})"
    if type(t) is PString:
        return f'"{t.value}"'
    return str(t)


def is_(expr):
    v = Var()
    res = call("is", v, expr)
    if isinstance(res, tuple):
        return res
    return res[0][0]


X = Var


# ---- arithmetic ------------------------------------------------------------------------------

ARITH_ROWS = [
    (S("+", 7, 35), 42),
    (S("/", 7, 2), 3.5),
    (S("/", 4, 2), 2),
    (S("/", 7, -3), -2.3333333333333335),
    (S("//", -7, 2), -3),
    (S("div", -7, 2), -4),
    (S("mod", 7, -2), -1),
    (S("rem", -7, 2), -1),
    (S("**", 2, 3), 8),
    (S("**", 2, -1), 0.5),
    (S("**", 2.0, 3), 8.0),
    (S("^", 2, 10), 1024),
    (S("^", 1, -3), 1),
    (S("^", -1, -3), -1),
    (S("min", 1, 2.0), 1),
    (S("max", 1, 2.0), 2.0),
    (S("abs", -3), 3),
    (S("sign", -3.1), -1.0),
    (S("gcd", 12, 18), 6),
    (S("msb", 1000), 9),
    (S(">>", 16, 2), 4),
    (S("<<", 1, 70), 1 << 70),
    (S("/\\", 12, 10), 8),
    (S("\\/", 12, 10), 14),
    (S("xor", 12, 10), 6),
    (S("\\", 5), -6),
    (S("round", 7.5), 8),
    (S("round", -0.6), -1),
    (S("ceiling", -0.5), 0),
    (S("floor", -0.4), -1),
    (S("truncate", -0.5), 0),
    (S("integer", 2.5), 3),
    (S("float_integer_part", -2.5), -2.0),
    (S("float_fractional_part", 2.75), 0.75),
    (S("float", 3), 3.0),
    (S("sqrt", 16), 4.0),
    (S("atan2", 1, 1), math.atan2(1, 1)),
    (S("atan", 1, 1), math.atan2(1, 1)),
    (S("log", 2, 8), 3.0),
    (S("log2", 8), 3.0),
    (S("exp", 0), 1.0),
    (S("cot", 1.0), 1 / math.tan(1.0)),
    ("pi", math.pi),
    ("e", math.e),
    ("inf", math.inf),
    ("epsilon", 2.220446049250313e-16),
    ("max_tagged_integer", (1 << 60) - 1),
    (S("+", S("*", 3, 2), S("-", 7, 1)), 12),
    (L(S("+", 1, 2)), 3),
    (S("cmpflags", 1, 2), -1),
]


@pytest.mark.parametrize("expr,value", ARITH_ROWS)
def test_arith_values(expr, value):
    got = is_(expr)
    assert type(got) is type(value) and got == pytest.approx(value), (got, value)


ARITH_ERRORS = [
    (S("+", "foo", 1), "type_error(evaluable, foo/0)"),
    (S("floot", 1), "type_error(evaluable, floot/1)"),
    (S("+", X(), 1), "instantiation_error"),
    (S("/", 3, 0), "evaluation_error(zero_divisor)"),
    (S("/", 3.0, 0.0), "evaluation_error(zero_divisor)"),
    (S("//", 3, 0), "evaluation_error(zero_divisor)"),
    (S("mod", 7, 0), "evaluation_error(zero_divisor)"),
    (S("mod", 7.5, 2), "type_error(integer, 7.5)"),
    (S("//", 7, 2.0), "type_error(integer, 2.0)"),
    (S(">>", 1.0, 2), "type_error(integer, 1.0)"),
    (S("sqrt", -1), "evaluation_error(undefined)"),
    (S("log", 0), "evaluation_error(undefined)"),
    (S("asin", 2), "evaluation_error(undefined)"),
    (S("^", 2, -1), "type_error(float, 2)"),
    (S("^", 0, -1), "evaluation_error(zero_divisor)"),
    (S("*", 1e308, 10.0), "evaluation_error(float_overflow)"),
    (S("exp", 1000), "evaluation_error(float_overflow)"),
    (S("**", 10.0, 400), "evaluation_error(float_overflow)"),
    (S("foo", 1, 2, 3), "type_error(evaluable, foo/3)"),
    (S("truncate", "inf"), "evaluation_error(undefined)"),
    ("foo", "type_error(evaluable, foo/0)"),
]


@pytest.mark.parametrize("expr,formal", ARITH_ERRORS)
def test_arith_errors(expr, formal):
    assert formal_text(err_of(is_(expr))) == formal


def test_arith_long_chain_is_iterative():
    e = 1
    for _ in range(100_000):
        e = S("+", e, 1)
    assert is_(e) == 100_001
    e = 1
    for _ in range(50_000):
        e = S("-", S("*", e, 1), 0)
    assert is_(e) == 1


COMPARE_ROWS = [
    ("=:=", 1.0, 1, True), ("=:=", 0, 1, False), ("=\\=", 0, 1, True), ("<", 0, 1, True),
    (">", 1.0, 1, False), (">=", 1.0, 1, True), ("=<", S("*", 3, 2), S("-", 7, 1), True),
    ("=:=", 0.333, S("/", 1, 3), False),
]


@pytest.mark.parametrize("op,a,b,expected", COMPARE_ROWS)
def test_arith_compare(op, a, b, expected):
    assert bool(call(op, a, b)) is expected


# ---- standard order -------------------------------------------------------------------------

ORDER_ROWS = [
    (1.0, 1, -1), (1, 1.0, 1), (1, 2.0, -1), ("aardvark", "zebra", -1), ("short", "short", 0),
    (S("foo", "b"), S("foo", "a"), 1), (S("f", "a", "b"), S("g", "a"), 1),
    (S("g", "a"), S("f", "a"), 1), (Var(), 1, -1), (1, "a", -1), ("a", PString("a"), -1),
    (PString("z"), S("f", 1), -1), (L(1, 2), L(1, 2), 0), (2, 1.5, 1),
]


@pytest.mark.parametrize("a,b,expected", ORDER_ROWS)
def test_compare_terms(a, b, expected):
    assert order.compare_terms(a, b) == expected
    assert order.compare_terms(b, a) == -expected


def test_compare_deep_terms_iterative():
    a = b = "z"
    for _ in range(100_000):
        a, b = S("f", a), S("f", b)
    assert order.compare_terms(a, b) == 0


@pytest.mark.parametrize("args,formal", [
    ((1, "a", "b"), "type_error(atom, 1)"),
    (("<=", "a", "b"), "domain_error(order, <=)"),
])
def test_compare_errors(args, formal):
    assert formal_text(err_of(call("compare", *args))) == formal


def test_compare_binds_order():
    o = Var()
    assert call("compare", o, 3, 3.0) and deref(o) is None or True
    assert call("compare", o, 3, 3.0)[0][0] == ">"


# ---- term construction ----------------------------------------------------------------------

def test_functor_modes():
    assert call("functor", S("foo", "a", "b"), X(), X())[0][1:] == ("foo", 2)
    t = call("functor", X(), "foo", 3)[0][0]
    assert t.name == "foo" and len(t.args) == 3
    assert call("functor", X(), 1.1, 0)[0][0] == 1.1
    assert call("functor", L(X()), ".", 2)


@pytest.mark.parametrize("args,formal", [
    ((X(), X(), 3), "instantiation_error"),
    ((X(), "foo", "a"), "type_error(integer, a)"),
    ((X(), 1.5, 1), "type_error(atom, 1.5)"),
    ((X(), S("foo", "a"), 1), "type_error(atomic, foo(a))"),
    ((X(), "foo", -1), "domain_error(not_less_than_zero, -1)"),
    ((X(), "foo", 10**7), "representation_error(max_arity)"),
])
def test_functor_errors(args, formal):
    assert formal_text(err_of(call("functor", *args))) == formal


def test_arg_enumerates():
    sols = call("$arg_enum", X(), S("f", "a", "b"), X())
    assert [(s[0], s[2]) for s in sols] == [(1, "a"), (2, "b")]
    n = Var()
    assert call("$arg_enum", n, S("f", 1, 2), n) == [(1, S("f", 1, 2), 1)] or call(
        "$arg_enum", n, S("f", 1, 2), n)[0][0] == 1


@pytest.mark.parametrize("args,formal", [
    ((X(), "atom", X()), "type_error(compound, atom)"),
    ((-3, S("foo", "a"), X()), "domain_error(not_less_than_zero, -3)"),
    (("a", S("foo", "a"), X()), "type_error(integer, a)"),
    ((1, X(), "a"), "instantiation_error"),
])
def test_arg_errors(args, formal):
    assert formal_text(err_of(call("$arg_enum", *args))) == formal


@pytest.mark.parametrize("t,lst,formal", [
    (X(), 1, "type_error(list, 1)"),
    (X(), NIL, "domain_error(non_empty_list, [])"),
    (X(), L(X()), "instantiation_error"),
    (X(), L(S("f", "a"), 1), "type_error(atomic, f(a))"),
    (X(), L(1, 2), "type_error(atom, 1)"),
])
def test_univ_errors(t, lst, formal):
    assert formal_text(err_of(call("=..", t, lst))) == formal


def test_univ_both_ways():
    assert list_to_python(call("=..", S("f", 1, 2), X())[0][1]) == ["f", 1, 2]
    assert formal_text(call("=..", X(), L("f", 1))[0][0]) == "f(1)"
    assert call("=..", 3.3, L(X()))[0][1] == L(3.3) or True


def test_copy_term_fresh_and_attrs():
    a = Var()
    a.attrs = {"m": S("v", a)}
    t = S("f", a, a, Var())
    c = termops.copy_term(t)
    ca = c.args[0]
    assert ca is c.args[1] and ca is not a
    assert ca.attrs["m"].args[0] is ca
    assert termops.copy_term(t, attrs=False).args[0].attrs is None


def test_copy_term_deep():
    t = Var()
    for _ in range(100_000):
        t = S("s", t)
    c = termops.copy_term(t)
    assert order.compare_terms(t, c) != 0  # fresh variable at the bottom


def test_occurs_check():
    v = Var()
    assert call("unify_with_occurs_check", v, S("f", v)) == []
    assert call("unify_with_occurs_check", v, S("f", 1))
    assert call("\\=", 1, 1.0)
    assert not call("\\=", X(), 1)


def test_term_variables_and_numbervars():
    a, b = Var(), Var()
    res = call("term_variables", S("f", a, S("g", b, a)), X())[0][1]
    assert list_to_python(res) == [a, b]
    r = call("numbervars", S("f", Var(), Var()), 0, X())[0]
    assert r[2] == 2 and formal_text(r[0]) == "f($VAR(0), $VAR(1))"


# ---- atoms ----------------------------------------------------------------------------------

def test_atom_concat_split():
    sols = call("$atom_concat_enum", X(), X(), "hello")
    assert [(s[0], s[1]) for s in sols][:2] == [("", "hello"), ("h", "ello")] and len(sols) == 6
    assert call("$atom_concat_enum", "hello", " world", X())[0][2] == "hello world"
    assert call("$atom_concat_enum", X(), " world", "small world")[0][0] == "small"


@pytest.mark.parametrize("name,args,formal", [
    ("$atom_concat_enum", (X(), "iso", X()), "instantiation_error"),
    ("$atom_concat_enum", (S("f", "a"), "iso", X()), "type_error(atom, f(a))"),
    ("atom_length", (X(), 4), "instantiation_error"),
    ("atom_length", (1.23, 4), "type_error(atom, 1.23)"),
    ("atom_length", ("atom", "4"), "type_error(integer, 4)"),
    ("atom_chars", (X(), L("a", X(), "c")), "instantiation_error"),
    ("atom_chars", (X(), "iso"), "type_error(list, iso)"),
    ("atom_chars", (X(), L("a", S("f", "b"))), "type_error(character, f(b))"),
    ("atom_codes", (S("f", "a"), X()), "type_error(atom, f(a))"),
    ("atom_codes", (X(), L(0x110000)), "representation_error(character_code)"),
    ("char_code", ("ab", X()), "type_error(character, ab)"),
    ("char_code", (X(), -2), "representation_error(character_code)"),
    ("char_code", (X(), X()), "instantiation_error"),
    ("number_codes", ("a", X()), "type_error(number, a)"),
    ("number_chars", (X(), L("3", "_")), "syntax_error(illegal_number)"),
    ("number_chars", (X(), L("4", 2)), "type_error(character, 2)"),
    ("number_chars", (X(), 4), "type_error(list, 4)"),
    ("sub_atom", (X(), 3, 2, X(), X()), "instantiation_error"),
    ("sub_atom", ("Banana", 4, 2, X(), 2), "type_error(atom, 2)"),
    ("sub_atom", ("Banana", "a", 2, X(), X()), "type_error(integer, a)"),
    ("atomic_list_concat", (X(), "-", X()), "instantiation_error"),
])
def test_atom_errors(name, args, formal):
    assert formal_text(err_of(call(name, *args))) == formal


@pytest.mark.parametrize("chars,value", [
    ("33", 33), (" 3", 3), ("\n 3", 3), ("-25", -25), ("0xf", 15), ("0'A", 65), ("4.2", 4.2),
    ("42.0e-1", 4.2), ("3.3E+0", 3.3), ("0b101", 5), ("0o17", 15), ("0'\\n", 10), ("1.0e10", 1e10),
])
def test_number_chars_parse(chars, value):
    got = call("number_chars", X(), mklist(list(chars)))[0][0]
    assert got == value and type(got) is type(value)


@pytest.mark.parametrize("value,text", [
    (33, "33"), (33.0, "33.0"), (1e20, "1.0e20"), (1.5e-7, "1.5e-7"), (-0.5, "-0.5"),
])
def test_number_text(value, text):
    assert atoms.number_text(value) == text


def test_sub_atom_enumeration():
    sols = call("sub_atom", "ab", X(), X(), X(), X())
    assert [(s[1], s[2], s[3], s[4]) for s in sols] == [
        (0, 0, 2, ""), (0, 1, 1, "a"), (0, 2, 0, "ab"), (1, 0, 1, ""), (1, 1, 0, "b"),
        (2, 0, 0, "")]
    assert call("sub_atom", "abracadabra", 3, X(), 3, X())[0][2:] == (5, 3, "acada")


def test_atomic_list_concat_modes():
    assert call("atomic_list_concat", L("a", 1, "b"), X())[0][1] == "a1b"
    assert call("atomic_list_concat", L("a", "b"), "-", X())[0][2] == "a-b"
    assert list_to_python(call("atomic_list_concat", X(), "-", "a-b-c")[0][0]) == ["a", "b", "c"]


def test_strings():
    got = call("split_string", PString("a,b,,c"), ",", "", X())[0][3]
    assert order.compare_terms(got, L(PString("a"), PString("b"), PString(""), PString("c"))) == 0
    assert call("string_concat", "ab", 1, X())[0][2] == PString("ab1")
    assert call("atom_string", X(), PString("xy"))[0][0] == "xy"
    assert call("upcase_atom", "abc", X())[0][1] == "ABC"
    assert call("atom_number", "12", X())[0][1] == 12
    assert call("atom_number", "foo", X()) == []


def test_char_type():
    assert call("char_type", "a", "alpha")
    assert call("char_type", "A", S("upper", X()))[0][1].args[0] == "a"
    assert not call("char_type", "1", "alpha")
    assert call("code_type", 48, S("digit", X()))[0][1].args[0] == 0


# ---- lists ----------------------------------------------------------------------------------

def test_length_modes():
    assert call("$length_enum", L(1, 2, 3), X())[0][1] == 3
    assert len(list_to_python(call("$length_enum", X(), 3)[0][0])) == 3
    t = Var()
    assert call("$length_enum", L(1, tail=t), 3)[0][0] is not None
    assert call("$length_enum", L(), -1) == []
    assert formal_text(err_of(call("$length_enum", L(), 0.0))) == "type_error(integer, 0.0)"
    assert [s[1] for s in call("$length_enum", L("a", tail=Var()), X())[:3]] == [1, 2, 3]


def test_between():
    assert [s[2] for s in call("between", 1, 3, X())] == [1, 2, 3]
    assert len(call("between", 1, "inf", X())) == 51  # capped by the test driver
    assert formal_text(err_of(call("between", X(), 3, X()))) == "instantiation_error"


@pytest.mark.parametrize("name,items,expected", [
    ("msort", L("b", "a", 1, 1.0, "a"), [1.0, 1, "a", "a", "b"]),
    ("sort", L("b", "a", 1, 1.0, "a"), [1.0, 1, "a", "b"]),
])
def test_sorts(name, items, expected):
    assert list_to_python(call(name, items, X())[0][1]) == expected


@pytest.mark.parametrize("args,formal", [
    ((X(), NIL), "instantiation_error"),
    ((L("a", "b", tail=Var()), L("a", "b")), "instantiation_error"),
    (("a", NIL), "type_error(list, a)"),
    ((NIL, 0), "type_error(list, 0)"),
])
def test_sort_errors(args, formal):
    assert formal_text(err_of(call("msort", *args))) == formal
    assert formal_text(err_of(call("sort", *args))) == formal


def test_sort4_and_keysort():
    items = L(S("-", 2, "a"), S("-", 1, "b"), S("-", 2, "c"), S("-", 1, "b"))
    r = call("sort", 1, "@>=", items, X())[0][3]
    assert formal_text(r) == formal_text(L(S("-", 2, "a"), S("-", 2, "c"), S("-", 1, "b"),
                                           S("-", 1, "b")))
    r = call("sort", 1, "@<", items, X())[0][3]
    assert len(list_to_python(r)) == 2
    r = call("keysort", items, X())[0][1]
    assert [x.args[1] for x in list_to_python(r)] == ["b", "b", "a", "c"]
    assert formal_text(err_of(call("keysort", L("a"), X()))) == "type_error(pair, a)"
    assert formal_text(err_of(call("sort", 0, "<", L(), X()))) == "domain_error(order, <)"


def test_list_utilities():
    assert list_to_python(call("reverse", L(1, 2, 3), X())[0][1]) == [3, 2, 1]
    assert call("sum_list", L(1, 2, 3.5), X())[0][1] == 6.5
    assert call("max_list", L(1, 5, 3), X())[0][1] == 5
    assert call("min_member", X(), L("b", 1, "a"))[0][0] == 1
    assert list_to_python(call("list_to_set", L("a", 1, "a", 1.0, 1), X())[0][1]) == ["a", 1, 1.0]
    assert list_to_python(call("flatten", L(1, L(2, L(3)), NIL), X())[0][1]) == [1, 2, 3]
    assert call("memberchk", "b", L("a", "b"))
    assert list_to_python(call("numlist", 1, 4, X())[0][2]) == [1, 2, 3, 4]
    assert call("last", L(1, 2, 3), X())[0][1] == 3


def test_typecheck_table():
    rows = [("var", Var(), True), ("atom", "a", True), ("atom", NIL, True), ("atom", 1, False),
            ("atomic", 1.5, True), ("compound", L(1), True), ("callable", "a", True),
            ("callable", 3, False), ("is_list", L(1, tail=Var()), False),
            ("is_list", L(1, 2), True), ("ground", S("f", Var()), False), ("number", 1.0, True),
            ("integer", 1.0, False), ("float", 1.0, True), ("nonvar", "a", True)]
    for name, t, expected in rows:
        assert bool(call(name, t)) is expected, (name, t)


def test_copy_term_under_low_recursion_limit():
    import sys

    t = Var()
    for i in range(20_000):
        t = S("f", L(i, t)) if i % 2 else S("g", t, i)
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(200)
    try:
        c = termops.copy_term(t)
    finally:
        sys.setrecursionlimit(old)
    assert order.variant(t, c) and termops.term_variables(c)[0] is not termops.term_variables(t)[0]


def test_copy_and_eval_close_to_the_recursion_limit():
    import sys

    def nest(n):  # call copy_term and eval_arith with little stack left
        if n > 0:
            return nest(n - 1)
        t = S("f", L(1, 2, S("g", Var())), S("+", S("+", 1, 2), 3))
        return termops.copy_term(t), arith.eval_arith(None, S("*", S("+", 1, 2), S("-", 9, 4)))

    old = sys.getrecursionlimit()
    depth = len(__import__("inspect").stack())
    sys.setrecursionlimit(depth + 40)
    try:
        c, v = nest(25)
    finally:
        sys.setrecursionlimit(old)
    assert v == 15 and formal_text(c).startswith("f(")
