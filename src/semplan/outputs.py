"""Writing a user's output files without ever destroying one: the text or file goes to a temporary
file beside the target and replaces it (``os.replace``) only once it is whole. If anything fails — a
full disk, a library's error, Ctrl-C — the temporary file is removed, the target is as it was, and the
error (``OutputError``) names the path. A target that exists and is not a regular file (``/dev/null``,
``/dev/full``, a pipe) gets the finished file's bytes written into it, and is never replaced or removed.
"""

from __future__ import annotations

import os
import stat
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Any

from semplan.errors import SemplanError

# what matplotlib writes (its FigureCanvasBase.filetypes), checked before the work is done
PLOT_FORMATS = ("png", "pdf", "svg", "svgz", "eps", "ps", "jpg", "jpeg", "tif", "tiff", "webp", "pgf", "raw",
                "rgba")


class OutputError(SemplanError, OSError):
    """An output file that could not be written; the target was left as it was."""

    def __init__(self, path: str | Path, reason: str) -> None:
        self.path, self.reason = str(path), reason
        super().__init__(f"{path}: cannot be written: {reason} (the file was left as it was)")

    def describe(self) -> str:
        return str(self)


def _reason(e: BaseException) -> str:
    if isinstance(e, OSError):
        return e.strerror or str(e)
    return f"{type(e).__name__}: {(str(e).splitlines() or [''])[0]}"


def _in_place(path: Path) -> bool:
    """A target that exists and is not a regular file: written as it is (a device, a pipe)."""
    try:
        return not stat.S_ISREG(os.stat(path).st_mode)
    except OSError:
        return False


@contextmanager
def replacing(path: str | Path) -> Iterator[Path]:
    """A temporary path beside ``path`` (with its suffix, so that libraries choose the same format) to
    write; it becomes ``path`` when the block ends without an error. An error in the block leaves the
    target untouched and is an ``OutputError`` naming it (a ``SemplanError`` passes as it is)."""
    target = Path(path)
    in_place = _in_place(target)
    # beside the target, so that the rename is atomic; a device or pipe gets a copy, once it is whole (a
    # library given the device itself may remove it on failure: pyarrow did, /dev/full)
    folder = Path(tempfile.gettempdir()) if in_place else target.parent if str(target.parent) else Path(".")
    try:
        fd, name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=f".tmp{target.suffix}", dir=folder)
    except OSError as e:
        raise OutputError(target, _reason(e)) from None
    os.close(fd)
    temporary = Path(name)
    try:
        yield temporary
        if in_place:
            _copy_into(temporary, target)
            temporary.unlink()
            return
        try:
            mode = stat.S_IMODE(os.stat(target).st_mode)
        except OSError:
            umask = os.umask(0)
            os.umask(umask)
            mode = 0o666 & ~umask
        os.chmod(temporary, mode)
        os.replace(temporary, target)
    except BaseException as e:
        try:
            temporary.unlink()
        except OSError:
            pass
        if isinstance(e, SemplanError | KeyboardInterrupt | SystemExit) or not isinstance(e, Exception):
            raise
        raise OutputError(target, _reason(e)) from None


def _copy_into(source: Path, target: Path) -> None:
    with open(source, "rb") as data, open(target, "wb") as out:
        while chunk := data.read(1 << 20):
            out.write(chunk)


@contextmanager
def open_output(path: str | Path, mode: str = "w", **kwargs: Any) -> Iterator[IO[Any]]:
    """``open(path, mode)`` for writing, through ``replacing``: the target changes only if the whole file
    was written and closed."""
    with replacing(path) as temporary:
        with open(temporary, mode, **kwargs) as handle:
            yield handle


def write_text(path: str | Path, text: str) -> None:
    """``text`` as the whole of the UTF-8 file ``path``, or an ``OutputError`` with the file as it was."""
    with open_output(path, "w", encoding="utf-8") as handle:
        handle.write(text)


def plot_format(path: str | Path) -> str | None:
    """The image format a plot file's suffix names, or ``None`` when it names none matplotlib writes."""
    suffix = Path(path).suffix.lower().lstrip(".")
    return suffix if suffix in PLOT_FORMATS else None


__all__ = ["PLOT_FORMATS", "OutputError", "open_output", "plot_format", "replacing", "write_text"]
