"""Designator forms: ``(an object (type cup))``, ``(a location (near loc))`` evaluate to designators.

Each property value is evaluated, but a symbol bound to nothing but a builtin or function stands for
itself: ``cup`` is a literal and ``loc`` the parameter, as the paper's code assumes. A list whose head is
not a symbol (``(pose (1.0 2.0 0.8))``) is data whose elements are evaluated one by one.
"""

from __future__ import annotations

from typing import Any

from semplan.lisp.evaluator import Code, Compiler, Context, declare_forms
from semplan.lisp.functions import MISSING, Env, is_function, lookup
from semplan.lisp.scoping import Part, Scoping
from semplan.lisp.types import Designator, Keyword, Symbol

ARTICLES = {"a", "an"}


def is_designator_form(form: Any, *, plain_keys: bool = False) -> bool:
    """``(a KIND (PROP VALUE...) ...)`` with a bare symbol kind and list properties, each headed by a
    symbol (with ``plain_keys``, as designators are data in a semspec: not a keyword or a variable)."""
    if not (type(form) is tuple and len(form) >= 2 and type(form[0]) is Symbol and form[0].name in ARTICLES
            and type(form[1]) is Symbol):
        return False
    if plain_keys:
        return all(type(p) is tuple and p and type(p[0]) is Symbol for p in form[2:])
    return all(type(p) is tuple and p and isinstance(p[0], Symbol) for p in form[2:])


def _value_code(c: Compiler, form: Any) -> Code:
    if type(form) is Symbol and not form.is_dynamic and form.name != "t":
        def symbol_or_self(ctx: Context, env: Env | None) -> Any:
            value = lookup(env, form)
            if value is not MISSING:
                return value
            value = ctx.globals.get(form, MISSING)
            if value is MISSING or is_function(value):
                return form
            return value
        return symbol_or_self
    if type(form) is tuple and form and type(form[0]) is not Symbol:
        parts = tuple(_value_code(c, x) for x in form)
        return lambda ctx, env: tuple(p(ctx, env) for p in parts)
    return c.compile(form)


def _designator(c: Compiler, form: tuple) -> Code | None:
    if not is_designator_form(form):
        return None  # an ordinary call of something named a / an
    article, kind = form[0].name, form[1]
    props = []
    for p in form[2:]:
        key = p[0] if type(p[0]) is not Keyword else Symbol(p[0].name)
        props.append((key, tuple(_value_code(c, v) for v in p[1:])))

    def run(ctx: Context, env: Env | None) -> Any:
        return Designator(article, kind, tuple((key, *(v(ctx, env) for v in vals)) for key, vals in props))
    return run


_SCOPING = Scoping((Part.DATA,), rest=(Part.PROPERTY,), applies=is_designator_form)
DESIGNATOR_FORMS = declare_forms({"a": (_designator, _SCOPING), "an": (_designator, _SCOPING)})
"""``a`` and ``an``: a kind, then properties (any other ``(a ...)`` is an ordinary call)."""
