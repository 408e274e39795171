"""Compile a clause into a Python function (specialised head unification, pre-built body).

A compiled clause is `fn(m, args, nxt, cb) -> continuation | None`:
  m     the Machine (m.trail, m.vb: variables with serial < vb must be trailed)
  args  the goal's argument tuple
  nxt   the continuation after the goal (a frame, see machine.py)
  cb    the cut barrier: the choicepoint-stack height when the predicate was called
It unifies the head argument by argument, dispatching on the dereferenced type (read mode
takes a structure apart, write mode builds only what is needed and binds), and returns the
body as frames `(pred, args, next)` with argument terms built from Python locals, or None when
the head does not match.

Code depth is bounded: subterms deeper than MAX_DEPTH or larger than MAX_NODES are built with
an iterative template copy and unified generically, so no term makes the compiler or the
generated code recurse deeply.
"""

from __future__ import annotations

from iras.logic.database import K_CTRL, K_DET, K_USER, Pred
from iras.logic.errors import PrologError
from iras.logic.hotpath import deref
from iras.logic.terms import PString, Struct, Var, term_vars

MAX_DEPTH = 4
MAX_NODES = 64
MAX_CTRL_DEPTH = 6  # nesting of control constructs compiled into a body

try:
    from iras.logic.builtins.arith import eval_arith as ARITH
except ImportError:  # before the arithmetic built-ins exist nothing is inlined
    ARITH = None

ARITH_CMP = {("<", 2): "<", (">", 2): ">", ("=<", 2): "<=", (">=", 2): ">=",
             ("=:=", 2): "==", ("=\\=", 2): "!="}
INLINE_TESTS = set(ARITH_CMP) | {("var", 1), ("nonvar", 1), ("atom", 1), ("integer", 1),
                                 ("number", 1), ("atomic", 1), ("compound", 1),
                                 ("callable", 1), ("is_list", 1), ("float", 1),
                                 ("==", 2), ("\\==", 2), ("@<", 2), ("@>", 2), ("@=<", 2),
                                 ("@>=", 2), ("ground", 1)}

# the type tests of builtins/typecheck.py as Python conditions on a dereferenced term {t}
TYPE_TESTS = {
    ("var", 1): "type({t}) is Var", ("nonvar", 1): "type({t}) is not Var",
    ("atom", 1): "type({t}) is str", ("integer", 1): "type({t}) is int",
    ("float", 1): "type({t}) is float",
    ("number", 1): "type({t}) is int or type({t}) is float",
    ("atomic", 1): "type({t}) is not Var and type({t}) is not Struct",
    ("compound", 1): "type({t}) is Struct",
    ("callable", 1): "type({t}) is str or type({t}) is Struct",
}


def inline_eval(m, t, pred):
    """Evaluate arithmetic for an inlined goal; errors name the goal's predicate."""
    try:
        return ARITH(m, t)
    except PrologError as e:
        from iras.logic.machine import fill_context
        raise PrologError(fill_context(e.term, pred)) from None


def inline_det(m, pred, *args):
    """Run a deterministic test built-in inlined in a clause; errors name it."""
    try:
        return pred.fn(m, *args)
    except PrologError as e:
        from iras.logic.machine import fill_context
        raise PrologError(fill_context(e.term, pred)) from None

_FN_SEQ = [0]


def copy_with_env(term, slots: dict, env: list):
    """Copy a template term; template variable v becomes env[slots[id(v)]] (fresh if None)."""
    term = deref(term)
    if type(term) is Var:
        i = slots[id(term)]
        x = env[i]
        if x is None:
            x = env[i] = Var()
        return x
    if type(term) is not Struct:
        return term
    out: list = []
    work: list = [(0, term)]
    while work:
        state, x = work.pop()
        if state == 0:
            x = deref(x)
            tx = type(x)
            if tx is Struct:
                work.append((1, x))
                for a in reversed(x.args):
                    work.append((0, a))
            elif tx is Var:
                i = slots[id(x)]
                v = env[i]
                if v is None:
                    v = env[i] = Var()
                out.append(v)
            else:
                out.append(x)
        else:
            n = len(x.args)
            args = tuple(out[-n:])
            del out[-n:]
            out.append(Struct(x.name, args))
    return out[0]


