"""Text I/O built-ins: write family, portray_clause, nl/tab/put_char, format/1,2,3, read family,
term_to_atom, op/3 and current_op/3.

What the data is:
  m.out        the current output, an object with .write(str)
  m.out_stack  saved outputs under captures (with_output_to/2, format/3 to a sink)
  Stream       user_output | user_error | user_input | a Blob wrapping an object with .write
  Sink         atom(A) | string(S) | codes(C) | codes(C, T) | chars(C) | chars(C, T)

For the core helper (with_output_to/2 calls a goal, so the machine implements it):
    check_sink(spec)                 # raise the ISO error for a bad sink, before running
    buf = push_capture(m)            # m.out is now an in-memory buffer
    ... run the goal once ...
    text = pop_capture(m)            # restore m.out (also on failure or exception)
    ok = unify_sink(m, spec, text)   # unify A / S / C with the captured text
or, in Python code, ``with capture_output(m) as buf: ...; buf.getvalue()``.
"""

from __future__ import annotations

import sys
from contextlib import contextmanager

from iras.logic.builtins.registry import det, nondet
from iras.logic.errors import (
    PrologSyntaxError,
    domain_error,
    existence_error,
    instantiation_error,
    permission_error,
    type_error,
)
from iras.logic.format import format_to_string, text_of
from iras.logic.ops import ALL_TYPES, OpTable
from iras.logic.reader import Reader
from iras.logic.terms import Blob, PString, Struct, Var, deref, mklist
from iras.logic.writer import term_to_text

_SINKS = {("atom", 1), ("string", 1), ("codes", 1), ("codes", 2), ("chars", 1), ("chars", 2)}


class StringSink:
    """An in-memory output with .write(str), as m.out during a capture."""

    def __init__(self) -> None:
        self.parts: list[str] = []

    def write(self, s: str) -> None:
        self.parts.append(s)

    def flush(self) -> None:
        pass

    def getvalue(self) -> str:
        return "".join(self.parts)


class _StdErr:
    def write(self, s: str) -> None:
        from iras.logic.textout import write_text
        write_text(sys.stderr, s)

    def flush(self) -> None:
        sys.stderr.flush()


# -- captures and sinks --------------------------------------------------------------------

def push_capture(m) -> StringSink:
    """Save m.out on m.out_stack and make a fresh in-memory buffer the current output."""
    if getattr(m, "out_stack", None) is None:
        m.out_stack = []
    m.out_stack.append(m.out)
    buf = StringSink()
    m.out = buf
    return buf


def pop_capture(m) -> str:
    """Restore the output saved by push_capture; return the text captured meanwhile."""
    buf = m.out
    m.out = m.out_stack.pop()
    return buf.getvalue() if isinstance(buf, StringSink) else ""


@contextmanager
def capture_output(m):
    """Context manager around push_capture/pop_capture; yields the buffer."""
    buf = push_capture(m)
    try:
        yield buf
    finally:
        if m.out is buf:
            pop_capture(m)


def check_sink(spec) -> None:
    """Raise the error for an output sink that is not atom(_), string(_), codes(_)..."""
    spec = deref(spec)
    if type(spec) is Var:
        raise instantiation_error()
    if type(spec) is not Struct or spec.key not in _SINKS:
        raise domain_error("output_sink", spec)


def unify_sink(m, spec, text: str) -> bool:
    """Unify the sink's argument with `text` as an atom, string, codes or chars."""
    spec = deref(spec)
    name = spec.name
    if name == "atom":
        return m.unify(spec.args[0], text)
    if name == "string":
        return m.unify(spec.args[0], PString(text))
    items = [ord(c) for c in text] if name == "codes" else list(text)
    tail = spec.args[1] if len(spec.args) == 2 else "[]"
    return m.unify(spec.args[0], mklist(items, tail))


# -- streams -------------------------------------------------------------------------------

def current_out(m):
    out = getattr(m, "out", None)
    return out if out is not None else sys.stdout


def output_stream(m, s):
    """Return the object to write to for stream term `s`."""
    s = deref(s)
    if type(s) is Var:
        raise instantiation_error()
    if s == "user_output" and type(s) is str:
        stack = getattr(m, "out_stack", None)
        return stack[0] if stack else current_out(m)
    if s == "user_error" and type(s) is str:
        return _StdErr()
    if type(s) is Blob and hasattr(s.obj, "write"):
        return s.obj
    if s == "user_input" and type(s) is str:
        raise permission_error("output", "stream", s)
    if type(s) is str or type(s) is Blob:
        raise existence_error("stream", s)
    raise domain_error("stream_or_alias", s)


