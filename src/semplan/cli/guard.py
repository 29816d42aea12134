"""The top-level guard: an exception no command expected becomes a short message, "please report",
and a log file with the full traceback (exit status 3); a traceback never reaches the screen."""

from __future__ import annotations

import os
import sys
import tempfile
import time
import traceback
from collections.abc import Callable
from pathlib import Path

from rich.console import Console
from rich.text import Text

from semplan.errors import SemplanError

ISSUES = "https://github.com/semplan/semplan/issues"


def log_folder() -> Path:
    """Where crash logs go: ``$SEMPLAN_LOG_DIR``, else ``$XDG_CACHE_HOME/semplan`` (``~/.cache/semplan``)."""
    given = os.environ.get("SEMPLAN_LOG_DIR")
    if given:
        return Path(given)
    cache = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(cache) / "semplan"


def write_log(error: BaseException) -> Path:
    """Write ``error``'s traceback and the command line to a new log file; its path (a temporary folder
    when the log folder cannot be written)."""
    text = (f"semplan {' '.join(sys.argv[1:])}\n{time.strftime('%Y-%m-%d %H:%M:%S')}\n\n"
            + "".join(traceback.format_exception(error)))
    name = f"crash-{time.strftime('%Y%m%d-%H%M%S')}-{os.getpid()}.log"
    for folder in (log_folder(), Path(tempfile.gettempdir())):
        try:
            folder.mkdir(parents=True, exist_ok=True)
            path = folder / name
            path.write_text(text, encoding="utf-8")
            return path
        except OSError:
            continue
    return Path("(no log: no folder could be written)")


def guarded(command: Callable[[], object]) -> None:
    """Run ``command`` (the typer app); exit 2 with its message on a ``SemplanError`` no command caught
    (bad input, however deep it was found), 3 with a short message on an unexpected exception, 130 on
    Ctrl-C, 0 quietly when standard output is closed early."""
    try:
        command()
    except SemplanError as e:
        Console(stderr=True, highlight=False, soft_wrap=True).print(Text(f"error: {e.describe()}"))
        sys.exit(2)
    except BrokenPipeError:   # standard output was closed by its reader (semplan ... | head): not an error
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        sys.exit(0)
    except KeyboardInterrupt:
        Console(stderr=True).print("interrupted")
        sys.exit(130)
    except Exception as e:  # the guard: anything no command expected
        sys.setrecursionlimit(max(sys.getrecursionlimit(), 1000))
        path = write_log(e)
        first = (str(e).splitlines() or [""])[0][:300]
        err = Console(stderr=True, highlight=False, soft_wrap=True)
        err.print(Text.assemble(("internal error: ", "bold red"), f"{type(e).__name__}: {first}"))
        err.print(Text(f"This is a bug in semplan, not in your input. Please report it at {ISSUES} with the "
                       f"log {path} (it holds the full traceback)."))
        sys.exit(3)
