"""Manner: the declared parameters the basic plans read from the running program (section 3.4).

A manner such as *gently* rebinds a dynamic variable around a call (``(let ((*grasp-strength* ...))
(pick o))``) without changing any signature. The plan layer declares which variables the basic plans
read, checks their values, and hands them to the robot as one ``Manner``; a robot never looks a rule
file's variable up by name.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from semplan.lisp.errors import failure
from semplan.lisp.printer import to_string
from semplan.lisp.types import Symbol


def _count(v: Any) -> bool:
    return type(v) is int and v >= 1


def _amount(v: Any) -> bool:
    return type(v) in (int, float) and v >= 0 and math.isfinite(v)


@dataclass(frozen=True)
class Parameter:
    """One declared parameter: its dynamic variable (``*name*``), the ``Manner`` field it fills, the
    plans that read it, and what a value must be."""

    name: str
    field: str
    plans: tuple[str, ...]
    valid: Callable[[Any], bool]
    expected: str


PARAMETERS: tuple[Parameter, ...] = (
    # the gripper's force (manners such as gently scale it)
    Parameter("grasp-strength", "grasp_strength", ("pick",), _amount, "a number >= 0"),
    # valid base poses (or places) ranked per resolution
    Parameter("base-candidates", "base_candidates", ("go-to", "place", "reference"), _count, "an integer >= 1"),
    # cost per metre the base drives to a pose
    Parameter("drive-weight", "drive_weight", ("go-to", "reference"), _amount, "a number >= 0"),
    # cost per metre between a base pose and the targets it serves
    Parameter("target-weight", "target_weight", ("go-to", "reference"), _amount, "a number >= 0"),
)
_VARIABLES = tuple(Symbol(f"*{p.name}*") for p in PARAMETERS)


@dataclass(frozen=True)
class Manner:
    """How the basic plans are to be done, as the running program binds the declared parameters."""

    grasp_strength: float = 1.0
    base_candidates: int = 10
    drive_weight: float = 1.0
    target_weight: float = 0.5

    @classmethod
    def read(cls, dynamic: Mapping[Any, Any]) -> Manner:
        """The values bound to the declared parameters' variables (defaults where unbound); a bad value
        is a ``type-error`` failure naming the variable."""
        values: dict[str, Any] = {}
        for p, variable in zip(PARAMETERS, _VARIABLES, strict=True):
            v = dynamic.get(variable)
            if v is None:
                continue
            if not p.valid(v):
                raise failure("type-error", v, message=f"*{p.name}* must be {p.expected}, got {to_string(v)}")
            values[p.field] = v
        return cls(**values)


def manner_of(ctx: Any) -> Manner:
    """The manner the running program's dynamic bindings give (the defaults without a program)."""
    dynamic = getattr(ctx, "dynamic", None)
    if dynamic is None:
        return Manner()
    key: tuple[Any, ...] = tuple((type(v), v) for v in (dynamic.get(variable) for variable in _VARIABLES))
    try:
        hash(key)
    except TypeError:   # a value that cannot be a key (it is not a valid one either: read says why)
        return Manner.read(dynamic)
    return _manner(key)   # asked at every basic plan: read once per binding


@functools.lru_cache(maxsize=64)
def _manner(bound: tuple[Any, ...]) -> Manner:
    return Manner.read({v: value for v, (_, value) in zip(_VARIABLES, bound, strict=True)
                        if value is not None})
