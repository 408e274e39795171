"""Control constructs: call/N, ','/;/->/*->, \\+, catch/3, findall, bagof/setof, aggregate_all,
setup_call_catcher_cleanup/4 (with setup_call_cleanup/3, call_cleanup/2).

Every construct is a K_CTRL predicate `fn(m, args, nxt) -> frames | None` (see machine.py).
The user-visible ones receive the caller's cut barrier as an extra last argument, which makes
cut transparent in ','/;/-> bodies; call/N, \\+, the -> condition, findall and catch start a new
barrier (cut is local there). Nothing recurses in Python per nesting level: a construct
pushes a record on m.cps and returns frames; the record's handler runs on backtracking.
"""

from __future__ import annotations

import functools

from iras.logic.compile import flatten_conj
from iras.logic.database import K_CTRL, K_CUT, K_DET, K_NONDET, Pred
from iras.logic.errors import instantiation_error, type_error
from iras.logic.machine import CP_CATCH, CP_DEAD, CP_FN, Machine
from iras.logic.terms import NIL, Struct, Var, _var_serial, deref, list_to_python, map_vars, mklist

# -- term copying ----------------------------------------------------------------------------


def copy_term(t, keep_attrs: bool = False):
    """Return a copy of `t` with bindings resolved and fresh variables (iterative)."""
    mapping: dict[int, Var] = {}

    def fresh(x: Var) -> Var:
        v = mapping.get(id(x))
        if v is None:
            v = mapping[id(x)] = Var()
            if keep_attrs and x.attrs:
                v.attrs = dict(x.attrs)
        return v

    return map_vars(t, fresh)


# -- goals to frames -------------------------------------------------------------------------


def goal_frames(m: Machine, goal, nxt, cb: int):
    """Return the frames that run `goal` then `nxt`, with cut barrier `cb` for its cuts."""
    goal = deref(goal)
    if type(goal) is Struct and goal.name == "," and len(goal.args) == 2:
        goals = flatten_conj(goal)
        for g in goals:
            tg = type(g)
            if tg is not Var and tg is not Struct and tg is not str:
                raise type_error("callable", goal)
        for g in reversed(goals):
            nxt = _frame(m, g, nxt, cb)
        return nxt
    return _frame(m, goal, nxt, cb)


def _frame(m: Machine, g, nxt, cb: int):
    tg = type(g)
    if tg is Struct:
        name = g.name
        key = (name, len(g.args))
        if key in m.ctrl_keys:
            return (m.db.get(name, len(g.args)), g.args + (cb,), nxt)
        return (m.db.get(name, len(g.args)), g.args, nxt)
    if tg is str:
        if g == "!":
            return (m.cut_pred, cb, nxt)
        if g == "true":
            return nxt
        if (g, 0) in m.ctrl_keys:
            return (m.db.get(g, 0), (cb,), nxt)
        return (m.db.get(g, 0), (), nxt)
    if tg is Var:
        return (m.call_pred, (g, cb), nxt)
    raise type_error("callable", g)


def _callable(goal):
    goal = deref(goal)
    if type(goal) is Var:
        raise instantiation_error()
    if type(goal) is not Struct and type(goal) is not str:
        raise type_error("callable", goal)
    return goal


BODY_CONTROL = frozenset((",", ";", "->", "*->"))


def check_body(goal) -> None:
    """Raise type_error(callable, Goal) when the control skeleton of Goal (its ','/;/->/*->
    nodes) has a leaf that is neither a variable nor callable: ISO 7.6.2 converts the whole
    term to a body before running any of it (iterative)."""
    g = deref(goal)
    if type(g) is not Struct or g.name not in BODY_CONTROL or len(g.args) != 2:
        return
    stack = list(g.args)
    while stack:
        x = deref(stack.pop())
        tx = type(x)
        if tx is Struct:
            if x.name in BODY_CONTROL and len(x.args) == 2:
                stack.extend(x.args)
        elif tx is not str and tx is not Var:
            raise type_error("callable", goal)


def check_partial_list(x) -> None:
    """Raise type_error(list, X) unless X is a list or a partial list (ISO 8.10.1.3 c).
    A cyclic list passes (Brent's cycle check ends the walk): the error term could not be
    copied, and the final unification with the result list fails anyway."""
    t = deref(x)
    seen = t
    power = 1
    steps = 0
    while type(t) is Struct and t.name == "." and len(t.args) == 2:
        t = deref(t.args[1])
        if t is seen:
            return
        steps += 1
        if steps == power:
            seen, power, steps = t, power * 2, 0
    if type(t) is not Var and not (type(t) is str and t == "[]"):
        raise type_error("list", x)


