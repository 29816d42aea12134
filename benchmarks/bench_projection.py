"""Projection speed: the hand-written tray program (examples/set-table-tray.lisp), 100 seeds, one
process, in the 4-cup kitchen and (fewer seeds) the 16-cup kitchen.
Targets: median at most 60 ms per run; the 16-cup scene at most 4.5x the 4-cup time.
Run: .venv/bin/python benchmarks/bench_projection.py [--json] [--runs N]
"""

from __future__ import annotations

import json
import statistics
import sys
import time
from pathlib import Path

from semplan.lisp import read_all
from semplan.pipeline.projecting import project_forms
from semplan.world import World, load_scene

PROGRAM = Path(__file__).parent.parent / "examples" / "set-table-tray.lisp"


def measure(cups: int, runs: int) -> dict:
    world = World(load_scene("kitchen", {"cups": cups}))
    forms = read_all(PROGRAM.read_text(), str(PROGRAM))
    times, ok = [], 0
    for seed in range(runs):
        start = time.perf_counter()
        result, _ = project_forms(forms, world, seed)
        times.append(time.perf_counter() - start)
        ok += result.success
    world.close()
    return {"cups": cups, "runs": runs, "succeeded": ok, "median_ms": statistics.median(times) * 1000,
            "mean_ms": statistics.mean(times) * 1000}


def main() -> None:
    runs = int(sys.argv[sys.argv.index("--runs") + 1]) if "--runs" in sys.argv else 100
    four = measure(4, runs)
    sixteen = measure(16, max(10, runs // 5))
    result = {"kitchen_4": four, "kitchen_16": sixteen, "ratio_16_to_4": sixteen["median_ms"] / four["median_ms"]}
    if "--json" in sys.argv:
        print(json.dumps(result, indent=2))
        return
    for r in (four, sixteen):
        print(f"{r['cups']:2d} cups: {r['runs']} runs, {r['succeeded']} reached the goal, "
              f"median {r['median_ms']:.1f} ms, mean {r['mean_ms']:.1f} ms")
    print(f"16-cup / 4-cup median: {result['ratio_16_to_4']:.2f}x (target <= 4.5x); "
          f"4-cup median target <= 60 ms")


if __name__ == "__main__":
    main()
