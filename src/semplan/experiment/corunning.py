"""Two processes making runs at the same time, against one alone: how much they slow each other down on
this machine (the cores share caches, memory and, on a virtual machine, a host). What is lost that
way bounds the speed-up of a second worker: 1 -> 2 workers cannot beat 2 / slowdown, whatever semplan
does around its runs.
"""

from __future__ import annotations

import gc
import multiprocessing as mp
import statistics
import sys
import time
from multiprocessing.connection import Connection
from multiprocessing.synchronize import Barrier
from typing import Any

from semplan.experiment.worker import Job, Spec, Worker

START_TIMEOUT_S = 120.0   # the longest a process may take to start (and load its scene where it must)


def run_seconds(worker: Worker, seeds: list[int]) -> float:
    """The wall time of ``worker``'s runs of ``seeds``, one after another."""
    start = time.perf_counter()
    for seed in seeds:
        worker.run(Job(seed))
    return time.perf_counter() - start


def corunning(loaded: Worker, seeds: list[int], rounds: int = 2) -> dict[str, Any]:
    """The runs of ``seeds`` alone in this process (``rounds`` times, around the rest), and in two
    processes started together (on Linux forked from ``loaded``; elsewhere each loads ``loaded.spec``).
    Each process makes one run before it is timed, as ``loaded`` has: its first run also pays for
    its start. Returns the per-run means, the slowdown (together / alone) and the ceiling it sets."""
    if not seeds:
        raise ValueError("corunning needs at least one seed")
    forks = sys.platform.startswith("linux")
    context = mp.get_context("fork") if forks else mp.get_context("spawn")
    alone = [run_seconds(loaded, seeds)]
    barrier = context.Barrier(2)
    pipes = [context.Pipe(duplex=False) for _ in range(2)]
    processes = [context.Process(target=_timed_child, daemon=True,
                                 args=(loaded if forks else None, loaded.spec, seeds, barrier, send))
                 for _, send in pipes]
    for p in processes:
        p.start()
    for _, send in pipes:
        send.close()   # the children hold them now: a child that dies is an end of its pipe
    try:
        together = [_answer(receive) for receive, _ in pipes]
    finally:
        for p in processes:
            p.join(timeout=10)
            if p.is_alive():
                p.kill()
    alone += [run_seconds(loaded, seeds) for _ in range(rounds - 1)]
    n = len(seeds)
    alone_ms = statistics.mean(alone) / n * 1000
    together_ms = statistics.mean(together) / n * 1000
    slowdown = together_ms / alone_ms
    return {"seeds": seeds, "alone_ms": alone_ms, "together_ms": together_ms, "slowdown": slowdown,
            "speedup_ceiling": 2 / slowdown}


def _timed_child(loaded: Worker | None, spec: Spec, seeds: list[int], barrier: Barrier,
                 send: Connection) -> None:
    """One of the two processes: warm up, wait for the other, time the runs, send the seconds."""
    try:
        worker = loaded if loaded is not None else Worker(spec)
        gc.freeze()   # as a pool worker does
        worker.run(Job(seeds[0]))
        barrier.wait(timeout=START_TIMEOUT_S)
        send.send(run_seconds(worker, seeds))
    except BaseException as e:  # the other process stops waiting; the parent is told, and says what broke
        barrier.abort()
        send.send(f"{type(e).__name__}: {e}")
    finally:
        send.close()


def _answer(receive: Connection) -> float:
    """What a timed process sent: its seconds (else the error it reported, raised here)."""
    wait = START_TIMEOUT_S + 600.0
    if not receive.poll(wait):
        raise RuntimeError(f"a co-running process sent nothing in {wait:.0f} s")
    try:
        answer = receive.recv()
    except EOFError:
        raise RuntimeError("a co-running process ended without an answer") from None
    if not isinstance(answer, float):
        raise RuntimeError(f"a co-running process failed: {answer}")
    return answer


__all__ = ["corunning", "run_seconds"]
