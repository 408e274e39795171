"""The `iras` command line: a registry of subcommands, each a `main(argv) -> int` in its module.

Subcommands are imported lazily so that `iras query` never pays for pybullet or cv2.
Errors reach the user as one line, never a traceback; `sys.exit` happens only here.
"""

from __future__ import annotations

import importlib
import sys

# name -> ("module:function", one-line help)
COMMANDS: dict[str, tuple[str, str]] = {
    "repl": ("iras.session:repl_main", "interactive Prolog toplevel (?- goal.)"),
    "query": ("iras.session:query_main", "run one goal and print every solution"),
    "info": ("iras.session:info_main", "versions and the rules/, kb/ and cache folders used"),
    "bench": ("bench.__main__:main", "run the engine benchmarks"),
    "check": ("iras.dsl.check:main", "check .rules files and report every problem"),
    "plan": ("iras.plancli:main", "run the assembly task planner on a goal"),
    "pddl": ("iras.pddl.cli:main", "PDDL in and out: import a domain + problem, export rules"),
    "cell": ("iras.cell.cli:main", "the simulated work cell (throw parts, look at scenes)"),
    "vision": ("iras.vision.cli:main", "train and run the 2-D vision module"),
    "demo": ("iras.session:demo_main", "throw the parts and let the robot assemble them"),
    "batch": ("iras.execution.batch:main", "run many seeded demos in parallel"),
    "kb": ("iras.derive.build:main", "derive a part's classes, grasps, G*, bodies, vision (build, show)"),
}


def usage() -> str:
    lines = ["usage: iras COMMAND [ARGS...]", "", "commands:"]
    for name, (_, help_) in COMMANDS.items():
        lines.append(f"  {name:<8} {help_}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("-h", "--help", "help"):
        print(usage())
        return 0
    name, rest = argv[0], argv[1:]
    if name not in COMMANDS:
        print(f"iras: unknown command '{name}' (try 'iras --help')", file=sys.stderr)
        return 2
    target, _ = COMMANDS[name]
    mod_name, fn_name = target.split(":")
    try:
        fn = getattr(importlib.import_module(mod_name), fn_name)
    except (ImportError, AttributeError) as exc:
        print(f"iras {name}: not available: {exc}", file=sys.stderr)
        return 2
    try:
        rc = fn(rest)
    except SystemExit as exc:  # argparse: --help (0) or a refused option (2, its line printed)
        code = exc.code
        if code is None or isinstance(code, int):
            return int(code or 0)
        print(f"iras {name}: {code}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"iras {name}: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # noqa: BLE001 - the last line of defence: one line, no traceback
        from iras.errors import IrasError

        msg = str(exc) if isinstance(exc, IrasError) else f"{type(exc).__name__}: {exc}"
        print(f"iras {name}: {msg}", file=sys.stderr)
        return 2
    return int(rc or 0)


if __name__ == "__main__":
    sys.exit(main())
