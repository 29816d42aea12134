"""What a worker does: load the scene and prepare the program once, then project one seed at a time.

Everything here is plain data in and out (picklable), so the same code runs in-process, in a process
pool and on Ray actors, and the same seed gives the same record whichever ran it.
"""

from __future__ import annotations

import gc
import json
import time
import traceback
from collections.abc import Iterator
from contextlib import ExitStack, contextmanager
from dataclasses import dataclass, field, replace
from enum import StrEnum
from pathlib import Path
from typing import Any

from semplan.limits import DEFAULT_LIMITS, Exhausted, Limits
from semplan.lisp.printer import to_string
from semplan.lisp.reader import read_all
from semplan.pipeline import single
from semplan.pipeline.settings import RunSettings
from semplan.pipeline.worlds import opened_world
from semplan.rules import load_rules
from semplan.semspec import read_semspec
from semplan.traces.packing import pack_tree
from semplan.traces.store import store_events
from semplan.world import Scene


class SourceKind(StrEnum):
    """What a spec's source text is."""

    SEMSPEC = "semspec"
    PROGRAM = "program"


@dataclass(frozen=True)
class Spec:
    """What to run: the source (semspec or program text), the scene, rules, fixed parameters."""

    source: str
    kind: SourceKind                # "semspec" or "program" (a string is taken as its kind)
    scene: str = "kitchen"
    scene_params: tuple = ()
    rules: tuple[str, ...] = ()     # rule files or directories; () = the shipped rules
    params: tuple = ()              # fixed dynamic variables: (("max-tray-load", 2), ...)
    preferred: tuple = ()           # (("tray", ((dx, dy, dyaw), ...)), ...)
    max_rejections: int = 30

    def __post_init__(self) -> None:
        object.__setattr__(self, "kind", SourceKind(self.kind))   # ValueError: neither kind


def prepare_spec(spec: Spec, scene: Scene) -> single.Prepared:
    """``spec``'s program ready to project in ``scene``: its source read and (a semspec) interpreted by
    its rules (``ReadError``, ``InterpretationError``, ``ProgramError`` propagate)."""
    source: Any = read_semspec(spec.source) if spec.kind == SourceKind.SEMSPEC else read_all(spec.source)
    rules = load_rules([Path(p) for p in spec.rules]) if spec.rules else None
    return single.prepare(source, scene, rules)


class RunStatus(StrEnum):
    """How a run ended, as its record says: the plan succeeded, failed (a failure escaped it), ran past
    its time, or semplan itself broke (an error, recorded so that the exploration goes on)."""

    OK = "ok"
    FAILED = "failed"
    TIMEOUT = "timeout"
    ERROR = "error"


@dataclass(frozen=True)
class Job:
    seed: int
    param: str = ""
    value: str = ""                 # the printed value of ``param`` for this job


