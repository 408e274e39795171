"""Bounded sets of uncertainty variables: intervals plus linear constraints (Sec. VI).

"Uncertainty is handled by using variables that take on values from bounded sets." A set here
is a box lo <= x <= hi over named variables with optional linear constraints A x <= b. Sensing
makes boxes; actions map sets through transforms and take a sound hull of the image (each new
variable's bounds, and bounds along diagonal directions as linear constraints).

What the data is:
  names = tuple[str, ...]   # e.g. ("dx_o", "dy_o", "dz_o", "dt_o"): metres and radians
  A, b  = NDArray           # rows of the linear constraints A @ x <= b (may be empty)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from scipy.optimize import linprog

from iras.uncertainty.forms import _PAD, Algebra, Bound, Form


class EmptySet(ValueError):
    """The constraints of an uncertain set admit no point."""


@dataclass(frozen=True)
class UncertainSet:
    """Variables with interval bounds and linear constraints A x <= b."""

    names: tuple[str, ...]
    lo: np.ndarray
    hi: np.ndarray
    A: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    b: np.ndarray = field(default_factory=lambda: np.zeros(0))

    def __post_init__(self) -> None:
        n = len(self.names)
        object.__setattr__(self, "lo", np.asarray(self.lo, dtype=float).reshape(n))
        object.__setattr__(self, "hi", np.asarray(self.hi, dtype=float).reshape(n))
        A = np.asarray(self.A, dtype=float).reshape(-1, n) if np.size(self.A) else np.zeros((0, n))
        object.__setattr__(self, "A", A)
        object.__setattr__(self, "b", np.asarray(self.b, dtype=float).reshape(len(A)))
        if np.any(self.lo > self.hi):
            bad = [v for v, a, c in zip(self.names, self.lo, self.hi) if a > c]
            raise EmptySet(f"lower bound above upper bound for {', '.join(bad)}")

    @staticmethod
    def box(bounds: dict[str, tuple[float, float]]) -> UncertainSet:
        """Return the box {name: (lo, hi)}."""
        names = tuple(bounds)
        return UncertainSet(names, [bounds[v][0] for v in names], [bounds[v][1] for v in names])

    def join(self, other: UncertainSet) -> UncertainSet:
        """Return the product set over both sets' variables (independent)."""
        clash = set(self.names) & set(other.names)
        if clash:
            raise ValueError(f"variables in both sets: {', '.join(sorted(clash))}")
        n1, n2 = len(self.names), len(other.names)
        A = np.zeros((len(self.A) + len(other.A), n1 + n2))
        A[:len(self.A), :n1] = self.A
        A[len(self.A):, n1:] = other.A
        return UncertainSet(self.names + other.names, np.r_[self.lo, other.lo],
                            np.r_[self.hi, other.hi], A, np.r_[self.b, other.b])

    def with_constraint(self, row: dict[str, float], rhs: float) -> UncertainSet:
        """Return the set with one more constraint sum(row[v] * v) <= rhs."""
        a = np.array([[row.get(v, 0.0) for v in self.names]])
        return UncertainSet(self.names, self.lo, self.hi, np.r_[self.A, a], np.r_[self.b, rhs])

    def algebra(self) -> Algebra:
        """Return the form algebra over this set's box."""
        return Algebra(self.names, self.lo, self.hi)

    # -- SUP/INF ------------------------------------------------------------------------------
    @cached_property
    def _pieces(self) -> tuple[list[int], list[np.ndarray]] | None:
        """The variables no constraint names, and the vertices of each group of constraint-linked
        variables (groups of two: the diagonals hulls add); None when a group is larger."""
        n = len(self.names)
        group = list(range(n))

        def root(i: int) -> int:
            while group[i] != i:
                i = group[i]
            return i

        for row in self.A:
            idx = np.flatnonzero(row)
            for j in idx[1:]:
                group[root(int(j))] = root(int(idx[0]))
        members: dict[int, list[int]] = {}
        for i in range(n):
            members.setdefault(root(i), []).append(i)
        free, verts = [], []
        for idx in members.values():
            rows = [k for k in range(len(self.A)) if np.any(self.A[k, idx])]
            if not rows:
                free += idx
            elif len(idx) == 2:
                verts.append((idx, _vertices_2d(self.A[np.ix_(rows, idx)], self.b[rows],
                                                 self.lo[idx], self.hi[idx])))
            else:
                return None
        return free, verts

    def _lp(self, c: np.ndarray) -> float:
        """Return min c.x over the set (exact: closed form on a box, the vertices of the
        two-variable groups, else a linear program)."""
        if not np.any(c):
            return 0.0
        if not len(self.A):
            return float(np.sum(np.where(c > 0, c * self.lo, c * self.hi)))
        pieces = self._pieces
        if pieces is not None:
            free, verts = pieces
            f = np.asarray(free, dtype=int)
            total = float(np.sum(np.where(c[f] > 0, c[f] * self.lo[f], c[f] * self.hi[f])))
            for idx, V in verts:
                if not len(V):
                    raise EmptySet(f"the constraints on {', '.join(self.names)} admit no point")
                total += float(np.min(V @ c[idx]))
            return total
        r = linprog(c, A_ub=self.A, b_ub=self.b, bounds=list(zip(self.lo, self.hi)),
                    method="highs")
        if r.status == 2:
            raise EmptySet(f"the constraints on {', '.join(self.names)} admit no point")
        if r.status != 0:
            raise ArithmeticError(f"linprog: {r.message}")
        return float(r.fun)

    def _lp_many(self, C: np.ndarray) -> np.ndarray:
        """Return min c.x over the set for each row c of C (the closed forms, vectorised)."""
        if len(self.A) and self._pieces is None:
            return np.array([self._lp(c) for c in C])
        if not len(self.A):
            return np.sum(np.where(C > 0, C * self.lo, C * self.hi), axis=1)
        free, verts = self._pieces
        f = np.asarray(free, dtype=int)
        total = np.sum(np.where(C[:, f] > 0, C[:, f] * self.lo[f], C[:, f] * self.hi[f]), axis=1)
        for idx, V in verts:
            if not len(V):
                raise EmptySet(f"the constraints on {', '.join(self.names)} admit no point")
            total = total + np.min(C[:, idx] @ V.T, axis=1)
        return total

    def bound(self, f: Form) -> Bound:
        """Return INF and SUP of f over the set: LP for the linear part, plus its remainder."""
        return self.bounds([f])[0]

    def bounds(self, forms: list[Form]) -> list[Bound]:
        """Return the bounds of several forms (one vectorised pass over the closed forms)."""
        C = np.array([f.coef for f in forms]).reshape(len(forms), len(self.names))
        mins = self._lp_many(np.r_[C, -C])
        out = []
        for k, f in enumerate(forms):
            lo = mins[k] + f.const + f.rem[0]
            hi = -mins[len(forms) + k] + f.const + f.rem[1]
            exact = max(abs(f.rem[0]), abs(f.rem[1])) <= 1e-10
            pad = abs(lo) * 1e-9 + abs(hi) * 1e-9 + _PAD
            out.append(Bound(float(lo - pad), float(hi + pad), "lp" if exact else "lp+interval"))
        return out

    # -- points -------------------------------------------------------------------------------
    def contains(self, X: np.ndarray, tol: float = 1e-12) -> np.ndarray:
        """Return, per row of X (points), whether it lies in the set."""
        X = np.atleast_2d(X)
        ok = np.all((X >= self.lo - tol) & (X <= self.hi + tol), axis=1)
        if len(self.A):
            ok &= np.all(X @ self.A.T <= self.b + tol, axis=1)
        return ok

    def sample(self, n: int, rng: np.random.Generator, corner: float = 0.5,
               max_rounds: int = 50) -> np.ndarray:
        """Return n points of the set: each coordinate at a bound with probability `corner`,
        else uniform (so the extremes are sampled), rejecting points outside A x <= b."""
        out: list[np.ndarray] = []
        got = 0
        for _ in range(max_rounds):
            U = rng.uniform(self.lo, self.hi, size=(n, len(self.names)))
            pick = rng.random((n, len(self.names)))
            ends = np.where(rng.random((n, len(self.names))) < 0.5, self.lo, self.hi)
            U = np.where(pick < corner, ends, U)
            U = U[self.contains(U)]
            out.append(U)
            got += len(U)
            if got >= n:
                return np.concatenate(out)[:n]
        raise EmptySet(f"fewer than {n} points of the set after {max_rounds} rounds of sampling")

    def describe(self) -> str:
        parts = [f"{v} in [{a:.3g}, {c:.3g}]" for v, a, c in zip(self.names, self.lo, self.hi)]
        return "; ".join(parts) + (f"; {len(self.A)} linear constraints" if len(self.A) else "")


