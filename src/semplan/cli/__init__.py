"""The ``semplan`` command line (each command's module is loaded when that command runs)."""

from semplan.cli.app import app
from semplan.cli.guard import guarded


def main() -> None:
    """Console-script entry point: the commands, behind the guard that turns a bug into a short message."""
    guarded(app)


__all__ = ["app", "main"]
