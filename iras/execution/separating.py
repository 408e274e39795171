"""Separating touching parts: the push that the rules' separating action carries out.

When vision reports a part touching another (its blob could not be split with confidence), the
execution planner locates the other parts, asks the engine for an action whose add list
establishes apart(Part, Other) from located(Part, P), located(Other, Q) (rules/separate.rules:
the Rule's push_plan/7 computes the push from the LOCATED poses, iras.geometry.push), runs the
primitives its Template's execution: section names over the values its variables took, and
measures the gap between the parts with vision afterwards. At most MAX_PUSHES pushes per part;
the limit, when hit, is logged and reported. No action is named here.

The `push` primitive's guarded motion is iras.execution.pushing.
"""

from __future__ import annotations

import numpy as np

MAX_PUSHES = 3             # separating pushes per part before the planner goes on without
APART_GAP = 0.010          # m: parts whose located outlines are this far apart are apart


def _by_kind(values: dict, kind: str):
    return next((v.value for v in values.values() if v.kind == kind), None)


def separate(ep, a, found):
    """Push `a.part` away from the nearest other part until vision sees them apart (at most
    MAX_PUSHES); return the Located of a.part to go on with."""
    from iras.execution import steps as S
    from iras.execution.actions import calls_of
    from iras.execution.templates import NoTemplate, bindings, instantiate
    from iras.geometry.push import located_gap
    from iras.logic.terms import Blob, Struct

    part = a.part
    others = sorted({x.part for x in ep.plan.actions.values()} - {part})
    for k in range(1, MAX_PUSHES + 1):
        seen = {}
        for other in others:
            if ep.world.belief(other).state not in ("unknown", "on_table"):
                continue
            ep.result.sensing_requests += 1
            out = ep.monitor.run(S.Locate(other))
            if out.ok:
                seen[other] = out.observations["located"]
        if not seen:
            ep.log(f"[separate] {part} touches a part vision cannot locate: going on")
            return found
        P = np.asarray(found.world_from_object, dtype=float)
        gaps = {o: located_gap(ep.kb, part, P, o, np.asarray(L.world_from_object, dtype=float))
                for o, L in seen.items()}
        other = min(gaps, key=lambda o: (gaps[o], o))
        Q = np.asarray(seen[other].world_from_object, dtype=float)
        _update_other(ep, other, seen[other])
        with ep._planning():
            try:
                inst = instantiate(ep.engine, Struct("apart", (part, other)),
                                   (Struct("located", (part, Blob(P))),
                                    Struct("located", (other, Blob(Q)))),
                                   source="separation")
            except NoTemplate as exc:
                ep.log(f"[separate] {part} touches {other}: no separating action ({exc}); "
                       "the pickup's gripper width will confirm the estimate")
                return found
            values = bindings(ep.engine, inst)
            calls = calls_of(inst.execution)
        start, d, dist = (_by_kind(values, k_) for k_ in ("point", "vector", "distance"))
        if start is None or d is None or dist is None:
            ep.log(f"[separate] {inst.name}: its rule computes no push (a start point, a "
                   "direction and a distance)")
            return found
        ep._clear_arm()
        ep._arm_home = False
        out = ep.monitor.run(S.Primitives(part, {}, execution=calls, bindings=values))
        rec = {"part": part, "other": other, "action": inst.name, "push": k,
               "start": [round(float(x), 4) for x in start],
               "direction": [round(float(x), 4) for x in d],
               "distance_mm": round(1000 * float(dist), 1),
               "gap_before_mm": round(1000 * gaps[other], 1), "gap_mm": None, "apart": False}
        ep.result.separations.append(rec)
        ep.log(f"[separate] {inst.name}: push {part} away from {other} from "
               f"({start[0]:.3f}, {start[1]:.3f}) along ({d[0]:.2f}, "
               f"{d[1]:.2f}) for {1000 * float(dist):.0f} mm: "
               + ("ok" if out.ok else f"FAILED ({out.failure.kind}: {out.failure.reason})"))
        if not out.ok:
            # a blocked or unreachable push: look again and choose again (within the limit)
            rec["failure"] = f"{out.failure.kind}: {out.failure.reason}"
            found = _relocate(ep, part, found)
            if not found.touching:
                return found
            continue
        found = out.observations.get("located") or _relocate(ep, part, found)
        ep.result.sensing_requests += 1
        again = ep.monitor.run(S.Locate(other))
        if not again.ok:
            rec["failure"] = f"{other} not located after the push"
            return found
        Q2 = np.asarray(again.observations["located"].world_from_object, dtype=float)
        _update_other(ep, other, again.observations["located"])
        g = located_gap(ep.kb, part, np.asarray(found.world_from_object, dtype=float), other, Q2)
        rec["gap_mm"] = round(1000 * g, 1)
        rec["apart"] = bool(g >= APART_GAP and not found.touching)
        ep.log(f"[separate] after the push vision measures {1000 * g:.1f} mm between {part} "
               f"and {other}" + ("" if not found.touching else f" ({part} still flagged "
                                 "touching)"))
        if rec["apart"]:
            return found
    ep.log(f"[separate] push limit: {MAX_PUSHES} pushes and {part} is not apart; going on "
           "(the pickup's gripper width will confirm the estimate)")
    ep.result.separation_limit.append(part)
    return found


def _relocate(ep, part: str, found):
    from iras.execution import steps as S

    ep.result.sensing_requests += 1
    out = ep.monitor.run(S.Locate(part))
    return out.observations["located"] if out.ok else found


def _update_other(ep, other: str, located) -> None:
    """Keep what the planner believes of a part it has located before: its new pose."""
    if ep.world.belief(other).state != "on_table":
        return
    pose = np.asarray(located.world_from_object, dtype=float)
    for x in ep.plan.actions.values():
        if x.part == other and x.does == "_do_sense" and x.pos in ep.values:
            ep.values[x.pos] = pose
            ep.world.located(other, pose, located.stable_class, bool(located.touching),
                             bound=getattr(located, "position_bound", 0.0))
