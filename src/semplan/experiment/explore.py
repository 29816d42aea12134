"""Explorations: many seeded runs (and parameter values), on a local process pool or a Ray cluster,
each run committed to the trace store as it finishes.

Run i of an exploration uses seed S+i. Workers keep one loaded scene each and restore it per run, so
the records do not depend on which worker ran which seed. ``resume`` runs only the seeds missing from
the store; a run that raises is recorded as an error; a worker process that dies is replaced; Ctrl-C
stops cleanly with what finished saved.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import asdict, dataclass, field
from typing import Any

from semplan.experiment import stats
from semplan.experiment.worker import Job, Spec, Worker
from semplan.traces.store import DEFAULT_URL, TraceStore

Progress = Callable[[int, int], None]


def exploration_key(spec: Spec, vary: tuple[str, tuple[str, ...]] | None) -> str:
    """The identity of an exploration in the store: what runs, where, with which parameters."""
    data = {**asdict(spec), "vary": [vary[0], list(vary[1])] if vary else None}
    return hashlib.sha1(json.dumps(data, sort_keys=True, default=str).encode()).hexdigest()[:16]


@dataclass
class Exploration:
    """An exploration's stored runs and what they show."""

    key: str
    rows: list[dict[str, Any]]
    vary: tuple[str, tuple[str, ...]] | None = None
    interrupted: bool = False
    ran: int = 0
    errors: list[str] = field(default_factory=list)

    def summary(self) -> dict[str, Any]:
        """``{"runs", "succeeded", "by_pattern", "by_param", "best"}`` (the ``--json`` output)."""
        if self.vary:
            by_param, best = stats.by_param(self.rows, self.vary[0])
            contrasts = stats.contrast_by_param(self.rows, self.vary[0])
        else:
            by_param, best, contrasts = [], None, []
        natural = self.natural_rows()
        return {
            "runs": len(self.rows),
            "succeeded": sum(1 for r in self.rows if r.get("goal_reached")),
            "errors": sum(1 for r in self.rows if r.get("status") == "error"),
            "by_pattern": stats.by_pattern(natural),
            "by_param": by_param,
            "best": best,
            "contrast": stats.contrast(natural),
            "contrast_by_param": contrasts,
            "interrupted": self.interrupted,
        }

    @property
    def natural_value(self) -> str | None:
        """With --vary, the value Table 1 is made of: the one that caps nothing (``nil``) if there is
        one, else the last; ``None`` without --vary."""
        if not self.vary:
            return None
        return "nil" if "nil" in self.vary[1] else self.vary[1][-1]

    def natural_rows(self) -> list[dict[str, Any]]:
        """Table 1's runs: all of them, or, with --vary, those of the natural value."""
        if not self.vary:
            return self.rows
        return [r for r in self.rows if r["value"] == self.natural_value]


def jobs_for(runs: int, seed: int, vary: tuple[str, tuple[str, ...]] | None) -> list[Job]:
    values = vary[1] if vary else ("",)
    name = vary[0] if vary else ""
    return [Job(seed + i, name, value) for value in values for i in range(runs)]


def explore(spec: Spec, runs: int, seed: int = 0, vary: tuple[str, tuple[str, ...]] | None = None,
            workers: int = 1, executor: str = "local", ray_address: str | None = None, db: str = DEFAULT_URL,
            resume: bool = False, progress: Progress | None = None) -> Exploration:
    """Run ``runs`` seeds (for every ``vary`` value) and store each run; returns what the store holds."""
    store = TraceStore(db)
    key = exploration_key(spec, vary)
    store.open_exploration(key, spec.source, spec.scene, dict(spec.params), json.dumps(vary), fresh=not resume)
    done = store.done(key) if resume else set()
    todo = [j for j in jobs_for(runs, seed, vary) if (j.param, j.value, j.seed) not in done]
    exploration = Exploration(key, [], vary)
    total = len(todo)
    count = 0

    def finished(record: dict[str, Any]) -> None:
        nonlocal count
        store.save({**record, "exploration": key})
        count += 1
        if record.get("status") == "error":
            exploration.errors.append(f"seed {record['seed']}: {record['error'].splitlines()[0]}")
        if progress is not None:
            progress(count, total)

    if progress is not None:
        progress(0, total)
    try:
        if executor == "ray":
            _run_ray(spec, todo, workers, ray_address, finished)
        elif workers <= 1:
            worker = Worker(spec)
            try:
                for job in todo:
                    finished(worker.run(job))
            finally:
                worker.close()
        else:
            _run_pool(spec, todo, workers, finished)
    except KeyboardInterrupt:
        exploration.interrupted = True
    exploration.ran = count
    exploration.rows = store.rows(key)
    store.close()
    return exploration


