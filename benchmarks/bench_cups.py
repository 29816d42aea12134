"""16 cups against 4 ("set the table for N using the tray", interpreted by the shipped rules): the
same seeds in turn in the kitchen (4 cups), in the kitchen whose tables grow with the cups
(kitchen-long: 16 cups as dense, their goal places as far apart) and in the kitchen with 16 cups on
its 4-cup tables (crowded); runs and their PyBullet floors.
Target: 16 cups on the grown tables <= 4.4x the 4-cup run; the crowded figure is reported beside it.
Run: .venv/bin/python benchmarks/bench_cups.py [--json] [--seeds N] [--floor-seeds N]
"""

from __future__ import annotations

import json

from semplan.bench.arguments import options
from semplan.bench.cups import measure_cups
from semplan.bench.figures import SEMSPEC, TARGETS
from semplan.bench.targets import judge, verdict


def main() -> None:
    args = options("16 cups (tables grown with them, and crowded) against 4.",
                   seeds=(8, "seeds 0..N-1, each kitchen in turn"),
                   floor_seeds=(4, "seeds 0..N-1 of the PyBullet floors")).parse_args()   # bad: exit 2
    result = measure_cups(SEMSPEC, list(range(args.seeds)), list(range(args.floor_seeds)))
    result["ratio_16_to_4"] = result["grown_to_four"]
    result["targets"] = judge(result, {"ratio_16_to_4": TARGETS["ratio_16_to_4"]})
    if args.json:
        print(json.dumps(result, indent=2))
        return
    target = result["targets"]["ratio_16_to_4"]
    n = len(result["seeds"])
    for name, label in (("four", "4 cups"), ("grown", "16 cups, tables grown"), ("crowded", "16 cups, crowded")):
        print(f"{label:<22} run {result[f'{name}_run_ms']:7.1f} ms, floor {result[f'{name}_floor_ms']:6.1f} ms, "
              f"{result[f'{name}_navigations_per_cup']:.2f} navigations a cup, "
              f"goal reached {result[f'{name}_reached_goal']} of {n}")
    print(f"16 / 4, tables grown: {result['grown_to_four']:.2f}x (floors {result['grown_floor_to_four']:.2f}x; "
          f"target {target['target']}: {verdict(target['met'])})")
    print(f"16 / 4, crowded:      {result['crowded_to_four']:.2f}x (floors {result['crowded_floor_to_four']:.2f}x)")


if __name__ == "__main__":
    main()
