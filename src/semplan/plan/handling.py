"""CRAM failure handling: ``fail``, ``define-failure``, ``with-failure-handling`` with ``retry`` and
``return``, and ``with-retry-counters`` / ``do-retry``.
"""

from __future__ import annotations

from typing import Any

from semplan.lisp.errors import Failure, Retry, Return, failure
from semplan.lisp.evaluator import Code, Compiler, declare_forms, make_entry, syntax_error
from semplan.lisp.functions import MISSING, Env, lookup, parse_lambda_list
from semplan.lisp.printer import to_string
from semplan.lisp.scoping import CODE_ONLY, Part, Scoping
from semplan.lisp.types import NIL, QUOTE, Keyword, Symbol
from semplan.plan.context import FRAME, HandlerClause, HandlerFrame, PlanContext, plan_code


def _type_name(form: tuple, spec: Any) -> Symbol:
    if type(spec) is tuple and len(spec) == 2 and spec[0] is QUOTE:
        spec = spec[1]
    if type(spec) is not Symbol:
        raise syntax_error(form, "a failure type name")
    return spec


def _fail(c: Compiler, form: tuple) -> Code:
    if len(form) < 2:
        raise syntax_error(form, "(fail TYPE ARG...)")
    type_ = _type_name(form, form[1])
    argcodes = tuple(c.compile(a) for a in form[2:])

    def run(ctx: PlanContext, env: Env | None) -> Any:
        args = tuple(a(ctx, env) for a in argcodes)
        if not ctx.failure_types.known(type_):
            ctx.signal(failure("unknown-failure-type", type_,
                               message=f"fail: unknown failure type {type_.name} (declare it with define-failure)"))
        ctx.signal(Failure(type_, args))
    return plan_code(run)


def _define_failure(c: Compiler, form: tuple) -> Code:
    if len(form) not in (2, 3):
        raise syntax_error(form, "(define-failure NAME [PARENT])")
    name = _type_name(form, form[1])
    parent = _type_name(form, form[2]) if len(form) == 3 else Symbol("plan-failure")

    def run(ctx: PlanContext, env: Env | None) -> Any:
        try:
            ctx.failure_types.define(name, parent)
        except KeyError:
            ctx.signal(failure("unknown-failure-type", parent,
                               message=f"define-failure {name.name}: unknown parent type {parent.name}"))
        except ValueError as e:
            ctx.signal(failure("syntax-error", name, message=f"define-failure: {e}"))
        return name
    return plan_code(run)


def _clauses(c: Compiler, form: tuple) -> tuple[HandlerClause, ...]:
    if len(form) < 2 or type(form[1]) is not tuple:
        raise syntax_error(form, "(with-failure-handling ((TYPE (PARAMS) BODY...) ...) FORMS...)")
    out = []
    for clause in form[1]:
        if type(clause) is not tuple or len(clause) < 2:
            raise syntax_error(form, "each handler to be (TYPE (PARAMS) BODY...)")
        type_ = _type_name(form, clause[0])
        params = parse_lambda_list(clause[1], f"handler for {type_.name}")
        only_required = not (params.optional or params.keys or params.rest is not None)
        entry = make_entry(c, params, clause[2:], f"handler {type_.name}")
        out.append(HandlerClause(type_, entry, len(params.required), only_required))
    return tuple(out)


def _with_failure_handling(c: Compiler, form: tuple) -> Code:
    clauses = _clauses(c, form)
    body = c.compile_body(form[2:])

    def run(ctx: PlanContext, env: Env | None) -> Any:
        for clause in clauses:
            if not ctx.failure_types.known(clause.type):
                ctx.signal(failure("unknown-failure-type", clause.type,
                                   message=f"with-failure-handling: unknown failure type {clause.type.name}"))
        frame = HandlerFrame(clauses, env, ctx.tasks.current)
        retries = 0
        while True:
            ctx.handlers.append(frame)
            try:
                try:
                    return body(ctx, env)
                except Failure as f:
                    if not f.signalled:  # raised by Python code without being signalled: offer it now
                        ctx.signal(f)
                    raise
            except Retry as r:
                if r.frame is not frame:
                    raise
            except Return as r:
                if r.frame is not frame:
                    raise
                return r.value
            finally:
                ctx.handlers.pop()
            retries += 1
            if retries > ctx.max_retries:
                ctx.signal(failure("retry-limit-exceeded", retries,
                                   message=f"with-failure-handling retried {retries - 1} times "
                                           f"(limit {ctx.max_retries})"))
    return plan_code(run)


