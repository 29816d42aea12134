"""``semplan bench``: the figures the project sets targets for, measured on this machine in one call,
each beside its target (``TARGETS``), met or not."""

from __future__ import annotations

import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from semplan.bench.cups import compare_cups, cup_specs
from semplan.bench.floor import floor
from semplan.bench.home import compare_home, home_spec
from semplan.bench.speedup import speedup_against_ceiling
from semplan.bench.targets import Target, at_least, at_most, judge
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
CUP_SEEDS = 8       # the 4- and 16-cup kitchens' seeds, in turn (0..7)
FLOOR_16_SEEDS = 4  # their floors' seeds (0..3)
CORUNNING_SEEDS = 10  # the runs timed alone and in two processes at once, in turn (seeds 0..9)
HOME_SEEDS = 8      # the apartment's and the kitchen's seeds, in turn (0..7)

# the targets: name -> the figure it judges and its bound, as written
TARGETS: dict[str, Target] = {
    "floor_ratio": at_most("floor_ratio", 2.0, "<= 2.0x the PyBullet floor (no regression)"),
    "wall_s_340_runs_2_workers": at_most("wall_s_340_runs_2_workers", 12.0, "<= 12 s"),
    "speedup_1_to_2": at_least("speedup_share_of_ceiling", 0.95, ">= 0.95 of the co-running ceiling"),
    "ratio_16_to_4": at_most("ratio_16_to_4", 4.4, "<= 4.4x, tables grown with the cups"),
    "home_to_kitchen": at_most("home_to_kitchen_per_action", 1.5, "<= 1.5x the kitchen's, per basic action"),
    "parse_ms": at_most("parse_ms", 10.0, "<= 10 ms"),
    "db_write_share": at_most("db_write_share", 0.10, "<= 10% of a run"),
    "cli_help_s": at_most("cli_help_s", 0.3, "<= 0.3 s"),
    "cli_parse_s": at_most("cli_parse_s", 0.3, "<= 0.3 s"),
}


def bench(*, runs: int = 340, single_runs: int = 60, workers: int = 2, progress: Stage | None = None
          ) -> dict[str, Any]:
    """Per-run median (one process, record included, the heap frozen as an exploration freezes it:
    ``frozen_heap``) beside the PyBullet floor of the same runs, preparation time (rules loaded and the
    semspec interpreted), DB write overhead, 16 cups against 4 (on tables grown with the cups, and
    crowded on the 4-cup tables; runs and PyBullet floors), the wall time of ``runs`` runs on 2 workers
    and on 1, and then, in the same minutes, how much two processes making runs at once slow each
    other (the ceiling of a second worker's speed-up on this machine) and the 1 -> 2 worker speed-up
    (with start-up, and from the first run saved to the last) as a share of that ceiling.
    ``progress(stage, done, total)`` is told how far each stage is."""
    say = progress or (lambda stage, done, total: None)
    spec = Spec(SEMSPEC, SourceKind.SEMSPEC)
    worker = Worker(spec)
    specs = cup_specs(SEMSPEC)
    cups = {"four": worker, "grown": Worker(specs["grown"]), "crowded": Worker(specs["crowded"])}
    times, writes = [], []
    try:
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
                interp = []
                for i in range(20):
                    say("load rules + interpret", i, 20)
                    start = time.perf_counter()
                    prepare(read_semspec(SEMSPEC), worker.world.scene)
                    interp.append(time.perf_counter() - start)
                sixteen = compare_cups(cups, list(range(CUP_SEEDS)), list(range(FLOOR_16_SEEDS)), progress)
                home_worker = Worker(home_spec(spec))
                try:
                    home = compare_home(worker, home_worker, list(range(HOME_SEEDS)), progress)
                finally:
                    home_worker.close()
            for name in ("grown", "crowded"):
                cups[name].close()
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
            # the ceiling, then the speed-up it judges: the same n runs on 1 and on 2 workers, in turn
            scaling = speedup_against_ceiling(worker, max(20, runs // 3), Path(tmp),
                                              seeds=list(range(CORUNNING_SEEDS)), pairs=SPEEDUP_PAIRS,
                                              progress=progress)
    finally:
        for w in cups.values():
            w.close()
    per_run = statistics.median(times)
    shared = scaling["corunning"]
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
        "run_4_cups_paired_median_ms": sixteen["four_run_ms"],
        "run_16_cups_median_ms": sixteen["grown_run_ms"],
        "ratio_16_to_4": sixteen["grown_to_four"],
        "floor_16_cups_ms": sixteen["grown_floor_ms"],
        "floor_16_to_4": sixteen["grown_floor_to_four"],
        "run_16_cups_crowded_median_ms": sixteen["crowded_run_ms"],
        "ratio_16_to_4_crowded": sixteen["crowded_to_four"],
        "floor_16_cups_crowded_ms": sixteen["crowded_floor_ms"],
        "floor_16_to_4_crowded": sixteen["crowded_floor_to_four"],
        "navigations_per_cup": {k: sixteen[f"{k}_navigations_per_cup"] for k in ("four", "grown", "crowded")},
        "reached_goal_cups": {k: sixteen[f"{k}_reached_goal"] for k in ("four", "grown", "crowded")},
        "cup_seeds": CUP_SEEDS,
        "kitchen_action_ms": home["kitchen_action_ms"],
        "home_action_ms": home["home_action_ms"],
        "home_to_kitchen_per_action": home["home_to_kitchen_per_action"],
        "home_run_ms": home["home_run_ms"],
        "home_reached_goal": home["home_reached_goal"],
        "home_seeds": HOME_SEEDS,
        "corunning_alone_ms": shared["alone_ms"],
        "corunning_together_ms": shared["together_ms"],
        "corunning_slowdown": shared["slowdown"],
        "speedup_ceiling_1_to_2": scaling["speedup_ceiling"],
        "runs_per_s_2_workers": scaling["runs_per_s_2_workers"],
        "runs_per_s_1_worker": scaling["runs_per_s_1_worker"],
        "speedup_1_to_2": scaling["speedup"],
        "speedup_share_of_ceiling": scaling["share_of_ceiling"],
        "speedup_1_to_2_after_start": scaling["speedup_after_start"],
        "speedup_share_of_ceiling_after_start": scaling["share_of_ceiling_after_start"],
        "speedup_1_to_2_all_runs": wall_all_one / wall,
        "speedup_runs": scaling["runs"],
        "first_run_saved_s_1_worker": scaling["first_run_saved_s_1_worker"],
        "first_run_saved_s_2_workers": scaling["first_run_saved_s_2_workers"],
        "wall_s_340_runs_2_workers": wall * 340 / runs,
        "runs": runs, "reached_goal": exploration.summary()["scene_goal_reached"],
        "cli_help_s": _command_s(["--help"]),
        "cli_parse_s": _command_s(["parse", "set the table for four using the tray"]),
    }
    figures["targets"] = judge(figures, TARGETS)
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
