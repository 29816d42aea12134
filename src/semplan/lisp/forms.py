"""The core special forms: quote, if, when, unless, cond, progn, let, let*, setf/setq, defun, lambda,
and, or, defvar/defparameter, dolist, function; each declares beside its compiler how it reads its
sub-forms (``Scoping``), which is what the rule checker walks by.
"""

from __future__ import annotations

from typing import Any

from semplan.lisp.errors import failure
from semplan.lisp.evaluator import Code, Compiler, Context, declare_forms, restore_dynamic, syntax_error
from semplan.lisp.functions import MISSING, Env, Function, parse_lambda_list
from semplan.lisp.scoping import CODE_ONLY, Part, Scoping
from semplan.lisp.types import NIL, Keyword, Symbol, is_true


def _quote(c: Compiler, form: tuple) -> Code:
    if len(form) != 2:
        raise syntax_error(form, "(quote x)")
    value = form[1]
    return lambda ctx, env: value


def _function(c: Compiler, form: tuple) -> Code:
    if len(form) != 2:
        raise syntax_error(form, "#'name or (function name)")
    target = form[1]
    return c.compile_head(target) if type(target) is Symbol else c.compile(target)


def _if(c: Compiler, form: tuple) -> Code:
    if len(form) not in (3, 4):
        raise syntax_error(form, "(if test then [else])")
    test, then = c.compile(form[1]), c.compile(form[2])
    other = c.compile(form[3]) if len(form) == 4 else None

    def run(ctx: Context, env: Env | None) -> Any:
        if is_true(test(ctx, env)):
            return then(ctx, env)
        return other(ctx, env) if other is not None else NIL
    return run


def _when(c: Compiler, form: tuple, negate: bool = False) -> Code:
    if len(form) < 2:
        raise syntax_error(form, f"({form[0].name} test body...)")
    test, body = c.compile(form[1]), c.compile_body(form[2:])

    def run(ctx: Context, env: Env | None) -> Any:
        if is_true(test(ctx, env)) != negate:
            return body(ctx, env)
        return NIL
    return run


def _cond(c: Compiler, form: tuple) -> Code:
    clauses = []
    for clause in form[1:]:
        if type(clause) is not tuple or not clause:
            raise syntax_error(form, "(cond (test body...) ...)")
        clauses.append((c.compile(clause[0]), c.compile_body(clause[1:]) if len(clause) > 1 else None))

    def run(ctx: Context, env: Env | None) -> Any:
        for test, body in clauses:
            value = test(ctx, env)
            if is_true(value):
                return body(ctx, env) if body is not None else value
        return NIL
    return run


def _progn(c: Compiler, form: tuple) -> Code:
    return c.compile_body(form[1:])


def _bindings(form: tuple) -> list[tuple[Symbol, Any]]:
    if len(form) < 2 or type(form[1]) is not tuple:
        raise syntax_error(form, f"({form[0].name} ((name value) ...) body...)")
    out = []
    for b in form[1]:
        if isinstance(b, Symbol) and type(b) is not Keyword:
            out.append((b, NIL))
        elif type(b) is tuple and 1 <= len(b) <= 2 and isinstance(b[0], Symbol) and type(b[0]) is not Keyword:
            out.append((b[0], b[1] if len(b) == 2 else NIL))
        else:
            raise syntax_error(form, "each binding to be name or (name value)")
    return out


def _let(c: Compiler, form: tuple, sequential: bool = False) -> Code:
    pairs = [(name, c.compile(value)) for name, value in _bindings(form)]
    body = c.compile_body(form[2:])
    any_dynamic = any(name.is_dynamic for name, _ in pairs)

    def run(ctx: Context, env: Env | None) -> Any:
        new = Env({}, env)
        saved: list[tuple[Symbol, Any]] = []
        try:
            if sequential:
                for name, code in pairs:
                    value = code(ctx, new)
                    if name.is_dynamic:
                        saved.append((name, ctx.dynamic.get(name, MISSING)))
                        ctx.dynamic[name] = value
                    else:
                        new = Env({name: value}, new)
            else:
                values = [code(ctx, env) for _, code in pairs]
                for (name, _), value in zip(pairs, values):
                    if name.is_dynamic:
                        saved.append((name, ctx.dynamic.get(name, MISSING)))
                        ctx.dynamic[name] = value
                    else:
                        new.vars[name] = value
            return body(ctx, new)
        finally:
            if saved:
                restore_dynamic(ctx, saved)

    if any_dynamic or sequential:
        return run

    def run_lexical(ctx: Context, env: Env | None) -> Any:
        return body(ctx, Env({name: code(ctx, env) for name, code in pairs}, env))
    return run_lexical


def assign(ctx: Context, env: Env | None, name: Symbol, value: Any) -> None:
    """``setf`` of a variable: the innermost lexical binding, else the dynamic one, else a global."""
    if name.is_dynamic:
        ctx.dynamic[name] = value
        return
    frame = env.find(name) if env is not None else None
    if frame is not None:
        frame.vars[name] = value
    else:
        ctx.globals[name] = value


