"""The scheduling rule of the execution planner (Sec. VIII, item 4).

"If an action node in the network has no prior_to precedents, it is accorded a high priority for
execution. If two or more actions have the same priority, that action is selected which is a
prior_to precedent of the largest number of action nodes. Once an action has been successfully
executed, it is deleted from the prior_to network."

What the data is:
  ActionId = str
  PriorTo  = set of (before, after) pairs over ActionIds: a DAG
"""

from __future__ import annotations

from dataclasses import dataclass, field

ActionId = str


@dataclass
class PriorToNetwork:
    """The prior_to partial order over the actions still to execute."""

    actions: list[ActionId] = field(default_factory=list)      # insertion order breaks ties
    edges: set[tuple[ActionId, ActionId]] = field(default_factory=set)

    def add_action(self, a: ActionId) -> None:
        if a not in self.actions:
            self.actions.append(a)

    def add_edge(self, before: ActionId, after: ActionId) -> None:
        """Order `before` ahead of `after`; refuse an ordering that would make a cycle."""
        if before == after or self.precedes(after, before):
            raise ValueError(f"prior_to({before}, {after}) would make a cycle")
        self.add_action(before)
        self.add_action(after)
        self.edges.add((before, after))

    def remove(self, a: ActionId) -> None:
        """Delete an executed action; orderings through it are kept transitively."""
        preds = [b for (b, x) in self.edges if x == a]
        succs = [y for (x, y) in self.edges if x == a]
        self.edges = {(b, x) for (b, x) in self.edges if a not in (b, x)}
        for p in preds:
            for s in succs:
                self.edges.add((p, s))
        self.actions.remove(a)

    def predecessors(self, a: ActionId) -> set[ActionId]:
        return {b for (b, x) in self.edges if x == a}

    def successors(self, a: ActionId) -> set[ActionId]:
        return {y for (x, y) in self.edges if x == a}

    def descendants(self, a: ActionId) -> set[ActionId]:
        """Every action that `a` is (transitively) prior to."""
        out: set[ActionId] = set()
        stack = [a]
        while stack:
            for s in self.successors(stack.pop()):
                if s not in out:
                    out.add(s)
                    stack.append(s)
        return out

    def precedes(self, a: ActionId, b: ActionId) -> bool:
        return b in self.descendants(a)

    def ready(self) -> list[ActionId]:
        """The actions with no unexecuted prior_to precedent, in insertion order."""
        has_pred = {x for (_, x) in self.edges}
        return [a for a in self.actions if a not in has_pred]

    def next_action(self, eligible=None) -> ActionId | None:
        """Apply the paper's rule: a ready action that precedes the most others.

        `eligible(a)` narrows the ready actions first, unless it would leave none.
        """
        ready = self.ready()
        if eligible is not None:
            ready = [a for a in ready if eligible(a)] or ready
        if not ready:
            return None
        # max() keeps the first of equals: insertion order decides the remaining ties
        return max(ready, key=lambda a: len(self.descendants(a)))
