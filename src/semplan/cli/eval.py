"""``semplan eval``: running a plan-language program (and the plan-language part of ``semplan demo``)."""

from __future__ import annotations

import io
import sys
from importlib import resources
from pathlib import Path
from typing import Annotated

import typer
from rich.panel import Panel
from rich.syntax import Syntax
from rich.text import Text

from semplan.cli.app import app
from semplan.cli.common import bad_input, current_limits, failure_path, out, read_text, report
from semplan.lisp.errors import ReadError
from semplan.lisp.printer import to_string
from semplan.plan import PlanContext, evaluate, plan_language
from semplan.plan.tasks import Kind


def _read_source(file: Path | None, expr: str | None, max_bytes: int | None = None) -> tuple[str, str]:
    if (file is None) == (expr is None):
        raise bad_input("give a program FILE or -e EXPR (exactly one)")
    if expr is not None:
        return expr, "<expr>"
    assert file is not None
    return read_text(file, max_bytes), str(file)


@app.command("eval")
def eval_command(
    ctx: typer.Context,
    file: Annotated[Path | None, typer.Argument(help="A plan-language program (.lisp).")] = None,
    expr: Annotated[str | None, typer.Option("-e", "--expr", help="Evaluate this expression instead.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print value, output, failure and task tree as JSON.")] = False,
    max_retries: Annotated[int, typer.Option(min=0, help="Retries allowed per with-failure-handling form.")] = 100,
) -> None:
    """Evaluate a plan-language program and print its value (or its failure and where it happened)."""
    limits = current_limits(ctx)
    text, name = _read_source(file, expr, limits.file_bytes)
    plan_ctx = PlanContext(plan_language(), output=None if as_json else _Tee(), max_retries=max_retries,
                           limits=limits)
    try:
        result = evaluate(text, name, plan_ctx)
    except ReadError as e:
        raise bad_input(e.describe()) from None
    report(result, as_json, streamed=not as_json)


class _Tee(io.StringIO):
    """An output stream that writes through to stdout as the program runs and keeps a copy."""

    def write(self, text: str) -> int:
        sys.stdout.write(text)
        sys.stdout.flush()
        return super().write(text)


def example_programs() -> list[tuple[str, str]]:
    """The example programs shipped in the package: (name, text), sorted by name."""
    folder = resources.files("semplan") / "data" / "examples"
    items = [(p.name, p.read_text(encoding="utf-8")) for p in folder.iterdir() if p.name.endswith(".lisp")]
    return sorted(items)


def plan_language_demo() -> None:
    """Run the shipped example programs of the plan language and show what each printed and returned."""
    failed = 0
    for name, text in example_programs():
        out.print(Panel(Syntax(text.strip(), "lisp", theme="ansi_dark", word_wrap=True), title=name))
        result = evaluate(text, name, PlanContext(plan_language(), output=io.StringIO()))
        if result.output:
            out.print("[bold]output:[/]")
            out.print(result.output.rstrip("\n"), markup=False)
        if result.failure is None:
            out.print(Text.assemble(("value: ", "bold green"), to_string(result.value)))
        else:
            failed += 1
            out.print(Text.assemble(("failure: ", "bold red"), f"{result.failure.describe()} at {failure_path(result)}"))
        tasks = sum(1 for _ in result.tasks.root.walk()) - 1
        handled = sum(1 for n in result.tasks.root.walk() if n.kind == Kind.HANDLER)
        out.print(f"[dim]{tasks} task-tree nodes, {handled} failures handled[/]\n")
    if failed:
        raise typer.Exit(1)
