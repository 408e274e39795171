"""The session every command runs in, built once at the top: rules, kb, geometry and planner.

    project = find_project(rules=None, kb=None)   # ./rules + ./kb when both exist, else the
    engine = build(project)                       # package's; --rules / --kb override

`iras query`, `iras repl`, `iras plan`, `iras check`, `iras demo` and the pytest plugin find
their folders with iras.dsl.session.find_project; this module builds the engine for the logic
commands (iras.logic knows nothing of rules or robots: the REPL gets the engine from here) and
adds what the REPL shows: help/1 texts (vocabulary and geometry predicates, with modes) and
poses written as readable lists with units. `iras info` prints which folders a session uses.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from iras.dsl.session import Project, find_project

__all__ = ["Project", "build", "find_project", "help_texts", "pose_text"]


# ---- help/1 texts -----------------------------------------------------------------------------

def geometry_help() -> dict[tuple[str, int], str]:
    """name/arity -> 'mode line: meaning' from the table in iras.geometry.predicates' docstring."""
    try:
        from iras.geometry import predicates
    except ImportError:
        return {}
    out: dict[tuple[str, int], str] = {}
    key = None
    for line in (predicates.__doc__ or "").splitlines():
        s = line.strip()
        head = s.split(")", 1)[0] if "(" in s.split(" ", 1)[0] else ""
        if line.startswith("  ") and not line.startswith("    ") and head:
            name, args = head.split("(", 1)
            key = (name, len([a for a in args.split(",") if a.strip()]))
            rest = " ".join(s[len(head) + 1:].split())
            out[key] = f"{head})" + (f": {rest}" if rest else "")
        elif key is not None and s and line.startswith("    "):
            out[key] += " " + s
        else:
            key = None
    return out


def help_texts() -> dict[tuple[str, int], str]:
    """The cell's predicates documented: kb facts, state fluents, action facts, foreign and
    geometry predicates (their modes where the table gives them)."""
    from iras.dsl import vocabulary as v

    out: dict[tuple[str, int], str] = {}
    for kind, table in (("kb fact", v.KB_FACTS), ("state fluent", v.STATE),
                        ("action fact", v.ACTION_FACTS), ("foreign", v.FOREIGN)):
        for k, text in table.items():
            out[k] = f"{text} ({kind})"
    for k, text in geometry_help().items():
        out[k] = f"{text} (geometry)"
    out[("plan", 2)] = "plan(+Goal, -Plan): plan a goal name or goal term (planner)"
    out[("plan", 3)] = ("plan(+Goal, +Options, -Plan): Options [rules(Path)], Path an atom or "
                        "a string (planner)")
    out[("plan_text", 2)] = "plan_text(+Goal, -Text): the plan's Fig. 14 layout (planner)"
    out[("load_rules", 1)] = "load_rules(+Path): load a .rules file or folder"
    return out


# ---- numpy values as text -------------------------------------------------------------------

def _num(x: float) -> str:
    r = round(float(x), 4)
    return repr(0.0 if r == 0 else r)


def pose_text(obj) -> str | None:
    """A 4x4 rigid transform as pose([X, Y, Z] m, [Roll, Pitch, Yaw] deg), another numpy
    array as its nested list (with its shape when not 1-D); None for anything else."""
    try:
        import numpy as np
    except ImportError:
        return None
    if not isinstance(obj, np.ndarray | np.generic):
        return None
    a = np.asarray(obj)
    if a.shape == (4, 4) and np.allclose(a[3], [0, 0, 0, 1]) and \
            np.allclose(a[:3, :3] @ a[:3, :3].T, np.eye(3), atol=1e-6):
        from scipy.spatial.transform import Rotation

        rpy = Rotation.from_matrix(a[:3, :3]).as_euler("xyz", degrees=True)
        xyz = ", ".join(_num(x) for x in a[:3, 3])
        return f"pose([{xyz}] m, [{', '.join(_num(x) for x in rpy)}] deg)"
    if a.dtype.kind not in "biuf":
        return None
    lst = a.round(4).tolist()
    text = str(lst).replace("'", "")
    return text if a.ndim <= 1 else f"array({text}, shape {list(a.shape)})"


# ---- building --------------------------------------------------------------------------------

def build(project: Project | None = None, planner: bool = True):
    """Return an engine with geometry, the project's kb facts and goals, its rules and the
    planner (plan/2, plan/3, plan_text/2 over the project's rules); help/1 texts set."""
    from iras.dsl.session import package_folders, session
    from iras.kb import use_root
    from iras.logic.writer import register_blob_text

    project = project or find_project()
    pkg_rules, pkg_kb = package_folders()
    kb = True if project.kb == pkg_kb else project.kb
    use_root(project.kb)      # every kb lookup of this process (geometry too) reads this kb
    engine = session(rules=project.rules, kb=kb)
    engine.project = project
    if planner:
        from iras.planning.prolog import register_planning

        register_planning(engine, rules=None if project.rules == pkg_rules else project.rules)
    engine.help_texts = help_texts()
    register_blob_text(pose_text)
    return engine


