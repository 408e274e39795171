"""Build the frozen records of iras.dsl.model from a parsed .rules file (a Lark Transformer).

Every entry's text is read with the engine's reader at its true line and column, and all the
terms of one action share one variable namespace: a variable named `Grasp` in the Rule and in
the Template is the same Var. Term syntax errors are collected (all of them) and raised
together as one RuleSyntaxError; structural problems that the checker reports (a precondition
that is not goal/5, an identifier that is not a variable) are kept on the records.
"""

from __future__ import annotations

from dataclasses import dataclass

from lark import Transformer, v_args

from iras.dsl.errors import Problem
from iras.dsl.model import Action, Compute, Precondition, RuleTest, Span, UncertaintyCheck
from iras.logic.errors import PrologSyntaxError
from iras.logic.reader import Reader
from iras.logic.terms import Struct, Term, Var, deref, list_to_python


@dataclass(frozen=True)
class Raw:
    """The text of one entry and where it is."""

    text: str
    span: Span
    start: int     # offset in the file


@dataclass
class Section:
    kind: str
    header: str
    entries: list
    span: Span
    outputs: list | None = None
    call: Raw | None = None


def _span(path: str, meta) -> Span:
    return Span(path, meta.line, meta.column, meta.end_line, meta.end_column)


def _tok_span(path: str, tok) -> Span:
    return Span(path, tok.line, tok.column, tok.end_line or tok.line,
                tok.end_column or tok.column)


class ActionReader:
    """Read the entries of one action into terms sharing one varnames dict."""

    def __init__(self, builder: Builder):
        self.b = builder
        self.varnames: dict[str, Var] = {}
        self.var_uses: dict[str, list[Span]] = {}

    def read(self, raw: Raw) -> Term | None:
        """Return the term of `raw`, or None after recording its syntax error."""
        item = self.b.read_item(raw)
        if item is None:
            return None
        mapping: dict[int, Var] = {}
        for name, v in item.varnames.items():
            shared = self.varnames.get(name)
            if shared is None:
                shared = self.varnames[name] = Var()
            mapping[id(v)] = shared
        for name, n in _occurrences(item.term, item.varnames).items():
            spans = self.var_uses.setdefault(name, [])
            spans.extend(self.b.locate_all(raw, name, n))
        return _substitute(item.term, mapping)


def _occurrences(term: Term, varnames: dict) -> dict[str, int]:
    names = {id(v): k for k, v in varnames.items()}
    counts: dict[str, int] = {}
    stack = [term]
    while stack:
        t = deref(stack.pop())
        if type(t) is Var:
            n = names.get(id(t))
            if n is not None:
                counts[n] = counts.get(n, 0) + 1
        elif type(t) is Struct:
            stack.extend(t.args)
    return counts


def _substitute(term: Term, mapping: dict[int, Var]) -> Term:
    """Rebuild `term` with variables replaced through `mapping` (iterative)."""
    out: list = []
    work: list = [(0, term)]
    while work:
        state, x = work.pop()
        if state == 0:
            x = deref(x)
            if type(x) is Struct:
                work.append((1, x))
                for a in reversed(x.args):
                    work.append((0, a))
            elif type(x) is Var:
                out.append(mapping.get(id(x), x))
            else:
                out.append(x)
        else:
            n = len(x.args)
            args = tuple(out[-n:])
            del out[-n:]
            out.append(Struct(x.name, args))
    return out[0]


def uncertainty_parts(t: Term) -> tuple[Term, Term] | None:
    """Return (Kind, Args) when `t` reads as uncertainty-check(Kind, Args)."""
    t = deref(t)
    if type(t) is Struct and t.name == "-" and len(t.args) == 2 \
            and deref(t.args[0]) == "uncertainty":
        c = deref(t.args[1])
        if type(c) is Struct and c.name == "check" and len(c.args) == 2:
            return c.args[0], c.args[1]
    return None


