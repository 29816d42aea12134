"""Metrics: what a projected run measured, gathered by observing its events (``world.events``)."""

from __future__ import annotations

from dataclasses import dataclass, field

from semplan.lisp.printer import to_string
from semplan.lisp.types import Designator
from semplan.plan.manner import Manner
from semplan.world.spatial.navigation import path_length


@dataclass
class Metrics:
    """A run's figures: how far the base drove and along which path, how often it drove, picked and
    placed, what the tray carried on each trip (and where on it), and the grasp strength each pick used."""

    distance: float = 0.0
    navigations: int = 0
    picks: int = 0
    places: int = 0
    tray_loads: list[int] = field(default_factory=list)
    path: list[tuple[float, float]] = field(default_factory=list)
    perceptions: list[tuple[str, str]] = field(default_factory=list)
    grasps: list[tuple[str, float]] = field(default_factory=list)   # (object, grasp strength used)
    tray_poses: list[list[tuple[str, tuple[float, float, float]]]] = field(default_factory=list)  # per trip
    go_arounds: dict[str, int] = field(default_factory=dict)   # furniture -> times the base went around it
    loading: list[tuple[str, tuple[float, float, float]]] = field(default_factory=list, repr=False)
    speech: list[tuple[str, tuple[str, ...]]] = field(default_factory=list)   # (text said, the people who heard it)
    handovers: list[tuple[str, str]] = field(default_factory=list)           # (object, the person given it)
    breakages: list[tuple[str, float]] = field(default_factory=list)    # (object, the grasp's force)
    drops: list[tuple[str, float]] = field(default_factory=list)   # (object, the grasp's force)

    # -- world.events.RunObserver ---------------------------------------------------------------------
    def started(self, pose: tuple[float, float, float]) -> None:
        self.path.append(pose[:2])

    def drove(self, path: list[tuple[float, float]]) -> None:
        self.distance += path_length(path)
        self.path.extend(path[1:])
        self.navigations += 1

    def perceived(self, name: str, desig: Designator) -> None:
        self.perceptions.append((name, to_string(desig)))

    def picked(self, name: str, manner: Manner) -> None:
        self.picks += 1
        self.grasps.append((name, manner.grasp_strength))

    def broke(self, name: str, force: float) -> None:
        self.breakages.append((name, round(force, 4)))

    def dropped(self, name: str, force: float) -> None:
        self.drops.append((name, round(force, 4)))

    def placed(self, name: str) -> None:
        self.places += 1

    def loaded(self, name: str, tray: str, pose: tuple[float, float, float]) -> None:
        self.loading.append((name, pose))

    def carried(self, tray: str, load: list[str]) -> None:
        self.tray_loads.append(len(load))
        self.tray_poses.append(self.loading)
        self.loading = []

    def said(self, text: str, hearers: tuple[str, ...]) -> None:
        self.speech.append((text, hearers))

    def handed(self, name: str, person: str) -> None:
        self.handovers.append((name, person))
