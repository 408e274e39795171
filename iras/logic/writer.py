"""The Prolog writer: write/print/writeq/write_canonical text of a term, without recursion.

What the data is:
  a work stack of instructions, each a tuple:
    (_TERM, term, max_priority, depth, operand)  # write a term where priority <= max_priority;
                                                 # operand: it is an operand of an operator
    (_TEXT, text)                                # emit text (a space first if it would glue)
    (_PREFIX, text)                              # emit a prefix operator: the next text gets
                                                 # a space if it starts with '(' (or a digit
                                                 # after - and +), so it cannot read back as
                                                 # functional notation or a negative number
    (_GLUED, text)                               # emit text with no space whatever precedes

Output follows SWI-Prolog's writeq where ISO allows: 1+2, a:-b,c, X is 1+2, - -1, -(1),
1- -1, f((a,b)), [(a:-b)], {a,b}, '$VAR'(N) as A..Z, A1.. under numbervars; floats always
carry a dot (1.0, 1.0e16, 1.5e-7; shortest round-trip digits), variables print as _G<serial>.
"""

from __future__ import annotations

import math
import re

from iras.logic.bigint import text_from_int
from iras.logic.cyclic import at_form, is_acyclic
from iras.logic.ops import OpTable
from iras.logic.terms import WALK_CHECK, Blob, PString, Struct, Term, Var, deref

_TERM, _TEXT, _PREFIX, _GLUED = range(4)
_SYMBOL_CHARS = frozenset("#$&*+-./:<=>?@^~\\")
_SOLO_ATOMS = frozenset(["[]", "!", ";", "{}"])
_LETTER_ATOM = re.compile(r"[^\W\d_A-Z]\w*\Z")
_SYMBOL_ATOM = re.compile(r"[#$&*+\-./:<=>?@^~\\]+\Z")
_QUOTE_ESCAPES = {"\n": "\\n", "\t": "\\t", "\r": "\\r",
                  "\a": "\\a", "\b": "\\b", "\f": "\\f", "\v": "\\v", "\0": "\\0\\"}
_DEFAULT_OPS: OpTable | None = None
_BLOB_TEXT: list = []       # functions obj -> text or None, tried in order (register_blob_text)


def register_blob_text(fn) -> None:
    """Write a blob whose object `fn` gives a text for as that text (e.g. a pose as a list with
    units: the cell's session registers one); other blobs stay <blob Type 0x...>."""
    if fn not in _BLOB_TEXT:
        _BLOB_TEXT.append(fn)


def blob_text(t: Blob) -> str:
    """The text of a blob: the first registered function's, else its repr."""
    for fn in _BLOB_TEXT:
        text = fn(t.obj)
        if text is not None:
            return text
    return repr(t)


def _default_ops() -> OpTable:
    global _DEFAULT_OPS
    if _DEFAULT_OPS is None:
        _DEFAULT_OPS = OpTable()
    return _DEFAULT_OPS


def atom_needs_quotes(name: str) -> bool:
    """Whether writeq must quote the atom `name` to read it back as the same atom."""
    if name in _SOLO_ATOMS:
        return False
    if _LETTER_ATOM.match(name) and name[0].islower():
        return False
    if _SYMBOL_ATOM.match(name):
        return name == "." or name.startswith("/*")
    return True


def quote_text(text: str, quote: str = "'") -> str:
    """Return `text` between quotes with ISO escapes (control characters as \\xHH\\)."""
    out = [quote]
    for ch in text:
        if ch == quote or ch == "\\":
            out.append("\\" + ch)
        elif ch in _QUOTE_ESCAPES:
            out.append(_QUOTE_ESCAPES[ch])
        elif ord(ch) < 32 or ord(ch) == 127 or 0xD800 <= ord(ch) <= 0xDFFF:  # + surrogates
            out.append(f"\\x{ord(ch):x}\\")
        else:
            out.append(ch)
    out.append(quote)
    return "".join(out)


def atom_text(name: str, quoted: bool) -> str:
    """Return the atom as write (quoted=False) or writeq (quoted=True) prints it."""
    if quoted and atom_needs_quotes(name):
        return quote_text(name)
    return name


