"""The PyBullet floor of a run: the raw PyBullet calls a projected run makes, recorded from the run
itself and replayed, timed, in the same process. The ratio run / floor is what semplan costs around
its physics; the counts say which calls the run makes how often.
"""

from __future__ import annotations

import functools
import statistics
import time
from collections import Counter
from collections.abc import Callable
from typing import Any

from semplan.world.simulation import bullet

Call = tuple[str, tuple, dict]


def record_calls(thunk: Callable[[], Any]) -> tuple[Any, list[Call]]:
    """Run ``thunk`` with every PyBullet function recorded (name, arguments) in call order."""
    pb = bullet.pb
    calls: list[Call] = []
    names = [n for n in dir(pb) if not n.startswith("_") and n[:1].islower() and callable(getattr(pb, n))]
    originals = {n: getattr(pb, n) for n in names}

    def recorder(name: str, fn: Callable) -> Callable:
        def call(*args: Any, **kwargs: Any) -> Any:
            calls.append((name, args, kwargs))
            return fn(*args, **kwargs)
        return call

    for n in names:
        setattr(pb, n, recorder(n, originals[n]))
    try:
        result = thunk()
    finally:
        for n, fn in originals.items():
            setattr(pb, n, fn)
    return result, calls


def replay_seconds(calls: list[Call]) -> float:
    """Make the recorded calls again, in order, and return how long they took."""
    pb = bullet.pb
    bound = [(getattr(pb, name), args, kwargs) for name, args, kwargs in calls]
    start = time.perf_counter()
    for fn, args, kwargs in bound:
        fn(*args, **kwargs)
    return time.perf_counter() - start


def floor(run: Callable[[int], Any], seeds: list[int], repeats: int = 3) -> dict[str, Any]:
    """For each seed: the run's time (median of ``repeats``) and its PyBullet calls' time (median of as
    many replays); ``run(seed)`` must restore the world itself (a projection does)."""
    run_ms, floor_ms = [], []
    counts: Counter[str] = Counter()
    for seed in seeds:
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            run(seed)
            times.append(time.perf_counter() - start)
        _, calls = record_calls(functools.partial(run, seed))
        counts.update(name for name, _, _ in calls)
        replays = [replay_seconds(calls) for _ in range(repeats)]
        run_ms.append(statistics.median(times) * 1000)
        floor_ms.append(statistics.median(replays) * 1000)
    n = len(seeds)
    return {"seeds": seeds, "run_median_ms": statistics.median(run_ms), "floor_ms": statistics.median(floor_ms),
            "ratio": sum(run_ms) / sum(floor_ms), "floor_ms_by_seed": floor_ms,
            "calls_per_run": {k: round(v / n, 1) for k, v in counts.most_common()}}


__all__ = ["floor", "record_calls", "replay_seconds"]
