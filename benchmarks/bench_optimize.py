"""The paper's experiment as the first user of ``semplan optimize``: a study of "set the table for four
using the tray" in the kitchen over the declared parameters, then its best values against the natural
runs on fresh seeds. Prints the wall time (the budget a user waits for), the trials (and how many were
pruned), and the confirmation: distance and goal rate of both, the difference with its 95% interval,
Welch's p and Hedges' g. The study is kept in a new store in a temporary folder.
Run: .venv/bin/python benchmarks/bench_optimize.py [--json] [--trials N] [--seeds N] [--confirm N] [--workers N]
(the README's figures: --trials 30 --seeds 10 --confirm 30 --workers 2, the defaults)
"""

from __future__ import annotations

import json
import os
import tempfile
import time
from pathlib import Path

from semplan.bench.arguments import options
from semplan.experiment.optimization import OptimizeOptions, optimize
from semplan.experiment.replication import SEMSPEC
from semplan.experiment.worker import SourceKind, Spec


def main() -> None:
    args = options("semplan optimize on the paper's sentence in the kitchen.",
                   trials=(30, "finished trials"), seeds=(10, "seeds per trial"),
                   confirm=(30, "fresh seeds of the confirmation"),
                   workers=(min(2, os.cpu_count() or 1), "worker processes")).parse_args()   # bad: exit 2
    with tempfile.TemporaryDirectory() as folder:
        db = f"sqlite:///{Path(folder) / 'runs.sqlite'}"
        start = time.perf_counter()
        found = optimize(Spec(SEMSPEC, SourceKind.SEMSPEC), None,
                         OptimizeOptions(args.trials, args.seeds, 0, args.confirm, workers=args.workers, db=db),
                         name="kitchen")
        seconds = time.perf_counter() - start
    c = found.confirmation or {}
    result = {"seconds": round(seconds, 1), "trials": found.trials,
              "pruned": sum(1 for t in found.history if t["state"] == "pruned"), "best": found.best,
              "best_trial": found.best_number, "best_is_natural": found.best_natural, "best_score": found.best_score,
              "natural_trial": next((t for t in found.history if t["natural"]), None),
              "importances": found.importances, "confirmation": c}
    if args.json:
        print(json.dumps(result, indent=2))
        return
    print(f"{found.trials} trials ({result['pruned']} pruned) of {args.seeds} seeds, then {args.confirm} fresh "
          f"seeds: {seconds:.1f} s with {args.workers} workers")
    natural = result["natural_trial"]
    if natural is not None:
        mean = "-" if natural["mean"] is None else f"{natural['mean']:.2f} m"
        print(f"trial #{natural['number']}, the natural plan: {natural['rate']:.0%} did what was asked, mean {mean}")
    if found.best_natural:
        print(f"best: trial #{found.best_number}, the natural plan: no values tried did better")
        return
    print(f"best: trial #{found.best_number}, " + ", ".join(f"{k} {v:.3g}" if isinstance(v, float) else f"{k} {v}"
                               for k, v in (found.best or {}).items()))
    if c:
        b, n = c["best"], c["natural"]
        print(f"best {b['mean']:.2f} m ({b['rate']:.0%} did what was asked) against natural {n['mean']:.2f} m "
              f"({n['rate']:.0%}); difference {c['difference']:+.2f} m, 95% CI "
              f"{c['ci'][0]:+.2f} .. {c['ci'][1]:+.2f}, Welch p {c['p']:.4f}, Hedges' g {c['hedges_g']:.2f}")


if __name__ == "__main__":
    main()
