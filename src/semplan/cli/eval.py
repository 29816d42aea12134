"""``semplan eval``: a plan-language program evaluated, its value (or its failure and where) printed."""

from __future__ import annotations

import io
import sys
from pathlib import Path
from typing import Annotated

import typer

from semplan.cli.app import app
from semplan.cli.common import bad_input, current_limits, read_text
from semplan.cli.printing import print_result
from semplan.plan import PlanContext, evaluate, plan_language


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
    print_result(evaluate(text, name, plan_ctx), as_json, streamed=not as_json)


class _Tee(io.StringIO):
    """An output stream that writes through to stdout as the program runs and keeps a copy."""

    def write(self, text: str) -> int:
        sys.stdout.write(text)
        sys.stdout.flush()
        return super().write(text)