def _ops(m) -> OpTable:
    ops = getattr(m, "ops", None)
    if ops is None:
        ops = m.ops = OpTable()
    return ops


def _flags(m) -> dict:
    flags = getattr(m, "flags", None)
    return flags if flags is not None else {}


# -- the write family ----------------------------------------------------------------------

def _bool_option(o, v) -> bool:
    v = deref(v)
    if type(v) is Var:
        raise instantiation_error()
    if v == "true":
        return True
    if v == "false":
        return False
    raise domain_error("write_option", o)


def write_options(m, options) -> dict:
    """Parse a write_term/2 option list into term_to_text keyword arguments."""
    opts = {"quoted": False, "ignore_ops": False, "numbervars": False, "max_depth": 0,
            "var_names": None}
    extra = {"fullstop": False, "nl": False}
    x = deref(options)
    while type(x) is Struct and x.name == "." and len(x.args) == 2:
        o = deref(x.args[0])
        if type(o) is Var:
            raise instantiation_error()
        if type(o) is not Struct or len(o.args) != 1:
            raise domain_error("write_option", o)
        name, v = o.name, o.args[0]
        if name in ("quoted", "ignore_ops", "numbervars"):
            opts[name] = _bool_option(o, v)
        elif name in ("portray", "portrayed", "character_escapes", "cycles", "attributes",
                      "brace_terms", "dotlists", "no_lists", "partial"):
            deref(v)
        elif name == "spacing":
            sp = deref(v)
            if type(sp) is Var:
                raise instantiation_error()
            if sp not in ("standard", "next_argument") or type(sp) is not str:
                raise domain_error("write_option", o)
            opts["spacing"] = sp == "next_argument"
        elif name in ("fullstop", "nl"):
            extra[name] = _bool_option(o, v)
        elif name == "max_depth":
            d = deref(v)
            if type(d) is Var:
                raise instantiation_error()
            if type(d) is not int:
                raise domain_error("write_option", o)
            opts["max_depth"] = d
        elif name == "variable_names":
            names = {}
            y = deref(v)
            while type(y) is Struct and y.name == "." and len(y.args) == 2:
                pair = deref(y.args[0])
                if type(pair) is Var:
                    raise instantiation_error()
                if not (type(pair) is Struct and pair.key == ("=", 2)
                        and type(deref(pair.args[0])) is str):
                    raise domain_error("write_option", o)
                names.setdefault(deref(pair.args[0]), pair.args[1])
                y = deref(y.args[1])
            if type(y) is Var:
                raise instantiation_error()
            opts["var_names"] = {k: vv for k, vv in names.items()}
        else:
            raise domain_error("write_option", o)
        x = deref(x.args[1])
    if type(x) is Var:
        raise instantiation_error()
    if not (type(x) is str and x == "[]"):
        raise type_error("list", options)
    opts["_extra"] = extra
    return opts


def _write(m, out, t, **kw) -> bool:
    extra = kw.pop("_extra", None)
    text = term_to_text(t, ops=_ops(m), **kw)
    if extra:
        if extra["fullstop"]:
            text += " ." if text and text[-1] in "#$&*+-./:<=>?@^~\\" else "."
        if extra["nl"]:
            text += "\n"
    out.write(text)
    return True


@det("write", 1)
def write_1(m, t):
    return _write(m, current_out(m), t, numbervars=True)


@det("write", 2)
def write_2(m, s, t):
    return _write(m, output_stream(m, s), t, numbervars=True)


@det("print", 1)
def print_1(m, t):
    return _write(m, current_out(m), t, quoted=True, numbervars=True)


@det("print", 2)
def print_2(m, s, t):
    return _write(m, output_stream(m, s), t, quoted=True, numbervars=True)


@det("writeq", 1)
def writeq_1(m, t):
    return _write(m, current_out(m), t, quoted=True, numbervars=True)


@det("writeq", 2)
def writeq_2(m, s, t):
    return _write(m, output_stream(m, s), t, quoted=True, numbervars=True)


@det("write_canonical", 1)
def write_canonical_1(m, t):
    return _write(m, current_out(m), t, quoted=True, ignore_ops=True, numbervars=False)


