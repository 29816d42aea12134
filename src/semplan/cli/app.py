"""The typer application every command module registers on, and its global options."""

from typing import Annotated

import typer

from semplan.cli.common import bad_input, current_limits
from semplan.limits import limit_names, parse_limits

app = typer.Typer(add_completion=False, no_args_is_help=True,
                  help="semplan: robot programs from semantic specifications, rules and projection.")


@app.callback()
def options(
    ctx: typer.Context,
    limit: Annotated[list[str] | None, typer.Option(
        "--limit", help="Raise or lower a bound, NAME=VALUE (repeatable; before the command): "
                        + ", ".join(limit_names()) + ".")] = None,
) -> None:
    """semplan: robot programs from semantic specifications, rules and projection."""
    try:
        ctx.obj = parse_limits(limit or [])
    except ValueError as e:
        raise bad_input(str(e)) from None


__all__ = ["app", "current_limits"]
