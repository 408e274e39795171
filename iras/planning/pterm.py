"""Frozen snapshots of engine terms for plan records: printable, hashable, JSON-able.

What the data is:
  PTerm   = str | int | float | PVar | PStruct    # an atom is a Python str, as in the engine
  PVar    a planning variable by name ("grasp_1"), still unbound in the plan
  PStruct a compound term; lists are '.'(H, T) cells ending in '[]'

JSON: atoms are strings, numbers numbers, {"var": name}, {"f": name, "args": [...]}.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from iras.logic.terms import Blob, PString, Struct, Var, deref


@dataclass(frozen=True)
class PVar:
    name: str


@dataclass(frozen=True)
class PStruct:
    name: str
    args: tuple


PTerm = Any

_PLAIN = re.compile(r"^[a-z][A-Za-z0-9_]*$")
_SYMBOL = re.compile(r"^[+\-*/\\^<>=~:.?@#&$]+$")


def snapshot(t: Any, name_of: Callable[[Var], str],
             blob_of: Callable[[Any], PTerm] | None = None) -> PTerm:
    """Return the frozen copy of engine term `t`; unbound variables are named by `name_of`,
    opaque objects (a pose matrix) by `blob_of` (default: a placeholder atom)."""
    out: list = []
    work: list = [(0, t)]
    while work:
        state, x = work.pop()
        if state == 0:
            x = deref(x)
            tx = type(x)
            if tx is Struct:
                work.append((1, x))
                for a in reversed(x.args):
                    work.append((0, a))
            elif tx is Var:
                out.append(PVar(name_of(x)))
            elif tx is PString:
                out.append(x.value)
            elif tx is Blob:
                out.append(blob_of(x) if blob_of is not None else f"<{type(x.obj).__name__}>")
            else:
                out.append(x)
        else:
            n = len(x.args)
            args = tuple(out[-n:])
            del out[-n:]
            out.append(PStruct(x.name, args))
    return out[0]


def to_engine(t: PTerm, env: dict[str, Var]) -> Any:
    """Return an engine term for a snapshot; variables by name through `env` (filled)."""
    if isinstance(t, PVar):
        v = env.get(t.name)
        if v is None:
            v = env[t.name] = Var()
        return v
    if isinstance(t, PStruct):
        return Struct(t.name, tuple(to_engine(a, env) for a in t.args))
    return t


def _atom(a: str) -> str:
    if _PLAIN.match(a) or _SYMBOL.match(a) or a in ("[]", "{}", "!", ";", ","):
        return a if a != "," else "','"
    return "'" + a.replace("\\", "\\\\").replace("'", "\\'") + "'"


def text(t: PTerm) -> str:
    """Return Prolog text for a snapshot (lists in bracket notation)."""
    if isinstance(t, PVar):
        return t.name
    if isinstance(t, str):
        return _atom(t)
    if isinstance(t, bool):
        return str(int(t))
    if isinstance(t, (int, float)):
        return repr(t)
    if isinstance(t, PStruct):
        if t.name == "." and len(t.args) == 2:
            items = []
            x = t
            while isinstance(x, PStruct) and x.name == "." and len(x.args) == 2:
                items.append(text(x.args[0]))
                x = x.args[1]
            tail = "" if x == "[]" else "|" + text(x)
            return "[" + ", ".join(items) + tail + "]"
        if t.name == "-" and len(t.args) == 2:
            return f"{text(t.args[0])}-{text(t.args[1])}"
        return _atom(t.name) + "(" + ", ".join(text(a) for a in t.args) + ")"
    return str(t)


def to_json(t: PTerm) -> Any:
    """Return the JSON-able form of a snapshot."""
    if isinstance(t, PVar):
        return {"var": t.name}
    if isinstance(t, PStruct):
        return {"f": t.name, "args": [to_json(a) for a in t.args]}
    return t


def from_json(j: Any) -> PTerm:
    """Inverse of to_json."""
    if isinstance(j, dict):
        if "var" in j:
            return PVar(j["var"])
        return PStruct(j["f"], tuple(from_json(a) for a in j["args"]))
    return j


def pvars(t: PTerm) -> list[str]:
    """Return the variable names in a snapshot, left to right, without repeats."""
    out: list[str] = []
    stack = [t]
    while stack:
        x = stack.pop()
        if isinstance(x, PVar):
            if x.name not in out:
                out.append(x.name)
        elif isinstance(x, PStruct):
            stack.extend(reversed(x.args))
    return out


def functor(t: PTerm) -> tuple[str, int]:
    if isinstance(t, PStruct):
        return (t.name, len(t.args))
    return (str(t), 0)
