"""Uncertainty variables (eqs. (6)-(10)), their propagation through actions, SUP/INF bounds of the success conditions (Sec. VI)."""
