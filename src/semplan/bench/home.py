"""The apartment against the kitchen: does a home with rooms, walls and people cost more per basic action?

The same instruction ("set the table for four using the tray") runs in both scenes on the same seeds,
in turn, so that the machine's drift cancels. A run in the apartment drives farther and through
doorways, so it is judged per basic action (go-to, pick, place and perceive, as the run's record
counts them), not per run.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from typing import Any

from semplan.experiment.worker import Job, SourceKind, Spec, Worker

HOME_SCENE = "apartment"
Stage = Callable[[str, int, int], None]   # (what, done, total)


def actions(record: dict[str, Any]) -> int:
    """The basic actions a run's record counts: drives, picks, places and perceptions."""
    perceived = sum(1 for e in record.get("events") or () if e.get("kind") == "perceived")
    return int(record["navigations"]) + int(record["picks"]) + int(record["places"]) + perceived


def home_spec(spec: Spec) -> Spec:
    """``spec`` run in the apartment."""
    return Spec(spec.source, spec.kind, scene=HOME_SCENE, rules=spec.rules, params=spec.params)


def compare_home(kitchen: Worker, home: Worker, seeds: list[int], progress: Stage | None = None) -> dict[str, Any]:
    """Each seed run in the kitchen and in the apartment in turn (both workers loaded and warm): the
    per-run medians, the medians of the time per basic action, their ratio, and the goals reached."""
    if not seeds:
        raise ValueError("comparing the scenes needs at least one seed")
    say = progress or (lambda stage, done, total: None)
    per_action: dict[str, list[float]] = {"kitchen": [], "home": []}
    per_run: dict[str, list[float]] = {"kitchen": [], "home": []}
    reached = {"kitchen": 0, "home": 0}
    for i, seed in enumerate(seeds):
        say("the apartment against the kitchen", i, len(seeds))
        for name, worker in (("kitchen", kitchen), ("home", home)):
            start = time.perf_counter()
            record = worker.run(Job(seed))
            elapsed = time.perf_counter() - start
            per_run[name].append(elapsed)
            per_action[name].append(elapsed / max(actions(record), 1))
            reached[name] += bool(record["goal_reached"])
    kitchen_ms = statistics.median(per_action["kitchen"]) * 1000
    home_ms = statistics.median(per_action["home"]) * 1000
    return {"seeds": seeds, "kitchen_action_ms": kitchen_ms, "home_action_ms": home_ms,
            "home_to_kitchen_per_action": home_ms / kitchen_ms,
            "kitchen_run_ms": statistics.median(per_run["kitchen"]) * 1000,
            "home_run_ms": statistics.median(per_run["home"]) * 1000,
            "kitchen_reached_goal": reached["kitchen"], "home_reached_goal": reached["home"]}


def measure_home(semspec: str, seeds: list[int], progress: Stage | None = None) -> dict[str, Any]:
    """``compare_home`` with its own two workers, loaded and warmed on a seed outside ``seeds``."""
    kitchen = Worker(Spec(semspec, SourceKind.SEMSPEC))
    home = Worker(home_spec(Spec(semspec, SourceKind.SEMSPEC)))
    try:
        for worker in (kitchen, home):
            worker.run(Job(max(seeds, default=0) + 1))
        return compare_home(kitchen, home, seeds, progress)
    finally:
        kitchen.close()
        home.close()
