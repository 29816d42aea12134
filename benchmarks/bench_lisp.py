"""Plan-language speed: a recursive (fib 20) and a 10,000-element mapcar, in function calls per second.

Calls are counted once with an instrumented context (every function object, builtin and plan call
through ``Context.apply``), then the programs are timed on a plain context. Target: >= 100,000 calls/s.
Run: .venv/bin/python benchmarks/bench_lisp.py [--json]
"""

from __future__ import annotations

import json
import statistics
import time

from semplan.bench.arguments import options
from semplan.bench.targets import at_least, judge, verdict
from semplan.lisp import read_all
from semplan.plan import PlanContext, plan_language, run_forms

PROGRAMS = {
    "fib 20": "(defun fib (n) (if (< n 2) n (+ (fib (- n 1)) (fib (- n 2))))) (fib 20)",
    "mapcar 10000": "(defun sq (x) (* x x)) (defun tens () '(0 1 2 3 4 5 6 7 8 9))"
                    "(defun grow (xs) (apply #'append (mapcar (lambda (d) xs) (tens))))"
                    "(length (mapcar #'sq (grow (grow (grow (tens))))))",
}


class CountingContext(PlanContext):
    calls = 0

    def apply(self, fn, args):
        self.calls += 1
        return super().apply(fn, args)


def measure(text: str, repeat: int = 5) -> dict:
    forms = read_all(text)
    counting = CountingContext(plan_language())
    result = run_forms(forms, counting)
    assert result.failure is None, result.failure
    times = []
    for _ in range(repeat):
        ctx = PlanContext(plan_language())
        start = time.perf_counter()
        run_forms(forms, ctx)
        times.append(time.perf_counter() - start)
    best = min(times)
    return {"calls": counting.calls, "median_s": statistics.median(times), "best_s": best,
            "calls_per_s": counting.calls / statistics.median(times)}


TARGET = at_least("calls_per_s", 100_000, ">= 100,000 calls/s")


def main() -> None:
    args = options("Plan-language speed in function calls per second.").parse_args()
    results = {name: measure(text) for name, text in PROGRAMS.items()}
    for r in results.values():
        r["targets"] = judge(r, {"calls_per_s": TARGET})
    if args.json:
        print(json.dumps(results, indent=2))
        return
    for name, r in results.items():
        print(f"{name:14s} {r['calls']:8d} calls  median {r['median_s'] * 1000:7.1f} ms  "
              f"{r['calls_per_s']:10,.0f} calls/s  (target {TARGET.text}: {verdict(r['targets']['calls_per_s']['met'])})")


if __name__ == "__main__":
    main()