@det("write_canonical", 2)
def write_canonical_2(m, s, t):
    return _write(m, output_stream(m, s), t, quoted=True, ignore_ops=True, numbervars=False)


@det("write_term", 2)
def write_term_2(m, t, options):
    return _write(m, current_out(m), t, **write_options(m, options))


@det("write_term", 3)
def write_term_3(m, s, t, options):
    out = output_stream(m, s)
    return _write(m, out, t, **write_options(m, options))


@det("nl", 0)
def nl_0(m):
    current_out(m).write("\n")
    return True


@det("nl", 1)
def nl_1(m, s):
    output_stream(m, s).write("\n")
    return True


def _tab(m, out, n) -> bool:
    from iras.logic.builtins.arith import eval_arith

    k = eval_arith(m, n)
    if type(k) is not int:
        raise type_error("integer", k)
    out.write(" " * max(k, 0))
    return True


@det("tab", 1)
def tab_1(m, n):
    return _tab(m, current_out(m), n)


@det("tab", 2)
def tab_2(m, s, n):
    return _tab(m, output_stream(m, s), n)


def _put_char(out, c) -> bool:
    c = deref(c)
    if type(c) is Var:
        raise instantiation_error()
    if type(c) is not str or len(c) != 1:
        raise type_error("character", c)
    out.write(c)
    return True


@det("put_char", 1)
def put_char_1(m, c):
    return _put_char(current_out(m), c)


@det("put_char", 2)
def put_char_2(m, s, c):
    return _put_char(output_stream(m, s), c)


@det("flush_output", 0)
def flush_output_0(m):
    out = current_out(m)
    if hasattr(out, "flush"):
        out.flush()
    return True


@det("flush_output", 1)
def flush_output_1(m, s):
    out = output_stream(m, s)
    if hasattr(out, "flush"):
        out.flush()
    return True


# -- format ----------------------------------------------------------------------------------

@det("format", 1)
def format_1(m, f):
    current_out(m).write(format_to_string(f, "[]", m))
    return True


@det("format", 2)
def format_2(m, f, args):
    current_out(m).write(format_to_string(f, args, m))
    return True


@det("format", 3)
def format_3(m, sink, f, args):
    s = deref(sink)
    if type(s) is Struct and s.key in _SINKS:
        return unify_sink(m, s, format_to_string(f, args, m))
    if type(s) is Struct:
        raise domain_error("output_sink", s)
    output_stream(m, s).write(format_to_string(f, args, m))
    return True


# -- reading ---------------------------------------------------------------------------------

def _read_options(options) -> list[tuple[str, object]]:
    out = []
    x = deref(options)
    while type(x) is Struct and x.name == "." and len(x.args) == 2:
        o = deref(x.args[0])
        if type(o) is Var:
            raise instantiation_error()
        if type(o) is not Struct or len(o.args) != 1 or o.name not in (
                "variables", "variable_names", "singletons", "syntax_errors", "double_quotes",
                "term_position", "subterm_positions", "comments", "module", "backquoted_string"):
            raise domain_error("read_option", o)
        out.append((o.name, o.args[0]))
        x = deref(x.args[1])
    if type(x) is Var:
        raise instantiation_error()
    if not (type(x) is str and x == "[]"):
        raise type_error("list", options)
    return out


def _unify_read(m, item, term, options) -> bool:
    from iras.logic.terms import term_vars

    if not m.unify(term, item.term):
        return False
    for name, value in options:
        if name == "variables":
            if not m.unify(value, mklist(term_vars(item.term))):
                return False
        elif name == "variable_names":
            pairs = [Struct("=", (n, v)) for n, v in item.varnames.items()]
            if not m.unify(value, mklist(pairs)):
                return False
        elif name == "singletons":
            pairs = [Struct("=", (n, item.varnames[n])) for n in item.singletons]
            if not m.unify(value, mklist(pairs)):
                return False
    return True


def read_item_from_stdin(m):
    """Read one clause from sys.stdin (lines are buffered on m between calls)."""
    reader = Reader(_ops(m), _flags(m))
    buf = getattr(m, "_stdin_buffer", "")
    while True:
        try:
            got = reader.read_prefix(buf)
        except Exception as e:
            consumed = getattr(e, "consumed", len(buf))
            m._stdin_buffer = buf[consumed:]
            raise
        if got is not None:
            item, end = got
            m._stdin_buffer = buf[end:]
            return item
        line = sys.stdin.readline()
        if not line:  # end of input: a last clause without its '.' is a syntax error
            m._stdin_buffer = ""
            for item in reader.read_clauses(buf, "user_input"):
                return item
            return reader.read_item("", "user_input")
        buf += line