# -- the constructs --------------------------------------------------------------------------


def _h_or(m, cp):
    return goal_frames(m, cp[4], cp[6], cp[5])


def _push(m, rec_tail: tuple) -> int:
    cps = m.cps
    i = len(cps)
    s = next(_var_serial)
    cps.append((CP_FN, len(m.trail), s) + rec_tail)
    m.vb = s
    return i


def c_call(m, args, nxt):
    goal = _callable(args[0])
    extra = args[1:-1]
    if extra:
        if type(goal) is Struct:
            goal = Struct(goal.name, goal.args + extra)
        else:
            goal = Struct(goal, extra)
    else:
        check_body(goal)
    return goal_frames(m, goal, nxt, len(m.cps))


def c_conj(m, args, nxt):
    return goal_frames(m, Struct(",", (args[0], args[1])), nxt, args[2])


def c_or(m, args, nxt):
    a, b, cb = args
    a = deref(a)
    if type(a) is Struct and len(a.args) == 2:
        if a.name == "->":
            return _ite(m, a.args[0], a.args[1], b, cb, nxt)
        if a.name == "*->":
            return _soft(m, a.args[0], a.args[1], b, cb, nxt)
    _push(m, (_h_or, b, cb, nxt))
    return goal_frames(m, a, nxt, cb)


def _ite(m, c, t, e, cb, nxt):
    i = _push(m, (_h_or, e, cb, nxt))
    return goal_frames(m, c, (ITE_THEN, (i, t, cb), nxt), i + 1)


def c_ite_then(m, args, nxt):
    i, t, cb = args
    if m.ncleanup:
        return cut_cleanup(m, i, goal_frames(m, t, nxt, cb))
    cps = m.cps
    del cps[i:]
    m.vb = cps[-1][2]
    return goal_frames(m, t, nxt, cb)


def _soft(m, c, t, e, cb, nxt):
    i = _push(m, (_h_or, e, cb, nxt))
    return goal_frames(m, c, (SOFT_THEN, (i, t, cb), nxt), i + 1)


def c_soft_then(m, args, nxt):
    i, t, cb = args
    cps = m.cps
    cp = cps[i]
    if cp[0] == CP_FN and cp[3] is _h_or:
        cps[i] = (CP_DEAD, cp[1], cp[2])
    return goal_frames(m, t, nxt, cb)


def c_if_then(m, args, nxt):
    return _ite(m, args[0], args[1], "fail", args[2], nxt)


def c_soft_alone(m, args, nxt):
    return _soft(m, args[0], args[1], "fail", args[2], nxt)


def c_once(m, args, nxt):
    check_body(args[0])
    return _ite(m, args[0], "true", "fail", args[1], nxt)


def c_ignore(m, args, nxt):
    check_body(args[0])
    return _ite(m, args[0], "true", "true", args[1], nxt)


def _h_not(m, cp):
    return cp[4]


def c_not(m, args, nxt):
    check_body(args[0])
    i = _push(m, (_h_not, nxt))
    return goal_frames(m, args[0], (NOT_SUCC, i, None), i + 1)


def c_not_succ(m, i, nxt):
    if m.ncleanup:
        return cut_cleanup(m, i, FAIL_FRAME)
    cps = m.cps
    del cps[i:]
    m.vb = cps[-1][2]


def c_forall(m, args, nxt):
    c, a, cb = args
    check_body(c)
    check_body(a)
    return c_not(m, (Struct(",", (c, Struct("\\+", (a,)))), cb), nxt)


def c_collect(m, args, nxt):
    t, res = args
    res.append(copy_term(t))


def _h_findall(m, cp):
    _, _, _, _, res, out, nxt, tail = cp
    return nxt if m.unify(out, mklist(res, tail)) else None


def c_findall(m, args, nxt):
    t, g, out, _cb = args
    return _findall(m, t, g, out, NIL, nxt)


def c_findall4(m, args, nxt):
    t, g, out, tail, _cb = args
    return _findall(m, t, g, out, tail, nxt)


