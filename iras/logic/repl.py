"""The interactive toplevel (`iras repl [FILE...]`) and the one-shot query command (`iras query`).

The toplevel reads goals ended by `.` (continuation prompt `|    `), prints bindings SWI-style
(`X = f(Y)`), asks for more solutions (`;` or space: next, Enter: stop), prints `true.` /
`false.`, and reports an uncaught error as one `Warning:` line before carrying on. Every
goal runs with a time, inference and memory limit (repl_limits: defaults, options, Ctrl-C).
It works the same with piped stdin (tests drive it that way): a reply line after a solution
is `;` (more) or empty (stop); any other line is taken as the next query.

The toplevel adds listing/1 (a predicate's clauses, as portray_clause/1 writes them) and
help/1 (iras.logic.repl_help: a built-in's mode and meaning, or what `engine.help_texts`
holds: name/arity -> text, filled by whoever builds the session). This module builds a plain engine; the cell's
session (rules, kb, planner) is built above it, in iras.session, and handed in as `make`.
"""

from __future__ import annotations

import itertools
import os
import sys
from pathlib import Path

from iras.logic.errors import PrologError, PrologSyntaxError
from iras.logic.repl_help import install_toplevel
from iras.logic.repl_limits import (
    Limits,
    Parser,
    add_limit_options,
    apply_stack_limit,
    interruptible,
    limit_text,
    limits_from_args,
    solutions,
)
from iras.logic.repl_reader import LineSource, read_clause_text
from iras.logic.terms import Struct, Var, deref, list_to_python

# ---- engine access ------------------------------------------------------------------------

def new_engine():
    from iras.logic import Engine

    return Engine()


def read_goal(engine, text: str):
    """Parse one goal with the engine's operators and flags: (term, varnames)."""
    parse = getattr(engine, "parse_goal", None)
    if parse is not None:
        return parse(text)
    from iras.logic.reader import Reader

    m = getattr(engine, "m", None)
    return Reader(getattr(m, "ops", None), getattr(m, "flags", None)).read_term(text)


def solve(engine, goal, varnames, max_inferences=None, timeout=None):
    """Iterate over the solutions of a goal term: dicts name -> resolved value."""
    return engine.query_terms(goal, varnames, max_inferences=max_inferences, timeout=timeout)


def term_text(t, var_names: dict | None = None, ops=None) -> str:
    """writeq text of a term; variables named by `var_names` (Var -> name), `ops` the table."""
    from iras.logic.writer import term_to_text

    # as the right-hand side of `X = ...`: operators above 699 get brackets (SWI does this)
    return term_to_text(t, quoted=True, ops=ops, var_names=var_names or None, priority=699)


def engine_ops(engine):
    return getattr(getattr(engine, "m", None), "ops", None)


def error_text(exc: PrologError) -> str:
    """One line describing a thrown ball (error(Formal, Context) shown as Formal, Context)."""
    try:
        return term_text(exc.term).replace("\n", " ")
    except Exception:  # noqa: BLE001 - never fail while reporting a failure
        return str(exc).replace("\n", " ")


def binding_lines(solution: dict, ops=None) -> list[str]:
    """`X = value` lines for the bound query variables (sharing shown as `X = Y`; a cyclic
    value written finitely, as SWI's toplevel does: `X = f(X)`)."""
    from iras.logic.cyclic import factorize_answers, is_acyclic

    names = {n: v for n, v in solution.items() if not n.startswith("_")}
    groups: dict[int, list[str]] = {}
    targets: dict[int, Var] = {}
    for n, v in names.items():
        t = deref(v)
        if type(t) is Var:
            groups.setdefault(id(t), []).append(n)
            targets[id(t)] = t
    show = {targets[k]: ns[0] for k, ns in groups.items()}
    lines = []
    for ns in groups.values():
        for a, b in itertools.pairwise(ns):
            lines.append(f"{a} = {b}")
    bound = [(n, deref(v)) for n, v in names.items() if type(deref(v)) is not Var]
    if not all(is_acyclic(t) for _, t in bound):
        bound, cycle_names = factorize_answers(bound)
        show.update(cycle_names)
    for n, t in bound:
        lines.append(f"{n} = {term_text(t, show, ops)}")
    return lines


