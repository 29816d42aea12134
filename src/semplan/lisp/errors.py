"""Errors and non-local exits of the plan language.

``ReadError`` is a user's syntax error (file, line, column, caret snippet). ``Failure`` is a plan-language
condition: a typed failure with arguments, as CRAM signals them. ``Retry`` and ``Return`` are the
non-local exits of ``with-failure-handling``; they never escape to users.
"""

from __future__ import annotations

from typing import Any

from semplan.errors import SemplanError
from semplan.inputs import InputError
from semplan.lisp.printer import to_string
from semplan.lisp.types import Symbol


class ReadError(SemplanError):
    """A syntax error located at ``file:line:column``, with the offending line and a caret."""

    def __init__(self, message: str, file: str, line: int, column: int, source_line: str = "") -> None:
        self.message = message
        self.file = file
        self.line = line
        self.column = column
        self.source_line = source_line
        super().__init__(self.describe())

    @classmethod
    def from_input(cls, e: InputError) -> ReadError:
        """The same problem as a file that could not be read at all (too large, not UTF-8, unreadable)."""
        return cls(e.message, e.file, e.line or 1, e.column or 1)

    def describe(self) -> str:
        head = f"{self.file}:{self.line}:{self.column}: {self.message}"
        if not self.source_line:
            return head
        caret = " " * (self.column - 1) + "^"
        return f"{head}\n  {self.source_line}\n  {caret}"


class LispSignal(Exception):
    """Base of everything the language raises on purpose (failures and exits)."""


class Failure(LispSignal):
    """A typed plan failure: ``(fail TYPE ARG...)`` or a failure raised by a builtin.

    ``signalled`` is set once the failure has been offered to the handlers at its point of failure, so
    ``with-failure-handling`` forms do not offer it again while it unwinds; ``task_path`` is where.
    ``detail`` is for the person reading it (where the failing call was written, near names).
    """

    def __init__(self, type_: Symbol, args: tuple = (), message: str = "", detail: str = "") -> None:
        self.type = type_
        self.args_ = tuple(args)
        self.message = message
        self.detail = detail
        self.signalled = False
        self.task_path: tuple[str, ...] = ()
        super().__init__(self.describe())

    def describe(self) -> str:
        parts = [self.type.name] + [to_string(a) for a in self.args_]
        text = " ".join(parts)
        if self.message and not self.args_:
            text = f"{text}: {self.message}"
        if self.detail:
            text = f"{text} ({self.detail})"
        return text

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"type": self.type.name, "args": [to_string(a) for a in self.args_]}
        if self.detail:
            out["detail"] = self.detail
        return out


class Retry(LispSignal):
    """``(retry)``: unwind to the ``with-failure-handling`` form identified by ``frame`` and re-run it."""

    def __init__(self, frame: object) -> None:
        self.frame = frame
        super().__init__("retry")


class Return(LispSignal):
    """``(return [value])``: leave the ``with-failure-handling`` form ``frame`` with ``value``."""

    def __init__(self, frame: object, value: Any) -> None:
        self.frame = frame
        self.value = value
        super().__init__("return")


def failure(type_name: str, *args: Any, message: str = "", detail: str = "") -> Failure:
    """Build a failure of the named type (a convenience for builtins)."""
    return Failure(Symbol(type_name), args, message, detail)
