"""The trace store against the search: one exploration of the tray semspec on 2 workers (10^4 runs by
default), then on its runs the store's bytes per run, the export of the tasks table to Parquet (rows a
second) and the report (seconds, bytes), each against the exploration's wall time of the same call;
every query --question (failures and the slowest other against the same wall time); the resident
memory of the parent and the workers sampled throughout (peak over the first and the second half of
the runs). Targets: <= 5 KB a run with every tree kept; the export <= 10% and the report
<= 5% of the exploration's wall time; the report <= 2 MB; every question <= 5 s.
Run: .venv/bin/python benchmarks/bench_store.py [--json] [--runs N] [--workers N] [--flat-memory]
(--flat-memory: 10^5 runs, exploration, memory and the questions only, unless --runs says otherwise).
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

from semplan.bench.arguments import options
from semplan.bench.store import TARGETS, bench_store
from semplan.bench.targets import verdict


def main() -> None:
    parser = options("The trace store, export and report against the exploration's wall time.",
                     runs=(10_000, "seeds to explore (default 10^4; with --flat-memory 10^5)"),
                     workers=(2, "worker processes"))
    parser.add_argument("--flat-memory", action="store_true",
                        help="10^5 runs (unless --runs), the exploration and its memory only")
    args = parser.parse_args()
    runs = args.runs
    if args.flat_memory and not any(a == "--runs" or a.startswith("--runs=") for a in sys.argv[1:]):
        runs = 100_000
    with tempfile.TemporaryDirectory(prefix="semplan-bench-store-") as folder:
        result = bench_store(runs, Path(folder), workers=args.workers, report=not args.flat_memory,
                             export=not args.flat_memory,
                             progress=None if args.json else lambda text: print(text, file=sys.stderr))
    if args.json:
        print(json.dumps(result, indent=2))
        return
    stopped = f", interrupted after {result['runs']} of {runs}" if result["interrupted"] else ""
    print(f"exploration: {result['runs']} runs on {args.workers} workers in {result['explore_s']:.1f} s "
          f"({result['reached_goal']} reached the goal{stopped})")
    t = result["targets"]
    print(f"store: {result['store_bytes'] / 1e6:.1f} MB, {result['bytes_per_run']:.0f} bytes a run "
          f"(target {TARGETS['bytes_per_run'].text}: {verdict(t['bytes_per_run']['met'])})")
    print(f"query --question failures: {result['failures_s']:.2f} s, {100 * result['failures_share']:.2f}% of the "
          f"exploration; the slowest other, {result['slowest_other_question']}: {result['slowest_other_s']:.2f} s "
          f"({100 * result['slowest_other_share']:.2f}%) (target {TARGETS['question_s'].text}: "
          f"{verdict(t['question_s']['met'])})")
    if "export_s" in result:
        print(f"export of {result['export_rows']} task rows to Parquet: {result['export_s']:.1f} s, "
              f"{result['export_rows_per_s']:.0f} rows/s, {100 * result['export_share']:.1f}% of the exploration "
              f"(target {TARGETS['export_share'].text}: {verdict(t['export_share']['met'])})")
    if "report_s" in result:
        print(f"report: {result['report_s']:.1f} s, {100 * result['report_share']:.1f}% of the exploration "
              f"(target {TARGETS['report_share'].text}: {verdict(t['report_share']['met'])}); "
              f"{result['report_bytes'] / 1e6:.2f} MB (target {TARGETS['report_bytes'].text}: "
              f"{verdict(t['report_bytes']['met'])})")
    for who in ("parent", "workers"):
        m = result["memory"][who]
        if m["ratio"] is not None:
            print(f"memory, {who}: peak {m['first_half_kb'] / 1024:.0f} MB in the first half of the runs, "
                  f"{m['second_half_kb'] / 1024:.0f} MB in the second ({m['ratio']:.2f}x)")


if __name__ == "__main__":
    main()
