"""Projection speed: the hand-written tray program (examples/set-table-tray.lisp), 100 seeds, one
process, in the 4-cup kitchen and (fewer seeds) with 16 cups: in the kitchen whose tables grow with
the cups (kitchen-long) and, beside it, crowded on the kitchen's own tables.
Targets: median at most 60 ms per run; 16 cups on the grown tables at most 4.4x the 4-cup median.
Run: .venv/bin/python benchmarks/bench_projection.py [--json] [--runs N]
"""

from __future__ import annotations

import json
import statistics
import time
from pathlib import Path

from semplan.bench.arguments import options
from semplan.bench.cups import GROWN_SCENE
from semplan.bench.targets import at_most, judge, verdict
from semplan.lisp import read_all
from semplan.pipeline.projecting import project_forms
from semplan.pipeline.settings import RunSettings
from semplan.world import World, load_scene

PROGRAM = Path(__file__).parent.parent / "examples" / "set-table-tray.lisp"
TARGETS = {"median_ms": at_most("median_ms", 60.0, "<= 60 ms"),
           "ratio_16_to_4": at_most("ratio_16_to_4", 4.4, "<= 4.4x, tables grown with the cups")}


def measure(scene: str, cups: int, runs: int) -> dict:
    """The hand-written program's runs of seeds 0..runs-1 in ``scene`` with ``cups`` cups."""
    world = World(load_scene(scene, {"cups": cups}))
    forms = read_all(PROGRAM.read_text(), str(PROGRAM))
    times, ok = [], 0
    for seed in range(runs):
        start = time.perf_counter()
        result, _ = project_forms(forms, world, RunSettings(seed=seed))
        times.append(time.perf_counter() - start)
        ok += result.success
    world.close()
    return {"scene": scene, "cups": cups, "runs": runs, "succeeded": ok, "median_ms": statistics.median(times) * 1000,
            "mean_ms": statistics.mean(times) * 1000}


def main() -> None:
    args = options("The hand-written tray program's projections, 4 and 16 cups.",
                   runs=(100, "4-cup seeds (16 cups: a fifth, at least 10)")).parse_args()   # bad: exit 2
    four = measure("kitchen", 4, args.runs)
    grown = measure(GROWN_SCENE, 16, max(10, args.runs // 5))
    crowded = measure("kitchen", 16, max(10, args.runs // 5))
    result = {"kitchen_4": four, "kitchen_16_grown": grown, "kitchen_16": crowded, "median_ms": four["median_ms"],
              "ratio_16_to_4": grown["median_ms"] / four["median_ms"],
              "ratio_16_to_4_crowded": crowded["median_ms"] / four["median_ms"]}
    result["targets"] = judge(result, TARGETS)
    if args.json:
        print(json.dumps(result, indent=2))
        return
    for r in (four, grown, crowded):
        print(f"{r['cups']:2d} cups in {r['scene']}: {r['runs']} runs, {r['succeeded']} succeeded, "
              f"median {r['median_ms']:.1f} ms, mean {r['mean_ms']:.1f} ms")
    t = result["targets"]
    print(f"4-cup median: {four['median_ms']:.1f} ms (target {t['median_ms']['target']}: "
          f"{verdict(t['median_ms']['met'])})")
    print(f"16-cup / 4-cup median, tables grown: {result['ratio_16_to_4']:.2f}x (target "
          f"{t['ratio_16_to_4']['target']}: {verdict(t['ratio_16_to_4']['met'])}); "
          f"crowded: {result['ratio_16_to_4_crowded']:.2f}x")


if __name__ == "__main__":
    main()
