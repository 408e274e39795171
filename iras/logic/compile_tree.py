"""Translate a clause into a clausevm.Code tree (compiled code runs it: no Python frame).

code_of(head, body, ...) returns the Code, or None when the clause needs the generated Python
of compile.py (a non-ground subterm past the size bounds), or when clausevm runs as Python (the tree walk is then slower than the generated
function). Variables, first occurrences, the inlined goals and the body frames follow
compile._Gen's rules, so both kinds of clause function make the same terms.
"""

from __future__ import annotations

from iras.logic import clausevm as vm
from iras.logic.compile import control_parts, flatten_conj
from iras.logic.database import K_DET, K_USER
from iras.logic.terms import PString, Struct, Var, deref

VOID, FIRST, VAL, CONST, STRUCT, UNIFY = vm.NODE_KINDS
C_ATOM, C_NUM, C_EQ, C_SAME = vm.CONST_KINDS
G_ARGS, G_CTRL, G_CUT, G_NONE, G_ITE, G_IT, G_OR, G_NOT = vm.GOAL_KINDS
I_CUT, I_ALIAS, I_UNIFY, I_IS, I_CMP, I_TYPE, I_DET = vm.OP_KINDS
A_INT, A_VAR, A_ADD, A_SUB, A_MUL, A_NEG, A_GEN = vm.ARITH_KINDS
CMP_OPS = vm.CMP_OPS
ENABLED = not str(getattr(vm, "__file__", "")).endswith(".py")
CONSTRUCTS = {"ite": G_ITE, "it": G_IT, "or": G_OR, "not": G_NOT}  # compile.control_parts


class Fallback(Exception):
    """The clause needs compile.py's generated Python."""


