"""The core builtins: arithmetic, comparison, lists, mapping, equality and output.

These are the only Python functions a program can reach (with the plan layer's). Python errors
inside them become typed failures in ``Context.call_builtin``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import reduce as _reduce
from typing import Any

from semplan.limits import (
    INTEGER_BITS,
    INTEGER_DIGITS,
    LIST_LENGTH,
    OUTPUT_CHARS,
    Exhausted,
    output_exhausted,
)
from semplan.lisp.errors import failure
from semplan.lisp.evaluator import Context
from semplan.lisp.functions import Builtin, Function, is_function
from semplan.lisp.printer import to_string
from semplan.lisp.types import NIL, DottedList, Keyword, Symbol, T, equal, is_true, lisp_bool


def _num(x: Any, name: str) -> int | float:
    if type(x) is int or type(x) is float:
        return x
    raise failure("type-error", x, message=f"{name}: expected a number, got {to_string(x)}")


def _list(x: Any, name: str) -> tuple:
    if type(x) is tuple:
        return x
    raise failure("type-error", x, message=f"{name}: expected a list, got {to_string(x)}")


def _int(x: Any, name: str) -> int:
    if type(x) is int:
        return x
    raise failure("type-error", x, message=f"{name}: expected an integer, got {to_string(x)}")


def _add(*xs: Any) -> Any:
    total: int | float = 0
    for x in xs:
        total += _num(x, "+")
    return total


def _mul(*xs: Any) -> Any:
    total: int | float = 1
    for x in xs:
        x = _num(x, "*")
        if type(total) is int and type(x) is int and total.bit_length() + x.bit_length() > INTEGER_BITS:
            raise _too_big("*")
        total *= x
    return total


def _expt(a: Any, b: Any) -> Any:
    a, b = _num(a, "expt"), _num(b, "expt")
    if type(a) is int and type(b) is int and b > 0 and abs(a) > 1 and (abs(a).bit_length() - 1) * b > INTEGER_BITS:
        raise _too_big("expt")
    return a ** b


def _too_big(name: str) -> Exception:
    return failure("resource-exhausted", message=f"{name}: the result would have more than {INTEGER_DIGITS} digits")


def _check_length(out: Any, name: str) -> Any:
    if len(out) > LIST_LENGTH:
        raise failure("resource-exhausted", message=f"{name}: a result longer than {LIST_LENGTH} elements")
    return out


def _write(ctx: Context, text: str) -> None:
    """Print to the run's output, which holds at most ``limits.output`` characters."""
    ctx.printed += len(text)
    if ctx.printed > ctx.limits.output:
        raise failure("output-exhausted", message=f"the program printed more than {ctx.limits.output} characters "
                                                  f"(--limit output=N raises it)")
    ctx.output.write(text)


def _sub(x: Any, *xs: Any) -> Any:
    if not xs:
        return -_num(x, "-")
    total = _num(x, "-")
    for y in xs:
        total -= _num(y, "-")
    return total


def _div(x: Any, *xs: Any) -> Any:
    if not xs:
        xs, x = (x,), 1
    total = _num(x, "/")
    for y in xs:
        y = _num(y, "/")
        if y == 0:
            raise failure("zero-division-error", total, message="division by zero")
        if type(total) is int and type(y) is int and total % y == 0:
            total = total // y
        else:
            total = total / y
    return total


def _compare(name: str, op: Callable[[Any, Any], bool]) -> Callable[..., Any]:
    def compare(x: Any, *xs: Any) -> Any:
        prev = _num(x, name)
        for y in xs:
            y = _num(y, name)
            if not op(prev, y):
                return NIL
            prev = y
        return T
    return compare


def _car(x: Any) -> Any:
    if type(x) is DottedList:
        return x.items[0]
    return _list(x, "car")[0] if x else NIL


def _cdr(x: Any) -> Any:
    if type(x) is DottedList:
        return x.items[1:] if len(x.items) > 1 else x.tail
    return _list(x, "cdr")[1:]


