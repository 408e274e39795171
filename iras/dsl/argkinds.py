"""What an action's variables are: their kinds (part, grasp, pose, ...) from the rules.

A variable's kind comes from the argument positions it fills: the state fluents, the foreign
predicates and the constraints declare theirs (KINDS, by name/arity; the argument wrappers of
the Sec. VII goal, such as `mate_vector(V)`, too), and a helper predicate of the rule set passes
a kind on to its own arguments (`view(O, P) :- located(O, P).` makes P a pose), to a fixpoint.
The execution planner binds an action's variables to values by these kinds, and `iras check`
checks that each primitive of an `execution:` section gets a variable of the kind it takes
(iras.execution.primitives declares the kinds of its parameters).

What the data is:
  Key = tuple[str, int]                 # (name, arity)
  Kinds = dict[str, str]                # Template variable name -> kind
"""

from __future__ import annotations

from iras.logic.terms import Struct, Var, deref

Key = tuple[str, int]

PART, GRASP, POSE, FIXTURE, VECTOR, TRANSFORM = ("part", "grasp", "pose", "fixture", "vector",
                                                 "transform")
POINT, DISTANCE = "point", "distance"

# the argument kinds the vocabulary declares (iras.dsl.vocabulary), by position
KINDS: dict[Key, dict[int, str]] = {
    ("holding", 3): {0: PART, 1: GRASP, 2: POSE},
    ("located", 2): {0: PART, 1: POSE},
    ("on_table", 2): {0: PART, 1: POSE},
    ("at", 2): {0: PART, 1: POSE},
    ("fixtured", 5): {0: PART, 1: FIXTURE, 3: POSE, 4: POSE},
    ("available", 2): {0: FIXTURE},
    ("reachable", 3): {0: GRASP, 1: POSE},
    ("mate_reachable", 4): {0: GRASP, 1: POSE, 2: TRANSFORM},
    ("in_pose_class", 2): {0: POSE},
    ("same_pose", 2): {0: POSE, 1: POSE},
    ("fixture_pose", 5): {0: PART, 1: FIXTURE, 3: POSE, 4: POSE},
    ("grasps", 2): {0: PART},
    ("fixture_grasps", 3): {0: PART, 1: FIXTURE},
    ("mate_grasps", 3): {0: PART},
    ("stable_classes", 2): {0: PART},
    ("gripper_held_object", 1): {0: PART},
    ("fixtured_object", 1): {0: PART},
    ("mated_object", 1): {0: PART},
    ("mate_transform", 1): {0: TRANSFORM},
    ("mate_vector", 1): {0: VECTOR},
    ("fixture", 1): {0: FIXTURE},
    ("push_plan", 7): {0: PART, 1: POSE, 2: PART, 3: POSE, 4: POINT, 5: VECTOR, 6: DISTANCE},
}


def _structs(t):
    """Yield t and every compound subterm of it (an explicit stack)."""
    stack = [t]
    while stack:
        x = deref(stack.pop())
        if type(x) is Struct:
            yield x
            stack.extend(x.args)


def _action_terms(a) -> list:
    terms = [a.satisfies, a.action_term, *a.add_list, *a.delete_list, *a.geometric_constraints]
    terms += [c.goal for c in a.computations]
    for p in a.preconditions:
        terms += [*p.conditions, *p.geometric, *p.kinematic]
    return terms


def _clause_units(rs) -> list[tuple[object, list]]:
    """(head, body goals) of each rule-set clause (facts: no body)."""
    out = []
    for term, _span in rs.clauses:
        t = deref(term)
        if type(t) is Struct and t.name == ":-" and len(t.args) == 2:
            out.append((deref(t.args[0]), list(_structs(t.args[1]))))
        elif type(t) is Struct and t.name != ":-":
            out.append((t, []))
    return out


def predicate_kinds(rs) -> dict[Key, dict[int, str]]:
    """KINDS extended with the rule set's helper predicates, to a fixpoint: a head argument
    has a kind when every clause of its predicate gives it that kind (a body goal's position
    filled by the same variable), so `approach(F, F) :- fixture(F).` beside a clause for
    parts gives approach/2 none."""
    table = {k: dict(v) for k, v in KINDS.items()}
    by_key: dict[Key, list] = {}
    for head, body in _clause_units(rs):
        if type(head) is Struct and (head.name, len(head.args)) not in KINDS:
            by_key.setdefault((head.name, len(head.args)), []).append((head, body))
    for _ in range(20):
        changed = False
        for key, clauses in by_key.items():
            agreed: dict[int, str] | None = None
            for head, body in clauses:
                var_kind = _var_kinds(body, table)
                mine = {i: var_kind[id(deref(x))] for i, x in enumerate(head.args)
                        if type(deref(x)) is Var and id(deref(x)) in var_kind}
                agreed = mine if agreed is None else {i: k for i, k in agreed.items()
                                                      if mine.get(i) == k}
            if agreed and agreed != table.get(key):
                table[key] = agreed
                changed = True
        if not changed:
            break
    return {k: v for k, v in table.items() if v}


def _var_kinds(terms, table) -> dict[int, str]:
    out: dict[int, str] = {}
    for t in terms:
        for s in _structs(t):
            for i, kind in table.get((s.name, len(s.args)), {}).items():
                x = deref(s.args[i])
                if type(x) is Var:
                    out.setdefault(id(x), kind)
    return out


def variable_kinds(a, rs=None, table: dict | None = None) -> dict[str, str]:
    """Return the kind of each of the action's variables that one can be found for."""
    table = table if table is not None else (predicate_kinds(rs) if rs is not None else KINDS)
    by_id = _var_kinds(_action_terms(a), table)
    return {n: by_id[id(v)] for n, v in a.varnames.items() if id(v) in by_id}


def positions(a, key: Key) -> list[tuple[str | None, ...]]:
    """The variable names at each argument of every `key` term of the action (None: not a
    variable), e.g. positions(a, ("fixtured", 5))."""
    names = {id(v): n for n, v in a.varnames.items()}
    out = []
    for t in _action_terms(a):
        for s in _structs(t):
            if (s.name, len(s.args)) == key:
                out.append(tuple(names.get(id(deref(x))) if type(deref(x)) is Var else None
                                 for x in s.args))
    return out