def consult_files(engine, files, out=sys.stderr) -> bool:
    ok = True
    for f in files:
        try:
            engine.consult(str(f))
        except PrologSyntaxError as e:
            errs = getattr(e, "errors", None) or [e]
            for x in errs:
                print(str(x).splitlines()[0], file=out)
            ok = False
        except (PrologError, OSError) as e:
            print(f"Warning: {f}: {e}", file=out)
            ok = False
    return ok


def _consult_request(goal):
    """The files of a `[f1, f2]` or `consult(F)` goal, else None."""
    g = deref(goal)
    items = list_to_python(g) if type(g) is Struct and g.name == "." else None
    if items is None and type(g) is Struct and g.name == "consult" and len(g.args) == 1:
        a = deref(g.args[0])
        items = list_to_python(a) if type(a) is Struct else [a]
    if items is None:
        return None
    files = []
    for x in items:
        x = deref(x)
        if type(x) is not str:
            return None
        p = Path(x)
        if not p.exists() and p.with_suffix(".pl").exists():
            p = p.with_suffix(".pl")
        files.append(p)
    return files


# ---- the toplevel ---------------------------------------------------------------------------

def run_toplevel(engine, stdin=None, stdout=None, interactive: bool | None = None,
                 limits: Limits | None = None) -> int:
    """Read and run goals until end of input or halt; return the exit status."""
    stdin = stdin or sys.stdin
    stdout = stdout or sys.stdout
    if interactive is None:
        interactive = stdin.isatty() and stdout.isatty()
    limits = limits or Limits(None, None, None)
    src = LineSource(stdin, stdout, interactive)
    try:
        while True:
            try:
                text = read_clause_text(src, engine)
            except KeyboardInterrupt:  # Ctrl-C at the prompt: drop the line, prompt again
                stdout.write("\n")
                continue
            if text is None:
                stdout.write("\n")
                return 0
            rc = run_query_text(engine, text, src, stdout, limits)
            if rc is not None:
                return rc
    finally:
        src.save_history()


def run_query_text(engine, text: str, src: LineSource, out,
                   limits: Limits | None = None) -> int | None:
    """Run one toplevel query; return an exit code to stop the session, else None."""
    limits = limits or Limits(None, None, None)
    try:
        goal, varnames = read_goal(engine, text)
    except PrologSyntaxError as e:
        print(f"Warning: syntax error: {str(e).splitlines()[0]}", file=out)
        return None
    g = deref(goal)
    if g == "halt":
        return 0
    if type(g) is Struct and g.name == "halt" and len(g.args) == 1 and type(deref(g.args[0])) is int:
        return deref(g.args[0])
    files = _consult_request(g)
    if files is not None:
        ok = consult_files(engine, files, out)
        print("true." if ok else "false.", file=out)
        return None
    short = " ".join(text.split()).rstrip(".")[:60]
    try:
        gen = solve(engine, goal, varnames, limits.max_inferences, limits.timeout)
        try:
            while True:
                with interruptible(engine):
                    sol = next(gen, None)
                if sol is None:
                    break
                lines = binding_lines(sol, engine_ops(engine))
                if not lines:
                    out.write("true")
                else:
                    out.write(",\n".join(lines))
                if getattr(engine, "last_deterministic", False):
                    # the engine says no choicepoint is left: no point asking for more
                    out.write(".\n\n")
                    return None
                if not ask_more(src, out):
                    out.write(".\n\n")
                    return None
                out.write(";\n" if src.interactive else " ;\n")
            out.write("false.\n\n")
        finally:
            close = getattr(gen, "close", None)
            if close:
                close()
    except KeyboardInterrupt:
        out.write("\n% Execution Aborted\n")
    except PrologError as e:
        if _is_halt(e):
            return _halt_code(e)
        why = limit_text(e.term, limits, engine)
        if why is not None:
            out.write(f"Warning: {short}: {why}\n")
        else:
            out.write(f"Warning: {short} goal raised exception: {error_text(e)}\n")
    except Exception as e:  # noqa: BLE001 - halt/0 from the core machine, or an engine bug
        if _is_halt(e):
            return _halt_code(e)
        out.write(f"Warning: {short} goal raised exception: {type(e).__name__}: {e}\n")
    out.flush()
    return None


