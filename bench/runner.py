"""Run the benchmark programs on the iras engine (and on SWI-Prolog when `swipl` is on PATH)."""

from __future__ import annotations

import re
import shutil
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path

PROGRAMS_DIR = Path(__file__).resolve().parent / "programs"
ORDER = ["nrev30", "queens8", "zebra", "crypt", "deriv", "tak", "count", "deep"]


@dataclass(frozen=True)
class Result:
    """One benchmark run: inferences and wall seconds (None with a reason when it failed)."""

    program: str
    size: int
    inferences: int | None
    seconds: float | None
    error: str | None = None

    @property
    def lips(self) -> float | None:
        if not self.inferences or not self.seconds:
            return None
        return self.inferences / self.seconds


def program_path(name: str) -> Path:
    return PROGRAMS_DIR / f"{name}.pl"


def bench_sizes(text: str) -> tuple[int, int]:
    """The (full, quick) iteration counts declared by `bench_size(Full, Quick).`."""
    m = re.search(r"^bench_size\((\d+),\s*(\d+)\)\.", text, re.MULTILINE)
    if not m:
        raise ValueError("no bench_size/2 fact")
    return int(m.group(1)), int(m.group(2))


def inference_count(engine) -> int:
    """The engine's inference counter (statistics/2 when present, else the machine's)."""
    try:
        sol = engine.once("statistics(inferences, I)")
        if sol is not None:
            return int(sol["I"])
    except Exception:  # noqa: BLE001 - fall back to the machine attribute
        pass
    m = getattr(engine, "machine", None) or getattr(engine, "m", None)
    for attr in ("inference_count", "inferences"):
        v = getattr(m, attr, None)
        if callable(v):
            return int(v())
        if isinstance(v, int):
            return v
    raise RuntimeError("the engine exposes no inference counter")


def run_iras(name: str, quick: bool = False, timeout: float = 600.0) -> Result:
    """Consult the program on a fresh Engine and time bench(N)."""
    from iras.logic import Engine

    path = program_path(name)
    full, small = bench_sizes(path.read_text())
    size = small if quick else full
    try:
        e = Engine()
        e.consult(str(path))
        i0 = inference_count(e)
        t0 = time.perf_counter()
        sol = e.once(f"bench({size})", timeout=timeout)
        dt = time.perf_counter() - t0
        i1 = inference_count(e)
    except Exception as exc:  # noqa: BLE001 - a failed benchmark is a row with a reason
        return Result(name, size, None, None, f"{type(exc).__name__}: {exc}")
    if sol is None:
        return Result(name, size, i1 - i0, dt, "bench goal failed")
    return Result(name, size, i1 - i0, dt)


SWI_GOAL = (
    "consult('{path}'), statistics(inferences, I0), statistics(cputime, T0), "
    "(bench({size}) -> true ; true), statistics(cputime, T1), statistics(inferences, I1), "
    "I is I1 - I0, T is T1 - T0, format('~d ~6f~n', [I, T])"
)


def swipl_path() -> str | None:
    return shutil.which("swipl")


def run_swi(name: str, quick: bool = False, timeout: float = 600.0) -> Result | None:
    """Time the same program on SWI-Prolog; None when swipl is not installed."""
    exe = swipl_path()
    if exe is None:
        return None
    path = program_path(name)
    full, small = bench_sizes(path.read_text())
    size = small if quick else full
    goal = SWI_GOAL.format(path=str(path).replace("'", "\\'"), size=size)
    try:
        out = subprocess.run([exe, "-q", "-g", goal, "-t", "halt"], capture_output=True,
                             text=True, timeout=timeout, check=False)
        inf, secs = out.stdout.split()[-2:]
        return Result(name, size, int(inf), float(secs))
    except (subprocess.SubprocessError, ValueError, OSError) as exc:
        return Result(name, size, None, None, f"swipl: {exc}")


def _fmt_int(v):
    return f"{v:,}" if v is not None else "-"


def _fmt_float(v, spec=".3f"):
    return format(v, spec) if v is not None else "-"


def table_rows(results: list[tuple[Result, Result | None]]) -> tuple[list[str], list[list[str]]]:
    with_swi = any(s is not None for _, s in results)
    head = ["program", "N", "inferences", "seconds", "LIPS"]
    if with_swi:
        head += ["SWI seconds", "SWI LIPS", "ratio"]
    rows = []
    for r, s in results:
        lips = r.lips
        row = [r.program, str(r.size), _fmt_int(r.inferences), _fmt_float(r.seconds),
               _fmt_int(int(lips)) if lips else (r.error or "-")]
        if with_swi:
            ratio = (r.seconds / s.seconds) if (s and s.seconds and r.seconds) else None
            row += [_fmt_float(s.seconds if s else None),
                    _fmt_int(int(s.lips)) if s and s.lips else "-",
                    f"{ratio:.1f}x" if ratio else "-"]
        rows.append(row)
    return head, rows


def format_table(results, markdown: bool = False) -> str:
    head, rows = table_rows(results)
    if markdown:
        lines = ["| " + " | ".join(head) + " |", "|" + "|".join("---" for _ in head) + "|"]
        lines += ["| " + " | ".join(r) + " |" for r in rows]
        return "\n".join(lines)
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h)
              for i, h in enumerate(head)]
    fmt = "  ".join(f"{{:<{w}}}" if i == 0 else f"{{:>{w}}}" for i, w in enumerate(widths))
    lines = [fmt.format(*head), fmt.format(*("-" * w for w in widths))]
    lines += [fmt.format(*r) for r in rows]
    return "\n".join(lines)
