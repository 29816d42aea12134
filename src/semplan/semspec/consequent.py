"""Instantiating a rule's consequent with the bindings of its antecedent (section 3.1).

Variables are substituted everywhere, also inside function bodies and in keyword-variables (``:?p``
with ``?p`` bound to ``precede`` is ``:precede``); ``...`` brings back the keys the antecedent's ``...``
matched at the same path; ``,expr`` is evaluated now, by a caller-supplied evaluator; each
``(defun ...)`` and each ``(lambda ...)`` becomes a function object whose closure sees the bindings,
the function objects the antecedent matched (by name) and the other functions built by the same
consequent; ``(function NAME)`` is the function object of that name (matched, built by the same
consequent, or a knowledge or builtin function); a ``,expr`` whose value is a closure is one as it is.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from semplan.errors import SemplanError
from semplan.lisp.functions import Env, Function, parse_lambda_list
from semplan.lisp.printer import to_string
from semplan.lisp.types import (
    NIL,
    QUOTE,
    Bracket,
    Designator,
    DottedList,
    Keyword,
    KeywordVariable,
    Symbol,
    Unquote,
    Variable,
)
from semplan.semspec.semspec import FunctionReference, FunctionTemplate, Semspec, to_semspec
from semplan.semspec.unify import Match, Path

Evaluate = Callable[[Any], Any]


class ConsequentError(SemplanError, ValueError):
    """A consequent that cannot be instantiated (unbound variable, bad function name, failing ,expr)."""


def instantiate(template: Semspec, m: Match, evaluate: Evaluate) -> Semspec:
    """The semspec a consequent describes under the bindings ``m``."""
    siblings = Env({}, None)
    closure = Env(dict(m.functions), siblings)  # matched functions win over new ones of the same name
    result = _value(template, m, evaluate, (), closure, siblings)
    result = _resolve_references(result, closure, evaluate)
    assert type(result) is Semspec
    return result


class _Reference:
    """A ``(function NAME)`` waiting for the whole consequent to be built (its target may come later)."""

    def __init__(self, name: Symbol) -> None:
        self.name = name


def _resolve_references(x: Any, closure: Env, evaluate: Evaluate) -> Any:
    t = type(x)
    if t is _Reference:
        frame = closure.find(x.name)
        if frame is not None and type(frame.vars[x.name]) is Function:
            return frame.vars[x.name]
        return evaluate((Symbol("function"), x.name))
    if t is Semspec:
        return Semspec([(k, _resolve_references(v, closure, evaluate)) for k, v in x.items()], x.open)
    if t is tuple:
        return tuple(_resolve_references(v, closure, evaluate) for v in x)
    if t is DottedList:
        return DottedList(tuple(_resolve_references(v, closure, evaluate) for v in x.items),
                          _resolve_references(x.tail, closure, evaluate))
    return x


def _value(t: Any, m: Match, evaluate: Evaluate, path: Path, closure: Env, siblings: Env) -> Any:
    tt = type(t)
    if tt is Variable:
        return _lookup(t, m)
    if tt is KeywordVariable:
        return _keyword(t, m)
    if tt is Semspec:
        pairs = []
        for k, v in t.items():
            x = _value(v, m, evaluate, path + (k,), closure, siblings)
            if x != NIL:
                pairs.append((k, x))
        if t.open:
            rest = m.rests.get(path)
            if rest is None:
                raise ConsequentError(f"'...' at {_path(path)} has no '...' in the antecedent at that path")
            present = {k for k, _ in pairs}
            pairs.extend((k, v) for k, v in rest if k not in present)
        return Semspec(pairs)
    if tt is FunctionTemplate:
        body = tuple(_code(b, m, evaluate) for b in t.body)
        if t.name is None:
            return Function(None, parse_lambda_list(_code(t.params, m, evaluate), "lambda"), body, closure)
        name = _code(t.name, m, evaluate)
        if type(name) is not Symbol:
            raise ConsequentError(f"a function name must be a symbol, got {_show(name)}")
        params = parse_lambda_list(_code(t.params, m, evaluate), f"defun {name.name}")
        fn = Function(name, params, body, closure)
        siblings.vars[name] = fn
        return fn
    if tt is FunctionReference:
        name = _code(t.name, m, evaluate)
        if type(name) is not Symbol:
            raise ConsequentError(f"(function NAME) needs a symbol, got {_show(name)}")
        return _Reference(name)
    if tt is Unquote:
        value = evaluate(_for_eval(t.expr, m))
        return to_semspec(value) if type(value) is Bracket else value
    if tt is Designator:
        props = tuple((p[0],) + tuple(_value(x, m, evaluate, path, closure, siblings) for x in p[1:])
                      for p in t.properties)
        return Designator(t.article, t.kind, props)
    if tt is tuple:
        return tuple(_value(x, m, evaluate, path, closure, siblings) for x in t)
    if tt is DottedList:
        return DottedList(tuple(_value(x, m, evaluate, path, closure, siblings) for x in t.items),
                          _value(t.tail, m, evaluate, path, closure, siblings))
    return t


def _lookup(var: Variable, m: Match) -> Any:
    try:
        return m.vars[var]
    except KeyError:
        raise ConsequentError(f"variable ?{var.name} is not bound by the antecedent") from None


def _keyword(kv: KeywordVariable, m: Match) -> Keyword:
    value = _lookup(kv.variable, m)
    if not isinstance(value, Symbol):
        raise ConsequentError(f":?{kv.name} needs ?{kv.name} bound to a name, got {_show(value)}")
    return Keyword(value.name)


def _code(form: Any, m: Match, evaluate: Evaluate) -> Any:
    """Substitute into program code: a bound name stays a name; a bound list becomes a quoted constant."""
    t = type(form)
    if t is Variable:
        value = _lookup(form, m)
        return (QUOTE, value) if type(value) is tuple and value else value
    if t is KeywordVariable:
        return _keyword(form, m)
    if t is tuple:
        return tuple(_code(x, m, evaluate) for x in form)
    if t is DottedList:
        return DottedList(tuple(_code(x, m, evaluate) for x in form.items), _code(form.tail, m, evaluate))
    if t is Unquote:
        value = evaluate(_for_eval(form.expr, m))
        return (QUOTE, value) if type(value) is tuple and value or isinstance(value, Symbol) else value
    return form


def _for_eval(form: Any, m: Match) -> Any:
    """An ``,expr`` ready to evaluate: bound variables become quoted values."""
    t = type(form)
    if t is Variable:
        value = _lookup(form, m)
        if type(value) in (int, float, str) or type(value) is Keyword:
            return value
        return (QUOTE, value)
    if t is KeywordVariable:
        return _keyword(form, m)
    if t is tuple:
        if form and form[0] is QUOTE:
            return form
        return tuple(_for_eval(x, m) for x in form)
    return form


def variables(form: Any) -> set[Variable]:
    """Every variable a pattern or template mentions (keyword-variables count as their variable)."""
    out: set[Variable] = set()
    _collect(form, out)
    return out


def _collect(x: Any, out: set[Variable]) -> None:
    t = type(x)
    if t is Variable:
        out.add(x)
    elif t is KeywordVariable:
        out.add(x.variable)
    elif t is Semspec:
        for v in x.values():
            _collect(v, out)
    elif t is FunctionReference:
        _collect(x.name, out)
    elif t is FunctionTemplate:
        _collect(x.name, out)
        _collect(x.params, out)
        _collect(x.body, out)
    elif t is tuple:
        for y in x:
            _collect(y, out)
    elif t is DottedList:
        _collect(x.items, out)
        _collect(x.tail, out)
    elif t is Unquote:
        _collect(x.expr, out)
    elif t is Designator:
        for p in x.properties:
            _collect(p[1:], out)
    elif hasattr(x, "params") and hasattr(x, "name"):  # FunctionPattern
        _collect(x.name, out)
        _collect(x.params.source, out)


def open_paths(s: Semspec, path: Path = ()) -> set[Path]:
    """The paths at which a pattern or template has ``...``."""
    out = {path} if s.open else set()
    for k, v in s.items():
        if type(v) is Semspec:
            out |= open_paths(v, path + (k,))
    return out


def _path(path: Path) -> str:
    return "the top level" if not path else " ".join(":" + k.name for k in path)


def _show(x: Any) -> str:
    return to_string(x)


__all__ = ["ConsequentError", "instantiate", "open_paths", "variables"]
