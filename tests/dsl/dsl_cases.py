"""Helpers of the DSL tests: a minimal valid action to mutate."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
RULES = ROOT / "rules"

# a small valid action; tests edit one line of it at a time
MINI = """\
Rule:
    to satisfy the goal:
        gripper(open)
    generate unique identifiers for:
        ActionId, G1
Template:
action id:
    ActionId
action name:
    release(Object)
preconditions:
    goal(G1, ActionId, [holding(Object, Grasp, Location)], [], [])
add list:
    gripper(open)
delete list:
    gripper(closed)
    holding(Object, Grasp, Location)
"""
