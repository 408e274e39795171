"""Atoms, characters, codes, numbers as text and SWI strings (ISO 8.16, SWI 5.2)."""

from __future__ import annotations

import math
import re

from iras.logic.bigint import int_from_text, text_from_int
from iras.logic.builtins.registry import charge, det, nondet
from iras.logic.builtins.termops import public_context, try_unify
from iras.logic.builtins.text_cells import cells_from_text, cells_skeleton
from iras.logic.builtins.typecheck import list_skeleton
from iras.logic.errors import (
    PrologError,
    domain_error,
    err,
    instantiation_error,
    representation_error,
    type_error,
)
from iras.logic.machine import LimitExceeded
from iras.logic.terms import NIL, PString, Struct, Var, deref, mklist

MAX_CODE = 0x10FFFF


# ---- numbers as text -----------------------------------------------------------------

def format_float(f: float) -> str:
    """Shortest round-trip text of a float in Prolog syntax (always with a dot)."""
    if math.isnan(f):
        return "nan"
    if math.isinf(f):
        return "inf" if f > 0 else "-inf"
    r = repr(f)
    if "e" in r:
        mant, exp = r.split("e")
        if "." not in mant:
            mant += ".0"
        sign = "-" if exp.startswith("-") else ""
        return f"{mant}e{sign}{exp.lstrip('+-').lstrip('0') or '0'}"
    if "." not in r:
        r += ".0"
    return r


def number_text(n) -> str:
    return text_from_int(n) if type(n) is int else format_float(n)


_LAYOUT = " \t\n\r\v\f"
_FLOAT = re.compile(r"[0-9]+\.[0-9]+(?:[eE][+-]?[0-9]+)?|[0-9]+[eE][+-]?[0-9]+")
_INT = re.compile(r"[0-9]+")
_ESCAPES = {"n": 10, "t": 9, "r": 13, "a": 7, "b": 8, "f": 12, "v": 11, "0": 0, "\\": 92,
            "'": 39, '"': 34, "`": 96, "e": 27, "s": 32}


def _syntax(what="illegal_number"):
    return err(Struct("syntax_error", (what,)))


def parse_number(s: str):
    """Parse Prolog number syntax (leading layout and a sign allowed); raise syntax_error."""
    i = 0
    while i < len(s) and (s[i] in _LAYOUT or s[i] == "%"):
        if s[i] == "%":
            j = s.find("\n", i)
            i = len(s) if j < 0 else j + 1
        else:
            i += 1
    if s.startswith("/*", i):
        j = s.find("*/", i + 2)
        if j >= 0:
            return parse_number(s[j + 2:])
    neg = False
    if i < len(s) and s[i] in "-+":
        neg = s[i] == "-"
        i += 1
    body = s[i:]
    if not body:
        raise _syntax("end_of_file")
    v = _parse_unsigned(body)
    return -v if neg else v


def _parse_unsigned(b: str):
    if b[0] == "0" and len(b) > 1:
        k = b[1]
        base = {"x": 16, "o": 8, "b": 2}.get(k)
        if base is not None:
            digits = b[2:]
            try:
                if digits and digits.strip() == digits and "_" not in digits:
                    return int(digits, base)
            except ValueError:
                pass
            raise _syntax()
        if k == "'":
            rest = b[2:]
            if rest == "''" or rest == "'":
                return 39
            if len(rest) == 1:
                return ord(rest)
            if len(rest) >= 2 and rest[0] == "\\":
                c = rest[1]
                if len(rest) == 2 and c in _ESCAPES:
                    return _ESCAPES[c]
                mm = re.fullmatch(r"\\x([0-9a-fA-F]+)\\?|\\([0-7]+)\\?", rest)
                if mm:
                    return int(mm.group(1), 16) if mm.group(1) else int(mm.group(2), 8)
            raise _syntax()
    m = _FLOAT.fullmatch(b)
    if m:
        if "." not in b:
            pass  # SWI accepts 1e10 as a float
        try:
            return float(b)
        except OverflowError:
            raise _syntax() from None
    m = _INT.fullmatch(b)
    if m:
        return int_from_text(b)
    if b in ("inf", "infinite", "1.0Inf", "1.0inf"):
        return math.inf
    if b in ("nan", "1.5NaN"):
        return math.nan
    raise _syntax()