def term_size_ground(t, limit: int) -> tuple[int, bool]:
    """Return (node count capped at limit+1, is-ground) of a term, iteratively."""
    n = 0
    ground = True
    stack = [t]
    while stack:
        x = deref(stack.pop())
        n += 1
        tx = type(x)
        if tx is Var:
            ground = False
        elif tx is Struct:
            if n > limit and not ground:
                return n, False
            stack.extend(x.args)
    return n, ground


def flatten_conj(body) -> list:
    """Return the goals of a conjunction, left to right (iterative)."""
    out = []
    stack = [body]
    while stack:
        g = deref(stack.pop())
        if type(g) is Struct and g.name == "," and len(g.args) == 2:
            stack.append(g.args[1])
            stack.append(g.args[0])
        else:
            out.append(g)
    return out


class _Gen:
    """Source generator for one clause."""

    def __init__(self, db, ctrl_keys, cut_pred, call_pred):
        self.db = db
        self.ctrl_keys = ctrl_keys
        self.cut_pred = cut_pred
        self.call_pred = call_pred
        self.lines: list[str] = []
        self.consts: dict[str, object] = {}
        self.names: dict[int, str] = {}
        self.count: dict[int, int] = {}
        self.seen: set[int] = set()
        self.ntmp = 0
        self.uses_bind = False
        self.uses_unify = False
        self.helpers: list[tuple] = []  # (const name, fn name, source, (name, arity))

    # -- helpers --------------------------------------------------------------------------
    def emit(self, ind: int, s: str) -> None:
        self.lines.append("    " * ind + s)

    def tmp(self, p: str = "t") -> str:
        self.ntmp += 1
        return f"{p}{self.ntmp}"

    def const(self, obj) -> str:
        name = f"K{len(self.consts)}"
        self.consts[name] = obj
        return name

    def count_vars(self, t) -> None:
        stack = [t]
        while stack:
            x = deref(stack.pop())
            if type(x) is Var:
                k = id(x)
                self.count[k] = self.count.get(k, 0) + 1
                if k not in self.names:
                    self.names[k] = f"v{len(self.names)}"
            elif type(x) is Struct:
                stack.extend(x.args)

    def literal(self, x) -> str:
        tx = type(x)
        if tx is str:
            return repr(x)
        if tx is int:
            return repr(x) if -10**15 < x < 10**15 else self.const(x)
        return self.const(x)

    def deref_into(self, ind: int, src: str) -> str:
        """Emit the dereference of `src` into a new local t, its type into local kt (ty)."""
        t = self.tmp()
        self.emit(ind, f"{t} = {src}")
        self.emit(ind, f"k{t} = type({t})")
        self.emit(ind, f"while k{t} is Var:")
        self.emit(ind + 1, f"r = {t}.ref")
        self.emit(ind + 1, "if r is None: break")
        self.emit(ind + 1, f"{t} = r")
        self.emit(ind + 1, f"k{t} = type({t})")
        return t

    @staticmethod
    def ty(t: str) -> str:
        """The local holding the type of a dereferenced local (see deref_into)."""
        return f"k{t}"

    def bind(self, ind: int, t: str, expr: str) -> None:
        self.uses_bind = True
        self.emit(ind, f"if {t}.attrs is None:")
        self.emit(ind + 1, f"{t}.ref = {expr}")
        self.emit(ind + 1, f"if {t}.serial < m.vb: m.trail.append({t})")
        self.emit(ind, f"elif not m.bind({t}, {expr}): return None")

    # -- building (write mode and body arguments) -----------------------------------------
    def build(self, x, ind: int, depth: int = 0) -> str:
        x = deref(x)
        tx = type(x)
        if tx is Var:
            k = id(x)
            if self.count[k] == 1:  # made here, in term order (as clausevm's trees make it)
                t = self.tmp("s")
                self.emit(ind, f"{t} = Var()")
                return t
            name = self.names[k]
            if k not in self.seen:
                self.emit(ind, f"{name} = Var()")
                self.seen.add(k)
            return name
        if tx is not Struct:
            return self.literal(x)
        size, ground = term_size_ground(x, MAX_NODES)
        if ground:
            return self.const(x)
        if depth >= MAX_DEPTH or size > MAX_NODES:
            return self.build_template(x, ind)
        parts = [self.build(a, ind, depth + 1) for a in x.args]
        return f"Struct({x.name!r}, ({', '.join(parts)},))"

    def build_template(self, x, ind: int) -> str:
        tvars = []
        seen_local: set[int] = set()
        stack = [x]
        while stack:
            y = deref(stack.pop())
            if type(y) is Var:
                if id(y) not in seen_local:
                    seen_local.add(id(y))
                    tvars.append(y)
            elif type(y) is Struct:
                stack.extend(y.args)
        slots = {id(v): i for i, v in enumerate(tvars)}
        init = []
        for v in tvars:
            k = id(v)
            init.append(self.names[k] if k in self.seen else "None")
        env = self.tmp("e")
        res = self.tmp("b")
        self.emit(ind, f"{env} = [{', '.join(init)}]")
        self.emit(ind, f"{res} = copy_with_env({self.const(x)}, {self.const(slots)}, {env})")
        for i, v in enumerate(tvars):
            k = id(v)
            if k not in self.seen and self.count[k] > 1:
                self.emit(ind, f"{self.names[k]} = {env}[{i}]")
                self.seen.add(k)
        return res

    # -- head unification (read mode with write-mode fallback) ----------------------------
    def get(self, x, src: str, ind: int, depth: int = 0) -> None:
        x = deref(x)
        tx = type(x)
        if tx is Var:
            k = id(x)
            if self.count[k] == 1:
                return
            if k in self.seen:
                # a repeated head variable: bind a plain unbound argument at once, else unify
                self.uses_unify = True
                self.uses_bind = True
                ta = self.deref_into(ind, src)
                tb = self.deref_into(ind, self.names[k])
                self.emit(ind, f"if {ta} is not {tb}:")
                ka, kb = self.ty(ta), self.ty(tb)
                self.emit(ind + 1, f"if {ka} is Var and {ta}.attrs is None and {kb} is not Var:")
                self.emit(ind + 2, f"{ta}.ref = {tb}")
                self.emit(ind + 2, f"if {ta}.serial < m.vb: m.trail.append({ta})")
                self.emit(ind + 1, f"elif {kb} is Var and {tb}.attrs is None and {ka} is not Var:")
                self.emit(ind + 2, f"{tb}.ref = {ta}")
                self.emit(ind + 2, f"if {tb}.serial < m.vb: m.trail.append({tb})")
                self.emit(ind + 1, f"elif not m.unify({tb}, {ta}): return None")
            else:
                self.emit(ind, f"{self.names[k]} = {src}")
                self.seen.add(k)
            return
        t = self.deref_into(ind, src)
        if tx is not Struct:
            lit = self.literal(x)
            self.emit(ind, f"if {self.ty(t)} is Var:")
            self.bind(ind + 1, t, lit)
            if tx is str:
                self.emit(ind, f"elif {t} != {lit}: return None")
            elif tx is int or tx is float:
                self.emit(ind, f"elif {self.ty(t)} is not {tx.__name__} or {t} != {lit}: "
                               "return None")
            elif tx is PString:
                self.emit(ind, f"elif {t} != {lit}: return None")
            else:
                self.emit(ind, f"elif {t} is not {lit}: return None")
            return
        size, ground = term_size_ground(x, MAX_NODES)
        if depth >= MAX_DEPTH or size > MAX_NODES:
            expr = self.const(x) if ground else self.build_template(x, ind)
            self.uses_unify = True
            self.emit(ind, f"if not m.unify({expr}, {t}): return None")
            return
        n = len(x.args)
        self.emit(ind, f"if {self.ty(t)} is Var:")
        before = set(self.seen)
        expr = self.build(x, ind + 1, depth)
        self.bind(ind + 1, t, expr)
        after = self.seen
        self.seen = before
        self.emit(ind, f"elif {self.ty(t)} is Struct and {t}.name == {x.name!r} "
                       f"and len({t}.args) == {n}:")
        xs = [self.unpack_target(a) for a in x.args]
        self.emit(ind + 1, f"{', '.join(n for n, _ in xs)}, = {t}.args")
        for a, (xn, done) in zip(x.args, xs):
            if not done:
                self.get(a, xn, ind + 1, depth + 1)
        self.emit(ind, "else: return None")
        self.seen = after | self.seen

    def unpack_target(self, a) -> tuple[str, bool]:
        """The local an argument is unpacked into, and whether that is all its head code: a
        variable met for the first time is unpacked into its own name ('_' when it occurs
        once), anything else into a new local for get()."""
        a = deref(a)
        if type(a) is Var:
            k = id(a)
            if self.count[k] == 1:
                return "_", True
            if k not in self.seen:
                self.seen.add(k)
                return self.names[k], True
        return self.tmp("x"), False

    # -- body ------------------------------------------------------------------------------
    def body(self, body, ind: int) -> None:
        goals = [g for g in flatten_conj(body) if not (type(g) is str and g == "true")]
        n = self.inline_count(goals)
        if n:
            if self.uses_bind or self.uses_unify:
                # attribute hooks woken by the head must run before the body: no inlining
                before = set(self.seen)
                self.emit(ind, "if m.wake:")
                self.frames(goals, ind + 1)
                self.seen = before
            for i, g in enumerate(goals[:n]):
                if self.inline(g, ind):
                    # a unification that may wake attribute hooks: they run before the rest
                    before = set(self.seen)
                    self.emit(ind, "if m.wake:")
                    self.frames(goals[i + 1:], ind + 1)
                    self.seen = before
            goals = goals[n:]
        self.frames(goals, ind)

    # -- inlined deterministic prefix goals ----------------------------------------------
    def inline_count(self, goals) -> int:
        """How many leading goals are inlined (compile_tree's clause trees inline as many).

        Each goal is judged with the variables the ones before it name marked as seen; the
        marks are undone after the scan (self.seen is then a new set of the same members)."""
        n = 0
        saved = set(self.seen)
        while n < len(goals) and self.inlinable(goals[n]):
            g = goals[n]
            if type(g) is Struct and len(g.args) == 2 and g.name == "is":
                self.seen.add(id(deref(g.args[0])))
            elif type(g) is Struct and len(g.args) == 2 and g.name == "=":
                alias = self.alias_side(g)
                for v in ([alias[0]] if alias is not None else term_vars(g)):
                    self.seen.add(id(v))
            n += 1
        self.seen = saved
        return n

    def inlinable(self, g) -> bool:
        if type(g) is str:
            return g == "!"
        if type(g) is not Struct:
            return False
        key = (g.name, len(g.args))
        if key == ("is", 2):
            x = deref(g.args[0])
            return (type(x) is Var and id(x) not in self.seen and self.arith_ok(g.args[1])
                    and ARITH is not None)
        if key == ("=", 2):  # X = T with X new: X names T; otherwise unify in place
            p = self.db.get(*key)
            return p.kind == K_DET and p.builtin and (
                self.alias_side(g) is not None or term_size_ground(g, MAX_NODES)[0] <= MAX_NODES)
        if key in INLINE_TESTS:
            p = self.db.get(*key)
            if p.kind != K_DET or not p.builtin:
                return False
            if key in ARITH_CMP:
                return ARITH is not None and all(self.arith_ok(a) for a in g.args)
            return all(self.all_seen(a) for a in g.args)
        return False

    def alias_side(self, g):
        """For X = T (or T = X) with X a variable not met before: (X, T); else None."""
        for x, t in ((g.args[0], g.args[1]), (g.args[1], g.args[0])):
            x = deref(x)
            if type(x) is Var and id(x) not in self.seen and \
                    all(v is not x for v in term_vars(t)):  # not X = f(X): that unifies
                return x, t
        return None

    def all_seen(self, t) -> bool:
        return all(id(v) in self.seen for v in term_vars(t))

    def arith_ok(self, t) -> bool:
        size, _ = term_size_ground(t, MAX_NODES)
        return size <= MAX_NODES and self.all_seen(t)

    def fast(self, t, ind: int, conds: list, depth: int = 0):
        """Return a Python int expression for t when its leaves are ints, else None."""
        t = deref(t)
        if type(t) is int:
            return repr(t) if -10**15 < t < 10**15 else self.const(t)
        if type(t) is Var:
            x = self.deref_into(ind, self.names[id(t)])
            conds.append(f"{self.ty(x)} is int")
            return x
        if type(t) is Struct and depth < MAX_DEPTH:
            if len(t.args) == 2 and t.name in ("+", "-", "*"):
                a = self.fast(t.args[0], ind, conds, depth + 1)
                b = self.fast(t.args[1], ind, conds, depth + 1) if a is not None else None
                if a is not None and b is not None:
                    if t.name == "*" and not (_small_literal(a) or _small_literal(b)):
                        if not (a.isidentifier() and b.isidentifier()):
                            return None  # the generic path multiplies huge ones in pieces
                        conds.append(f"(-{BIG} < {a} < {BIG} or -{BIG} < {b} < {BIG})")
                    return f"({a} {t.name} {b})"
            elif len(t.args) == 1 and t.name == "-":
                a = self.fast(t.args[0], ind, conds, depth + 1)
                if a is not None:
                    return f"(-{a})"
        return None

    def inline(self, g, ind: int) -> bool | None:
        if type(g) is str:  # '!'
            self.emit(ind, "cps = m.cps")
            self.emit(ind, "if len(cps) > cb:")
            self.emit(ind + 1, "del cps[cb:]")
            self.emit(ind + 1, "m.vb = cps[-1][2]")
            return
        key = (g.name, len(g.args))
        if key == ("=", 2):
            alias = self.alias_side(g)
            if alias is None:  # both sides known: unify (True: the caller checks m.wake)
                self.uses_unify = True
                a = self.build(g.args[0], ind)
                b = self.build(g.args[1], ind)
                self.emit(ind, f"if not m.unify({a}, {b}): return None")
                return True
            x, t = alias
            expr = self.build(t, ind)
            k = id(x)
            if self.count[k] > 1 and k not in self.seen:
                self.emit(ind, f"{self.names[k]} = {expr}")
                self.seen.add(k)
            return False
        if key == ("is", 2):
            x = deref(g.args[0])
            r = self.tmp("r")
            self.arith_into(g.args[1], r, ind, self.const(self.db.get("is", 2)))
            k = id(x)
            if self.count[k] > 1:
                self.emit(ind, f"{self.names[k]} = {r}")
                self.seen.add(k)
            return
        p = self.const(self.db.get(*key))
        if key in ARITH_CMP:
            ra, rb = self.tmp("r"), self.tmp("r")
            self.arith_into(g.args[0], ra, ind, p)
            self.arith_into(g.args[1], rb, ind, p)
            op = ARITH_CMP[key]
            self.emit(ind, f"if not ({ra} {op} {rb}): return None")
            return
        test = TYPE_TESTS.get(key)
        if test is not None:
            x = deref(g.args[0])
            if type(x) is Var:
                t = self.deref_into(ind, self.names[id(x)])
                cond = test.format(t=t).replace(f"type({t})", self.ty(t))
                self.emit(ind, f"if not ({cond}): return None")
                return
        args = ", ".join(self.build(a, ind) for a in g.args)
        self.emit(ind, f"if not inline_det(m, {p}, {args}): return None")

    def arith_into(self, t, r: str, ind: int, pred_const: str) -> None:
        """Emit code evaluating arithmetic t into local r (int fast path, generic fallback)."""
        conds: list = []
        before = len(self.lines)
        expr = self.fast(t, ind, conds)
        t = deref(t)
        if expr is not None and not conds:
            self.emit(ind, f"{r} = {expr}")
            return
        if type(t) is float:
            self.emit(ind, f"{r} = {self.const(t)}")
            return
        if expr is None:
            del self.lines[before:]
            self.emit(ind, f"{r} = inline_eval(m, {self.build(t, ind)}, {pred_const})")
            return
        self.emit(ind, f"if {' and '.join(conds)}: {r} = {expr}")
        self.emit(ind, f"else: {r} = inline_eval(m, {self.build(t, ind)}, {pred_const})")

    def frames(self, goals, ind: int) -> None:
        if not goals:
            self.emit(ind, "return nxt")
            return
        items = self.items(goals, ind, 0)
        self.emit(ind, f"return {self.assemble(items, 'nxt', ind, last=True)}")

    def items(self, goals, ind: int, depth: int) -> list:
        """Build the goals' arguments left to right; return ("s", pred, args) items and
        compiled control items ("ite"/"it"/"or"/"not", sub-item lists...)."""
        out = []
        for g in goals:
            g = deref(g)
            if type(g) is str and g == "true" and depth:
                continue
            ctl = self.control_item(g, ind, depth)
            if ctl is not None:
                out.append(ctl)
            else:
                out.append(("s",) + self.simple_frame(g, ind))
        return out

    def control_item(self, g, ind: int, depth: int):
        """("ite"/"it"/"or"/"not", the parts' item lists...) or None (see control_parts)."""
        parts = control_parts(g, depth)
        if parts is None:
            return None
        kind, *bodies = parts
        return (kind,) + tuple(self.sub(b, ind, depth) for b in bodies)

    def sub(self, body, ind: int, depth: int) -> list:
        return self.items(flatten_conj(body), ind, depth + 1)

    def simple_frame(self, g, ind: int) -> tuple[str, str]:
        if type(g) is Var:
            return self.const(self.call_pred), f"({self.build(g, ind)}, cb)"
        if type(g) is str:
            if g == "!":
                return self.const(self.cut_pred), "cb"
            p = self.db.get(g, 0)
            if (g, 0) in self.ctrl_keys:
                return self.const(p), "(cb,)"
            return self.const(p), "()"
        if type(g) is Struct:
            p = self.db.get(g.name, len(g.args))
            helper = self.arith_helper(g, p, ind)
            if helper is not None:
                return helper
            if (g.name, len(g.args)) == ("arg", 3) and p.builtin and p.kind == K_USER:
                dollar = self.db.get("$arg", 3)
                if dollar.kind == K_DET:
                    p = arg_fast_pred(p, dollar)
            parts = [self.build(a, ind) for a in g.args]
            if (g.name, len(g.args)) in self.ctrl_keys:
                parts.append("cb")
            return self.const(p), f"({', '.join(parts)},)"
        return self.const(self.call_pred), f"({self.literal(g)}, cb)"

    def arith_helper(self, g, p, ind: int):
        """`X is E` or an arithmetic comparison after a call: a frame whose predicate runs a
        function compiled for this goal (int fast path, eval_arith otherwise); None when
        the goal is not one."""
        key = (g.name, len(g.args))
        if ARITH is None or (key != ("is", 2) and key not in ARITH_CMP) or \
                p.kind != K_DET or not p.builtin:
            return None
        vs = term_vars(g)
        if any(self.count[id(v)] < 2 for v in vs):
            return None
        size, _ = term_size_ground(g, MAX_NODES)
        if size > MAX_NODES:
            return None
        names = [self.build(v, ind) for v in vs]  # created (and seen) in the clause
        saved = self.lines
        self.lines = []
        pc = self.const(p)
        if key == ("is", 2):
            r = self.tmp("r")
            self.arith_into(g.args[1], r, 1, pc)
            t = self.deref_into(1, self.build(g.args[0], 1))
            self.emit(1, f"if {self.ty(t)} is Var and {t}.attrs is None:")
            self.emit(2, f"{t}.ref = {r}")
            self.emit(2, f"if {t}.serial < m.vb: m.trail.append({t})")
            self.emit(2, "return True")
            self.emit(1, f"return m.unify({t}, {r})")
        else:
            ra, rb = self.tmp("r"), self.tmp("r")
            self.arith_into(g.args[0], ra, 1, pc)
            self.arith_into(g.args[1], rb, 1, pc)
            self.emit(1, f"return {ra} {ARITH_CMP[key]} {rb}")
        body, self.lines = self.lines, saved
        fname = self.tmp("_a")
        src = f"def {fname}(m, {', '.join(names)}):\n" + "\n".join(body) + "\n"
        kname = f"K{len(self.consts)}"
        self.consts[kname] = None  # the Pred, made once the source is compiled
        self.helpers.append((kname, fname, src, key))
        return kname, f"({', '.join(names)},)"

    def assemble(self, items: list, tail: str, ind: int, last: bool = False) -> str:
        """Emit the frame chain of `items` ending in `tail`; return the local holding it (with
        `last`, the expression of its first frame: the caller returns it)."""
        from iras.logic import control as ctl

        cur = tail
        for j in range(len(items) - 1, -1, -1):
            it = items[j]
            kind = it[0]
            if kind == "s":
                expr = f"({it[1]}, {it[2]}, {cur})"
            elif kind == "or":
                a = self.assemble(it[1], cur, ind)
                b = self.assemble(it[2], cur, ind)
                expr = f"({self.const(ctl.C_OR)}, ({a}, {b}), None)"
            elif kind == "not":
                box = self.tmp("bx")
                self.emit(ind, f"{box} = [0]")
                g = self.assemble(it[1], f"({self.const(ctl.C_NOT_SUCC)}, {box}, None)", ind)
                expr = f"({self.const(ctl.C_NOT)}, ({box}, {g}, {cur}), None)"
            else:  # "ite" / "it"
                box = self.tmp("bx")
                self.emit(ind, f"{box} = [0]")
                t = self.assemble(it[2], cur, ind)
                e = self.assemble(it[3], cur, ind) if kind == "ite" else "None"
                c = self.assemble(it[1], f"({self.const(ctl.C_THEN)}, ({box}, {t}), None)", ind)
                expr = f"({self.const(ctl.C_ITE)}, ({box}, {c}, {e}), None)"
            if last and j == 0:
                return expr
            cur = self.tmp("f")
            self.emit(ind, f"{cur} = {expr}")
        return cur


