"""What a projected run tells its observers as it goes: where the base drove, what was seen, picked up,
put down and carried on the tray, what it said and handed to whom. Metrics (``semplan.pipeline.metrics``) are one observer."""

from __future__ import annotations

from typing import Protocol

from semplan.lisp.types import Designator
from semplan.plan.manner import Manner

Point = tuple[float, float]


class RunObserver(Protocol):
    """Told each event of one run, in order."""

    def started(self, pose: tuple[float, float, float]) -> None:
        """The run begins with the base at ``pose`` (x, y, yaw)."""

    def drove(self, path: list[Point]) -> None:
        """The base drove ``path`` (from where it stood to where it stands now)."""

    def perceived(self, name: str, desig: Designator) -> None:
        """The camera found object ``name`` for ``desig``."""

    def picked(self, name: str, manner: Manner) -> None:
        """The gripper took ``name``, in ``manner``."""

    def broke(self, name: str, force: float) -> None:
        """A grasp of ``force`` broke ``name`` (too strong for its fragility)."""

    def dropped(self, name: str, force: float) -> None:
        """``name`` slipped from a grasp of ``force`` while carried (too weak for the load)."""

    def placed(self, name: str) -> None:
        """The gripper put ``name`` down (it stood, or the run fails next)."""

    def loaded(self, name: str, tray: str, pose: tuple[float, float, float]) -> None:
        """``name`` was put on the tray ``tray`` at ``pose`` (x, y, yaw in the tray's frame)."""

    def carried(self, tray: str, load: list[str]) -> None:
        """The tray ``tray`` was carried elsewhere (more than 0.5 m) with ``load`` on it."""

    def said(self, text: str, hearers: tuple[str, ...]) -> None:
        """The robot said ``text``; ``hearers`` are the people near enough to hear it."""

    def handed(self, name: str, person: str) -> None:
        """The gripper handed object ``name`` to ``person``."""
