"""The PyBullet floor: the raw PyBullet calls of a projected run ("set the table for four using the
tray", the kitchen), recorded from the run itself and replayed in the same process, against the run.
Target (issue 12): per-run median <= 1.5x the floor.
Run: .venv/bin/python benchmarks/bench_floor.py [--json] [--seeds N]
"""

from __future__ import annotations

import json
import sys

from semplan.bench.figures import SEMSPEC
from semplan.bench.floor import floor
from semplan.experiment.worker import Job, Spec, Worker


def main() -> None:
    n = int(sys.argv[sys.argv.index("--seeds") + 1]) if "--seeds" in sys.argv else 5
    worker = Worker(Spec(SEMSPEC, "semspec"))
    worker.run(Job(0))   # load and interpret once, outside the timing
    try:
        result = floor(lambda seed: worker.run(Job(seed)), list(range(n)))
    finally:
        worker.close()
    if "--json" in sys.argv:
        print(json.dumps(result, indent=2))
        return
    print(f"run median {result['run_median_ms']:.1f} ms, PyBullet floor {result['floor_ms']:.1f} ms, "
          f"ratio {result['ratio']:.2f}x (target <= 1.5x) over seeds {result['seeds']}")
    top = list(result["calls_per_run"].items())[:8]
    print("PyBullet calls per run: " + ", ".join(f"{k} {v:g}" for k, v in top))


if __name__ == "__main__":
    main()