def _findall(m, t, g, out, tail, nxt):
    _callable(g)
    check_body(g)
    check_partial_list(out)
    res: list = []
    i = _push(m, (_h_findall, res, out, nxt, tail))
    return goal_frames(m, g, (COLLECT, (t, res), None), i + 1)


def _h_aggregate(m, cp):
    _, _, _, _, res, out, nxt, spec = cp
    value = aggregate_value(m, spec, res)
    if value is None:
        return None
    return nxt if m.unify(out, value) else None


def c_aggregate_all(m, args, nxt):
    spec, g, out, _cb = args
    spec = deref(spec)
    if type(spec) is Var:
        raise instantiation_error()
    if spec == "count":
        template, kind = "x", "count"
    elif type(spec) is Struct and len(spec.args) == 1 and spec.name in (
            "count", "sum", "max", "min", "bag", "set"):
        template, kind = spec.args[0], spec.name
    elif type(spec) is Struct and len(spec.args) == 2 and spec.name in ("max", "min"):
        template, kind = Struct("-", spec.args), spec.name + "_witness"
    else:
        from iras.logic.errors import domain_error
        raise domain_error("aggregate_spec", spec)
    _callable(g)
    check_body(g)
    res: list = []
    i = _push(m, (_h_aggregate, res, out, nxt, kind))
    return goal_frames(m, g, (COLLECT, (template, res), None), i + 1)


def aggregate_value(m, kind: str, res: list):
    """Return the aggregate of collected results, or None to fail (max/min of nothing)."""
    if kind == "count":
        return len(res)
    if kind == "bag":
        return mklist(res)
    if kind == "set":
        return mklist(sort_unique(res))
    ev = _arith(m)
    if kind == "sum":
        total = 0
        for x in res:
            total = total + ev(m, x)
        return total
    if not res:
        return None
    if kind in ("max", "min"):
        vals = [ev(m, x) for x in res]
        return max(vals) if kind == "max" else min(vals)
    pairs = [(ev(m, x.args[0]), x.args[1]) for x in res]
    best = pairs[0]
    for p in pairs[1:]:
        if (p[0] > best[0]) if kind == "max_witness" else (p[0] < best[0]):
            best = p
    return Struct(kind[:3], best)


def _arith(m):
    try:
        from iras.logic.builtins.arith import eval_arith
        return eval_arith
    except ImportError:  # before the arithmetic module lands: numbers only
        def ev(m, x):
            x = deref(x)
            if type(x) in (int, float):
                return x
            raise type_error("evaluable", x)
        return ev


# -- bagof / setof ---------------------------------------------------------------------------


def free_variables(template, goal):
    """Return (witness variables, goal without ^) per ISO 7.1.1.4."""
    from iras.logic.terms import term_vars

    bound = {id(v) for v in term_vars(template)}
    g = deref(goal)
    while type(g) is Struct and g.name == "^" and len(g.args) == 2:
        bound.update(id(v) for v in term_vars(g.args[0]))
        g = deref(g.args[1])
    return [v for v in term_vars(g) if id(v) not in bound], g


def c_bagof(m, args, nxt, is_set=False):
    t, g, out, _cb = args
    w, goal = free_variables(t, g)
    _callable(goal)
    check_body(goal)
    check_partial_list(out)
    if not w:
        tmp = Var()
        goal2 = Struct(",", (Struct("findall", (t, goal, tmp)),
                             Struct("$bag_finish", (tmp, out, "true" if is_set else "false"))))
    else:
        wt = Struct("$w", tuple(w))
        pairs = Var()
        goal2 = Struct(",", (Struct("findall", (Struct("-", (wt, t)), goal, pairs)),
                             Struct("$bag_groups", (pairs, wt, out,
                                                    "true" if is_set else "false"))))
    return goal_frames(m, goal2, nxt, len(m.cps))


def c_setof(m, args, nxt):
    return c_bagof(m, args, nxt, True)


def compare_fn():
    try:
        from iras.logic.builtins.order import compare_terms
        return compare_terms
    except ImportError:
        return _compare_fallback


