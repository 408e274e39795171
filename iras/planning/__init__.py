"""The assembly task planner (Sec. IV, VII): nonlinear, constraint posting, plan families.

    from iras.planning import plan_assembly, validate
    plan = plan_assembly("peg_in_hole")      # a TaskPlan, printed like Fig. 14
"""

from iras.planning.api import plan_assembly, plan_example, plan_problem
from iras.planning.errors import PlanningError
from iras.planning.plan import TaskPlan
from iras.planning.validate import validate

__all__ = [
           "PlanningError",
           "TaskPlan",
           "plan_assembly",
           "plan_example",
           "plan_problem",
           "validate",
]