class _Tree:
    """Node builder for one clause: env slots and the variables met so far."""

    def __init__(self, gen):
        self.gen = gen  # a compile._Gen with count_vars done (the counts and the rules)
        self.slots: dict[int, int] = {}
        self.seen: set[int] = set()

    def slot(self, k: int) -> int:
        s = self.slots.get(k)
        if s is None:
            s = self.slots[k] = len(self.slots)
        return s

    def var_node(self, x, seen: set) -> vm.Node:
        k = id(x)
        if self.gen.count[k] == 1:
            return vm.Node(VOID)
        if k in seen:
            return vm.Node(VAL, slot=self.slot(k))
        seen.add(k)
        return vm.Node(FIRST, slot=self.slot(k))

    def build(self, x, seen: set, depth: int = 0) -> vm.Node:
        """A body/write-mode Node (as compile._Gen.build)."""
        from iras.logic.compile import MAX_DEPTH, MAX_NODES, term_size_ground

        x = deref(x)
        if type(x) is Var:
            return self.var_node(x, seen)
        if type(x) is not Struct:
            return vm.Node(CONST, value=x)
        size, ground = term_size_ground(x, MAX_NODES)
        if ground:
            return vm.Node(CONST, value=x)
        if depth >= MAX_DEPTH or size > MAX_NODES:
            raise Fallback
        subs = tuple(self.build(a, seen, depth + 1) for a in x.args)
        return vm.Node(STRUCT, name=x.name, ckind=len(x.args), subs=subs)

    def get(self, x, depth: int = 0) -> vm.Node:
        """A head Node (as compile._Gen.get): read-mode subs, write-mode build tree."""
        from iras.logic.compile import MAX_DEPTH, MAX_NODES, term_size_ground

        x = deref(x)
        tx = type(x)
        if tx is Var:
            return self.var_node(x, self.seen)
        if tx is not Struct:
            if tx is str:
                ck = C_ATOM
            elif tx is int or tx is float:
                ck = C_NUM
            elif tx is PString:
                ck = C_EQ
            else:
                ck = C_SAME
            return vm.Node(CONST, value=x, ckind=ck)
        size, ground = term_size_ground(x, MAX_NODES)
        if depth >= MAX_DEPTH or size > MAX_NODES:
            if not ground:
                raise Fallback
            return vm.Node(UNIFY, value=x)
        before = set(self.seen)
        wnode = self.build(x, before, depth)
        firsts = []
        rest = []
        for i, a in enumerate(x.args):  # compile._Gen.unpack_target: first-met variables
            a = deref(a)
            if type(a) is Var:
                k = id(a)
                if self.gen.count[k] == 1:
                    continue
                if k not in self.seen:
                    self.seen.add(k)
                    firsts.append(vm.Node(FIRST, slot=self.slot(k), pos=i))
                    continue
            rest.append((i, a))
        subs = list(firsts)
        for i, a in rest:
            q = self.get(a, depth + 1)
            q.pos = i
            subs.append(q)
        self.seen |= before
        return vm.Node(STRUCT, name=x.name, ckind=len(x.args), subs=tuple(subs), wnode=wnode)

    def goal(self, g) -> vm.Goal:
        """A body goal's frame (as compile._Gen.simple_frame; an arithmetic goal calls the
        built-in itself where compile.py may make a function of its own)."""
        from iras.logic.compile import arg_fast_pred

        gen = self.gen
        if type(g) is Var:
            return vm.Goal(G_CTRL, gen.call_pred, (self.build(g, self.seen),))
        if type(g) is str:
            if g == "!":
                return vm.Goal(G_CUT, gen.cut_pred)
            p = gen.db.get(g, 0)
            return vm.Goal(G_CTRL if (g, 0) in gen.ctrl_keys else G_NONE, p)
        if type(g) is not Struct:
            return vm.Goal(G_CTRL, gen.call_pred, (vm.Node(CONST, value=g),))
        key = (g.name, len(g.args))
        p = gen.db.get(*key)
        if key == ("arg", 3) and p.builtin and p.kind == K_USER:
            dollar = gen.db.get("$arg", 3)
            if dollar.kind == K_DET:
                p = arg_fast_pred(p, dollar)
        subs = tuple(self.build(a, self.seen) for a in g.args)
        return vm.Goal(G_CTRL if key in gen.ctrl_keys else G_ARGS, p, subs)

    def frames(self, goals, seen: set) -> tuple:
        """The Goals of `goals` built from the variables in `seen` (a copy is used)."""
        saved = self.seen
        self.use(set(seen))
        try:
            return self.items(goals, 0)
        finally:
            self.use(saved)

    def items(self, goals, depth: int) -> tuple:
        """Goals and compiled control constructs, left to right (compile._Gen.items)."""
        out = []
        for g in goals:
            g = deref(g)
            if type(g) is str and g == "true" and depth:
                continue
            ctl = control_parts(g, depth)
            if ctl is None:
                out.append(self.goal(g))
            else:
                kind, *parts = ctl
                subs = tuple(self.items(flatten_conj(b), depth + 1) for b in parts)
                out.append(vm.Goal(CONSTRUCTS[kind], None, subs))
        return tuple(out)

    def use(self, seen: set) -> None:
        self.seen = seen
        self.gen.seen = seen  # compile._Gen's rules read the same set

    # -- the inlined prefix (as compile._Gen.body and _Gen.inline) -------------------------
    def prefix(self, goals) -> int:
        """How many leading goals compile.py inlines (compile._Gen.inline_count)."""
        n = self.gen.inline_count(goals)
        self.use(self.gen.seen)
        return n

    def inline(self, g) -> vm.Op:
        from iras.logic.compile import ARITH_CMP, TYPE_TESTS

        gen = self.gen
        if type(g) is str:  # '!'
            return vm.Op(I_CUT)
        key = (g.name, len(g.args))
        if key == ("=", 2):
            alias = gen.alias_side(g)
            if alias is None:
                a = self.build(g.args[0], self.seen)
                return vm.Op(I_UNIFY, a=a, b=self.build(g.args[1], self.seen))
            x, t = alias
            node = self.build(t, self.seen)
            return vm.Op(I_ALIAS, slot=self.new_slot(x), a=node)
        if key == ("is", 2):
            a, fa = self.arith(g.args[1])
            slot = self.new_slot(deref(g.args[0]))
            return vm.Op(I_IS, slot=slot, pred=gen.db.get("is", 2), a=a, fa=fa)
        p = gen.db.get(*key)
        if key in ARITH_CMP:
            a, fa = self.arith(g.args[0])
            b, fb = self.arith(g.args[1])
            return vm.Op(I_CMP, code=CMP_OPS.index(ARITH_CMP[key]), pred=p, a=a, fa=fa, b=b,
                         fb=fb)
        if key in TYPE_TESTS:
            x = deref(g.args[0])
            if type(x) is Var:
                return vm.Op(I_TYPE, slot=self.slot(id(x)), code=vm.TESTS.index(g.name))
        return vm.Op(I_DET, pred=p, subs=tuple(self.build(a, self.seen) for a in g.args))

    def new_slot(self, x) -> int:
        """The slot a variable named by an inlined goal gets (-1: it occurs only there)."""
        k = id(x)
        if self.gen.count[k] > 1 and k not in self.seen:
            self.seen.add(k)
            return self.slot(k)
        return -1

    def arith(self, t):
        """(term Node, integer tree or None) of an arithmetic term (compile._Gen.fast)."""
        return self.build(t, self.seen), self.fast(t, 0)

    def fast(self, t, depth: int):
        from iras.logic.compile import MAX_DEPTH

        t = deref(t)
        if type(t) is int:
            return vm.Node(A_INT, value=t)
        if type(t) is Var:
            return vm.Node(A_VAR, slot=self.slot(id(t)))
        if type(t) is Struct and depth < MAX_DEPTH:
            ops = {"+": A_ADD, "-": A_SUB, "*": A_MUL}
            if len(t.args) == 2 and t.name in ops:
                a = self.fast(t.args[0], depth + 1)
                b = self.fast(t.args[1], depth + 1) if a is not None else None
                if b is not None:
                    return vm.Node(ops[t.name], subs=(a, b))
            elif len(t.args) == 1 and t.name == "-":
                a = self.fast(t.args[0], depth + 1)
                if a is not None:
                    return vm.Node(A_NEG, subs=(a,))
        return None


