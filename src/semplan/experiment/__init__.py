"""Runs: one projected run of a semspec or program (``run``), and explorations over many seeds and
parameter values (``explore``), with statistics, the parameter store and plots.

The names below are loaded from their modules when first asked for (PEP 562): a command that makes
one run (``semplan run``) does not load the explorations' trace store and SQLAlchemy with them."""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:   # what the names are, for type checkers (at run time they load when asked for)
    from semplan.experiment.exploration import Exploration, exploration_key, explore
    from semplan.experiment.single import Prepared, ProgramError, prepare, run
    from semplan.experiment.worker import Job, Spec, Worker

# name -> the module of this package that defines it
_HOMES = {
    "Exploration": "exploration", "exploration_key": "exploration", "explore": "exploration",
    "Prepared": "single", "ProgramError": "single", "prepare": "single", "run": "single",
    "Job": "worker", "Spec": "worker", "Worker": "worker",
}

__all__ = ["Exploration", "Job", "Prepared", "ProgramError", "Spec", "Worker", "explore", "exploration_key",
           "prepare", "run"]


def __getattr__(name: str) -> Any:
    home = _HOMES.get(name)
    if home is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f"{__name__}.{home}"), name)
    globals()[name] = value   # asked once
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *__all__})
