"""Clauses as trees of records that compiled code runs (no Python frame per clause call).

What the data is:
  Node  = one head argument or body term: kind (VOID, FIRST, VAL, CONST, STRUCT, UNIFY), the
          variable's env slot, its argument position `pos` in the parent structure, the
          constant and its kind (ckind: C_ATOM, C_NUM, C_EQ, C_SAME; a structure's arity), the
          functor `name` and
          the read-mode `subs` of a structure (first-met variables first), and `wnode`: the
          build tree of the same structure for write mode (an unbound argument)
  Goal  = one body goal: kind (G_ARGS, G_CTRL: the cut barrier appended, G_CUT: the barrier
          as args, G_NONE: no arguments), its predicate and argument Nodes; or a control
          construct compiled into the body (G_ITE, G_IT, G_OR, G_NOT: compile._Gen.assemble)
          with the tuples of Goals of its parts as `subs`
  Op    = one body goal run in place after the head (compile.py's inlined prefix): kind
          (I_CUT, I_ALIAS, I_UNIFY, I_IS, I_CMP, I_TYPE, I_DET), a slot, a code (the comparison
          or type test), a predicate (errors name it), Nodes, an arithmetic tree, and `rest`:
          the goals after it as frames (run so when a unification wakes attribute hooks)
  Code  = a clause: env size, head Nodes (one per argument), the Ops, the body Goals after
          them, and `allgoals`: the whole body as frames (when the head wakes hooks)

Code.run(m, args, nxt, cb) is a compiled clause function (see compile.py) doing what the
generated Python of the same clause does: unify the head argument by argument, then return
the body frames or None. Built only when this module is compiled (compile_tree.code_of);
the pure-Python engine runs the generated functions. Depth is bounded by compile.MAX_DEPTH:
the walks of Node trees recurse at most that deep.
"""

from __future__ import annotations

from iras.logic.hotpath import deref
from iras.logic.terms import Struct, Var, _next_serial

NODE_KINDS = (0, 1, 2, 3, 4, 5)
CONST_KINDS = (0, 1, 2, 3)
GOAL_KINDS = (0, 1, 2, 3, 4, 5, 6, 7)
# C ints compiled (clausevm.pxd); the tuples name them for compile_tree
VOID, FIRST, VAL, CONST, STRUCT, UNIFY = NODE_KINDS
C_ATOM, C_NUM, C_EQ, C_SAME = CONST_KINDS
G_ARGS, G_CTRL, G_CUT, G_NONE, G_ITE, G_IT, G_OR, G_NOT = GOAL_KINDS
OP_KINDS = (0, 1, 2, 3, 4, 5, 6)
I_CUT, I_ALIAS, I_UNIFY, I_IS, I_CMP, I_TYPE, I_DET = OP_KINDS
ARITH_KINDS = (0, 1, 2, 3, 4, 5, 6)
A_INT, A_VAR, A_ADD, A_SUB, A_MUL, A_NEG, A_GEN = ARITH_KINDS
CMP_OPS = ("<", ">", "<=", ">=", "==", "!=")
TESTS = ("var", "nonvar", "atom", "integer", "float", "number", "atomic", "compound",
         "callable")
BIG = 1 << 64  # compile.BIG: a product with a factor this small is quick in C
INLINE = [None, None]  # compile.inline_det, compile.inline_eval (set by compile_tree)
CTRL = [None] * 5  # control.C_ITE, C_THEN, C_OR, C_NOT, C_NOT_SUCC (set by compile_tree)


class MachineState:
    """The solver fields compiled code reads per call: machine.Machine's base (compiled, C
    fields; iras.logic.fields makes them slots for Python code)."""

    def __init__(self):
        self.trail: list = []
        self.cps: list = []
        self.vb = -1
        self.wake: list = []


class Node:
    """One term of a clause as the compiled walk reads it (see the module docstring)."""

    def __init__(self, kind, slot=0, pos=0, ckind=0, name=None, value=None, subs=(),
                 wnode=None):
        self.kind = kind
        self.slot = slot
        self.pos = pos
        self.ckind = ckind
        self.name = name
        self.value = value
        self.subs = subs
        self.wnode = wnode


class Goal:
    """One body goal: how its frame's arguments are made, its predicate, argument Nodes."""

    def __init__(self, kind, pred, subs=()):
        self.kind = kind
        self.pred = pred
        self.subs = subs


class Op:
    """One inlined body goal (see the module docstring)."""

    def __init__(self, kind, slot=-1, code=0, pred=None, a=None, b=None, fa=None, fb=None,
                 subs=(), rest=()):
        self.kind = kind
        self.slot = slot
        self.code = code
        self.pred = pred
        self.a = a
        self.b = b
        self.fa = fa
        self.fb = fb
        self.subs = subs
        self.rest = rest


