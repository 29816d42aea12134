"""16 cups against 4: is a run's time linear in the cups?

Two 16-cup kitchens answer different questions. ``kitchen-long`` grows its tables with the cups: 16
cups start as densely, and their goal places stand as far apart, as the kitchen's 4 do, so four times
the cups is four times the same task (the target is judged on it). The kitchen with ``cups: 16`` puts
them on the same two tables: a crowded table, where each placement has more neighbours to avoid. Both
are timed on the same seeds in turn with the 4-cup kitchen, so that the machine's drift cancels.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from typing import Any

from semplan.bench.floor import floor
from semplan.experiment.worker import Job, SourceKind, Spec, Worker, frozen_heap

GROWN_SCENE = "kitchen-long"   # the shipped kitchen whose tables grow with the cups (sized for 16)
Stage = Callable[[str, int, int], None]   # (what, done, total)


def sixteen_cups(semspec: str) -> str:
    """The 4-cup semspec asking for 16 ("set the table for sixteen")."""
    if "(:quantity . 4)" not in semspec:
        raise ValueError("expected a semspec with (:quantity . 4)")
    return semspec.replace("(:quantity . 4)", "(:quantity . 16)")


def cup_specs(semspec: str) -> dict[str, Spec]:
    """The three kitchens timed: 4 cups, 16 on tables grown with them, 16 on the 4-cup tables."""
    big = sixteen_cups(semspec)
    return {"four": Spec(semspec, SourceKind.SEMSPEC),
            "grown": Spec(big, SourceKind.SEMSPEC, scene=GROWN_SCENE),
            "crowded": Spec(big, SourceKind.SEMSPEC, scene_params=(("cups", 16),))}


def median_ratio(times: list[float], reference: list[float]) -> float:
    """The median of ``times`` over the median of ``reference``."""
    if not times or not reference:
        raise ValueError("a ratio of medians needs times on both sides")
    return statistics.median(times) / statistics.median(reference)


def compare_cups(workers: dict[str, Worker], seeds: list[int], floor_seeds: list[int],
                 progress: Stage | None = None) -> dict[str, Any]:
    """Each seed run by the ``four``, ``grown`` and ``crowded`` workers in turn (each loaded and warm),
    then the PyBullet floors of ``floor_seeds``: per-run medians, the 16 / 4 ratios of the runs and of
    the floors, the navigations per cup and how many runs reached the goal."""
    if not seeds or not floor_seeds:
        raise ValueError("comparing the kitchens needs at least one seed and one floor seed")
    say = progress or (lambda stage, done, total: None)
    times: dict[str, list[float]] = {k: [] for k in workers}
    navigations: dict[str, list[int]] = {k: [] for k in workers}
    reached = dict.fromkeys(workers, 0)
    for i, seed in enumerate(seeds):
        say("16 cups (tables grown, and crowded) against 4", i, len(seeds))
        for name, worker in workers.items():
            start = time.perf_counter()
            record = worker.run(Job(seed))
            times[name].append(time.perf_counter() - start)
            navigations[name].append(int(record["navigations"]))
            reached[name] += bool(record["goal_reached"])
    floors: dict[str, list[float]] = {}
    for name, worker in workers.items():
        say(f"the PyBullet floor: {name}", 0, 1)
        floors[name] = floor(_runner(worker), floor_seeds, repeats=1)["floor_ms_by_seed"]
    cups = {"four": 4, "grown": 16, "crowded": 16}
    out: dict[str, Any] = {"seeds": seeds, "floor_seeds": floor_seeds}
    for name in workers:
        out[f"{name}_run_ms"] = statistics.median(times[name]) * 1000
        out[f"{name}_floor_ms"] = statistics.median(floors[name])
        out[f"{name}_navigations_per_cup"] = statistics.mean(navigations[name]) / cups[name]
        out[f"{name}_reached_goal"] = reached[name]
    for name in ("grown", "crowded"):
        out[f"{name}_to_four"] = median_ratio(times[name], times["four"])
        out[f"{name}_floor_to_four"] = median_ratio(floors[name], floors["four"])
    return out


def _runner(worker: Worker) -> Callable[[int], Any]:
    """``worker``'s run of a seed, as ``floor`` times it."""
    return lambda seed: worker.run(Job(seed))


def measure_cups(semspec: str, seeds: list[int], floor_seeds: list[int],
                 progress: Stage | None = None) -> dict[str, Any]:
    """``compare_cups`` with the three kitchens loaded here (and closed after), the heap frozen as an
    exploration freezes it."""
    workers = {name: Worker(spec) for name, spec in cup_specs(semspec).items()}
    try:
        for worker in workers.values():
            worker.run(Job(seeds[0] if seeds else 0))   # loaded and interpreted outside the timing
        with frozen_heap():
            return compare_cups(workers, seeds, floor_seeds, progress)
    finally:
        for worker in workers.values():
            worker.close()


__all__ = ["GROWN_SCENE", "compare_cups", "cup_specs", "measure_cups", "median_ratio", "sixteen_cups"]
