"""Run one plunit-style test block, as SWI-Prolog's plunit does, and say why it failed.

    test(Name) :- Body.                 Body must succeed (a choicepoint left: a warning)
    test(Name, Options) :- Body.        Options, one or a list of:
      true(Cond)   Cond holds after Body's first answer      (`X == 2` alone: true(X == 2))
      all(T Cmp L) the answers' T, in order, compare (Cmp: ==, =@=, =, =:=) with the list L
      set(T Cmp L) the same, each side sorted without duplicates
      fail, false  Body must fail
      throws(P)    Body must throw a ball that unifies with P
      error(E)     throws(error(E, _))
      nondet       Body may leave a choicepoint (no warning)
      blocked(Why) skipped, saying why
      forall(Gen)  the test runs once per answer of Gen (sharing its variables)
      setup(G), cleanup(G), condition(G)   run before / after / skip unless G succeeds
An unknown option, or two outcomes at once (fail with throws), is an error of the test.

A failure names the first subgoal of Body that did not succeed (the top-level conjunct after
the last one reached), or the one that threw, with its file:line:col, and the bindings of the
test's variables where they matter (true(Cond), all/set, fail).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from iras.dsl.model import RuleTest
from iras.logic.terms import Struct, Term, Var, deref, mklist, term_vars
from iras.logic.unify import can_unify

_CMP = ("==", "=@=", "=", "=:=")
KNOWN = ("true/1", "all/1", "set/1", "fail/0", "false/0", "throws/1", "error/1", "nondet/0",
         "blocked/1", "forall/1", "setup/1", "cleanup/1", "condition/1", "Var == Value")
MARK = "$rule_test_reached"


class RuleTestError(Exception):
    """A test block's options are wrong (an unknown option, contradictory outcomes)."""


@dataclass
class Options:
    outcome: str = "true"              # "true" | "fail" | "throws"
    conds: list = field(default_factory=list)           # true(Cond) conditions
    answers: tuple | None = None       # (kind "all"|"set", Template, Cmp, List)
    ball: Term = None                  # the throws pattern
    nondet: bool = False
    blocked: Term = None
    forall: Term = None
    setup: Term = None
    cleanup: Term = None
    condition: Term = None


@dataclass(frozen=True)
class Outcome:
    ok: bool
    message: str = ""
    line: int | None = None            # where: the failing subgoal, else the test clause
    column: int | None = None
    skipped: str = ""                  # blocked / condition false: why
    warning: str = ""                  # e.g. a choicepoint left without nondet


def _show(t: Term, names: dict | None = None) -> str:
    """Print a term; `names` (id(Var) -> name) names the test's own variables."""
    from iras.dsl.show import show

    if not names:
        return show(t)
    return show(t, {v: names[id(v)] for v in term_vars(t) if id(v) in names})


def parse_options(test: RuleTest) -> Options:
    """Read a test's options into an Options record; RuleTestError names a bad one."""
    o = Options()
    outcomes = []
    for raw in test.options:
        x = deref(raw)
        if type(x) is Var:
            raise RuleTestError("a test option is unbound (instantiation error)")
        name, n = (x.name, len(x.args)) if type(x) is Struct else (x, 0)
        a = x.args if type(x) is Struct else ()
        if name in _CMP and n == 2:                   # X == 2 alone: true(X == 2)
            o.conds.append(x)
            outcomes.append("true")
        elif (name, n) == ("true", 1):
            o.conds.append(a[0])
            outcomes.append("true")
        elif (name, n) in (("all", 1), ("set", 1)):
            c = deref(a[0])
            if type(c) is not Struct or c.name not in _CMP or len(c.args) != 2:
                raise RuleTestError(f"{name}/1 wants Template Cmp List (Cmp one of "
                                    f"{', '.join(_CMP)}), not {_show(c)}")
            o.answers = (name, c.args[0], c.name, c.args[1])
            outcomes.append("true")
        elif (name, n) in (("fail", 0), ("false", 0)):
            outcomes.append("fail")
        elif (name, n) == ("throws", 1):
            o.ball = a[0]
            outcomes.append("throws")
        elif (name, n) == ("error", 1):
            o.ball = Struct("error", (a[0], Var()))
            outcomes.append("throws")
        elif (name, n) == ("nondet", 0):
            o.nondet = True
        elif (name, n) in (("blocked", 1), ("forall", 1), ("setup", 1), ("cleanup", 1),
                           ("condition", 1)):
            setattr(o, name, a[0])
        else:
            raise RuleTestError(f"unknown test option {_show(x)} (known: {', '.join(KNOWN)})")
    kinds = sorted(set(outcomes))
    if len(kinds) > 1:
        raise RuleTestError(f"contradictory test options: {' and '.join(kinds)}")
    if kinds:
        o.outcome = kinds[0]
    return o


