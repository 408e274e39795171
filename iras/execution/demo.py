"""`iras demo`: throw the parts and let the robot assemble them (Appendix, Fig. 3).

The integrated system: the task plan comes from the plan cache (planned once for the goal,
independent of where the parts land); the execution planner then senses, applies kinematic
constraints, regrasps and schedules, interleaved with execution through the execution monitor.
Only the scoring module reads the simulator's truth, after the run, to say whether it worked.
The goal (kb/cell.toml [demo]), the rule set (--rules DIR) and a fault (kb/cell.toml [faults])
are checked before the parts are thrown; the report records what it was made with (provenance).
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path
from typing import Any

from iras import cliargs
from iras.execution import resume
from iras.planning.reuse import cached, planned_here, task_plan


def run_demo(seed: int, out_dir: Path | str | None = None, quiet: bool = False,
             fault: str | None = None, pictures: bool = True, gui: bool = False,
             log=None, rules: Path | str | None = None,
             goal: str | None = None, kb: Path | str | None = None,
             touching: bool = False, obstacles: int = 0,
             sensing: str | None = None, uncertainty: str = "on",
             planner: str = "rrtconnect") -> dict[str, Any]:
    """Run one demo; return the report (also written to out_dir/report.json). `kb`: the kb
    folder this process reads from now on (iras.kb.use_root; None keeps the current one).
    `obstacles`: that many seeded random obstacles on the table (iras.cell.obstacles).
    `sensing`: the sensors' error level (kb/sensing.toml; None: its default). `planner`: the
    arm's joint-space planner (iras.motion.plan.PLANNERS)."""
    if kb is not None:
        from iras.kb import use_root

        use_root(kb)
    from iras.kb.faults import demo_goal

    wall0 = time.perf_counter()
    out = Path(out_dir) if out_dir is not None else None
    goal = goal or demo_goal()
    faults = make_faults(fault, seed) if fault else None      # a bad fault: before any work
    run_settings = resume.settings(goal, rules, fault, pictures and out is not None,
                                   obstacles=obstacles, touching=touching,
                                   uncertainty=uncertainty, planner=planner, sensing=sensing)
    from iras.kb import sensing as sensing_kb

    sensors = sensing_kb.level(sensing)
    lines: list[str] = []

    def say(line: str) -> None:
        lines.append(line)
        if log is not None:
            log(line)
        elif not quiet:
            print(line, flush=True)

    from iras.cell import Cell, scoring
    from iras.execution.monitor import Monitor
    from iras.execution.planner import ExecutionPlanner
    from iras.kb import get_kb

    kb = get_kb()
    planned_before = planned_here(goal)    # an earlier run in this process planned it
    c0 = time.process_time()
    t0 = time.perf_counter()
    plan = _task_plan(goal, rules)
    plan_lookup_cpu = time.process_time() - c0
    plan_lookup_wall = time.perf_counter() - t0
    planned = planned_here(goal) and not planned_before
    how = ("from the plan cache" if not planned else
           "planned (not in the plan cache yet; cached now)" if cached(goal) else
           "planned (not in the plan cache yet; the cache cannot be written: not cached)")
    say(f"[plan] task plan for {goal}: {len(plan.actions)} actions "
        f"({', '.join(a.name for a in plan.actions)}), {how} in "
        f"{plan_lookup_wall * 1000:.1f} ms"
        + (f" (rules: {run_settings['rules']})" if rules is not None else ""))
    report: dict[str, Any] = {"seed": seed, "success": False, "fault": fault, "goal": goal,
                              "rules": run_settings["rules"],
                              "rules_digest": plan.rules_digest,
                              "task_plan": "planned" if planned else "cache",
                              "provenance": resume.provenance(run_settings)}
    with Cell(kb, gui=gui, parts=plan_parts(plan, kb)) as cell:
        from iras.cell import noise

        noise.install(cell, sensors, seed)    # the sensors' errors this run (none when ideal)
        if obstacles:
            from iras.cell.obstacles import random_obstacles

            cell.set_obstacles(random_obstacles(kb, seed, obstacles))
        thrown = cell.throw(seed, touching=touching)
        say(f"[cell] seed {seed}: parts thrown and settled"
            + (f" after {thrown.attempts} throw(s)" if hasattr(thrown, "attempts") else ""))
        recorder = None
        if pictures and out is not None:
            from iras.cell.pictures import Recorder

            recorder = Recorder(cell, out / "snapshots")
            recorder.snap("thrown")
        injector = None
        if faults is not None:
            injector = faults.install(cell)
            say(f"[fault] injecting: {', '.join(type(f).__name__ + '(' + f.part + ')' for f in injector.faults)}")
        locator = _locator(kb, sensors, say)
        monitor = Monitor(cell, locator)
        # the execution planner evaluates the constraints of the same rule set
        ep = ExecutionPlanner(plan, monitor, kb, log=say,
                              rules=Path(rules) if rules is not None else None)
        from iras.execution.uncertain import tracker_of

        tracker_of(ep).act = uncertainty == "on"     # Sec. VIII step 5 remedies
        # joint-space motions go around what the execution planner has sensed (iras.motion)
        from iras.motion.arm import ArmPlanner, sensed_from_world

        seen: list = []                       # obstacle shapes vision reports
        cell.planner = ArmPlanner(kb, lambda: sensed_from_world(ep.world, lambda: seen),
                                  seed=seed, log=say, planner=planner)
        survey(monitor, locator, seen, say)
        result = ep.run()
        score = scoring.score(cell)
        if recorder is not None and out is not None:
            recorder.snap("final")
            recorder.write_gif(out / "run.gif")
        verdict = "SUCCESS" if score.success else "FAILURE"
        say(f"[score] {verdict}: " + ("; ".join(score.reasons) if score.reasons else
                                      f"{goal}: the parts are mated and fixtured"))
        failure = None
        if not score.success:
            failure = result.failure or ("scored: " + "; ".join(score.reasons))
        report.update({
            "success": bool(score.success),
            "actions": result.executed,
            "primitives": list(monitor.primitives),
            "sensing_requests": result.sensing_requests,
            "regrasps": dict(result.regrasps),
            "replans": result.replans,
            "planning_seconds": plan_lookup_wall + result.planning_seconds,
            "planning_cpu_seconds": plan_lookup_cpu + result.planning_cpu_seconds,
            "execution_seconds": result.execution_seconds,
            "wall_seconds": time.perf_counter() - wall0,
            "failure": failure,
            "executor_ok": result.ok,
            "touching": result.touching,
            # the throw as the simulator left it (truth: the report only, never the planner)
            "throw": {"touching": bool(getattr(thrown, "touching", False)),
                      "gap_mm": _mm(getattr(thrown, "gap", math.nan))},
            "separations": result.separations,
            "separation_limit": result.separation_limit,
            "reclamps": result.reclamps,                # holders re-clamped after a jam
            "uncertainty": [r.as_json() for r in result.uncertainty],   # Sec. VI checks
            "uncertainty_mode": uncertainty,
            "remedies": [r.as_json() for r in result.remedies],    # Sec. VIII step 5
            "score": {"inserted": score.inserted, "clamped": score.clamped,
                      "axis_offset_mm": _mm(score.axis_offset),
                      "depth_error_mm": _mm(score.depth_error),
                      "fixtured_along_jaws_mm": _mm(scoring.fixture_offset_along_jaws(cell)),
                      "notes": list(score.reasons),
                      "mates": [m.as_json() for m in score.mates]},
            "fault_fired": [type(f).__name__ for f in injector.fired] if injector else None,
            "motion": cell.planner.summary(),
            "obstacles": {"placed": [o.name for o in (*kb.obstacles, *cell.extra_obstacles)],
                          "seen": [o.name for o in seen],
                          "seen_boxes": [{"centre": [round(float(v), 4) for v in o.T[:3, 3]],
                                          "size": [round(2 * float(h), 4) for h in o.half]}
                                         for o in seen],
                          "contacts": scoring.obstacle_contacts(cell)},
            "log": lines,
        })
    if out is not None:
        resume.write_json_atomic(out / "report.json", report)    # complete or absent, never half
    return report


