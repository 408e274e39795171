# Cython declarations for compile.py (the compiled core, setup.py): the term types as C types,
# so typed locals read their fields from the structs.
from iras.logic.terms cimport Var, Struct
from iras.logic.hotpath cimport deref  # a C inline function (hotpath.pxd)