def _compare_fallback(a, b) -> int:
    """Standard order of terms (iterative): Var < Number < Atom < String < Compound."""
    stack = [(a, b)]
    while stack:
        x, y = stack.pop()
        x = deref(x)
        y = deref(y)
        if x is y:
            continue
        rx, ry = _rank(x), _rank(y)
        if rx != ry:
            return -1 if rx < ry else 1
        if rx == 0:
            return -1 if x.serial < y.serial else 1
        if rx == 1:
            if x != y:
                return -1 if x < y else 1
            if type(x) is not type(y):
                return -1 if type(x) is float else 1
            continue
        if rx in (2, 3):
            vx = x if rx == 2 else x.value
            vy = y if rx == 2 else y.value
            if vx != vy:
                return -1 if vx < vy else 1
            continue
        if rx == 5:
            if id(x.obj) != id(y.obj):
                return -1 if id(x.obj) < id(y.obj) else 1
            continue
        if len(x.args) != len(y.args):
            return -1 if len(x.args) < len(y.args) else 1
        if x.name != y.name:
            return -1 if x.name < y.name else 1
        for p in reversed(list(zip(x.args, y.args))):
            stack.append(p)
    return 0


def _rank(x) -> int:
    tx = type(x)
    if tx is Var:
        return 0
    if tx is int or tx is float:
        return 1
    if tx is str:
        return 2
    if tx is Struct:
        return 4
    if tx.__name__ == "PString":
        return 3
    return 5


def sort_unique(items: list) -> list:
    """Sort terms in the standard order and drop duplicates."""
    cmp = compare_fn()
    out: list = []
    for x in sorted(items, key=functools.cmp_to_key(cmp)):
        if not out or cmp(out[-1], x) != 0:
            out.append(x)
    return out


def bag_finish(m, tmp, out, is_set):
    items = list_to_python(tmp)
    if not items:
        return False
    if deref(is_set) == "true":
        items = sort_unique(items)
    return m.unify(out, mklist(items))


def bag_groups(m, pairs, wt, out, is_set):
    items = list_to_python(pairs) or []
    is_set = deref(is_set) == "true"
    variant = variant_fn()
    groups: list[tuple[object, list]] = []
    if is_set:
        cmp = compare_fn()
        items = sorted(items, key=functools.cmp_to_key(lambda a, b: cmp(a.args[0], b.args[0])))
    for p in items:
        w = p.args[0]
        if is_set:
            if groups and variant(groups[-1][0], w):
                groups[-1][1].append(p)
            else:
                groups.append((w, [p]))
        else:
            for g in groups:
                if variant(g[0], w):
                    g[1].append(p)
                    break
            else:
                groups.append((w, [p]))
    for w, ps in groups:
        ts = [p.args[1] for p in ps]
        if is_set:
            ts = sort_unique(ts)
        mark = len(m.trail)
        ok = m.unify(wt, w) and all(m.unify(w, p.args[0]) for p in ps[1:])
        if ok and m.unify(out, mklist(ts)):
            yield
        m.undo_to(mark)


def variant_fn():
    try:
        from iras.logic.builtins.order import variant
        return variant
    except ImportError:
        return _variant_fallback


def _variant_fallback(a, b) -> bool:
    """True when a and b are equal up to a one-to-one renaming of variables."""
    m1: dict = {}
    m2: dict = {}
    stack = [(a, b)]
    while stack:
        x, y = stack.pop()
        x, y = deref(x), deref(y)
        if type(x) is Var and type(y) is Var:
            if m1.setdefault(id(x), id(y)) != id(y) or m2.setdefault(id(y), id(x)) != id(x):
                return False
        elif type(x) is Struct and type(y) is Struct:
            if x.name != y.name or len(x.args) != len(y.args):
                return False
            stack.extend(zip(x.args, y.args))
        elif type(x) is Var or type(y) is Var or type(x) is not type(y) or x != y:
            return False
    return True


# -- catch/throw -----------------------------------------------------------------------------


def c_catch(m, args, nxt):
    g, catcher, recovery, _cb = args
    cps = m.cps
    i = len(cps)
    s = next(_var_serial)
    cps.append((CP_CATCH, len(m.trail), s, catcher, recovery, nxt))
    m.vb = s
    check_body(g)  # after the push: catch/3 catches its own goal's type error (as SWI)
    return goal_frames(m, g, (POPCATCH, i, nxt), i + 1)


def c_popcatch(m, i, nxt):
    cps = m.cps
    if len(cps) == i + 1:
        cps.pop()
        m.vb = cps[-1][2]
        return nxt
    rec = cps[i]
    if rec[0] == CP_CATCH:
        dead = (CP_DEAD, rec[1], rec[2])
        cps[i] = dead

        def reactivate():
            if i < len(cps) and cps[i] is dead:
                cps[i] = rec

        m.trail.append(reactivate)
    return nxt


