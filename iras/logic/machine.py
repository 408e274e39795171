"""The abstract machine: a flat solve loop over continuation frames and a choicepoint stack.

What the data is:
  Frame       = (pred, args, next)   # a goal to run, then `next`; args is the goal's argument
                                     # tuple (for '!' the cut barrier int; control constructs
                                     # get the barrier appended as a last argument)
  Choicepoint = (kind, trail_mark, var_barrier, ...)   # a tuple on m.cps; kinds CP_*
  Trail       = list of Var (unbind on undo) or zero-argument callables (run on undo)

Binding is destructive. A variable is trailed only if it is older than the newest
choicepoint (its serial is below m.vb), so a deterministic tail-recursive loop grows neither
the continuation nor the trail. Nothing here recurses in Python per proof step or per term
level: control constructs, findall, catch, negation and setup_call_catcher_cleanup all push
records on m.cps and return frames to the loop (a cut that removes a cleanup record returns
the cleanup's frames: see control.cut_cleanup).
"""

from __future__ import annotations

import sys
import time

from iras.logic.clausevm import Code, MachineState
from iras.logic.database import (
    K_CTRL,
    K_CUT,
    K_DET,
    K_DONE,
    K_DYN,
    K_NONDET,
    K_USER,
    Database,
    Pred,
)
from iras.logic.errors import PrologError, existence_error
from iras.logic.hotpath import deref
from iras.logic.signals import run_pending
from iras.logic.terms import WALK_CHECK, Struct, Var, _next_serial, _var_serial

# choicepoint kinds
CP_CLAUSES, CP_GEN, CP_STOP, CP_FN, CP_CATCH, CP_DEAD = range(6)

CHECK_EVERY = 4096
DEFAULT_STACK_LIMIT = 1 << 30  # the stack_limit flag's default, bytes (SWI-Prolog's 1 GB)
BLOCK_BYTES = 64  # the memory a live Python object of a query takes, on average (measured:
                  # q :- q, x. grows RSS by 64 bytes per object it allocates)
CELL_OBJECT_BYTES = 56  # what the two objects of a list cell take each (a Struct of 48 bytes,
                       # a pair of 56: 112 bytes of RSS per cell, measured on 10^7 cells)


class PrologHalt(Exception):
    """halt/0,1 was called; `.code` is the exit status. The REPL catches it."""

    def __init__(self, code: int = 0):
        super().__init__(f"halt({code})")
        self.code = code


class LimitExceeded(PrologError):
    """A per-query limit fired (inferences or time); not catchable by catch/3."""


DONE_PRED = Pred("$done", 0)
DONE_PRED.kind = K_DONE
DONE_FRAME = (DONE_PRED, (), None)


def new_barrier() -> int:
    """Return a variable serial: every existing variable is older, every new one newer."""
    return next(_var_serial)


