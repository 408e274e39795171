"""Golden files: a clause file read and written back with writeq; a file of syntax errors."""

from __future__ import annotations

import re
from pathlib import Path

from iras.logic.ops import OpTable
from iras.logic.reader import Reader
from iras.logic.terms import Struct
from iras.logic.writer import term_to_text

GOLDEN = Path(__file__).resolve().parent / "golden"


def _op_directive(ops: OpTable, t) -> None:
    if type(t) is Struct and t.name == ":-" and len(t.args) == 1:
        d = t.args[0]
        if type(d) is Struct and d.name == "op" and len(d.args) == 3:
            ops.add(*d.args)


def test_clauses_golden():
    ops = OpTable()
    reader = Reader(ops=ops)
    lines = []
    for item in reader.read_clauses((GOLDEN / "clauses.pl").read_text(), "clauses.pl"):
        _op_directive(ops, item.term)
        text = term_to_text(item.term, quoted=True, ops=ops, var_names=item.varnames)
        span = f"{item.line}:{item.column}-{item.end_line}:{item.end_column}"
        lines.append(f"{span} {re.sub(r'_G[0-9]+', '_G', text)}")
        # the written text reads back as a term that is written the same way (a fixpoint)
        again, names = Reader(ops=ops).read_term(text + " .")
        assert term_to_text(again, quoted=True, ops=ops, var_names=names) == \
            re.sub(r"_G([0-9]+)", r"_G\1", text)
    expected = (GOLDEN / "clauses.writeq").read_text().splitlines()
    assert lines == expected


def test_errors_golden():
    errors: list = []
    text = (GOLDEN / "errors.pl").read_text()
    items = list(Reader().read_clauses(text, "errors.pl", errors=errors))
    out = [term_to_text(i.term, quoted=True) for i in items] + [e.located() for e in errors]
    assert "\n".join(out) + "\n" == (GOLDEN / "errors.expected").read_text()
