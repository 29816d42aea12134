"""Semspecs: immutable key-value descriptions of an instruction (paper section 2.1).

A ``Semspec`` maps GUM keys to values (symbols, numbers, strings, lists, semspecs, designators,
function objects). Keys are unique and canonical (case- and hyphen-insensitive); equality ignores
order; printing keeps the written order: ``[(:actee . table) (:client . [(:quantity . 2)])]``.

The same class holds rule patterns: ``open`` is a trailing ``...``, a ``nil`` value means "key absent"
in an antecedent, and values may be ``FunctionPattern`` / ``FunctionTemplate`` / ``Unquote``.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any

from semplan.errors import SemplanError
from semplan.lisp.functions import Function, LambdaList, parse_lambda_list
from semplan.lisp.printer import to_string
from semplan.lisp.types import (
    ELLIPSIS,
    NIL,
    Bracket,
    Designator,
    DottedList,
    Keyword,
    Symbol,
)
from semplan.plan.designators import is_designator_form
from semplan.semspec.ontology import key as canonical_key


class SemspecError(SemplanError, ValueError):
    """A malformed semspec literal (the caller adds file and line)."""


class Semspec:
    """An immutable mapping from keys to values, in written order."""

    __slots__ = ("_pairs", "_map", "open", "_hash")

    def __init__(self, pairs: Any = (), open: bool = False) -> None:
        items = tuple(pairs.items()) if isinstance(pairs, dict) else tuple(pairs)
        seen: dict[Keyword, Any] = {}
        for k, v in items:
            if type(k) is not Keyword:
                raise SemspecError(f"semspec keys are keywords like :actee, not {_show(k)}")
            k = canonical_key(k.name)
            if k in seen:
                raise SemspecError(f"key :{k.name} appears twice (keys in a semspec are unique)")
            seen[k] = v
        self._pairs = tuple(seen.items())
        self._map = seen
        self.open = open
        self._hash: int | None = None

    # -- mapping -------------------------------------------------------------
    def __getitem__(self, k: Keyword | str) -> Any:
        return self._map[_k(k)]

    def get(self, k: Keyword | str, default: Any = None) -> Any:
        return self._map.get(_k(k), default)

    def __contains__(self, k: object) -> bool:
        return isinstance(k, Keyword | str) and _k(k) in self._map

    def __iter__(self) -> Iterator[Keyword]:
        return iter(self._map)

    def __len__(self) -> int:
        return len(self._pairs)

    def keys(self) -> tuple[Keyword, ...]:
        return tuple(k for k, _ in self._pairs)

    def items(self) -> tuple[tuple[Keyword, Any], ...]:
        return self._pairs

    def values(self) -> tuple[Any, ...]:
        return tuple(v for _, v in self._pairs)

    @property
    def by_key(self) -> Mapping[Keyword, Any]:
        """The values by canonical key, read-only: lookups by a key already canonical (as unification
        does for every pair) without re-canonicalizing it."""
        return self._map

    # -- functional updates ----------------------------------------------------
    def set(self, k: Keyword | str, value: Any) -> Semspec:
        """A copy with ``k`` set (kept in place if present, else appended)."""
        kk = _k(k)
        pairs = [(x, value if x is kk else v) for x, v in self._pairs]
        if kk not in self._map:
            pairs.append((kk, value))
        return Semspec(pairs, self.open)

    def without(self, k: Keyword | str) -> Semspec:
        kk = _k(k)
        return Semspec([(x, v) for x, v in self._pairs if x is not kk], self.open)

    @property
    def executable(self) -> bool:
        """True for a final semspec: one with the non-GUM key ``:fn`` (and ``:args``; as every nil value,
        an empty argument list is absent)."""
        return "fn" in self

    # -- equality and printing ---------------------------------------------------
    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Semspec):
            return NotImplemented
        return self.open == other.open and self._map == other._map

    def __hash__(self) -> int:
        if self._hash is None:
            self._hash = hash((frozenset(self._map), self.open, len(self._map)))
        return self._hash

    def __repr__(self) -> str:
        return f"Semspec({to_string(self)})"

    def to_lisp(self) -> Bracket:
        items: list[Any] = [pair_form(k, v) for k, v in self._pairs]
        if self.open:
            items.append(ELLIPSIS)
        return Bracket(tuple(items))


def _k(k: Keyword | str) -> Keyword:
    return canonical_key(k.name if isinstance(k, Keyword) else k)


def pair_form(k: Keyword, v: Any) -> Any:
    """How a pair prints so that it reads back: ``(:k . v)``, or ``(:k (x))`` for a one-element list."""
    if type(v) is tuple and len(v) == 1:
        return (k, v)
    if type(v) is tuple and not v:
        return (k, NIL)
    return DottedList((k,), v)


@dataclass(frozen=True)
class FunctionPattern:
    """``(defun NAME (PARAMS) ...)`` in an antecedent: matches a function object by name and signature."""

    name: Any
    params: LambdaList

    def to_lisp(self) -> tuple:
        return (Symbol("defun"), self.name, self.params.source, ELLIPSIS)


@dataclass(frozen=True)
class FunctionTemplate:
    """``(defun NAME (PARAMS) BODY...)`` or ``(lambda (PARAMS) BODY...)`` (``name`` is ``None``) in a
    consequent: instantiated into a new function object that closes over the rule's bindings."""

    name: Any
    params: Any
    body: tuple
    form: Any = field(default=None, compare=False, repr=False)   # the form as read (where it was written)

    def to_lisp(self) -> tuple:
        if self.name is None:
            return (Symbol("lambda"), self.params) + self.body
        return (Symbol("defun"), self.name, self.params) + self.body


