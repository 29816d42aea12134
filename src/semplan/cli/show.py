"""``semplan show RUN-ID`` and ``semplan run --tree``: a task tree as an indented tree people can read.

Each task shows its resolved arguments, its status, how many simulated steps it took, the failure it
ended with, and for a failure handler how it ended (retry, return, or fall-through to the handlers
outside).
"""

from __future__ import annotations

from typing import Annotated, Any

import typer
from rich.text import Text
from rich.tree import Tree

from semplan.cli.app import app
from semplan.cli.common import bad_input, out, print_json
from semplan.plan.tasks import Status
from semplan.traces.store import DEFAULT_URL, StoreError, TraceStore, tree_from_rows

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


@app.command("show")
def show_command(
    run_id: Annotated[int, typer.Argument(help="A run's id in the trace store (semplan query "
                                                "\"SELECT id, seed, pattern FROM runs\").")],
    db: Annotated[str, typer.Option(help="SQLAlchemy URL of the trace store.")] = DEFAULT_URL,
    as_json: Annotated[bool, typer.Option("--json", help="Print the task tree as JSON.")] = False,
) -> None:
    """Print a stored run's task tree: each task's arguments, status, simulated steps, failures and
    which handler took them."""
    try:
        store = TraceStore(db, readonly=True)
    except StoreError as e:
        raise bad_input(e.describe()) from None
    try:
        run = store.run_row(run_id)
        if run is None:
            raise bad_input(f"run {run_id}: no such run in {db}")
        root = tree_from_rows(store.task_rows(run_id))
    finally:
        store.close()
    if root is None:
        raise bad_input(f"run {run_id}: no task tree stored")
    if as_json:
        print_json({"run": run_id, "seed": run["seed"], "tasks": root})
        return
    title = (f"run {run_id}: seed {run['seed']}, {run['status']}, {run['distance'] or 0:.1f} m, "
             f"tray loads {run['pattern'] or '-'}")
    print_tree(root, title)
