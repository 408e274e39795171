"""Load .rules files (one, a folder of them, or text) into a RuleSet, checked.

    rs = load_rules()                      # the shipped actions in rules/
    rs = load_rules("rules/fixture.rules")
    rs = load_rules(text=SOURCE, name="mine.rules")

A folder means the .rules files directly in it (not its subfolders: rules/examples/ holds one
domain per subfolder). Syntax errors raise RuleSyntaxError; with check=True (the default) semantic
errors raise RuleSemanticError listing every problem, and warnings land in RuleSet.warnings.
"""

from __future__ import annotations

import hashlib
import re
from pathlib import Path

from iras.dsl.build import Builder, split_clauses
from iras.dsl.errors import RuleSemanticError, RuleSyntaxError, from_problems
from iras.dsl.model import RuleSet
from iras.dsl.parser import parse_tree

RULES_SUFFIXES = (".rules",)


def default_rules_dir() -> Path:
    """Return the project's rules/ folder."""
    return Path(__file__).resolve().parents[2] / "rules"


def rule_files(source: str | Path) -> list[Path]:
    """Return the .rules files that `source` names (a file, or a folder's own files)."""
    p = Path(source)
    if p.is_dir():
        return sorted(f for f in p.iterdir() if f.suffix in RULES_SUFFIXES and f.is_file())
    return [p]


def _looks_like_text(s: str) -> bool:
    return "\n" in s or ":" in s.split("/")[-1] and not Path(s).exists()


_TOP = re.compile(r"^(?:Rule|Prolog)[ \t]*:", re.MULTILINE)


def _all_syntax_errors(text: str, path: str, first: RuleSyntaxError) -> RuleSyntaxError:
    """Parse each action and Prolog section on its own to report every one that is broken."""
    starts = [m.start() for m in _TOP.finditer(text)]
    if len(starts) < 2:
        return first
    problems = []
    bounds = [0, *starts] if starts[0] > 0 else starts
    for a, b in zip(bounds, [*bounds[1:], len(text)]):
        chunk = "\n" * text.count("\n", 0, a) + text[a:b]
        try:
            parse_text(chunk, path, recover=False)
        except RuleSyntaxError as e:
            lines = text.splitlines()
            for p in e.problems:  # the chunk's own lines are the file's lines
                src = lines[p.line - 1] if 0 < p.line <= len(lines) else None
                problems.append(type(p)(p.severity, p.message, p.path, p.line, p.column, src))
    return from_problems(problems) if problems else first


def parse_text(text: str, path: str, recover: bool = True):
    """Return (actions, clauses, tests) of one file's text; raise RuleSyntaxError."""
    try:
        tree = parse_tree(text, path)
    except RuleSyntaxError as e:
        if not recover:
            raise
        raise _all_syntax_errors(text, path, e) from None
    b = Builder(text, path)
    items = b.transform(tree)
    if b.problems:
        raise from_problems(b.problems)
    actions, clause_items = [], []
    for kind, *rest in items:
        if kind == "action":
            actions.append(rest[0])
        elif kind == "prolog":
            clause_items.extend(rest[0])
        else:
            clause_items.append((kind, *rest))
    clauses, tests = split_clauses(clause_items)
    return actions, clauses, tests


def load_rules(source: str | Path | list | None = None, *, text: str | None = None,
               name: str = "<text>", also: list | tuple = (), check: bool = True,
               engine=None) -> RuleSet:
    """Load a RuleSet from files, a folder, a list of those, or `text`.

    A str `source` holding a newline is taken as text. `also` lists more files or folders to
    load with it (e.g. the helper clauses of rules/cell.rules beside an edited action).
    `engine` (optional) supplies the predicates known to the checker besides built-ins, the
    declared foreign predicates and the kb facts.
    """
    sources: dict[str, str] = {}
    if text is None and isinstance(source, str) and _looks_like_text(source):
        text, source = source, None
    if text is not None:
        sources[name] = text
        srcs = list(also)
    else:
        srcs = list(source) if isinstance(source, (list, tuple)) else [
            source if source is not None else default_rules_dir()]
        srcs += list(also)
    if srcs:
        for s in srcs:
            for f in rule_files(s):
                try:
                    sources[str(f)] = f.read_text(encoding="utf-8")
                except (OSError, UnicodeDecodeError) as exc:
                    from iras.dsl.errors import RuleSyntaxError

                    why = exc.strerror if isinstance(exc, OSError) else "not UTF-8 text"
                    raise RuleSyntaxError(f"cannot read rules file: {why}", str(f), 1,
                                          1) from None
    actions, clauses, tests, problems = [], [], [], []
    for path, src in sources.items():
        try:
            a, c, t = parse_text(src, path)
        except Exception as exc:
            from iras.dsl.errors import RuleSyntaxError

            if not isinstance(exc, RuleSyntaxError):
                raise
            problems.extend(exc.problems)
            continue
        actions.extend(x for x in a if x is not None)
        clauses.extend(c)
        tests.extend(t)
    if problems:
        raise from_problems(problems)
    digest = hashlib.sha256("\0".join(f"{k}\0{v}" for k, v in sources.items())
                            .encode()).hexdigest()[:16]
    rs = RuleSet(tuple(actions), tuple(clauses), tuple(tests), tuple(sources), digest,
                 sources=sources)
    if not check:
        return rs
    from iras.dsl.semantics import check_ruleset

    found = check_ruleset(rs, engine=engine)
    errors = [p for p in found if p.severity == "error"]
    if errors:
        raise RuleSemanticError(found)
    return RuleSet(rs.actions, rs.clauses, rs.tests, rs.paths, rs.digest, sources=sources,
                   warnings=tuple(found))
