"""The dereference the compiled core inlines (hotpath.pxd holds its C body): terms.deref here.

Compiled, a module that cimports `deref` from hotpath.pxd runs the C body in place of each
call; imported as Python (the pure-Python engine, or any caller), it is terms.deref.
"""

from __future__ import annotations

from iras.logic.terms import deref

__all__ = ["deref"]
