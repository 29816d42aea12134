"""``semplan bench``: the figures the issues set targets for, measured on this machine."""

from __future__ import annotations

import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from semplan.bench.corunning import corunning
from semplan.bench.floor import floor
from semplan.experiment.exploration import explore
from semplan.experiment.worker import Job, SourceKind, Spec, Worker, frozen_heap
from semplan.language import load_lexicon, parse
from semplan.pipeline.single import prepare
from semplan.semspec import read_semspec
from semplan.traces.store import TraceStore

SEMSPEC = ("[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 4)]) "
           "(:manner . [(:affectingspatialaction . use) (:actee . tray)])]")


Stage = Callable[[str, int, int], None]   # (what, done, total)
SPEEDUP_PAIRS = 2   # explorations on 1 and on 2 workers, in turn, for the speed-up
FLOOR_16_SEEDS = 4  # the 16-cup floor's seeds (0..3; the 4-cup floor's first ones)
CORUNNING_SEEDS = 10  # the runs timed alone and in two processes at once, in turn (seeds 0..9)

# issue 12's targets: figure -> (test, as written)
TARGETS: dict[str, tuple[Callable[[dict[str, Any]], bool], str]] = {
    "floor_ratio": (lambda f: f["floor_ratio"] <= 1.5, "<= 1.5x the PyBullet floor"),
    "wall_s_340_runs_2_workers": (lambda f: f["wall_s_340_runs_2_workers"] <= 12.0, "<= 12 s"),
    "speedup_1_to_2": (lambda f: f["speedup_1_to_2"] >= 1.8, ">= 1.8x"),
    "ratio_16_to_4": (lambda f: f["ratio_16_to_4"] <= 4.0, "<= 4x"),
    "parse_ms": (lambda f: f["parse_ms"] <= 10.0, "<= 10 ms"),
    "db_write_share": (lambda f: f["db_write_share"] <= 0.10, "<= 10% of a run"),
    "cli_help_s": (lambda f: f["cli_help_s"] <= 0.3, "<= 0.3 s"),
    "cli_parse_s": (lambda f: f["cli_parse_s"] <= 0.3, "<= 0.3 s"),
}


