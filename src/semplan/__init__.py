"""semplan: robot programs from GUM semantic specifications, interpretation rules and projection.

``semplan.run`` is ``semplan.pipeline.single.run`` (interpret a semspec or read a program, and project
it), loaded on first use, so that ``import semplan`` does not start a simulator.
"""

from semplan.lazy import lazy_names

__version__ = "0.1.0"

__getattr__, __dir__ = lazy_names(__name__, {"run": "semplan.pipeline.single"})