class Machine(MachineState):
    """The solver state of one engine. Built-ins receive it as `m`."""

    def __init__(self, engine=None):
        self.engine = engine
        self.db = Database()
        self.trail: list = []
        self.cps: list = [(CP_STOP, 0, -1)]
        self.vb = -1
        self.wake: list = []
        self.flags: dict = {}
        self.ops = None
        self.out = None
        self.globals: dict = {}
        self.inferences = 0
        self.limit_inferences: int | None = None
        self.deadline: float | None = None
        self.attr_hooks: dict = {}
        self.cut_pred: Pred = None  # set by control.install
        self.call_pred: Pred = None
        self.ctrl_keys: set = set()
        self._budget = CHECK_EVERY
        self._chunk = CHECK_EVERY
        self.ncleanup = 0  # live setup_call_catcher_cleanup/4 records: cuts must look for them
        self.mem_base: int | None = None  # live Python objects when the outermost query began
        self.mem_credit = 0  # bytes counted but not taken: list cells at CELL_OBJECT_BYTES
        self.interrupted = False  # set by a SIGINT handler: _refill raises KeyboardInterrupt
        self.exited_goals = None  # set by a rethrow after a cleanup (see throw)
        self.occurs_check = False  # the flag is true/error: clauses run uncompiled (occurs.py)

    # -- binding -------------------------------------------------------------------------
    def bind(self, v: Var, x) -> bool:
        """Bind unbound `v` to `x` (trailed if needed); schedule attribute hooks."""
        if v.attrs is not None:
            if type(x) is Var and x.attrs is None:
                v, x = x, v
            else:
                self.wake.append((v.attrs, x))
        v.ref = x
        if v.serial < self.vb:
            self.trail.append(v)
        return True

    def trail_undo(self, fn) -> None:
        """Run `fn()` when the engine backtracks past this point (foreign undo actions)."""
        self.trail.append(fn)

    def unify(self, a, b) -> bool:
        """Unify two terms destructively (iterative, trailing); True on success.

        Past WALK_CHECK pairs of compound terms the rest goes to _unify_cyclic, which meets
        each pair once (two cyclic terms unify in finite time)."""
        stack = None
        trail: list = self.trail
        vb = self.vb  # constant here: binding never moves the choicepoint barrier
        steps = 0
        va: Var  # typed (machine.pxd): compiled, the fields are read from the C structs
        vx: Var
        vy: Var
        sa: Struct
        sb: Struct
        while True:
            a = deref(a)
            b = deref(b)
            if a is not b:
                ta = type(a)
                tb = type(b)
                if ta is Var:
                    # two variables: bind the younger to the older; attributed ones receive
                    # plain ones
                    if tb is Var:
                        va = a
                        vx = b
                        if vx.attrs is None and (va.attrs is not None or vx.serial > va.serial):
                            a, b = b, a
                    va = a
                    if va.attrs is None:
                        va.ref = b
                        if va.serial < vb:
                            trail.append(va)
                    else:
                        self.bind(a, b)
                elif tb is Var:
                    vx = b
                    if vx.attrs is None:
                        vx.ref = a
                        if vx.serial < vb:
                            trail.append(vx)
                    else:
                        self.bind(b, a)
                elif ta is Struct:
                    if tb is not Struct:
                        return False
                    sa = a
                    sb = b
                    if sa.name != sb.name:
                        return False
                    aa = sa.args
                    ba = sb.args
                    n = len(aa)
                    if n != len(ba):
                        return False
                    steps += 1
                    if steps > WALK_CHECK:
                        return self._unify_cyclic(a, b, stack)
                    if n == 1:
                        a = aa[0]
                        b = ba[0]
                        continue
                    # argument pairs in order: plain variables and equal atoms/integers here,
                    # the first other pair goes round the loop with the rest stacked behind it
                    i = 0
                    while i < n:
                        x = aa[i]
                        y = ba[i]
                        i += 1
                        x = deref(x)
                        y = deref(y)
                        if x is y:
                            continue
                        tx = type(x)
                        ty = type(y)
                        if tx is Var:
                            vx = x
                            if vx.attrs is None:
                                if ty is Var:
                                    vy = y
                                    if vy.attrs is not None:
                                        break
                                    if vy.serial > vx.serial:
                                        vy.ref = x
                                        if vy.serial < vb:
                                            trail.append(vy)
                                        continue
                                vx.ref = y
                                if vx.serial < vb:
                                    trail.append(vx)
                                continue
                            break
                        if ty is Var:
                            vy = y
                            if vy.attrs is None:
                                vy.ref = x
                                if vy.serial < vb:
                                    trail.append(vy)
                                continue
                            break
                        if (tx is str and ty is str) or (tx is int and ty is int):
                            if x != y:
                                return False
                            continue
                        break
                    else:
                        if not stack:
                            return True
                        a, b = stack.pop()
                        continue
                    if i < n:
                        if stack is None:
                            stack = []
                        for j in range(n - 1, i - 1, -1):
                            stack.append((aa[j], ba[j]))
                    a = x
                    b = y
                    continue
                elif ta is not tb or a != b:
                    if ta is tb and ta.__name__ == "Blob":
                        if a.obj is not b.obj:
                            return False
                    else:
                        return False
            if not stack:
                return True
            a, b = stack.pop()

    def _unify_cyclic(self, a, b, stack) -> bool:
        """Go on unifying `a` with `b`, then the pairs on `stack`, meeting each pair of compound
        terms once: a pair met again is being unified already (rational trees)."""
        todo = (stack or []) + [(a, b)]
        pairs: set = set()
        while todo:
            x, y = todo.pop()
            x = deref(x)
            y = deref(y)
            if x is y:
                continue
            tx, ty = type(x), type(y)
            if tx is Var:
                if ty is Var and y.attrs is None and (x.attrs is not None or y.serial > x.serial):
                    x, y = y, x
                self.bind(x, y)
            elif ty is Var:
                self.bind(y, x)
            elif tx is Struct:
                if ty is not Struct or x.name != y.name or len(x.args) != len(y.args):
                    return False
                key = (id(x), id(y))
                if key in pairs:
                    continue
                pairs.add(key)
                todo.extend(zip(reversed(x.args), reversed(y.args)))
            elif (tx is not ty or x != y) and not (tx is ty and tx.__name__ == "Blob"
                                                  and x.obj is y.obj):
                return False
        return True

    def undo_to(self, mark: int) -> None:
        """Undo trail entries above `mark`."""
        trail = self.trail
        while len(trail) > mark:
            x = trail.pop()
            if type(x) is Var:
                x.ref = None
            else:
                x()

    def push_cp(self, rec: tuple) -> None:
        self.cps.append(rec)
        self.vb = rec[2]

    def pop_cp(self) -> None:
        cps = self.cps
        cps.pop()
        self.vb = cps[-1][2]

    def cut_to(self, height: int) -> None:
        """Drop choicepoints above `height` (for foreign code; cleanup records cut this way do
        not run their cleanup: the machine's own cuts use control.cut_cleanup)."""
        cps = self.cps
        if len(cps) > height:
            del cps[height:]
            self.vb = cps[-1][2]

    def flush_count(self) -> None:
        """Move the inferences of the current chunk into self.inferences."""
        self.inferences += self._chunk - self._budget
        self._chunk = self._budget

    def inference_count(self) -> int:
        return self.inferences + (self._chunk - self._budget)

    # -- limits ------------------------------------------------------------------------------
    def _refill(self, budget: int) -> int:
        """Account the inferences of the last chunk; check limits (time, inferences, and the
        stack_limit flag against the objects allocated since the query began, a counter
        Python keeps: sys.getallocatedblocks); return the next budget."""
        self.inferences += self._chunk - budget
        run_pending()  # Python signal handlers (Ctrl-C) run here: compiled loops run no bytecode
        if self.interrupted:  # Ctrl-C (repl_limits.interruptible): stop here, state consistent
            self.interrupted = False
            raise KeyboardInterrupt
        if self.deadline is not None and time.monotonic() > self.deadline:
            raise LimitExceeded(Struct("error", (Struct("resource_error", ("time_limit",)),
                                                 Var())))
        base = self.mem_base
        if base is not None:
            limit = self.flags.get("stack_limit")
            if type(limit) is int and limit > 0 and memory_used(self, base) > limit and \
                    _over_after_gc(self, base, limit):
                # catchable (as SWI's stack overflow is): the handler runs once the frames
                # that filled the memory are dropped
                raise PrologError(_resource("memory"))
        chunk = CHECK_EVERY
        if self.limit_inferences is not None:
            left = self.limit_inferences - self.inferences
            if left <= 0:
                raise LimitExceeded(Struct("error", (Struct("resource_error", ("inferences",)),
                                                     Var())))
            chunk = min(chunk, left)
        self._chunk = chunk
        return chunk

    # -- preparing predicates ----------------------------------------------------------------
    def prepare(self, pred: Pred):
        """Compile a static predicate's clauses and index; raise for unknown procedures."""
        from iras.logic.compile import compile_clause
        from iras.logic.database import build_index, name_index

        pred.sidx = {}
        if not pred.clauses and not pred.defined:
            if self.engine is not None:
                self.engine.autoload(pred)
                if pred.kind != K_USER:
                    return None
            if not pred.clauses and not pred.defined:
                unknown = self.flags.get("unknown", "error")
                if unknown == "error":
                    raise existence_error("procedure", pred.indicator)
                if unknown == "warning":  # ISO: a warning, then the goal fails
                    sys.stderr.write(f"Warning: unknown procedure {pred.name}/{pred.arity}\n")
                return {}
        fns = []
        for c in pred.clauses:
            if self.occurs_check:  # head unification through m.unify (occurs.py)
                fns.append(_generic_clause(self, c))
                continue
            if c.fn is None:
                c.fn = compile_clause(c.head, c.body, self.db, self.ctrl_keys, self.cut_pred,
                                      self.call_pred, f"{pred.name}/{pred.arity}")
            fns.append(c.fn)
        pred.idx, pred.allcl, pred.varcl = build_index(pred.clauses, fns)
        pred.sidx = name_index(pred.idx)
        return pred.idx

    # -- the solve loop ----------------------------------------------------------------------
    def run(self, cont):
        """Run frames `cont`; yield once per solution (a generator; close() abandons)."""
        from iras.logic.control import cut_cleanup, wake_frames
        m: Machine = self  # typed (machine.pxd): compiled, its fields are C struct reads
        cps: list = self.cps
        trail: list = self.trail
        wake: list = self.wake
        budget = self._budget
        pred: Pred = None
        cp: tuple
        cl: tuple
        idx: dict
        sidx: dict
        frame: tuple
        va: Var
        sa: Struct
        cc: Code
        while True:
            try:
                while True:
                    if cont is None:
                        # ---- backtrack ----
                        if wake:
                            del wake[:]
                        while True:
                            cp = cps[-1]
                            mark = cp[1]
                            while len(trail) > mark:
                                x = trail.pop()
                                if type(x) is Var:
                                    va = x
                                    va.ref = None
                                else:
                                    x()
                            k = cp[0]
                            if k == 0:  # CP_CLAUSES
                                cl = cp[3]
                                i = cp[4]
                                fn = cl[i]
                                i += 1
                                if i == len(cl):
                                    cps.pop()
                                    m.vb = cps[-1][2]
                                else:
                                    cps[-1] = (0, mark, cp[2], cl, i, cp[5], cp[6], cp[7])
                                if type(fn) is Code:
                                    cc = fn
                                    cont = cc.run(m, cp[5], cp[6], cp[7])
                                else:
                                    cont = fn(m, cp[5], cp[6], cp[7])
                                if cont is not None:
                                    break
                            elif k == 1:  # CP_GEN
                                pred = cp[5]
                                budget -= 1  # a redo is an inference: limits reach between/3
                                if budget <= 0:
                                    budget = self._budget = m._refill(budget)
                                try:
                                    next(cp[3])
                                    cont = cp[4]
                                    break
                                except StopIteration:
                                    cps.pop()
                                    m.vb = cps[-1][2]
                            elif k == 2:  # CP_STOP
                                self._budget = budget
                                return
                            elif k == 3:  # CP_FN
                                cps.pop()
                                m.vb = cps[-1][2]
                                cont = cp[3](m, cp)
                                if cont is not None:
                                    break
                            else:  # catch frames and dead records just go away
                                cps.pop()
                                m.vb = cps[-1][2]
                        continue
                    if wake:
                        cont = wake_frames(m, cont)
                    frame = cont
                    pred, args, nxt = frame
                    k = pred.kind
                    if k == 0:  # K_USER
                        budget -= 1
                        if budget <= 0:
                            budget = self._budget = m._refill(budget)
                        idx = pred.idx
                        if idx is None:
                            idx = m.prepare(pred)
                            if idx is None:  # became a built-in or dynamic (autoload)
                                continue
                        if args:
                            a = deref(args[0])
                            ta = type(a)
                            if ta is Struct:
                                sa = a
                                sidx = pred.sidx
                                cl = sidx.get(sa.name)
                                if cl is None:
                                    cl = idx.get((sa.name, len(sa.args)))
                                    if cl is None:
                                        cl = pred.varcl
                            elif ta is Var:
                                cl = pred.allcl
                            elif ta is float:
                                cl = idx.get(("$float", a))
                                if cl is None:
                                    cl = pred.varcl
                            else:
                                cl = idx.get(a)
                                if cl is None:
                                    cl = pred.varcl
                        else:
                            cl = pred.allcl
                        n = len(cl)
                        cb = len(cps)
                        if n == 0:
                            cont = None
                        else:
                            if n != 1:
                                s = _next_serial()
                                cps.append((0, len(trail), s, cl, 1, args, nxt, cb))
                                m.vb = s
                            fn = cl[0]
                            if type(fn) is Code:  # a clausevm tree: a C call, no frame
                                cc = fn
                                cont = cc.run(m, args, nxt, cb)
                            else:
                                cont = fn(m, args, nxt, cb)
                    elif k == 1:  # K_DET
                        budget -= 1
                        if budget <= 0:
                            budget = self._budget = m._refill(budget)
                        m._budget = budget
                        cont = nxt if pred.fn(m, *args) else None
                    elif k == 5:  # K_CUT
                        if len(cps) > args:
                            if m.ncleanup:
                                cont = cut_cleanup(m, args, nxt)
                                continue
                            del cps[args:]
                            m.vb = cps[-1][2]
                        cont = nxt
                    elif k == 3:  # K_CTRL
                        cont = pred.fn(m, args, nxt)
                    elif k == 2:  # K_NONDET
                        budget -= 1
                        if budget <= 0:
                            budget = self._budget = m._refill(budget)
                        g = pred.fn(m, *args)
                        s = _next_serial()
                        cps.append((1, len(trail), s, g, nxt, pred))
                        m.vb = s
                        try:
                            next(g)
                            cont = nxt
                        except StopIteration:
                            cont = None
                    elif k == 6:  # K_DYN
                        budget -= 1
                        if budget <= 0:
                            budget = self._budget = m._refill(budget)
                        cont = m.call_dynamic(pred, args, nxt)
                    elif k == 4:  # K_DONE
                        self._budget = budget
                        yield True
                        budget = self._budget
                        cont = None
                    else:
                        raise AssertionError(f"bad frame kind {k}")
            except LimitExceeded:  # frames kept for the next query to free (drop_later):
                vars(m).setdefault("dropped", []).append((cont, cps))  # 10^6: 0.1 s
                raise
            except PrologHalt:
                raise
            except PrologError as e:
                ball = e.term
                cp = args = nxt = None  # the abandoned frames must not stay alive (stack_limit)
                cont = m.throw(ball, pred)
            except RecursionError:
                cont = m.throw(_resource("recursion"), pred)
            except MemoryError:
                cont = m.throw(_resource("memory"), pred)
            except Exception as e:  # noqa: BLE001 - a Python error in a built-in or foreign pred
                cont = m.throw(python_error_term(pred, e), pred)

    # -- exceptions ----------------------------------------------------------------------
    def throw(self, ball, pred):
        """Unwind to the nearest active catch/3 whose catcher unifies; return its frames."""
        from iras.logic.control import (
            cleanup_frames_for_throw,
            copy_term,
            goal_frames,
            is_cleanup_record,
        )

        ball = fill_context(copy_term(ball), pred)
        cps = self.cps
        exited = self.exited_goals
        if exited is not None:  # a rethrow after a cleanup: the unwinding goes on
            self.exited_goals = None
        elif self.ncleanup:
            # which Goals had exited: read before unwinding undoes the trail that resets it
            exited = {id(cp[4]) for cp in cps if is_cleanup_record(cp) and cp[4].exited}
        while True:
            cp = cps[-1]
            cleanup = self.ncleanup and is_cleanup_record(cp)
            self.undo_to(cp[1])
            if cp[0] == CP_STOP:
                raise PrologError(ball)
            cps.pop()
            self.vb = cps[-1][2]
            if cp[0] == CP_CATCH:
                mark = len(self.trail)
                if self.unify(cp[3], ball):
                    del self.wake[:]
                    return goal_frames(self, cp[4], cp[5], len(cps))
                self.undo_to(mark)
            elif cleanup:
                # run Cleanup with exception(Ball) / external_exception(Ball), then rethrow
                del self.wake[:]
                return cleanup_frames_for_throw(self, cp[4], ball, exited)

    # -- dynamic predicates (logical update view) ----------------------------------------------
    def call_dynamic(self, pred: Pred, args, nxt):
        """Run a dynamic predicate over the clauses alive at call time."""
        from iras.logic.database import term_key
        gen = self.db.generation
        if pred.idx is None:
            rebuild_dyn_index(pred)
        if args:
            key = term_key(deref(args[0]))
            lst = pred.allcl if key is None else pred.idx.get(key, pred.varcl)
        else:
            lst = pred.allcl
        return dyn_try(self, lst, 0, len(lst), gen, args, nxt, len(self.cps))


