"""The Python API of the logic engine: Engine (consult, query, once, register, assertz).

What the data is:
  Solution = dict[str, object]   # variable name -> Python value (int, float, str for atoms,
                                 # list for proper lists, the object of a Blob) or a Term

    e = Engine()
    e.consult_text("app([],L,L). app([H|T],L,[H|R]) :- app(T,L,R).")
    for sol in e.query("app(X, Y, [1,2])"):
        print(sol["X"], sol["Y"])
    e.once("loop", max_inferences=10**6, timeout=5.0)

Limits: max_inferences raises PrologError(error(resource_error(inferences), _)) and timeout
raises PrologError(error(resource_error(time_limit), _)); both are LimitExceeded and not
catchable by catch/3 inside the query. The timeout counts the query's own running time (not
the caller's time between two solutions). The stack_limit flag (bytes, default 1 GB, 0: none)
bounds the memory a query allocates: error(resource_error(memory), _), catchable. KeyboardInterrupt stops the query, resets the machine
and propagates; the engine stays usable.
"""

from __future__ import annotations

import gc
import os
import sys
import time
from collections.abc import Callable, Iterator

from iras.logic import control
from iras.logic.builtins.registry import ACTIVE
from iras.logic.database import INFINITY, K_DYN, K_USER, Clause
from iras.logic.errors import (
    PrologError,
    PrologSyntaxError,
    instantiation_error,
    permission_error,
    type_error,
)
from iras.logic.machine import (
    CP_STOP,
    DEFAULT_STACK_LIMIT,
    DONE_FRAME,
    Machine,
    PrologHalt,
    dyn_add,
)
from iras.logic.terms import Blob, PString, Struct, Var, _var_serial, deref
from iras.logic.unify import rename

# the collector's first threshold while a query runs (Python's default is 700): a proof makes
# and drops millions of frame tuples and terms, and at 700 boyer spent 9 % of its time in
# collections (perf), tak's live continuation walked over and over (tak 3.3 s at 700, 1.8 s at
# 20,000, 1.1-1.4 s at 100,000, 0.7-1.2 s at 1,000,000, same load; boyer 1.38-1.43 s at
# 100,000, 1.12-1.24 s at 1,000,000). The count is of live container objects (a freed one is
# taken off), so only a query whose heap grows by that many between collections waits for
# one; the host's thresholds are back between solutions
QUERY_GC_GEN0 = 1_000_000

_BUILTIN_MODULES = ("iras.logic.builtins.typecheck", "iras.logic.builtins.arith",
                    "iras.logic.builtins.atoms", "iras.logic.builtins.termops",
                    "iras.logic.builtins.order", "iras.logic.builtins.lists",
                    "iras.logic.writer", "iras.logic.format", "iras.logic.builtins.io",
                    "iras.logic.machine_db", "iras.logic.attvar", "iras.logic.dcg")

_LIB_CACHE: list | None = None  # parsed library clauses, shared by every Engine of a process


def _import_builtins() -> None:
    import importlib

    for name in _BUILTIN_MODULES:
        try:
            importlib.import_module(name)
        except ImportError as e:
            if e.name is None or not name.startswith(e.name):
                raise


class _Stdout:
    """Write to whatever sys.stdout is at the time (so captures and redirects work)."""

    def write(self, s: str) -> None:
        from iras.logic.textout import write_text
        write_text(sys.stdout, s)  # lone surrogates too (SWI: their UTF-8 bytes)

    def flush(self) -> None:
        sys.stdout.flush()


def default_flags() -> dict:
    from iras.logic.builtins.termops import DEFAULT_MAX_ARITY

    return {"bounded": "false", "double_quotes": "codes", "unknown": "error",
            "max_integer": "none", "min_integer": "none", "occurs_check": "false",
            "max_arity": DEFAULT_MAX_ARITY, "debug": "false", "integer_rounding_function":
            "toward_zero", "last_call_optimisation": "true",
            "stack_limit": DEFAULT_STACK_LIMIT}


