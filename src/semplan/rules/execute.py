"""Running an executable semspec: apply its ``:fn`` to its ``:args`` in a plan context."""

from __future__ import annotations

from typing import Any

from semplan.plan.context import PlanContext
from semplan.plan.program import EvalResult, run_to_end
from semplan.plan.tasks import Kind
from semplan.rules.interpreter import knowledge_context
from semplan.rules.rulebase import RuleBase
from semplan.semspec.semspec import Semspec


def program_call(program: Semspec) -> tuple[Any, list]:
    """The function and argument list of an executable semspec (a single argument may stand alone)."""
    if not program.executable:
        raise ValueError("not an executable semspec: it needs :fn (and :args)")
    args = program.get("args", ())
    return program["fn"], list(args) if type(args) is tuple else [args]


def execute(program: Semspec, rules: RuleBase, *, robot: Any = None, ctx: PlanContext | None = None,
            knowledge: Any = None) -> EvalResult:
    """Run ``program`` (with the rule base's knowledge loaded) with ``robot`` and ``knowledge`` of the
    world; failures are results, not exceptions."""
    run = ctx if ctx is not None else knowledge_context(rules, robot=robot, knowledge=knowledge)
    fn, args = program_call(program)

    def call() -> Any:
        return run.run_task("program", (), Kind.ROOT_CALL, lambda: run.apply(fn, args))
    return run_to_end(lambda: run.guarded(call), run)
