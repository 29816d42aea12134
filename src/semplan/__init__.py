"""semplan: robot programs from GUM semantic specifications, interpretation rules and projection.

``semplan.run`` is ``semplan.experiment.single.run`` (interpret a semspec or read a program, and project
it), loaded on first use (PEP 562), so that ``import semplan`` does not start a simulator.
"""

import importlib
from typing import Any

__version__ = "0.1.0"


def __getattr__(name: str) -> Any:
    if name != "run":
        raise AttributeError(f"module 'semplan' has no attribute {name!r}")
    return importlib.import_module("semplan.experiment.single").run
