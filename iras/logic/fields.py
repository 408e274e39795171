"""Plain slot access to the compiled core's term fields from Python code.

What the data is:
  TYPES = the extension types whose object fields Python code reads per proof step (Var, Struct,
          Clause, Pred, Machine and its base MachineState): compiled by Cython, their
          `cdef public object` fields are getset descriptors, a C call per read (41 ns measured
          against 15 ns for a slot), and every clause function compile.py generates at consult
          time is Python reading them

install() replaces each such descriptor by a member descriptor (PyMemberDef, T_OBJECT_EX, the
kind `__slots__` makes) at the same offset, found by probing: a fresh instance gets a sentinel
through the old descriptor and the one word of the object that holds it is the field. CPython
then specialises the reads and writes (LOAD_ATTR_SLOT). Compiled code reads the C struct
directly and is not affected. Nothing changes when the core runs as Python (the fields are
slots already), on a Python without ctypes, or when a probe is not conclusive; `del` of a field
(never done by the engine) would leave NULL where Cython expects an object, as with a slot.
"""

from __future__ import annotations

import gc

T_OBJECT_EX = 16  # structmember.h: an object field, AttributeError when NULL
WORD = 8
_KEEP: list = []  # the PyMemberDef structs must live as long as the types


def install() -> list[str]:
    """Make the compiled types' object fields plain slots; return the names done ('T.f')."""
    from iras.logic.clausevm import MachineState
    from iras.logic.database import Clause, Pred
    from iras.logic.machine import Machine
    from iras.logic.terms import Struct, Var

    try:
        import ctypes
    except ImportError:
        return []
    done: list[str] = []
    for cls in (Var, Struct, Clause, Pred, MachineState, Machine):
        done += _install_type(ctypes, cls)
    return done


def _install_type(ctypes, cls) -> list[str]:
    getset = type(type.__dict__["__name__"])
    fields = [n for n, d in vars(cls).items() if type(d) is getset and not n.startswith("__")]
    if not fields or ctypes.sizeof(ctypes.c_void_p) != WORD:
        return []
    api = ctypes.pythonapi

    class PyMemberDef(ctypes.Structure):
        _fields_ = (("name", ctypes.c_char_p), ("type", ctypes.c_int),
                    ("offset", ctypes.c_ssize_t), ("flags", ctypes.c_int),
                    ("doc", ctypes.c_char_p))

    new_member = api.PyDescr_NewMember
    new_member.restype = ctypes.py_object
    new_member.argtypes = [ctypes.py_object, ctypes.POINTER(PyMemberDef)]
    api.PyType_Modified.argtypes = [ctypes.py_object]
    api.PyType_Modified.restype = None
    real = gc.get_referents(vars(cls))  # the type's own dict behind its mappingproxy
    if len(real) != 1 or type(real[0]) is not dict:
        return []
    tdict = real[0]
    done = []
    for name in fields:
        old = tdict[name]
        off = _offset_of(ctypes, cls, old)
        if off is None:
            continue
        d = PyMemberDef(name.encode(), T_OBJECT_EX, off, 0, None)
        new = new_member(cls, ctypes.byref(d))
        if not _agrees(cls, old, new):
            continue
        _KEEP.append(d)
        tdict[name] = new
        done.append(f"{cls.__name__}.{name}")
    api.PyType_Modified(cls)
    return done


def _offset_of(ctypes, cls, desc) -> int | None:
    """The byte offset of an object field: the one word that holds a sentinel set through it."""
    o = cls.__new__(cls)
    s = object()
    try:
        desc.__set__(o, s)
    except (TypeError, AttributeError):  # a C number field (Pred.kind): left as it is
        return None
    hits = [i * WORD for i in range(2, cls.__basicsize__ // WORD)
            if ctypes.c_void_p.from_address(id(o) + i * WORD).value == id(s)]
    return hits[0] if len(hits) == 1 else None


def _agrees(cls, old, new) -> bool:
    """Whether the two descriptors read and write the same field (both ways)."""
    o = cls.__new__(cls)
    a, b = object(), object()
    new.__set__(o, a)
    if old.__get__(o, cls) is not a:
        return False
    old.__set__(o, b)
    return new.__get__(o, cls) is b


__all__ = ["install"]
