"""The CRAM-style plan layer: failures, failure handling, control forms, task tree, designators."""

from semplan.plan.context import PlanContext
from semplan.plan.failures import DEFAULT_HIERARCHY, FailureTypes
from semplan.plan.program import EvalResult, evaluate, plan_language, run_forms
from semplan.plan.tasks import TaskNode, TaskTree

__all__ = ["DEFAULT_HIERARCHY", "EvalResult", "FailureTypes", "PlanContext", "TaskNode", "TaskTree",
           "evaluate", "plan_language", "run_forms"]
