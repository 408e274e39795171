# Cython declarations for database.py (the compiled core, setup.py): Clause and Pred become
# extension types with C-level fields; the pure-Python module is unchanged without Cython.
cdef class Clause:
    cdef public object body, born, erased, fn, head, key, pred

cdef class Pred:
    cdef public object allcl, arity, builtin, clauses, defined, discontiguous, dynamic
    cdef public object fn, foreign, idx, indicator, library, multifile, name, nerased
    cdef public object sidx, varcl
    cdef public int kind
