"""The bounds every input runs under: evaluation steps and time per run, call depth, read nesting,
data sizes, file sizes, semspec size, readings per sentence, YAML expansion, scene objects.

A ``Limits`` value is passed down explicitly (the CLI builds one from ``--limit NAME=VALUE``); each
bound, when hit, gives a named failure (``resource-exhausted``, ``stack-exhausted``) or a located
error instead of a hang, a crash or a Python traceback. The defaults stop any runaway input within
30 s on a 2-core machine and are far above what the shipped examples need.
"""

from __future__ import annotations

import dataclasses
import os
import resource
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

from semplan.errors import SemplanError

INTEGER_DIGITS = 4300        # the longest integer a program may build or read (Python's printing limit)
INTEGER_BITS = 14_000        # ... as bits (a little under 4300 digits)
LIST_LENGTH = 1_000_000      # the longest list (or string) one builtin may build
OUTPUT_CHARS = 50_000_000    # what one evaluation may print, or one printed value, task tree or output hold


class Exhausted(SemplanError):
    """A bound reached where no evaluator is there to signal it (printing a value, writing an output, the
    process's memory): ``kind`` names it as the failure a run shows (``output-exhausted``,
    ``memory-exhausted``)."""

    def __init__(self, kind: str, message: str) -> None:
        self.kind, self.message = kind, message
        super().__init__(f"{kind}: {message}")

    def describe(self) -> str:
        return str(self)


def output_exhausted(limit: int, what: str = "a value prints as") -> Exhausted:
    """The bound ``--limit output`` reached."""
    return Exhausted("output-exhausted", f"{what} more than {limit} characters (--limit output=N raises it)")


def memory_exhausted(limit: int) -> Exhausted:
    """The bound ``--limit memory`` reached."""
    return Exhausted("memory-exhausted", f"more than {limit} bytes of memory (--limit memory=N raises it)")


@dataclass(frozen=True)
class Limits:
    """Every bound, with its default."""

    steps: int = 1_000_000          # function calls one evaluation (a run, an interpretation) may make
    seconds: float = 20.0           # wall time of one evaluation (in an exploration: a run past it is a timeout)
    depth: int = 1000               # nested function calls (deeper: stack-exhausted, which a handler can catch)
    nesting: int = 400              # nested lists in a file the reader reads
    tasks: int = 200_000            # task-tree nodes of one run
    file_bytes: int = 10_000_000    # size of one input file
    semspec_nodes: int = 200_000    # size of a semspec while rules rewrite it
    readings: int = 64              # readings of one sentence
    yaml_nodes: int = 200_000       # nodes of a YAML file with its aliases expanded
    scene_objects: int = 400        # objects of one scene
    output: int = OUTPUT_CHARS      # characters one printed value, or one output, may have
    memory: int = 2_000_000_000     # bytes of address space a command (and each worker) may add to what it has


DEFAULT_LIMITS = Limits()


def limit_names() -> list[str]:
    """The names ``--limit NAME=VALUE`` accepts."""
    return [f.name for f in dataclasses.fields(Limits)]


def parse_limits(assignments: list[str], base: Limits = DEFAULT_LIMITS) -> Limits:
    """``["steps=1e7", "seconds=60"]`` → a ``Limits``; a ``ValueError`` names a bad one."""
    kinds = {f.name: f.type for f in dataclasses.fields(Limits)}
    changes: dict[str, Any] = {}   # each value checked against its field's kind below
    for item in assignments:
        name, sep, value = item.partition("=")
        name = name.strip().replace("-", "_")
        if not sep or name not in kinds:
            raise ValueError(f"--limit {item!r}: expected NAME=VALUE with NAME one of {', '.join(limit_names())}")
        try:
            number = float(value)
        except ValueError:
            raise ValueError(f"--limit {item!r}: {value.strip()!r} is not a number") from None
        if not number > 0 or number == float("inf"):
            raise ValueError(f"--limit {item!r}: expected a positive finite number")
        if kinds[name] in ("int", int):
            if number > 10**12:
                raise ValueError(f"--limit {item!r}: at most 1e12")
            changes[name] = int(number)
        else:
            changes[name] = number
    limits = dataclasses.replace(base, **changes)
    check_stack(limits)
    return limits


