"""`iras pddl import DOMAIN PROBLEM [-o DIR]` and `iras pddl export [--rules PATH] [--goal NAME]
[-o DIR]`: PDDL in and out.

import  writes DIR/<domain>.rules (the actions) and DIR/<problem>.rules (init/1, goal/2):
        `iras plan <problem> --rules DIR` plans it (and `iras plan --pddl DOMAIN PROBLEM`
        directly). STRIPS with :typing, :negative-preconditions and :equality (constants,
        either-types and empty preconditions too); anything else is refused by name.
export  writes DIR/domain.pddl and, with --goal (a goal/2 name of the rule set, whose
        init/1 facts are the initial state), DIR/problem.pddl: the logical part only
        (compute steps, geometric and kinematic constraints left out, and said so).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from iras.errors import IrasError


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="iras pddl", description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="what", required=True)
    i = sub.add_parser("import", help="PDDL domain + problem -> .rules")
    i.add_argument("domain")
    i.add_argument("problem")
    i.add_argument("-o", "--out", default=".", help="folder to write (default: .)")
    e = sub.add_parser("export", help=".rules -> PDDL domain (+ problem)")
    e.add_argument("--rules", default=None, help="rule file or folder (default: rules/)")
    e.add_argument("--goal", default=None, help="a goal/2 name of the rule set")
    e.add_argument("-o", "--out", default=".", help="folder to write (default: .)")
    return p


def _write(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    print(path)


def main(argv: list[str] | None = None) -> int:
    try:
        args = _parser().parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0) and 2
    out = Path(args.out)
    try:
        if args.what == "import":
            from iras.pddl.api import import_pddl

            imp = import_pddl(args.domain, args.problem)
            _write(out / f"{imp.names.atom(imp.domain.name)}.rules", imp.rules_text)
            _write(out / f"{imp.names.atom(imp.problem.name)}.rules", imp.problem_text)
        else:
            from iras.dsl.loader import default_rules_dir, load_rules
            from iras.pddl.export import export

            rs = load_rules(args.rules or default_rules_dir(), check=False)
            dom, prob = export(rs, args.goal)
            _write(out / "domain.pddl", dom)
            if prob is not None:
                _write(out / "problem.pddl", prob)
    except IrasError as exc:
        print(f"iras pddl: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"iras pddl: {exc.filename}: {exc.strerror}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