def _is_halt(e) -> bool:
    return type(e).__name__ in ("PrologHalt", "Halt")


def _halt_code(e) -> int:
    return int(getattr(e, "code", 0) or 0)


def ask_more(src: LineSource, out) -> bool:
    """After a solution: True for `;`/space (next solution), False to stop."""
    if src.interactive:
        out.write(" ")
        out.flush()
        try:
            import termios
            import tty

            fd = src.stdin.fileno()
            old = termios.tcgetattr(fd)
            try:
                tty.setcbreak(fd)
                ch = os.read(fd, 1).decode(errors="replace")
            finally:
                termios.tcsetattr(fd, termios.TCSADRAIN, old)
            return ch in (";", " ", "n", "\t")
        except (ImportError, OSError, ValueError):
            pass
    try:
        line = src.read("")
    except EOFError:
        return False
    s = line.strip()
    if s in (";", "n"):
        return True
    if s:
        src.push(line)  # not a reply: it is the next query
    return False


def main(argv: list[str] | None = None, options=None, make=None) -> int:
    """`iras repl [limits] [FILE...]`; `options(parser)` adds options, `make(args)` builds the
    engine (default: a plain one)."""
    ap = Parser(prog="iras repl", description="the interactive Prolog toplevel; every goal "
                "runs with a time, inference and memory limit (0 lifts one)")
    ap.add_argument("files", nargs="*", help="Prolog files to consult first")
    if options is not None:
        options(ap)
    add_limit_options(ap)
    args = ap.parse_args(argv)
    limits = limits_from_args(args)
    engine = make(args) if make is not None else new_engine()
    install_toplevel(engine)
    apply_stack_limit(engine, limits)
    consult_files(engine, args.files)
    try:
        return run_toplevel(engine, limits=limits)
    except KeyboardInterrupt:
        print()
        return 0


# ---- iras query ------------------------------------------------------------------------------

def query_main(argv: list[str] | None = None, options=None, make=None) -> int:
    """`iras query [-f FILE]... [--limit N] [limits] GOAL`: print every solution.

    Exit status: 0 with at least one solution, 1 with none, 2 on an error (one line on stderr).
    `options` and `make` as for main().
    """
    ap = Parser(prog="iras query", description="run one goal, print solutions; the goal runs "
                "with a time, inference and memory limit (0 lifts one)")
    ap.add_argument("goal", help="the goal, e.g. 'member(X, [a,b])' (final '.' optional)")
    ap.add_argument("-f", "--file", action="append", default=[], help="consult FILE first")
    ap.add_argument("--limit", type=solutions, default=None, metavar="N",
                    help="print at most N solutions, N >= 1 (default: all; 0 is refused)")
    if options is not None:
        options(ap)
    add_limit_options(ap)
    args = ap.parse_args(argv)
    limits = limits_from_args(args)
    try:
        engine = make(args) if make is not None else new_engine()
        install_toplevel(engine)
        apply_stack_limit(engine, limits)
        for f in args.file:
            engine.consult(f)
        goal, varnames = read_goal(engine, args.goal)
    except PrologSyntaxError as e:
        print(f"iras query: {str(e).splitlines()[0]}", file=sys.stderr)
        return 2
    except (PrologError, OSError) as e:
        print(f"iras query: {e}", file=sys.stderr)
        return 2
    n = 0
    try:
        for sol in solve(engine, goal, varnames, limits.max_inferences, limits.timeout):
            lines = binding_lines(sol, engine_ops(engine))
            print(", ".join(lines) if lines else "true", flush=True)
            n += 1
            if args.limit is not None and n >= args.limit:
                break
    except PrologError as e:
        why = limit_text(e.term, limits, engine)
        print(f"iras query: {why or 'goal raised exception: ' + error_text(e)}",
              file=sys.stderr)
        return 2
    except Exception as e:  # noqa: BLE001 - one line, never a traceback
        if _is_halt(e):
            return _halt_code(e)
        print(f"iras query: {type(e).__name__}: {e}", file=sys.stderr)
        return 2
    return 0 if n else 1


if __name__ == "__main__":
    sys.exit(main())
