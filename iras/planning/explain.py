"""Explanations (--why) and pictures (--dot) of a TaskPlan.

--why: which action satisfies each goal (the rationale, causal links) and why each ordering
constraint exists: a causal link, a threat resolution (promotion, demotion, white knight), or
the clamp's availability (a causal link or threat on available(...)).
The picture: the prior_to DAG of the actions (Fig. 14(a)) beside the variable network with its
label sets and its pending arcs (Fig. 14(b)).
"""

from __future__ import annotations

import itertools
import re
import shutil
import subprocess

from iras.planning.errors import PlanningError
from iras.planning.plan import Ordering, TaskPlan
from iras.planning.pterm import PStruct, text


def _label(plan: TaskPlan, aid: str) -> str:
    if aid in ("init", "goal"):
        return {"init": "the initial state", "goal": "the goal"}[aid]
    return f"{aid} {plan.action(aid).text}"


def _resource(cond) -> bool:
    return isinstance(cond, PStruct) and cond.name == "available"


def why(plan: TaskPlan) -> str:
    """Return the rationale and the reason of every ordering, as text."""
    out = [f"Why this plan for {plan.goal}:", "goals and the actions that satisfy them:"]
    for r in plan.rationale:
        out.append(f"  {text(r.condition)}  needed by {_label(plan, r.consumer)}"
                   f"  <- satisfied by {_label(plan, r.producer)}")
    out.append("ordering constraints:")
    links: dict[tuple[str, str], list] = {}
    for r in plan.rationale:
        links.setdefault((r.producer, r.consumer), []).append(r.condition)
    for o in plan.orderings:
        reason = o.reason
        if reason == "causal link":
            conds = links.get((o.before, o.after), [])
            what = ", ".join(text(c) for c in conds) or "a precondition"
            reason = f"causal link: {o.before} gives {what} to {o.after}"
            if any(_resource(c) for c in conds):
                reason += " (the fixture's availability)"
        elif "available(" in reason:
            reason += " (the fixture's availability)"
        out.append(f"  prior_to({o.before}, {o.after}): {reason}")
    if plan.noncodesignations:
        out.append("non-codesignations (separation):")
        for a, b in plan.noncodesignations:
            out.append(f"  {text(a)} \\= {text(b)}")
    return "\n".join(out)


_RESOLVED = re.compile(r"^(promotion|demotion|white knight): (\S+) clobbers (.+) "
                       r"\(link (\S+) -> (\S+)\)$")


def resolution(o: Ordering) -> dict:
    """Return an ordering's reason as fields: kind, and for a threat resolution the clobberer
    and the causal link (producer, condition, consumer) it protects; ids as printed."""
    m = _RESOLVED.match(o.reason)
    if m is not None:
        kind, clobberer, cond, producer, consumer = m.groups()
        return {"kind": kind, "clobberer": clobberer,
                "link": {"producer": producer, "condition": cond, "consumer": consumer}}
    kind = o.reason.split(":", 1)[0] if o.reason else "unknown"
    return {"kind": kind}


def orderings_json(plan: TaskPlan) -> list[dict]:
    """Every direct ordering with its reason as text and as fields (resolution)."""
    return [{"before": o.before, "after": o.after, "reason": o.reason, **resolution(o)}
            for o in plan.orderings]


def _q(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def to_dot(plan: TaskPlan, limit: int = 6) -> str:
    """Return Graphviz text: the action partial order and the variable network."""
    lines = ["digraph taskplan {", "  rankdir=LR;", "  node [fontname=Helvetica];",
             "  subgraph cluster_actions {", f"    label={_q('(a) prior_to: ' + plan.goal)};",
             "    node [shape=box];"]
    for a in plan.actions:
        style = ", style=dashed" if a.sensing else ""
        lines.append(f"    {_q(a.id)} [label={_q(a.id + ': ' + a.text)}{style}];")
    reasons = {(o.before, o.after): o.reason for o in plan.orderings}
    for x, y in plan.prior_to:
        why = reasons.get((x, y))
        tip = f" [tooltip={_q(why)}]" if why else ""
        lines.append(f"    {_q(x)} -> {_q(y)}{tip};")
    lines += ["  }", "  subgraph cluster_variables {",
              f"    label={_q('(b) constraint network')};", "    node [shape=ellipse];"]
    for v in plan.variables:
        lines.append(f"    {_q('v:' + v.name)} [label={_q(v.name + chr(10) + v.label_text(limit))}];")
    for c in plan.arcs:
        vs = [f"v:{n}" for n in c.variables if any(v.name == n for v in plan.variables)]
        for a, b in itertools.pairwise(vs):
            name = c.term.name if isinstance(c.term, PStruct) else text(c.term)
            lines.append(f"    {_q(a)} -> {_q(b)} [dir=none, style=dotted, label={_q(name)}];")
    lines += ["  }", "}"]
    return "\n".join(lines) + "\n"


def write_png(plan: TaskPlan, path: str) -> None:
    """Render the picture with Graphviz `dot`; PlanningError when dot is not on PATH."""
    exe = shutil.which("dot")
    if exe is None:
        raise PlanningError("cannot write PNG: Graphviz 'dot' is not on PATH (use --dot FILE)")
    r = subprocess.run([exe, "-Tpng", "-o", path], input=to_dot(plan).encode(),
                       capture_output=True, timeout=60, check=False)
    if r.returncode != 0:
        raise PlanningError(f"dot failed: {r.stderr.decode(errors='replace').strip()}")
