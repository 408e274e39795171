"""Command-line arguments checked before any work: argparse `type=` functions and the parser.

Every refusal is one line naming the option, and exit status 2 (argparse's own convention):
`iras batch: argument --seeds: at most 10000 seeds in one batch (1-1000000000000 has 1000000000000)`.
The checks that need the file system (an --out folder created and probed for writing) run after
the whole command line parsed, so a later bad option leaves nothing behind.

What the data is:
  SeedList = list[int]     # sorted, distinct, each in 0..MAX_SEED
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import tempfile
from pathlib import Path

MAX_SEED = 2**32 - 1          # numpy's and pybullet's seeds are 32-bit
MAX_SEEDS = 10_000            # one batch; a larger experiment is several batches into one --out
MAX_RANGE_PARTS = 1_000       # comma-separated pieces of a --seeds spec


class Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line (no usage block) with exit status 2."""

    def error(self, message: str):  # type: ignore[override]
        self.exit(2, f"{self.prog}: {message} (see '{self.prog} --help')\n")


def refuse(parser: argparse.ArgumentParser, option: str, message: str):
    """Stop with one line naming `option` (rc 2), as argparse does for a bad value."""
    parser.error(f"argument {option}: {message}")


def cores() -> int:
    """Return the number of CPUs this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def _int(text: str, what: str) -> int:
    try:
        return int(text.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None


def seed(text: str) -> int:
    """A seed: an integer 0..MAX_SEED."""
    n = _int(text, "a non-negative integer seed")
    if not 0 <= n <= MAX_SEED:
        raise argparse.ArgumentTypeError(f"a seed is an integer 0..{MAX_SEED}, got {n}")
    return n


def seeds(text: str) -> list[int]:
    """A seed list: '1-100', '5' or '1-10,20,30-32' (at most MAX_SEEDS seeds, each a seed)."""
    pieces = [p.strip() for p in text.split(",") if p.strip()]
    if not pieces:
        raise argparse.ArgumentTypeError("no seeds given (expected A-B, N, or a comma list)")
    if len(pieces) > MAX_RANGE_PARTS:
        raise argparse.ArgumentTypeError(f"at most {MAX_RANGE_PARTS} comma-separated pieces")
    ranges: list[tuple[int, int]] = []
    for piece in pieces:
        lo_text, dash, hi_text = piece.partition("-")
        if not lo_text.strip() and dash:     # "-3": a negative number, not a range
            raise argparse.ArgumentTypeError(f"seeds are non-negative, got {piece!r}")
        lo = seed(lo_text)
        hi = seed(hi_text) if dash else lo
        if hi < lo:
            raise argparse.ArgumentTypeError(f"empty range {piece!r} (A-B needs A <= B)")
        ranges.append((lo, hi))
    total = sum(hi - lo + 1 for lo, hi in ranges)      # counted before anything is built
    if total > MAX_SEEDS:
        raise argparse.ArgumentTypeError(
            f"at most {MAX_SEEDS} seeds in one batch ({text} has {total})")
    out: set[int] = set()
    for lo, hi in ranges:
        out.update(range(lo, hi + 1))
    return sorted(out)


def workers(text: str) -> int:
    """A worker count: 1..the CPUs this machine has."""
    n = _int(text, "a whole number of workers")
    limit = cores()
    if not 1 <= n <= limit:
        raise argparse.ArgumentTypeError(f"workers must be 1..{limit} (the CPUs here), got {n}")
    return n


def positive_float(text: str) -> float:
    """A finite number > 0."""
    try:
        x = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(x) or x <= 0:
        raise argparse.ArgumentTypeError(f"expected a finite number > 0, got {text!r}")
    return x


def positive_int(text: str) -> int:
    """An integer >= 1."""
    n = _int(text, "a whole number")
    if n < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 1, got {n}")
    return n


def rules_dir(text: str) -> Path:
    """A folder of .rules files (a rule set)."""
    from iras.dsl.loader import rule_files

    p = Path(text).expanduser()
    if not p.is_dir():
        raise argparse.ArgumentTypeError(
            f"{text}: {'is not a folder' if p.exists() else 'no such folder'}")
    if not rule_files(p):
        raise argparse.ArgumentTypeError(f"{text}: no .rules files in this folder")
    return p.resolve()


def fault(text: str) -> str:
    """A fault: a name of the kb's [faults] table, or KIND:PART with PART a kb part."""
    from iras.errors import IrasError
    from iras.kb.faults import resolve_fault

    try:
        return resolve_fault(text).name
    except IrasError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def goal(text: str) -> str:
    """A goal name of kb/goals.pl."""
    from iras.errors import IrasError
    from iras.kb.faults import goal_names

    try:
        known = goal_names()
    except (IrasError, OSError, UnicodeDecodeError) as exc:
        raise argparse.ArgumentTypeError(f"cannot read the kb's goals: {exc}") from None
    if text not in known:
        raise argparse.ArgumentTypeError(
            f"unknown goal {text!r} (kb/goals.pl defines: {', '.join(known) or 'none'})")
    return text


