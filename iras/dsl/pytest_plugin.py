"""pytest plugin: collect plunit-style test blocks from .rules and .pl files; rule-set fixtures.

    % in tests/rules/cell.pl or in a .rules file (under a Prolog: header)
    test(fixture_needs_clamp) :- adds(fixture, available(clamp, no)).
    test(no_such_action, fail) :- action(weld, _).
    test(two_answers, all(X == [a, b])) :- member(X, [a, b]).

Each block is one pytest item, run with plunit's options (iras.dsl.ruletest: true(Cond),
all/set, fail, throws(Pattern), error(E), nondet, blocked(Why), forall(Gen), setup, cleanup,
condition; an unknown option fails the test). A failure reports file:line:col of the first
subgoal that failed or threw (or of the test) and the bindings where they matter; a syntax
error in the file fails one <load> item. Only files under the rootdir's `tests/` and `rules/` are collected
(ini option `iras_rules_paths` changes that), only those holding a `test(` clause at the start
of a line, and never files in a `golden` folder (those are broken on purpose).

A test in a .rules file runs in a session (iras.dsl.session) with the rule set of its folder;
a test in a .pl file runs with the project's rules/ plus the file's own clauses. The rules and
kb are found as every iras command finds them (find_project, from the rootdir: its rules/ and
kb/ when it has both, else the package's). Fixtures:
`ruleset` (the shipped RuleSet) and `engine` (a session: geometry, kb facts, goals, rules).
Test sessions have the planner: plan/2, plan/3, plan_text/2 (plan/2 in a rule set with its
own init/1 facts plans that set's problems).
The plugin imports nothing heavy at load time, so a partial engine never breaks pytest: the
items skip when the engine cannot be imported.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

_HAS_TEST = re.compile(r"^[ \t]*test\(", re.MULTILINE)
DEFAULT_PATHS = ("tests", "rules")


def pytest_addoption(parser):
    parser.addini("iras_rules_paths", "folders (relative to the rootdir) whose .rules/.pl "
                  "files have their test(...) blocks collected", type="linelist", default=[])


def _wanted(file_path: Path, config) -> bool:
    if file_path.suffix not in (".rules", ".pl") or "golden" in file_path.parts:
        return False
    root = Path(config.rootpath)
    paths = config.getini("iras_rules_paths") or DEFAULT_PATHS
    for p in paths:
        base = (root / p).resolve()
        try:
            file_path.resolve().relative_to(base)
        except ValueError:
            continue
        try:
            return bool(_HAS_TEST.search(file_path.read_text(encoding="utf-8")))
        except (OSError, UnicodeDecodeError):
            return False
    return False


def pytest_addhooks(pluginmanager):
    from iras.dsl import pytest_hooks

    pluginmanager.add_hookspecs(pytest_hooks)


def pytest_collect_file(file_path, parent):
    if _wanted(Path(file_path), parent.config):
        return RulesFile.from_parent(parent, path=file_path)
    return None


class RuleTestFailed(Exception):
    """A test block's body failed (or did not fail / throw as its options said)."""

    def __init__(self, message: str, line: int | None = None, column: int | None = None):
        super().__init__(message)
        self.line, self.column = line, column


class RuleTestWarning(pytest.PytestWarning):
    """A rule test passed with a choicepoint left and no nondet option."""


class RulesFile(pytest.File):
    """A .rules or .pl file holding test blocks."""

    def collect(self):
        try:
            tests, self._make = _load(Path(self.path), self.config)
        except Exception as exc:  # noqa: BLE001 -- any load error: one failing item says where
            yield LoadItem.from_parent(self, name="<load>", error=exc)
            return
        seen: dict[str, int] = {}
        for t in tests:
            name = t.name
            seen[name] = seen.get(name, 0) + 1
            if seen[name] > 1:
                name = f"{name}[{seen[name]}]"
            yield RuleTestItem.from_parent(self, name=name, test=t)

    def session_engine(self):
        eng = getattr(self, "_engine", None)
        if eng is None:
            eng = self._engine = self._make()
        return eng

    def session_runner(self):
        r = getattr(self, "_runner", None)
        if r is None:
            from iras.dsl.ruletest import Runner

            r = self._runner = Runner(self.session_engine())
        return r


