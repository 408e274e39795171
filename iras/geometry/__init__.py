"""Geometry and kinematics of the cell: transforms, the Sec. V fixture solver, PUMA 762 FK/IK,
grasps, stable placements, reachability with collisions, and the grasp-placement graph G*.

Pure numpy/scipy (+ python-fcl); iras.geometry.predicates bridges it to the logic engine.
"""
