"""``semplan bench``: the figures the issues set targets for, measured on this machine."""

from __future__ import annotations

import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

from semplan.experiment.explore import explore
from semplan.experiment.worker import Job, Spec, Worker
from semplan.semspec import read_semspec
from semplan.traces.store import TraceStore

SEMSPEC = ("[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 4)]) "
           "(:manner . [(:affectingspatialaction . use) (:actee . tray)])]")


def bench(runs: int = 340, single_runs: int = 60, workers: int = 2) -> dict[str, Any]:
    """Per-run median (one process, record included), preparation time (rules loaded and the semspec
    interpreted), DB write overhead, throughput on 1 and 2 workers, and the wall time of ``runs`` runs."""
    spec = Spec(SEMSPEC, "semspec")
    worker = Worker(spec)
    times, writes = [], []
    with tempfile.TemporaryDirectory() as tmp:
        store = TraceStore(f"sqlite:///{Path(tmp) / 'bench.sqlite'}")
        store.open_exploration("bench", SEMSPEC, "kitchen", {}, "null", fresh=True)
        for seed in range(single_runs):
            start = time.perf_counter()
            record = worker.run(Job(seed))
            times.append(time.perf_counter() - start)
            start = time.perf_counter()
            store.save({**record, "exploration": "bench"})
            writes.append(time.perf_counter() - start)
        store.close()
        from semplan.experiment.single import prepare

        interp = []
        for _ in range(20):
            start = time.perf_counter()
            prepare(read_semspec(SEMSPEC), worker.world.scene)
            interp.append(time.perf_counter() - start)
        worker.close()
        start = time.perf_counter()
        exploration = explore(spec, runs, 0, None, workers, "local", None,
                              f"sqlite:///{Path(tmp) / 'wall.sqlite'}", False)
        wall = time.perf_counter() - start
        n = max(20, runs // 3)   # the speed-up: the same n runs on 1 and on 2 workers, start-up included
        start = time.perf_counter()
        explore(spec, n, 0, None, 1, "local", None, f"sqlite:///{Path(tmp) / 'one.sqlite'}", False)
        wall_one = time.perf_counter() - start
        start = time.perf_counter()
        explore(spec, n, 0, None, workers, "local", None, f"sqlite:///{Path(tmp) / 'two.sqlite'}", False)
        wall_two = time.perf_counter() - start
    per_run = statistics.median(times)
    return {
        "run_median_ms": per_run * 1000,
        "interpret_ms": statistics.median(interp) * 1000,
        "parse_ms": _parse_ms(),
        "db_write_median_ms": statistics.median(writes) * 1000,
        "db_write_share": statistics.median(writes) / per_run,
        "runs_per_s_2_workers": n / wall_two,
        "runs_per_s_1_worker": n / wall_one,
        "speedup_1_to_2": wall_one / wall_two,
        "wall_s_340_runs_2_workers": wall * 340 / runs,
        "runs": runs, "reached_goal": sum(1 for r in exploration.rows if r["goal_reached"]),
    }


def _parse_ms() -> float:
    """Median time to parse the paper's sentence (the grammar compiled beforehand)."""
    from semplan.language import load_lexicon, parse

    lexicon = load_lexicon()
    parse("set the table for four using the tray", lexicon)
    times = []
    for _ in range(20):
        start = time.perf_counter()
        parse("set the table for four using the tray", lexicon)
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1000