class Engine:
    """One Prolog engine: a database, flags, operators and a machine."""

    def __init__(self, output=None, library: bool = True):
        _import_builtins()
        m = self.m = Machine(self)
        m.flags = default_flags()
        try:
            from iras.logic.ops import OpTable
            m.ops = OpTable()
        except ImportError:
            m.ops = None
        self._base_out = output if output is not None else _Stdout()
        m.out = self._base_out
        m.out_stack = []
        control.install(m)
        from iras.logic import attvar
        attvar.install(m)
        self._file_preds: dict[str, set] = {}
        self._loading: str | None = None
        self._init_goals: list = []
        if library:
            self._load_library()

    # -- output --------------------------------------------------------------------------
    @property
    def output(self):
        return self._base_out

    @output.setter
    def output(self, stream) -> None:
        self._base_out = stream
        self.m.out = stream

    # -- loading ----------------------------------------------------------------------------
    def _reader(self):
        from iras.logic.reader import Reader
        return Reader(self.m.ops, self.m.flags)

    def _load_library(self) -> None:
        global _LIB_CACHE
        if _LIB_CACHE is None:
            items = []
            lib = os.path.join(os.path.dirname(__file__), "lib")
            try:
                names = sorted(f for f in os.listdir(lib) if f.endswith(".pl"))
            except OSError:
                names = []
            try:
                reader = self._reader()
            except ImportError:
                names = []
            for fname in names:
                path = os.path.join(lib, fname)
                with open(path, encoding="utf-8") as fh:
                    text = fh.read()
                errs: list = []
                for item in reader.read_clauses(text, path, errors=errs):
                    items.append((item.term, path, item.line))
            _LIB_CACHE = items
        for term, path, line in _LIB_CACHE:
            self._load_term(control.copy_term(term), path, line, library=True)
        from iras.logic.library import mark_library
        mark_library(self.m.db)
        self._run_init_goals()

    def consult(self, path: str) -> None:
        """Load a file of clauses and directives; raise PrologSyntaxError listing all errors."""
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
        self.consult_text(text, str(path))

    def consult_text(self, text: str, path: str | None = None) -> None:
        """Load clauses and directives from text (every good clause is loaded)."""
        key = path or "<text>"
        if path is not None and path in self._file_preds:
            for k in self._file_preds.pop(path):
                p = self.m.db.lookup(*k)
                if p is not None and p.kind == K_USER and not p.builtin:
                    p.clauses = []
                    p.defined = False
                    p.invalidate()
                    from iras.logic.library import restore
                    restore(self.m, p)  # a library predicate the file had replaced
        errors: list = []
        prev = self._loading
        self._loading = key
        try:
            for item in self._reader().read_clauses(text, path, errors=errors):
                try:
                    self._load_term(item.term, path, item.line)
                except PrologError as e:
                    self._warn(path, item.line, e)
        finally:
            self._loading = prev
        self._run_init_goals()
        if errors:
            first = errors[0]
            if len(errors) > 1:
                more = PrologSyntaxError(first.message + f" (and {len(errors) - 1} more)",
                                         first.path, first.line, first.column,
                                         first.source_line)
                more.errors = errors
                raise more
            first.errors = errors
            raise first

    def _warn(self, path, line, e) -> None:
        where = f"{path or '<text>'}:{line}: " if line else ""
        sys.stderr.write(f"{where}warning: {e}\n")

    def _run_init_goals(self) -> None:
        goals, self._init_goals = self._init_goals, []
        for g, path, line in goals:
            self._directive(g, path, line)

    def _load_term(self, term, path, line, library: bool = False,
                   expand: bool = True) -> None:
        term = deref(term)
        if expand and not library:  # term_expansion/2, DCG, goal_expansion/2 (iras.logic.dcg)
            from iras.logic.dcg import expanded_terms
            terms = expanded_terms(self, term)
            if len(terms) != 1 or terms[0] is not term:
                for t in terms:
                    self._load_term(t, path, line, expand=False)
                return
        if type(term) is Struct and term.name == ":-" and len(term.args) == 1:
            self._directive(term.args[0], path, line, library)
            return
        if type(term) is Struct and term.name == "?-" and len(term.args) == 1:
            self._directive(term.args[0], path, line, library)
            return
        if type(term) is Struct and term.name == "-->" and len(term.args) == 2:
            term = self._dcg(term)
        self.add_clause(term, library=library)

    def _dcg(self, rule):
        out = Var()
        for name in ("dcg_translate_rule", "$dcg_translate"):
            p = self.m.db.lookup(name, 2)
            if p is not None and (p.defined or p.clauses) and \
                    self.solve_once(Struct(name, (rule, out))):
                return deref(out)
        raise PrologError(Struct("error", (Struct("existence_error",
                                                  ("procedure", Struct("/", ("dcg_translate_rule", 2)))),
                                           Var())))

    def _directive(self, goal, path, line, library: bool = False) -> None:
        goal = deref(goal)
        if type(goal) is Struct and goal.name == "initialization":
            self._init_goals.append((goal.args[0], path, line))
            return
        try:
            if not self.solve_once(goal):
                self._warn(path, line, f"goal (directive) failed: {self._show(goal)}")
        except PrologError as e:
            self._warn(path, line, e)

    def _show(self, t) -> str:
        try:
            from iras.logic.writer import term_to_text
            return term_to_text(t, quoted=True, ops=self.m.ops)
        except Exception:  # noqa: BLE001 - a warning's text must not fail the load
            return repr(t)

    # -- the database ---------------------------------------------------------------------
    def add_clause(self, term, library: bool = False, front: bool = False,
                   copy: bool = False) -> None:
        """Add a clause (consult semantics: static unless declared dynamic)."""
        if copy:
            term = control.copy_term(term)
        head, body = split_clause(term)
        p = pred_for_head(self.m.db, head)
        if p.library and not library:  # a program's own definition replaces the library's
            from iras.logic.library import override
            override(self.m, p)
        if p.builtin or p.foreign:
            raise permission_error("modify", "static_procedure", p.indicator)
        if p.kind == K_DYN:
            add_dynamic(self.m, p, head, body, front)
            return
        c = Clause(strip_module_head(head), body, p, self.m.db.generation)
        if front:
            p.clauses.insert(0, c)
        else:
            p.clauses.append(c)
        p.defined = True
        p.idx = None
        if self._loading is not None:
            self._file_preds.setdefault(self._loading, set()).add((p.name, p.arity))

    def assertz(self, term) -> None:
        """assertz/1 from Python (the clause is copied)."""
        self.solve_once(Struct("assertz", (term,)))

    def autoload(self, pred) -> None:
        """Hook for unknown predicates (nothing to autoload yet)."""

    # -- foreign predicates ---------------------------------------------------------------
    def register(self, name: str, arity: int, fn: Callable, nondet: bool = False,
                 raw: bool = False, batch: Callable | None = None,
                 batch_arg: int | None = None) -> None:
        """Register a Python function as name/arity (see iras.logic.foreign); batch=fn_many
        with batch_arg=i: its form over a list of labels for argument i (filter_labels)."""
        from iras.logic.foreign import register
        register(self.m, name, arity, fn, nondet=nondet, raw=raw, batch=batch,
                 batch_arg=batch_arg)

    def filter_labels(self, goal, var, labels: list, max_inferences: int | None = 10**6) -> list:
        """Return the labels L (in order) for which `goal` succeeds with `var` bound to L.

        `goal` is a term in which `var` (an unbound Var) occurs. When the goal calls a foreign
        predicate with a batch form and `var` is its batch argument, one call decides every
        label; otherwise the goal is run once per label (a predicate defined in Prolog), each
        run bounded by max_inferences.
        """
        from iras.logic.foreign import batch_form, python_from_term, term_from_python

        labels = list(labels)
        g = deref(goal)
        if type(g) is Struct:
            form = batch_form(self.m, g.name, len(g.args))
            if form is not None and deref(g.args[form[1]]) is var:
                fn_many, i = form
                others = [python_from_term(a) for k, a in enumerate(g.args) if k != i]
                oks = list(fn_many(labels, *others))
                if len(oks) != len(labels):
                    raise ValueError(f"{g.name}/{len(g.args)}: the batch form returned "
                                     f"{len(oks)} answers for {len(labels)} labels")
                return [x for x, ok in zip(labels, oks) if ok]
        return [x for x in labels
                if self.solve_once(Struct(",", (Struct("=", (var, term_from_python(x))), goal)),
                                   max_inferences=max_inferences)]

    # -- querying ---------------------------------------------------------------------------
    def parse_goal(self, text: str):
        term, varnames = self._reader().read_term(text)
        return term, varnames

    def query(self, goal, max_inferences: int | None = None,
              timeout: float | None = None) -> Iterator[dict]:
        """Yield one dict (variable name -> Python value or Term) per solution, lazily."""
        if isinstance(goal, str):
            term, varnames = self.parse_goal(goal)
        else:
            term, varnames = goal, {}
        return self._converted(term, varnames, max_inferences, timeout)

    def _converted(self, term, varnames, max_inferences, timeout):
        from iras.logic.foreign import python_from_term
        names = [(n, v) for n, v in varnames.items() if not n.startswith("_")]
        run = self._solve(term, max_inferences, timeout)
        try:
            for _ in run:
                mapping: dict = {}
                yield {n: python_from_term(v, mapping) for n, v in names}
        finally:
            run.close()  # now, not when garbage collected (a Ctrl-C must not reach it there)

    def query_terms(self, goal, varnames: dict | None = None, max_inferences=None,
                    timeout=None) -> Iterator[dict]:
        """Like query() but the values are resolved Terms (no Python conversion)."""
        if isinstance(goal, str):
            goal, varnames = self.parse_goal(goal)
        names = list((varnames or {}).items())
        run = self._solve(goal, max_inferences, timeout)
        try:
            for _ in run:
                if not names:
                    yield {}
                    continue
                # one copy of all the values: a cycle shared by two of them stays shared
                values = resolve_fresh(Struct("$answer", tuple(v for _, v in names)), {}).args
                yield {n: v for (n, _), v in zip(names, values)}
        finally:
            run.close()

    def solve(self, goal, max_inferences=None, timeout=None) -> Iterator:
        """Yield the goal term, resolved, once per solution."""
        run = self._solve(goal, max_inferences, timeout)
        try:
            for _ in run:
                yield resolve_fresh(goal, {})
        finally:
            run.close()

    def solve_once(self, goal, max_inferences=None, timeout=None) -> bool:
        g = self._solve(goal, max_inferences, timeout)
        try:
            for _ in g:
                return True
            return False
        finally:
            g.close()

    def once(self, goal, max_inferences: int | None = None, timeout: float | None = None):
        """Return the first solution as a dict, or None."""
        g = self.query(goal, max_inferences=max_inferences, timeout=timeout)
        try:
            for sol in g:
                return sol
            return None
        finally:
            g.close()

    def _solve(self, goal, max_inferences=None, timeout=None):
        """Run `goal`; yield once per solution with its bindings in place."""
        m = self.m
        m.__dict__.pop("dropped", None)  # what a stopped built-in left (registry.drop_later)
        if m.__dict__.pop("frozen", False):
            gc.unfreeze()
        m.flush_count()
        saved = (m.trail, m.cps, m.vb, m.wake, m.limit_inferences, m.deadline, m._budget,
                 m._chunk)
        s = next(_var_serial)
        trail: list = []
        cps: list = [(CP_STOP, 0, s)]
        wake: list = []
        limit = None if max_inferences is None else m.inference_count() + max_inferences
        deadline = None if timeout is None else time.monotonic() + timeout
        state = [s]
        m.trail, m.cps, m.vb, m.wake = trail, cps, s, wake
        m.limit_inferences, m.deadline = limit, deadline
        chunk = 4096 if max_inferences is None else max(1, min(4096, max_inferences))
        m._chunk = m._budget = chunk
        reason = "!"  # why live cleanup records are run when the query ends early
        outer_base = m.mem_base  # the stack_limit counts from the outermost query's start
        paused = 0.0
        try:
            control.check_body(goal)
            frames = control.goal_frames(m, goal, DONE_FRAME, 1)
            run = m.run(frames)
            suspended = False
            while True:
                if suspended:
                    m.flush_count()
                    saved = (m.trail, m.cps, m.vb, m.wake, m.limit_inferences, m.deadline,
                             m._budget, m._chunk)
                    if deadline is not None:  # the time between solutions is the caller's
                        deadline += time.monotonic() - paused
                    m.trail, m.cps, m.vb, m.wake = trail, cps, state[0], wake
                    m.limit_inferences, m.deadline = limit, deadline
                if outer_base is None:
                    m.mem_base = sys.getallocatedblocks()
                    m.mem_credit = 0
                active = ACTIVE[0]
                ACTIVE[0] = m  # long arithmetic checks this machine's limits (registry.charge)
                host_gc = gc.get_threshold()
                if host_gc[0] < QUERY_GC_GEN0:
                    gc.set_threshold(QUERY_GC_GEN0, *host_gc[1:])
                try:
                    next(run)
                except StopIteration:
                    return
                finally:
                    ACTIVE[0] = active
                    gc.set_threshold(*host_gc)
                m.mem_base = outer_base
                state[0] = m.vb
                m.flush_count()
                (m.trail, m.cps, m.vb, m.wake, m.limit_inferences, m.deadline, m._budget,
                 m._chunk) = saved
                suspended = True
                paused = time.monotonic()
                yield True
        except GeneratorExit:
            raise
        except PrologError as e:  # a limit: not catchable, but cleanups still run
            reason = Struct("exception", (e.term,))
            raise
        except BaseException:
            reason = Struct("exception", ("$aborted",))
            raise
        finally:
            m.mem_base = outer_base
            if m.ncleanup:
                self._abandon_cleanups(cps, reason)
            if m.trail is trail:
                m.flush_count()
            for x in reversed(trail):
                if type(x) is Var:
                    x.ref = None
                else:
                    try:
                        x()
                    except Exception:  # noqa: BLE001, S110 - an undo action of a query being dropped
                        pass
            del trail[:]
            if m.trail is trail:
                (m.trail, m.cps, m.vb, m.wake, m.limit_inferences, m.deadline, m._budget,
                 m._chunk) = saved

    def _abandon_cleanups(self, cps: list, reason) -> None:
        """The query ends with setup_call_catcher_cleanup/4 records still on its stack (it was
        closed after a solution, or a limit fired): run each Cleanup once, innermost first,
        with Catcher = `reason`, while the query's bindings are still in place. Cleanup's
        failure and errors are ignored here (there is no caller to report them to)."""
        states = control.abandon_cleanups(cps)
        del cps[1:]
        for st in states:
            if st.done:
                continue
            control._finish(self.m, st)
            goal = Struct("catch", (Struct("->", (Struct("=", (st.catcher, reason)), st.goal)),
                                    Var(), "true"))
            try:
                self.solve_once(goal)
            except PrologHalt:
                raise
            except Exception:  # noqa: BLE001, S110 - a cleanup's failure is not reported
                pass


