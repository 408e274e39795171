"""pytest plugin collecting test blocks from .rules/.pl files (written by the DSL work)."""
