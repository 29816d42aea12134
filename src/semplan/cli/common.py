"""What every ``semplan`` command shares: the consoles, bad-input exits, the bounds it runs under, a
user's input file read, an output file checked, JSON printed.

Exit status: 0 success, 1 a plan failure escaped to the top, 2 bad input (read, rule, semspec errors).
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import typer
from rich.console import Console
from rich.text import Text

from semplan.inputs import read_input
from semplan.limits import DEFAULT_LIMITS, Limits, deep_stack
from semplan.outputs import PLOT_FORMATS, plot_format

out = Console(highlight=False, soft_wrap=True)
err = Console(stderr=True, highlight=False, soft_wrap=True)


def bad_input(message: str) -> typer.Exit:
    """Report a user error (file, line, column where known) and return the exit with status 2."""
    err.print(Text.assemble(("error: ", "bold red"), message))
    return typer.Exit(2)


def current_limits(ctx: typer.Context | None) -> Limits:
    """The bounds a command runs under (``semplan --limit NAME=VALUE COMMAND ...``): the global
    options' value, which every command's context carries."""
    node: Any = ctx   # typer's context, then click's parents
    while node is not None:
        if isinstance(node.obj, Limits):
            return node.obj
        node = node.parent
    return DEFAULT_LIMITS


def read_text(path: Path, max_bytes: int | None = None) -> str:
    """A user's input file as text; unreadable, too large or not UTF-8 is an ``InputError`` naming the file
    (and the line and column of the first bad byte): the app exits 2. A UTF-8 byte-order mark is dropped."""
    return read_input(path, max_bytes if max_bytes is not None else DEFAULT_LIMITS.file_bytes)


def check_writable(path: Path | None, option: str) -> None:
    """Exit 2 now, before any work, if ``path`` (an output file) could not be written later."""
    if path is None:
        return
    folder = path.parent if str(path.parent) else Path(".")
    if path.is_dir():
        raise bad_input(f"{option} {path}: is a folder, expected a file name")
    if not folder.is_dir():
        raise bad_input(f"{option} {path}: the folder {folder} does not exist")
    if not os.access(folder, os.W_OK) or (path.exists() and not os.access(path, os.W_OK)):
        raise bad_input(f"{option} {path}: cannot be written (permission denied)")


def check_plot(path: Path | None, option: str) -> None:
    """``check_writable``, and exit 2 now if the file's suffix names no image format a plot can have."""
    check_writable(path, option)
    if path is not None and plot_format(path) is None:
        raise bad_input(f"{option} {path}: {('the suffix ' + repr(path.suffix)) if path.suffix else 'no suffix'} "
                        f"names no image format; expected one of {', '.join('.' + f for f in PLOT_FORMATS)}")


def print_json(data: object) -> None:
    """Indented JSON; very deep data (whose indentation would grow quadratically) on one line."""
    with deep_stack():   # a task tree as deep as --limit depth allows
        text = json.dumps(data, indent=2) if _depth(data) <= 100 else json.dumps(data, separators=(",", ":"))
    out.file.write(text + "\n")
    out.file.flush()


def _depth(data: object) -> int:
    """How deeply ``data`` nests (lists and objects), counted iteratively."""
    deepest, stack = 0, [(data, 1)]
    while stack:
        x, d = stack.pop()
        if isinstance(x, dict):
            x = list(x.values())
        if isinstance(x, list):
            deepest = max(deepest, d)
            stack.extend((v, d + 1) for v in x)
    return deepest