def _load(path: Path, config):
    """Return (tests of this file, a function that makes the engine to run them in)."""
    text = path.read_text(encoding="utf-8")
    if path.suffix == ".rules":
        from iras.dsl.loader import load_rules

        # the tests now; the semantic check with the session's engine (which knows the
        # geometry predicates the helper clauses call) when the first test runs
        rs = load_rules(path.parent, check=False)
        tests = [t for t in rs.tests if Path(t.span.path).resolve() == path.resolve()]

        def make():
            return _session(config, path.parent)

        return tests, make
    from iras.dsl.build import split_clauses
    from iras.dsl.errors import RuleSyntaxError
    from iras.logic.errors import PrologSyntaxError
    from iras.logic.reader import Reader

    errors: list = []
    items = [("clause", it.term, _span(path, it), it)
             for it in Reader().read_clauses(text, str(path), errors=errors)]
    if errors:
        e: PrologSyntaxError = errors[0]
        raise RuleSyntaxError(e.message, str(path), e.line, e.column, e.source_line)
    clauses, tests = split_clauses(items)

    def make():
        from iras.dsl.session import find_project

        eng = _session(config, find_project(cwd=config.rootpath).rules)
        for term, _span_ in clauses:
            if type(term).__name__ == "Struct" and term.name == ":-" and len(term.args) == 1:
                eng.solve_once(term.args[0])
            else:
                eng.add_clause(term, copy=True)
        return eng

    return tests, make


def _project_kb(config):
    """The kb folder of the rootdir's project (True: the package's)."""
    from iras.dsl.session import find_project, package_folders

    kb = find_project(cwd=config.rootpath).kb
    return True if kb == package_folders()[1] else kb


def _session(config, folder: Path):
    """The engine the tests of `folder`'s rule set run in, from the pytest_iras_session hook
    (iras.session builds it: rules, kb, geometry, planner)."""
    hook = getattr(getattr(config, "hook", None), "pytest_iras_session", None)
    eng = hook(folder=folder, kb=_project_kb(config)) if hook is not None else None
    if eng is None:
        raise RuntimeError("no rule-test session: the iras_session pytest plugin (iras.session)"
                           " is not installed; run: pip install -e .")
    return eng


def _span(path: Path, item):
    from iras.dsl.model import Span

    return Span(str(path), item.line, item.column, item.end_line, item.end_column)


def _source_line(path: str, line: int) -> str:
    try:
        lines = Path(path).read_text(encoding="utf-8").splitlines()
        return lines[line - 1] if 0 < line <= len(lines) else ""
    except OSError:
        return ""


class LoadItem(pytest.Item):
    """Stands for a file that does not load: fails with the located error."""

    def __init__(self, *, error, **kw):
        super().__init__(**kw)
        self.error = error

    def runtest(self):
        raise self.error

    def repr_failure(self, excinfo):
        e = excinfo.value
        from iras.errors import IrasError

        if isinstance(e, IrasError):
            return str(e)
        return f"{self.path}: cannot load: {type(e).__name__}: {e}"

    def reportinfo(self):
        return self.path, 0, f"{self.path.name}: load"


class RuleTestItem(pytest.Item):
    """One test(Name) :- Body block."""

    def __init__(self, *, test, **kw):
        super().__init__(**kw)
        self.test = test

    def runtest(self):
        try:
            from iras.logic import Engine  # noqa: F401
        except ImportError as exc:  # the engine is still partial
            pytest.skip(f"the logic engine is not usable yet: {exc}")
        runner = self.parent.session_runner()
        out = runner.run(self.test)
        if out.skipped:
            pytest.skip(out.skipped)
        if out.warning:
            import warnings

            warnings.warn(RuleTestWarning(out.warning), stacklevel=1)
        if not out.ok:
            raise RuleTestFailed(out.message, out.line, out.column)

    def repr_failure(self, excinfo):
        from iras.errors import format_located

        s = self.test.span
        e = excinfo.value
        if isinstance(e, RuleTestFailed):
            line, col = e.line or s.line, e.column or s.column
            return format_located(str(e), s.path, line, col, _source_line(s.path, line))
        msg = f"test {self.test.name} raised {type(e).__name__}: {e}"
        return format_located(msg, s.path, s.line, s.column, _source_line(s.path, s.line))

    def reportinfo(self):
        return self.path, self.test.span.line - 1, f"test({self.test.name})"


# -- fixtures ---------------------------------------------------------------------------------

@pytest.fixture(scope="session")
def ruleset():
    """The shipped rule set (rules/*.rules), loaded and checked."""
    from iras.dsl.loader import load_rules

    return load_rules()


@pytest.fixture
def engine(ruleset):
    """A fresh session: geometry predicates, kb facts, kb/goals.pl and the shipped rules."""
    from iras.dsl.session import session

    return session(rules=ruleset)
