"""Running an executable semspec: apply its ``:fn`` to its ``:args`` in a plan context."""

from __future__ import annotations

from typing import Any

from semplan.lisp.errors import Failure, LispSignal, failure
from semplan.lisp.types import NIL
from semplan.plan.context import PlanContext
from semplan.plan.program import EvalResult
from semplan.plan.tasks import Kind, Status
from semplan.rules.interpreter import knowledge_context
from semplan.rules.rulebase import RuleBase
from semplan.semspec.semspec import Semspec


def program_call(program: Semspec) -> tuple[Any, list]:
    """The function and argument list of an executable semspec (a single argument may stand alone)."""
    if not program.executable:
        raise ValueError("not an executable semspec: it needs :fn (and :args)")
    args = program.get("args", ())
    return program["fn"], list(args) if type(args) is tuple else [args]


def execute(program: Semspec, rules: RuleBase, robot: Any = None, ctx: PlanContext | None = None,
            knowledge: Any = None) -> EvalResult:
    """Run ``program`` (with the rule base's knowledge loaded) with ``robot`` and ``knowledge`` of the
    world; failures are results, not exceptions."""
    if ctx is None:
        ctx = knowledge_context(rules, robot=robot, knowledge=knowledge)
    fn, args = program_call(program)
    value: Any = NIL
    escaped: Failure | None = None
    try:
        value = ctx.guarded(lambda: ctx.run_task("program", (), Kind.ROOT_CALL, lambda: ctx.apply(fn, args)))
    except Failure as f:
        escaped = f
    except LispSignal as s:
        escaped = failure("control-error", message=f"({s}) escaped its with-failure-handling form")
    ctx.tasks.finish(Status.FAILED if escaped else Status.SUCCEEDED, escaped, value)
    output = ctx.output.getvalue() if hasattr(ctx.output, "getvalue") else ""
    return EvalResult(value, output, escaped, ctx.tasks)