def format_float(f: float) -> str:
    """Return the shortest text that reads back as `f`, always with a dot (1.0, 1.0e16)."""
    if math.isnan(f):
        return "1.5NaN"
    if math.isinf(f):
        return "1.0Inf" if f > 0 else "-1.0Inf"
    r = repr(f)
    if "e" in r:
        mantissa, exp = r.split("e")
        if "." not in mantissa:
            mantissa += ".0"
        return f"{mantissa}e{int(exp)}"
    if "." not in r:
        r += ".0"
    return r


def var_name_letters(n: int) -> str:
    """Return the numbervars name of '$VAR'(n): A..Z, A1..Z1, ..."""
    letter = chr(ord("A") + n % 26)
    return letter if n < 26 else f"{letter}{n // 26}"


def _is_var_name(s: str) -> bool:
    """Whether s reads as a variable name (what '$VAR'(s) prints as, like SWI)."""
    return bool(s) and (s[0] == "_" or s[0].isupper()) and all(
        c == "_" or c.isalnum() for c in s)


def _is_alnum(c: str) -> bool:
    return c.isalnum() or c == "_"


def _needs_space(a: str, b: str) -> bool:
    """Whether the characters `a` then `b` would join into one token."""
    if _is_alnum(a):
        return _is_alnum(b) or (a.isdigit() and b == "'")
    if a in _SYMBOL_CHARS:
        return b in _SYMBOL_CHARS
    if a == "'" or a == '"' or a == "`":
        return b == a
    return a == "," and b == "|"


def _number_operand(name: str, arg: Term) -> bool:
    """Whether -(1) / +(1.5) is written in functional notation (- 1 would read as -(1) too,
    but -1 would read as a number); -(-1) is written as the operator term - -1."""
    if name != "-" and name != "+":
        return False
    a = deref(arg)
    return (type(a) is int and a >= 0) or (type(a) is float and not str(a).startswith("-"))


