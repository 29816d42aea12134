"""The benchmarks' targets: each names the figure it judges and says, as written, what it asks; a
figure is met or not met, never rounded into meeting it."""

from __future__ import annotations

import operator
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Target:
    """A bound on one figure: ``figure`` (its key) compared with ``limit`` by ``compare``."""

    figure: str
    limit: float
    compare: Callable[[float, float], bool]
    text: str

    def met(self, figures: Mapping[str, Any]) -> bool:
        """Whether the figure, as measured, is within the bound."""
        return bool(self.compare(float(figures[self.figure]), self.limit))


def at_most(figure: str, limit: float, text: str) -> Target:
    """``figure <= limit``."""
    return Target(figure, limit, operator.le, text)


def below(figure: str, limit: float, text: str) -> Target:
    """``figure < limit``."""
    return Target(figure, limit, operator.lt, text)


def at_least(figure: str, limit: float, text: str) -> Target:
    """``figure >= limit``."""
    return Target(figure, limit, operator.ge, text)


def judge(figures: Mapping[str, Any], targets: Mapping[str, Target]) -> dict[str, dict[str, Any]]:
    """Each target with the figure it judges, that figure's value, the target as written, and whether
    it is met."""
    return {name: {"figure": t.figure, "value": figures[t.figure], "target": t.text, "met": t.met(figures)}
            for name, t in targets.items()}


def verdict(met: bool) -> str:
    """How a report says it: "met" or "not met"."""
    return "met" if met else "not met"


__all__ = ["Target", "at_least", "at_most", "below", "judge", "verdict"]
