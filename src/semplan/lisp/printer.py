"""The printer: values back to the paper's notation, so that ``read(to_string(x)) == x``.

``to_string`` writes one line; ``pretty`` indents programs the way Lisp code is indented, by a
``Layout`` each layer extends with its own forms. Objects of other layers (semspecs, function objects)
print by offering ``to_lisp()``: the data they print as.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

from semplan.limits import OUTPUT_CHARS, deep_stack, output_exhausted
from semplan.lisp.types import (
    FUNCTION,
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

_ESCAPE_OUT = {"\\": "\\\\", '"': '\\"', "\n": "\\n", "\t": "\\t", "\r": "\\r", "\0": "\\0"}


def _string(text: str) -> str:
    return '"' + "".join(_ESCAPE_OUT.get(c, c) for c in text) + '"'


def _number(value: int | float) -> str:
    if isinstance(value, float):
        if math.isnan(value) or math.isinf(value):
            return repr(value)  # not readable: there is no literal for these
        text = repr(value)
        return text if "." in text or "e" in text or "n" in text else text + ".0"
    return str(value)


def _symbol(sym: Symbol) -> str:
    if type(sym) is Keyword:
        return ":" + sym.name
    if type(sym) is Variable:
        return "?" + sym.name
    if type(sym) is KeywordVariable:
        return ":?" + sym.name
    return sym.name


PRINT_DEPTH = 1000   # deeper data prints as #<deeper> (the reader reads at most --limit nesting levels)


class _Out(list):
    """The printed parts so far, and how many characters may still come (``left``, counted at least
    once per atom and list element as they are written, so shared structure counts each time it prints)."""

    __slots__ = ("left", "limit")

    def __init__(self, limit: int) -> None:
        super().__init__()
        self.left = self.limit = limit


def too_long(limit: int) -> Exception:
    """The error for a value whose printed form would pass ``limit`` characters (in a run, the failure
    ``output-exhausted``)."""
    return output_exhausted(limit)


def to_string(value: Any, readably: bool = True, limit: int = OUTPUT_CHARS) -> str:
    """One-line printed form; with ``readably=False`` strings print without quotes (``princ``). Past
    ``limit`` characters printing stops with ``Exhausted`` (in a run: the failure ``output-exhausted``) (shared structure, printed
    again at every place it is, cannot make a small value print as gigabytes)."""
    t = type(value)
    if t is Symbol:   # the common atoms directly: printing is on the path of every recorded task
        return value.name
    if t is int or t is float:
        return _number(value)
    if t is str:
        if len(value) > limit:
            raise too_long(limit)
        return _string(value) if readably else value
    parts = _Out(limit)
    with deep_stack(3 * PRINT_DEPTH + 3000):
        _write(value, readably, parts, 0)
    if parts.left < 0:
        raise too_long(limit)
    return "".join(parts)


def _write(value: Any, readably: bool, out: _Out, depth: int) -> None:
    t = type(value)
    if t is Symbol:   # the commonest first
        out.left -= len(value.name)
        out.append(value.name)
        return
    if t is float or t is int:
        text = _number(value)
        out.left -= len(text)
        out.append(text)
        return
    if depth > PRINT_DEPTH and (t is tuple or t is DottedList or t is Bracket or t is Unquote):
        out.append("#<deeper>")
        return
    depth += 1
    if t is tuple:
        if not value:
            out.append("nil")
            return
        if len(value) == 2 and value[0] is QUOTE:
            out.append("'")
            _write(value[1], readably, out, depth)
            return
        if len(value) == 2 and value[0] is FUNCTION:
            out.append("#'")
            _write(value[1], readably, out, depth)
            return
        out.append("(")
        out.left -= len(value) + 1
        params_at = _lambda_list_position(value)
        for i, item in enumerate(value):
            if out.left < 0:
                raise too_long(out.limit)
            if i:
                out.append(" ")
            if i == params_at and item == ():
                out.append("()")
            else:
                _write(item, readably, out, depth)
        out.append(")")
    elif t is str:
        out.left -= len(value) + 2
        if out.left < 0:
            raise too_long(out.limit)
        out.append(_string(value) if readably else value)
    elif t is bool:
        out.append("t" if value else "nil")
    elif t is int or t is float:
        out.append(_number(value))
    elif isinstance(value, Symbol):
        out.append(_symbol(value))
    elif t is DottedList:
        out.append("(")
        out.left -= len(value.items) + 3
        for item in value.items:
            if out.left < 0:
                raise too_long(out.limit)
            _write(item, readably, out, depth)
            out.append(" ")
        out.append(". ")
        _write(value.tail, readably, out, depth)
        out.append(")")
    elif t is Bracket:
        out.append("[")
        out.left -= len(value.items) + 1
        for i, item in enumerate(value.items):
            if out.left < 0:
                raise too_long(out.limit)
            if i:
                out.append(" ")
            _write(item, readably, out, depth)
        out.append("]")
    elif t is Unquote:
        out.append(",")
        _write(value.expr, readably, out, depth)
    elif t is Designator:   # as its list, ``designator_form``, prints (without making it)
        if depth > PRINT_DEPTH:
            out.append("#<deeper>")
            return
        out.append("(" + value.article + " ")
        out.left -= len(value.properties) + 4
        _write(value.kind, readably, out, depth + 1)
        for prop in value.properties:
            if out.left < 0:
                raise too_long(out.limit)
            out.append(" ")
            _write(prop, readably, out, depth + 1)
        out.append(")")
    elif hasattr(value, "to_lisp"):
        _write(value.to_lisp(), readably, out, depth)
    elif value is None:
        out.append("nil")
    else:
        out.append(f"#<{type(value).__name__}>")


def _lambda_list_position(form: tuple) -> int:
    """Where a defun's or lambda's parameter list is (an empty one prints as ``()``), else -1."""
    head = form[0]
    if type(head) is Symbol:
        if head.name == "defun" and len(form) >= 3:
            return 2
        if head.name == "lambda" and len(form) >= 2:
            return 1
    return -1


def designator_form(desig: Designator) -> tuple:
    """The list a designator prints as: ``(an object (type cup))``."""
    return (Symbol(desig.article), desig.kind) + tuple(desig.properties)


# -- pretty printing ----------------------------------------------------------

@dataclass(frozen=True)
class BodyForm:
    """How a form with a body is indented, as Emacs indents Lisp: ``head`` arguments stay on the head's
    line, the body goes below, indented by two. ``lambda_list``: the last head argument is a parameter
    list (``()`` when empty); ``clauses``: the head argument is a list of ``(name (params) body...)``
    clauses, one per line."""

    head: int
    lambda_list: bool = False
    clauses: bool = False


Layout = Mapping[str, BodyForm]

# The lisp layer's own forms; the layers above add theirs (``semplan.plan.printing.PLAN_LAYOUT``).
LISP_LAYOUT: Layout = MappingProxyType({
    "defun": BodyForm(2, lambda_list=True), "lambda": BodyForm(1, lambda_list=True), "let": BodyForm(1),
    "let*": BodyForm(1), "when": BodyForm(1), "unless": BodyForm(1), "progn": BodyForm(0), "if": BodyForm(1),
    "dolist": BodyForm(1),
})


def pretty(value: Any, width: int = 78, layout: Layout = LISP_LAYOUT) -> str:
    """Multi-line printed form, indented like Lisp code (the forms of ``layout`` with their bodies
    indented), each line at most ``width`` where possible."""
    return _pretty(value, 0, width, layout)


def _pretty(value: Any, indent: int, width: int, layout: Layout) -> str:
    flat = to_string(value)
    if len(flat) + indent <= width:
        return flat
    if hasattr(value, "to_lisp") and not isinstance(value, (tuple, Symbol)):
        return _pretty(value.to_lisp(), indent, width, layout)
    if type(value) is Designator:
        return _pretty(designator_form(value), indent, width, layout)
    if type(value) is Bracket:
        inner = indent + 1
        lines = [_pretty(item, inner, width, layout) for item in value.items]
        return "[" + ("\n" + " " * inner).join(lines) + "]"
    if type(value) is DottedList and len(value.items) == 1:
        head = to_string(value.items[0])
        if len(head) <= 12 or type(value.tail) not in (tuple, Bracket) and not hasattr(value.tail, "to_lisp"):
            return f"({head} . {_pretty(value.tail, indent + len(head) + 4, width, layout)})"
        return f"({head} .\n{' ' * (indent + 2)}{_pretty(value.tail, indent + 2, width, layout)})"
    if type(value) is tuple and value and value[0] is not QUOTE:
        head = value[0]
        if isinstance(head, Symbol) and type(head) is Symbol:
            name = head.name
            if name in layout:
                return _body_form(value, layout[name], indent, width, layout)
            return _call(name, _groups(value[1:]), indent, width, layout)
        inner = indent + 1
        parts = [_pretty(v, inner, width, layout) for v in value]
        return "(" + ("\n" + " " * inner).join(parts) + ")"
    return flat


def _params(params: Any) -> str:
    """A lambda list; an empty one prints as ``()`` (the same value as ``nil``)."""
    return "()" if params == () else to_string(params)


def _clauses(clauses: Any, indent: int, width: int, layout: Layout) -> str:
    if type(clauses) is not tuple or not clauses:
        return _pretty(clauses, indent, width, layout)
    lines = []
    for clause in clauses:
        if type(clause) is tuple and len(clause) >= 2:
            head = f"({to_string(clause[0])} {_params(clause[1])}"
            flat = head + "".join(" " + to_string(b) for b in clause[2:]) + ")"
            if indent + 1 + len(flat) <= width or len(clause) == 2:
                lines.append(flat)
            else:
                inner = indent + 3
                body = [_pretty(b, inner, width, layout) for b in clause[2:]]
                lines.append(head + "\n" + " " * inner + ("\n" + " " * inner).join(body) + ")")
        else:
            lines.append(_pretty(clause, indent + 1, width, layout))
    return "(" + ("\n" + " " * (indent + 1)).join(lines) + ")"


def _groups(args: tuple) -> list[tuple]:
    """Arguments grouped for printing: a keyword stays on the line of its value."""
    out: list[tuple] = []
    i = 0
    while i < len(args):
        if type(args[i]) is Keyword and i + 1 < len(args):
            out.append((args[i], args[i + 1]))
            i += 2
        else:
            out.append((args[i],))
            i += 1
    return out


def _group(group: tuple, indent: int, width: int, layout: Layout) -> str:
    flat = " ".join(to_string(x) for x in group)
    if indent + len(flat) <= width or len(group) == 1:
        return flat if indent + len(flat) <= width else _pretty(group[0], indent, width, layout)
    kw = to_string(group[0])
    return f"{kw} {_pretty(group[1], indent + len(kw) + 1, width, layout)}"


def _call(name: str, groups: list[tuple], indent: int, width: int, layout: Layout) -> str:
    """A call that does not fit on one line: arguments under the first, or indented by two."""
    if not groups:
        return f"({name})"
    aligned = indent + len(name) + 2
    flats = [" ".join(to_string(x) for x in g) for g in groups]
    if aligned <= width // 2 and all(aligned + len(f) <= width for f in flats):
        return f"({name} " + ("\n" + " " * aligned).join(flats) + ")"
    inner = indent + 2
    first = _group(groups[0], aligned, width, layout) if aligned + len(flats[0]) <= width else None
    rest = groups[1:] if first is not None else groups
    lines = [f"({name} {first}" if first is not None else f"({name}"]
    lines.extend(" " * inner + _group(g, inner, width, layout) for g in rest)
    return "\n".join(lines) + ")"


def _body_form(form: tuple, shape: BodyForm, indent: int, width: int, layout: Layout) -> str:
    first = [to_string(form[0])]
    for k, arg in enumerate(form[1:1 + shape.head]):
        column = indent + len(" ".join(first)) + 2
        if shape.lambda_list and k == shape.head - 1:
            first.append(_params(arg))
        elif shape.clauses:
            first.append(_clauses(arg, column, width, layout))
        else:
            first.append(_pretty(arg, column, width, layout))
    line = "(" + " ".join(first)
    body = form[1 + shape.head:]
    if not body:
        return line + ")"
    inner = indent + 2
    lines = [_pretty(v, inner, width, layout) for v in body]
    return line + "\n" + " " * inner + ("\n" + " " * inner).join(lines) + ")"
