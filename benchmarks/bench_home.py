"""The apartment against the kitchen ("set the table for four using the tray", interpreted by the
shipped rules): the same seeds in turn in both scenes, the time per basic action (go-to, pick, place,
perceive) of each, and their ratio.
Target: the apartment <= 1.5x the kitchen's time per basic action.
Run: .venv/bin/python benchmarks/bench_home.py [--json] [--seeds N]
"""

from __future__ import annotations

import json

from semplan.bench.arguments import options
from semplan.bench.figures import SEMSPEC, TARGETS
from semplan.bench.home import measure_home
from semplan.bench.targets import judge, verdict


def main() -> None:
    args = options("The apartment against the kitchen, per basic action.",
                   seeds=(8, "seeds 0..N-1, each scene in turn")).parse_args()   # bad: exit 2
    result = measure_home(SEMSPEC, list(range(args.seeds)))
    result["targets"] = judge(result, {"home_to_kitchen": TARGETS["home_to_kitchen"]})
    if args.json:
        print(json.dumps(result, indent=2))
        return
    target = result["targets"]["home_to_kitchen"]
    n = len(result["seeds"])
    print(f"kitchen   {result['kitchen_action_ms']:5.2f} ms a basic action, run {result['kitchen_run_ms']:6.1f} ms, "
          f"goal reached {result['kitchen_reached_goal']} of {n}")
    print(f"apartment {result['home_action_ms']:5.2f} ms a basic action, run {result['home_run_ms']:6.1f} ms, "
          f"goal reached {result['home_reached_goal']} of {n}")
    print(f"apartment / kitchen per basic action: {result['home_to_kitchen_per_action']:.2f}x "
          f"(target {target['target']}: {verdict(target['met'])})")


if __name__ == "__main__":
    main()