def dyn_try(m: Machine, lst, i: int, n: int, gen, args, nxt, cb):
    """Try clauses lst[i:n] alive at `gen`; push a choicepoint if another one remains."""
    while i < n and lst[i].erased <= gen:
        i += 1
    if i >= n:
        return None
    c = lst[i]
    j = i + 1
    while j < n and lst[j].erased <= gen:
        j += 1
    if j < n:
        s = next(_var_serial)
        m.cps.append((CP_FN, len(m.trail), s, _dyn_retry, lst, j, n, gen, args, nxt, cb))
        m.vb = s
    return dyn_clause_fn(m, c)(m, args, nxt, cb)


def _dyn_retry(m: Machine, cp):
    return dyn_try(m, cp[4], cp[5], cp[6], cp[7], cp[8], cp[9], cp[10])


DYN_COMPILE_AFTER = 8


def dyn_clause_fn(m: Machine, c):
    """Return a clause's function: generic at first, compiled once it is called often."""
    fn = c.fn
    if fn is not None:
        return fn
    return _generic_clause(m, c)


def _generic_clause(m: Machine, c):
    from iras.logic.compile import compile_clause
    from iras.logic.control import copy_term, goal_frames

    calls = vars(m).setdefault("_dyn_calls", {})
    n = calls.get(id(c), 0) + 1
    calls[id(c)] = n
    if n >= DYN_COMPILE_AFTER and not m.occurs_check:
        calls.pop(id(c), None)
        c.fn = compile_clause(c.head, c.body, m.db, m.ctrl_keys, m.cut_pred, m.call_pred,
                              f"{c.pred.name}/{c.pred.arity}")
        return c.fn

    def run(m, args, nxt, cb):
        h, b = copy_term(Struct(":-", (c.head, c.body)), keep_attrs=False).args
        if type(h) is Struct:
            for x, y in zip(h.args, args):
                if not m.unify(x, y):
                    return None
        if b == "true":
            return nxt
        return goal_frames(m, b, nxt, cb)

    return run


