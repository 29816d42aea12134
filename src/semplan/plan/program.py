"""Running a plan-language program: the full language, a fresh context, and the result of a run."""

from __future__ import annotations

import io
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from semplan.framestack import with_room
from semplan.limits import OUTPUT_CHARS
from semplan.lisp import core_language
from semplan.lisp.errors import Failure, LispSignal, failure
from semplan.lisp.evaluator import Language
from semplan.lisp.printer import to_string
from semplan.lisp.reader import read_all
from semplan.lisp.types import NIL
from semplan.plan.context import PlanContext
from semplan.plan.control import CONTROL_FORMS
from semplan.plan.designators import DESIGNATOR_FORMS
from semplan.plan.handling import HANDLING_FORMS
from semplan.plan.robot import plan_builtins
from semplan.plan.tasks import Status, TaskTree


def plan_language(extra_builtins: dict | None = None) -> Language:
    """The whole plan language: core Lisp, failure handling, control forms, designators, basic plans."""
    forms = {**HANDLING_FORMS, **CONTROL_FORMS, **DESIGNATOR_FORMS}
    return core_language().extend(forms, {**plan_builtins(), **(extra_builtins or {})})


@dataclass
class EvalResult:
    """What a program run produced: its last value, captured output, escaping failure, task tree."""

    value: Any
    output: str
    failure: Failure | None
    tasks: TaskTree
    limit: int = OUTPUT_CHARS   # characters its printed value and task tree may have (``--limit output``)

    @property
    def ok(self) -> bool:
        return self.failure is None

    def to_json(self) -> dict[str, Any]:
        return {
            "value": to_string(self.value, limit=self.limit) if self.failure is None else None,
            "output": self.output,
            "failure": self.failure.to_json() if self.failure is not None else None,
            "tasks": self.tasks.root.to_json(self.limit),
        }


def run_forms(forms: list, ctx: PlanContext) -> EvalResult:
    """Evaluate ``forms`` in order; a failure that escapes ends the run and is returned, not raised."""
    def forms_in_order() -> Any:
        value: Any = NIL
        for form in forms:
            value = ctx.eval(form, keep=True)
        return value
    return run_to_end(forms_in_order, ctx)


def run_to_end(thunk: Callable[[], Any], ctx: PlanContext) -> EvalResult:
    """Run ``thunk`` (a program, or its call) in ``ctx`` and close the task tree: a failure that escapes
    is the result, not raised; so is a (retry)/(return) whose handler form has already exited."""
    value: Any = NIL
    escaped: Failure | None = None
    try:
        value = with_room(thunk)   # the evaluation's frames, up and down, in one chunk of memory
    except Failure as f:
        escaped = f
    except LispSignal as s:  # a (retry)/(return) whose handler form has already exited
        escaped = failure("control-error", message=f"({s}) escaped its with-failure-handling form")
    ctx.tasks.finish(Status.FAILED if escaped else Status.SUCCEEDED, escaped, value)
    out = ctx.output.getvalue() if isinstance(ctx.output, io.StringIO) else ""
    return EvalResult(value, out, escaped, ctx.tasks, ctx.limits.output)


def evaluate(text: str, file: str = "<input>", ctx: PlanContext | None = None) -> EvalResult:
    """Read and run a program text (``ReadError`` propagates: it is the caller's to report)."""
    ctx = ctx if ctx is not None else PlanContext(plan_language())
    return run_forms(read_all(text, file, ctx.limits.nesting), ctx)
