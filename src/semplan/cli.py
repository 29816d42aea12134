"""The ``semplan`` command.

Exit status: 0 success, 1 a plan failure escaped to the top, 2 bad input (read errors, bad usage).
"""

from __future__ import annotations

import io
import json
import sys
from importlib import resources
from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console
from rich.panel import Panel
from rich.syntax import Syntax

from semplan.lisp.errors import ReadError
from semplan.lisp.printer import to_string
from semplan.plan import PlanContext, evaluate, plan_language
from semplan.plan.program import EvalResult
from semplan.plan.tasks import TaskNode

app = typer.Typer(add_completion=False, no_args_is_help=True,
                  help="semplan: robot programs from semantic specifications, rules and projection.")
out = Console(highlight=False, soft_wrap=True)
err = Console(stderr=True, highlight=False, soft_wrap=True)


def bad_input(message: str) -> typer.Exit:
    """Report a user error (file, line, column where known) and exit with status 2."""
    err.print(f"[bold red]error:[/] {message}", markup=True)
    return typer.Exit(2)


def _read_source(file: Path | None, expr: str | None) -> tuple[str, str]:
    if (file is None) == (expr is None):
        raise bad_input("give a program FILE or -e EXPR (exactly one)")
    if expr is not None:
        return expr, "<expr>"
    assert file is not None
    try:
        return file.read_text(encoding="utf-8"), str(file)
    except OSError as e:
        raise bad_input(f"{file}: cannot read: {e.strerror}") from None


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


def report(result: EvalResult, as_json: bool, streamed: bool) -> None:
    """Print a run's result; exits 1 when a failure escaped."""
    if as_json:
        out.print(json.dumps(result.to_json(), indent=2), markup=False)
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


@app.command("eval")
def eval_command(
    file: Annotated[Path | None, typer.Argument(help="A plan-language program (.lisp).")] = None,
    expr: Annotated[str | None, typer.Option("-e", "--expr", help="Evaluate this expression instead.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print value, output, failure and task tree as JSON.")] = False,
    max_retries: Annotated[int, typer.Option(help="Retries allowed per with-failure-handling form.")] = 100,
) -> None:
    """Evaluate a plan-language program and print its value (or its failure and where it happened)."""
    text, name = _read_source(file, expr)
    ctx = PlanContext(plan_language(), output=None if as_json else _Tee(), max_retries=max_retries)
    try:
        result = evaluate(text, name, ctx)
    except ReadError as e:
        raise bad_input(e.describe()) from None
    report(result, as_json, streamed=not as_json)


class _Tee:
    """An output stream that writes through to stdout as the program runs and keeps a copy."""

    def __init__(self) -> None:
        self.parts: list[str] = []

    def write(self, text: str) -> int:
        self.parts.append(text)
        sys.stdout.write(text)
        sys.stdout.flush()
        return len(text)

    def getvalue(self) -> str:
        return "".join(self.parts)


def example_programs() -> list[tuple[str, str]]:
    """The example programs shipped in the package: (name, text), sorted by name."""
    folder = resources.files("semplan") / "data" / "examples"
    items = [(p.name, p.read_text(encoding="utf-8")) for p in folder.iterdir() if p.name.endswith(".lisp")]
    return sorted(items)


@app.command()
def demo() -> None:
    """Run the shipped example programs of the plan language and show what each printed and returned."""
    failed = 0
    for name, text in example_programs():
        out.print(Panel(Syntax(text.strip(), "lisp", theme="ansi_dark", word_wrap=True), title=name))
        result = evaluate(text, name, PlanContext(plan_language(), output=io.StringIO()))
        if result.output:
            out.print("[bold]output:[/]")
            out.print(result.output.rstrip("\n"), markup=False)
        if result.failure is None:
            out.print(f"[bold green]value:[/] {to_string(result.value)}")
        else:
            failed += 1
            out.print(f"[bold red]failure:[/] {result.failure.describe()} at {failure_path(result)}")
        tasks = sum(1 for _ in result.tasks.root.walk()) - 1
        handled = sum(1 for n in result.tasks.root.walk() if n.kind == "handler")
        out.print(f"[dim]{tasks} task-tree nodes, {handled} failures handled[/]\n")
    if failed:
        raise typer.Exit(1)


def main() -> None:
    """Console-script entry point."""
    app()


if __name__ == "__main__":
    main()
