"""Collision-free arm motion: the robot's links from its URDF, a scene of what is sensed, planners.

Nothing here imports pybullet: state validity is python-fcl over the generated URDF's collision
shapes (iras.motion.robot), the table, the fixtures, the kb's obstacles and every sensed part
grown by a margin, and the held part against the arm (iras.motion.scene); iras.motion.plan plans
with a seeded RRT-Connect of its own (deterministic) or OMPL's PRM, and iras.motion.timing
time-parameterises the result.
"""