BIG = 1 << 64  # arith.BIG_OPERAND: a product with a factor this small is quick in C


def _small_literal(expr: str) -> bool:
    """Whether a fast-path expression is an integer literal below BIG."""
    try:
        return abs(int(expr)) < BIG
    except ValueError:
        return False


def has_cut(goal) -> bool:
    """True when a cut sits in the control skeleton (','/;/->/*->) of goal (iterative)."""
    stack = [goal]
    while stack:
        g = deref(stack.pop())
        if type(g) is str and g == "!":
            return True
        if type(g) is Struct and len(g.args) == 2 and g.name in (",", ";", "->", "*->"):
            stack.extend(g.args)
    return False


def control_parts(g, depth: int):
    """The control construct compiled into a body that g is, with its parts: ("ite", C, T, E),
    ("it", C, T), ("or", A, B), ("not", G); None for a goal called as it is (a construct
    nested MAX_CTRL_DEPTH deep, a soft cut, a condition with a cut). Both compilers read it:
    _Gen.control_item and compile_tree."""
    if depth >= MAX_CTRL_DEPTH or type(g) is not Struct:
        return None
    name, n = g.name, len(g.args)
    if name == ";" and n == 2:
        left = deref(g.args[0])
        if type(left) is Struct and len(left.args) == 2 and left.name in ("->", "*->"):
            if left.name == "*->" or has_cut(left.args[0]):
                return None
            return ("ite", left.args[0], left.args[1], g.args[1])
        return ("or", left, g.args[1])
    if name == "->" and n == 2 and not has_cut(g.args[0]):
        return ("it", g.args[0], g.args[1])
    if name == "\\+" and n == 1 and not has_cut(g.args[0]):
        return ("not", g.args[0])
    return None


