"""Two processes making runs at once against one alone ("set the table for four using the tray", the
kitchen): how much this machine's cores slow each other down, and so the most a second worker can add
(the ceiling). It has no target of its own: the 1 -> 2 worker speed-up is judged as a share of it,
measured in the same call (benchmarks/bench_speedup.py, semplan bench).
Run: .venv/bin/python benchmarks/bench_corunning.py [--json] [--seeds N] [--rounds N]
"""

from __future__ import annotations

import json

from semplan.bench.arguments import options
from semplan.bench.corunning import corunning
from semplan.bench.figures import SEMSPEC
from semplan.experiment.worker import Job, Spec, Worker, frozen_heap


def main() -> None:
    args = options("Two processes making runs at once against one alone.",
                   seeds=(10, "runs per round (seeds 0..N-1)"),
                   rounds=(5, "rounds of runs together")).parse_args()   # a bad value: usage, exit status 2
    n, rounds = args.seeds, args.rounds
    worker = Worker(Spec(SEMSPEC, "semspec"))
    worker.run(Job(0))   # load and interpret once, outside the timing
    try:
        with frozen_heap():   # as an exploration's runs are made
            result = corunning(worker, list(range(n)), rounds=rounds)
    finally:
        worker.close()
    if args.json:
        print(json.dumps(result, indent=2))
        return
    print(f"a run alone {result['alone_ms']:.1f} ms, two at once {result['together_ms']:.1f} ms each "
          f"({result['slowdown']:.3f}x): 1 -> 2 workers can reach at most {result['speedup_ceiling']:.2f}x "
          f"(seeds 0..{n - 1}, the median of {rounds} rounds, each against the runs alone around it)")


if __name__ == "__main__":
    main()
