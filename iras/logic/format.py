"""format/2 directives, as SWI-Prolog implements them: format_to_string(fmt, args, m).

What the data is:
  fmt   an atom, code list, char list or PString holding text with ~ directives
  args  a Prolog list of arguments, or one non-list term standing for [term]
  the output of one line is kept as `segments` between column stops; a column stop
  (~N| or ~N+) pads the pending segment at its fill points (~t) up to the column.

Directives: ~w ~p ~q ~a ~d ~D ~s ~e ~f ~g ~n ~c ~r ~R ~| ~+ ~t ~i ~* ~~ and a numeric
argument before the letter (~2d, ~8|, ~*c, ~`-t). Errors are error(format(Message), _).
"""

from __future__ import annotations

from decimal import Decimal

from iras.logic.bigint import text_from_int
from iras.logic.errors import PrologError, instantiation_error
from iras.logic.terms import PString, Struct, Var, deref
from iras.logic.writer import format_float, term_to_text

_DIGITS = "0123456789abcdefghijklmnopqrstuvwxyz"


def format_error(message: str) -> PrologError:
    """Return error(format(Message), _) as SWI-Prolog raises it."""
    return PrologError(Struct("error", (Struct("format", (message,)), Var())))


def text_of(t, what: str = "text") -> str:
    """Return the text of an atom, number, PString, code list or char list."""
    t = deref(t)
    if type(t) is Var:
        raise instantiation_error()
    if type(t) is str:
        return t
    if type(t) is PString:
        return t.value
    if type(t) is int:
        return text_from_int(t)
    if type(t) is float:
        return format_float(t)
    out: list[str] = []
    x = t
    while type(x) is Struct and x.name == "." and len(x.args) == 2:
        h = deref(x.args[0])
        if type(h) is int and 0 <= h <= 0x10FFFF:
            out.append(chr(h))
        elif type(h) is str and len(h) == 1:
            out.append(h)
        elif type(h) is Var:
            raise instantiation_error()
        else:
            raise format_error(f"illegal {what}")
        x = deref(x.args[1])
    if type(x) is Var:
        raise instantiation_error()
    if x != "[]" or type(x) is not str:
        raise format_error(f"illegal {what}")
    return "".join(out)


def _args_list(args) -> list:
    from iras.logic.builtins.typecheck import list_skeleton

    a = deref(args)
    items, x = list_skeleton(a)  # a cyclic list ends the walk: one argument, as in SWI
    if type(x) is str and x == "[]":
        return items
    if x is a:  # not a list at all: a single argument
        return [a]
    if type(x) is Var:
        raise instantiation_error()
    return [a]


class _Out:
    """Output with column stops: done text plus the pending segment and its fill points."""

    def __init__(self, column: int) -> None:
        self.done: list[str] = []
        self.seg: list[str] = []
        self.fills: list[tuple[int, str]] = []  # (index into seg, fill char)
        self.seg_col = column  # column where the pending segment starts
        self.last_stop = column

    def write(self, s: str) -> None:
        self.seg.append(s)

    def fill(self, ch: str) -> None:
        self.fills.append((len(self.seg), ch))

    def column(self) -> int:
        text = "".join(self.seg)
        nl = text.rfind("\n")
        return len(text) - nl - 1 if nl >= 0 else self.seg_col + len(text)

    def stop(self, target: int) -> None:
        """Pad the pending segment to column `target` and start a new segment there."""
        col = self.column()
        pad = target - col
        if pad > 0:
            if not self.fills:
                self.seg.append(" " * pad)
            else:
                n = len(self.fills)
                share, extra = divmod(pad, n)
                # the leftmost fill points take the remainder, like SWI's distribution
                for k in range(n - 1, -1, -1):
                    idx, ch = self.fills[k]
                    self.seg.insert(idx, ch * (share + (1 if k < extra else 0)))
            col = target
        self.done.append("".join(self.seg))
        self.seg, self.fills = [], []
        self.seg_col = self.last_stop = col

    def text(self) -> str:
        return "".join(self.done) + "".join(self.seg)


def _int_arg(x, d: str) -> int:
    x = deref(x)
    if type(x) is Var:
        raise instantiation_error()
    if type(x) is not int:
        raise format_error(f"~{d} expects an integer argument")
    return x