def throw_(m, ball):
    from iras.logic.errors import PrologError
    ball = deref(ball)
    if type(ball) is Var:
        raise instantiation_error()
    raise PrologError(copy_term(ball))


def c_module(m, args, nxt):
    mod, g, cb = args
    mod = deref(mod)
    g = deref(g)
    if type(mod) is str:
        if type(g) is Struct:
            p = m.db.lookup(f"{mod}:{g.name}", len(g.args))
            if p is not None and (p.clauses or p.dynamic):
                return (p, g.args, nxt)
        elif type(g) is str:
            p = m.db.lookup(f"{mod}:{g}", 0)
            if p is not None and (p.clauses or p.dynamic):
                return (p, (), nxt)
    return goal_frames(m, g, nxt, cb)


# -- setup_call_catcher_cleanup/4 -------------------------------------------------------------
#
# setup_call_catcher_cleanup(Setup, Goal, Catcher, Cleanup) runs once(Setup), then Goal below a
# cleanup record (CP_FN, mark, serial, _h_cleanup, Cleanup-state) on m.cps. Cleanup runs
# exactly once, as once/1 with its failure ignored, when Goal is finished, with Catcher
# unified first (no cleanup if that fails):
#   exit                      Goal succeeded and left no choicepoint ($scc_exit sees the
#                             record on top of m.cps)
#   fail                      Goal failed: backtracking reaches the record (_h_cleanup)
#   !                         the record is cut away: every cut that removes choicepoints
#                             (the K_CUT frame, -> and \+ conditions) goes through cut_cleanup
#                             when m.ncleanup is not zero; a query closed before its last
#                             solution also counts as cut (Engine._solve)
#   exception(E)              Goal raised E: Machine.throw meets the record while unwinding
#   external_exception(E)     E came from the continuation after Goal exited with choicepoints
# Errors of Cleanup propagate (as in SWI), except while an exception is already unwinding, when
# the first exception wins. Nothing here recurses in Python: the cleanup is frames.


class Cleanup:
    """The state of one setup_call_catcher_cleanup/4 call (shared by its record and frames)."""

    __slots__ = ("catcher", "done", "exited", "goal")

    def __init__(self, catcher, goal):
        self.catcher = catcher
        self.goal = goal
        self.done = False
        self.exited = False  # Goal has exited and its choicepoints are still there


def _finish(m, st: Cleanup) -> None:
    st.done = True
    m.ncleanup -= 1


def is_cleanup_record(cp) -> bool:
    return cp[0] == CP_FN and cp[3] is _h_cleanup and not cp[4].done


def _h_cleanup(m, cp):
    """Backtracking into the record: Goal has no more solutions."""
    st = cp[4]
    if st.done:
        return None
    _finish(m, st)
    return (CLEANUP_RUN, (st, "fail", False), FAIL_FRAME)


def cleanup_frames_for_throw(m, st: Cleanup, ball, exited: set):
    """Frames that run Cleanup for an exception unwinding through the record, then rethrow.
    `exited` holds the ids of the states whose Goal had exited when the unwinding began."""
    _finish(m, st)
    reason = Struct("external_exception" if id(st) in exited else "exception", (ball,))
    return (CLEANUP_RUN, (st, reason, True), (RETHROW, (ball, exited), None))


def cut_cleanup(m, height: int, nxt):
    """Cut m.cps to `height`; return frames running the cleanups of the records cut away
    (innermost first), then `nxt`."""
    cps = m.cps
    found = []
    for j in range(len(cps) - 1, height - 1, -1):
        cp = cps[j]
        if cp[0] == CP_FN and cp[3] is _h_cleanup and not cp[4].done:
            found.append(cp[4])
    del cps[height:]
    m.vb = cps[-1][2]
    for st in reversed(found):
        _finish(m, st)
        nxt = (CLEANUP_RUN, (st, "!", False), nxt)
    return nxt


def c_cleanup_run(m, args, nxt):
    """Unify Catcher with the reason; if that succeeds run once(Cleanup), ignoring failure
    (and, while an exception unwinds, ignoring Cleanup's own exceptions)."""
    st, reason, protect = args
    vb = m.vb
    m.vb = next(_var_serial)  # trail every binding: a failed unification is undone in full
    mark = len(m.trail)
    ok = m.unify(st.catcher, reason)
    m.vb = vb
    if not ok:
        m.undo_to(mark)
        del m.wake[:]
        return nxt
    g = st.goal
    if protect:
        g = Struct("catch", (g, Var(), "true"))
    return _ite(m, g, "true", "true", len(m.cps), nxt)


