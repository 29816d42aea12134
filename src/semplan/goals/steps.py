"""When each step of an instruction ended: its conditions are checked then, not when the whole
instruction has been done ("go to the kitchen table, find the cup and put it on the dining table"
asks for the robot at the kitchen table when the going is over, not at the end).

A chain of commands is a conjunction semspec (``:first``, ``:then``); the program made of it calls one
function per part, in order, so the task tree has the chain's shape: the program's first call is the
whole chain, and a conjunction's node has a call for its first part, then one for the rest. A step's
task is the node the shape leads to; when it closes, the world is as that step left it. Where the tree
does not have the chain's shape (a rule author's own conjunction), nothing is recorded and every
condition is checked at the end, as for a single command.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator

from semplan.goals.request import Condition, Request, Shape
from semplan.plan.tasks import Kind, TaskNode


class StepEnds:
    """Watches the task tree close nodes (``closed``) and checks each step's conditions with
    ``measure`` when the step's node closes; ``met`` maps a condition's index in the request to how
    many of its objects held then."""

    def __init__(self, request: Request, measure: Callable[[Condition], int]) -> None:
        self.request = request
        self.measure = measure
        self.top: TaskNode | None = None
        self.met: dict[int, int] = {}
        self._of_step: dict[int, list[int]] = {}
        for i, c in enumerate(request.conditions):
            self._of_step.setdefault(c.step, []).append(i)

    def closed(self, node: TaskNode) -> None:
        """A task ended: if it is a step's, check that step's conditions now (a step run again, after
        a retry, is checked again)."""
        if node.kind != Kind.CALL:
            return
        step = self._step_of(node)
        if step is None:
            return
        for i in self._of_step.get(step, ()):
            self.met[i] = self.measure(self.request.conditions[i])

    def _step_of(self, node: TaskNode) -> int | None:
        chain = _calls_above(node)
        if self.top is None:    # the first call closing is inside the program's own call
            self.top = chain[0]
        if chain[0] is not self.top:
            return None
        shape: Shape = self.request.shape
        for outer, inner in zip(chain, chain[1:], strict=False):
            if isinstance(shape, int):
                return None     # a task inside a step
            parts = list(_calls_under(outer))
            index = next((i for i, n in enumerate(parts) if n is inner), None)
            if index is None:
                return None     # not the chain's shape
            # a call after the first is the rest of the chain: the rest again after a handler's
            # own steps (a retry) is that step again, checked when it ends
            shape = shape[min(index, 1)]
        return shape if isinstance(shape, int) else None


def _calls_above(node: TaskNode) -> list[TaskNode]:
    """The call nodes from the outermost (a child of the root) down to ``node``."""
    out = []
    current: TaskNode | None = node
    while current is not None and current.kind != Kind.ROOT:
        if current.kind == Kind.CALL:
            out.append(current)
        current = current.parent
    return out[::-1]


def _calls_under(node: TaskNode) -> Iterator[TaskNode]:
    """The calls ``node`` made itself, in order (through control forms and handlers, not through calls)."""
    for child in node.children:
        if child.kind == Kind.CALL:
            yield child
        else:
            yield from _calls_under(child)