class Code:
    """A compiled clause: call it (or .run) as fn(m, args, nxt, cb)."""

    def __init__(self, nslots, head, ops, goals, allgoals, label):
        self.nslots = nslots
        self.head = head
        self.ops = ops
        self.goals = goals
        self.allgoals = allgoals
        self.label = label

    def __call__(self, m, args, nxt, cb):
        return self.run(m, args, nxt, cb)

    def __repr__(self):
        return f"<clause code {self.label}>"

    def run(self, m: MachineState, args: tuple, nxt, cb):
        """Unify the head with `args`; return the body's frames, or None on failure."""
        p: Node
        o: Op
        env = [None] * self.nslots
        vb = m.vb
        trail = m.trail
        head = self.head
        for i in range(len(head)):
            p = head[i]
            if p.kind == FIRST:
                env[p.slot] = args[i]
            elif p.kind != VOID and not self.get(m, p, args[i], env, vb, trail):
                return None
        ops = self.ops
        if len(ops):
            if m.wake:  # hooks woken by the head run before the body: all of it as frames
                return self.frames(self.allgoals, env, nxt, cb)
            for i in range(len(ops)):
                o = ops[i]
                if not self.inline(m, o, env, cb):
                    return None
                if o.kind == I_UNIFY and m.wake:  # hooks woken by it: the rest as frames
                    return self.frames(o.rest, env, nxt, cb)
        return self.frames(self.goals, env, nxt, cb)

    def inline(self, m, o: Op, env: list, cb):
        """Run inlined goal o (1: go on, 0: the clause fails)."""
        k = o.kind
        if k == I_TYPE:
            t = deref(env[o.slot])
            c = o.code
            tt = type(t)
            if c == 0:
                return 1 if tt is Var else 0
            if c == 1:
                return 0 if tt is Var else 1
            if c == 2:
                return 1 if tt is str else 0
            if c == 3:
                return 1 if tt is int else 0
            if c == 4:
                return 1 if tt is float else 0
            if c == 5:
                return 1 if tt is int or tt is float else 0
            if c == 6:
                return 0 if tt is Var or tt is Struct else 1
            if c == 7:
                return 1 if tt is Struct else 0
            return 1 if tt is str or tt is Struct else 0
        if k == I_IS:
            r = self.arith(m, o.fa, o.a, env, o.pred)
            if o.slot >= 0:
                env[o.slot] = r
            return 1
        if k == I_CMP:
            x = self.arith(m, o.fa, o.a, env, o.pred)
            y = self.arith(m, o.fb, o.b, env, o.pred)
            c = o.code
            if c == 0:
                return 1 if x < y else 0
            if c == 1:
                return 1 if x > y else 0
            if c == 2:
                return 1 if x <= y else 0
            if c == 3:
                return 1 if x >= y else 0
            if c == 4:
                return 1 if x == y else 0
            return 1 if x != y else 0
        if k == I_CUT:
            cps = m.cps
            if len(cps) > cb:
                del cps[cb:]
                m.vb = cps[-1][2]
            return 1
        if k == I_ALIAS:
            x = self.build(o.a, env)
            if o.slot >= 0:
                env[o.slot] = x
            return 1
        if k == I_UNIFY:
            x = self.build(o.a, env)
            y = self.build(o.b, env)
            return 1 if m.unify(x, y) else 0
        args = tuple([self.build(q, env) for q in o.subs])  # I_DET
        return 1 if INLINE[0](m, o.pred, *args) else 0

    def arith(self, m, f, t, env: list, pred):
        """The value of arithmetic term t: its integer tree f in C, else eval_arith."""
        if f is not None:
            x = self.fast(f, env)
            if x is not None:
                return x
        return INLINE[1](m, self.build(t, env), pred)

    def fast(self, f, env: list):
        """The integer value of tree f, or None when a leaf is not an integer (or a product
        of two big factors: eval_arith multiplies those in pieces)."""
        k = f.kind
        if k == A_VAR:
            t = deref(env[f.slot])
            return t if type(t) is int else None
        if k == A_INT:
            return f.value
        if k == A_GEN:
            return None
        a = self.fast(f.subs[0], env)
        if a is None:
            return None
        if k == A_NEG:
            return -a
        b = self.fast(f.subs[1], env)
        if b is None:
            return None
        if k == A_ADD:
            return a + b
        if k == A_SUB:
            return a - b
        if -BIG < a < BIG or -BIG < b < BIG:
            return a * b
        return None

    def get(self, m, p: Node, t, env: list, vb, trail: list):
        """Unify term t with head Node p (1: done, 0: no match)."""
        s: Struct
        q: Node
        k = p.kind
        if k == VOID:
            return 1
        if k == FIRST:
            env[p.slot] = t
            return 1
        t = deref(t)
        if k == CONST:
            c = p.value
            if type(t) is Var:
                return bind_to(m, t, c, vb, trail)
            if t is c:
                return 1
            ck = p.ckind
            if ck == C_ATOM:
                return 1 if type(t) is str and t == c else 0
            if ck == C_NUM:
                return 1 if type(t) is type(c) and t == c else 0
            if ck == C_EQ:
                return 1 if t == c else 0
            return 0
        if k == STRUCT:
            if type(t) is Var:
                return bind_to(m, t, self.build(p.wnode, env), vb, trail)
            if type(t) is not Struct:
                return 0
            s = t
            subs = p.subs
            targs = s.args
            if len(targs) != p.ckind or (s.name is not p.name and s.name != p.name):
                return 0
            for i in range(len(subs)):
                q = subs[i]
                if q.kind == FIRST:
                    env[q.slot] = targs[q.pos]
                elif not self.get(m, q, targs[q.pos], env, vb, trail):
                    return 0
            return 1
        if k == VAL:
            y = deref(env[p.slot])
            if t is y:
                return 1
            if type(t) is Var:
                if type(y) is not Var:
                    return bind_to(m, t, y, vb, trail)
            elif type(y) is Var:
                return bind_to(m, y, t, vb, trail)
            return 1 if m.unify(y, t) else 0  # two variables (the younger is bound) or terms
        # UNIFY: a ground subterm past the size bounds
        return 1 if m.unify(p.value, t) else 0

    def build(self, p: Node, env: list):
        """The term of body/write-mode Node p (new variables go into env)."""
        v: Var
        s: Struct
        k = p.kind
        if k == VAL:
            return env[p.slot]
        if k == CONST:
            return p.value
        if k == STRUCT:
            subs = p.subs
            n = len(subs)
            if n == 2:
                args = (self.build(subs[0], env), self.build(subs[1], env))
            elif n == 1:
                args = (self.build(subs[0], env),)
            elif n == 3:
                args = (self.build(subs[0], env), self.build(subs[1], env),
                        self.build(subs[2], env))
            else:
                args = tuple([self.build(q, env) for q in subs])
            s = Struct.__new__(Struct)
            s.name = p.name
            s.args = args
            return s
        v = Var.__new__(Var)
        v.serial = _next_serial()
        if k == FIRST:
            env[p.slot] = v
        return v

    def goal_args(self, g: Goal, env: list, cb):
        """The argument tuple of body goal g's frame."""
        k = g.kind
        if k == G_CUT:
            return cb
        if k == G_NONE:
            return ()
        subs = g.subs
        n = len(subs)
        if k == G_CTRL:
            if n == 0:
                return (cb,)
            if n == 1:
                return (self.build(subs[0], env), cb)
            return tuple([self.build(q, env) for q in subs] + [cb])
        if n == 2:
            return (self.build(subs[0], env), self.build(subs[1], env))
        if n == 1:
            return (self.build(subs[0], env),)
        if n == 3:
            return (self.build(subs[0], env), self.build(subs[1], env),
                    self.build(subs[2], env))
        return tuple([self.build(q, env) for q in subs])

    def frames(self, goals: tuple, env: list, nxt, cb):
        """Body goals as a frame chain ending in nxt (arguments built left to right)."""
        g: Goal
        h: Goal
        n = len(goals)
        if n == 0:
            return nxt
        g = goals[0]
        if n == 1 and g.kind < G_ITE:
            return (g.pred, self.goal_args(g, env, cb), nxt)
        if n == 2 and g.kind < G_ITE:
            h = goals[1]
            if h.kind < G_ITE:
                a = self.goal_args(g, env, cb)
                return (g.pred, a, (h.pred, self.goal_args(h, env, cb), nxt))
        return self.assemble(goals, self.build_all(goals, env, cb), nxt)

    def build_all(self, goals: tuple, env: list, cb):
        """The goals' argument tuples in source order (a list of those for a construct)."""
        g: Goal
        out = []
        for i in range(len(goals)):
            g = goals[i]
            if g.kind < G_ITE:
                out.append(self.goal_args(g, env, cb))
            else:
                out.append([self.build_all(sub, env, cb) for sub in g.subs])
        return out

    def assemble(self, goals: tuple, built: list, cur):
        """The frame chain of goals (arguments `built`) ending in cur (compile._Gen.assemble)."""
        g: Goal
        for j in range(len(goals) - 1, -1, -1):
            g = goals[j]
            k = g.kind
            if k < G_ITE:
                cur = (g.pred, built[j], cur)
                continue
            parts = built[j]
            subs = g.subs
            if k == G_OR:
                a = self.assemble(subs[0], parts[0], cur)
                b = self.assemble(subs[1], parts[1], cur)
                cur = (CTRL[2], (a, b), None)
            elif k == G_NOT:
                box = [0]
                x = self.assemble(subs[0], parts[0], (CTRL[4], box, None))
                cur = (CTRL[3], (box, x, cur), None)
            else:
                box = [0]
                t = self.assemble(subs[1], parts[1], cur)
                e = self.assemble(subs[2], parts[2], cur) if k == G_ITE else None
                c = self.assemble(subs[0], parts[0], (CTRL[1], (box, t), None))
                cur = (CTRL[0], (box, c, e), None)
        return cur


def bind_to(m, v: Var, x, vb, trail: list):
    """Bind unbound v to x (1): in place, trailed when older than vb, or by m.bind when it
    has attributes (their hooks are woken)."""
    if v.attrs is not None:
        m.bind(v, x)
        return 1
    v.ref = x
    if v.serial < vb:
        trail.append(v)
    return 1


__all__ = ["Code", "Goal", "MachineState", "Node", "Op"]