def rule_test_session(folder: Path, kb: bool | Path = True):
    """The engine rule tests run in: the rule set of `folder`, the kb, geometry and plan/2
    (a rule set with its own init/1 facts, rules/examples/, plans its own problems)."""
    from iras.dsl.session import session
    from iras.logic import Engine
    from iras.logic.terms import Struct
    from iras.planning.problem import clause_facts
    from iras.planning.prolog import _plan, plan_term, register_planning

    engine = Engine()
    register_planning(engine)          # before the rule files' check, which must know plan/2
    engine = session(rules=folder, kb=kb, engine=engine)
    rs = engine.ruleset
    if clause_facts(rs, "init", 1):
        from iras.planning.api import plan_example

        engine.register("plan", 2, lambda g, p: plan_term(plan_example(rs, g)))
    else:
        engine.register("plan", 2, lambda g, p: plan_term(_plan(g, [
            Struct("rules", (str(folder),))])))
    engine.help_texts = help_texts()
    return engine


def pytest_iras_session(folder, kb):
    """The pytest hook (iras.dsl.pytest_hooks) the rules plugin builds its sessions with."""
    return rule_test_session(Path(folder), kb)


def add_options(ap: argparse.ArgumentParser) -> None:
    """--bare, --rules DIR, --kb DIR."""
    ap.add_argument("--bare", action="store_true",
                    help="a plain engine: no cell knowledge, geometry, rules or planner")
    ap.add_argument("--rules", default=None, metavar="DIR",
                    help="the .rules file or folder (default: ./rules with ./kb, else the "
                         "package's)")
    ap.add_argument("--kb", default=None, metavar="DIR",
                    help="the kb folder (default: ./kb with ./rules, else the package's)")


def engine_from_args(args):
    """The engine the parsed --bare/--rules/--kb options ask for."""
    if args.bare:
        from iras.logic.repl import new_engine

        return new_engine()
    for option in ("rules", "kb"):
        p = getattr(args, option)
        if p is not None and not Path(p).exists():
            from iras.errors import IrasError

            raise IrasError(f"--{option} {p}: no such file or folder")
    return build(find_project(args.rules, args.kb))


def repl_main(argv: list[str] | None = None) -> int:
    """`iras repl [--bare] [--rules DIR] [--kb DIR] [limits] [FILE...]`."""
    from iras.logic.repl import main

    return main(argv, add_options, engine_from_args)


def query_main(argv: list[str] | None = None) -> int:
    """`iras query [--bare] [--rules DIR] [--kb DIR] [-f FILE] [limits] GOAL`."""
    from iras.logic.repl import query_main as run

    return run(argv, add_options, engine_from_args)


def info_lines(project: Project) -> list[str]:
    """What `iras info` prints: versions, the folders a session uses, the cache folders."""
    import importlib.metadata as md
    import os
    import platform

    try:
        version = md.version("iras")
    except md.PackageNotFoundError:
        version = "not installed"
    from iras.planning.cache import default_dir

    lines = [f"iras {version} (python {platform.python_version()})",
             f"rules: {project.rules} ({project.rules_from})",
             f"kb: {project.kb} ({project.kb_from})",
             f"plan cache: {default_dir()}"
             + (" ($IRAS_CACHE)" if os.environ.get("IRAS_CACHE") else "")]
    for dist in ("numpy", "scipy", "lark", "pybullet", "opencv-python-headless"):
        try:
            lines.append(f"{dist}: {md.version(dist)}")
        except md.PackageNotFoundError:
            continue
    return lines


def info_main(argv: list[str] | None = None) -> int:
    """`iras info [--rules DIR] [--kb DIR]`."""
    from iras.cliargs import Parser

    ap = Parser(prog="iras info", description="print versions and the folders iras uses")
    ap.add_argument("--rules", default=None, metavar="DIR", help="as for iras repl")
    ap.add_argument("--kb", default=None, metavar="DIR", help="as for iras repl")
    args = ap.parse_args(argv)
    print("\n".join(info_lines(find_project(args.rules, args.kb))))
    return 0


def demo_main(argv: list[str] | None = None) -> int:
    """`iras demo`: with no --rules, the project folder's rules/ when there is one."""
    from iras.dsl.session import package_folders
    from iras.execution.demo import main

    argv = list(sys.argv[1:] if argv is None else argv)
    project = find_project()
    if project.rules != package_folders()[0] and not any(
            a == "--rules" or a.startswith("--rules=") for a in argv):
        argv += ["--rules", str(project.rules)]
    return main(argv)
