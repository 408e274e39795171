"""IRAS: integrated robotic assembly system (Tung and Kak), re-created in Python.

The package layout mirrors the paper's pipeline (Fig. 4):
  logic/      the Prolog-style engine (knows nothing of robots)
  dsl/        the .rules language (Fig. 5) and its checker
  kb/         the cell's static knowledge (Sec. II), loaded from the top-level kb/ folder
  geometry/   transforms, fixture solver (Sec. V), PUMA 762 kinematics, grasps, reachability
  planning/   the assembly task planner (Sec. IV, VII)
  execution/  the assembly execution planner, scheduler, regrasp (Sec. VIII)
  cell/       the simulated work cell (PyBullet), execution monitor, scoring (Sec. II, IX)
  vision/     2-D vision (Sec. IX)
"""

__version__ = "0.1.0"
