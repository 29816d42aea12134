"""The bounds every input runs under: evaluation steps and time per run, call depth, read nesting,
data sizes, file sizes, semspec size, readings per sentence, YAML expansion, scene objects.

A ``Limits`` value is passed down explicitly (the CLI builds one from ``--limit NAME=VALUE``); each
bound, when hit, gives a named failure (``resource-exhausted``, ``stack-exhausted``) or a located
error instead of a hang, a crash or a Python traceback. The defaults stop any runaway input within
30 s on a 2-core machine and are far above what the shipped examples need.
"""

from __future__ import annotations

import dataclasses
import sys
from dataclasses import dataclass
from typing import Any

INTEGER_DIGITS = 4300        # the longest integer a program may build or read (Python's printing limit)
INTEGER_BITS = 14_000        # ... as bits (a little under 4300 digits)
LIST_LENGTH = 1_000_000      # the longest list (or string) one builtin may build
OUTPUT_CHARS = 10_000_000    # what one evaluation may print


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
    return dataclasses.replace(base, **changes)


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
