"""Re-clamping a clamped part after a jam: the rules' re-clamping action.

A jammed insertion can turn the clamped part between the jaws or tip it about the line between
them (pressing on it off its centre; the parallel jaws hold that rotation by friction alone),
which vision from above hardly sees: realistic seed 44 on 209f678, the block measured 1.5 mm
along the jaws and 0.9 deg turned after a jam, ended 4.3 deg off its fixtured pose. After a
jam, once the gripper is empty, the execution planner (iras.execution.sensing) asks the engine
for an action whose add list establishes squared(Part, Fixture) from fixtured(Part, Fixture,
...) (rules/reclamp.rules: open the moving jaw, close it again, which drops the part onto the
seat and squares it against the fixed jaw), runs the primitives its Template's execution:
section names, and then measures the part. No action is named here.
"""

from __future__ import annotations


def reclamp(ep, part: str, fixture: str, why: str) -> bool:
    """Run the rule set's re-clamping action on `part` in `fixture` (the gripper empty); return
    True when its primitives ran. `why`: the occasion (for the log and the report)."""
    from iras.execution import steps as S
    from iras.execution.actions import calls_of
    from iras.execution.templates import NoTemplate, bindings, instantiate
    from iras.logic.terms import Struct, Var

    with ep._planning():
        try:
            inst = instantiate(ep.engine, Struct("squared", (part, fixture)),
                               (Struct("fixtured", (part, fixture, Var(), Var(), Var())),),
                               source="re-clamping")
        except NoTemplate as exc:
            ep.log(f"[reclamp] {part} in {fixture} {why}: no re-clamping action ({exc})")
            ep.result.reclamps.append({"part": part, "fixture": fixture, "why": why,
                                       "action": None, "ok": False})
            return False
        values = bindings(ep.engine, inst)
        calls = calls_of(inst.execution)
    out = ep.monitor.run(S.Primitives(part, {"fixture": fixture}, execution=calls,
                                      bindings=values))
    rec = {"part": part, "fixture": fixture, "why": why, "action": inst.name, "ok": out.ok}
    if not out.ok:
        rec["failure"] = f"{out.failure.kind}: {out.failure.reason}"
    ep.result.reclamps.append(rec)
    ep.log(f"[reclamp] {part} in {fixture} {why}: {inst.name} "
           + ("ok" if out.ok else f"FAILED ({out.failure.kind}: {out.failure.reason})"))
    return out.ok
