"""`iras check [PATH...]`: check .rules files and report every problem, GNU-style.

Each PATH is a .rules file or a folder (default: the session's rules/, found as every command
finds it: ./rules when the current folder has rules/ and kb/, else the package's; the kb the
same way, --kb overrides). A rule set is the .rules files of one
folder: a file is checked together with the rest of its rule set (its folder's files: the
helper predicates of rules/cell.rules are known when checking rules/pickup.rules), and only
its own problems are printed. A folder with no .rules files of its own whose subfolders hold
some (rules/examples/blocks/, rules/examples/assembly/) holds one domain per subfolder: each
is checked alone. Atoms naming kb things (parts, pose classes, grasps, fixtures, table
regions, mates) are checked against the kb (iras.dsl.kbcheck). Problems print as
`file:line:col: error: message`, the line and a caret. Exit 0 when there is no error
(warnings do not fail), 1 on errors, 2 on bad usage.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from iras.dsl.errors import RuleSemanticError, RuleSyntaxError
from iras.errors import IrasError


def rule_sets(path: str | Path) -> list[tuple[Path, Path | None]]:
    """The rule sets a PATH stands for, as (folder, the one file to report or None)."""
    from iras.dsl.loader import rule_files

    p = Path(path)
    if p.is_file():
        return [(p.parent, p)]
    if rule_files(p):
        return [(p, None)]
    return [(d, None) for d in sorted(p.iterdir()) if d.is_dir() and rule_files(d)]


def check_set(folder: Path, only: Path | None = None, engine=None, kb: bool = True,
              names: dict | None = None) -> tuple[list, int]:
    """Return (problems, number of actions) of one rule set; `only`: that file's problems."""
    from iras.dsl.loader import load_rules

    source: Path | list = folder
    if only is not None:
        try:
            load_rules(folder, check=False)
        except RuleSyntaxError as exc:
            me = str(only.resolve())
            if any(str(Path(q.path).resolve()) != me for q in exc.problems):
                source = only         # a sibling does not read: the file is checked alone
    rs = None
    try:
        rs = load_rules(source, engine=engine)
        problems = list(rs.warnings)
    except (RuleSyntaxError, RuleSemanticError) as exc:
        problems = list(exc.problems)
        if isinstance(exc, RuleSemanticError):
            rs = load_rules(source, check=False)
    if rs is not None:
        problems += check_primitive_args(rs)
    if rs is not None and kb:
        from iras.dsl.kbcheck import check_kb_atoms

        problems += check_kb_atoms(rs, names)
    if only is not None:
        me = str(only.resolve())
        problems = [q for q in problems if str(Path(q.path).resolve()) == me]
        n = sum(1 for a in (rs.actions if rs else ()) if
                str(Path(a.span.path).resolve()) == me)
    else:
        n = len(rs.actions) if rs else 0
    return problems, n


def check_primitive_args(rs) -> list:
    """An error for each argument of an `execution:` call whose variable is of another kind
    than the primitive takes there (iras.dsl.vocabulary.PRIMITIVES; the variable's kind from
    the rules, iras.dsl.argkinds), and a warning for one the rules give no kind (it is
    checked when the step runs)."""
    from iras.dsl.argkinds import predicate_kinds, variable_kinds
    from iras.dsl.errors import Problem
    from iras.dsl.vocabulary import PRIMITIVES as PARAMS
    from iras.logic.terms import Struct, Var, deref

    table = predicate_kinds(rs)
    out = []
    for a in rs.actions:
        kinds = variable_kinds(a, table=table)
        names = {id(v): n for n, v in a.varnames.items()}
        for i, t in enumerate(a.execution):
            t = deref(t)
            params = PARAMS.get(t.name) if type(t) is Struct else None
            if params is None or len(t.args) != len(params):
                continue          # an unknown primitive or a wrong arity: semantics says so
            span = a.spans.get(("execution", i), a.span)
            for k, (x, want) in enumerate(zip(t.args, params, strict=True)):
                x = deref(x)
                name = names.get(id(x)) if type(x) is Var else None
                if name is None:
                    continue
                have = kinds.get(name)
                if have == want:
                    continue
                col, line = _column_of(rs, span, name)
                if have is None:
                    msg = (f"execution: argument {k + 1} of {t.name} is a {want}; the rules give "
                           f"{name} no kind (it is checked when the step runs)")
                    out.append(Problem("warning", msg, span.path, span.line, col, line))
                else:
                    msg = (f"execution: argument {k + 1} of {t.name} is a {want}, but {name} "
                           f"is a {have}")
                    out.append(Problem("error", msg, span.path, span.line, col, line))
    return out


def _column_of(rs, span, word: str) -> tuple[int, str | None]:
    """The column of `word` on the span's first line (else the span's), and the line."""
    import re

    src = rs.sources.get(span.path)
    if src is None:
        return span.column, None
    lines = src.splitlines()
    text = lines[span.line - 1] if 0 < span.line <= len(lines) else None
    if text is None:
        return span.column, None
    m = re.compile(rf"(?<![A-Za-z0-9_]){re.escape(word)}(?![A-Za-z0-9_])").search(
        text, max(span.column - 1, 0))
    return (m.start() + 1 if m else span.column), text


def check_path(path: str | Path, engine=None, names: dict | None = None) -> tuple[list, int]:
    """Return (problems, number of actions) for one file or folder (every rule set in it);
    `names`: the kb's names by kind (default: the package's kb)."""
    problems, n = [], 0
    for folder, only in rule_sets(path):
        p, k = check_set(folder, only, engine, names=names)
        problems += p
        n += k
    return problems, n


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="iras check", description=__doc__.splitlines()[0])
    ap.add_argument("paths", nargs="*", help=".rules files or folders (default: rules/)")
    ap.add_argument("-q", "--quiet", action="store_true", help="print problems only")
    ap.add_argument("--no-warnings", action="store_true", help="do not print warnings")
    ap.add_argument("--kb", default=None, metavar="DIR",
                    help="the kb to check names against (default: ./kb with ./rules, else "
                         "the package's)")
    try:
        args = ap.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0) and 2
    from iras.dsl.session import find_project

    if args.kb is not None and not Path(args.kb, "parts.toml").is_file():
        print(f"iras check: --kb {args.kb}: not a kb folder (no parts.toml)", file=sys.stderr)
        return 2
    project = find_project(kb=args.kb)
    paths = args.paths or [str(project.rules)]
    from iras.dsl.kbcheck import kb_names
    from iras.kb.loader import get_kb

    try:
        names = kb_names(get_kb(project.kb))
    except IrasError as exc:
        print(f"iras check: {exc}", file=sys.stderr)
        return 2
    n_err = n_warn = n_act = 0
    for p in paths:
        if not Path(p).exists():
            print(f"iras check: {p}: no such file or folder", file=sys.stderr)
            n_err += 1
            continue
        try:
            problems, n = check_path(p, names=names)
        except IrasError as exc:
            print(exc.located() if exc.line is not None else f"{p}: error: {exc}",
                  file=sys.stderr)
            n_err += 1
            continue
        n_act += n
        for prob in problems:
            if prob.severity == "warning":
                n_warn += 1
                if args.no_warnings:
                    continue
            else:
                n_err += 1
            print(prob.located(), file=sys.stderr)
    if not args.quiet:
        print(f"{', '.join(paths)}: {n_act} action{'s' * (n_act != 1)}, {n_err} "
              f"error{'s' * (n_err != 1)}, {n_warn} warning{'s' * (n_warn != 1)}")
    return 1 if n_err else 0

