# Cython declarations for clausevm.py (the compiled core, setup.py): a clause as a tree of
# Node records that compiled code walks (no Python frame per clause call).
cimport cython
from iras.logic.terms cimport Var, Struct
from iras.logic.hotpath cimport deref  # a C inline function (hotpath.pxd)

cdef int VOID, FIRST, VAL, CONST, STRUCT, UNIFY
cdef int C_ATOM, C_NUM, C_EQ, C_SAME
cdef int G_ARGS, G_CTRL, G_CUT, G_NONE, G_ITE, G_IT, G_OR, G_NOT
cdef int I_CUT, I_ALIAS, I_UNIFY, I_IS, I_CMP, I_TYPE, I_DET
cdef int A_INT, A_VAR, A_ADD, A_SUB, A_MUL, A_NEG, A_GEN
cdef object BIG

cdef class MachineState:
    cdef public list trail
    cdef public list cps
    cdef public object vb
    cdef public list wake

@cython.final
cdef class Node:
    cdef public int kind
    cdef public int slot
    cdef public int pos
    cdef public int ckind
    cdef public object name
    cdef public object value
    cdef public tuple subs
    cdef public Node wnode

@cython.final
cdef class Goal:
    cdef public int kind
    cdef public object pred
    cdef public tuple subs

@cython.final
cdef class Op:
    cdef public int kind
    cdef public int slot
    cdef public int code
    cdef public object pred
    cdef public Node a
    cdef public Node b
    cdef public Node fa
    cdef public Node fb
    cdef public tuple subs
    cdef public tuple rest

@cython.final
cdef class Code:
    cdef public int nslots
    cdef public tuple head
    cdef public tuple ops
    cdef public tuple goals
    cdef public tuple allgoals
    cdef public object label
    cpdef run(self, MachineState m, tuple args, nxt, cb)
    cdef int get(self, m, Node p, t, list env, object vb, list trail) except -1
    cdef int inline(self, MachineState m, Op o, list env, cb) except -1
    cdef object arith(self, m, Node f, Node t, list env, pred)
    cdef object fast(self, Node f, list env)
    cdef object build(self, Node p, list env)
    cdef object goal_args(self, Goal g, list env, cb)
    cdef object frames(self, tuple goals, list env, nxt, cb)
    cdef list build_all(self, tuple goals, list env, cb)
    cdef object assemble(self, tuple goals, list built, cur)

cdef int bind_to(m, Var v, object x, object vb, list trail) except -1  # gcc inlines it