def c_rethrow(m, args, nxt):
    from iras.logic.errors import PrologError
    m.exited_goals = args[1]  # Machine.throw goes on with the snapshot it began with
    raise PrologError(args[0])


def c_fail(m, args, nxt):
    return None


def c_scc(m, args, nxt):
    """setup_call_catcher_cleanup(Setup, Goal, Catcher, Cleanup). Goal and Cleanup are checked
    before Setup runs (SWI checks them after Setup: a resource Setup acquires would leak)."""
    s, g, c, cl, cb = args
    for x in (s, g, cl):
        _callable(x)
        check_body(x)
    return _ite(m, s, Struct("$scc_call", (g, c, cl)), "fail", cb, nxt)


def c_setup_call_cleanup(m, args, nxt):
    s, g, cl, cb = args
    return c_scc(m, (s, g, Var(), cl, cb), nxt)


def c_call_cleanup(m, args, nxt):
    g, cl, cb = args
    return c_scc(m, ("true", g, Var(), cl, cb), nxt)


def c_scc_call(m, args, nxt):
    """After Setup: push the cleanup record and run Goal above it (cut is local to Goal)."""
    g, c, cl, _cb = args
    st = Cleanup(c, cl)
    cps = m.cps
    i = len(cps)
    s = next(_var_serial)
    cps.append((CP_FN, len(m.trail), s, _h_cleanup, st))
    m.vb = s
    m.ncleanup += 1
    return goal_frames(m, g, (SCC_EXIT, (i, st), nxt), i + 1)


def c_scc_exit(m, args, nxt):
    """Goal succeeded: deterministic exit (record on top, dead records aside) runs Cleanup with
    `exit`; otherwise mark Goal exited until backtracking goes back into it."""
    i, st = args
    cps = m.cps
    if st.done or len(cps) <= i or len(cps[i]) < 5 or cps[i][4] is not st:
        return nxt
    n = len(cps)
    while n > i + 1 and cps[n - 1][0] == CP_DEAD:
        n -= 1
    if n == i + 1:
        del cps[i:]
        m.vb = cps[-1][2]
        _finish(m, st)
        return (CLEANUP_RUN, (st, "exit", False), nxt)
    if not st.exited:
        st.exited = True

        def reenter():
            st.exited = False

        m.trail.append(reenter)
    return nxt


def abandon_cleanups(cps) -> list:
    """Return the states of the live cleanup records of a query stack, innermost first
    (the query is being closed: Engine._solve runs them with `!`)."""
    return [cp[4] for cp in reversed(cps) if cp[0] == CP_FN and cp[3] is _h_cleanup
            and not cp[4].done]


# -- attribute wake-up ---------------------------------------------------------------------


def c_hook(m, args, nxt):
    hook, val, other = args
    r = hook(m, val, other)
    if r is True:
        return nxt
    if r is False or r is None:
        return None
    return goal_frames(m, r, nxt, len(m.cps))


def wake_frames(m: Machine, cont):
    """Prepend the attribute hooks of the variables bound since the last goal."""
    items = list(m.wake)
    del m.wake[:]
    for attrs, other in reversed(items):
        for mod, val in reversed(list(attrs.items())):
            hook = m.attr_hooks.get(mod)
            if hook is not None:
                cont = (HOOK, (hook, val, other), cont)
            else:
                p = m.db.lookup(f"{mod}:attr_unify_hook", 2)
                if p is None:
                    p = m.db.get("attr_unify_hook", 2)
                cont = (p, (val, other), cont)
    return cont


# -- control compiled into clause bodies (compile.py) -------------------------------------
# A clause body's (C -> T ; E), (C -> T), (A ; B) and \+ G, with no cut in C or G, arrive as
# frames built when the clause runs: the branches are frame chains that end in the clause's
# continuation, and `box` (a one-element list, one per run of the clause) carries the
# choicepoint height from the construct to the frame that commits.


def _h_frames(m, cp):
    return cp[4]


def c_cite(m, args, nxt):
    box, c, e = args
    box[0] = _push(m, (_h_frames, e))
    return c