# ---- text conversion helpers -------------------------------------------------------------

def text_of(t, what: str = "atom", allow_lists: bool = True) -> str:
    """Return the text of an atom, number, string, or code/char list; raise ISO errors."""
    t = deref(t)
    tt = type(t)
    if tt is str:
        return t
    if tt is PString:
        return t.value
    if tt is int or tt is float:
        return number_text(t)
    if tt is Var:
        raise instantiation_error()
    if allow_lists and tt is Struct and t.name == ".":
        s = list_text(t, None)
        if s is not None:
            return s
    raise type_error(what, t)


def list_text(lst, kind: str | None, m=None):
    """Text of a proper list of chars (kind 'chars'), codes ('codes') or either (None); with
    the machine `m`, the walk is charged to the query's limits (text_cells.cells_skeleton)."""
    items, tail = list_skeleton(lst) if m is None else cells_skeleton(m, lst)
    if type(tail) is Var:
        raise instantiation_error()
    if tail != NIL or type(tail) is not str:
        raise type_error("list", deref(lst))
    fast = _fast_text(items, kind)
    if fast is not None:
        return fast
    out = []
    for x in items:
        x = deref(x)
        if type(x) is Var:
            raise instantiation_error()
        if type(x) is int and kind != "chars":
            if not 0 <= x <= MAX_CODE:
                raise representation_error("character_code")
            out.append(chr(x))
        elif type(x) is str and len(x) == 1 and kind != "codes":
            out.append(x)
        elif kind == "codes":
            raise representation_error("character_code") if type(x) is int else type_error(
                "integer", x)
        else:
            raise type_error("character", x)
    return "".join(out)


def _fast_text(items: list, kind: str | None) -> str | None:
    """The text of a list of plain codes (or of one-character atoms) in one C-level join;
    None when an item is anything else (a bound variable, a bad code): the checked loop
    then finds the error."""
    if not items:
        return ""
    try:
        if kind != "chars" and type(items[0]) is int:
            return "".join(map(chr, items))  # TypeError at a non-integer: the checked loop
        elif kind != "codes" and type(items[0]) is str:
            text = "".join(items)
            if len(text) == len(items):
                return text
    except (TypeError, ValueError, OverflowError):
        pass
    return None


def chars_of(s: str):
    return mklist(list(s))


def codes_of(s: str):
    return mklist([ord(c) for c in s])


def _partial_list_ok(lst) -> bool:
    """True when `lst` is a list or partial list (else the caller raises type_error(list))."""
    _, tail = list_skeleton(lst)
    return type(tail) is Var or tail == NIL


def _atom_arg(t):
    """The text of an atomic first argument of atom_chars/atom_codes/atom_length."""
    t = deref(t)
    if type(t) is str:
        return t
    if type(t) is PString:
        return t.value
    if type(t) is int or type(t) is float:
        return number_text(t)
    raise type_error("atom", t)


def _check_length_arg(n):
    n = deref(n)
    if type(n) is Var:
        return None
    if type(n) is not int:
        raise type_error("integer", n)
    if n < 0:
        raise domain_error("not_less_than_zero", n)
    return n


# ---- ISO atoms -------------------------------------------------------------------------

@det("atom_length", 2)
def atom_length(m, a, n):
    a = deref(a)
    if type(a) is Var:
        raise instantiation_error()
    if type(a) is not str and type(a) is not PString:
        raise type_error("atom", a)
    _check_length_arg(n)
    return m.unify(n, len(a if type(a) is str else a.value))


