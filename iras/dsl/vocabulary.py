"""The predicate vocabulary the shipped rules use, declared for the checker and the planner.

What the data is:
  Key = tuple[str, int]                # (name, arity)
  FOREIGN        the foreign (Python) predicates the rules call, registered by
                 iras.geometry.predicates.register_geometry(engine); declared here so that
                 `iras check` knows them even when the geometry module is not importable
  CONSTRAINTS    the constraint predicates of Sec. IV: geometric ones are posted to the
                 constraint network at task-planning time, kinematic ones at execution time
  PRIMITIVES     the motion primitives of the Templates' execution sections, with the kinds of
                 the variables they take (implemented by iras.execution.primitives)
  STATE          the fluents of the cell's world state (what preconditions ask for and add and
                 delete lists change); the initial state of a task is made of these
"""

from __future__ import annotations

Key = tuple[str, int]

FOREIGN: dict[Key, str] = {
    ("fixture_pose", 5): "fixture_pose(Object, Fixture, Pairs, PTm, FTm): the placement pose in "
                         "the fixture and the clamped pose (Sec. V); Pairs as [[F, O], ...]",
    ("fixture_grasps", 3): "fixture_grasps(Object, Fixture, Grasps): grasps usable to fixture",
    ("mate_grasps", 3): "mate_grasps(Object, Mate, Grasps): grasps usable for the mating",
    ("grasps", 2): "grasps(Object, Grasps): the object's quantised grasp set",
    ("stable_class", 2): "stable_class(Object, Class): nondeterministic over the classes",
    ("member", 2): "member(X, List): X is one of List (the geometric constraint of Sec. IV)",
    ("in_pose_class", 2): "in_pose_class(Pos, Class): Pos is in the stable pose class Class",
    ("same_pose", 2): "same_pose(Pos1, Pos2): two poses codesignate",
    ("reachable", 3): "reachable(Grasp, Pos, Approach): the arm reaches the grasp and its "
                      "approach (a fixture's name, a distance or `default`) (kinematic)",
    ("reach_cost", 4): "reach_cost(Grasp, Pos, Approach, Cost): the wrist's joint excursion "
                       "there (the execution planner's cost rule, rules/cell.rules)",
    ("mate_reachable", 4): "mate_reachable(Grasp, FixPos, MateTm, Approach): the arm can "
                           "carry out the mating (kinematic; MateTm a pose or a mate's name)",
    ("push_plan", 7): "push_plan(Object, Pos, Other, OtherPos, Start, Dir, Dist): the push "
                      "that moves Object away from Other (rules/separate.rules)",
}

GEOMETRIC: frozenset[Key] = frozenset({("member", 2), ("in_pose_class", 2), ("same_pose", 2)})
KINEMATIC: frozenset[Key] = frozenset({("reachable", 3), ("mate_reachable", 4)})

STATE: dict[Key, str] = {
    ("holding", 3): "holding(Object, Grasp, Location): the gripper holds Object with Grasp; "
                    "Location is the pose it was taken from",
    ("gripper", 1): "gripper(open | closed)",
    ("available", 2): "available(Fixture, yes | no)",
    ("fixtured", 5): "fixtured(Object, Fixture, ContactFacePairs, Pos, FPos)",
    ("located", 2): "located(Object, Pos): a sensory request has found Object at Pos",
    ("on_table", 2): "on_table(Object, Pos): Object rests on the table at Pos",
    ("at", 2): "at(Object, Pos): Object is at Pos (anywhere in the cell)",
    ("assembled", 8): "assembled(Name, gripper_held_object(O1), fixtured_object(O2), "
                      "mate_faces(F), mate_transform(T), mate_vector(V), fixture(X), "
                      "contact_face_pairs(P)): the goal of Sec. VII",
}

# predicates the REPL and rule tests see (iras.dsl.session): facts about actions
ACTION_FACTS: dict[Key, str] = {
    ("action", 2): "action(Name, ActionTerm)",
    ("satisfies", 2): "satisfies(Name, Goal): the goal the action's Rule satisfies",
    ("adds", 2): "adds(Name, Term): an entry of the add list",
    ("deletes", 2): "deletes(Name, Term): an entry of the delete list",
    ("precondition", 2): "precondition(Name, Conditions)",
    ("precondition", 5): "precondition(Name, GoalId, Conditions, Geometric, Kinematic)",
    ("uncertainty_check", 3): "uncertainty_check(Name, Kind, Args)",
    ("computes", 4): "computes(Name, Label, Outputs, Call)",
    ("identifiers", 2): "identifiers(Name, Vars)",
    ("geometric_constraint", 2): "geometric_constraint(Name, Constraint): from the Rule",
    ("action_def", 3): "action_def(Name, rule(Goal, Identifiers, Computes, Constraints), "
                       "template(ActionId, ActionTerm, Preconditions, AddList, DeleteList)): "
                       "the whole action as one term, its variables shared",
}

# the kb as Prolog facts (iras.kb.facts), for the checker without loading the kb
KB_FACTS: dict[Key, str] = {
    ("part", 1): "part(Name)",
    ("shape", 2): "shape(Part, Shape)",
    ("face", 4): "face(Part, Face, Normal, Offset)",
    ("stable_pose", 2): "stable_pose(Part, Class)",
    ("stable_pose", 3): "stable_pose(Part, Class, Face)",
    ("stable_classes", 2): "stable_classes(Part, Classes): the part's stable pose classes",
    ("grasp", 3): "grasp(Part, GraspId, Feature)",
    ("fiducial", 3): "fiducial(Part, Face, Vertices)",
    ("fixture", 1): "fixture(Name)",
    ("fixture_face", 4): "fixture_face(Fixture, Face, Normal, Offset)",
    ("approach_point", 2): "approach_point(Thing, Point)",
    ("robot_param", 2): "robot_param(Key, Value)",
    ("gripper", 2): "gripper(Key, Value)",
    ("table_region", 3): "table_region(Name, XRange, YRange)",
    ("table", 2): "table(Key, Value)",
    ("bin", 2): "bin(Name, Props)",
    ("tool", 2): "tool(Name, Kind)",
    ("mate", 4): "mate(Name, Holder, Inserted, Props)",
    ("mate_faces", 2): "mate_faces(Mate, Pairs)",
    ("contact_face_pairs", 3): "contact_face_pairs(Part, Fixture, Pairs)",
    ("camera", 2): "camera(Name, Props)",
    ("goal", 2): "goal(Name, GoalTerm)   (kb/goals.pl)",
    ("initial_state", 2): "initial_state(Name, Facts)   (kb/goals.pl)",
    ("goal_variable", 3): "goal_variable(Name, Var, Meaning)   (kb/goals.pl)",
}


# the motion primitives an `execution:` section may call, each with the kinds of the action
# variables it takes (iras.dsl.argkinds: part, grasp, pose, fixture, vector, transform, point,
# distance; the arity is their number); iras.execution.primitives implements each one
PRIMITIVES: dict[str, tuple[str, ...]] = {
    "open_gripper": ("grasp",), "move_above": ("grasp", "pose"), "descend": ("grasp", "pose"),
    "close_gripper": ("grasp",), "lift": ("grasp",), "transfer": ("grasp", "pose"),
    "transfer_mated": ("grasp", "pose", "transform"), "lower": ("pose",), "release": (),
    "retreat": (), "close_jaws": ("fixture",), "open_jaws": ("fixture",),
    "insert": ("part", "vector"), "search_insert": ("part", "vector"), "look": ("part",),
    "home": (),
    "push": ("point", "vector", "distance"),
}
