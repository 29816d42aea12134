"""Explorations: many seeded runs (and parameter values), on a local process pool or a Ray cluster,
each run committed to the trace store as it finishes.

Run i of an exploration uses seed S+i. Workers keep one loaded scene each and restore it per run, so
the records do not depend on which worker ran which seed (local worker processes are forked with a
copy of the scene the parent loaded once). Every exploration is new in the store
(an id, and a name if given); ``resume`` runs only the seeds missing from an earlier one; nothing
deletes another exploration's runs except ``overwrite`` of a named one. A run that raises is
recorded as an error, one past its time limit as a timeout; a worker process that dies is replaced, the
runs it had in flight run again, each alone, and one whose worker dies again is recorded as an error;
Ctrl-C or SIGTERM stops the workers with what finished saved.
"""

from __future__ import annotations

import ctypes
import gc
import hashlib
import json
import multiprocessing as mp
import os
import signal
import sys
import threading
from collections.abc import Callable, Iterator
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from dataclasses import asdict, dataclass, field
from enum import StrEnum
from multiprocessing.context import BaseContext
from typing import Any

from semplan.errors import SemplanError
from semplan.experiment.keeping import KeepTrees, parse_keep_trees
from semplan.experiment.tally import Tally, tally
from semplan.experiment.worker import Job, RunStatus, Spec, Worker, frozen_heap
from semplan.limits import DEFAULT_LIMITS, Limits, bound_memory, unbounded_memory
from semplan.traces.store import DEFAULT_URL, TraceStore

Progress = Callable[[int, int], None]


class Executor(StrEnum):
    """Where an exploration's runs go: worker processes on this machine, or Ray actors."""

    LOCAL = "local"
    RAY = "ray"


class ExploreError(SemplanError, ValueError):
    """An exploration that cannot start as asked: an unknown or different one to resume, a name taken,
    more workers than cores."""

    def describe(self) -> str:
        return str(self)


def exploration_key(spec: Spec, vary: tuple[str, tuple[str, ...]] | None) -> str:
    """What an exploration runs (source, scene, parameters, varied values), as a hash: a resumed
    exploration must run the same."""
    data = {**asdict(spec), "vary": [vary[0], list(vary[1])] if vary else None}
    return hashlib.sha1(json.dumps(data, sort_keys=True, default=str).encode()).hexdigest()[:16]


def consequences(ended: dict[str, int], grasps: dict[str, int]) -> dict[str, Any]:
    """What the grasps did over the runs (a manner's consequences): the runs that ended in each failure
    type (``ended``), and (``grasps``, the store's event counts) the grasps that broke an object or let
    one slip while carried, handled or not."""
    return {"failures": dict(sorted(ended.items(), key=lambda kv: (-kv[1], kv[0]))),
            "broken": grasps.get("broken", 0), "dropped": grasps.get("dropped", 0)}


@dataclass
class Exploration:
    """An exploration's stored runs and what they show: the summary from a ``Tally`` made as the runs
    were read, and the rows themselves read from the store when first asked for (``rows``), so that a
    summary of 10^5 runs holds none of them."""

    key: str
    tally: Tally
    vary: tuple[str, tuple[str, ...]] | None = None
    name: str | None = None
    interrupted: bool = False
    ran: int = 0
    errors: list[str] = field(default_factory=list)
    grasps: dict[str, int] = field(default_factory=dict)   # events "broken" and "dropped": their counts
    load: Callable[[], list[dict[str, Any]]] | None = None   # reads the rows (None: ``given`` holds them)
    given: list[dict[str, Any]] | None = None

    @classmethod
    def of_rows(cls, key: str, rows: list[dict[str, Any]], vary: tuple[str, tuple[str, ...]] | None = None,
                name: str | None = None) -> Exploration:
        """An exploration of rows already read (the store's runs rows, in its order)."""
        return cls(key, tally(rows), vary, name, given=rows)

    @property
    def rows(self) -> list[dict[str, Any]]:
        """Every run's row, in the store's order (parameter, value, seed), read once when first asked for."""
        if self.given is None:
            self.given = self.load() if self.load is not None else []
        return self.given

    def summary(self) -> dict[str, Any]:
        """``{"runs", "succeeded", "scene_goal_reached", "by_pattern", "by_param", "best", ...}`` (the
        ``--json`` output): ``succeeded`` counts the runs that did what was asked (the instruction's own
        goal where it has one, ``judged_by`` "request"; else the scene's, "scene")."""
        figures = self.tally.summary(self.vary, self.natural_value)
        return {"exploration": self.key, "name": self.name, **figures,
                "consequences": consequences(self.tally.ended, self.grasps),
                "interrupted": self.interrupted}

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