def _atom_text_conv(m, a, lst, kind):
    a = deref(a)
    if type(a) is not Var:
        return m.unify(lst, cells_from_text(m, _atom_arg(a), kind == "codes"))
    text = list_text(lst, kind, m)
    charge(m, len(text))
    return m.unify(a, text)


@det("atom_chars", 2)
def atom_chars(m, a, lst):
    return _atom_text_conv(m, a, lst, "chars")


@det("atom_codes", 2)
def atom_codes(m, a, lst):
    return _atom_text_conv(m, a, lst, "codes")


@det("char_code", 2)
def char_code(m, c, code):
    c = deref(c)
    if type(c) is not Var:
        if type(c) is not str or len(c) != 1:
            raise type_error("character", c)
        k = deref(code)
        if type(k) is not Var and type(k) is not int:
            raise type_error("integer", k)
        return m.unify(code, ord(c))
    k = deref(code)
    if type(k) is Var:
        raise instantiation_error()
    if type(k) is not int:
        raise type_error("integer", k)
    if not 0 <= k <= MAX_CODE:
        raise representation_error("character_code")
    return m.unify(c, chr(k))


def _atomic_text(t, kind="atomic"):
    t = deref(t)
    if type(t) is Var:
        return None
    if type(t) is str:
        return t
    if type(t) is PString:
        return t.value
    if type(t) is int or type(t) is float:
        return number_text(t)
    raise type_error(kind, t)


@det("$concat_mode_det", 3)
def concat_mode_det(m, a, b, c):
    """True unless atom_concat/3 must enumerate splits (C bound, A and B unbound)."""
    return not (type(deref(c)) is not Var and type(deref(a)) is Var and type(deref(b)) is Var)


@det("$atom_concat", 3)
@public_context("atom_concat", 3)
def atom_concat_det(m, a, b, c):
    for _ in _concat(m, a, b, c, str):
        return True
    return False


@nondet("$atom_concat_enum", 3)
@public_context("atom_concat", 3)
def atom_concat(m, a, b, c):
    yield from _concat(m, a, b, c, str)


def _concat(m, a, b, c, make):
    kind = "atom" if make is str else "atomic"  # ISO names atom; SWI's strings say atomic
    sa, sb = _atomic_text(a, kind), _atomic_text(b, kind)
    cc = deref(c)
    if type(cc) is Var:
        if sa is None or sb is None:
            raise instantiation_error()
        if m.unify(cc, make(sa + sb)):
            yield
        return
    sc = _atomic_text(cc, kind)
    if sa is not None and sb is not None:
        if sa + sb == sc:
            yield
        return
    if sa is not None:
        if sc.startswith(sa) and m.unify(b, make(sc[len(sa):])):
            yield
        return
    if sb is not None:
        if sc.endswith(sb) and m.unify(a, make(sc[: len(sc) - len(sb)])):
            yield
        return
    for i in range(len(sc) + 1):
        if try_unify(m, Struct("-", (a, b)), Struct("-", (make(sc[:i]), make(sc[i:])))):
            yield


@nondet("sub_atom", 5)
def sub_atom(m, atom, before, length, after, sub):
    yield from _sub_text(m, atom, before, length, after, sub, str, "atom")


