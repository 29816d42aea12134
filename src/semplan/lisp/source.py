"""Where code was written: the file, line and column of each list the reader read, for messages that
point at a call (``my.rules:12:20``) long after reading.
"""

from __future__ import annotations

from typing import Any

from semplan.lisp.types import Symbol


class SourceMap:
    """Positions of read lists, found by identity (the map keeps each list alive, so an id is never
    reused), and the call sites of each head name (for code that was copied, as consequents are)."""

    def __init__(self) -> None:
        self._at: dict[int, tuple[Any, str]] = {}
        self._calls: dict[str, list[str]] = {}

    def record(self, form: Any, file: str, line: int, col: int) -> None:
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

    def update(self, other: SourceMap) -> None:
        """Add what ``other`` recorded."""
        self._at.update(other._at)
        for name, sites in other._calls.items():
            self._calls.setdefault(name, []).extend(sites)


__all__ = ["SourceMap"]