def plan_parts(plan, kb) -> tuple[str, ...]:
    """Return the kb parts the task plan's initial state names (the parts the cell throws)."""
    from iras.planning.pterm import PStruct

    found: set[str] = set()

    def walk(t) -> None:
        if isinstance(t, str) and t in kb.parts:
            found.add(t)
        elif isinstance(t, PStruct):
            for a in t.args:
                walk(a)

    for t in plan.init:
        walk(t)
    return tuple(sorted(found))


def _task_plan(goal: str, rules: Path | str | None):
    """Return the task plan of `goal`, planned with the rule folder `rules` (None: rules/)."""
    return task_plan(goal, rules=Path(rules) if rules is not None else None)


def make_faults(name: str, seed: int):
    """Return the fault injector for `iras demo --fault NAME` (seeded: which way, how far).

    NAME is an entry of kb/cell.toml [faults] or KIND:PART (iras.kb.faults). nudge: the part is
    pushed 3-5 cm and turned after it was located (the paper's "part moved"); slip: its grasp
    slips after the lift (a dropped part). Raises a KbError for an unknown fault or part.
    """
    import numpy as np

    from iras.execution.faults import FaultInjector, Nudge, Slip
    from iras.kb.faults import resolve_fault

    spec = resolve_fault(name)
    rng = np.random.default_rng(10_000 + seed)
    part = spec.part
    f: Nudge | Slip
    if spec.kind == "nudge":
        d = rng.uniform(0.03, 0.05)
        ang = rng.uniform(0, 2 * np.pi)
        f = Nudge(part, dx=float(d * np.cos(ang)), dy=float(d * np.sin(ang)),
                  dyaw_deg=float(rng.uniform(-40, 40)))
    else:
        f = Slip(part)
    return FaultInjector([f])


SURVEY_VIEWS = 2          # gripper-camera views of each obstacle
SURVEY_MOVES = 6          # camera moves tried for them at most


