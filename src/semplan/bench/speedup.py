"""The 1 -> 2 worker speed-up as a share of the co-running ceiling measured in the same call.

Two processes making runs at once slow each other down on a machine's shared cores (``corunning``);
that bounds what a second worker can add, whatever semplan does around its runs, and it moves with
the machine's load. So the speed-up is judged against the ceiling measured minutes before it: the
share ``speed-up / ceiling`` says how much of what the machine allows the explorations reach.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from semplan.bench.corunning import corunning
from semplan.experiment.exploration import explore
from semplan.experiment.worker import Spec, Worker, frozen_heap

Stage = Callable[[str, int, int], None]   # (what, done, total)


def share_of_ceiling(speedup: float, ceiling: float) -> float:
    """How much of the co-running ceiling a speed-up reaches (1.0: all a second worker can add)."""
    if ceiling <= 0:
        raise ValueError(f"a speed-up ceiling must be > 0, got {ceiling!r}")
    return speedup / ceiling


def worker_speedup(spec: Spec, runs: int, folder: Path, *, workers: int = 2, pairs: int = 2,
                   progress: Stage | None = None) -> dict[str, Any]:
    """The same ``runs`` seeds explored on 1 and on ``workers`` workers, in turn, ``pairs`` times (the
    machine's drift between the two halves of a pair stays small), each into its own store in
    ``folder``. Returns the speed-up with start-up included (wall over wall), from the first run saved
    to the last (start-up left out), the throughputs, and when the first run was saved."""
    if runs < 2:
        raise ValueError("the speed-up needs at least 2 runs per exploration")
    if pairs < 1:
        raise ValueError("the speed-up needs at least one pair of explorations")
    say = progress or (lambda stage, done, total: None)
    wall: dict[int, float] = {1: 0.0, workers: 0.0}
    steady: dict[int, float] = {1: 0.0, workers: 0.0}   # from the first run saved to the last
    first_saved: dict[int, list[float]] = {1: [], workers: []}
    for rep in range(pairs):
        for count in (1, workers):
            saved: list[float] = []
            what = f"{runs} runs on {count} worker{'s' if count > 1 else ''}"

            def saving(done: int, total: int, what: str = what, saved: list[float] = saved) -> None:
                if done:
                    saved.append(time.perf_counter())
                say(what, done, total)

            start = time.perf_counter()
            explore(spec, runs, workers=count, db=f"sqlite:///{folder / f'speedup-{count}-{rep}.sqlite'}",
                    progress=saving)
            wall[count] += time.perf_counter() - start
            steady[count] += saved[-1] - saved[0]
            first_saved[count].append(saved[0] - start)
    return {"runs": runs, "pairs": pairs, "workers": workers,
            "speedup": wall[1] / wall[workers],
            "speedup_after_start": steady[1] / steady[workers],
            "runs_per_s_1_worker": pairs * runs / wall[1],
            "runs_per_s_2_workers": pairs * runs / wall[workers],
            "first_run_saved_s_1_worker": statistics.median(first_saved[1]),
            "first_run_saved_s_2_workers": statistics.median(first_saved[workers])}


def speedup_against_ceiling(loaded: Worker, runs: int, folder: Path, *, seeds: list[int], rounds: int = 3,
                            pairs: int = 2, progress: Stage | None = None) -> dict[str, Any]:
    """In one call: the co-running ceiling (``loaded``'s runs of ``seeds`` alone and in two processes
    at once, ``rounds`` times), then right after it the 1 -> 2 worker speed-up of ``loaded.spec``
    (``runs`` seeds, ``pairs`` pairs), and the speed-up's share of that ceiling (with start-up, and
    without)."""
    say = progress or (lambda stage, done, total: None)
    say("two processes making runs at once, against one alone", 0, 1)
    with frozen_heap():   # as an exploration's runs are made
        shared = corunning(loaded, seeds, rounds=rounds)
    speed = worker_speedup(loaded.spec, runs, folder, pairs=pairs, progress=progress)
    ceiling = shared["speedup_ceiling"]
    return {"corunning": shared, **speed, "speedup_ceiling": ceiling,
            "share_of_ceiling": share_of_ceiling(speed["speedup"], ceiling),
            "share_of_ceiling_after_start": share_of_ceiling(speed["speedup_after_start"], ceiling)}


__all__ = ["share_of_ceiling", "speedup_against_ceiling", "worker_speedup"]