def rebuild_dyn_index(pred: Pred) -> None:
    """Rebuild a dynamic predicate's index over clause objects (new lists: old snapshots stay)."""
    live = [c for c in pred.clauses if c.erased == float("inf")]
    pred.clauses = live
    pred.nerased = 0
    idx: dict = {}
    varcl: list = []
    for c in live:
        k = c.key
        if k is None:
            varcl.append(c)
            for lst in idx.values():
                lst.append(c)
        else:
            lst = idx.get(k)
            if lst is None:
                lst = idx[k] = list(varcl)
            lst.append(c)
    pred.idx = idx
    pred.allcl = live
    pred.varcl = varcl


def dyn_add(pred: Pred, c, front: bool) -> None:
    """Add a clause to a dynamic predicate; assertz appends in place (snapshots keep their
    length), asserta rebuilds the lists."""
    if front:
        pred.clauses = [c] + pred.clauses
        pred.idx = None
        return
    if pred.idx is None:
        pred.clauses.append(c)
        return
    pred.clauses.append(c)  # allcl is the same list object
    k = c.key
    if k is None:
        pred.varcl.append(c)
        for lst in pred.idx.values():
            lst.append(c)
    else:
        lst = pred.idx.get(k)
        if lst is None:
            pred.idx[k] = pred.varcl + [c]
        else:
            lst.append(c)