def _radix(n: int, base: int, upper: bool) -> str:
    if not 2 <= base <= 36:
        raise format_error("radix must be 2..36")
    sign = "-" if n < 0 else ""
    n = abs(n)
    digits = []
    while True:
        n, r = divmod(n, base)
        digits.append(_DIGITS[r])
        if n == 0:
            break
    s = "".join(reversed(digits))
    return sign + (s.upper() if upper else s)


def _group(digits: str) -> str:
    head = len(digits) % 3 or 3
    parts = [digits[:head]] + [digits[i:i + 3] for i in range(head, len(digits), 3)]
    return ",".join(parts)


def _d(n: int, arg: int | None, group: bool) -> str:
    sign = "-" if n < 0 else ""
    s = text_from_int(abs(n))
    frac = ""
    if arg:
        s = s.rjust(arg + 1, "0")
        s, frac = s[:-arg], "." + s[-arg:]
    if group:
        s = _group(s)
    return sign + s + frac


def _float_directive(x, d: str, arg: int | None) -> str:
    x = deref(x)
    if type(x) is Var:
        raise instantiation_error()
    if type(x) not in (int, float):
        raise format_error(f"~{d} expects a numeric argument")
    prec = 6 if arg is None else arg
    if d == "f" and type(x) is int:
        return f"{Decimal(x):.{prec}f}"
    return f"{float(x):.{prec}{d}}"


def format_to_string(fmt, args, m=None, column: int = 0) -> str:
    """Return the text format/2 writes for `fmt` and `args` (m supplies ops and flags)."""
    f = text_of(fmt, "format")
    items = _args_list(args)
    ops = getattr(m, "ops", None)
    out = _Out(column)
    pos = 0
    n = len(f)
    ai = 0

    def take():
        nonlocal ai
        if ai >= len(items):
            raise format_error("not enough arguments")
        ai += 1
        return items[ai - 1]

    while pos < n:
        tilde = f.find("~", pos)
        if tilde < 0:
            out.write(f[pos:])
            break
        if tilde > pos:
            out.write(f[pos:tilde])
        pos = tilde + 1
        if pos >= n:
            raise format_error("truncated format specification")
        arg: int | None = None
        c = f[pos]
        if c == "*":
            a = _int_arg(take(), "*")
            if a < 0:
                raise format_error("~* expects a non-negative integer argument")
            arg = a
            pos += 1
        elif c == "`":
            if pos + 1 >= n:
                raise format_error("truncated format specification")
            arg = ord(f[pos + 1])
            pos += 2
        else:
            start = pos
            while pos < n and f[pos].isdigit():
                pos += 1
            if pos > start:
                arg = int(f[start:pos])
        if pos >= n:
            raise format_error("truncated format specification")
        d = f[pos]
        pos += 1
        if d == "w":
            out.write(term_to_text(take(), ops=ops))
        elif d == "p" or d == "q":
            out.write(term_to_text(take(), quoted=True, ops=ops))
        elif d == "a":
            x = deref(take())
            if type(x) is Var:
                raise instantiation_error()
            if type(x) is Struct:
                raise format_error("~a expects an atomic argument")
            out.write(text_of(x))
        elif d == "d" or d == "D":
            out.write(_d(_int_arg(take(), d), arg, d == "D"))
        elif d == "s":
            out.write(text_of(take(), "string for ~s"))
        elif d in "efg":
            out.write(_float_directive(take(), d, arg))
        elif d == "n":
            out.write("\n" * (1 if arg is None else arg))
        elif d == "c":
            code = _int_arg(take(), "c")
            if not 0 <= code <= 0x10FFFF:
                raise format_error("~c expects a character code")
            out.write(chr(code) * (1 if arg is None else arg))
        elif d == "r" or d == "R":
            if arg is None:
                raise format_error(f"~{d} requires a radix argument")
            out.write(_radix(_int_arg(take(), d), arg, d == "R"))
        elif d == "~":
            out.write("~")
        elif d == "i":
            take()
        elif d == "t":
            out.fill(" " if arg is None else chr(arg))
        elif d == "|":
            out.stop(out.column() if arg is None else arg)
        elif d == "+":
            out.stop(out.last_stop + (8 if arg is None else arg))
        else:
            raise format_error(f"unknown directive ~{d}")
    if ai < len(items):
        raise format_error("too many arguments")
    return out.text()