def _vertices_2d(A: np.ndarray, b: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Return the vertices of {lo <= x <= hi, A x <= b} in the plane (empty: no point)."""
    L = np.r_[A, np.eye(2), -np.eye(2)]
    r = np.r_[b, hi, -lo]
    i, j = np.triu_indices(len(L), 1)
    det = L[i, 0] * L[j, 1] - L[i, 1] * L[j, 0]
    keep = np.abs(det) > 1e-14
    i, j, det = i[keep], j[keep], det[keep]
    # Cramer's rule for every pair of lines at once
    x = np.stack([(r[i] * L[j, 1] - L[i, 1] * r[j]) / det,
                  (L[i, 0] * r[j] - r[i] * L[j, 0]) / det], axis=1)
    ok = np.all(x @ L.T <= r + 1e-12 * (1 + np.abs(r)), axis=1)
    return x[ok].reshape(-1, 2)


# the directions a hull keeps as linear constraints, per pair of variables: the diagonals
_DIAGONALS = ((1.0, 1.0), (1.0, -1.0))


def hull(source: UncertainSet, forms: dict[str, Form], pairs: tuple[tuple[str, str], ...] = ()
         ) -> UncertainSet:
    """Return a set over the new variables `forms` (name -> form over `source`) that holds every
    image point: each variable's SUP/INF, and the diagonals of the named pairs as constraints."""
    names = tuple(forms)
    diagonals = [(a, c, ka, kc) for a, c in pairs for ka, kc in _DIAGONALS]
    bs = source.bounds([forms[v] for v in names]
                       + [forms[a] * ka + forms[c] * kc for a, c, ka, kc in diagonals])
    out = UncertainSet(names, [b.lo for b in bs[:len(names)]], [b.hi for b in bs[:len(names)]])
    for (a, c, ka, kc), b in zip(diagonals, bs[len(names):]):
        out = out.with_constraint({a: ka, c: kc}, b.hi)
        out = out.with_constraint({a: -ka, c: -kc}, -b.lo)
    return out