def reserve(m, objects: int, object_bytes: int = BLOCK_BYTES) -> None:
    """Raise resource_error(memory) before a built-in makes `objects` new terms (of
    `object_bytes` each) that would take the query past its stack_limit (length(L, 10**9) must
    not take the machine). `m` is any machine with flags (the built-ins' tests use a small
    stand-in)."""
    limit = (getattr(m, "flags", None) or {}).get("stack_limit")
    if type(limit) is not int or limit <= 0:
        return
    base = getattr(m, "mem_base", None)
    used = 0 if base is None else memory_used(m, base)
    if used + objects * object_bytes > limit:
        raise PrologError(_resource("memory"))


def memory_used(m, base: int) -> int:
    """The bytes the stack_limit counts for the query: its live objects at BLOCK_BYTES each,
    less m.mem_credit (list cells made by the text built-ins take CELL_OBJECT_BYTES)."""
    return (sys.getallocatedblocks() - base) * BLOCK_BYTES - getattr(m, "mem_credit", 0)


def credit_cells(m, cells: int) -> None:
    """Count `cells` new list cells at what they take (CELL_OBJECT_BYTES per object)."""
    if getattr(m, "mem_base", None) is not None:
        m.mem_credit += 2 * cells * (BLOCK_BYTES - CELL_OBJECT_BYTES)