def _sub_text(m, atom, before, length, after, sub, make, kind):
    t = deref(atom)
    if type(t) is Var:
        raise instantiation_error()
    if kind == "atom":
        if type(t) is not str:
            raise type_error("atom", t)
        s = t
    else:
        s = text_of(t, "string")
    b, ln, af = _check_length_arg(before), _check_length_arg(length), _check_length_arg(after)
    su = deref(sub)
    n = len(s)
    if type(su) is not Var:
        if kind == "atom" and type(su) is not str:
            raise type_error("atom", su)
        w = text_of(su, kind)
        k = len(w)
        if ln is not None and ln != k:
            return
        if b is not None:
            starts = [b]
        elif af is not None:
            starts = [n - k - af]
        else:
            starts = _occurrences(s, w)
        for i in starts:
            if (0 <= i <= n - k and s.startswith(w, i) and (af is None or n - i - k == af)
                    and try_unify(m, Struct("-", (before, length, after)),
                                  Struct("-", (i, k, n - i - k)))):
                yield
        return
    if b is not None:
        bs = [b]
    elif ln is not None and af is not None:
        bs = [n - ln - af]
    else:
        bs = range(n + 1)
    for i in bs:
        if i < 0 or i > n:
            continue
        if ln is not None:
            lens = [ln]
        elif af is not None:
            lens = [n - i - af]
        else:
            lens = range(n - i + 1)
        for k in lens:
            if k < 0 or i + k > n:
                continue
            if try_unify(m, Struct("-", (before, length, after, sub)),
                         Struct("-", (i, k, n - i - k, make(s[i:i + k])))):
                yield


def _occurrences(s: str, w: str):
    """Yield the offsets where w occurs in s, overlapping ones included (str.find jumps to
    each: a 10^7-character atom is not walked offset by offset in Python)."""
    i = s.find(w)
    while i >= 0:
        yield i
        i = s.find(w, i + 1)


def _number_conv(m, n, lst, kind):
    nn = deref(n)
    if type(nn) is not Var and type(nn) is not int and type(nn) is not float:
        raise type_error("number", nn)
    items, tail = cells_skeleton(m, lst)
    if type(tail) is not Var and tail != NIL:
        raise type_error("list", deref(lst))
    ground = tail == NIL and all(type(deref(x)) is not Var for x in items)
    if ground:
        s = list_text(lst, kind, m)
        return m.unify(n, parse_number(s))
    if type(nn) is Var:
        raise instantiation_error()
    for x in items:  # report junk elements even when the list is partial
        x = deref(x)
        if type(x) is Var:
            continue
        if kind == "chars" and not (type(x) is str and len(x) == 1):
            raise type_error("character", x)
        if kind == "codes" and type(x) is not int:
            raise representation_error("character_code")
    s = number_text(nn)
    return m.unify(lst, cells_from_text(m, s, kind == "codes"))


@det("number_chars", 2)
def number_chars(m, n, lst):
    return _number_conv(m, n, lst, "chars")


@det("number_codes", 2)
def number_codes(m, n, lst):
    return _number_conv(m, n, lst, "codes")


@det("atom_number", 2)
def atom_number(m, a, n):
    t = deref(a)
    if type(t) is Var:
        nn = deref(n)
        if type(nn) is Var:
            raise instantiation_error()
        if type(nn) is not int and type(nn) is not float:
            raise type_error("number", nn)
        return m.unify(a, number_text(nn))
    s = text_of(t, "atom", allow_lists=False)
    try:
        v = parse_number(s)
    except PrologError as e:
        return _not_a_number(e)
    return m.unify(n, v)


def _not_a_number(e: PrologError) -> bool:
    """False for a text that is not a number; re-raise a limit or resource error (one that
    fired while a huge integer was read must stop the query, not make it fail)."""
    formal = deref(e.term.args[0]) if type(e.term) is Struct and len(e.term.args) == 2 else None
    if isinstance(e, LimitExceeded) or (type(formal) is Struct and
                                        formal.name == "resource_error"):
        raise e
    return False


@det("number_string", 2)
def number_string(m, n, s):
    t = deref(s)
    if type(t) is Var:
        nn = deref(n)
        if type(nn) is Var:
            raise instantiation_error()
        return m.unify(s, PString(number_text(nn)))
    return m.unify(n, parse_number(text_of(t, "string").strip()))


@det("upcase_atom", 2)
def upcase_atom(m, a, u):
    return m.unify(u, text_of(a).upper())


@det("downcase_atom", 2)
def downcase_atom(m, a, u):
    return m.unify(u, text_of(a).lower())



# ---- atomic_list_concat ------------------------------------------------------------------

