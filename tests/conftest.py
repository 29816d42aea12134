"""Shared helpers for the tests."""

import pytest

from semplan.plan import EvalResult, PlanContext, evaluate, plan_language


def run(text: str, **kwargs) -> EvalResult:
    """Evaluate a program in a fresh plan context."""
    return evaluate(text, "<test>", PlanContext(plan_language(), **kwargs))


@pytest.fixture
def lisp():
    return run
