# Cython declarations for machine.py (the compiled core, setup.py).
from iras.logic.terms cimport Var, Struct
from iras.logic.hotpath cimport deref  # a C inline function (hotpath.pxd)
from iras.logic.database cimport Pred
from iras.logic.clausevm cimport Code, MachineState

cdef class Machine(MachineState):
    cdef dict __dict__
    cdef public object _budget, _chunk, inferences, ncleanup, interrupted, deadline, mem_base
    cdef public object limit_inferences, flags, db