def explore(spec: Spec, runs: int, *, seed: int = 0, vary: tuple[str, tuple[str, ...]] | None = None,
            workers: int = 1, executor: Executor | str = Executor.LOCAL, ray_address: str | None = None, db: str = DEFAULT_URL,
            name: str | None = None, resume: str | None = None, overwrite: bool = False,
            limits: Limits | None = None, force_workers: bool = False,
            progress: Progress | None = None, keep_trees: str | None = None) -> Exploration:
    """Run ``runs`` seeds (for every ``vary`` value) as a new exploration and store each run; returns
    what the store holds for it. ``resume`` (an id or name) continues an earlier exploration of the
    same spec instead; ``overwrite`` replaces the exploration called ``name``. ``keep_trees`` (all,
    failed, sample:N; default: all, or what the resumed exploration recorded) says whose task trees
    are stored."""
    if runs < 1:
        raise ExploreError("runs must be at least 1")
    check_workers(workers, executor, force_workers)
    if overwrite and not name:
        raise ExploreError("--overwrite needs the --name of the exploration to replace")
    if resume and (name or overwrite):
        raise ExploreError("--resume continues an exploration; it takes no --name or --overwrite")
    limits = limits or DEFAULT_LIMITS
    keep = parse_keep_trees(keep_trees)
    store = TraceStore(db)
    try:
        key, name, keep = _open(store, spec, runs, seed, vary, name, resume, overwrite, keep,
                                keep_trees is not None)
        done = store.done(key) if resume else set()
        todo = [j for j in jobs_for(runs, seed, vary) if (j.param, j.value, j.seed) not in done]
        exploration = Exploration(key, Tally(), vary, name)
        total = len(todo)
        count = 0

        def finished(record: dict[str, Any]) -> None:
            nonlocal count
            if not keep.keeps(record, record["seed"] - seed, runs):
                record = {**record, "keep_tree": False}
            store.save({**record, "exploration": key})
            count += 1
            if record.get("status") in (RunStatus.ERROR, RunStatus.TIMEOUT):
                exploration.errors.append(f"seed {record['seed']}: {record['error'].splitlines()[0]}")
            if progress is not None:
                progress(count, total)

        if progress is not None:
            progress(0, total)
        try:
            with _sigterm_interrupts():
                if executor == Executor.RAY:
                    _run_ray(spec, todo, workers, ray_address, finished, limits)
                elif workers <= 1:
                    worker = Worker(spec, limits=limits)
                    try:
                        with frozen_heap():
                            for job in todo:
                                finished(worker.run(job))
                    finally:
                        worker.close()
                else:
                    _run_pool(spec, todo, workers, finished, limits)
        except KeyboardInterrupt:
            exploration.interrupted = True
        exploration.ran = count
        last = [0]

        def seen(rows: Iterator[dict[str, Any]]) -> Iterator[dict[str, Any]]:
            for r in rows:
                last[0] = max(last[0], r["id"])
                yield r

        exploration.tally = tally(seen(store.iter_summary_rows(key)))
        exploration.load = _rows_of(db, key, last[0])
        if _in_memory(db):   # the store goes with its connection: read the rows while it is open
            exploration.given = store.rows(key)
        exploration.grasps = store.event_counts(key, ("broken", "dropped"))
    finally:
        store.close()
    return exploration


@dataclass(frozen=True)
class ExploreOptions:
    """How an exploration runs and where it is kept, as one value (``semplan explore``'s options, read
    once; the paper's replication makes its own): ``runs`` seeds from ``seed`` for every ``vary`` value."""

    runs: int
    seed: int = 0
    vary: tuple[str, tuple[str, ...]] | None = None
    workers: int = 1
    executor: Executor = Executor.LOCAL
    ray_address: str | None = None
    db: str = DEFAULT_URL
    name: str | None = None
    resume: str | None = None
    overwrite: bool = False
    force_workers: bool = False
    limits: Limits = DEFAULT_LIMITS
    keep_trees: str | None = None

    def explore(self, spec: Spec, progress: Progress | None = None) -> Exploration:
        """``explore`` of ``spec`` with these options (``progress(done, total)`` as runs finish)."""
        return explore(spec, self.runs, seed=self.seed, vary=self.vary, workers=self.workers,
                       executor=self.executor, ray_address=self.ray_address, db=self.db, name=self.name,
                       resume=self.resume, overwrite=self.overwrite, limits=self.limits,
                       force_workers=self.force_workers, progress=progress, keep_trees=self.keep_trees)


