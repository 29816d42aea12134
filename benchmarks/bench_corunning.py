"""Two processes making runs at once against one alone ("set the table for four using the tray", the
kitchen): how much this machine's cores slow each other down, and so the most a second worker can add.
Target (issue 12): 1 -> 2 workers >= 1.8x; this figure says whether the machine allows it.
Run: .venv/bin/python benchmarks/bench_corunning.py [--json] [--seeds N] [--rounds N]
"""

from __future__ import annotations

import argparse
import json

from semplan.bench.corunning import corunning
from semplan.bench.figures import SEMSPEC
from semplan.experiment.worker import Job, Spec, Worker, frozen_heap


def count(text: str) -> int:
    """A whole number of at least 1 (else argparse says so, and exits with status 2)."""
    if not text.isdigit() or int(text) < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number of at least 1, not {text!r}")
    return int(text)


def main() -> None:
    options = argparse.ArgumentParser(description="Two processes making runs at once against one alone.")
    options.add_argument("--seeds", type=count, default=10, help="runs per round (seeds 0..N-1)")
    options.add_argument("--rounds", type=count, default=5, help="rounds of runs together")
    options.add_argument("--json", action="store_true", help="print the figures as JSON")
    args = options.parse_args()   # a bad value: a usage message and exit status 2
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