@dataclass(frozen=True)
class FunctionReference:
    """``(function NAME)`` in a consequent: the function object of that name (one the antecedent
    matched, one the same consequent builds, or a knowledge or builtin function)."""

    name: Any

    def to_lisp(self) -> tuple:
        return (Symbol("function"), self.name)


def _show(x: Any) -> str:
    return to_string(x)


# -- from read data to semspecs ------------------------------------------------------

DATA, ANTECEDENT, CONSEQUENT = "data", "antecedent", "consequent"
_DEFUN = Symbol("defun")
_LAMBDA = Symbol("lambda")
_FUNCTION = Symbol("function")


def split_pair(item: Any) -> tuple[Keyword, Any] | None:
    """``(:k . v)`` → (k, v); ``(:k v)`` → (k, v); ``(:k a b)`` (read from ``(:k . (a b))``) → (k, (a b))."""
    if type(item) is DottedList and type(item.items[0]) is Keyword:
        if len(item.items) == 1:
            return item.items[0], item.tail
        return item.items[0], DottedList(item.items[1:], item.tail)  # (:k . (:j . v)) read as (:k :j . v)
    if type(item) is tuple and item and type(item[0]) is Keyword:
        if len(item) == 1:
            return item[0], NIL
        if len(item) == 2:
            return item[0], item[1]
        return item[0], item[1:]
    return None


def _is_pair(x: Any) -> bool:
    return ((type(x) is DottedList and type(x.items[0]) is Keyword)
            or (type(x) is tuple and len(x) >= 2 and type(x[0]) is Keyword))


def is_pair_list(value: Any) -> bool:
    """A list of ``(:k . v)`` pairs (the paper writes manners that way) is a semspec."""
    return (type(value) is tuple and bool(value) and all(x is ELLIPSIS or _is_pair(x) for x in value)
            and any(x is not ELLIPSIS for x in value))


