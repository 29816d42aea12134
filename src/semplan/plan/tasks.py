"""The task tree: one node per call of a named function or plan, as CRAM logs execution.

A node has a name, its arguments, a status (``running``, ``succeeded``, ``failed``, ``evaporated``),
the failure it ended with, its result, its children, sequence numbers at start and end, and the
simulated steps (the robot's clock: physics steps) at start and end. Control forms and failure handlers
get nodes of their own (``kind``) so a trace shows what was handled; a handler's ``outcome`` says how
it ended: ``retry``, ``return`` or ``fall-through`` (the failure went on to the handlers outside).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from enum import StrEnum
from typing import Any

from semplan.limits import OUTPUT_CHARS, deep_stack, output_exhausted
from semplan.lisp.functions import Builtin, Function
from semplan.lisp.printer import PRINT_DEPTH, to_string
from semplan.lisp.types import Designator, DottedList, Keyword, Symbol, T


class Status(StrEnum):
    """How a task is, or ended."""

    RUNNING = "running"
    SUCCEEDED = "succeeded"
    FAILED = "failed"
    EVAPORATED = "evaporated"   # cut short: a sibling branch decided, or a handler retried or returned


class Kind(StrEnum):
    """What made a task: a plan (go-to, pick, ...), a function call, a control form, a handler run, a
    branch of a concurrent form, the run's root and the program's own call."""

    ROOT = "root"
    ROOT_CALL = "root-call"
    PLAN = "plan"
    CALL = "call"
    CONTROL = "control"
    HANDLER = "handler"
    BRANCH = "branch"


class Outcome(StrEnum):
    """How a handler ended: it retried the failed form, returned a value for it, or let the failure go
    on to the handlers outside."""

    RETRY = "retry"
    RETURN = "return"
    FALL_THROUGH = "fall-through"


def to_data(value: Any, limit: int = OUTPUT_CHARS) -> Any:
    """A value as plain JSON data, for tools that do not read Lisp: numbers, strings and booleans as
    they are, symbols as their names, ``nil`` as ``null``, lists as lists, designators as
    ``{"designator": KIND, "properties": {KEY: VALUE}}``, function objects as ``{"function": NAME}``.
    Data that would pass ``limit`` characters (shared structure counted at every place) is ``Exhausted``
    (``output-exhausted``)."""
    left = [limit, limit]   # what may still come, and the limit
    out = _data(value, 0, left)
    if left[0] < 0:
        raise output_exhausted(limit, "a value's data is")
    return out


def _data(value: Any, depth: int, left: list[int]) -> Any:
    t = type(value)
    if depth > PRINT_DEPTH:
        return "#<deeper>"
    depth += 1
    if t is bool or t is int or t is float or t is str:
        left[0] -= len(value) + 2 if t is str else 8
        return value
    if value is T:
        return True
    if left[0] < 0:
        raise output_exhausted(left[1], "a value's data is")
    if t is tuple:
        left[0] -= len(value) + 2
        return None if not value else [_data(v, depth, left) for v in value]
    if t is Symbol or t is Keyword:
        left[0] -= len(value.name) + 3
        return value.name if t is Symbol else ":" + value.name
    if t is Designator:
        props: dict[str, Any] = {}
        left[0] -= 30 + 4 * len(value.properties)
        for prop in value.properties:
            props[prop[0].name] = (_data(prop[1], depth, left) if len(prop) == 2
                                   else [_data(v, depth, left) for v in prop[1:]])
        return {"designator": value.kind.name, "properties": props}
    if t is Function or t is Builtin:
        return {"function": value.label if t is Function else value.name}
    if t is DottedList:
        left[0] -= len(value.items) + 3
        return [_data(v, depth, left) for v in value.items] + [_data(value.tail, depth, left)]
    if hasattr(value, "items") and callable(value.items):   # a semspec
        return {":" + k.name: _data(v, depth, left) for k, v in value.items()}
    text = to_string(value, limit=max(0, left[0]))
    left[0] -= len(text)
    return text


class TaskNode:
    """One task: a call, a handler run, or a branch of a concurrent form."""

    __slots__ = ("id", "name", "args", "kind", "status", "failure", "result", "children", "parent",
                 "start", "end", "concurrent", "outcome", "steps_start", "steps_end")

    def __init__(self, id: int, name: str, args: tuple, kind: Kind, parent: TaskNode | None, start: int) -> None:
        self.id = id
        self.name = name
        self.args = args
        self.kind = kind
        self.status = Status.RUNNING
        self.failure: Any = None
        self.result: Any = None
        self.children: list[TaskNode] = []
        self.parent = parent
        self.start = start
        self.end = -1
        self.concurrent = False
        self.outcome: Outcome | None = None
        self.steps_start = 0
        self.steps_end = 0

    def walk(self) -> Iterator[TaskNode]:
        """This node and all its descendants, depth first, in start order."""
        stack = [self]
        while stack:
            node = stack.pop()
            yield node
            stack.extend(reversed(node.children))

    def find(self, name: str) -> list[TaskNode]:
        return [n for n in self.walk() if n.name == name]

    def path(self) -> tuple[str, ...]:
        names = []
        node: TaskNode | None = self
        while node is not None:
            names.append(node.name)
            node = node.parent
        return tuple(reversed(names))

    @property
    def steps(self) -> int:
        """How many simulated steps the task took."""
        return max(0, self.steps_end - self.steps_start)

    def to_json(self, limit: int = OUTPUT_CHARS) -> dict[str, Any]:
        """The node and its subtree as plain JSON data: arguments and result printed (``args``,
        ``result``) and as data (``values``). A value passed down many calls (the list of cups a plan
        works through) is printed once, and counted against ``limit`` at every place it is written
        (more is ``Exhausted``, ``output-exhausted``)."""
        with deep_stack():
            return self._json(_Printed(limit))

    def _json(self, printed: _Printed) -> dict[str, Any]:
        out: dict[str, Any] = {
            "id": self.id,
            "name": self.name,
            "kind": self.kind,
            "args": [printed.text(a) for a in self.args],
            "values": [printed.data(a) for a in self.args],
            "status": self.status,
            "failure": self.failure.to_json() if self.failure is not None else None,
            "result": printed.text(self.result) if self.status == Status.SUCCEEDED else None,
            "start": self.start,
            "end": self.end,
            "steps": self.steps,
        }
        if self.outcome is not None:
            out["outcome"] = self.outcome
        if self.concurrent:
            out["concurrent"] = True
        out["children"] = [c._json(printed) for c in self.children]
        return out


class _Printed:
    """The printed text and data of the values one tree holds, by identity: lists and designators
    are immutable, and the tree keeps them alive while it is written."""

    __slots__ = ("texts", "datas", "left", "limit")

    def __init__(self, limit: int = OUTPUT_CHARS) -> None:
        self.texts: dict[int, str] = {}
        self.datas: dict[int, Any] = {}
        self.left = self.limit = limit   # the tree's written text may have (its data counted as much again)

    def text(self, value: Any) -> str:
        made = self._once(value, self.texts, lambda v: to_string(v, limit=self.limit))
        self.left -= 2 * len(made)
        if self.left < 0:
            raise output_exhausted(self.limit, "the task tree's arguments and results are")
        return made

    def data(self, value: Any) -> Any:
        return self._once(value, self.datas, lambda v: to_data(v, self.limit))

    @staticmethod
    def _once(value: Any, made: dict[int, Any], make: Callable[[Any], Any]) -> Any:
        if type(value) is not tuple and type(value) is not Designator:
            return make(value)
        key = id(value)
        if key not in made:
            made[key] = make(value)
        return made[key]


class TaskTree:
    """The tree being recorded: its root, the node now running, and the sequence counter."""

    def __init__(self, root_name: str = "top-level") -> None:
        self.seq = 0
        self.count = 1
        self.root = TaskNode(0, root_name, (), Kind.ROOT, None, 0)
        self.current = self.root
        self.clock: Callable[[], int] = _no_clock      # the robot's simulated steps so far
        self.on_open: Callable[[TaskNode], None] | None = None   # an observer (a live view)
        self.on_close: Callable[[TaskNode], None] | None = None  # an observer (when a step of a chain ends)

    def open(self, name: str, args: tuple, kind: Kind = Kind.CALL, parent: TaskNode | None = None) -> TaskNode:
        self.seq += 1
        p = parent if parent is not None else self.current
        node = TaskNode(self.count, name, args, kind, p, self.seq)
        node.steps_start = self.clock()
        self.count += 1
        p.children.append(node)
        self.current = node
        if self.on_open is not None:
            self.on_open(node)
        return node

    def close(self, node: TaskNode, status: Status, result: Any = None, fail: Any = None,
              resume: TaskNode | None = None) -> None:
        """End ``node``; the running node becomes ``resume`` (default: the node's parent)."""
        self.seq += 1
        node.end = self.seq
        node.steps_end = self.clock()
        node.status = status
        node.result = result
        if fail is not None:
            node.failure = fail
        elif status == Status.SUCCEEDED:
            node.failure = None  # a failure inside it was handled (its handler node records it)
        if resume is None:
            resume = node.parent if node.parent is not None else self.root
        self.current = resume
        if self.on_close is not None:
            self.on_close(node)

    def finish(self, status: Status, fail: Any = None, result: Any = None) -> None:
        """Close the root when the whole program is done."""
        self.seq += 1
        self.root.result = result
        self.root.end = self.seq
        self.root.steps_end = self.clock()
        self.root.status = status
        self.root.failure = fail


def _no_clock() -> int:
    return 0
