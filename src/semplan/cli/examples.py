"""The plan language's example programs, shipped in the package: run, and shown with what each printed
and returned (``semplan demo --plan-language``)."""

from __future__ import annotations

import io
from importlib import resources

import typer
from rich.panel import Panel
from rich.syntax import Syntax
from rich.text import Text

from semplan.cli.common import out
from semplan.cli.printing import failure_path
from semplan.lisp.printer import to_string
from semplan.plan import PlanContext, evaluate, plan_language
from semplan.plan.tasks import Kind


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
