"""Where code was written: the file, line and column of each list the reader read, for messages that
point at a call (``my.rules:12:20``) long after reading.
"""

from __future__ import annotations

import re
from typing import Any

from semplan.lisp.types import Symbol

_DELIMITERS = r"\s()\[\]'`,;\""


class SourceMap:
    """Positions of read lists, found by identity (the map keeps each list alive, so an id is never
    reused), and the call sites of each head name (for code that was copied, as consequents are)."""

    def __init__(self) -> None:
        self._at: dict[int, tuple[Any, str]] = {}
        self._calls: dict[str, list[str]] = {}
        self._texts: dict[str, str] = {}

    def add_text(self, file: str, text: str) -> None:
        """Keep a file's text, so that atoms (which are not recorded) can be found in it."""
        self._texts[file] = text

    def find(self, token: str, after: str) -> str:
        """Where ``token`` is first written at or after the place ``after`` (``file:line:col``) in the same
        file, as a whole word; ``after`` itself when the text is not known or has no such word."""
        file, line, col = split_where(after)
        text = self._texts.get(file)
        if text is None or line < 1:
            return after
        lines = text.split("\n")
        start = sum(len(x) + 1 for x in lines[:line - 1]) + col - 1
        found = re.compile(rf"(?<![^{_DELIMITERS}]){re.escape(token)}(?![^{_DELIMITERS}])",
                           re.IGNORECASE).search(text, start)
        if found is None:
            return after
        at = found.start()
        line = text.count("\n", 0, at) + 1
        return f"{file}:{line}:{at - (text.rfind(chr(10), 0, at) + 1) + 1}"

    def record(self, form: Any, file: str, line: int, col: int) -> None:
        if not form:
            return   # the empty list is one shared object: it has no one place
        where = f"{file}:{line}:{col}"
        self._at[id(form)] = (form, where)
        if type(form) is tuple and form and type(form[0]) is Symbol:
            self._calls.setdefault(form[0].name, []).append(where)

    def where(self, form: Any) -> str | None:
        """``file:line:col`` of ``form`` if it was read (not copied), else ``None``."""
        found = self._at.get(id(form))
        return found[1] if found is not None and found[0] is form else None

    def calls(self, name: str) -> list[str]:
        """Every place a list headed by ``name`` was written, in reading order."""
        return list(self._calls.get(name, ()))


def split_where(where: str) -> tuple[str, int, int]:
    """``file:line:col`` as its parts (line and column 0 when it names no place in a file)."""
    parts = where.rsplit(":", 2)
    try:
        return parts[0], int(parts[1]), int(parts[2])
    except (IndexError, ValueError):
        return where, 0, 0


__all__ = ["SourceMap", "split_where"]
