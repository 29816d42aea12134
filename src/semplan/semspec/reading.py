"""Reading semspec files (``.semspec``): one ``[ ... ]`` literal, located errors."""

from __future__ import annotations

from pathlib import Path

from semplan.inputs import InputError, read_input
from semplan.lisp.errors import Failure, ReadError
from semplan.lisp.printer import to_string
from semplan.lisp.reader import iter_read
from semplan.lisp.types import Bracket
from semplan.semspec.semspec import DATA, Semspec, SemspecError, to_semspec


def read_semspec(text: str, file: str = "<semspec>") -> Semspec:
    """Read one semspec from ``text``; errors are ``ReadError`` with file, line and column."""
    forms = list(iter_read(text, file))
    if len(forms) != 1:
        line, col = (forms[1][1], forms[1][2]) if len(forms) > 1 else (1, 1)
        what = "found more than one expression" if forms else "found nothing"
        raise ReadError(f"expected exactly one semspec [(:key . value) ...], {what}", file, line, col,
                        _line(text, line))
    form, line, col = forms[0]
    if type(form) is not Bracket:
        raise ReadError(f"expected a semspec [(:key . value) ...], got {to_string(form)[:40]}", file, line, col,
                        _line(text, line))
    try:
        return to_semspec(form, DATA)
    except (SemspecError, Failure) as e:  # Failure: a malformed (defun ...) value
        message = getattr(e, "message", None) or str(e)
        raise ReadError(message, file, line, col, _line(text, line)) from None


def read_semspec_file(path: str | Path) -> Semspec:
    p = Path(path)
    try:
        text = read_input(p)
    except InputError as e:
        raise ReadError.from_input(e) from None
    return read_semspec(text, str(p))


def _line(text: str, line: int) -> str:
    lines = text.split("\n")
    return lines[line - 1] if 0 < line <= len(lines) else ""
