"""The limits `iras query` and `iras repl` run every goal with, and Ctrl-C while one runs.

Each goal has a default time limit, inference limit and memory limit (the engine's
stack_limit flag), so a runaway goal ends with one line naming the limit and how to raise
it. `--timeout 0`, `--max-inferences 0` and `--stack-limit 0` lift a limit; a negative or
NaN value is refused before any work (one line, exit status 2).

What the data is:
  Limits   # the three limits of one session (None: no limit)
"""

from __future__ import annotations

import argparse
import contextlib
import math
import re
import signal
import threading
from dataclasses import dataclass

from iras.logic.terms import Struct, deref

DEFAULT_TIMEOUT = 60.0              # seconds a goal may run (SWI has none; ours protects the host)
DEFAULT_MAX_INFERENCES = 100_000_000  # ~2-3 minutes of this engine: the time limit comes first
DEFAULT_STACK_LIMIT = 1 << 30       # bytes, as SWI-Prolog's default stack_limit
_SIZE = re.compile(r"(\d+)\s*([kmgt]?)b?\Z", re.IGNORECASE)


@dataclass(frozen=True)
class Limits:
    """The limits of every goal of a session; None means no limit."""

    timeout: float | None = DEFAULT_TIMEOUT
    max_inferences: int | None = DEFAULT_MAX_INFERENCES
    stack_limit: int | None = DEFAULT_STACK_LIMIT


class Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line (no usage block) with exit status 2."""

    def error(self, message: str):  # type: ignore[override]
        self.exit(2, f"{self.prog}: {message} (see '{self.prog} --help')\n")


def seconds(text: str) -> float | None:
    """--timeout: seconds >= 0; 0 (or inf) means no limit; NaN and negatives are refused."""
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected seconds, got {text!r}") from None
    if math.isnan(v) or v < 0:
        raise argparse.ArgumentTypeError(f"seconds must be 0 (no limit) or more, got {text!r}")
    return None if v == 0 or math.isinf(v) else v


def count(text: str) -> int | None:
    """--max-inferences: an integer >= 0; 0 means no limit."""
    try:
        v = int(text.replace("_", ""))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
    if v < 0:
        raise argparse.ArgumentTypeError(f"must be 0 (no limit) or more, got {v}")
    return v or None


def size(text: str) -> int | None:
    """--stack-limit: bytes, with an optional K/M/G/T suffix (1024s); 0 means no limit."""
    m = _SIZE.match(text.strip())
    if m is None:
        raise argparse.ArgumentTypeError(f"expected bytes such as 1073741824 or 1G, got {text!r}")
    v = int(m.group(1)) << (10 * " kmgt".index(m.group(2).lower() or " "))
    return v or None


def solutions(text: str) -> int:
    """--limit: the number of solutions to print, at least 1 (leave it out for all)."""
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
    if v < 1:
        raise argparse.ArgumentTypeError(
            f"must be at least 1, got {v} (leave --limit out to print every solution)")
    return v


def add_limit_options(ap: argparse.ArgumentParser) -> None:
    """Add --timeout, --max-inferences and --stack-limit (with their defaults) to `ap`."""
    ap.add_argument("--timeout", type=seconds, default=DEFAULT_TIMEOUT, metavar="S",
                    help=f"seconds each goal may run (default {DEFAULT_TIMEOUT:g}; 0: no limit; "
                         "negative or nan: refused)")
    ap.add_argument("--max-inferences", type=count, default=DEFAULT_MAX_INFERENCES,
                    metavar="N", help=f"inferences each goal may make (default "
                    f"{DEFAULT_MAX_INFERENCES:,}; 0: no limit)")
    ap.add_argument("--stack-limit", type=size, default=DEFAULT_STACK_LIMIT, metavar="BYTES",
                    help="memory each goal may take, e.g. 512M or 2G (default 1G; 0: no limit);"
                         " sets the stack_limit flag")


def limits_from_args(args: argparse.Namespace) -> Limits:
    return Limits(args.timeout, args.max_inferences, args.stack_limit)


def apply_stack_limit(engine, limits: Limits) -> None:
    """Set the engine's stack_limit flag (0 lifts it); set_prolog_flag can change it later."""
    m = getattr(engine, "m", None)
    if m is not None and "stack_limit" in m.flags:
        m.flags["stack_limit"] = limits.stack_limit or 0


def limit_text(ball, limits: Limits, engine=None) -> str | None:
    """The one line for a goal stopped by a limit, naming it and how to raise it, or None."""
    t = deref(ball)
    if type(t) is not Struct or t.name != "error" or len(t.args) != 2:
        return None
    formal = deref(t.args[0])
    if type(formal) is not Struct or formal.name != "resource_error" or len(formal.args) != 1:
        return None
    what = deref(formal.args[0])
    if what == "time_limit":
        return (f"time limit of {limits.timeout:g} s reached (raise it with --timeout "
                "SECONDS, 0 for none)")
    if what == "inferences":
        return (f"inference limit of {limits.max_inferences:,} reached (raise it with "
                "--max-inferences N, 0 for none)")
    if what == "memory":
        m = getattr(engine, "m", None)
        now = m.flags.get("stack_limit") if m is not None else limits.stack_limit
        return (f"memory limit (stack_limit {now:,} bytes) reached (raise it with "
                "--stack-limit BYTES or set_prolog_flag(stack_limit, Bytes), 0 for none)")
    return None


@contextlib.contextmanager
def interruptible(engine):
    """Run a goal so that Ctrl-C stops it at the engine's next limit check (KeyboardInterrupt
    raised inside the solve loop, never half-way through the engine's bookkeeping); a second
    Ctrl-C before that check interrupts at once."""
    m = getattr(engine, "m", None)
    if m is None or threading.current_thread() is not threading.main_thread():
        yield
        return

    def first(signum, frame):
        m.interrupted = True
        signal.signal(signal.SIGINT, signal.default_int_handler)

    try:
        old = signal.signal(signal.SIGINT, first)
    except ValueError:  # not the main thread of the interpreter
        yield
        return
    try:
        yield
        if m.interrupted:  # the goal ended before the check: report the Ctrl-C all the same
            raise KeyboardInterrupt
    finally:
        m.interrupted = False
        signal.signal(signal.SIGINT, old)
