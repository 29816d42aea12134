"""The task tree: one node per call of a named function or plan, as CRAM logs execution.

A node has a name, its arguments, a status (``running``, ``succeeded``, ``failed``, ``evaporated``),
the failure it ended with, its result, its children and sequence numbers at start and end. Control
forms and failure handlers get nodes of their own (``kind``) so a trace shows what was handled.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from semplan.lisp.printer import to_string


class TaskNode:
    """One task: a call, a handler run, or a branch of a concurrent form."""

    __slots__ = ("id", "name", "args", "kind", "status", "failure", "result", "children", "parent",
                 "start", "end", "concurrent")

    def __init__(self, id: int, name: str, args: tuple, kind: str, parent: TaskNode | None, start: int) -> None:
        self.id = id
        self.name = name
        self.args = args
        self.kind = kind
        self.status = "running"
        self.failure: Any = None
        self.result: Any = None
        self.children: list[TaskNode] = []
        self.parent = parent
        self.start = start
        self.end = -1
        self.concurrent = False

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

    def to_json(self) -> dict[str, Any]:
        """The node and its subtree as plain JSON data (arguments and result printed)."""
        out: dict[str, Any] = {
            "id": self.id,
            "name": self.name,
            "kind": self.kind,
            "args": [to_string(a) for a in self.args],
            "status": self.status,
            "failure": self.failure.to_json() if self.failure is not None else None,
            "result": to_string(self.result) if self.status == "succeeded" else None,
            "start": self.start,
            "end": self.end,
        }
        if self.concurrent:
            out["concurrent"] = True
        out["children"] = [c.to_json() for c in self.children]
        return out


class TaskTree:
    """The tree being recorded: its root, the node now running, and the sequence counter."""

    def __init__(self, root_name: str = "top-level") -> None:
        self.seq = 0
        self.count = 1
        self.root = TaskNode(0, root_name, (), "root", None, 0)
        self.current = self.root

    def open(self, name: str, args: tuple, kind: str = "call", parent: TaskNode | None = None) -> TaskNode:
        self.seq += 1
        p = parent if parent is not None else self.current
        node = TaskNode(self.count, name, args, kind, p, self.seq)
        self.count += 1
        p.children.append(node)
        self.current = node
        return node

    def close(self, node: TaskNode, status: str, result: Any = None, fail: Any = None,
              resume: TaskNode | None = None) -> None:
        """End ``node``; the running node becomes ``resume`` (default: the node's parent)."""
        self.seq += 1
        node.end = self.seq
        node.status = status
        node.result = result
        if fail is not None:
            node.failure = fail
        elif status == "succeeded":
            node.failure = None  # a failure inside it was handled (its handler node records it)
        if resume is None:
            resume = node.parent if node.parent is not None else self.root
        self.current = resume

    def finish(self, status: str, fail: Any = None, result: Any = None) -> None:
        """Close the root when the whole program is done."""
        self.seq += 1
        self.root.result = result
        self.root.end = self.seq
        self.root.status = status
        self.root.failure = fail