def arg_fast_pred(argp: Pred, dollar: Pred) -> Pred:
    """arg/3 in a body: with N an integer it runs '$arg'/3 at once (lib/builtins.pl's first
    clause without the clause call), otherwise the library predicate."""
    det = dollar.fn

    def run(m, args, nxt):
        # typed locals (compile.pxd): compiled, the fields are read from the C structs
        v: Var
        w: Var
        st: Struct
        n = deref(args[0])
        if type(n) is int:
            t = deref(args[1])
            if type(t) is not Struct:
                return nxt if det(m, *args) else None
            st = t
            targs = st.args
            if 0 < n <= len(targs):  # the common case, no errors
                a = deref(args[2])
                x = deref(targs[n - 1])
                if type(a) is Var:
                    v = a
                    if v.attrs is None:
                        if type(x) is Var:  # as m.unify: the younger of two plain ones is bound
                            w = x
                            if w is v:
                                return nxt
                            if w.attrs is not None:
                                return nxt if m.unify(v, w) else None
                            if w.serial > v.serial:
                                w.ref = v
                                if w.serial < m.vb:
                                    m.trail.append(w)
                                return nxt
                        v.ref = x
                        if v.serial < m.vb:
                            m.trail.append(v)
                        return nxt
                return nxt if m.unify(a, x) else None
            return nxt if det(m, *args) else None
        return (argp, args, nxt)

    p = Pred("arg", 3)
    p.kind = K_CTRL
    p.fn = run
    p.builtin = True
    p.defined = True
    return p