def out_folder(parser: argparse.ArgumentParser, option: str, path: Path) -> Path:
    """Create `path` (with parents) and prove a file can be written there, or refuse."""
    if path.exists() and not path.is_dir():
        refuse(parser, option, f"{path} is a file, not a folder")
    try:
        path.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=path, prefix=".probe-", delete=True):
            pass
    except OSError as exc:
        why = exc.strerror or type(exc).__name__
        refuse(parser, option, f"{path}: cannot write there ({why})")
    return path


def out_file_problem(path: Path) -> str | None:
    """Return why the output file `path` cannot be written (None: it can)."""
    if path.is_dir():
        return f"{path} is a folder, not a file"
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        return f"{path}: no folder {folder} to write it in"
    try:
        with tempfile.NamedTemporaryFile(dir=folder, prefix=".probe-", delete=True):
            pass
    except OSError as exc:
        return f"{path}: cannot write there ({exc.strerror or type(exc).__name__})"
    return None


def out_file(parser: argparse.ArgumentParser, option: str, path: Path) -> Path:
    """Refuse an output file that cannot be written (a folder, a missing or read-only folder)."""
    why = out_file_problem(path)
    if why:
        refuse(parser, option, why)
    return path


def print_error(prog: str, message: str) -> int:
    """Print `prog: message` on stderr and return the refusal status 2."""
    print(f"{prog}: {message}", file=sys.stderr)
    return 2


def kb_dir(text: str) -> Path:
    """A kb folder (one with parts.toml)."""
    p = Path(text).expanduser()
    if not p.is_dir():
        raise argparse.ArgumentTypeError(
            f"{text}: {'is not a folder' if p.exists() else 'no such folder'}")
    if not (p / "parts.toml").is_file():
        raise argparse.ArgumentTypeError(f"{text}: not a kb folder (no parts.toml)")
    return p.resolve()


def use_kb_first(ap: argparse.ArgumentParser, argv: list[str]) -> None:
    """Apply --kb DIR before the other options are checked (faults, goals and parts are the
    kb's): the whole process then reads that kb (iras.kb.use_root)."""
    from iras.kb import use_root

    pre = argparse.ArgumentParser(add_help=False)
    pre.add_argument("--kb", default=None)
    known, _ = pre.parse_known_args(argv)
    if known.kb is None:
        use_root(None)
        return
    try:
        use_root(kb_dir(known.kb))
    except argparse.ArgumentTypeError as exc:
        refuse(ap, "--kb", str(exc))


def touching_option(ap: argparse.ArgumentParser) -> None:
    """Add --touching: throws dropped near one point, so the parts often rest touching."""
    ap.add_argument("--touching", action="store_true",
                    help="throw the parts from near one point: they often come to rest "
                         "touching or a few mm apart (iras.cell.throw)")


def sensing_level(text: str) -> str:
    """A level name of kb/sensing.toml (the --kb folder's when given)."""
    from iras.errors import KbError
    from iras.kb import sensing

    try:
        known = sensing.names()
    except KbError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None
    if text not in known:
        raise argparse.ArgumentTypeError(f"unknown sensing level '{text}' (known: "
                                         f"{', '.join(known)})")
    return text


def sensing_option(ap: argparse.ArgumentParser) -> None:
    """Add --sensing LEVEL: the sensors' errors (kb/sensing.toml; default: its `default`)."""
    ap.add_argument("--sensing", type=sensing_level, default=None, metavar="LEVEL",
                    help="the sensors' errors: a level of kb/sensing.toml (ideal, realistic, "
                         "moderate, noisy; default: the file's `default`, shipped as realistic)")


def planner_option(ap: argparse.ArgumentParser) -> None:
    """Add --planner NAME: the arm's joint-space planner (iras.motion.plan.PLANNERS)."""
    from iras.motion.plan import PLANNERS

    ap.add_argument("--planner", choices=PLANNERS, default=PLANNERS[0],
                    help="the planner of motions whose straight path is not free: rrtconnect "
                         "(ours, seeded per motion: the same seed plans the same path), prm or "
                         "ompl_rrtconnect (OMPL's, not reproducible); default rrtconnect")


def uncertainty_option(ap: argparse.ArgumentParser) -> None:
    """Add --uncertainty on|off: act on a failed uncertainty check (Sec. VIII step 5)."""
    ap.add_argument("--uncertainty", choices=("on", "off"), default="on",
                    help="on: a failed uncertainty check calls its remedy before the action "
                         "(a closer look, two grasps, a fine-motion search); off: checks are "
                         "only reported (default on)")


def run_options(ap: argparse.ArgumentParser) -> None:
    """Add the options that choose what a demo runs with: --rules, --goal, --kb."""
    ap.add_argument("--rules", type=rules_dir, default=None, metavar="DIR",
                    help="plan with the rule set in DIR (default: rules/)")
    ap.add_argument("--goal", type=goal, default=None, metavar="NAME",
                    help="the goal of kb/goals.pl to assemble (default: kb/cell.toml [demo] goal)")
    ap.add_argument("--kb", type=kb_dir, default=None, metavar="DIR",
                    help="the kb folder (default: the package's kb/)")
