"""The printer: values back to the paper's notation, so that ``read(to_string(x)) == x``.

``to_string`` writes one line; ``pretty`` indents programs the way Lisp code is indented. Objects of
other layers (semspecs, function objects) print by offering ``to_lisp()``: the data they print as.
"""

from __future__ import annotations

import math
from typing import Any

from semplan.limits import deep_stack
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
        return text if any(c in text for c in ".en") else text + ".0"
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


def to_string(value: Any, readably: bool = True) -> str:
    """One-line printed form; with ``readably=False`` strings print without quotes (``princ``)."""
    parts: list[str] = []
    with deep_stack(3 * PRINT_DEPTH + 3000):
        _write(value, readably, parts, 0)
    return "".join(parts)


def _write(value: Any, readably: bool, out: list[str], depth: int) -> None:
    t = type(value)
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
        params_at = _lambda_list_position(value)
        for i, item in enumerate(value):
            if i:
                out.append(" ")
            if i == params_at and item == ():
                out.append("()")
            else:
                _write(item, readably, out, depth)
        out.append(")")
    elif t is str:
        out.append(_string(value) if readably else value)
    elif t is bool:
        out.append("t" if value else "nil")
    elif t is int or t is float:
        out.append(_number(value))
    elif isinstance(value, Symbol):
        out.append(_symbol(value))
    elif t is DottedList:
        out.append("(")
        for item in value.items:
            _write(item, readably, out, depth)
            out.append(" ")
        out.append(". ")
        _write(value.tail, readably, out, depth)
        out.append(")")
    elif t is Bracket:
        out.append("[")
        for i, item in enumerate(value.items):
            if i:
                out.append(" ")
            _write(item, readably, out, depth)
        out.append("]")
    elif t is Unquote:
        out.append(",")
        _write(value.expr, readably, out, depth)
    elif t is Designator:
        _write(designator_form(value), readably, out, depth)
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

# How many arguments stay on the head's line before the indented body, as Emacs indents Lisp.
_BODY_FORMS = {
    "defun": 2, "lambda": 1, "let": 1, "let*": 1, "when": 1, "unless": 1, "progn": 0, "seq": 0,
    "par": 0, "pursue": 0, "try-in-order": 0, "try-all": 0, "with-failure-handling": 1,
    "with-retry-counters": 1, "do-retry": 1, "dolist": 1, "if": 1, "defrule": 1, ":-": 0,
}


def pretty(value: Any, width: int = 78) -> str:
    """Multi-line printed form, indented like Lisp code, each line at most ``width`` where possible."""
    return _pretty(value, 0, width)


def _pretty(value: Any, indent: int, width: int) -> str:
    flat = to_string(value)
    if len(flat) + indent <= width:
        return flat
    if hasattr(value, "to_lisp") and not isinstance(value, (tuple, Symbol)):
        return _pretty(value.to_lisp(), indent, width)
    if type(value) is Designator:
        return _pretty(designator_form(value), indent, width)
    if type(value) is Bracket:
        inner = indent + 1
        lines = [_pretty(item, inner, width) for item in value.items]
        return "[" + ("\n" + " " * inner).join(lines) + "]"
    if type(value) is DottedList and len(value.items) == 1:
        head = to_string(value.items[0])
        if len(head) <= 12 or type(value.tail) not in (tuple, Bracket) and not hasattr(value.tail, "to_lisp"):
            return f"({head} . {_pretty(value.tail, indent + len(head) + 4, width)})"
        return f"({head} .\n{' ' * (indent + 2)}{_pretty(value.tail, indent + 2, width)})"
    if type(value) is tuple and value and value[0] is not QUOTE:
        head = value[0]
        if isinstance(head, Symbol) and type(head) is Symbol:
            name = head.name
            if name in _BODY_FORMS:
                return _body_form(value, _BODY_FORMS[name], indent, width)
            return _call(name, _groups(value[1:]), indent, width)
        inner = indent + 1
        parts = [_pretty(v, inner, width) for v in value]
        return "(" + ("\n" + " " * inner).join(parts) + ")"
    return flat


def _params(params: Any) -> str:
    """A lambda list; an empty one prints as ``()`` (the same value as ``nil``)."""
    return "()" if params == () else to_string(params)


def _handler_clauses(clauses: Any, indent: int, width: int) -> str:
    if type(clauses) is not tuple or not clauses:
        return _pretty(clauses, indent, width)
    lines = []
    for clause in clauses:
        if type(clause) is tuple and len(clause) >= 2:
            head = f"({to_string(clause[0])} {_params(clause[1])}"
            flat = head + "".join(" " + to_string(b) for b in clause[2:]) + ")"
            if indent + 1 + len(flat) <= width or len(clause) == 2:
                lines.append(flat)
            else:
                inner = indent + 3
                body = [_pretty(b, inner, width) for b in clause[2:]]
                lines.append(head + "\n" + " " * inner + ("\n" + " " * inner).join(body) + ")")
        else:
            lines.append(_pretty(clause, indent + 1, width))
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


def _group(group: tuple, indent: int, width: int) -> str:
    flat = " ".join(to_string(x) for x in group)
    if indent + len(flat) <= width or len(group) == 1:
        return flat if indent + len(flat) <= width else _pretty(group[0], indent, width)
    kw = to_string(group[0])
    return f"{kw} {_pretty(group[1], indent + len(kw) + 1, width)}"


def _call(name: str, groups: list[tuple], indent: int, width: int) -> str:
    """A call that does not fit on one line: arguments under the first, or indented by two."""
    if not groups:
        return f"({name})"
    aligned = indent + len(name) + 2
    flats = [" ".join(to_string(x) for x in g) for g in groups]
    if aligned <= width // 2 and all(aligned + len(f) <= width for f in flats):
        return f"({name} " + ("\n" + " " * aligned).join(flats) + ")"
    inner = indent + 2
    first = _group(groups[0], aligned, width) if aligned + len(flats[0]) <= width else None
    rest = groups[1:] if first is not None else groups
    lines = [f"({name} {first}" if first is not None else f"({name}"]
    lines.extend(" " * inner + _group(g, inner, width) for g in rest)
    return "\n".join(lines) + ")"


def _body_form(form: tuple, distinguished: int, indent: int, width: int) -> str:
    head = to_string(form[0])
    name = form[0].name
    first = [head]
    for k, arg in enumerate(form[1:1 + distinguished]):
        column = indent + len(" ".join(first)) + 2
        if name in ("defun", "lambda") and k == distinguished - 1:
            first.append(_params(arg))
        elif name == "with-failure-handling":
            first.append(_handler_clauses(arg, column, width))
        else:
            first.append(_pretty(arg, column, width))
    line = "(" + " ".join(first)
    body = form[1 + distinguished:]
    if not body:
        return line + ")"
    inner = indent + 2
    lines = [_pretty(v, inner, width) for v in body]
    return line + "\n" + " " * inner + ("\n" + " " * inner).join(lines) + ")"
