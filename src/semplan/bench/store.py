"""The trace store against the search it keeps: one exploration of the tray semspec, then, on its runs,
the store's bytes per run, every ``query --question``, the export of its tasks table to Parquet and
the report, each timed and set against the exploration's own wall time measured in the same call. The memory (resident set) of
the parent and of its worker processes is sampled throughout the exploration, to show it flat."""

from __future__ import annotations

import os
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from semplan.bench.figures import SEMSPEC
from semplan.bench.targets import at_most, judge
from semplan.experiment.exploration import explore
from semplan.experiment.report import write_report
from semplan.experiment.worker import SourceKind, Spec
from semplan.traces.export import count_records, export_table
from semplan.traces.questions import QUESTIONS, question
from semplan.traces.store import QUERY_SECONDS, StoreError, TraceStore

TARGETS = {
    "bytes_per_run": at_most("bytes_per_run", 5000, "<= 5 KB a run, every tree kept"),
    "export_share": at_most("export_share", 0.10, "<= 10% of the exploration's wall time"),
    "report_share": at_most("report_share", 0.05, "<= 5% of the exploration's wall time"),
    "report_bytes": at_most("report_bytes", 2_000_000, "<= 2 MB"),
    "question_s": at_most("question_max_s", QUERY_SECONDS / 6, f"every --question <= {QUERY_SECONDS / 6:g} s "
                          f"(the default --timeout is {QUERY_SECONDS:g} s)"),
}


def rss_kb(pid: int) -> int | None:
    """A process's resident set in KB (Linux ``/proc``), or ``None``."""
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    except OSError:
        return None
    return None


def children(pid: int) -> list[int]:
    """The processes whose parent is ``pid`` (Linux ``/proc``)."""
    out = []
    for entry in os.listdir("/proc") if os.path.isdir("/proc") else ():
        if entry.isdigit():
            try:
                fields = Path(f"/proc/{entry}/stat").read_text().rsplit(")", 1)[1].split()
            except (OSError, IndexError):
                continue
            if fields and int(fields[1]) == pid:
                out.append(int(entry))
    return out


class MemorySampler:
    """Samples the resident set of this process and of its children every ``every`` seconds, with how
    many runs were done at that moment (``done()``)."""

    def __init__(self, done: Callable[[], int], every: float = 1.0) -> None:
        self.done = done
        self.every = every
        self.samples: list[dict[str, Any]] = []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def __enter__(self) -> MemorySampler:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join(timeout=10)

    def _run(self) -> None:
        me = os.getpid()
        while not self._stop.wait(self.every):
            workers = [kb for kb in (rss_kb(c) for c in children(me)) if kb is not None]
            self.samples.append({"done": self.done(), "parent_kb": rss_kb(me),
                                 "worker_max_kb": max(workers) if workers else None})


def flatness(samples: list[dict[str, Any]], key: str) -> dict[str, Any]:
    """The peak of ``key`` over the first and the second half of the runs, and their ratio (flat: ~1)."""
    known = [s for s in samples if s.get(key) is not None]
    if len(known) < 4:
        return {"first_half_kb": None, "second_half_kb": None, "ratio": None}
    last = max(s["done"] for s in known) or 1
    first = max(s[key] for s in known if s["done"] <= last / 2) if any(s["done"] <= last / 2 for s in known) else None
    second = max(s[key] for s in known if s["done"] > last / 2) if any(s["done"] > last / 2 for s in known) else None
    ratio = second / first if first and second else None
    return {"first_half_kb": first, "second_half_kb": second, "ratio": ratio}


