"""The typer application every command module registers on, its global options, and the table of
commands: a command's module is imported only when that command runs (or shows its own help), so
``semplan --help`` and the light commands do not load PyBullet, SQLAlchemy or matplotlib."""

import importlib
from typing import Annotated, Any

import typer
import typer.main
from typer.core import TyperCommand, TyperGroup

from semplan.cli.common import bad_input, current_limits
from semplan.errors import SemplanError
from semplan.limits import bounded_memory, limit_names, memory_exhausted, parse_limits

# name -> (the module that defines it, its one-line help for ``semplan --help``)
COMMANDS: dict[str, tuple[str, str]] = {
    "run": ("semplan.cli.run", "Run a sentence, a semspec (-f, interpreted by the rules) or a program "
                               "(--program) in a scene."),
    "parse": ("semplan.cli.parse", "Parse an English instruction into GUM semspecs: every reading of it."),
    "interpret": ("semplan.cli.interpret", "Rewrite a semspec with interpretation rules into an executable program "
                                       "and print its listing."),
    "rules": ("semplan.cli.interpret", "Work with rule files."),
    "eval": ("semplan.cli.eval", "Evaluate a plan-language program and print its value (or its failure and "
                                 "where it happened)."),
    "explore": ("semplan.cli.explore", "Project many seeded runs (and parameter values), store every trace, and "
                                       "summarize them."),
    "query": ("semplan.cli.query", "Ask the trace store (opened read-only): SQL, or a named question about one "
                                     "exploration."),
    "export": ("semplan.cli.export", "Write all rows of an exploration's runs (or tasks, events), typed, as "
                                     "CSV, JSON lines or Parquet."),
    "show": ("semplan.cli.show", "Print a stored run's task tree: arguments, status, simulated steps, "
                                 "failures and handlers."),
    "report": ("semplan.cli.report", "Write one self-contained HTML page of an exploration (no network "
                                     "needed to view it)."),
    "optimize": ("semplan.cli.optimize", "Search parameter values with Optuna (each trial projects many seeds), "
                                         "write the best and confirm them on fresh seeds."),
    "learn": ("semplan.cli.learn", "Project every candidate program of the sentences and learn rule score "
                                      "adjustments from them."),
    "demo": ("semplan.cli.demo", "The paper's experiment (section 4.2): Table 1, the 2+2 against 3+1 test, "
                                 "the no-tray baseline and the follow-up."),
    "store": ("semplan.cli.storage", "Look after the trace store: list explorations, remove one (rm NAME --yes), "
                                     "vacuum."),
    "bench": ("semplan.cli.bench", "Measure the performance figures beside their targets (met / not met), "
                                     "with the PyBullet floor."),
}


class LazyCommands(TyperGroup):
    """The ``semplan`` group: lists every command from ``COMMANDS`` and builds a command from its module
    only when it is asked for (the listing in ``--help`` uses the one-line helps)."""

    listing = False

    def list_commands(self, ctx: Any) -> list[str]:
        return list(COMMANDS)

    def get_command(self, ctx: Any, cmd_name: str) -> Any:
        if cmd_name in self.commands:
            return self.commands[cmd_name]
        if cmd_name not in COMMANDS:
            return None
        module, summary = COMMANDS[cmd_name]
        if self.listing:
            return TyperCommand(name=cmd_name, help=summary)
        importlib.import_module(module)   # its decorators register the command on ``app``
        command = _command(cmd_name, self.rich_markup_mode)
        self.commands[cmd_name] = command
        return command

    def invoke(self, ctx: Any) -> Any:
        """Run the command; bad input found however deep (a ``SemplanError``) is its message and exit 2,
        as the guard would make it, also when the app is called in-process (tests, scripts)."""
        try:
            return super().invoke(ctx)
        except SemplanError as e:
            raise bad_input(e.describe()) from None
        except MemoryError:   # past --limit memory, outside a run (which signals memory-exhausted itself)
            limits = current_limits(ctx)
            raise bad_input(memory_exhausted(limits.memory).describe()) from None

    def format_help(self, ctx: Any, formatter: Any) -> None:
        self.listing = True
        try:
            super().format_help(ctx, formatter)
        finally:
            self.listing = False


def _command(name: str, markup: Any) -> Any:
    """The click command (or group) ``name`` that a command module registered on ``app``."""
    for info in app.registered_commands:
        if (info.name or (info.callback and typer.main.get_command_name(info.callback.__name__))) == name:
            return typer.main.get_command_from_info(info, pretty_exceptions_short=app.pretty_exceptions_short,
                                                    rich_markup_mode=markup)
    for group in app.registered_groups:
        if group.name == name:
            return typer.main.get_group_from_info(group, pretty_exceptions_short=app.pretty_exceptions_short,
                                                  suggest_commands=True, rich_markup_mode=markup)
    raise LookupError(f"{COMMANDS[name][0]} defines no command {name!r}")


app = typer.Typer(cls=LazyCommands, add_completion=False, no_args_is_help=True,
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
    ctx.with_resource(bounded_memory(ctx.obj.memory))   # the command, and the workers it forks


__all__ = ["COMMANDS", "app", "current_limits"]
