"""The .rules language (paper Fig. 5): grammar, loader, checker, sessions and the pytest plugin.

    from iras.dsl import load_rules, session
    rs = load_rules()                 # rules/*.rules -> RuleSet (checked)
    e = session()                     # an Engine with geometry, kb facts, goals and rules
"""

from iras.dsl.errors import Problem, RuleSemanticError, RuleSyntaxError
from iras.dsl.model import Action, Compute, Precondition, RuleSet, RuleTest, Span, UncertaintyCheck


def load_rules(*args, **kwargs):
    """Load a RuleSet (see iras.dsl.loader.load_rules)."""
    from iras.dsl.loader import load_rules as _load

    return _load(*args, **kwargs)


# imported here, not wrapped: importing the submodule iras.dsl.session later (iras.session does,
# at pytest start) would otherwise replace this name with the module
from iras.dsl.session import session

__all__ = ["Action", "Compute", "Precondition", "Problem", "RuleSemanticError", "RuleSet",
           "RuleSyntaxError", "RuleTest", "Span", "UncertaintyCheck", "load_rules", "session"]