def bench(*, runs: int = 340, single_runs: int = 60, workers: int = 2, progress: Stage | None = None
          ) -> dict[str, Any]:
    """Per-run median (one process, record included, the heap frozen as an exploration freezes it:
    ``frozen_heap``) beside the PyBullet floor of the same runs,
    preparation time (rules loaded and the semspec interpreted), DB write overhead, the 16-cup run
    against the 4-cup one (and their PyBullet floors), how much two processes making runs at once slow
    each other (the ceiling of a second worker's speed-up on this machine), throughput on 1 and 2 workers
    (with their start-up, and from the first run saved to the last), their start-up (when the first run
    is saved), and the wall time of ``runs`` runs on 2 workers and on 1.
    ``progress(stage, done, total)`` is told how far each stage is."""
    say = progress or (lambda stage, done, total: None)
    spec = Spec(SEMSPEC, SourceKind.SEMSPEC)
    worker = Worker(spec)
    big = Worker(Spec(SEMSPEC.replace("(:quantity . 4)", "(:quantity . 16)"), SourceKind.SEMSPEC,
                      scene_params=(("cups", 16),)))
    times, writes = [], []
    with tempfile.TemporaryDirectory() as tmp:
        with frozen_heap():   # as an exploration's runs are made
            store = TraceStore(f"sqlite:///{Path(tmp) / 'bench.sqlite'}")
            bench_key = store.create_exploration("bench", SEMSPEC, "kitchen", {}, "null", 0, single_runs)
            for seed in range(single_runs):
                say("one process: runs and database writes", seed, single_runs)
                start = time.perf_counter()
                record = worker.run(Job(seed))
                times.append(time.perf_counter() - start)
                start = time.perf_counter()
                store.save({**record, "exploration": bench_key})
                writes.append(time.perf_counter() - start)
            store.close()
            say("the PyBullet floor (the same runs' calls replayed)", 0, 1)
            floor_figures = floor(lambda seed: worker.run(Job(seed)), list(range(10)))
            say("two processes making runs at once, against one alone", 0, 1)
            shared = corunning(worker, list(range(CORUNNING_SEEDS)))
            interp = []
            for i in range(20):
                say("load rules + interpret", i, 20)
                start = time.perf_counter()
                prepare(read_semspec(SEMSPEC), worker.world.scene)
                interp.append(time.perf_counter() - start)
            big_times, paired = [], []   # the same seeds, 4 then 16 cups in turn (the machine's drift cancels)
            for seed in range(8):
                say("16-cup kitchen against 4 cups", seed, 8)
                start = time.perf_counter()
                worker.run(Job(seed))
                paired.append(time.perf_counter() - start)
                start = time.perf_counter()
                big.run(Job(seed))
                big_times.append(time.perf_counter() - start)
            # the PyBullet calls alone of the 16-cup runs against those of the 4-cup ones: how far the
            # 16-cup ratio can fall by semplan's own work getting cheaper, the calls staying the same
            say("the PyBullet floor of 16 cups", 0, 1)
            big_floor = floor(lambda seed: big.run(Job(seed)), list(range(FLOOR_16_SEEDS)), repeats=1)
        big.close()
        worker.close()
        say(f"{runs} runs on {workers} workers", 0, runs)
        start = time.perf_counter()
        exploration = explore(spec, runs, workers=workers, db=f"sqlite:///{Path(tmp) / 'wall.sqlite'}",
                              progress=lambda done, total: say(f"{runs} runs on {workers} workers", done, total))
        wall = time.perf_counter() - start
        # the same runs on one worker: the speed-up of the whole exploration (its start-up weighs less)
        start = time.perf_counter()
        explore(spec, runs, workers=1, db=f"sqlite:///{Path(tmp) / 'wall-one.sqlite'}",
                progress=lambda done, total: say(f"{runs} runs on 1 worker", done, total))
        wall_all_one = time.perf_counter() - start
        # the speed-up: the same n runs on 1 and on 2 workers, start-up included, each twice and in turn
        # (one pair takes a few seconds: the machine's drift between them was up to 10%)
        n = max(20, runs // 3)
        wall_one = wall_two = 0.0
        steady_one = steady_two = 0.0   # from the first run saved to the last: the start-up left out
        first_saved: dict[int, list[float]] = {1: [], workers: []}   # the start-up: when the first run was saved
        for rep in range(SPEEDUP_PAIRS):
            for count in (1, workers):
                saved: list[float] = []

                def saving(done: int, total: int, count: int = count, saved: list[float] = saved) -> None:
                    if done:
                        saved.append(time.perf_counter())
                    say(f"{n} runs on {count} worker{'s' if count > 1 else ''}", done, total)

                start = time.perf_counter()
                explore(spec, n, workers=count, db=f"sqlite:///{Path(tmp) / f'{count}-{rep}.sqlite'}",
                        progress=saving)
                elapsed = time.perf_counter() - start
                steady = saved[-1] - saved[0]
                first_saved[count].append(saved[0] - start)
                if count == 1:
                    wall_one, steady_one = wall_one + elapsed, steady_one + steady
                else:
                    wall_two, steady_two = wall_two + elapsed, steady_two + steady
    per_run = statistics.median(times)
    figures = {
        "run_median_ms": per_run * 1000,
        "floor_ms": floor_figures["floor_ms"],
        "floor_run_median_ms": floor_figures["run_median_ms"],
        "floor_ratio": floor_figures["ratio"],
        "pybullet_calls_per_run": floor_figures["calls_per_run"],
        "interpret_ms": statistics.median(interp) * 1000,
        "parse_ms": _parse_ms(),
        "db_write_median_ms": statistics.median(writes) * 1000,
        "db_write_share": statistics.median(writes) / per_run,
        "run_16_cups_median_ms": statistics.median(big_times) * 1000,
        "run_4_cups_paired_median_ms": statistics.median(paired) * 1000,
        "ratio_16_to_4": statistics.median(big_times) / statistics.median(paired),
        "floor_16_cups_ms": statistics.median(big_floor["floor_ms_by_seed"]),
        "floor_16_to_4": statistics.median(big_floor["floor_ms_by_seed"])
        / statistics.median(floor_figures["floor_ms_by_seed"][:FLOOR_16_SEEDS]),
        "corunning_alone_ms": shared["alone_ms"],
        "corunning_together_ms": shared["together_ms"],
        "corunning_slowdown": shared["slowdown"],
        "speedup_ceiling_1_to_2": shared["speedup_ceiling"],
        "runs_per_s_2_workers": SPEEDUP_PAIRS * n / wall_two,
        "runs_per_s_1_worker": SPEEDUP_PAIRS * n / wall_one,
        "speedup_1_to_2": wall_one / wall_two,
        "speedup_1_to_2_after_start": steady_one / steady_two,
        "speedup_1_to_2_all_runs": wall_all_one / wall,
        "first_run_saved_s_1_worker": statistics.median(first_saved[1]),
        "first_run_saved_s_2_workers": statistics.median(first_saved[workers]),
        "wall_s_340_runs_2_workers": wall * 340 / runs,
        "runs": runs, "reached_goal": sum(1 for r in exploration.rows if r["goal_reached"]),
        "cli_help_s": _command_s(["--help"]),
        "cli_parse_s": _command_s(["parse", "set the table for four using the tray"]),
    }
    figures["targets"] = {name: {"target": text, "met": test(figures)} for name, (test, text) in TARGETS.items()}
    return figures


def _command_s(args: list[str], repeat: int = 5) -> float:
    """Median wall time of ``semplan ARGS`` as a new process (start-up and imports included)."""
    command = [sys.executable, "-m", "semplan", *args]
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def _parse_ms() -> float:
    """Median time to parse the paper's sentence (the grammar compiled beforehand)."""
    lexicon = load_lexicon()
    parse("set the table for four using the tray", lexicon=lexicon, scene="kitchen")
    times = []
    for _ in range(20):
        start = time.perf_counter()
        parse("set the table for four using the tray", lexicon=lexicon, scene="kitchen")
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1000
