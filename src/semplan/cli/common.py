"""What every ``semplan`` command shares: the consoles, bad-input exits, printing a run's result.

Exit status: 0 success, 1 a plan failure escaped to the top, 2 bad input (read, rule, semspec errors).
"""

from __future__ import annotations

import json
from pathlib import Path

import typer
from rich.console import Console
from rich.text import Text

from semplan.lisp.printer import to_string
from semplan.plan.program import EvalResult
from semplan.plan.tasks import TaskNode

out = Console(highlight=False, soft_wrap=True)
err = Console(stderr=True, highlight=False, soft_wrap=True)


def bad_input(message: str) -> typer.Exit:
    """Report a user error (file, line, column where known) and return the exit with status 2."""
    err.print(Text.assemble(("error: ", "bold red"), message))
    return typer.Exit(2)


def read_text(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8")
    except OSError as e:
        raise bad_input(f"{path}: cannot read: {e.strerror}") from None


def failure_path(result: EvalResult) -> str:
    """The task-tree path where the escaping failure was signalled."""
    if result.failure is None:
        return ""
    path = result.failure.task_path or _deepest_failed(result.tasks.root).path()
    return " > ".join(path)


def _deepest_failed(node: TaskNode) -> TaskNode:
    for child in reversed(node.children):
        if child.status == "failed":
            return _deepest_failed(child)
    return node


def print_json(data: object) -> None:
    out.print(json.dumps(data, indent=2), markup=False)


def report(result: EvalResult, as_json: bool, streamed: bool, extra: dict | None = None) -> None:
    """Print a run's result (``extra`` fields go first in the JSON); exits 1 when a failure escaped."""
    if as_json:
        print_json({**(extra or {}), **result.to_json()})
    else:
        if not streamed and result.output:
            out.print(result.output, end="", markup=False)
        if result.failure is None:
            out.print(to_string(result.value), markup=False)
        else:
            err.print(f"failure: {result.failure.describe()}", markup=False)
            err.print(f"    at: {failure_path(result)}", markup=False)
    if result.failure is not None:
        raise typer.Exit(1)