class _Writer:
    def __init__(self, quoted: bool, ignore_ops: bool, ops: OpTable, numbervars: bool,
                 max_depth: int, var_names: dict | None, spacing: bool = False) -> None:
        self.quoted, self.ignore_ops, self.ops = quoted, ignore_ops, ops
        self.comma = ", " if spacing else ","
        self.numbervars, self.max_depth = numbervars, max_depth
        self.names: dict[int, str] = {}
        if var_names:
            for k, v in var_names.items():
                if type(k) is str:
                    v = deref(v)
                    if type(v) is Var:
                        self.names.setdefault(id(v), k)
                else:
                    self.names[id(k)] = v
        self.out: list[str] = []
        self.last = ""
        self.after_prefix: str | None = None
        self.root: Term = None
        self.budget = WALK_CHECK  # compound nodes written before the term is checked for cycles

    def spend(self) -> None:
        """Count one compound node; at WALK_CHECK, raise _Cyclic if the term is cyclic (the
        count then goes negative and never checks again)."""
        self.budget -= 1
        if self.budget == 0 and not is_acyclic(self.root):
            raise _Cyclic

    def emit(self, s: str, glue: bool = True) -> None:
        if not s:
            return
        if glue and self.last:
            ap = self.after_prefix
            first = s[0]
            if (ap is not None and (first == "(" or (ap in ("-", "+") and first.isdigit()))) \
                    or _needs_space(self.last, first):
                self.out.append(" ")
        self.after_prefix = None
        self.out.append(s)
        self.last = s[-1]

    def atom(self, name: str) -> str:
        return atom_text(name, self.quoted)

    def run(self, term: Term, priority: int) -> str:
        self.root = term
        work: list[tuple] = [(_TERM, term, priority, 1, False)]
        while work:
            item = work.pop()
            kind = item[0]
            if kind == _TEXT:
                self.emit(item[1])
            elif kind == _PREFIX:
                self.emit(item[1])
                self.after_prefix = item[2]
            elif kind == _GLUED:
                self.emit(item[1], glue=False)
            else:
                self.term(item[1], item[2], item[3], item[4], work)
        return "".join(self.out)

    def term(self, t: Term, maxp: int, depth: int, operand: bool, work: list) -> None:
        t = deref(t)
        if self.max_depth and depth > self.max_depth:
            self.emit("...")
            return
        tt = type(t)
        if tt is str:
            text = self.atom(t)
            if operand and self.ops.is_op(t):
                self.emit("(")
                self.emit(text)
                self.emit(")")
            else:
                self.emit(text)
        elif tt is int:
            self.emit(text_from_int(t))
        elif tt is float:
            self.emit(format_float(t))
        elif tt is Var:
            self.emit(self.names.get(id(t)) or f"_G{t.serial}")
        elif tt is PString:
            self.emit(quote_text(t.value, '"') if self.quoted else t.value)
        elif tt is Struct:
            self.spend()
            self.struct(t, maxp, depth, work)
        elif tt is Blob:
            self.emit(blob_text(t))
        elif tt is bool:
            self.emit(str(int(t)))
        else:
            self.emit(f"<python {type(t).__name__}>")

    def struct(self, t: Struct, maxp: int, depth: int, work: list) -> None:
        name, args = t.name, t.args
        n = len(args)
        d = depth + 1
        if name == "." and n == 2:
            self.list(t, depth, work)
            return
        if name == "{}" and n == 1:  # SWI keeps {a} and [a] even under ignore_ops
            work += [(_TEXT, "}"), (_TERM, args[0], 1200, d, False)]
            self.emit("{")
            return
        if name == "$VAR" and n == 1 and self.numbervars:
            a = deref(args[0])
            if type(a) is int and a >= 0:
                self.emit(var_name_letters(a))
                return
            if type(a) is str and _is_var_name(a):  # SWI: '$VAR'(x) prints '$VAR'(x)
                self.emit(a)
                return
        if not self.ignore_ops:
            ops = self.ops
            if n == 2 and name in ops.infix:
                p, typ = ops.infix[name]
                lp = p if typ == "yfx" else p - 1
                rp = p if typ == "xfy" else p - 1
                close = p > maxp
                if close:
                    self.emit("(")
                    work.append((_TEXT, ")"))
                if name == ",":
                    op = ","
                elif name == "|":
                    op = "|"
                else:
                    op = self.atom(name)
                    if _is_alnum(op[0]) or _is_alnum(op[-1]):
                        op = f" {op} "
                work += [(_TERM, args[1], rp, d, True), (_TEXT, op),
                         (_TERM, args[0], self.left_max(args[0], lp, p), d, True)]
                return
            if n == 1 and name in ops.prefix and not _number_operand(name, args[0]):
                p, typ = ops.prefix[name]
                ap = p if typ == "fy" else p - 1
                close = p > maxp
                if close:
                    self.emit("(")
                    work.append((_TEXT, ")"))
                op = self.atom(name)
                arg = deref(args[0])
                argp = self.priority(arg)
                if argp > ap:
                    if argp <= 999 or type(arg) is str:  # reads back the same: -(1+2), -(-)
                        work += [(_TEXT, ")"), (_TERM, arg, 999, d, False), (_GLUED, "(")]
                        self.emit(op)
                    else:  # \+ (a,b): a space, or it would read as \+/2
                        work += [(_TEXT, ")"), (_TERM, arg, 1200, d, False), (_GLUED, "(")]
                        self.emit(op)
                        self.emit(" ")
                    return
                work += [(_TERM, arg, ap, d, True), (_PREFIX, op, name)]
                return
            if n == 1 and name in ops.postfix:
                p, typ = ops.postfix[name]
                ap = p if typ == "yf" else p - 1
                close = p > maxp
                if close:
                    self.emit("(")
                    work.append((_TEXT, ")"))
                work += [(_TEXT, self.atom(name)),
                         (_TERM, args[0], self.left_max(args[0], ap, p), d, True)]
                return
        # canonical form name(arg, ...)
        fname = quote_text(name) if self.quoted and name in ("[]", "{}") else self.atom(name)
        self.emit(fname)
        work.append((_TEXT, ")"))
        for i in range(n - 1, -1, -1):
            work.append((_TERM, args[i], 999, d, False))
            if i:
                work.append((_TEXT, self.comma))
        work.append((_GLUED, "("))

    def left_max(self, arg: Term, lp: int, p: int) -> int:
        """Return the priority the left operand of an operator of priority p is written at:
        below its own when a prefix operator on its right edge would take the operator into
        its operand on reading (fy 1 yf reads as fy(yf(1)): yf(fy(1)) is (fy 1)yf)."""
        t = deref(arg)
        own = self.priority(t)
        if own == 0 or own > lp:
            return lp
        limit = lp
        while type(t) is Struct and self.priority(t) and self.priority(t) <= limit:
            if len(t.args) == 1 and t.name in self.ops.prefix:
                pp, typ = self.ops.prefix[t.name]
                limit = pp if typ == "fy" else pp - 1
                if limit >= p:
                    return own - 1
            elif len(t.args) == 2 and t.name in self.ops.infix:
                ip, typ = self.ops.infix[t.name]
                limit = ip if typ == "xfy" else ip - 1
            else:
                return lp
            t = deref(t.args[-1])
        return lp

    def priority(self, t: Term) -> int:
        """Return the priority `t` is written with (0 unless written as an operator term)."""
        if type(t) is str:
            return 1201 if self.ops.is_op(t) and not self.ignore_ops else 0
        if type(t) is not Struct or self.ignore_ops:
            return 0
        n, name = len(t.args), t.name
        if n == 2 and name in self.ops.infix and name != ".":
            return self.ops.infix[name][0]
        if n == 1 and name in self.ops.prefix:
            if _number_operand(name, t.args[0]):
                return 0
            return self.ops.prefix[name][0]
        if n == 1 and name in self.ops.postfix:
            return self.ops.postfix[name][0]
        return 0

    def list(self, t: Struct, depth: int, work: list) -> None:
        items: list[Term] = []
        tail: Term = t
        limit = self.max_depth
        truncated = False
        while type(tail) is Struct and tail.name == "." and len(tail.args) == 2:
            if limit and len(items) >= limit:
                truncated = True
                break
            items.append(tail.args[0])
            tail = deref(tail.args[1])
            self.spend()
        d = depth + 1
        work.append((_TEXT, "]"))
        if truncated:
            work.append((_TEXT, "|..."))
        elif not (type(tail) is str and tail == "[]"):
            work.append((_TERM, tail, 999, d, False))
            work.append((_TEXT, "|"))
        for i in range(len(items) - 1, -1, -1):
            work.append((_TERM, items[i], 999, d, False))
            if i:
                work.append((_TEXT, self.comma))
        self.emit("[")