def survey(monitor, locator, seen: list, say) -> None:
    """Look at the table with the arm at home; put the obstacles vision reports into `seen`
    (first as overhead visual hulls, then each narrowed by a look from the gripper camera)."""
    import numpy as np

    from iras.vision.obstacles import (
        find_obstacles,
        outline_in_view,
        refine,
        survey_spots,
        table_roi,
    )

    monitor.go_home()
    over, grip = locator.cals["overhead"], locator.cals["gripper"]
    found = find_obstacles(monitor.overhead_image(), over, locator.kb,
                           table_roi(over, locator.kb))
    seen[:] = [o.shape for o in found]
    nadir = over.to_plane_z(np.array([[over.size[0] / 2, over.size[1] / 2]]),
                            locator.kb.table.height)[0, :2]
    for k, ob in enumerate(found):
        # look at it from beyond and from either side (iras.vision.obstacles.survey_spots)
        views, moves = [], 0
        for x, y, height in survey_spots(ob.centre, nadir):
            if len(views) == SURVEY_VIEWS or moves == SURVEY_MOVES:
                break
            if monitor.move_camera_above(x, y, height=height).ok:
                moves += 1
                wfc = monitor.gripper_camera_pose()
                o = outline_in_view(ob, monitor.gripper_image(), grip, wfc, locator.kb,
                                    locator.self_mask)
                if o is not None:
                    views.append((o, grip, wfc))
        found[k] = refine(ob, over, views, locator.kb)
        seen[k] = found[k].shape
    if found:
        monitor.go_home()
        say(f"[vision] {len(found)} unknown object(s) on the table, kept clear of as obstacles: "
            + "; ".join(f"{o.name} at ({o.shape.T[0, 3]:.3f}, {o.shape.T[1, 3]:.3f}), "
                        f"{2000 * o.shape.half[0]:.0f} x {2000 * o.shape.half[1]:.0f} x "
                        f"{2000 * o.shape.half[2]:.0f} mm"
                        + ("" if o.refined else " (one view)") for o in found))


def obstacle_count(text: str) -> int:
    """--obstacles N: 0..the most random obstacles the cell places."""
    import argparse

    from iras.cell.obstacles import MAX_OBSTACLES

    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if not 0 <= n <= MAX_OBSTACLES:
        raise argparse.ArgumentTypeError(f"expected 0..{MAX_OBSTACLES}, got {n}")
    return n


def _locator(kb, sensors, say):
    """Return the vision locator for the cameras at this sensing level (calibrated at it)."""
    from iras.vision.locator import VisionLocator

    if sensors.ideal:
        return VisionLocator(kb)
    from iras.vision.calibrate import level_calibration, level_footprints

    path = level_calibration(kb, sensors)
    say(f"[sense] sensing level {sensors.name}: cameras calibrated at it ({path.name}), "
        f"overhead footprints trained at it")
    return VisionLocator(kb, path, sensors=sensors, footprints=level_footprints(kb, sensors, path))


def _mm(x: float) -> float | None:
    return None if math.isnan(x) else round(1000 * x, 3)


def main(argv: list[str]) -> int:
    ap = cliargs.Parser(prog="iras demo", description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=cliargs.seed, default=1,
                    help=f"the throw's seed, 0..{cliargs.MAX_SEED} (default 1)")
    ap.add_argument("--out", type=Path, default=Path("out/demo"),
                    help="folder for report.json and the pictures (created; default out/demo)")
    ap.add_argument("--gui", action="store_true", help="show the PyBullet GUI (needs a display)")
    ap.add_argument("--fault", type=cliargs.fault, default=None,
                    help="inject a fault: a name of kb/cell.toml [faults], or KIND:PART "
                         "(KIND: nudge or slip; PART: a kb part)")
    cliargs.touching_option(ap)
    cliargs.uncertainty_option(ap)
    cliargs.run_options(ap)
    cliargs.sensing_option(ap)
    cliargs.planner_option(ap)
    ap.add_argument("--no-pictures", action="store_true")
    ap.add_argument("--obstacles", type=obstacle_count, default=0, metavar="N",
                    help="place N seeded random obstacles on the table (default 0)")
    cliargs.use_kb_first(ap, argv)
    args = ap.parse_args(argv)
    cliargs.out_folder(ap, "--out", args.out)
    rep = run_demo(args.seed, args.out, fault=args.fault, pictures=not args.no_pictures,
                   gui=args.gui, rules=args.rules, goal=args.goal, kb=args.kb,
                   touching=args.touching, obstacles=args.obstacles, sensing=args.sensing,
                   uncertainty=args.uncertainty, planner=args.planner)
    print(f"report: {args.out / 'report.json'}  (wall {rep['wall_seconds']:.1f} s, planning "
          f"CPU {1000 * rep['planning_cpu_seconds']:.0f} ms, regrasps {rep['regrasps']}, "
          f"replans {rep['replans']})", file=sys.stderr)
    return 0 if rep["success"] else 1