def code_of(head, body, db, ctrl_keys, cut_pred, call_pred, label: str = "clause"):
    """The clausevm.Code of clause `head :- body`, or None (see the module docstring)."""
    from iras.logic.compile import _Gen, inline_det, inline_eval

    if not ENABLED:
        return None
    from iras.logic import control as ctl

    vm.INLINE[:] = [inline_det, inline_eval]
    vm.CTRL[:] = [ctl.C_ITE, ctl.C_THEN, ctl.C_OR, ctl.C_NOT, ctl.C_NOT_SUCC]
    gen = _Gen(db, ctrl_keys, cut_pred, call_pred)
    head = deref(head)
    gen.count_vars(head)
    gen.count_vars(body)
    tree = _Tree(gen)
    args = head.args if type(head) is Struct else ()
    try:
        nodes = tuple(tree.get(a) for a in args)
        tree.use(tree.seen)
        goals = [g for g in flatten_conj(body) if not (type(g) is str and g == "true")]
        n = tree.prefix(goals)
        allgoals = tree.frames(goals, tree.seen) if n else ()
        ops = []
        for i, g in enumerate(goals[:n]):
            op = tree.inline(g)
            if op.kind == I_UNIFY:
                op.rest = tree.frames(goals[i + 1:], tree.seen)
            ops.append(op)
        rest = tree.frames(goals[n:], tree.seen)
    except Fallback:
        return None
    return vm.Code(len(tree.slots), nodes, tuple(ops), rest, allgoals, label)


__all__ = ["ENABLED", "code_of"]