class Builder(Transformer):
    """Turn the tree of one file into Actions, clauses and tests."""

    def __init__(self, text: str, path: str):
        super().__init__(visit_tokens=False)
        self.text = text
        self.path = path
        self.lines = text.splitlines()
        self.problems: list[Problem] = []       # syntax errors inside terms
        self.reader = Reader()

    # -- helpers -----------------------------------------------------------------------------
    def source_line(self, line: int) -> str | None:
        return self.lines[line - 1] if 0 < line <= len(self.lines) else None

    def read_item(self, raw: Raw):
        s = raw.span
        padded = "\n" * (s.line - 1) + " " * (s.column - 1) + raw.text
        try:
            return self.reader.read_item(padded, self.path)
        except PrologSyntaxError as e:
            line = e.line or s.line
            col = e.column or s.column
            self.problems.append(Problem("error", f"in a term: {e.message}", self.path, line,
                                         col, self.source_line(line)))
            return None
        except Exception as e:  # the reader failed otherwise: still a located report
            self.problems.append(Problem("error", f"in a term: cannot read it ({e})", self.path,
                                         s.line, s.column, self.source_line(s.line)))
            return None

    def locate_all(self, raw: Raw, name: str, n: int) -> list[Span]:
        """Return the spans of the first `n` occurrences of word `name` in the entry."""
        import re

        out = []
        for m in re.finditer(r"(?<![A-Za-z0-9_'])" + re.escape(name) + r"(?![A-Za-z0-9_])",
                             raw.text):
            out.append(self.span_at(raw.start + m.start(), len(name)))
            if len(out) == n:
                break
        while len(out) < n:
            out.append(raw.span)
        return out

    def span_at(self, offset: int, length: int = 1) -> Span:
        line = self.text.count("\n", 0, offset) + 1
        col = offset - (self.text.rfind("\n", 0, offset) + 1) + 1
        return Span(self.path, line, col, line, col + length)

    # -- leaves ------------------------------------------------------------------------------
    @v_args(meta=True)
    def entry(self, meta, children):
        return Raw(self.text[meta.start_pos:meta.end_pos], _span(self.path, meta),
                   meta.start_pos)

    def entries(self, children):
        return [c for c in children if isinstance(c, Raw)]

    @v_args(meta=True)
    def clause(self, meta, children):
        raw = Raw(self.text[meta.start_pos:meta.end_pos], _span(self.path, meta),
                  meta.start_pos)
        item = self.read_item(raw)
        return None if item is None else ("clause", item.term, raw.span, item)

    def start(self, children):
        return [c for c in children if c is not None]

    def prolog(self, children):
        return ("prolog", [c for c in children if isinstance(c, tuple)])

    def outputs(self, children):
        return [c for c in children if isinstance(c, Raw)]

    # -- sections ----------------------------------------------------------------------------
    def _section(self, kind, meta, children) -> Section:
        header = next((str(c) for c in children if hasattr(c, "type")), kind)
        entries: list = []
        for c in children:
            if isinstance(c, Raw):
                entries.append(c)
            elif isinstance(c, list):
                entries.extend(c)
        return Section(kind, header.rstrip(":").strip(), entries, _span(self.path, meta))

    def _mk(kind):
        @v_args(meta=True)
        def cb(self, meta, children):
            return self._section(kind, meta, children)
        return cb

    satisfy = _mk("satisfy")
    identifiers = _mk("identifiers")
    constraints = _mk("constraints")
    action_id = _mk("action_id")
    action_name = _mk("action_name")
    preconditions = _mk("preconditions")
    add_list = _mk("add")
    delete_list = _mk("delete")
    execution = _mk("execution")

    @v_args(meta=True)
    def compute(self, meta, children):
        label = str(children[0]).rstrip().rstrip(":").strip()
        outs = next(c for c in children if isinstance(c, list))
        call = [c for c in children if isinstance(c, Raw)][-1]
        return Section("compute", label, [], _span(self.path, meta), outs, call)

    def rule(self, children):
        return [c for c in children if isinstance(c, Section)]

    def template(self, children):
        return [c for c in children if isinstance(c, Section)]

    @v_args(meta=True)
    def action(self, meta, children):
        sections = children[0] + children[1]
        return ("action", self.build_action(sections, _span(self.path, meta)))

    # -- the action record -------------------------------------------------------------------
    def build_action(self, sections: list[Section], span: Span) -> Action | None:
        r = ActionReader(self)
        by = {s.kind: s for s in sections if s.kind != "compute"}
        spans: dict = {}
        n_before = len(self.problems)

        def one(kind):
            s = by.get(kind)
            if s is None or not s.entries:
                return None
            spans[(kind,)] = s.entries[0].span
            return r.read(s.entries[0])

        def many(kind):
            out = []
            s = by.get(kind)
            for i, e in enumerate(s.entries if s else []):
                t = r.read(e)
                if t is not None:
                    spans[(kind, len(out))] = e.span
                    out.append(t)
            return out

        satisfies = one("satisfy")
        idents = many("identifiers")
        computations = []
        for s in sections:
            if s.kind != "compute":
                continue
            outs = [r.read(o) for o in s.outputs]
            goal = r.read(s.call)
            if goal is None or any(o is None for o in outs):
                continue
            computations.append(Compute(s.header, goal, tuple(outs), s.call.span))
            spans[("compute_outputs", len(computations) - 1)] = [o.span for o in s.outputs]
        geometric = many("constraints")
        if "constraints" in by:
            spans["geometric_keys"] = [k for k in spans if k[0] == "constraints"]
        action_id = one("action_id")
        action_term = one("action_name")
        pre_s = by.get("preconditions")
        preconds, checks, bad = [], [], []
        for e in (pre_s.entries if pre_s else []):
            t = r.read(e)
            if t is None:
                continue
            t = deref(t)
            uc = uncertainty_parts(t)
            if type(t) is Struct and t.name == "goal" and len(t.args) == 5:
                lists = [list_to_python(a) for a in t.args[2:]]
                if any(x is None for x in lists):
                    bad.append((t, e.span, "the conditions, geometric and kinematic constraints "
                                "of goal/5 must be lists"))
                    continue
                preconds.append(Precondition(t.args[0], t.args[1], tuple(lists[0]),
                                             tuple(lists[1]), tuple(lists[2]), e.span))
            elif uc is not None:
                args = list_to_python(uc[1])
                if args is None:
                    bad.append((t, e.span, "the arguments of uncertainty-check must be a list"))
                    continue
                checks.append(UncertaintyCheck(uc[0], tuple(args), e.span))
            else:
                bad.append((t, e.span, "a precondition must be goal(G, ActionId, Conditions, "
                            "GeometricConstraints, KinematicConstraints) or "
                            "uncertainty-check(Kind, Args)"))
        add = many("add")
        delete = many("delete")
        execution = many("execution")
        if len(self.problems) > n_before or satisfies is None or action_term is None:
            return None
        # rename the keys of the geometric spans to the record's vocabulary
        for k in list(spans):
            if k[0] == "constraints":
                spans[("geometric", k[1])] = spans.pop(k)
            elif k[0] == "identifiers":
                spans[("identifier", k[1])] = spans.pop(k)
        spans.pop("geometric_keys", None)
        for old, new in (("satisfy", "satisfies"), ("action_name", "action_term")):
            if (old,) in spans:
                spans[(new,)] = spans.pop((old,))
        name_t = deref(action_term)
        name = name_t.name if type(name_t) is Struct else str(name_t)
        return Action(
            name=name, satisfies=satisfies, identifiers=tuple(idents),
            computations=tuple(computations), geometric_constraints=tuple(geometric),
            action_id=action_id, action_term=action_term, preconditions=tuple(preconds),
            uncertainty_checks=tuple(checks), add_list=tuple(add), delete_list=tuple(delete),
            execution=tuple(execution),
            varnames=dict(r.varnames), span=span, spans=spans, bad_preconditions=tuple(bad),
            var_uses={k: tuple(v) for k, v in r.var_uses.items()})


def split_clauses(items: list) -> tuple[list, list]:
    """Split ('clause', term, span, item) tuples into (clauses, tests)."""
    clauses, tests = [], []
    for _, term, span, _item in items:
        t = deref(term)
        if type(t) is Struct and t.name == ":-" and len(t.args) == 2:
            head = deref(t.args[0])
            if type(head) is Struct and head.name == "test" and len(head.args) in (1, 2):
                tests.append(RuleTest(_test_name(deref(head.args[0])), t.args[1], span,
                                      _options(head)))
                continue
        elif type(t) is Struct and t.name == "test" and len(t.args) in (1, 2):
            tests.append(RuleTest(_test_name(deref(t.args[0])), "true", span, _options(t)))
            continue
        clauses.append((term, span))
    return clauses, tests


def _options(head: Struct) -> tuple:
    if len(head.args) < 2:
        return ()
    opts = list_to_python(head.args[1])
    return tuple(opts) if opts is not None else (head.args[1],)


def _test_name(t: Term) -> str:
    if type(t) is str:
        return t
    if type(t) is Struct:
        from iras.dsl.show import show

        return show(t)
    return str(t)
