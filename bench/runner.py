"""Run the benchmark programs on the iras engine (and on SWI-Prolog when `swipl` is on PATH)."""

from __future__ import annotations

import hashlib
import math
import re
import shutil
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path

PROGRAMS_DIR = Path(__file__).resolve().parent / "programs"
VANROY = ["boyer", "browse", "chat_parser", "crypt", "derive", "fast_mu", "flatten", "meta_qsort",
          "mu", "nand", "nreverse", "poly_10", "prover", "qsort", "queens_8", "query", "reducer",
          "sendmore", "serialise", "simple_analyzer", "tak", "unify", "zebra"]
EXTRA = ["nrev30", "count", "deep"]
ORDER = VANROY + EXTRA

# The program's answer as text: the same goal on both systems, hashed in Python.
ANSWER_GOAL = ("bench_answer(A), copy_term(A, B), numbervars(B, 0, _), "
               "format(atom(T), '~q', [B])")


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


def bench_digest(text: str) -> str | None:
    """The expected answer digest declared by `bench_digest('...').` (None when absent)."""
    m = re.search(r"^bench_digest\('([0-9a-f]+)'\)\.", text, re.MULTILINE)
    return m.group(1) if m else None


def digest_of(answer_text: str) -> str:
    return hashlib.sha256(answer_text.encode("utf-8")).hexdigest()[:16]


def answer_error(path: Path, answer_text: str | None) -> str | None:
    """None when the answer matches the file's digest, else the reason."""
    want = bench_digest(path.read_text())
    if want is None:
        return None
    if answer_text is None:
        return "no answer"
    got = digest_of(answer_text)
    return None if got == want else f"wrong answer (digest {got}, expected {want})"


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
        t0 = time.process_time()
        sol = e.once(f"bench({size})", timeout=timeout)
        dt = time.process_time() - t0
        i1 = inference_count(e)
        answer = None
        if bench_digest(path.read_text()) is not None:
            a = e.once(ANSWER_GOAL, timeout=timeout)
            answer = None if a is None else str(a["T"])
    except Exception as exc:  # noqa: BLE001 - a failed benchmark is a row with a reason
        return Result(name, size, None, None, f"{type(exc).__name__}: {exc}")
    if sol is None:
        return Result(name, size, i1 - i0, dt, "bench goal failed")
    return Result(name, size, i1 - i0, dt, answer_error(path, answer))


SWI_GOAL = (
    "consult('{path}'), statistics(inferences, I0), statistics(cputime, S0), "
    "(bench({size}) -> true ; true), statistics(cputime, S1), statistics(inferences, I1), "
    "I is I1 - I0, S is S1 - S0, "
    "(catch(({answer}), _, fail) -> true ; T = none), format('~w~n~d ~6f~n', [T, I, S])"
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
    goal = SWI_GOAL.format(path=str(path).replace("'", "\\'"), size=size, answer=ANSWER_GOAL)
    try:
        out = subprocess.run([exe, "-q", "-g", goal, "-t", "halt"], capture_output=True,
                             text=True, timeout=timeout, check=False)
        *answer, last = out.stdout.rstrip("\n").split("\n")
        inf, secs = last.split()
        return Result(name, size, int(inf), float(secs), answer_error(path, "\n".join(answer)))
    except (subprocess.SubprocessError, ValueError, OSError) as exc:
        return Result(name, size, None, None, f"swipl: {exc}")


def _fmt_int(v):
    return f"{v:,}" if v is not None else "-"


def _fmt_float(v, spec=".3f"):
    return format(v, spec) if v is not None else "-"


def table_rows(results: list[tuple[Result, Result | None]]) -> tuple[list[str], list[list[str]]]:
    with_swi = any(s is not None for _, s in results)
    head = ["program", "N", "inferences", "seconds", "LIPS", "answer"]
    if with_swi:
        head += ["SWI seconds", "SWI LIPS", "SWI answer", "ratio"]
    rows = []
    for r, s in results:
        lips = r.lips
        row = [r.program, str(r.size), _fmt_int(r.inferences), _fmt_float(r.seconds),
               _fmt_int(int(lips)) if lips else "-", r.error or "ok"]
        if with_swi:
            ratio = ratio_of(r, s)
            row += [_fmt_float(s.seconds if s else None),
                    _fmt_int(int(s.lips)) if s and s.lips else "-",
                    (s.error or "ok") if s else "-",
                    f"{ratio:.1f}x" if ratio else "-"]
        rows.append(row)
    return head, rows


def ratio_of(r: Result, s: Result | None) -> float | None:
    """iras seconds over SWI seconds (None when either is missing)."""
    return (r.seconds / s.seconds) if (s and s.seconds and r.seconds) else None


@dataclass(frozen=True)
class Summary:
    """The van Roy set's geometric-mean and worst ratio, and nrev30's LIPS."""

    programs: int
    geo_mean: float | None
    worst: tuple[str, float] | None
    nrev30_lips: float | None


def summary_of(results: list[tuple[Result, Result | None]]) -> Summary:
    ratios = [(r.program, ratio_of(r, s)) for r, s in results if r.program in VANROY]
    ratios = [(n, x) for n, x in ratios if x]
    geo = math.exp(sum(math.log(x) for _, x in ratios) / len(ratios)) if ratios else None
    worst = max(ratios, key=lambda nx: nx[1]) if ratios else None
    nrev = next((r.lips for r, _ in results if r.program == "nrev30" and r.error is None), None)
    return Summary(len(ratios), geo, worst, nrev)


def format_summary(sm: Summary) -> str:
    parts = []
    if sm.geo_mean is not None:
        parts.append(f"geometric mean ratio over {sm.programs} van Roy programs: {sm.geo_mean:.1f}x"
                     f" (worst {sm.worst[0]} {sm.worst[1]:.1f}x)")
    if sm.nrev30_lips is not None:
        parts.append(f"nrev30: {int(sm.nrev30_lips):,} LIPS")
    return "\n".join(parts)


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
