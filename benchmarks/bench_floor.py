"""The PyBullet floor: the raw PyBullet calls of a projected run ("set the table for four using the
tray", the kitchen), recorded from the run itself and replayed in the same process, against the run.
Pure Python around compiled PyBullet: the ratio is a reported figure, with no regression past 2.0x.
Run: .venv/bin/python benchmarks/bench_floor.py [--json] [--seeds N]
"""

from __future__ import annotations

import json

from semplan.bench.arguments import options
from semplan.bench.figures import SEMSPEC, TARGETS
from semplan.bench.floor import floor
from semplan.bench.targets import judge, verdict
from semplan.experiment.worker import Job, Spec, Worker, frozen_heap


def main() -> None:
    args = options("A run against its PyBullet calls replayed.",
                   seeds=(5, "seeds 0..N-1")).parse_args()   # a bad count: a usage message, exit status 2
    worker = Worker(Spec(SEMSPEC, "semspec"))
    worker.run(Job(0))   # load and interpret once, outside the timing
    try:
        with frozen_heap():   # as an exploration's runs are made
            result = floor(lambda seed: worker.run(Job(seed)), list(range(args.seeds)))
    finally:
        worker.close()
    result["floor_ratio"] = result["ratio"]
    result["targets"] = judge(result, {"floor_ratio": TARGETS["floor_ratio"]})
    if args.json:
        print(json.dumps(result, indent=2))
        return
    target = result["targets"]["floor_ratio"]
    print(f"run median {result['run_median_ms']:.1f} ms, PyBullet floor {result['floor_ms']:.1f} ms, "
          f"ratio {result['ratio']:.2f}x (target {target['target']}: {verdict(target['met'])}) "
          f"over seeds {result['seeds']}")
    top = list(result["calls_per_run"].items())[:8]
    print("PyBullet calls per run: " + ", ".join(f"{k} {v:g}" for k, v in top))


if __name__ == "__main__":
    main()