def _over_after_gc(m, base: int, limit: int) -> bool:
    """Whether the query is still over its stack_limit once garbage cycles are collected (an
    error caught by catch/3 leaves its frames in a cycle with their traceback)."""
    import gc

    gc.collect()
    return memory_used(m, base) > limit


def _resource(what: str):
    return Struct("error", (Struct("resource_error", (what,)), Var()))


def python_error_term(pred, e: Exception):
    """error(foreign_error(Name/Arity, Message), context(Name/Arity, _)) for a Python error."""
    ind = pred.indicator if pred is not None else "unknown"
    msg = f"{type(e).__name__}: {e}"
    return Struct("error", (Struct("foreign_error", (ind, msg)), Struct("context", (ind, Var()))))


def fill_context(ball, pred):
    """Bind an unbound Context of error(Formal, Context) to context(Name/Arity, _)."""
    ball = deref(ball)
    if (pred is not None and type(ball) is Struct and ball.name == "error"
            and len(ball.args) == 2 and type(deref(ball.args[1])) is Var
            and not pred.name.startswith("$")):
        return Struct("error", (ball.args[0], Struct("context", (pred.indicator, Var()))))
    return ball


__all__ = [
    "CP_CATCH",
    "CP_DEAD",
    "CP_FN",
    "CP_STOP",
    "DONE_FRAME",
    "K_CTRL",
    "K_CUT",
    "K_DET",
    "K_DONE",
    "K_DYN",
    "K_NONDET",
    "K_USER",
    "LimitExceeded",
    "Machine",
    "PrologHalt",
]
