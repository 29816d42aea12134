"""How a run is projected, as one value: the seed, the parameters, the bounds and what is shown of it.

``RunSettings`` is passed whole from the command line (or the Python API) to the projection, so no
layer spells the settings out again; ``replace`` (or ``with_seed``) gives a variant.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

from semplan.limits import DEFAULT_LIMITS, Limits


@dataclass(frozen=True)
class RunSettings:
    """One projection's settings: ``seed`` of the scene and every sampler; ``params`` bind the
    program's dynamic variables (``{"max-tray-load": 2}``); ``preferred`` maps a support type to poses
    to try first when placing on it; ``max_rejections`` consecutive rejected samples exhaust a location
    designator; ``limits`` bound the run; ``render`` is a file prefix for PREFIX-start.png,
    PREFIX-end.png and PREFIX-top.png; ``gui`` shows the run in the PyBullet window at ``speed`` (1.0:
    real time, 0: as fast as it goes) and keeps it open ``hold`` seconds afterwards (< 0: until Enter)."""

    seed: int = 0
    params: dict[str, Any] = field(default_factory=dict)
    preferred: dict | None = None
    max_rejections: int = 30
    limits: Limits = DEFAULT_LIMITS
    render: str | None = None
    gui: bool = False
    speed: float = 1.0
    hold: float = 0.0

    def with_seed(self, seed: int) -> RunSettings:
        """The same settings for another seed."""
        return replace(self, seed=seed)
