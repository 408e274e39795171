"""A call that lets CPython run the pending signal handlers from the engine's compiled loop.

CPython runs a Python-level signal handler (the REPL's Ctrl-C, the default KeyboardInterrupt)
only between bytecodes. A query whose clauses all run as compiled clausevm trees executes no
bytecode at all, so Machine._refill calls run_pending(): this module is never compiled, and
entering a Python function is such a point (the handler runs, or its exception is raised here).
"""


def run_pending() -> None:
    """Nothing: being called is the point (see the module docstring)."""


__all__ = ["run_pending"]
