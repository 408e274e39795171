"""The two constraint networks of a search node (Sec. IV).

1. The prior_to partial order over the planned actions: a DAG kept with its transitive closure
   as Python-int bitsets, so "may a come between b and c" is a shift and a mask; an edge that
   would close a cycle is refused.
2. The geometric constraints over the planning variables (Fig. 6: member, in_pose_class,
   same_pose, plus any checkable relation): posted with all candidate instantiations and pruned
   to mutually consistent label sets by arc consistency (AC-3). Kinematic constraints
   (reachable, mate_reachable) are kept, unevaluated, as pending arc constraints for the
   execution planner (Sec. VIII).

Both record every change as an undo action on the shared trail.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass

from iras.logic.terms import Struct, Term, Var, deref, list_to_python, term_vars
from iras.logic.unify import push_undo
from iras.planning.codesig import Store, is_ground

Checker = Callable[[Term], bool]   # decides a ground constraint (engine call or Python)


class Order:
    """prior_to over step indices, with its transitive closure."""

    def __init__(self, trail: list) -> None:
        self.trail = trail
        self.after: list[int] = []     # after[i]: bitset of steps that must follow i
        self.before: list[int] = []
        self.edges: dict[tuple[int, int], object] = {}   # direct edges with their reason

    def add_node(self) -> int:
        i = len(self.after)
        self.after.append(0)
        self.before.append(0)

        def restore() -> None:
            self.after.pop()
            self.before.pop()

        push_undo(self.trail, restore)
        return i

    def precedes(self, a: int, b: int) -> bool:
        return (self.after[a] >> b) & 1 == 1

    def add(self, a: int, b: int, reason: object = "") -> bool:
        """Post prior_to(a, b); False when it would make a cycle."""
        if a == b or self.precedes(b, a):
            return False
        if (a, b) not in self.edges:
            self.edges[(a, b)] = reason
            push_undo(self.trail, lambda: self.edges.pop((a, b), None))
        if self.precedes(a, b):
            return True
        after, before = self.after, self.before
        up = before[a] | (1 << a)
        down = after[b] | (1 << b)
        changed: list[tuple[int, int, int]] = []
        x = up
        while x:
            low = x & -x
            i = low.bit_length() - 1
            x ^= low
            if after[i] | down != after[i]:
                changed.append((0, i, after[i]))
                after[i] |= down
        x = down
        while x:
            low = x & -x
            i = low.bit_length() - 1
            x ^= low
            if before[i] | up != before[i]:
                changed.append((1, i, before[i]))
                before[i] |= up

        def restore() -> None:
            for which, i, old in changed:
                (after if which == 0 else before)[i] = old

        push_undo(self.trail, restore)
        return True

    def reduction(self, nodes: list[int]) -> list[tuple[int, int]]:
        """Return the transitive reduction of the order restricted to `nodes`."""
        mask = 0
        for n in nodes:
            mask |= 1 << n
        out = []
        for a in nodes:
            succ = self.after[a] & mask
            for b in nodes:
                if not (succ >> b) & 1:
                    continue
                # a < b is direct unless some c in nodes has a < c < b
                if self.after[a] & self.before[b] & mask:
                    continue
                out.append((a, b))
        return out


@dataclass(frozen=True)
class Posted:
    """A constraint on the variable network, with where it came from."""

    term: Term
    kind: str          # "geometric" | "kinematic"
    source: object     # who posted it: a reason.PostedBy (printed ids come at extraction)


# geometric constraints the network understands natively; others are checked through Checker
_UNARY = ("member", "same_pose", "in_pose_class")


class VarNetwork:
    """Label sets (in the Store) plus posted geometric and pending kinematic constraints."""

    def __init__(self, store: Store, checker: Checker | None = None) -> None:
        self.store = store
        self.checker = checker
        self.generic: tuple[Posted, ...] = ()
        self.pending: tuple[Posted, ...] = ()     # kinematic: for the execution planner
        self.unary: tuple[Posted, ...] = ()       # recorded, e.g. in_pose_class on a pose

    def _push(self, attr: str, item: Posted) -> None:
        old = getattr(self, attr)
        setattr(self, attr, old + (item,))
        push_undo(self.store.trail, lambda: setattr(self, attr, old))

    def post_kinematic(self, term: Term, source: object) -> None:
        self._push("pending", Posted(term, "kinematic", source))

    def post(self, term: Term, source: object) -> bool:
        """Post a geometric constraint with all candidates; prune; False when inconsistent."""
        t = deref(term)
        s = self.store
        name = t.name if type(t) is Struct else t
        args = t.args if type(t) is Struct else ()
        if name == "member" and len(args) == 2:
            values = list_to_python(args[1])
            if values is not None and all(is_ground(v) for v in values):
                ok = s.restrict(args[0], values)
                return ok and self.propagate()
        if name == "same_pose" and len(args) == 2:
            a, b = deref(args[0]), deref(args[1])
            if is_ground(b):
                return s.restrict(a, [b]) and self.propagate()
            if is_ground(a):
                return s.restrict(b, [a]) and self.propagate()
            return s.unify(a, b) and self.propagate()
        if name == "in_pose_class" and len(args) == 2:
            self._push("unary", Posted(t, "geometric", source))
            return True
        if name in ("\\==", "dif") and len(args) == 2:
            return s.separate(args[0], args[1], f"posted by {source}")
        if name in ("=", "==") and len(args) == 2:
            return s.unify(args[0], args[1]) and self.propagate()
        self._push("generic", Posted(t, "geometric", source))
        return self.propagate()

    def propagate(self) -> bool:
        """Arc consistency (AC-3) over the generic constraints whose variables have labels."""
        if self.checker is None or not self.generic:
            return True
        s = self.store
        changed = True
        while changed:
            changed = False
            for p in self.generic:
                vs = term_vars(p.term)
                if not vs:
                    if not self.checker(p.term):
                        return False
                    continue
                labels = [s.label(v) for v in vs]
                if any(lab is None for lab in labels):
                    continue                      # an unknown (sensed) value: left for later
                if len(vs) > 3:
                    continue
                for i, v in enumerate(vs):
                    support = []
                    for val in labels[i].values():
                        if self._supported(p.term, vs, labels, i, val):
                            support.append(val)
                    if not support:
                        return False
                    if len(support) < len(labels[i]):
                        if not s.restrict(v, support):
                            return False
                        labels[i] = s.label(v)
                        changed = True
        return True

    def _supported(self, term: Term, vs: list[Var], labels: list, i: int, val: Term) -> bool:
        others = [list(lab.values()) for j, lab in enumerate(labels) if j != i]
        for combo in itertools.product(*others):
            assign = list(combo)
            assign.insert(i, val)
            trail: list = []
            from iras.logic.unify import bind, undo_to

            for v, x in zip(vs, assign):
                bind(v, x, trail)
            try:
                ok = self.checker(term)
            finally:
                undo_to(trail, 0)
            if ok:
                return True
        return False