# -- where the subgoals are ------------------------------------------------------------------

def conjuncts(body: Term) -> list[Term]:
    """The top-level conjuncts of a body: (A, (B, C)) and ((A, B), C) both give A, B, C."""
    out, stack = [], [body]
    while stack:
        x = deref(stack.pop())
        if type(x) is Struct and x.name == "," and len(x.args) == 2:
            stack.extend([x.args[1], x.args[0]])
        else:
            out.append(x)
    return out


def _clause_text(test: RuleTest) -> tuple[str, int, int] | None:
    s = test.span
    try:
        lines = Path(s.path).read_text(encoding="utf-8").splitlines(keepends=True)
    except (OSError, UnicodeDecodeError):
        return None
    if not (0 < s.line <= len(lines)):
        return None
    end = s.end_line if s.end_line and s.end_line >= s.line else s.line
    chunk = lines[s.line - 1:end]
    if end == s.line:
        chunk = [chunk[0][:s.end_column] if s.end_column else chunk[0]]
    elif s.end_column:
        chunk[-1] = chunk[-1][:s.end_column]
    chunk[0] = " " * (s.column - 1) + chunk[0][s.column - 1:]
    return "".join(chunk), s.line, 1


def subgoal_positions(text: str, line: int = 1) -> list[tuple[int, int]]:
    """The (line, column) of each top-level conjunct of the clause body in `text` (depth-0
    commas after the first depth-0 ':-'); quotes, 0'c and comments are skipped."""
    out: list[tuple[int, int]] = []
    depth, i, n = 0, 0, len(text)
    ln, col = line, 1
    in_body, start_next = False, False

    def at(k: int) -> tuple[int, int]:
        before = text[:k]
        return line + before.count("\n"), k - (before.rfind("\n") + 1) + 1

    while i < n:
        c = text[i]
        if start_next and not c.isspace() and c != "%":
            out.append(at(i))
            start_next = False
        if c == "%":
            j = text.find("\n", i)
            i = n if j < 0 else j
            continue
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            i = n if j < 0 else j + 2
            continue
        if text.startswith("0'", i) and i + 2 < n:
            i += 4 if text[i + 2] == "\\" else 3
            continue
        if c in "'\"`":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            i = j + 1
            continue
        if c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        elif depth == 0 and not in_body and text.startswith(":-", i):
            in_body, start_next = True, True
            i += 2
            continue
        elif depth == 0 and in_body and c == ",":
            start_next = True
        i += 1
    del ln, col
    return out


# -- running ------------------------------------------------------------------------------

class _Reached:
    """Which marks the marked body passed: the last (for an exception) and the furthest."""

    def __init__(self) -> None:
        self.last = 0
        self.furthest = 0

    def __call__(self, k) -> bool:
        self.last = int(k)
        self.furthest = max(self.furthest, self.last)
        return True


def _marked(goals: list[Term]) -> Term:
    parts: list[Term] = []
    for k, g in enumerate(goals, 1):
        parts += [g, Struct(MARK, (k,))]
    body: Term = parts[-1]
    for p in reversed(parts[:-1]):
        body = Struct(",", (p, body))
    return body


def _names(test: RuleTest) -> dict[int, str]:
    """id(Var) -> the name written in the test clause (read again from the file)."""
    got = _clause_text(test)
    if got is None:
        return {}
    from iras.logic.errors import PrologSyntaxError
    from iras.logic.reader import Reader
    from iras.logic.terms import list_to_python

    text = got[0].strip()
    try:
        item = Reader().read_item(text if text.endswith(".") else text + " .")
    except PrologSyntaxError:              # a clause the reader reads differently: no names
        return {}
    t = deref(item.term)
    if not (type(t) is Struct and t.name == ":-" and len(t.args) == 2):
        return {}
    head = deref(t.args[0])
    opts = ()
    if type(head) is Struct and len(head.args) == 2:
        items = list_to_python(head.args[1])
        opts = tuple(items) if items is not None else (head.args[1],)
    by_obj = {id(v): k for k, v in item.varnames.items()}
    mine = term_vars(Struct("t", (test.body, *test.options)))
    theirs = term_vars(Struct("t", (t.args[1], *opts)))
    if len(mine) != len(theirs):
        return {}
    return {id(a): by_obj[id(b)] for a, b in zip(mine, theirs, strict=True)
            if id(b) in by_obj and not by_obj[id(b)].startswith("_")}