def profile(samples: list[dict[str, Any]], key: str, runs: int, parts: int = 10) -> list[int | None]:
    """The peak of ``key`` in each tenth (``parts``) of the runs, and last the peak once every run was done
    (the summary at the end): what shows whether memory grows with the runs or once at the end."""
    peaks: list[int | None] = [None] * (parts + 1)
    for s in samples:
        if s.get(key) is None:
            continue
        i = parts if s["done"] >= runs else min(parts - 1, s["done"] * parts // max(runs, 1))
        peaks[i] = max(peaks[i] or 0, s[key])
    return peaks


def bench_store(runs: int, folder: Path, workers: int = 2, report: bool = True,
                export: bool = True, progress: Callable[[str], None] | None = None) -> dict[str, Any]:
    """Explore ``runs`` seeds of the tray semspec on ``workers`` processes into a new SQLite store in
    ``folder``; then export its tasks table to Parquet and write its report. Every figure is of this
    one call."""
    say = progress or (lambda text: None)
    path = folder / "bench-store.sqlite"
    path.unlink(missing_ok=True)
    db = f"sqlite:///{path}"
    done = [0]

    def count(finished: int, total: int) -> None:
        done[0] = finished

    say(f"exploring {runs} runs on {workers} workers")
    with MemorySampler(lambda: done[0]) as memory:
        start = time.perf_counter()
        exploration = explore(Spec(SEMSPEC, SourceKind.SEMSPEC), runs, workers=workers, db=db, progress=count)
        wall = time.perf_counter() - start
    size = path.stat().st_size
    summary = exploration.summary()
    stored = summary["runs"] or 1
    figures: dict[str, Any] = {
        "runs": summary["runs"], "asked_runs": runs, "interrupted": exploration.interrupted, "workers": workers,
        "explore_s": wall, "reached_goal": summary["scene_goal_reached"],
        "store_bytes": size, "bytes_per_run": size / stored,
        "memory": {"parent": flatness(memory.samples, "parent_kb"),
                   "workers": flatness(memory.samples, "worker_max_kb"),
                   "parent_by_tenth_kb": profile(memory.samples, "parent_kb", runs),
                   "workers_by_tenth_kb": profile(memory.samples, "worker_max_kb", runs),
                   "samples": len(memory.samples)},
    }
    store = TraceStore(db, readonly=True)
    try:
        say("asking every --question")
        figures.update(time_questions(store, store.exploration_row(exploration.key) or {}, wall))
        if export:
            say("exporting the tasks table to Parquet")
            rows = count_records(store, exploration.key, "tasks")
            start = time.perf_counter()
            written = export_table(store, exploration.key, "tasks", "parquet", folder / "bench-tasks.parquet")
            export_s = time.perf_counter() - start
            figures.update({"task_rows": rows, "export_rows": written, "export_s": export_s,
                            "export_rows_per_s": written / export_s if export_s > 0 else None,
                            "export_share": export_s / wall,
                            "export_bytes": (folder / "bench-tasks.parquet").stat().st_size})
    finally:
        store.close()
    if report:
        say("writing the report")
        page = folder / "bench-report.html"
        start = time.perf_counter()
        write_report(exploration.key, page, db=db)
        report_s = time.perf_counter() - start
        figures.update({"report_s": report_s, "report_share": report_s / wall, "report_bytes": page.stat().st_size})
    figures["targets"] = judge(figures, {k: t for k, t in TARGETS.items() if t.figure in figures})
    return figures


def time_questions(store: TraceStore, exploration: dict[str, Any], wall: float) -> dict[str, Any]:
    """Each ``query --question`` about ``exploration`` asked as the command asks it (read-only, its
    default time limit and row count): seconds, and the share of the exploration's ``wall`` time, of
    ``failures`` and of the slowest other question. A question stopped by its time limit counts as
    the limit (and is named in ``questions_timed_out``)."""
    took: dict[str, float] = {}
    stopped = []
    for name in QUESTIONS:
        title, sql, params = question(store, name, exploration)
        start = time.perf_counter()
        try:
            store.query(sql, 1001, params)
        except StoreError:
            stopped.append(name)
        took[name] = time.perf_counter() - start
    others = {k: v for k, v in took.items() if k != "failures"}
    slowest = max(others, key=others.__getitem__)
    return {"questions_s": took, "questions_timed_out": stopped, "question_max_s": max(took.values()),
            "failures_s": took["failures"], "failures_share": took["failures"] / wall,
            "slowest_other_question": slowest, "slowest_other_s": took[slowest],
            "slowest_other_share": took[slowest] / wall}


__all__ = ["TARGETS", "MemorySampler", "bench_store", "children", "flatness", "rss_kb", "time_questions"]