def arith_pred(fn, key) -> Pred:
    """A deterministic predicate named as the arithmetic goal it runs (for error contexts)."""
    p = Pred(*key)
    p.kind = K_DET
    p.fn = fn
    p.builtin = True
    p.defined = True
    return p


def compile_clause(head, body, db, ctrl_keys, cut_pred, call_pred, label: str = "clause"):
    """Return the Python function for clause `head :- body` (see the module docstring), or
    its compiled clausevm.Code when it has one (compile_tree.code_of)."""
    from iras.logic.compile_tree import code_of

    code = code_of(head, body, db, ctrl_keys, cut_pred, call_pred, label)
    if code is not None:
        return code
    g = _Gen(db, ctrl_keys, cut_pred, call_pred)
    head = deref(head)
    g.count_vars(head)
    g.count_vars(body)
    args = head.args if type(head) is Struct else ()
    ind = 1
    targets = []
    for i, a in enumerate(args):
        t, done = g.unpack_target(a)
        if not done:
            t = f"a{i}"
            g.get(a, t, ind)
        targets.append(t)
    g.body(body, ind)
    pre = []
    if args:
        pre.append(f"    {', '.join(targets)}, = args")
    _FN_SEQ[0] += 1
    fname = f"_c{_FN_SEQ[0]}"
    src = f"def {fname}(m, args, nxt, cb):\n" + "\n".join(pre + g.lines) + "\n"
    env = dict(g.consts)
    env.update(Var=Var, Struct=Struct, copy_with_env=copy_with_env, inline_eval=inline_eval,
               inline_det=inline_det)
    helpers = "".join(h[2] for h in g.helpers)
    code = compile(helpers + src, f"<{label}>", "exec")
    exec(code, env)  # noqa: S102 - compiled clause source generated above
    for kname, hname, _src, key in g.helpers:
        env[kname] = arith_pred(env[hname], key)
    fn = env[fname]
    fn.__source__ = src
    return fn


__all__ = ["K_CTRL", "compile_clause", "copy_with_env", "flatten_conj"]
