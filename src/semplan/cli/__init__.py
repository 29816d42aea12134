"""The ``semplan`` command line."""

from semplan.cli import demo, explore, export, lang, language, report, rules, run, tree  # noqa: F401  (register the commands)
from semplan.cli.app import app
from semplan.cli.guard import guarded


def main() -> None:
    """Console-script entry point: the commands, behind the guard that turns a bug into a short message."""
    guarded(app)


__all__ = ["app", "main"]
