"""The data the plan language reads, evaluates and prints.

Lists are Python tuples (``nil`` is the empty tuple), numbers and strings are Python's own; everything
else the paper's notation needs (symbols, keywords, ``?variables``, ``:?keyword-variables``, ``,expr``,
dotted pairs, ``[ ]`` semspec literals and designators) has a small immutable class here.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

NIL: tuple = ()


class Symbol:
    """An interned, case-insensitive name (``cup``, ``go-to``, ``*grasp-strength*``)."""

    __slots__ = ("name",)
    name: str
    _table: dict[str, Symbol] = {}

    def __new__(cls, name: str) -> Symbol:
        name = name.lower()
        table = cls._table  # each subclass declares its own intern table
        found = table.get(name)
        if found is None:
            found = super().__new__(cls)
            found.name = name
            table[name] = found
        return found

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.name!r})"

    def __reduce__(self) -> tuple:
        return (type(self), (self.name,))

    @property
    def is_dynamic(self) -> bool:
        """True for ``*earmuffed*`` names, which are dynamically scoped."""
        n = self.name
        return len(n) > 2 and n[0] == "*" and n[-1] == "*"


class Keyword(Symbol):
    """A self-evaluating ``:name``; in semspecs keys are keywords."""

    __slots__ = ()
    _table: dict[str, Symbol] = {}


class Variable(Symbol):
    """A pattern variable ``?name`` (bound by unification)."""

    __slots__ = ()
    _table: dict[str, Symbol] = {}


class KeywordVariable(Symbol):
    """``:?name``: a keyword whose name is the value of the variable ``?name``."""

    __slots__ = ()
    _table: dict[str, Symbol] = {}

    @property
    def variable(self) -> Variable:
        return Variable(self.name)


T = Symbol("t")
ELLIPSIS = Symbol("...")
QUOTE = Symbol("quote")
FUNCTION = Symbol("function")


@dataclass(frozen=True, slots=True)
class DottedList:
    """An improper list ``(a b . tail)``; ``(k . v)`` is ``DottedList((k,), v)``."""

    items: tuple
    tail: Any

    def __post_init__(self) -> None:
        if not self.items:
            raise ValueError("a dotted list needs at least one element before the dot")


@dataclass(frozen=True, slots=True)
class Unquote:
    """``,expr``: evaluate ``expr`` when the enclosing consequent is instantiated."""

    expr: Any


@dataclass(frozen=True, slots=True)
class Bracket:
    """A ``[ ... ]`` literal as read; the semspec layer turns it into a ``Semspec``."""

    items: tuple


@dataclass(frozen=True, slots=True)
class Designator:
    """A CRAM designator: a kind (``object``, ``location``, ``motion``, ``action``) and properties.

    ``properties`` is a tuple of ``(key, value...)`` tuples in written order, e.g.
    ``(an object (type cup))`` is ``Designator("an", Symbol("object"), ((Symbol("type"), Symbol("cup")),))``.
    """

    article: str
    kind: Symbol
    properties: tuple

    def get(self, key: str, default: Any = None) -> Any:
        """The (first) value of property ``key``, or ``default``."""
        for prop in self.properties:
            if prop[0].name == key:
                return prop[1] if len(prop) == 2 else prop[1:]
        return default


def is_true(value: Any) -> bool:
    """Lisp truth: everything except ``nil`` (the empty tuple) is true."""
    return not (type(value) is tuple and not value)


def lisp_bool(flag: bool) -> Any:
    return T if flag else NIL


def equal(a: Any, b: Any) -> bool:
    """Structural equality (``equal``); numbers compare by value and type family."""
    return type(a) is type(b) and a == b or (type(a) in (int, float) and type(b) in (int, float) and a == b)


