"""The success conditions as foreign predicates of the logic engine (Sec. VI, VIII step 5).

  uncertainty_bound(+Condition, +Inputs, +Set, -Check)
      Condition: grasp (eq. 11), jaws (eq. 13) or mate (eqs. 14/15); Inputs: a blob of the
      condition's inputs record (iras.uncertainty.conditions); Set: a blob of the UncertainSet
      of the variables it names. Check = check(Lo, Hi, TolLo, TolHi, Verdict): the SUP/INF of
      the expression, the tolerance, and pass | fail.
  uncertainty_condition(?Condition)
      the conditions there are (nondeterministic).

The execution planner calls them when an action whose Template has an uncertainty-check term
is about to run (iras.execution.uncertain).
"""

from __future__ import annotations

from iras.logic.terms import Struct
from iras.uncertainty import conditions as C
from iras.uncertainty.sets import UncertainSet

# condition -> (the inputs record it takes, the function that bounds it)
CONDITIONS = {
    "grasp": (C.GraspInputs, C.grasp_check),
    "jaws": (C.JawInputs, C.jaws_check),
    "mate": (C.MateInputs, C.mate_check),
}


def check(condition: str, inputs, s) -> C.Check:
    """Return the named condition bounded over s; TypeError on inputs of the wrong kind."""
    if condition not in CONDITIONS:
        raise ValueError(f"unknown uncertainty condition {condition!r} "
                         f"(known: {', '.join(CONDITIONS)})")
    kind, fn = CONDITIONS[condition]
    if not isinstance(inputs, kind):
        raise TypeError(f"{condition}: expected {kind.__name__}, got {type(inputs).__name__}")
    if not isinstance(s, UncertainSet):
        raise TypeError(f"{condition}: expected an UncertainSet, got {type(s).__name__}")
    return fn(s, inputs)


def _bound(condition, inputs, s):
    c = check(str(condition), inputs, s)
    return Struct("check", (c.bound.lo, c.bound.hi, c.tolerance[0], c.tolerance[1], c.verdict))


def _conditions(c):
    from iras.logic.terms import Var

    if isinstance(c, Var):
        yield from CONDITIONS
    elif c in CONDITIONS:
        yield True


def register_uncertainty(engine) -> None:
    """Register uncertainty_bound/4 and uncertainty_condition/1."""
    engine.register("uncertainty_bound", 4, lambda c, x, s, _out: _bound(c, x, s))
    engine.register("uncertainty_condition", 1, _conditions, nondet=True)
