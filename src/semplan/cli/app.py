"""The typer application every command module registers on."""

import typer

app = typer.Typer(add_completion=False, no_args_is_help=True,
                  help="semplan: robot programs from semantic specifications, rules and projection.")
