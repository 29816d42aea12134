"""CRAM's control forms: ``seq``, ``par``, ``pursue``, ``try-in-order``, ``try-all``.

There are no threads: the branches of a concurrent form run one after another in written order (a
fixed, deterministic interleaving), and the task tree marks them as concurrent. Under that schedule
``pursue``'s first branch is the first to finish; the others evaporate without running.
"""

from __future__ import annotations

from typing import Any

from semplan.lisp.errors import Failure
from semplan.lisp.evaluator import Code, Compiler, declare_forms
from semplan.lisp.functions import Env
from semplan.lisp.scoping import CODE_ONLY
from semplan.lisp.types import NIL, Symbol
from semplan.plan.context import BARRIER, PlanContext, plan_code
from semplan.plan.tasks import Kind, Status


def _seq(c: Compiler, form: tuple) -> Code:
    body = c.compile_body(form[1:])
    return plan_code(lambda ctx, env: ctx.run_task("seq", (), Kind.CONTROL, lambda: body(ctx, env)))


def _branch(ctx: PlanContext, i: int, code: Code, env: Env | None, catch: bool) -> Any:
    """Run branch ``i``; with ``catch`` its failures stop here (the caller decides)."""
    if not catch:
        return ctx.run_task(f"branch-{i}", (), Kind.BRANCH, lambda: code(ctx, env))
    ctx.handlers.append(BARRIER)
    try:
        return ctx.run_task(f"branch-{i}", (), Kind.BRANCH, lambda: code(ctx, env))
    finally:
        ctx.handlers.pop()


def _evaporate(ctx: PlanContext, first: int, count: int) -> None:
    """Record branches that never ran."""
    for i in range(first, count + 1):
        node = ctx.tasks.open(f"branch-{i}", (), Kind.BRANCH)
        ctx.tasks.close(node, Status.EVAPORATED)


def _concurrent(name: str, runner: Any) -> Any:
    def compile_form(c: Compiler, form: tuple) -> Code:
        branches = tuple(c.compile(f) for f in form[1:])

        def run(ctx: PlanContext, env: Env | None) -> Any:
            def body() -> Any:
                ctx.tasks.current.concurrent = name != "try-in-order"
                return runner(ctx, env, branches)
            return ctx.run_task(name, (), Kind.CONTROL, body)
        return plan_code(run)
    return compile_form


def _run_par(ctx: PlanContext, env: Env | None, branches: tuple) -> Any:
    value: Any = NIL
    for i, code in enumerate(branches, 1):
        try:
            value = _branch(ctx, i, code, env, catch=False)
        except Failure:
            _evaporate(ctx, i + 1, len(branches))
            raise
    return value


def _run_pursue(ctx: PlanContext, env: Env | None, branches: tuple) -> Any:
    if not branches:
        return NIL
    try:
        return _branch(ctx, 1, branches[0], env, catch=False)
    finally:
        _evaporate(ctx, 2, len(branches))


def _composite(ctx: PlanContext, failures: list[Failure], what: str) -> None:
    described = tuple((f.type, *f.args_) for f in failures)
    ctx.signal(Failure(Symbol("composite-failure"), described,
                       message=f"{what}: all {len(failures)} branches failed"))


def _run_try_in_order(ctx: PlanContext, env: Env | None, branches: tuple) -> Any:
    failures: list[Failure] = []
    for i, code in enumerate(branches, 1):
        try:
            return _branch(ctx, i, code, env, catch=True)
        except Failure as f:
            failures.append(f)
    _composite(ctx, failures, "try-in-order")


def _run_try_all(ctx: PlanContext, env: Env | None, branches: tuple) -> Any:
    failures: list[Failure] = []
    values = []
    for i, code in enumerate(branches, 1):
        try:
            values.append(_branch(ctx, i, code, env, catch=True))
        except Failure as f:
            failures.append(f)
    if values or not branches:
        return values[0] if values else NIL
    _composite(ctx, failures, "try-all")


CONTROL_FORMS = declare_forms({
    "seq": (_seq, CODE_ONLY),
    "par": (_concurrent("par", _run_par), CODE_ONLY),
    "pursue": (_concurrent("pursue", _run_pursue), CODE_ONLY),
    "try-in-order": (_concurrent("try-in-order", _run_try_in_order), CODE_ONLY),
    "try-all": (_concurrent("try-all", _run_try_all), CODE_ONLY),
})
"""The control forms: every sub-form is a branch (code)."""
