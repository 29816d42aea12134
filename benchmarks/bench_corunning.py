"""Two processes making runs at once against one alone ("set the table for four using the tray", the
kitchen): how much this machine's cores slow each other down, and so the most a second worker can add.
Target (issue 12): 1 -> 2 workers >= 1.8x; this figure says whether the machine allows it.
Run: .venv/bin/python benchmarks/bench_corunning.py [--json] [--seeds N] [--rounds N]
"""

from __future__ import annotations

import json
import sys

from semplan.experiment.corunning import corunning
from semplan.experiment.worker import Job, Spec, Worker, frozen_heap
from semplan.pipeline.bench import SEMSPEC


def main() -> None:
    n = int(sys.argv[sys.argv.index("--seeds") + 1]) if "--seeds" in sys.argv else 10
    rounds = int(sys.argv[sys.argv.index("--rounds") + 1]) if "--rounds" in sys.argv else 5
    worker = Worker(Spec(SEMSPEC, "semspec"))
    worker.run(Job(0))   # load and interpret once, outside the timing
    try:
        with frozen_heap():   # as an exploration's runs are made
            result = corunning(worker, list(range(n)), rounds=rounds)
    finally:
        worker.close()
    if "--json" in sys.argv:
        print(json.dumps(result, indent=2))
        return
    print(f"a run alone {result['alone_ms']:.1f} ms, two at once {result['together_ms']:.1f} ms each "
          f"({result['slowdown']:.3f}x): 1 -> 2 workers can reach at most {result['speedup_ceiling']:.2f}x "
          f"(seeds 0..{n - 1}, the median of {rounds} rounds, each against the runs alone around it)")


if __name__ == "__main__":
    main()