# C stack one level takes at most, measured with a margin: a plan-language call through mapcar took ~850
# bytes, a nested list form ~480 (Python 3.11, x86-64); past what the stack holds Python crashes (SIGSEGV)
STACK_BYTES_PER_CALL = 1400
STACK_BYTES_PER_NESTING = 900
STACK_RESERVE = 512 * 1024        # what the process needs besides the evaluation
UNLIMITED_STACK = 256 * 2**20     # counted for ``ulimit -s unlimited``


def stack_bytes() -> int:
    """The main thread's C stack (``ulimit -s``), in bytes."""
    soft, _ = resource.getrlimit(resource.RLIMIT_STACK)
    return UNLIMITED_STACK if soft == resource.RLIM_INFINITY or soft <= 0 else soft


def max_depth(nesting: int, stack: int | None = None) -> int:
    """The most nested calls this process's stack holds beside forms nested ``nesting`` deep."""
    budget = (stack if stack is not None else stack_bytes()) - STACK_RESERVE - nesting * STACK_BYTES_PER_NESTING
    return max(0, budget // STACK_BYTES_PER_CALL)


def check_stack(limits: Limits, stack: int | None = None) -> None:
    """A ``ValueError`` naming the limit and its maximum when ``depth`` and ``nesting`` together ask for more
    stack than the process has: raised that far they would crash the interpreter, not stop it."""
    stack = stack if stack is not None else stack_bytes()
    nesting_max = (stack - STACK_RESERVE - 100 * STACK_BYTES_PER_CALL) // STACK_BYTES_PER_NESTING
    if limits.nesting > nesting_max:
        raise ValueError(f"--limit nesting={limits.nesting}: this process's stack ({stack // 1024} KiB, ulimit -s) "
                         f"holds at most nesting={nesting_max}; raise the stack with ulimit -s or lower the limit")
    deepest = max_depth(limits.nesting, stack)
    if limits.depth > deepest:
        raise ValueError(f"--limit depth={limits.depth}: this process's stack ({stack // 1024} KiB, ulimit -s) "
                         f"holds at most depth={deepest} (with nesting={limits.nesting}); raise the stack with "
                         f"ulimit -s or lower the limit")


class deep_stack:
    """Let Python recurse ``frames`` deep inside the block (reading, printing, JSON of data as deep as
    the limits allow), restoring the previous bound afterwards. A class, not a generator: it wraps
    every printed value, so entering it must cost next to nothing."""

    __slots__ = ("frames", "old")

    def __init__(self, frames: int = 20_000) -> None:
        self.frames = frames
        self.old = 0

    def __enter__(self) -> None:
        self.old = sys.getrecursionlimit()
        if self.old < self.frames:
            sys.setrecursionlimit(self.frames)

    def __exit__(self, *exc: object) -> None:
        if self.old < self.frames:
            sys.setrecursionlimit(self.old)


def address_space() -> int:
    """The bytes of address space this process takes now (Linux; 0 where it cannot be read)."""
    try:
        with open("/proc/self/statm") as handle:
            return int(handle.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):
        return 0


@contextmanager
def bounded_memory(limit: int) -> Iterator[None]:
    """Inside the block the process may take at most ``limit`` bytes of address space more than it has
    now (``RLIMIT_AS``): past it an allocation fails with ``MemoryError``, which the evaluator signals
    as the failure ``memory-exhausted``, instead of the machine swapping. The bound before is restored
    after (a tighter one already there is kept)."""
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    want = address_space() + limit
    if hard != resource.RLIM_INFINITY:
        want = min(want, hard)
    if soft != resource.RLIM_INFINITY and soft <= want:
        yield
        return
    resource.setrlimit(resource.RLIMIT_AS, (want, hard))
    try:
        yield
    finally:
        resource.setrlimit(resource.RLIMIT_AS, (soft, hard))


@contextmanager
def unbounded_memory() -> Iterator[None]:
    """Inside the block the address-space bound is lifted as far as it may be (for starting services
    such as Ray's, which map large shared memory and would inherit the bound)."""
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    if soft == hard:
        yield
        return
    resource.setrlimit(resource.RLIMIT_AS, (hard, hard))
    try:
        yield
    finally:
        resource.setrlimit(resource.RLIMIT_AS, (soft, hard))