def term_to_text(term: Term, quoted: bool = False, ignore_ops: bool = False,
                 ops: OpTable | None = None, numbervars: bool = True, max_depth: int = 0,
                 var_names: dict | None = None, priority: int = 1200,
                 spacing: bool = False) -> str:
    """Return the text of `term` as write_term/2 with these options would print it.

    var_names maps names to variables (the reader's varnames) or variables to names;
    spacing=True puts a space after the commas between arguments and list elements
    (SWI's spacing(next_argument)).
    """
    ops = ops if ops is not None else _default_ops()
    try:
        return _Writer(quoted, ignore_ops, ops, numbervars, max_depth, var_names,
                       spacing).run(term, priority)
    except _Cyclic:
        pass
    # a cyclic term: SWI's finite notation @(Template, [_S1=Def, ...]) (see docs/engine.md)
    term, names = at_form(term)
    if var_names:
        names.update(var_names)
    return _Writer(quoted, ignore_ops, ops, numbervars, max_depth, names,
                   spacing).run(term, priority)


class _Cyclic(Exception):
    """The term being written is cyclic: term_to_text writes its @/2 form instead."""


def writeq_text(term: Term, ops: OpTable | None = None) -> str:
    """Return the text writeq/1 prints."""
    return term_to_text(term, quoted=True, ops=ops)


def canonical_text(term: Term) -> str:
    """Return the text write_canonical/1 prints (quoted, no operators, no numbervars)."""
    return term_to_text(term, quoted=True, ignore_ops=True, numbervars=False)
