"""Does the reachability map change what the robot does? The interpreted tray plan ("set the table for
four using the tray") over the same seeds, with the arm's reach answered by IK for every candidate
(``reachability="ik"``, as before the map) and from the map (the default): per-run time, goal rate,
distance, tray loads and the share of 2+2 runs, each with its standard error, and the difference of
the means in standard errors of the difference.
Run: .venv/bin/python benchmarks/bench_reach.py [--runs N] [--json]
"""

from __future__ import annotations

import json
import math
import statistics
import time
from pathlib import Path

from semplan.bench.arguments import options
from semplan.pipeline.settings import RunSettings
from semplan.pipeline.single import prepare, project
from semplan.semspec import read_semspec_file
from semplan.world import World, load_scene

SEMSPEC = Path(__file__).parent.parent / "examples" / "set-table-for-four-tray.semspec"


def _mean_se(values: list[float]) -> tuple[float, float]:
    mean = statistics.fmean(values)
    se = statistics.stdev(values) / math.sqrt(len(values)) if len(values) > 1 else 0.0
    return mean, se


def measure(reachability: str, runs: int) -> dict:
    """The figures of ``runs`` seeds with the arm's reach answered by ``reachability``."""
    scene = load_scene("kitchen")
    world = World(scene, reachability=reachability)  # type: ignore[arg-type]
    prepared = prepare(read_semspec_file(SEMSPEC), scene)
    times, results = [], []
    for seed in range(runs):
        start = time.perf_counter()
        results.append(project(prepared, world, RunSettings(seed=seed)))
        times.append(time.perf_counter() - start)
    world.close()
    figures = {
        "goal": [float(r.goal_reached) for r in results],
        "distance": [r.metrics.distance for r in results],
        "tray_cups": [float(sum(r.metrics.tray_loads)) for r in results],
        "two_plus_two": [float(r.metrics.tray_loads == [2, 2]) for r in results],
    }
    out = {"reachability": reachability, "runs": runs, "median_ms": statistics.median(times) * 1000}
    for name, values in figures.items():
        out[name] = dict(zip(("mean", "se"), _mean_se(values)))
    return out


def compare(ik: dict, mapped: dict) -> dict:
    """For each figure: the map's mean minus IK's, in standard errors of that difference."""
    out = {}
    for name in ("goal", "distance", "tray_cups", "two_plus_two"):
        d = mapped[name]["mean"] - ik[name]["mean"]
        se = math.hypot(mapped[name]["se"], ik[name]["se"])
        out[name] = {"difference": d, "in_se": d / se if se else 0.0}
    return out


def main() -> None:
    args = options("The reachability map against IK for every candidate.",
                   runs=(100, "seeds 0..N-1")).parse_args()   # a bad count: usage, exit status 2
    runs = args.runs
    ik, mapped = measure("ik", runs), measure("map", runs)
    result = {"ik": ik, "map": mapped, "difference": compare(ik, mapped),
              "speed_up": ik["median_ms"] / mapped["median_ms"]}
    if args.json:
        print(json.dumps(result, indent=2))
        return
    print(f"{runs} seeds, interpreted tray plan, kitchen")
    print(f"{'figure':<14}{'IK per candidate':>22}{'reachability map':>22}{'difference':>14}")
    for name, label in (("goal", "goal rate"), ("distance", "distance (m)"), ("tray_cups", "cups by tray"),
                        ("two_plus_two", "2+2 share")):
        a, b, d = ik[name], mapped[name], result["difference"][name]
        print(f"{label:<14}{a['mean']:>14.3f} ± {a['se']:.3f}{b['mean']:>14.3f} ± {b['se']:.3f}"
              f"{d['in_se']:>+10.2f} SE")
    print(f"per-run median: {ik['median_ms']:.1f} ms with IK, {mapped['median_ms']:.1f} ms with the map "
          f"({result['speed_up']:.2f}x)")


if __name__ == "__main__":
    main()
