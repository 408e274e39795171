"""`iras check [PATH...]`: check .rules files and report every problem, GNU-style.

Each PATH is a .rules file or a folder (its own .rules files form one rule set; default
rules/). Problems print as `file:line:col: error: message`, the line and a caret. Exit 0
when there is no error (warnings do not fail), 1 on errors, 2 on bad usage.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from iras.dsl.errors import RuleSemanticError, RuleSyntaxError
from iras.errors import IrasError


def check_path(path: str | Path, engine=None) -> tuple[list, int]:
    """Return (problems, number of actions) for one file or folder."""
    from iras.dsl.loader import load_rules

    try:
        rs = load_rules(Path(path), engine=engine)
    except (RuleSyntaxError, RuleSemanticError) as exc:
        return list(exc.problems), 0
    return list(rs.warnings), len(rs.actions)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="iras check", description=__doc__.splitlines()[0])
    ap.add_argument("paths", nargs="*", help=".rules files or folders (default: rules/)")
    ap.add_argument("-q", "--quiet", action="store_true", help="print problems only")
    ap.add_argument("--no-warnings", action="store_true", help="do not print warnings")
    try:
        args = ap.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0) and 2
    paths = args.paths or [str(_default_dir())]
    n_err = n_warn = n_act = 0
    for p in paths:
        if not Path(p).exists():
            print(f"iras check: {p}: no such file or folder", file=sys.stderr)
            n_err += 1
            continue
        try:
            problems, n = check_path(p)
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


def _default_dir() -> Path:
    here = Path.cwd() / "rules"
    if here.is_dir():
        return here
    from iras.dsl.loader import default_rules_dir

    return default_rules_dir()