def split_clause(term):
    """Return (head, body) of a clause term; check the head is callable."""
    term = deref(term)
    if type(term) is Struct and term.name == ":-" and len(term.args) == 2:
        head, body = deref(term.args[0]), deref(term.args[1])
    else:
        head, body = term, "true"
    if type(head) is Var:
        raise instantiation_error()
    if type(head) is not Struct and type(head) is not str:
        raise type_error("callable", head)
    if type(body) is Var:
        body = Struct("call", (body,))
    elif type(body) not in (Struct, str, Var):
        raise type_error("callable", body)
    return head, body


def pred_for_head(db, head):
    """Return the Pred of a clause head; M:H heads name a mangled predicate 'M:name'."""
    if type(head) is Struct and head.name == ":" and len(head.args) == 2:
        mod, h = deref(head.args[0]), deref(head.args[1])
        if type(mod) is str and type(h) in (Struct, str):
            name = h.name if type(h) is Struct else h
            n = len(h.args) if type(h) is Struct else 0
            if mod == "user" or mod == "lists":
                return db.get(name, n)
            return db.get(f"{mod}:{name}", n)
    if type(head) is Struct:
        return db.get(head.name, len(head.args))
    return db.get(head, 0)


def strip_module_head(head):
    head = deref(head)
    if type(head) is Struct and head.name == ":" and len(head.args) == 2:
        return deref(head.args[1])
    return head


def add_dynamic(m, p, head, body, front: bool) -> None:
    """Add a clause to a dynamic predicate (generations keep running calls unaffected)."""
    db = m.db
    db.generation += 1
    c = Clause(strip_module_head(head), body, p, db.generation)
    dyn_add(p, c, front)
    p.defined = True


def make_dynamic(m, p) -> None:
    """Turn a (possibly populated, user-defined) predicate into a dynamic one."""
    if p.kind == K_DYN:
        return
    if p.builtin or p.foreign:
        raise permission_error("modify", "static_procedure", p.indicator)
    p.kind = K_DYN
    p.dynamic = True
    p.defined = True
    for c in p.clauses:
        c.erased = INFINITY
    p.idx = None


def resolve_fresh(t, mapping: dict):
    """Copy `t` with bindings resolved; unbound variables become fresh ones (shared by
    `mapping` across one solution), so later backtracking cannot change the copy."""
    return rename(t, mapping)


__all__ = ["Blob", "Engine", "PString", "PrologError", "PrologHalt", "PrologSyntaxError"]
