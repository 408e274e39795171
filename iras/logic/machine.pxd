# Cython declarations for machine.py (the compiled core, setup.py).
from iras.logic.terms cimport Var, Struct
from iras.logic.database cimport Pred
