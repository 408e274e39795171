# The dereference the compiled core's hot paths share: its body is here, in the .pxd, so each
# module that cimports it (clausevm.pxd) gets it as a C inline function (no call, the Var
# fields read from the struct). hotpath.py gives the same name to Python code and to the
# pure-Python engine (terms.deref). A change here takes a rebuild of the cimporting modules.
from iras.logic.terms cimport Var


cpdef inline object deref(object t):
    cdef Var v
    while type(t) is Var:
        v = <Var>t
        r = v.ref
        if r is None:
            return t
        t = r
    return t