def _cons(a: Any, b: Any) -> Any:
    if type(b) is tuple:
        return (a,) + b
    if type(b) is DottedList:
        return DottedList((a,) + b.items, b.tail)
    return DottedList((a,), b)


def _nth(n: Any, xs: Any) -> Any:
    xs = _list(xs, "nth")
    n = _int(n, "nth")
    return xs[n] if 0 <= n < len(xs) else NIL


def _subseq(xs: Any, start: Any, end: Any = NIL) -> Any:
    if type(xs) is str:
        seq: Any = xs
    else:
        seq = _list(xs, "subseq")
    start = _int(start, "subseq")
    stop = len(seq) if end == NIL else _int(end, "subseq")
    if not 0 <= start <= stop <= len(seq):
        raise failure("index-error", start, stop,
                      message=f"subseq: bounds {start}..{stop} outside a sequence of length {len(seq)}")
    return seq[start:stop]


def _length(xs: Any) -> int:
    if type(xs) is str:
        return len(xs)
    return len(_list(xs, "length"))


def _append(*xs: Any) -> tuple:
    if sum(len(_list(x, "append")) for x in xs) > LIST_LENGTH:
        _check_length(range(LIST_LENGTH + 1), "append")
    out: tuple = ()
    for x in xs:
        out += x
    return out


def _member(item: Any, xs: Any) -> Any:
    xs = _list(xs, "member")
    for i, x in enumerate(xs):
        if equal(item, x):
            return xs[i:]
    return NIL


def _eq(a: Any, b: Any) -> Any:
    if type(a) in (int, float, str) or (type(a) is tuple and not a):
        return lisp_bool(equal(a, b))
    return lisp_bool(a is b)


def _callable(ctx: Context, f: Any, name: str) -> Any:
    if is_function(f):
        return f
    if type(f) is Symbol:
        return f  # resolved by ctx.apply among the globals
    raise failure("not-a-function", f, message=f"{name}: {to_string(f)} is not a function")


def _mapcar(ctx: Context, f: Any, *lists: Any) -> tuple:
    if not lists:
        raise failure("wrong-number-of-arguments", message="mapcar: expected a function and at least one list")
    if not is_function(f) and type(f) is Symbol and f.name in ("list", "vector") and lists \
            and (is_function(lists[0]) or type(lists[0]) is Symbol):
        f, lists = lists[0], lists[1:]  # Common Lisp's (map 'list f xs ...)
    f = _callable(ctx, f, "map")
    seqs = [_list(xs, "map") for xs in lists]
    return tuple(ctx.apply(f, list(args)) for args in zip(*seqs))


def _reduce_fn(ctx: Context, f: Any, xs: Any, *options: Any) -> Any:
    f = _callable(ctx, f, "reduce")
    xs = _list(xs, "reduce")
    opts = dict(zip(options[::2], options[1::2]))
    init_key = Keyword("initial-value")
    unknown = [k for k in opts if k is not init_key]
    if unknown or len(options) % 2:
        raise failure("unknown-keyword-argument", message="reduce accepts only :initial-value")
    if init_key in opts:
        return _reduce(lambda a, b: ctx.apply(f, [a, b]), xs, opts[init_key])
    if not xs:
        return ctx.apply(f, [])
    return _reduce(lambda a, b: ctx.apply(f, [a, b]), xs)


def _funcall(ctx: Context, f: Any, *args: Any) -> Any:
    return ctx.apply(_callable(ctx, f, "funcall"), list(args))


def _apply(ctx: Context, f: Any, *args: Any) -> Any:
    if not args:
        raise failure("wrong-number-of-arguments", message="apply: expected a function and a list")
    return ctx.apply(_callable(ctx, f, "apply"), list(args[:-1]) + list(_list(args[-1], "apply")))