def _read_with_options(m, term, opts) -> bool:
    """read_term/2,3 on user_input, honouring syntax_errors(error|fail|quiet|dec10)."""
    mode = "error"
    for name, value in opts:
        if name == "syntax_errors":
            v = deref(value)
            if type(v) is Var:
                raise instantiation_error()
            if v not in ("error", "fail", "quiet", "dec10") or type(v) is not str:
                raise domain_error("read_option", Struct("syntax_errors", (v,)))
            mode = v
    while True:
        try:
            item = read_item_from_stdin(m)
        except PrologSyntaxError as e:
            if mode == "error":
                raise
            if mode == "fail":
                sys.stderr.write(e.located() + "\n")
                return False
            if mode == "quiet":
                return False
            sys.stderr.write(e.located() + "\n")  # dec10: report, skip the clause, read on
            continue
        return _unify_read(m, item, term, opts)


def _input_stream(s):
    s = deref(s)
    if type(s) is Var:
        raise instantiation_error()
    if type(s) is str and s == "user_input":
        return s
    if type(s) is str and s in ("user_output", "user_error"):
        raise permission_error("input", "stream", s)
    if type(s) is str or type(s) is Blob:
        raise existence_error("stream", s)
    raise domain_error("stream_or_alias", s)


@det("read_term", 2)
def read_term_2(m, term, options):
    return _read_with_options(m, term, _read_options(options))


@det("read_term", 3)
def read_term_3(m, s, term, options):
    _input_stream(s)
    return _read_with_options(m, term, _read_options(options))


@det("read", 1)
def read_1(m, term):
    return _unify_read(m, read_item_from_stdin(m), term, [])


@det("read", 2)
def read_2(m, s, term):
    _input_stream(s)
    return _unify_read(m, read_item_from_stdin(m), term, [])


@det("term_to_atom", 2)
def term_to_atom(m, term, atom):
    a = deref(atom)
    if type(a) is Var:
        if type(deref(term)) is Var:
            raise instantiation_error()
        return m.unify(a, term_to_text(term, quoted=True, ops=_ops(m)))
    text = text_of(a)
    parsed, _ = Reader(_ops(m), _flags(m)).read_term(text)
    return m.unify(term, parsed)


@det("read_term_from_atom", 3)
def read_term_from_atom(m, atom, term, options):
    a = deref(atom)
    if type(a) is Var:
        raise instantiation_error()
    item = Reader(_ops(m), _flags(m)).read_item(text_of(a))
    return _unify_read(m, item, term, _read_options(options))


# -- operators -------------------------------------------------------------------------------

@det("op", 3)
def op_3(m, p, t, names):
    _ops(m).add(p, t, names)
    return True


@nondet("current_op", 3)
def current_op(m, p, t, name):
    pv, tv, nv = deref(p), deref(t), deref(name)
    if type(pv) is not Var and (type(pv) is not int or not 0 <= pv <= 1200):
        raise domain_error("operator_priority", pv)
    if type(tv) is not Var and (type(tv) is not str or tv not in ALL_TYPES):
        raise domain_error("operator_specifier", tv)
    if type(nv) is not Var and type(nv) is not str:
        raise type_error("atom", nv)
    # filter in Python first: a unification that fails half-way would leave bindings behind
    for op_p, op_t, op_n in list(_ops(m).entries()):
        if (type(nv) is str and op_n != nv) or (type(pv) is int and op_p != pv) \
                or (type(tv) is str and op_t != tv):
            continue
        if m.unify(Struct("op", (p, t, name)), Struct("op", (op_p, op_t, op_n))):
            yield


@det("portray_clause", 1)
def portray_clause_1(m, t):
    from iras.logic.writer_clause import portray_clause_text

    current_out(m).write(portray_clause_text(t, _ops(m)))
    return True


@det("portray_clause", 2)
def portray_clause_2(m, s, t):
    from iras.logic.writer_clause import portray_clause_text

    output_stream(m, s).write(portray_clause_text(t, _ops(m)))
    return True