@dataclass
class Worker:
    """A loaded scene and a prepared program, reused for every job."""

    spec: Spec
    limits: Limits = DEFAULT_LIMITS
    world: Any = None
    prepared: Any = None
    prepare_s: float = 0.0
    runs: int = field(default=0)

    def __post_init__(self) -> None:
        start = time.perf_counter()
        self.worlds = ExitStack()   # every world this worker opened, closed by ``close``
        self.settings = RunSettings(max_rejections=self.spec.max_rejections, preferred=_preferred(self.spec.preferred),
                                    limits=self.limits)
        try:
            self.world, self.prepared = self._load(dict(self.spec.scene_params))
        except BaseException:
            self.worlds.close()
            raise
        self.scenes: dict[str, tuple[Any, Any]] = {}   # a varied scene parameter's value -> world, program
        self.prepare_s = time.perf_counter() - start

    def _load(self, scene_params: dict[str, Any]) -> tuple[Any, Any]:
        world = self.worlds.enter_context(opened_world(self.spec.scene, scene_params))   # never pictured
        return world, prepare_spec(self.spec, world.scene)

    def _world_for(self, job: Job) -> tuple[Any, Any]:
        """The loaded scene and program for a job: another scene when the job varies a scene parameter."""
        if not job.param or job.param not in self.world.scene.parameters:
            return self.world, self.prepared
        if job.value not in self.scenes:
            self.scenes[job.value] = self._load({**dict(self.spec.scene_params), job.param: job.value})
        return self.scenes[job.value]

    def run(self, job: Job) -> dict[str, Any]:
        """One run as a store record; an unexpected error becomes a record with status "error"."""
        params = dict(self.spec.params)
        if job.param:
            params[job.param] = job.value
        base = {"seed": job.seed, "param": job.param, "value": job.value,
                "params": json.dumps({k: _plain(v) for k, v in params.items()}, sort_keys=True)}
        start = time.perf_counter()
        try:
            world, prepared = self._world_for(job)
            bound = {k: v for k, v in params.items() if k not in world.scene.parameters}  # scene ones are built in
            result = single.project(prepared, world, replace(self.settings, seed=job.seed, params=bound))
        except Exception as e:  # recorded, and the exploration goes on
            return {**base, "status": RunStatus.ERROR, "success": False, "goal_reached": False,
                    "error": f"{type(e).__name__}: {e}\n{traceback.format_exc(limit=3)}",
                    "duration_ms": (time.perf_counter() - start) * 1000, "tasks": [], "events": []}
        self.runs += 1
        try:
            tree = pack_tree(result.result.tasks.root, self.limits.output)
        except (Exhausted, MemoryError) as e:   # its values print past --limit output or memory: a failed run
            kind, why = ((e.kind, e.describe()) if isinstance(e, Exhausted)
                         else ("memory-exhausted", "the run's task tree does not fit in --limit memory"))
            return {**base, "status": RunStatus.FAILED, "success": False, "goal_reached": False,
                    "failure_type": kind, "error": why,
                    "duration_ms": (time.perf_counter() - start) * 1000, "tasks": [], "events": []}
        m = result.metrics
        failure = result.failure
        timed_out = failure is not None and failure.type.name == "resource-exhausted"
        return {
            **base,
            "status": RunStatus.TIMEOUT if timed_out else RunStatus.OK if result.success else RunStatus.FAILED,
            "success": result.success, "goal_reached": result.success and result.goal_reached,
            "failure_type": failure.type.name if failure is not None else None,
            "failure_args": json.dumps(failure.to_json()["args"]) if failure is not None else None,
            "error": failure.describe() if timed_out else None,
            "distance": round(m.distance, 6), "navigations": m.navigations, "picks": m.picks, "places": m.places,
            "tray_loads": json.dumps(m.tray_loads), "pattern": "+".join(map(str, m.tray_loads)),
            "goal_satisfied": result.goal[0], "goal_total": result.goal[1],
            **_asked(result),
            "tray_poses": json.dumps(m.tray_poses),
            "program": result.extra.get("program"),
            "duration_ms": (time.perf_counter() - start) * 1000,
            "tree": tree,
            "events": store_events(m.perceptions, m.grasps, m.tray_poses, m.go_arounds, m.path,
                                   m.breakages, m.drops, speech=m.speech, handovers=m.handovers),
        }

    def close(self) -> None:
        self.worlds.close()


@contextmanager
def frozen_heap() -> Iterator[None]:
    """While runs are made: what is alive now (modules, scenes, prepared programs, everything each run
    reuses) is kept out of the garbage collector's passes, which would otherwise go through all of it
    again and again for the little each run leaves; afterwards the collector has it back. (Nested, the
    outermost one decides.)"""
    if gc.get_freeze_count():
        yield
        return
    gc.freeze()   # (the little garbage there is waits until then)
    try:
        yield
    finally:
        gc.unfreeze()


def _asked(result: Any) -> dict[str, Any]:
    """What the instruction asked, as the record's columns: ``request_met`` (the plan succeeded and
    everything asked holds), and how much of it held; all ``None`` when the source has no goal of its own."""
    asked = result.instruction
    if asked is None:
        return {"request_met": None, "request_satisfied": None, "request_total": None}
    return {"request_met": result.success and asked.met, "request_satisfied": asked.satisfied,
            "request_total": asked.total}


def _preferred(pairs: tuple) -> dict | None:
    return {k: [tuple(p) for p in v] for k, v in pairs} or None


def _plain(v: Any) -> Any:
    return v if isinstance(v, int | float | str) else to_string(v)
