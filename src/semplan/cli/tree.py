"""A task tree as an indented tree people can read (``semplan show`` and ``semplan run --tree``).

Each task shows its resolved arguments, its status, how many simulated steps it took, the failure it
ended with, and for a failure handler how it ended (retry, return, or fall-through to the handlers
outside). Printing one needs no trace store: ``semplan run`` does not load it.
"""

from __future__ import annotations

from typing import Any

from rich.text import Text
from rich.tree import Tree

from semplan.cli.common import out
from semplan.plan.tasks import Status

STYLES = {Status.SUCCEEDED: "green", Status.FAILED: "bold red", Status.EVAPORATED: "yellow", Status.RUNNING: "cyan"}


def _short(text: str, width: int = 70) -> str:
    return text if len(text) <= width else text[:width - 3] + "..."


def node_label(node: dict[str, Any]) -> Text:
    """One line for a task: ``name(args)  status  N steps  failure  -> outcome``."""
    label = Text(overflow="fold")
    label.append(node["name"], style="bold")
    shown = list(node.get("args") or [])
    if node.get("kind") == "handler" and shown:
        shown = shown[1:]   # the failure's type is in the name already
    args = " ".join(shown)
    if args:
        label.append(" " + _short(args, 90), style="")
    status = node.get("status", "")
    label.append(f"  {status}", style=STYLES.get(status, ""))
    steps = node.get("steps") or 0
    if steps:
        label.append(f"  {steps} steps", style="dim")
    failure = node.get("failure")
    if failure:
        text = " ".join([failure["type"], *failure.get("args", [])])
        label.append(f"  ✗ {_short(text, 60)}", style="red")
    if node.get("outcome"):
        label.append(f"  → {node['outcome']}", style="magenta")
    return label


def task_tree(root: dict[str, Any], title: str | None = None) -> Tree:
    """A rich tree of a task tree in its JSON form (``TaskNode.to_json``)."""
    tree = Tree(Text(title) if title else node_label(root))
    stack: list[tuple[Tree, dict[str, Any]]] = [(tree, root)] if title is None else [
        (tree.add(node_label(root)), root)]
    while stack:
        branch, node = stack.pop()
        children = node.get("children") or []
        added = [(branch.add(node_label(c)), c) for c in children]
        stack.extend(reversed(added))
    return tree


def print_tree(root: dict[str, Any], title: str | None = None) -> None:
    """Print a task tree (its JSON form), wrapping long lines instead of cutting them."""
    out.print(task_tree(root, title), soft_wrap=False)
