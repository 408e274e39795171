# Cython declarations for terms.py (the compiled core, setup.py): Var and Struct become
# extension types with C-level fields; the pure-Python module is unchanged without Cython.
cimport cython

cdef class Var:
    cdef public object ref
    cdef public object attrs
    cdef public object serial

cdef class Struct:
    cdef public object args
    cdef public object name

@cython.locals(v=Var)
cpdef deref(t)
