"""`python -m bench.repl_reader`: the toplevel reader on a long piped clause (repl_pipe_8000).

One goal written over N lines (`X = [` then one list element per line, then `0], length(X,
Len).`) is read the way `iras repl` reads piped input (LineSource + read_clause_text), then
parsed once (read_goal). The table gives the wall time and the tracemalloc peak per input
character, beside the same figure for Lark's own lexer on the same text (the grammar
prolog.lark that the reader's tokenizer is built from).
"""

from __future__ import annotations

import argparse
import io
import sys
import time
import tracemalloc


def pipe_text(lines: int) -> str:
    """The piped input: one clause of `lines` + 2 lines."""
    body = "".join(f"{i},\n" for i in range(lines))
    return f"X = [\n{body}0], length(X, Len).\n"


def read_piped(engine, text: str):
    """Read one clause from `text` as the toplevel does and parse it: the goal term."""
    from iras.logic.repl import LineSource, read_clause_text, read_goal

    out = io.StringIO()
    src = LineSource(io.StringIO(text), out, interactive=False)
    clause = read_clause_text(src, engine)
    return read_goal(engine, clause)[0]


def lark_lex(text: str) -> int:
    """Lex `text` with Lark (the basic lexer of prolog.lark); the number of tokens."""
    from lark import Lark

    from iras.logic.reader_lex import GRAMMAR_PATH

    lark = _LARK.get("lark")
    if lark is None:
        lark = _LARK["lark"] = Lark(GRAMMAR_PATH.read_text(), parser="lalr", lexer="basic")
    return len(list(lark.lex(text)))


_LARK: dict = {}


def peak_per_char(fn, text: str) -> float:
    tracemalloc.start()
    try:
        fn(text)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    return peak / len(text)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench.repl_reader", description=__doc__)
    ap.add_argument("--lines", type=int, default=8000, help="lines of the piped clause")
    args = ap.parse_args(argv)
    from iras.logic import Engine

    engine = Engine()
    text = pipe_text(args.lines)
    t = time.perf_counter()
    goal = read_piped(engine, text)
    seconds = time.perf_counter() - t
    ok = engine.once(goal) is not None
    lark_lex("a.")  # build the Lark parser before measuring
    ours = peak_per_char(lambda s: read_piped(engine, s), text)
    lark = peak_per_char(lark_lex, text)
    print(f"{'measure':<16} {'lines':>6} {'chars':>8} {'seconds':>8} {'B/char':>7} "
          f"{'Lark B/char':>11}")
    print(f"repl_pipe_{args.lines:<6} {args.lines + 2:>6} {len(text):>8} {seconds:>8.3f} "
          f"{ours:>7.0f} {lark:>11.0f}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