def _setf(c: Compiler, form: tuple) -> Code:
    if len(form) % 2 == 0 or len(form) == 1:
        raise syntax_error(form, f"({form[0].name} name value ...)")
    pairs = []
    for i in range(1, len(form), 2):
        name = form[i]
        if type(name) is not Symbol:
            raise syntax_error(form, "a variable name to assign (places are not supported)")
        pairs.append((name, c.compile(form[i + 1])))

    def run(ctx: Context, env: Env | None) -> Any:
        value = NIL
        for name, code in pairs:
            value = code(ctx, env)
            assign(ctx, env, name, value)
        return value
    return run


def _defun(c: Compiler, form: tuple) -> Code:
    if len(form) < 3 or type(form[1]) is not Symbol:
        raise syntax_error(form, "(defun name (params...) body...)")
    name, params, body = form[1], parse_lambda_list(form[2], f"defun {form[1].name}"), form[3:]
    compiled: dict = {}   # the body compiled once for every function this form makes

    def run(ctx: Context, env: Env | None) -> Any:
        fn = Function(name, params, body, env, compiled)
        ctx.globals[name] = fn
        return fn
    return run


def _lambda(c: Compiler, form: tuple) -> Code:
    if len(form) < 2:
        raise syntax_error(form, "(lambda (params...) body...)")
    params, body = parse_lambda_list(form[1], "lambda"), form[2:]
    compiled: dict = {}   # the body compiled once for every closure this form makes
    return lambda ctx, env: Function(None, params, body, env, compiled)


def _and(c: Compiler, form: tuple) -> Code:
    codes = [c.compile(f) for f in form[1:]]

    def run(ctx: Context, env: Env | None) -> Any:
        value: Any = Symbol("t")
        for code in codes:
            value = code(ctx, env)
            if not is_true(value):
                return NIL
        return value
    return run


def _or(c: Compiler, form: tuple) -> Code:
    codes = [c.compile(f) for f in form[1:]]

    def run(ctx: Context, env: Env | None) -> Any:
        for code in codes:
            value = code(ctx, env)
            if is_true(value):
                return value
        return NIL
    return run


def _defvar(c: Compiler, form: tuple, always: bool = False) -> Code:
    if len(form) not in (2, 3, 4) or type(form[1]) is not Symbol:
        raise syntax_error(form, f"({form[0].name} name [value])")
    name = form[1]
    code = c.compile(form[2]) if len(form) > 2 else None
    store = "dynamic" if name.is_dynamic else "globals"

    def run(ctx: Context, env: Env | None) -> Any:
        table = getattr(ctx, store)
        if code is not None and (always or name not in table):
            table[name] = code(ctx, env)
        return name
    return run


def _dolist(c: Compiler, form: tuple) -> Code:
    spec = form[1] if len(form) > 1 else None
    if type(spec) is not tuple or len(spec) not in (2, 3) or type(spec[0]) is not Symbol:
        raise syntax_error(form, "(dolist (var list [result]) body...)")
    var, lst = spec[0], c.compile(spec[1])
    result = c.compile(spec[2]) if len(spec) == 3 else None
    body = c.compile_body(form[2:])

    def run(ctx: Context, env: Env | None) -> Any:
        items = lst(ctx, env)
        if type(items) is not tuple:
            ctx.signal(failure("type-error", items, message="dolist: expected a list"))
        frame = Env({}, env)
        for item in items:
            frame.vars[var] = item
            body(ctx, frame)
        return result(ctx, frame) if result is not None else NIL
    return run


_CODE = Part.CODE

CORE_FORMS = declare_forms({
    "quote": (_quote, Scoping(rest=(Part.DATA,))),
    "function": (_function, Scoping((Part.FUNCTION,))),
    "if": (_if, CODE_ONLY),
    "when": (_when, CODE_ONLY),
    "unless": (lambda c, f: _when(c, f, negate=True), CODE_ONLY),
    "cond": (_cond, Scoping(rest=(Part.CLAUSE,))),
    "progn": (_progn, CODE_ONLY),
    "let": (_let, Scoping((Part.BINDINGS,))),
    "let*": (lambda c, f: _let(c, f, sequential=True), Scoping((Part.SEQUENTIAL_BINDINGS,))),
    "setf": (_setf, Scoping(rest=(Part.VARIABLE_NAME, _CODE))),
    "setq": (_setf, Scoping(rest=(Part.VARIABLE_NAME, _CODE))),
    "defun": (_defun, Scoping((Part.FUNCTION_NAME, Part.PARAMS))),
    "lambda": (_lambda, Scoping((Part.PARAMS,))),
    "and": (_and, CODE_ONLY),
    "or": (_or, CODE_ONLY),
    "defvar": (_defvar, Scoping((Part.VARIABLE_NAME, _CODE), rest=(Part.DATA,))),
    "defparameter": (lambda c, f: _defvar(c, f, always=True), Scoping((Part.VARIABLE_NAME, _CODE), rest=(Part.DATA,))),
    "dolist": (_dolist, Scoping((Part.LOOP,))),
})
"""The core special forms, each with how it reads its sub-forms."""