@det("atomic_list_concat", 2)
def atomic_list_concat_2(m, lst, a):
    items, tail = list_skeleton(lst)
    if type(tail) is Var:
        raise instantiation_error()
    if tail != NIL:
        raise type_error("list", deref(lst))
    parts = []
    for x in items:
        s = _atomic_text(x)
        if s is None:
            raise instantiation_error()
        parts.append(s)
    return m.unify(a, "".join(parts))


@det("atomic_list_concat", 3)
def atomic_list_concat_3(m, lst, sep, a):
    s = _atomic_text(sep)
    if s is None:
        raise instantiation_error()
    items, tail = list_skeleton(lst)
    parts = []
    if tail == NIL:
        for x in items:
            p = _atomic_text(x)
            if p is None:
                parts = None
                break
            parts.append(p)
        if parts is not None:
            return m.unify(a, s.join(parts))
    elif type(tail) is not Var:
        raise type_error("list", deref(lst))
    whole = _atomic_text(a)
    if whole is None:
        raise instantiation_error()
    if s == "":
        raise domain_error("non_empty_atom", s)
    return m.unify(lst, mklist(whole.split(s)))


# ---- SWI strings -------------------------------------------------------------------------

@det("atom_string", 2)
def atom_string(m, a, s):
    t = deref(a)
    if type(t) is not Var:
        return m.unify(s, PString(text_of(t)))
    return m.unify(a, text_of(s))


@det("string_chars", 2)
def string_chars(m, s, lst):
    t = deref(s)
    if type(t) is not Var:
        return m.unify(lst, cells_from_text(m, text_of(t), False))
    return m.unify(s, PString(list_text(lst, "chars", m)))


@det("string_codes", 2)
def string_codes(m, s, lst):
    t = deref(s)
    if type(t) is not Var:
        return m.unify(lst, cells_from_text(m, text_of(t), True))
    return m.unify(s, PString(list_text(lst, "codes", m)))


@det("string_to_atom", 2)
def string_to_atom(m, s, a):
    t = deref(s)
    if type(t) is not Var:
        return m.unify(a, text_of(t))
    return m.unify(s, PString(text_of(a)))


@det("string_code", 3)
def string_code(m, i, s, c):
    k = deref(i)
    if type(k) is not int:
        raise instantiation_error() if type(k) is Var else type_error("integer", k)
    txt = text_of(s)
    return 1 <= k <= len(txt) and m.unify(c, ord(txt[k - 1]))


@det("string_length", 2)
def string_length(m, s, n):
    return m.unify(n, len(text_of(s)))



@det("string_number", 2)
def string_number(m, s, n):
    try:
        return m.unify(n, parse_number(text_of(s)))
    except PrologError as e:
        return _not_a_number(e)



@det("string_lower", 2)
def string_lower(m, s, lo):
    return m.unify(lo, PString(text_of(s).lower()))


@det("string_upper", 2)
def string_upper(m, s, up):
    return m.unify(up, PString(text_of(s).upper()))


@nondet("string_concat", 3)
def string_concat(m, a, b, c):
    yield from _concat(m, a, b, c, PString)


@nondet("sub_string", 5)
def sub_string(m, s, before, length, after, sub):
    yield from _sub_text(m, s, before, length, after, sub, PString, "string")


@det("split_string", 4)
def split_string(m, s, sep, pad, out):
    text, seps, pads = text_of(s), text_of(sep), text_of(pad)
    if seps:
        fields, cur = [], []
        for ch in text:
            if ch in seps:
                fields.append("".join(cur))
                cur = []
            else:
                cur.append(ch)
        fields.append("".join(cur))
    else:
        fields = [text]
    return m.unify(out, mklist([PString(f.strip(pads) if pads else f) for f in fields]))


@det("text_concat", 3)
def text_concat(m, a, b, c):
    ta, tb = deref(a), deref(b)
    if type(ta) is PString or type(tb) is PString:
        return m.unify(c, PString(text_of(ta) + text_of(tb)))
    return m.unify(c, text_of(ta) + text_of(tb))


