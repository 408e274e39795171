"""format/2 directive tables, with error rows."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from iras.logic.errors import PrologError
from iras.logic.format import format_to_string
from iras.logic.reader import read_term_from_text
from iras.logic.terms import PString, Struct, deref, mklist


def fmt(f: str, args: str = "[]") -> str:
    a, _ = read_term_from_text(args + " .")
    return format_to_string(f, a)


DIRECTIVES = [
    ("~w", "[foo]", "foo"),
    ("~w", "['a b']", "a b"),
    ("~q", "['a b']", "'a b'"),
    ("~p", "['A']", "'A'"),
    ("~w", "['$VAR'(1)]", "B"),
    ("~a", "[abc]", "abc"),
    ("~a", "[12]", "12"),
    ("~d", "[42]", "42"),
    ("~d", "[-42]", "-42"),
    ("~2d", "[1234]", "12.34"),
    ("~2d", "[5]", "0.05"),
    ("~2d", "[-5]", "-0.05"),
    ("~0d", "[7]", "7"),
    ("~D", "[1234567]", "1,234,567"),
    ("~D", "[123]", "123"),
    ("~2D", "[1234567]", "12,345.67"),
    ("~D", "[-1234]", "-1,234"),
    ("~s", "[[104, 105]]", "hi"),
    ("~s", "[[h, i]]", "hi"),
    ("~e", "[1.5]", "1.500000e+00"),
    ("~3e", "[12345.0]", "1.234e+04"),
    ("~f", "[2]", "2.000000"),
    ("~3f", "[3.14159]", "3.142"),
    ("~2f", "[100000000000000000000000001]", "100000000000000000000000001.00"),
    ("~0f", "[3.7]", "4"),
    ("~g", "[0.1]", "0.1"),
    ("a~nb", "[]", "a\nb"),
    ("~3n", "[]", "\n\n\n"),
    ("~c", "[65]", "A"),
    ("~3c", "[120]", "xxx"),
    ("~*c", "[3, 0'y]", "yyy"),
    ("~8r", "[255]", "377"),
    ("~16r", "[255]", "ff"),
    ("~16R", "[255]", "FF"),
    ("~2r", "[-5]", "-101"),
    ("~36R", "[35]", "Z"),
    ("~~", "[]", "~"),
    ("~i~w", "[a, b]", "b"),
    ("~w", "hello", "hello"),
    ("~w and ~w", "[a, b]", "a and b"),
    ("no directives", "[]", "no directives"),
    # column stops and fill
    ("~w~t~10|~w", "[abc, def]", "abc       def"),
    ("~t~w~10|", "[right]", "     right"),
    ("~t~w~t~11|", "[mid]", "    mid    "),
    ("~`-t~30|", "[]", "-" * 30),
    ("~`*t~w~8|", "[ab]", "******ab"),
    ("~42t~w~5|", "[ab]", "***ab"),
    ("~t~w~10+", "[a]", "         a"),
    ("~w~t~5+~w~t~5+|", "[ab, cd]", "ab   cd   |"),
    ("~t~d~6|", "[42]", "    42"),
    ("~a~t~15|~a~t~10+~a", "[name, value, x]", "name           value     x"),
    ("abc~8|x", "[]", "abc     x"),
    ("abcdefghij~4|x", "[]", "abcdefghijx"),
    ("ab~nc~t~4|d", "[]", "ab\nc   d"),
    ("~*c~w", "[2, 0'., x]", "..x"),
]


@pytest.mark.parametrize("f,args,expected", DIRECTIVES)
def test_directives(f, args, expected):
    assert fmt(f, args) == expected


ERRORS = [
    ("~d", "[a]", "~d expects an integer argument"),
    ("~d", "[1.5]", "~d expects an integer argument"),
    ("~w ~w", "[a]", "not enough arguments"),
    ("~w", "[a, b]", "too many arguments"),
    ("~z", "[a]", "unknown directive ~z"),
    ("~r", "[5]", "~r requires a radix argument"),
    ("~e", "[abc]", "~e expects a numeric argument"),
    ("~a", "[f(x)]", "~a expects an atomic argument"),
    ("abc~", "[]", "truncated format specification"),
    ("~c", "[-1]", "~c expects a character code"),
]


@pytest.mark.parametrize("f,args,message", ERRORS)
def test_format_errors(f, args, message):
    with pytest.raises(PrologError) as info:
        fmt(f, args)
    t = info.value.term
    assert t.name == "error" and t.args[0].name == "format"
    assert t.args[0].args[0] == message


def test_instantiation_error_on_unbound_argument():
    with pytest.raises(PrologError) as info:
        fmt("~d", "[X]")
    assert info.value.term.args[0] == "instantiation_error"


@pytest.mark.parametrize("f", [
    "~w-~a",
    mklist(ord(c) for c in "~w-~a"),
    mklist(list("~w-~a")),
    PString("~w-~a"),
])
def test_format_text_kinds(f):
    assert format_to_string(f, mklist(["x", "y"])) == "x-y"


def test_single_non_list_argument_and_string_args():
    assert format_to_string("~w", Struct("f", (1,))) == "f(1)"
    assert format_to_string("~s", mklist([PString("abc")])) == "abc"
    assert format_to_string("~a", mklist([PString("abc")])) == "abc"
    assert deref(read_term_from_text("x.")[0]) == "x"

_PIECES = ["~w", "~a", "~d", "~2d", "~D", "~s", "~e", "~3f", "~g", "~n", "~c", "~8r", "~R",
           "~t", "~`-t", "~10|", "~|", "~+", "~5+", "~i", "~*c", "~~", "~", "x", " ", "~q",
           "~p", "~0f", "~z", "\n"]
_ARGS = st.lists(st.sampled_from([0, 7, -3, 255, 2.5, "a", "[]", PString("s"),
                                  mklist([104, 105]), Struct("f", ("x",))]), max_size=4)


@settings(max_examples=400, deadline=None, derandomize=True)
@given(st.lists(st.sampled_from(_PIECES), max_size=8).map("".join), _ARGS)
def test_any_directive_mix_gives_text_or_a_prolog_error(f, args):
    try:
        out = format_to_string(f, mklist(args))
    except PrologError as e:
        assert e.term.name == "error"
    else:
        assert isinstance(out, str)