# -- the local process pool ---------------------------------------------------------------------------

_WORKER: Worker | None = None  # one per worker process (set by the pool's initializer), never in the parent


def _init_worker(spec: Spec) -> None:
    global _WORKER
    _WORKER = Worker(spec)


def _pool_job(job: Job) -> dict[str, Any]:
    assert _WORKER is not None
    return _WORKER.run(job)


def _run_pool(spec: Spec, todo: list[Job], workers: int, finished: Callable[[dict], None]) -> None:
    pending = list(todo)
    deaths: dict[Job, int] = {}
    while pending:
        pool = ProcessPoolExecutor(max_workers=workers, initializer=_init_worker, initargs=(spec,))
        futures: dict[Future, Job] = {}
        try:
            queue = list(pending)
            # keep a few jobs per worker in flight, so a dying worker loses little
            while queue or futures:
                while queue and len(futures) < workers * 2:
                    job = queue.pop(0)
                    futures[pool.submit(_pool_job, job)] = job
                done, _ = wait(futures, return_when=FIRST_COMPLETED)
                for f in done:
                    job = futures.pop(f)
                    finished(f.result())
                    pending.remove(job)
        except BrokenProcessPool:
            for job in list(futures.values()):  # in flight when a worker died: run again, once
                deaths[job] = deaths.get(job, 0) + 1
                if deaths[job] > 1:
                    finished({"seed": job.seed, "param": job.param, "value": job.value, "status": "error",
                              "success": False, "goal_reached": False, "params": "{}",
                              "error": "the worker process running this seed died twice", "tasks": [], "events": []})
                    pending.remove(job)
        except KeyboardInterrupt:
            pool.shutdown(wait=False, cancel_futures=True)
            raise
        finally:
            pool.shutdown(wait=True, cancel_futures=True)


# -- Ray -----------------------------------------------------------------------------------------------

def _run_ray(spec: Spec, todo: list[Job], workers: int, address: str | None,
             finished: Callable[[dict], None]) -> None:
    try:
        import ray
    except ImportError:
        raise RuntimeError("the ray executor needs Ray: pip install 'semplan[ray]'") from None
    started_here = not ray.is_initialized()
    if started_here:
        if address:
            ray.init(address=address, log_to_driver=False)
        else:
            ray.init(num_cpus=max(1, workers), include_dashboard=False, log_to_driver=False)
    try:
        actor_cls = ray.remote(num_cpus=1)(_RayWorker)
        actors = [actor_cls.remote(spec) for _ in range(max(1, workers))]
        queue = list(todo)
        busy: dict[Any, Any] = {}
        for actor in actors:
            if queue:
                busy[actor.run.remote(queue.pop(0))] = actor
        while busy:
            ready, _ = ray.wait(list(busy), num_returns=1)
            ref = ready[0]
            actor = busy.pop(ref)
            finished(ray.get(ref))
            if queue:
                busy[actor.run.remote(queue.pop(0))] = actor
    finally:
        if started_here:
            ray.shutdown()


class _RayWorker:
    """A ``Worker`` living in a Ray actor."""

    def __init__(self, spec: Spec) -> None:
        self.worker = Worker(spec)

    def run(self, job: Job) -> dict[str, Any]:
        return self.worker.run(job)