@det("text_to_string", 2)
def text_to_string(m, t, s):
    return m.unify(s, PString(text_of(t)))



# ---- char_type/2, code_type/2 --------------------------------------------------------------

def _char_types(c: str):
    """Yield the char_type/2 types of character `c` (a subset of SWI's)."""
    o = ord(c)
    if c.isalnum() or c == "_":
        yield "csym"
    if c.isalpha() or c == "_":
        yield "csymf"
    if c.isalnum():
        yield "alnum"
    if c.isalpha():
        yield "alpha"
    if c.isdigit():
        yield Struct("digit", (o - 48,)) if "0" <= c <= "9" else "digit_other"
        yield "digit_any"
    if c.isspace():
        yield "space"
        yield "white" if c in " \t" else "layout"
    if c.isupper():
        yield "upper"
        yield Struct("upper", (c.lower(),))
    if c.islower():
        yield "lower"
        yield Struct("lower", (c.upper(),))
    if c in "!\"#$%&'()*+,-./:;<=>?@[\\]^_`{|}~":
        yield "punct"
    if c.isprintable() and not c.isspace():
        yield "graph"
    if c.isprintable():
        yield "print"
    if o < 32 or o == 127:
        yield "cntrl"
    if o < 128:
        yield "ascii"
    if c in "\n\r":
        yield "end_of_line"
    if c in "#$&*+-./:<=>?@\\^~":
        yield "prolog_symbol"
    if c.isalnum() or c == "_":
        yield "prolog_identifier_continue"
    if c.isupper() or c == "_":
        yield "prolog_var_start"
    if c.islower():
        yield "prolog_atom_start"
    yield Struct("to_lower", (c.lower(),))
    yield Struct("to_upper", (c.upper(),))
    if "0" <= c.lower() <= "9" or "a" <= c.lower() <= "f":
        yield Struct("xdigit", (int(c, 16),))


def _type_gen(m, ch, typ, as_code):
    c = deref(ch)
    if type(c) is Var:
        yield from _type_enum(m, c, typ, as_code)
        return
    if as_code:
        if type(c) is not int:
            raise type_error("integer", c)
        c = chr(c)
    elif type(c) is not str or len(c) != 1:
        raise type_error("character", c)
    for t in _char_types(c):
        if as_code and type(t) is Struct and t.name in ("to_lower", "to_upper", "upper", "lower"):
            t = Struct(t.name, (ord(t.args[0]),))
        if try_unify(m, typ, t):
            yield


def _type_enum(m, var, typ, as_code):
    """char_type(-C, +Type): enumerate the Latin-1 characters of that type (SWI enumerates)."""
    t = deref(typ)
    if type(t) is Var:
        raise instantiation_error()
    for o in range(256):
        c = chr(o)
        for ty in _char_types(c):
            if as_code and type(ty) is Struct and ty.name in ("to_lower", "to_upper", "upper",
                                                             "lower"):
                ty = Struct(ty.name, (ord(ty.args[0]),))
            if try_unify(m, Struct("-", (var, t)), Struct("-", (o if as_code else c, ty))):
                yield
                break


@nondet("char_type", 2)
def char_type(m, ch, typ):
    yield from _type_gen(m, ch, typ, False)


@nondet("code_type", 2)
def code_type(m, ch, typ):
    yield from _type_gen(m, ch, typ, True)


@det("atom_to_term", 3)
def atom_to_term(m, atom, term, bindings):
    """Parse the text of `atom` as a term; Bindings is ['X'=_A, ...] for its named variables."""
    from iras.logic.reader import Reader

    text = text_of(atom)
    t, varnames = Reader(getattr(m, "ops", None), getattr(m, "flags", None)).read_term(text)
    pairs = mklist(Struct("=", (n, v)) for n, v in varnames.items())
    return m.unify(term, t) and m.unify(bindings, pairs)