class Runner:
    """Runs the tests of one engine (a session): registers the subgoal marks once."""

    def __init__(self, engine, timeout: float = 60.0) -> None:
        self.engine = engine
        self.timeout = timeout
        self.reached = _Reached()
        self.names: dict[int, str] = {}
        engine.register(MARK, 1, self.reached)

    def run(self, test: RuleTest) -> Outcome:
        """Run one test block; never raises for a test's own failure."""
        from iras.logic.errors import PrologError

        try:
            opts = parse_options(test)
        except RuleTestError as exc:
            return Outcome(False, f"test {test.name}: {exc}", test.span.line, test.span.column)
        if opts.blocked is not None:
            return Outcome(True, skipped=f"blocked: {_show(opts.blocked)}")
        names = self.names = _names(test)
        t = lambda x: x if x is not None else "true"
        # everything the test says, as one term: an instance (of forall) is a copy of it
        orig = Struct("$t", (test.body, t(opts.setup), t(opts.cleanup), t(opts.condition),
                             mklist(opts.conds),
                             opts.answers[1] if opts.answers else "none",
                             opts.answers[3] if opts.answers else "none"))
        instances: list[Term] = [orig]
        if opts.forall is not None:
            gen = Struct(",", (opts.forall, Struct("=", (orig, orig))))
            try:
                instances = [deref(s.args[1]).args[0]
                             for s in self.engine.solve(gen, timeout=self.timeout)]
            except PrologError as exc:
                return Outcome(False, f"test {test.name}: forall({_show(opts.forall)}) threw "
                                      f"{exc}", test.span.line, test.span.column)
            if not instances:
                return Outcome(True, skipped=f"forall({_show(opts.forall)}) has no answer")
        warning = ""
        for inst in instances:
            where = ""
            if opts.forall is not None:
                where = " (for " + (_binding_text(orig, inst, names, term_vars(opts.forall))
                                    or _show(opts.forall)) + ")"
            out = self._one(test, opts, orig, inst, names, where)
            if not out.ok or out.skipped:
                return out
            warning = warning or out.warning
        return Outcome(True, warning=warning)

    # one instance (of forall) of the test --------------------------------------------------
    def _one(self, test: RuleTest, opts: Options, orig: Term, inst: Term, names: dict,
             where: str) -> Outcome:
        from iras.logic.errors import PrologError

        body, setup, cleanup, condition, _conds, _template, _expected = deref(inst).args
        eng = self.engine
        if deref(condition) != "true" and not eng.solve_once(condition, timeout=self.timeout):
            return Outcome(True, skipped=f"condition {_show(condition)} is false")
        if opts.answers is not None:
            return self._answers(test, opts, inst, where)
        goals = conjuncts(body)
        positions = self._positions(test, len(goals))
        self.reached.last = self.reached.furthest = 0
        query = Struct(",", (setup, Struct(",", (_marked(goals), Struct("=", (inst, inst))))))
        solutions = eng.solve(query, timeout=self.timeout)
        warning = ""
        try:
            try:
                first = next(solutions, None)
            except PrologError as exc:
                return self._threw(test, opts, exc, goals, positions, where)
            if opts.outcome == "throws":
                what = "failed" if first is None else "succeeded"
                return self._fail(test, f"{what} but should throw {_show(opts.ball, names)}{where}",
                                  None)
            resolved = None if first is None else deref(deref(first.args[1]).args[1]).args[0]
            if opts.outcome == "fail":
                if first is None:
                    return Outcome(True)
                solutions.close()                 # the test's own variables unbound again
                return self._fail(test, f"succeeded but should fail{where}"
                                  + _with(orig, resolved, names), None)
            if first is None:
                k = self.reached.furthest
                g = goals[k] if k < len(goals) else body
                return self._fail(test, f"subgoal {k + 1} failed: {_show(g, names)}{where}",
                                  positions[k] if k < len(positions) else None)
            if not opts.nondet:
                try:
                    if next(solutions, None) is not None:
                        warning = (f"test {test.name} succeeded with a choicepoint (a second "
                                   f"answer); add the nondet option if that is meant")
                except PrologError:
                    pass
        finally:
            solutions.close()
        r_conds = deref(resolved).args[4]
        from iras.logic.terms import list_to_python

        for cond, orig_cond in zip(list_to_python(r_conds) or [], opts.conds, strict=False):
            if not eng.solve_once(cond, timeout=self.timeout):
                return self._fail(test, f"true({_show(orig_cond, names)}) is false{where}"
                                  + _with(orig, resolved, names), None)
        if deref(cleanup) != "true":
            eng.solve_once(deref(resolved).args[2], timeout=self.timeout)
        return Outcome(True, warning=warning)

    def _answers(self, test, opts, inst, where) -> Outcome:
        kind, _t, cmp, _e = opts.answers
        body, setup, _c, _d, _conds, template, expected = deref(inst).args
        got = Var()
        goal = Struct(",", (setup, Struct("findall", (template, body, got))))
        if kind == "set":
            sg, se = Var(), Var()
            goal = Struct(",", (goal, Struct(",", (Struct("sort", (got, sg)),
                                                  Struct("sort", (expected, se))))))
            check, shown = Struct(cmp, (sg, se)), sg
        else:
            check, shown = Struct(cmp, (got, expected)), got
        from iras.logic.errors import PrologError

        carrier = Struct("$a", (check, shown))
        try:
            sols = list(self.engine.solve(Struct(",", (goal, Struct("=", (carrier, carrier)))),
                                          timeout=self.timeout))
        except PrologError as exc:
            return self._fail(test, f"{kind}: the body threw {_show(exc.term)}{where}", None)
        res = deref(deref(sols[0].args[1]).args[0]) if sols else None
        if res is not None and self.engine.solve_once(res.args[0], timeout=self.timeout):
            return Outcome(True)
        answers = _show(res.args[1]) if res is not None else "not collected"
        return self._fail(test, f"{kind}({_show(opts.answers[1], self.names)} {cmp} "
                          f"{_show(opts.answers[3], self.names)}) is false: the answers are "
                          f"{answers}{where}", None)

    def _threw(self, test, opts, exc, goals, positions, where) -> Outcome:
        ball = exc.term
        k = self.reached.last
        if opts.outcome == "throws":
            if can_unify(ball, opts.ball):
                return Outcome(True)
            return self._fail(test, f"threw {_show(ball)}, which does not unify with "
                              f"{_show(opts.ball, self.names)}{where}", positions[k] if k < len(positions)
                              else None)
        g = goals[k] if k < len(goals) else None
        what = f"subgoal {k + 1} ({_show(g, self.names)}) threw" if g is not None else "threw"
        return self._fail(test, f"{what} {_show(ball)}{where}",
                          positions[k] if k < len(positions) else None)

    def _fail(self, test: RuleTest, message: str, pos) -> Outcome:
        line, col = pos if pos is not None else (test.span.line, test.span.column)
        return Outcome(False, f"test {test.name}: {message}", line, col)

    def _positions(self, test: RuleTest, n: int) -> list:
        got = _clause_text(test)
        if got is None:
            return []
        pos = subgoal_positions(got[0], got[1])
        return pos if len(pos) == n else []



def _binding_text(orig: Term, resolved: Term, names: dict, only: list | None = None) -> str:
    """'X = 1, Y = foo': the test's named variables as `resolved` binds them."""
    theirs = _parallel(orig, resolved)
    keep = None if only is None else {id(v) for v in only}
    parts = []
    for v in term_vars(orig):
        n = names.get(id(v))
        if n is not None and id(v) in theirs and (keep is None or id(v) in keep):
            parts.append(f"{n} = {_show(theirs[id(v)])}")
    return ", ".join(parts)


def _with(orig: Term, resolved: Term, names: dict) -> str:
    text = _binding_text(orig, resolved, names)
    return f", with {text}" if text else ""


def _parallel(pattern: Term, instance: Term) -> dict[int, Term]:
    """Map each variable of `pattern` to the subterm of `instance` at its place."""
    out: dict[int, Term] = {}
    stack = [(pattern, instance)]
    while stack:
        p, x = stack.pop()
        p, x = deref(p), deref(x)
        if type(p) is Var:
            out.setdefault(id(p), x)
        elif type(p) is Struct and type(x) is Struct and len(p.args) == len(x.args):
            stack.extend(zip(p.args, x.args, strict=True))
    return out
