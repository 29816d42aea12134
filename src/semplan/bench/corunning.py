"""Two processes making runs at the same time, against one alone: how much they slow each other down on
this machine (the cores share caches, memory and, on a virtual machine, a host). What is lost that
way bounds the speed-up of a second worker: while it holds, 1 -> 2 workers cannot beat 2 / slowdown,
whatever semplan does around its runs (it changes with the machine's load, so both are best measured
in the same minutes, as ``semplan bench`` does).
"""

from __future__ import annotations

import contextlib
import gc
import multiprocessing as mp
import statistics
import sys
import time
from multiprocessing.connection import Connection
from typing import Any

from semplan.experiment.worker import Job, Spec, Worker

ANSWER_TIMEOUT_S = 600.0   # the longest a process may take to start (loading its scene where it must) or to
                           # make its runs, before the measurement gives up on it


def run_seconds(worker: Worker, seeds: list[int]) -> float:
    """The wall time of ``worker``'s runs of ``seeds``, one after another."""
    start = time.perf_counter()
    for seed in seeds:
        worker.run(Job(seed))
    return time.perf_counter() - start


def corunning(loaded: Worker, seeds: list[int], rounds: int = 3) -> dict[str, Any]:
    """The runs of ``seeds`` alone in this process and in two processes started together (on Linux
    forked from ``loaded``; elsewhere each loads ``loaded.spec``), in turn: alone, together, alone, ...
    ``rounds`` times, and alone once more. Each round's slowdown is its time together over the mean of
    the times alone just before and after it (so that the machine's drift cancels); the slowdown is
    their median. Each process makes one run before it is timed, as ``loaded`` has. Returns the per-run
    means, the slowdown and the ceiling it sets (2 / slowdown)."""
    if not seeds:
        raise ValueError("corunning needs at least one seed")
    if rounds < 1:
        raise ValueError("corunning needs at least one round")
    forks = sys.platform.startswith("linux")
    context = mp.get_context("fork") if forks else mp.get_context("spawn")
    pipes = [context.Pipe() for _ in range(2)]
    processes = [context.Process(target=_timed_child, daemon=True,
                                 args=(loaded if forks else None, loaded.spec, seeds, theirs))
                 for _, theirs in pipes]
    for p in processes:
        p.start()
    for _, theirs in pipes:
        theirs.close()   # the children hold them now: a child that dies is an end of its pipe
    mine = [ours for ours, _ in pipes]
    alone: list[float] = []
    together: list[float] = []
    try:
        for ours in mine:
            _answer(ours, "ready")
        for _ in range(rounds):
            alone.append(run_seconds(loaded, seeds))
            for ours in mine:
                ours.send("go")
            together.append(statistics.mean(_answer(ours, float) for ours in mine))
        alone.append(run_seconds(loaded, seeds))
        for ours in mine:
            ours.send("stop")
    finally:
        for ours in mine:
            ours.close()
        for p in processes:
            p.join(timeout=10)
            if p.is_alive():
                p.kill()
    slowdown = statistics.median(t / ((a + b) / 2) for t, a, b in zip(together, alone, alone[1:], strict=False))
    n = len(seeds)
    return {"seeds": seeds, "rounds": rounds, "alone_ms": statistics.mean(alone) / n * 1000,
            "together_ms": statistics.mean(together) / n * 1000, "slowdown": slowdown,
            "speedup_ceiling": 2 / slowdown}


def _timed_child(loaded: Worker | None, spec: Spec, seeds: list[int], pipe: Connection) -> None:
    """One of the two processes: warm up, say so, then time the runs each time it is told to go."""
    try:
        worker = loaded if loaded is not None else Worker(spec)
        gc.freeze()   # as a pool worker does
        worker.run(Job(seeds[0]))
        pipe.send("ready")
        while pipe.recv() == "go":
            pipe.send(run_seconds(worker, seeds))
    except EOFError:   # the parent has gone
        pass
    except BaseException as e:  # the parent is told, and says what broke
        with contextlib.suppress(OSError):   # unless it has gone
            pipe.send(f"{type(e).__name__}: {e}")
    finally:
        pipe.close()


def _answer(pipe: Connection, expected: Any) -> Any:
    """What a timed process sent: ``expected`` (a value, or a type it is), else the error it reported,
    raised here."""
    if not pipe.poll(ANSWER_TIMEOUT_S):
        raise RuntimeError(f"a co-running process sent nothing in {ANSWER_TIMEOUT_S:.0f} s")
    try:
        answer = pipe.recv()
    except EOFError:
        raise RuntimeError("a co-running process ended without an answer") from None
    if answer == expected or (isinstance(expected, type) and isinstance(answer, expected)):
        return answer
    raise RuntimeError(f"a co-running process failed: {answer}")


__all__ = ["corunning", "run_seconds"]