def _rows_of(db: str, key: str, upto: int) -> Callable[[], list[dict[str, Any]]]:
    """What reads exploration ``key``'s rows from the store at ``db`` when they are asked for: those
    stored when it ended (ids up to ``upto``), not the runs a later ``--resume`` adds."""
    def load() -> list[dict[str, Any]]:
        store = TraceStore(db, readonly=True)
        try:
            return [r for r in store.rows(key) if r["id"] <= upto]
        finally:
            store.close()
    return load


def _in_memory(db: str) -> bool:
    return db.startswith("sqlite") and (db.rstrip("/") in ("sqlite:", "sqlite") or ":memory:" in db)


def check_workers(workers: int, executor: Executor | str = Executor.LOCAL, force: bool = False) -> None:
    """At least one worker, and (for local processes) no more than the machine's cores unless ``force``."""
    if executor not in tuple(Executor):
        raise ExploreError(f"executor {executor!r}: expected local or ray")
    if workers < 1:
        raise ExploreError("workers must be at least 1")
    cores = os.cpu_count() or 1
    if executor == Executor.LOCAL and workers > cores and not force:
        raise ExploreError(f"--workers {workers}: this machine has {cores} cores (--force-workers allows more)")
    if workers > 4096:
        raise ExploreError(f"--workers {workers}: at most 4096")


def _open(store: TraceStore, spec: Spec, runs: int, seed: int, vary: tuple[str, tuple[str, ...]] | None,
          name: str | None, resume: str | None, overwrite: bool, keep: KeepTrees,
          keep_given: bool) -> tuple[str, str | None, KeepTrees]:
    """The exploration's id, name and whose trees it keeps: a new one, the resumed one (with its
    recorded choice), or a named one made anew."""
    what = exploration_key(spec, vary)
    if resume:
        row = store.exploration_row(resume)
        if row is None:
            raise ExploreError(f"--resume {resume}: no exploration with this id or name in {store.url}")
        if (row.get("spec") or row["key"]) != what:
            raise ExploreError(f"--resume {resume}: that exploration ran another source, scene, parameters or "
                               f"--vary; resume it with the command that started it")
        recorded = parse_keep_trees(row.get("keep_trees"))
        if keep_given and keep != recorded:
            raise ExploreError(f"--resume {resume}: that exploration keeps trees {recorded}, not {keep}; "
                               f"resume it without --keep-trees")
        store.set_runs(row["key"], max(runs, row.get("runs") or 0))
        return row["key"], row.get("name"), recorded
    if overwrite:
        old = store.exploration_row(name) if name else None
        if old is not None and old.get("name") == name:
            store.delete_exploration(old["key"])
    key = store.create_exploration(what, spec.source, spec.scene, dict(spec.params), json.dumps(vary), seed, runs,
                                   name, keep_trees=str(keep))
    return key, name, keep


@contextmanager
def _sigterm_interrupts() -> Iterator[None]:
    """SIGTERM stops an exploration the way Ctrl-C does (workers stopped, finished runs kept)."""
    def interrupt(signum: int, frame: Any) -> None:
        raise KeyboardInterrupt
    try:
        old = signal.signal(signal.SIGTERM, interrupt)
    except ValueError:   # not the main thread: leave signals alone
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, old)


# -- the local process pool ---------------------------------------------------------------------------

_WORKER: Worker | None = None  # one per worker process (set by the pool's initializer), never in the parent


def _init_worker(spec: Spec, limits: Limits, loaded: Worker | None) -> None:
    """A pool process's start: its worker is ``loaded`` (the parent's, copied by fork), else made here."""
    global _WORKER
    die_with_parent()
    signal.signal(signal.SIGINT, signal.SIG_IGN)    # the parent stops the workers; Ctrl-C reaches it alone
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    _WORKER = loaded if loaded is not None else Worker(spec, limits=limits)
    gc.freeze()   # a process that only makes runs: what they all reuse stays out of the collector's way


