"""Vision's obstacle boxes against the truth: the prism fit of the overhead outline and gripper
camera views (iras.vision.obstacles.refine) gives each seeded obstacle's height and footprint
within 10 mm, where the overhead visual hull alone was 30-70 mm too tall and 15-30 mm too wide.
The truth (the obstacles the cell placed) is read here, by the test only."""

import numpy as np
import pytest

from iras.kb import load_kb

TOL = 0.010       # m: height and footprint sides


def _truth_sides(ob):
    return sorted((2 * ob.radius,) * 2 if ob.shape == "post" else ob.size)


def _turned(world_from_camera, yaw):
    c, s = np.cos(yaw), np.sin(yaw)
    T = world_from_camera.copy()
    T[:3, :3] = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]) @ T[:3, :3]
    return T


def _survey(cell, kb, loc):
    """The demo's survey with teleported camera moves (iras.vision.rig.CellEyes)."""
    from iras.cell import sensors
    from iras.vision.obstacles import (
        find_obstacles,
        outline_in_view,
        refine,
        survey_spots,
        table_roi,
    )
    from iras.vision.rig import CellEyes, world_from_camera_above

    eyes = CellEyes(cell)
    over, grip = loc.cals["overhead"], loc.cals["gripper"]
    eyes.go_home()
    found = find_obstacles(sensors.overhead_image(cell), over, kb, table_roi(over, kb))
    nadir = over.to_plane_z(np.array([[over.size[0] / 2, over.size[1] / 2]]),
                            kb.table.height)[0, :2]
    out = []
    for ob in found:
        views = []
        for x, y, h in survey_spots(ob.centre, nadir):
            if len(views) == 2:
                break
            if any(eyes.move_camera(_turned(world_from_camera_above(kb, x, y, h), yaw))
                   for yaw in (0.0, np.pi / 2, np.pi, -np.pi / 2)):   # as the monitor tries
                wfc = eyes.gripper_camera_pose()
                o = outline_in_view(ob, eyes.gripper_image(), grip, wfc, kb, loc.self_mask)
                if o is not None:
                    views.append((o, grip, wfc))
        eyes.go_home()
        out.append(refine(ob, over, views, kb))
    return found, out


@pytest.mark.slow
@pytest.mark.parametrize("seed", [1, 2, 4])
def test_obstacle_boxes_are_within_a_centimetre_of_the_truth(seed):
    from iras.cell import Cell, obstacles
    from iras.vision.locator import VisionLocator

    kb = load_kb()
    loc = VisionLocator(kb)
    placed = obstacles.random_obstacles(kb, seed, 3)
    with Cell(kb) as cell:
        cell.set_obstacles(placed)
        cell.throw(seed)
        hulls, fitted = _survey(cell, kb, loc)
    assert len(fitted) == len(placed)
    z0 = kb.table.height
    rows = []
    for ob in placed:
        k = int(np.argmin([np.hypot(f.centre[0] - ob.x, f.centre[1] - ob.y) for f in fitted]))
        f, hull = fitted[k], hulls[k]
        assert f.refined, f"{ob.name}: no gripper view measured it"
        top = f.shape.T[2, 3] + f.shape.half[2] - z0
        sides = sorted(2 * np.array(f.shape.half[:2]))
        rows.append((ob.name, top - ob.height, *(np.array(sides) - _truth_sides(ob))))
        assert abs(top - ob.height) <= TOL, rows[-1]
        assert np.all(np.abs(np.array(sides) - _truth_sides(ob)) <= TOL), rows[-1]
        assert np.hypot(f.shape.T[0, 3] - ob.x, f.shape.T[1, 3] - ob.y) <= TOL / 2
        # the one-view hull it started from was looser (so the fit did the work)
        hull_top = hull.shape.T[2, 3] + hull.shape.half[2] - z0
        assert hull_top - ob.height > 2 * TOL or max(hull.shape.half[:2]) * 2 - \
            max(_truth_sides(ob)) > 2 * TOL


def test_the_camera_centre_comes_from_the_calibration():
    """The overhead camera's centre, from its lines of sight, is where the kb puts the camera."""
    from iras.vision.locator import VisionLocator
    from iras.vision.obstacles import camera_centre

    kb = load_kb()
    c = camera_centre(VisionLocator(kb).cals["overhead"])
    assert np.linalg.norm(c - np.array(kb.cameras["overhead"].params["position"])) < 0.01


def test_survey_spots_look_from_every_side_high_first():
    from iras.vision.obstacles import SURVEY_LOOKS, survey_spots

    spots = survey_spots((1.0, 0.0), (0.85, 0.0))
    assert len(spots) == 4 * len(SURVEY_LOOKS)
    first = np.array(spots[:4])
    assert np.all(first[:, 2] == SURVEY_LOOKS[0][0])
    d = first[:, :2] - [1.0, 0.0]
    assert np.allclose(np.linalg.norm(d, axis=1), SURVEY_LOOKS[0][1])
    assert d[0, 0] > 0 and d[3, 0] < 0          # beyond it first, from the nadir's side last