def to_semspec(form: Any, mode: str = DATA) -> Semspec:
    """Build a semspec from a read ``[...]`` literal (or a list of pairs), in one of three modes.

    ``data``: a semspec to interpret (``defun`` forms become function objects; no variables or ``...``).
    ``antecedent``: a pattern (``defun`` forms become ``FunctionPattern``).
    ``consequent``: a template (``defun`` forms become ``FunctionTemplate``).
    """
    if type(form) is Bracket:
        items = form.items
    elif is_pair_list(form):
        items = form
    elif type(form) is DottedList and split_pair(form) is not None:
        items = (form,)
    else:
        raise SemspecError(f"expected a semspec [(:key . value) ...], got {_show(form)}")
    pairs = []
    open_ = False
    for item in items:
        if item is ELLIPSIS:
            if mode == DATA:
                raise SemspecError("'...' belongs in rule patterns, not in a semspec to interpret")
            open_ = True
            continue
        pair = split_pair(item)
        if pair is None:
            raise SemspecError(f"expected a pair (:key . value), got {_show(item)}")
        k, v = pair
        v = convert_value(v, mode)
        if mode == DATA and v == NIL:
            continue  # a key with value nil is absent
        pairs.append((k, v))
    return Semspec(pairs, open_)


def convert_value(v: Any, mode: str) -> Any:
    """Semspecs, designators and function objects inside a semspec value."""
    t = type(v)
    if t is Bracket or is_pair_list(v) or (t is DottedList and split_pair(v) is not None):
        return to_semspec(v, mode)
    if t is tuple and v:
        if v[0] is _DEFUN:
            return _function_value(v, mode)
        if v[0] is _LAMBDA and mode != ANTECEDENT:
            return _lambda_value(v, mode)
        if v[0] is _FUNCTION and mode == CONSEQUENT:
            if len(v) != 2:
                raise SemspecError(f"expected (function NAME), got {_show(v)}")
            return FunctionReference(v[1])
        designator = as_designator(v)
        if designator is not None:
            return designator
        return tuple(convert_value(x, mode) for x in v)
    return v


def _function_value(form: tuple, mode: str) -> Any:
    if len(form) < 3 or not isinstance(form[1], Symbol):
        raise SemspecError(f"expected (defun NAME (PARAMS) BODY...), got {_show(form)}")
    if mode == ANTECEDENT:
        if any(x is not ELLIPSIS for x in form[3:]):
            raise SemspecError(f"a function pattern ignores the body: write (defun {_show(form[1])} "
                               f"{_show(form[2])} ...)")
        return FunctionPattern(form[1], parse_lambda_list(form[2], f"function pattern {_show(form[1])}"))
    if mode == CONSEQUENT:
        return FunctionTemplate(form[1], form[2], tuple(form[3:]), form)
    return Function(form[1], parse_lambda_list(form[2], f"defun {_show(form[1])}"), tuple(form[3:]))


def _lambda_value(form: tuple, mode: str) -> Any:
    if len(form) < 2:
        raise SemspecError(f"expected (lambda (PARAMS) BODY...), got {_show(form)}")
    if mode == CONSEQUENT:
        return FunctionTemplate(None, form[1], tuple(form[2:]), form)
    return Function(None, parse_lambda_list(form[1], "lambda"), tuple(form[2:]))


def as_designator(form: Any) -> Designator | None:
    """``(an object (type cup))`` as data; property values stay data, nested designators convert."""
    if not is_designator_form(form, plain_keys=True):
        return None
    props = []
    for p in form[2:]:
        props.append((p[0],) + tuple(_designator_value(x) for x in p[1:]))
    return Designator(form[0].name, form[1], tuple(props))


def _designator_value(x: Any) -> Any:
    d = as_designator(x)
    if d is not None:
        return d
    if type(x) is Bracket:
        raise SemspecError(f"no value in a designator is a semspec (section 2.2): {_show(x)}")
    return x


def semspec_size(value: Any, cap: int) -> int:
    """How many values ``value`` is made of (semspecs, pairs, list elements, atoms), counted up to just
    past ``cap`` (a bound on the work, whatever the size)."""
    count = 0
    stack = [value]
    while stack and count <= cap:
        x = stack.pop()
        count += 1
        if type(x) is Semspec:
            stack.extend(x._map.values())
            count += len(x._map)
        elif type(x) is tuple:
            stack.extend(x)
    return count