PR_SET_PDEATHSIG = 1   # prctl(2)


def die_with_parent() -> None:
    """Have the kernel kill this process when its parent dies (Linux's parent-death signal), so that a
    parent killed with ``kill -9`` leaves no worker behind blocked on a pipe; elsewhere nothing."""
    if not sys.platform.startswith("linux"):
        return
    parent = os.getppid()
    libc = ctypes.CDLL(None, use_errno=True)
    libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    if os.getppid() != parent:   # the parent died before the signal was asked for
        os._exit(1)


def _pool_job(job: Job) -> dict[str, Any]:
    assert _WORKER is not None
    return _WORKER.run(job)


def _run_pool(spec: Spec, todo: list[Job], workers: int, finished: Callable[[dict], None],
              limits: Limits) -> None:
    """Run ``todo`` on ``workers`` processes. On Linux the processes are forked: the scene is loaded and
    the program prepared once, here, and every worker starts with a copy (PyBullet's DIRECT client lives
    in the process's memory). Elsewhere (where forking a process that has loaded libraries is not safe)
    each worker loads its own."""
    forks = sys.platform.startswith("linux")
    loaded = Worker(spec, limits=limits) if forks else None
    try:
        _run_processes(spec, todo, workers, finished, limits, loaded,
                       mp.get_context("fork") if forks else mp.get_context())
    finally:
        if loaded is not None:
            loaded.close()


def _run_processes(spec: Spec, todo: list[Job], workers: int, finished: Callable[[dict], None], limits: Limits,
                   loaded: Worker | None, context: BaseContext) -> None:
    pending = list(todo)
    deaths: dict[Job, int] = {}
    watchdog = 2 * limits.seconds + 60   # a run ends itself after limits.seconds; this is for hangs outside it
    while pending:
        pool = ProcessPoolExecutor(max_workers=workers, mp_context=context, initializer=_init_worker,
                                   initargs=(spec, limits, loaded))
        futures: dict[Future, Job] = {}
        try:
            queue = list(pending)
            # keep a few jobs per worker in flight, so a dying worker loses little
            while queue or futures:
                while queue and len(futures) < workers * 2:
                    if futures and deaths.get(queue[0]):
                        break   # a job in flight when a worker died runs alone: a death is then its own
                    job = queue.pop(0)
                    futures[pool.submit(_pool_job, job)] = job
                    if deaths.get(job):
                        break
                done, _ = wait(futures, timeout=watchdog, return_when=FIRST_COMPLETED)
                if not done:   # no run finished for far longer than a run may take: a worker hangs
                    _stop(pool)
                    raise BrokenProcessPool("a worker stopped answering")
                for f in done:
                    record = f.result()   # BrokenProcessPool if its worker died: the job stays in flight
                    job = futures.pop(f)
                    finished(record)
                    pending.remove(job)
        except BrokenProcessPool:
            for job in list(futures.values()):  # in flight when a worker died: run again, once
                deaths[job] = deaths.get(job, 0) + 1
                if deaths[job] > 1:
                    finished({"seed": job.seed, "param": job.param, "value": job.value, "status": RunStatus.ERROR,
                              "success": False, "goal_reached": False, "params": "{}",
                              "error": "the worker process running this seed died or hung twice", "tree": None,
                              "events": []})
                    pending.remove(job)
        except KeyboardInterrupt:
            _stop(pool)
            raise
        finally:
            pool.shutdown(wait=True, cancel_futures=True)


def _stop(pool: ProcessPoolExecutor) -> None:
    """Cancel what has not started and end the worker processes now (none is left running), and the
    pool's manager thread with them.

    A worker ended while it was sending a result leaves the manager thread waiting for the rest of
    that message, and Python waits for the thread when the process exits: the exploration was saved and
    printed, and the process never ended (1 stop in 15, under load). The parent holds a copy of the
    pipe's writing end; once the workers are gone, closing it lets the thread read the pipe's end."""
    processes = list(getattr(pool, "_processes", {}).values())
    manager = getattr(pool, "_executor_manager_thread", None)
    results = getattr(pool, "_result_queue", None)
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        if process.is_alive():
            process.terminate()
    for process in processes:
        process.join(timeout=10)
        if process.is_alive():
            process.kill()
            process.join(timeout=10)
    writer = getattr(results, "_writer", None)
    if writer is not None:
        writer.close()
    if manager is not None:
        manager.join(timeout=10)


