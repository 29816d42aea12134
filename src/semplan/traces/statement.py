"""One SQL statement, found the way the database's own lexer finds it: a ``;`` counts only outside
strings (``'...'``, ``E'...'``), quoted names (``"..."``, and on SQLite ``[...]`` and `` `...` ``),
comments (``--`` to the line's end, ``/* */``, nested on PostgreSQL) and PostgreSQL's dollar quotes
(``$tag$ ... $tag$``). A query the store runs read-only must be one statement: a second one after a
``;`` is refused with its line and column before anything is sent (the database refuses it again:
PostgreSQL's extended protocol takes one statement, SQLite's driver one at a time)."""

from __future__ import annotations

import re

from semplan.errors import SemplanError

_DOLLAR = re.compile(r"\$([A-Za-z_\x80-\uffff][A-Za-z0-9_\x80-\uffff]*)?\$")


class StatementError(SemplanError, ValueError):
    """A query that is not exactly one statement (a second one, or an unclosed string or comment)."""

    def __init__(self, message: str, line: int, column: int) -> None:
        self.line, self.column = line, column
        super().__init__(f"query:{line}:{column}: {message}")


def single_statement(sql: str, dialect: str = "sqlite") -> str:
    """``sql`` without a final ``;`` (and what follows it, comments and blanks only); a second statement,
    or a string, quoted name or comment left open, is a ``StatementError`` at its line and column."""
    postgres = dialect == "postgresql"
    i, n = 0, len(sql)
    end: int | None = None    # where the first statement's ';' is
    while i < n:
        c = sql[i]
        if c == "-" and sql.startswith("--", i):
            j = sql.find("\n", i)
            i = n if j < 0 else j + 1
        elif c == "/" and sql.startswith("/*", i):
            i = _comment_end(sql, i, postgres)
        elif c in "'\"" or (not postgres and c in "[`"):
            backslashes = postgres and c == "'" and i > 0 and sql[i - 1] in "eE" and not _word_char(sql, i - 2)
            i = _quoted_end(sql, i, {"[": "]"}.get(c, c), backslashes)
        elif c == "$" and postgres and not _word_char(sql, i - 1) and (m := _DOLLAR.match(sql, i)):
            close = sql.find(m.group(0), m.end())
            if close < 0:
                raise _at(sql, i, "this dollar-quoted string is never closed")
            i = close + len(m.group(0))
        elif c == ";":
            if end is None:
                end = i
            i += 1
        else:
            if end is not None and not c.isspace():
                raise _at(sql, i, "a second statement starts here: a query is one statement")
            i += 1
    return (sql[:end] if end is not None else sql).strip()


def _word_char(sql: str, i: int) -> bool:
    return i >= 0 and (sql[i].isalnum() or sql[i] == "_")


def _comment_end(sql: str, start: int, nested: bool) -> int:
    depth, i = 0, start
    while i < len(sql):
        if sql.startswith("/*", i) and (nested or depth == 0):
            depth += 1
            i += 2
        elif sql.startswith("*/", i):
            depth -= 1
            i += 2
            if depth == 0:
                return i
        else:
            i += 1
    raise _at(sql, start, "this comment is never closed")


def _quoted_end(sql: str, start: int, quote: str, backslashes: bool) -> int:
    i = start + 1
    while i < len(sql):
        c = sql[i]
        if backslashes and c == "\\":
            i += 2
        elif c == quote:
            if sql.startswith(quote * 2, i) and quote != "]":
                i += 2   # a doubled quote stands for itself
            else:
                return i + 1
        else:
            i += 1
    raise _at(sql, start, "this quoted text is never closed")


def _at(sql: str, i: int, message: str) -> StatementError:
    before = sql[:i]
    return StatementError(message, before.count("\n") + 1, i - (before.rfind("\n") + 1) + 1)
