"""Environments and the callable values of the language: function objects and builtins.

A ``Function`` is what ``defun`` and ``lambda`` yield: a name, a lambda list (required, ``&optional``,
``&rest`` and ``&key`` parameters with defaults), a body and the lexical environment it closes over.
Function objects are values — they go into semspecs and print as their ``defun``.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

from semplan.lisp.errors import failure
from semplan.lisp.printer import to_string
from semplan.lisp.types import NIL, Keyword, Symbol

MISSING = object()


class Env:
    """A lexical frame: variable bindings and the enclosing frame (``None`` means: the globals)."""

    __slots__ = ("vars", "parent")

    def __init__(self, vars: dict, parent: Env | None = None) -> None:
        self.vars = vars
        self.parent = parent

    def find(self, sym: Symbol) -> Env | None:
        """The frame that binds ``sym``, or ``None``."""
        return next((e for e in frames(self) if sym in e.vars), None)


def frames(env: Env | None) -> Iterator[Env]:
    """``env`` and the frames enclosing it, innermost first."""
    while env is not None:
        yield env
        env = env.parent


def lookup(env: Env | None, sym: Symbol) -> Any:
    """The value the innermost frame binding ``sym`` gives it, or ``MISSING`` (the hot path of every
    variable reference: a loop, not ``frames``)."""
    while env is not None:
        value = env.vars.get(sym, MISSING)
        if value is not MISSING:
            return value
        env = env.parent
    return MISSING


_AMP = {"&optional", "&rest", "&key", "&body"}


@dataclass(frozen=True, slots=True)
class LambdaList:
    """Parsed parameters: required names, optionals and keys with default forms, an optional rest."""

    required: tuple[Any, ...]
    optional: tuple[tuple[Any, Any], ...] = ()
    rest: Any = None
    keys: tuple[tuple[Any, Any], ...] = ()
    source: tuple = ()

    @property
    def names(self) -> tuple[Any, ...]:
        names = list(self.required) + [n for n, _ in self.optional]
        if self.rest is not None:
            names.append(self.rest)
        return tuple(names + [n for n, _ in self.keys])


def parse_lambda_list(params: Any, where: str = "lambda list") -> LambdaList:
    """Parse ``(a b &optional (c 1) &rest r &key (f +) g)``; signals ``syntax-error`` when malformed.

    Parameter names may be pattern variables (``?obj``) so that rule antecedents use the same parser.
    """
    if type(params) is not tuple:
        raise failure("syntax-error", message=f"{where}: expected a parameter list, got {_show(params)}")
    required: list[Any] = []
    optional: list[tuple[Any, Any]] = []
    keys: list[tuple[Any, Any]] = []
    rest = None
    mode = "required"
    for p in params:
        if type(p) is Symbol and p.name in _AMP:
            mode = "rest" if p.name == "&body" else p.name[1:]
            continue
        if mode == "required":
            required.append(_param_name(p, where))
        elif mode == "rest":
            if rest is not None:
                raise failure("syntax-error", message=f"{where}: only one &rest parameter")
            rest = _param_name(p, where)
        else:
            if type(p) is tuple:
                if not 1 <= len(p) <= 2:
                    raise failure("syntax-error", message=f"{where}: expected (name default), got {_show(p)}")
                entry = (_param_name(p[0], where), p[1] if len(p) == 2 else NIL)
            else:
                entry = (_param_name(p, where), NIL)
            (optional if mode == "optional" else keys).append(entry)
    return LambdaList(tuple(required), tuple(optional), rest, tuple(keys), params)


def _param_name(p: Any, where: str) -> Any:
    if isinstance(p, Symbol) and type(p) is not Keyword:
        return p
    raise failure("syntax-error", message=f"{where}: expected a parameter name, got {_show(p)}")


def _show(x: Any) -> str:
    return to_string(x)


@dataclass(eq=False)
class Function:
    """A function object: ``(defun name params body...)`` or ``(lambda params body...)`` plus closure."""

    name: Symbol | None
    params: LambdaList
    body: tuple
    closure: Env | None = None
    compiled: dict = field(default_factory=dict, repr=False)

    @property
    def label(self) -> str:
        return self.name.name if self.name is not None else "lambda"

    def to_lisp(self) -> tuple:
        head = (Symbol("defun"), self.name) if self.name is not None else (Symbol("lambda"),)
        return head + (self.params.source,) + self.body

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Function):
            return NotImplemented
        return (self.name, self.params.source, self.body) == (other.name, other.params.source, other.body)

    def __hash__(self) -> int:
        return hash((self.name, self.params.source))


@dataclass(eq=False)
class Builtin:
    """A Python function registered in the language. ``needs_context`` builtins get the Context first.

    ``task`` marks a plan (go-to, pick, ...): its calls appear in the task tree. ``simulator`` marks one
    that calls into the robot or the world: a Python error raised inside it is a bug in semplan and
    propagates as one; in any other builtin it is the program's failure (``(+ 1 'a)``: type-error).
    """

    name: str
    fn: Callable[..., Any]
    needs_context: bool = False
    task: bool = False
    simulator: bool = False

    def to_lisp(self) -> Any:
        return Symbol(self.name)

    @property
    def label(self) -> str:
        return self.name


def is_function(value: Any) -> bool:
    return isinstance(value, Function | Builtin)