def _remove_if(ctx: Context, f: Any, xs: Any, keep: bool = False) -> tuple:
    f = _callable(ctx, f, "remove-if")
    return tuple(x for x in _list(xs, "remove-if") if is_true(ctx.apply(f, [x])) == keep)


def _find_if(ctx: Context, f: Any, xs: Any) -> Any:
    f = _callable(ctx, f, "find-if")
    for x in _list(xs, "find-if"):
        if is_true(ctx.apply(f, [x])):
            return x
    return NIL


def _print(ctx: Context, x: Any) -> Any:
    _write(ctx, to_string(x, limit=ctx.limits.output) + "\n")
    return x


def _princ(ctx: Context, x: Any) -> Any:
    _write(ctx, to_string(x, readably=False, limit=ctx.limits.output))
    return x


def _terpri(ctx: Context) -> Any:
    _write(ctx, "\n")
    return NIL


def format_text(control: str, args: tuple, limit: int = OUTPUT_CHARS) -> str:
    """Common Lisp ``format`` with ``~a ~s ~d ~% ~~``; a text past ``limit`` characters is the failure
    ``output-exhausted``."""
    out: list[str] = []
    size = 0
    it = iter(args)
    i = 0
    while i < len(control):
        ch = control[i]
        if ch != "~":
            out.append(ch)
            i += 1
            continue
        if i + 1 >= len(control):
            raise failure("format-error", control, message="format: '~' at the end of the control string")
        d = control[i + 1].lower()
        i += 2
        if d == "%":
            out.append("\n")
            continue
        if d == "~":
            out.append("~")
            continue
        if d not in "asd":
            raise failure("format-error", control, message=f"format: unknown directive ~{d} (known: ~a ~s ~d ~% ~~)")
        try:
            arg = next(it)
        except StopIteration:
            raise failure("format-error", control, message="format: more directives than arguments") from None
        if d == "d" and type(arg) is not int:
            raise failure("format-error", arg, message=f"format: ~d expects an integer, got {to_string(arg)}")
        try:
            out.append(to_string(arg, readably=(d == "s"), limit=max(0, limit - size)))
        except Exhausted:
            raise output_exhausted(limit, "format: the text is") from None
        size += len(out[-1])
    return "".join(out)


def _format(ctx: Context, dest: Any, control: Any, *args: Any) -> Any:
    if type(control) is not str:
        raise failure("type-error", control, message="format: the control argument must be a string")
    text = format_text(control, args, ctx.limits.output)
    if len(text) > ctx.limits.output:
        raise failure("output-exhausted", message=f"format: a string longer than {ctx.limits.output} characters "
                                                  f"(--limit output=N raises it)")
    if dest == NIL:
        return text
    if dest is T:
        _write(ctx, text)
        return NIL
    raise failure("type-error", dest, message="format: destination must be t or nil")


def _round(name: str, op: Callable[[float], int]) -> Callable[..., Any]:
    def rounding(x: Any, d: Any = 1) -> int:
        d = _num(d, name)
        if d == 0:
            raise failure("zero-division-error", x, message=f"{name}: division by zero")
        return op(_num(x, name) / d)
    return rounding


def _mod(a: Any, b: Any) -> Any:
    b = _num(b, "mod")
    if b == 0:
        raise failure("zero-division-error", a, message="mod: division by zero")
    return _num(a, "mod") % b


def _pred(test: Callable[[Any], bool]) -> Callable[[Any], Any]:
    return lambda x: lisp_bool(test(x))


def _plain(name: str, fn: Callable[..., Any]) -> tuple[Symbol, Builtin]:
    return Symbol(name), Builtin(name, fn)


def _ctx(name: str, fn: Callable[..., Any]) -> tuple[Symbol, Builtin]:
    return Symbol(name), Builtin(name, fn, needs_context=True)