# -- Ray -----------------------------------------------------------------------------------------------

def _run_ray(spec: Spec, todo: list[Job], workers: int, address: str | None,
             finished: Callable[[dict], None], limits: Limits) -> None:
    try:
        import ray  # noqa: PLC0415 - an optional dependency (semplan[ray])
    except ImportError:
        raise RuntimeError("the ray executor needs Ray: pip install 'semplan[ray]'") from None
    # Ray's driver maps large shared memory (and loads libraries while it runs): it is not under the
    # command's address-space bound; the runs are, in the actors (``_RayWorker`` bounds itself)
    with unbounded_memory():
        _drive_ray(ray, spec, todo, workers, address, finished, limits)


def _drive_ray(ray: Any, spec: Spec, todo: list[Job], workers: int, address: str | None,
               finished: Callable[[dict], None], limits: Limits) -> None:
    """Start (or join) Ray, run ``todo`` on its actors, and shut down what was started here."""
    started_here = not ray.is_initialized()
    if started_here:
        ours = signal.getsignal(signal.SIGTERM)   # ray.init puts its own in, which ends the process at once
        if address:
            ray.init(address=address, log_to_driver=False)
        else:
            ray.init(num_cpus=max(1, workers), include_dashboard=False, log_to_driver=False)
        if ours is not None and threading.current_thread() is threading.main_thread():
            signal.signal(signal.SIGTERM, ours)   # SIGTERM stops the exploration as Ctrl-C does
    try:
        actor_cls = ray.remote(num_cpus=1)(_RayWorker)
        # no more actors than the cluster has CPUs: one it cannot place would hold its job forever
        # (a cluster that lost a node has fewer than it had)
        cpus = int(ray.cluster_resources().get("CPU", 0))
        actors = [actor_cls.remote(spec, limits) for _ in range(max(1, min(workers, cpus or workers)))]
        _run_actors(ray, actors, list(todo), finished)
    finally:
        if started_here:
            ray.shutdown()


def _run_actors(ray: Any, actors: list[Any], queue: list[Job], finished: Callable[[dict], None]) -> None:
    """Run ``queue`` on Ray ``actors``, one job each at a time. An actor that is lost (its process or
    its node died) is dropped and its job given to another, once; a job lost twice is recorded as an
    error. When every actor is lost, an ``ExploreError`` says so: what finished is stored, and
    ``--resume`` runs the rest."""
    lost_errors = (ray.exceptions.RayActorError, ray.exceptions.WorkerCrashedError,
                   ray.exceptions.NodeDiedError, ray.exceptions.ObjectLostError)
    busy: dict[Any, tuple[Any, Job]] = {}
    deaths: dict[Job, int] = {}
    lost = 0

    def dispatch() -> None:
        working = {id(a) for a, _ in busy.values()}
        for actor in actors:
            if queue and id(actor) not in working:
                job = queue.pop(0)
                busy[actor.run.remote(job)] = (actor, job)   # Ray's actor method

    dispatch()
    while busy:
        ready, _ = ray.wait(list(busy), num_returns=1)
        actor, job = busy.pop(ready[0])
        try:
            record = ray.get(ready[0])
        except lost_errors:
            lost += 1
            actors.remove(actor)
            deaths[job] = deaths.get(job, 0) + 1
            if deaths[job] > 1:
                finished({"seed": job.seed, "param": job.param, "value": job.value, "status": RunStatus.ERROR,
                          "success": False, "goal_reached": False, "params": "{}",
                          "error": "the Ray worker running this seed was lost twice", "tree": None, "events": []})
            else:
                queue.insert(0, job)
            if not actors:
                raise ExploreError(f"every Ray worker was lost ({lost}: their processes or nodes died); the runs "
                                   f"finished are stored, and --resume runs the rest") from None
        else:
            finished(record)
        dispatch()


class _RayWorker:
    """A ``Worker`` living in a Ray actor."""

    def __init__(self, spec: Spec, limits: Limits) -> None:
        bound_memory(limits.memory)   # an actor is not forked from the command: it gets the bound here
        self.worker = Worker(spec, limits=limits)
        gc.freeze()   # as in a pool worker

    def run(self, job: Job) -> dict[str, Any]:
        return self.worker.run(job)
