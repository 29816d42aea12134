"""A program's listing: the function objects an executable semspec reaches, as runnable code.

An executable semspec prints as ``[(:fn . (defun perform ...)) (:args . ...)]``, but ``perform`` calls
functions it only holds in its closure (``transport*``, ``use-tray``, ...). The listing writes every
function object reachable through closures as a ``defun`` (callees first) and ends with the call, so
the listing read back and evaluated runs the same program.
"""

from __future__ import annotations

from typing import Any

from semplan.lisp.functions import Function, frames
from semplan.lisp.printer import pretty
from semplan.lisp.types import QUOTE, Bracket, Designator, DottedList, Keyword, Symbol
from semplan.plan.printing import PLAN_LAYOUT
from semplan.semspec.semspec import Semspec

LIST = Symbol("list")


def reachable_functions(fn: Any) -> list[Function]:
    """Function objects reachable from ``fn`` through closures, callees before callers, ``fn`` last."""
    order: list[Function] = []
    seen: set[int] = set()

    def visit(f: Function) -> None:
        if id(f) in seen:
            return
        seen.add(id(f))
        for env in frames(f.closure):
            for value in env.vars.values():
                if type(value) is Function and value.name is not None:
                    visit(value)
        order.append(f)

    if type(fn) is Function:
        visit(fn)
    return order


def as_expression(value: Any) -> Any:
    """A form that evaluates to ``value`` (designators as designator forms, lists via ``list``)."""
    t = type(value)
    if t is tuple:
        return (LIST,) + tuple(as_expression(v) for v in value) if value else value
    if t is Designator:
        return value
    if t is Function:
        return value.name if value.name is not None else value.to_lisp()
    if isinstance(value, Symbol) and t is not Keyword:
        return (QUOTE, value)
    if t is Semspec:
        return value.to_lisp()
    return value


def listing_forms(program: Semspec) -> list[Any]:
    """The ``defun`` forms and the final call of an executable semspec."""
    fn = program["fn"]
    functions = reachable_functions(fn)
    names = [f.name for f in functions]
    if len(set(names)) != len(names):
        raise ValueError("two different functions share a name; the program has no flat listing")
    args = program.get("args", ())
    args = args if type(args) is tuple else (args,)
    head = fn.name if type(fn) is Function and fn.name is not None else as_expression(fn)
    defined = [f.to_lisp() for f in functions if f.name is not None]  # a lambda is written at its call
    return defined + [(head,) + tuple(as_expression(a) for a in args)]


def print_listing(program: Semspec, knowledge: list[Any] | tuple = (), width: int = 100) -> str:
    """The listing as text, after the ``knowledge`` forms the program reaches (falls back to the
    executable semspec when two functions share a name)."""
    try:
        calls = listing_forms(program)
    except ValueError:
        return pretty(program, width, PLAN_LAYOUT)
    return "\n\n".join(pretty(f, width, PLAN_LAYOUT) for f in reached_knowledge(knowledge, calls) + calls)


_DEFINERS = ("defun", "defvar", "defparameter", "define-failure")


def reached_knowledge(knowledge: list[Any] | tuple, code: list[Any]) -> list[Any]:
    """The knowledge forms ``code`` needs, in their order: definitions of the names it mentions (and of
    the names those mention), and every form that defines nothing (it runs for its effect)."""
    defined: dict[str, list[int]] = {}
    for i, form in enumerate(knowledge):
        name = _defined_name(form)
        if name is not None:
            defined.setdefault(name, []).append(i)
    keep = {i for i, form in enumerate(knowledge) if _defined_name(form) is None}
    pending = [code] + [knowledge[i] for i in keep]
    seen: set[str] = set()
    while pending:
        for name in _symbols(pending.pop()) - seen:
            seen.add(name)
            for i in defined.get(name, ()):
                if i not in keep:
                    keep.add(i)
                    pending.append(knowledge[i])
    return [form for i, form in enumerate(knowledge) if i in keep]


def _defined_name(form: Any) -> str | None:
    if (type(form) is tuple and len(form) >= 2 and type(form[0]) is Symbol and form[0].name in _DEFINERS
            and type(form[1]) is Symbol):
        return form[1].name
    return None


def _symbols(x: Any) -> set[str]:
    found: set[str] = set()
    stack = [x]
    while stack:
        y = stack.pop()
        t = type(y)
        if t is Symbol:
            found.add(y.name)
        elif t in (tuple, list):
            stack.extend(y)
        elif t is Designator:
            stack.extend(p[1:] for p in y.properties)
        elif t is DottedList:
            stack.extend(y.items)
            stack.append(y.tail)
        elif t is Bracket:
            stack.extend(y.items)
        elif hasattr(y, "to_lisp"):
            stack.append(y.to_lisp())
    return found