def core_builtins() -> dict[Symbol, Builtin]:
    """A fresh table of the core builtins."""
    table = [
        _plain("+", _add), _plain("-", _sub), _plain("*", _mul), _plain("/", _div),
        _plain("1+", lambda x: _num(x, "1+") + 1), _plain("1-", lambda x: _num(x, "1-") - 1),
        _plain("=", _compare("=", lambda a, b: a == b)), _plain("/=", _compare("/=", lambda a, b: a != b)),
        _plain("<", _compare("<", lambda a, b: a < b)), _plain(">", _compare(">", lambda a, b: a > b)),
        _plain("<=", _compare("<=", lambda a, b: a <= b)), _plain(">=", _compare(">=", lambda a, b: a >= b)),
        _plain("min", lambda x, *xs: min(_num(v, "min") for v in (x, *xs))),
        _plain("max", lambda x, *xs: max(_num(v, "max") for v in (x, *xs))),
        _plain("abs", lambda x: abs(_num(x, "abs"))),
        _plain("mod", _mod), _plain("sqrt", lambda x: math.sqrt(_num(x, "sqrt"))),
        _plain("expt", _expt),
        _plain("floor", _round("floor", math.floor)), _plain("ceiling", _round("ceiling", math.ceil)),
        _plain("round", _round("round", round)), _plain("truncate", _round("truncate", math.trunc)),
        _plain("list", lambda *xs: tuple(xs)), _plain("cons", _cons),
        _plain("car", _car), _plain("cdr", _cdr), _plain("first", _car), _plain("rest", _cdr),
        _plain("second", lambda xs: _nth(1, xs)), _plain("third", lambda xs: _nth(2, xs)),
        _plain("last", lambda xs: _list(xs, "last")[-1:]),
        _plain("nth", _nth), _plain("length", _length), _plain("subseq", _subseq),
        _plain("append", _append), _plain("reverse", lambda xs: _list(xs, "reverse")[::-1]),
        _plain("member", _member), _plain("null", _pred(lambda x: type(x) is tuple and not x)),
        _plain("not", _pred(lambda x: not is_true(x))),
        _plain("consp", _pred(lambda x: (type(x) is tuple and bool(x)) or type(x) is DottedList)),
        _plain("listp", _pred(lambda x: type(x) is tuple or type(x) is DottedList)),
        _plain("atom", _pred(lambda x: not ((type(x) is tuple and x) or type(x) is DottedList))),
        _plain("numberp", _pred(lambda x: type(x) in (int, float))),
        _plain("integerp", _pred(lambda x: type(x) is int)),
        _plain("stringp", _pred(lambda x: type(x) is str)),
        _plain("symbolp", _pred(lambda x: isinstance(x, Symbol) or x == NIL)),
        _plain("keywordp", _pred(lambda x: type(x) is Keyword)),
        _plain("functionp", _pred(is_function)),
        _plain("zerop", _pred(lambda x: _num(x, "zerop") == 0)),
        _plain("plusp", _pred(lambda x: _num(x, "plusp") > 0)),
        _plain("minusp", _pred(lambda x: _num(x, "minusp") < 0)),
        _plain("evenp", _pred(lambda x: _int(x, "evenp") % 2 == 0)),
        _plain("oddp", _pred(lambda x: _int(x, "oddp") % 2 == 1)),
        _plain("eq", _eq), _plain("eql", _eq), _plain("equal", lambda a, b: lisp_bool(equal(a, b))),
        _plain("identity", lambda x: x),
        _ctx("map", _mapcar), _ctx("mapcar", _mapcar), _ctx("reduce", _reduce_fn),
        _ctx("funcall", _funcall), _ctx("apply", _apply),
        _ctx("remove-if", _remove_if), _ctx("remove-if-not", lambda c, f, xs: _remove_if(c, f, xs, keep=True)),
        _ctx("find-if", _find_if),
        _ctx("print", _print), _ctx("princ", _princ), _ctx("terpri", _terpri), _ctx("format", _format),
    ]
    return dict(table)


__all__ = ["core_builtins", "equal", "format_text", "Function"]
