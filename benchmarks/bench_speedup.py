"""1 -> 2 workers against the co-running ceiling, in one call ("set the table for four using the
tray", the kitchen): first two processes making runs at once against one alone (the most a second
worker can add on this machine now), then the same runs explored on 1 and on 2 workers, in turn.
Target: the speed-up (start-up included) >= 0.95 of the ceiling.
Run: .venv/bin/python benchmarks/bench_speedup.py [--json] [--runs N] [--pairs N] [--seeds N] [--rounds N]
"""

from __future__ import annotations

import json
import tempfile
from pathlib import Path

from semplan.bench.arguments import options
from semplan.bench.figures import SEMSPEC, TARGETS
from semplan.bench.speedup import speedup_against_ceiling
from semplan.bench.targets import judge, verdict
from semplan.experiment.worker import Job, Spec, Worker


def main() -> None:
    parser = options("The 1 -> 2 worker speed-up as a share of the co-running ceiling.",
                     runs=(113, "runs per exploration (at least 2)"),
                     pairs=(2, "pairs of explorations (1 and 2 workers)"),
                     seeds=(10, "runs per co-running round (seeds 0..N-1)"),
                     rounds=(3, "co-running rounds"))
    args = parser.parse_args()   # a bad count: a usage message and exit status 2
    if args.runs < 2:
        parser.error(f"argument --runs: expected at least 2 runs (the first saved and the last), not {args.runs}")
    worker = Worker(Spec(SEMSPEC, "semspec"))
    worker.run(Job(0))   # load and interpret once, outside the timing
    try:
        with tempfile.TemporaryDirectory() as tmp:
            result = speedup_against_ceiling(worker, args.runs, Path(tmp), seeds=list(range(args.seeds)),
                                             rounds=args.rounds, pairs=args.pairs)
    finally:
        worker.close()
    result["speedup_share_of_ceiling"] = result["share_of_ceiling"]
    result["targets"] = judge(result, {"speedup_1_to_2": TARGETS["speedup_1_to_2"]})
    if args.json:
        print(json.dumps(result, indent=2))
        return
    target = result["targets"]["speedup_1_to_2"]
    shared = result["corunning"]
    print(f"co-running: a run alone {shared['alone_ms']:.1f} ms, two at once {shared['together_ms']:.1f} ms "
          f"each: the ceiling is {result['speedup_ceiling']:.2f}x")
    print(f"1 -> 2 workers, {args.runs} runs x {args.pairs} pairs: {result['speedup']:.2f}x with start-up, "
          f"{result['speedup_after_start']:.2f}x from the first run saved to the last")
    print(f"share of the ceiling: {result['share_of_ceiling']:.3f} with start-up (target {target['target']}: "
          f"{verdict(target['met'])}), {result['share_of_ceiling_after_start']:.3f} without")


if __name__ == "__main__":
    main()