def c_cthen(m, args, nxt):
    box, t = args
    i = box[0]
    if m.ncleanup:
        return cut_cleanup(m, i, t)
    cps = m.cps
    del cps[i:]
    m.vb = cps[-1][2]
    return t


def c_cor(m, args, nxt):
    a, b = args
    _push(m, (_h_frames, b))
    return a


def c_cnot(m, args, nxt):
    box, g, cont = args
    box[0] = _push(m, (_h_frames, cont))
    return g


def c_cnot_succ(m, box, nxt):
    i = box[0]
    if m.ncleanup:
        return cut_cleanup(m, i, FAIL_FRAME)
    cps = m.cps
    del cps[i:]
    m.vb = cps[-1][2]


# -- installing ------------------------------------------------------------------------------


def _internal(name: str, fn) -> Pred:
    p = Pred(name, 0)
    p.kind = K_CTRL
    p.fn = fn
    p.builtin = True
    return p


ITE_THEN = _internal("$ite_then", c_ite_then)
SOFT_THEN = _internal("$soft_then", c_soft_then)
NOT_SUCC = _internal("$not_succ", c_not_succ)
COLLECT = _internal("$collect", c_collect)
POPCATCH = _internal("$popcatch", c_popcatch)
HOOK = _internal("$attr_hook", c_hook)
CLEANUP_RUN = _internal("$cleanup_run", c_cleanup_run)
SCC_EXIT = _internal("$scc_exit", c_scc_exit)
RETHROW = _internal("$rethrow", c_rethrow)
FAIL_FRAME = (_internal("$fail", c_fail), (), None)
C_ITE = _internal("$c_ite", c_cite)
C_THEN = _internal("$c_then", c_cthen)
C_OR = _internal("$c_or", c_cor)
C_NOT = _internal("$c_not", c_cnot)
C_NOT_SUCC = _internal("$c_not_succ", c_cnot_succ)

CONTROL = {
    (",", 2): c_conj, (";", 2): c_or, ("->", 2): c_if_then, ("*->", 2): c_soft_alone,
    ("\\+", 1): c_not, ("not", 1): c_not, ("once", 1): c_once, ("ignore", 1): c_ignore,
    ("findall", 3): c_findall, ("findall", 4): c_findall4, ("forall", 2): c_forall,
    ("aggregate_all", 3): c_aggregate_all, ("bagof", 3): c_bagof, ("setof", 3): c_setof,
    ("catch", 3): c_catch, (":", 2): c_module,
    ("setup_call_catcher_cleanup", 4): c_scc, ("setup_call_cleanup", 3): c_setup_call_cleanup,
    ("call_cleanup", 2): c_call_cleanup, ("$scc_call", 3): c_scc_call,
}
for _n in range(1, 9):
    CONTROL[("call", _n)] = c_call


def install(m: Machine) -> None:
    """Create the control predicates and the registered built-ins in m.db."""
    from iras.logic.builtins import registry

    db = m.db
    m.ctrl_keys = set(CONTROL)
    cut = Pred("!", 0)
    cut.kind = K_CUT
    cut.builtin = True
    cut.defined = True
    m.cut_pred = cut
    db.preds[("!", 0)] = cut
    for key, fn in CONTROL.items():
        p = db.get(*key)
        p.kind, p.fn, p.builtin, p.defined = K_CTRL, fn, True, True
    m.call_pred = db.get("call", 1)
    for key, fn in registry.DET.items():
        p = db.get(*key)
        if p.kind == K_CTRL:
            continue
        p.kind, p.fn, p.builtin, p.defined = K_DET, fn, True, True
    for key, fn in registry.NONDET.items():
        p = db.get(*key)
        if p.kind == K_CTRL:
            continue
        p.kind, p.fn, p.builtin, p.defined = K_NONDET, fn, True, True
    for name, fn in (("true", lambda m: True), ("fail", lambda m: False),
                     ("false", lambda m: False), ("otherwise", lambda m: True)):
        p = db.get(name, 0)
        p.kind, p.fn, p.builtin, p.defined = K_DET, fn, True, True
    for key, fn, kind in ((("throw", 1), throw_, K_DET), (("$bag_finish", 3), bag_finish, K_DET),
                          (("$bag_groups", 4), bag_groups, K_NONDET)):
        p = db.get(*key)
        p.kind, p.fn, p.builtin, p.defined = kind, fn, True, True
    registry.CONTROL.update(CONTROL)
    registry.CONTROL.add(("!", 0))
