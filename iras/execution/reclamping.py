"""Re-clamping a clamped part that a jam turned: the rules' re-clamping action.

A jammed insertion can turn the clamped part between the jaws (realistic seed 44 on 209f678:
the block 4.3 deg off its fixtured pose after three jams). When the execution planner measures
the clamped part again after a jam (iras.execution.sensing) and finds it turned beyond
RECLAMP_TURN_DEG, or moved across the jaws beyond RECLAMP_ACROSS, it asks the engine for an
action whose add list establishes squared(Part, Fixture) from fixtured(Part, Fixture, ...)
(rules/reclamp.rules: open the moving jaw, close it again, which squares the part on the seat
against the fixed jaw), runs the primitives its Template's execution: section names, and
measures the part again. No action is named here.
"""

from __future__ import annotations

RECLAMP_TURN_DEG = 1.0    # deg: a clamped part measured turned beyond this is re-clamped ...
RECLAMP_ACROSS = 0.001    # m: ... or moved across the jaws beyond this (vision in place: under
                          # 0.3 deg and 0.3 mm of error at realistic, README)


def needs_reclamp(turn_deg: float, across: float) -> bool:
    """True when a clamped part measured after a jam is out of square enough to re-clamp."""
    return turn_deg > RECLAMP_TURN_DEG or across > RECLAMP_ACROSS


def reclamp(ep, part: str, fixture: str, seen: str) -> bool:
    """Run the rule set's re-clamping action on `part` in `fixture` (the gripper empty); return
    True when its primitives ran. `seen`: what the measurement found (for the log and report)."""
    from iras.execution import steps as S
    from iras.execution.actions import calls_of
    from iras.execution.separating import bindings
    from iras.execution.templates import NoTemplate, instantiate
    from iras.logic.terms import Struct, Var

    with ep._planning():
        try:
            inst = instantiate(ep.engine, Struct("squared", (part, fixture)),
                               (Struct("fixtured", (part, fixture, Var(), Var(), Var())),),
                               source="re-clamping")
        except NoTemplate as exc:
            ep.log(f"[reclamp] {part} in {fixture} {seen}: no re-clamping action ({exc})")
            ep.result.reclamps.append({"part": part, "fixture": fixture, "seen": seen,
                                       "action": None, "ok": False})
            return False
        values = bindings(ep.engine, inst)
        calls = calls_of(inst.execution)
    out = ep.monitor.run(S.Primitives(part, {"fixture": fixture}, execution=calls,
                                      bindings=values))
    rec = {"part": part, "fixture": fixture, "seen": seen, "action": inst.name, "ok": out.ok}
    if not out.ok:
        rec["failure"] = f"{out.failure.kind}: {out.failure.reason}"
    ep.result.reclamps.append(rec)
    ep.log(f"[reclamp] {part} in {fixture} {seen}: {inst.name} "
           + ("ok" if out.ok else f"FAILED ({out.failure.kind}: {out.failure.reason})"))
    return out.ok