def _frame(ctx: PlanContext, env: Env | None, what: str) -> HandlerFrame:
    frame = lookup(env, FRAME)
    if frame is not MISSING:
        return frame
    ctx.signal(failure("control-error", message=f"({what}) outside a failure handler"))


def _retry(c: Compiler, form: tuple) -> Code:
    if len(form) != 1:
        raise syntax_error(form, "(retry)")

    def run(ctx: PlanContext, env: Env | None) -> Any:
        raise Retry(_frame(ctx, env, "retry"))
    return plan_code(run)


def _return(c: Compiler, form: tuple) -> Code:
    if len(form) > 2:
        raise syntax_error(form, "(return [value])")
    value = c.compile(form[1]) if len(form) == 2 else None

    def run(ctx: PlanContext, env: Env | None) -> Any:
        frame = _frame(ctx, env, "return")
        raise Return(frame, value(ctx, env) if value is not None else NIL)
    return plan_code(run)


class RetryCounter:
    """A named retry budget of ``with-retry-counters``."""

    __slots__ = ("name", "remaining")

    def __init__(self, name: Symbol, remaining: int) -> None:
        self.name = name
        self.remaining = remaining

    def to_lisp(self) -> Any:
        return (Keyword("retry-counter"), self.name, self.remaining)


def _with_retry_counters(c: Compiler, form: tuple) -> Code:
    if len(form) < 2 or type(form[1]) is not tuple:
        raise syntax_error(form, "(with-retry-counters ((name count) ...) body...)")
    specs = []
    for spec in form[1]:
        if type(spec) is not tuple or len(spec) != 2 or type(spec[0]) is not Symbol:
            raise syntax_error(form, "each counter to be (name count)")
        specs.append((spec[0], c.compile(spec[1])))
    body = c.compile_body(form[2:])

    def run(ctx: PlanContext, env: Env | None) -> Any:
        counters = {}
        for name, code in specs:
            n = code(ctx, env)
            if type(n) is not int or n < 0:
                ctx.signal(failure("type-error", n, message=f"with-retry-counters: {name.name} needs a count >= 0, "
                                                            f"got {to_string(n)}"))
            counters[name] = RetryCounter(name, n)
        return body(ctx, Env(counters, env))
    return plan_code(run)


def _do_retry(c: Compiler, form: tuple) -> Code:
    if len(form) < 2 or type(form[1]) is not Symbol:
        raise syntax_error(form, "(do-retry counter body...)")
    name = form[1]
    ref = c.compile(name)
    body = c.compile_body(form[2:])

    def run(ctx: PlanContext, env: Env | None) -> Any:
        counter = ref(ctx, env)
        if type(counter) is not RetryCounter:
            ctx.signal(failure("type-error", name, message=f"do-retry: {name.name} is not a retry counter"))
        if counter.remaining <= 0:
            return NIL
        counter.remaining -= 1
        return body(ctx, env)
    return plan_code(run)


HANDLING_FORMS = declare_forms({
    "fail": (_fail, Scoping((Part.FAILURE_TYPE,))),
    "define-failure": (_define_failure, Scoping((Part.FAILURE_NAME, Part.FAILURE_TYPE))),
    "with-failure-handling": (_with_failure_handling, Scoping((Part.HANDLERS,))),
    "retry": (_retry, CODE_ONLY),
    "return": (_return, CODE_ONLY),
    "with-retry-counters": (_with_retry_counters, Scoping((Part.BINDINGS,))),
    "do-retry": (_do_retry, CODE_ONLY),
})
"""Failure handling's special forms, each with how it reads its sub-forms."""
