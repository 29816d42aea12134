"""The ``semplan`` command line."""

from semplan.cli import demo, explore, lang, language, report, rules, run, tree  # noqa: F401  (register the commands)
from semplan.cli.app import app


def main() -> None:
    """Console-script entry point."""
    app()


__all__ = ["app", "main"]
