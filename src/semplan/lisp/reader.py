"""The reader: the paper's notation (Lisp lists, ``[ ]`` semspecs, ``?vars``, ``...``, ``,expr``) to data.

A small hand-written recursive-descent reader; every error names file, line and column.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from typing import Any

from semplan.inputs import InputError, read_input
from semplan.limits import DEFAULT_LIMITS, INTEGER_DIGITS, deep_stack
from semplan.lisp.errors import ReadError
from semplan.lisp.source import SourceMap
from semplan.lisp.types import (
    ELLIPSIS,
    FUNCTION,
    NIL,
    QUOTE,
    Bracket,
    DottedList,
    Keyword,
    KeywordVariable,
    Symbol,
    T,
    Unquote,
    Variable,
)

_DELIMITERS = set("()[]'`,;\"")
_INT = re.compile(r"[+-]?\d+\Z")
_FLOAT = re.compile(r"[+-]?(\d+\.\d*|\.\d+|\d+)([eE][+-]?\d+)?\Z")
_NAME = re.compile(r"[^\s()\[\]'`,;\"|#\\]+\Z")
_ESCAPES = {"n": "\n", "t": "\t", "r": "\r", '"': '"', "\\": "\\", "0": "\0"}
_CLOSERS = {"(": ")", "[": "]"}


class _Reader:
    def __init__(self, text: str, file: str, sources: SourceMap | None = None,
                 nesting: int = DEFAULT_LIMITS.nesting) -> None:
        if text.startswith("\ufeff"):   # a byte-order mark is not part of the text
            text = text[1:]
        self.text = text
        self.file = file
        self.nesting = nesting
        self.depth = 0
        self.sources = sources
        if sources is not None:
            sources.add_text(file, text)
        self.pos = 0
        self.lines = text.split("\n")
        self.line_starts = [0]
        for m in re.finditer("\n", text):
            self.line_starts.append(m.end())

    # -- positions and errors -------------------------------------------------
    def where(self, pos: int) -> tuple[int, int]:
        lo, hi = 0, len(self.line_starts) - 1
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if self.line_starts[mid] <= pos:
                lo = mid
            else:
                hi = mid - 1
        return lo + 1, pos - self.line_starts[lo] + 1

    def error(self, message: str, pos: int) -> ReadError:
        line, col = self.where(pos)
        src = self.lines[line - 1] if line - 1 < len(self.lines) else ""
        return ReadError(message, self.file, line, col, src)

    # -- scanning -------------------------------------------------------------
    def skip(self) -> None:
        text, n = self.text, len(self.text)
        while self.pos < n:
            c = text[self.pos]
            if c in " \t\r\n\f":
                self.pos += 1
            elif c == ";":
                end = text.find("\n", self.pos)
                self.pos = n if end < 0 else end
            else:
                return

    def at_end(self) -> bool:
        self.skip()
        return self.pos >= len(self.text)

    def read(self) -> Any:
        self.skip()
        if self.pos >= len(self.text):
            raise self.error("unexpected end of input: expected an expression", self.pos)
        start = self.pos
        c = self.text[start]
        if c in "([,'#":
            self.depth += 1
            if self.depth > self.nesting:
                raise self.error(f"nested more than {self.nesting} levels deep (--limit nesting=N raises it)", start)
            try:
                return self.read_nested(c, start)
            finally:
                self.depth -= 1
        if c in ")]":
            raise self.error(f"unexpected '{c}': no list is open here", start)
        if c == "`":
            raise self.error("backquote is not supported: use ,expr inside a consequent", start)
        if c == '"':
            return self.read_string()
        return self.read_atom()

    def read_nested(self, c: str, start: int) -> Any:
        """A list, a bracket, or a prefixed expression (``'x``, ``,x``, ``#'x``): one level deeper."""
        if c in "([":
            value = self.read_sequence(c)
            if self.sources is not None:
                line, col = self.where(start)
                self.sources.record(value, self.file, line, col)
            return value
        if c == "'":
            self.pos += 1
            return (QUOTE, self.read_after(start, "'"))
        if c == ",":
            self.pos += 1
            return Unquote(self.read_after(start, ","))
        if self.text.startswith("#'", start):
            self.pos += 2
            return (FUNCTION, self.read_after(start, "#'"))
        raise self.error("unexpected '#': only #'name is supported", start)

    def read_after(self, start: int, prefix: str) -> Any:
        self.skip()
        if self.pos >= len(self.text) or self.text[self.pos] in ")]":
            raise self.error(f"'{prefix}' must be followed by an expression", start)
        return self.read()

    def read_sequence(self, opener: str) -> Any:
        start = self.pos
        closer = _CLOSERS[opener]
        self.pos += 1
        items: list[Any] = []
        tail: Any = None
        dotted = False
        while True:
            self.skip()
            if self.pos >= len(self.text):
                raise self.error(f"unclosed '{opener}': expected '{closer}' before end of input", start)
            c = self.text[self.pos]
            if c in ")]":
                if c != closer:
                    raise self.error(f"'{c}' closes the '{opener}' opened at "
                                     f"{':'.join(map(str, self.where(start)))}: expected '{closer}'", self.pos)
                if dotted and tail is None:
                    raise self.error("expected an expression after '.'", self.pos)
                self.pos += 1
                break
            if dotted:
                raise self.error(f"expected '{closer}' after the expression following '.'", self.pos)
            if c == "." and self.is_lone_dot():
                if not items:
                    raise self.error("'.' needs an expression before it", self.pos)
                if opener == "[":
                    raise self.error("'.' is not allowed directly inside [ ]", self.pos)
                self.pos += 1
                self.skip()
                if self.pos < len(self.text) and self.text[self.pos] in ")]":
                    raise self.error("expected an expression after '.'", self.pos)
                tail = self.read()
                dotted = True
                continue
            items.append(self.read())
        if opener == "[":
            return Bracket(tuple(items))
        if dotted:
            if type(tail) is tuple:  # (a . (b c)) is (a b c)
                return tuple(items) + tail
            if isinstance(tail, DottedList):
                return DottedList(tuple(items) + tail.items, tail.tail)
            return DottedList(tuple(items), tail)
        return tuple(items)

    def is_lone_dot(self) -> bool:
        nxt = self.pos + 1
        return nxt >= len(self.text) or self.text[nxt] in " \t\r\n\f()[];\"'"

    def read_string(self) -> str:
        start = self.pos
        self.pos += 1
        out: list[str] = []
        text = self.text
        while True:
            if self.pos >= len(text):
                raise self.error("unterminated string: expected '\"'", start)
            c = text[self.pos]
            if c == '"':
                self.pos += 1
                return "".join(out)
            if c == "\\":
                if self.pos + 1 >= len(text):
                    raise self.error("unterminated string: expected '\"'", start)
                e = text[self.pos + 1]
                if e not in _ESCAPES:
                    raise self.error(f"unknown escape '\\{e}' in string: expected one of "
                                     "\\n \\t \\r \\\" \\\\ \\0", self.pos)
                out.append(_ESCAPES[e])
                self.pos += 2
                continue
            out.append(c)
            self.pos += 1

    def read_atom(self) -> Any:
        start = self.pos
        text = self.text
        n = len(text)
        while self.pos < n and text[self.pos] not in _DELIMITERS and not text[self.pos].isspace():
            self.pos += 1
        token = text[start:self.pos]
        if _INT.match(token):
            if len(token.lstrip("+-")) > INTEGER_DIGITS:
                raise self.error(f"an integer of more than {INTEGER_DIGITS} digits", start)
            return int(token)
        if _FLOAT.match(token):
            return float(token)
        if token == "...":
            return ELLIPSIS
        low = token.lower()
        if low == "nil":
            return NIL
        if low == "t":
            return T
        if token.startswith(":?"):
            return self.named(KeywordVariable, token[2:], start, ":?")
        if token.startswith(":"):
            if token == ":" and start + 1 < n and text[start + 1] in " \t":
                raise self.error("expected a keyword name right after ':' (write :actee, not : actee)", start)
            return self.named(Keyword, token[1:], start, ":")
        if token.startswith("?"):
            return self.named(Variable, token[1:], start, "?")
        if token.startswith("."):
            if set(token) == {"."}:
                raise self.error(f"unexpected '{token}': a dot belongs between a list's last two "
                                 "elements, '...' stands alone", start)
        return self.named(Symbol, token, start, "")

    def named(self, cls: type, name: str, start: int, prefix: str) -> Any:
        if not name:
            raise self.error(f"expected a name after '{prefix}'", start)
        if not _NAME.match(name) or name[0] in ":?":
            bad = next((ch for ch in name if ch in "|#\\:?" or not _NAME.match(ch)), name[0])
            raise self.error(f"unexpected character {bad!r} in name '{prefix}{name}'", start)
        return cls(name)


def read_all(text: str, file: str = "<input>", nesting: int = DEFAULT_LIMITS.nesting) -> list[Any]:
    """Read every top-level expression of ``text``; ``file`` names the source in errors; lists nested
    deeper than ``nesting`` are a ``ReadError``."""
    return [value for value, _, _ in iter_read(text, file, None, nesting)]


def read_located(text: str, file: str, sources: SourceMap, nesting: int = DEFAULT_LIMITS.nesting) -> list[Any]:
    """Like ``read_all``, recording in ``sources`` where every list was written."""
    return [value for value, _, _ in iter_read(text, file, sources, nesting)]


def iter_read(text: str, file: str = "<input>", sources: SourceMap | None = None,
              nesting: int = DEFAULT_LIMITS.nesting) -> Iterator[tuple[Any, int, int]]:
    """Yield each top-level expression with the line and column where it starts (every list's
    position goes into ``sources`` when given)."""
    reader = _Reader(text, file, sources, nesting)
    while not reader.at_end():
        line, col = reader.where(reader.pos)
        with deep_stack(4 * nesting + 2000):
            value = reader.read()
        yield value, line, col


def read(text: str, file: str = "<input>", nesting: int = DEFAULT_LIMITS.nesting) -> Any:
    """Read exactly one expression; trailing text is an error."""
    reader = _Reader(text, file, nesting=nesting)
    with deep_stack(4 * nesting + 2000):
        value = reader.read()
    if not reader.at_end():
        raise reader.error("unexpected text after the expression", reader.pos)
    return value


def read_file(path: str) -> list[Any]:
    """Read every expression of the file at ``path`` (within the file-size limit; not UTF-8, or
    unreadable, is a ``ReadError`` at the file)."""
    try:
        text = read_input(path)
    except InputError as e:
        raise ReadError.from_input(e) from None
    return read_all(text, str(path))
