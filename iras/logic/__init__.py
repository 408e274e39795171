"""The iras logic engine: a Prolog embedded in Python (see iras.logic.engine for the API)."""

# first: it decides whether the core modules load compiled or as Python (iras.logic.core)
from iras.logic.core import compiled  # isort: skip
from iras.logic.cyclic import CyclicTermError
from iras.logic.engine import Engine
from iras.logic.errors import PrologError, PrologSyntaxError
from iras.logic.machine import LimitExceeded, PrologHalt
from iras.logic.terms import Blob, PString, Struct, Var

from iras.logic.fields import install as _plain_fields  # isort: skip

_plain_fields()  # the compiled types' fields as slots for the Python code (iras.logic.fields)

__all__ = [
           "Blob",
           "CyclicTermError",
           "Engine",
           "LimitExceeded",
           "PString",
           "PrologError",
           "PrologHalt",
           "PrologSyntaxError",
           "Struct",
           "Var",
           "compiled",
]
