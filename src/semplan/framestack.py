"""Room on CPython's frame stack for a deep evaluation (a projected run), so that its depth going up and
down does not map and unmap memory at every turn.

CPython 3.11 keeps Python frames in chunks of 16 KiB and unmaps a chunk as soon as the stack shrinks
below it. A projected run's stack goes back and forth across a chunk's edge all the time: on this machine
that was ~300 mmap/munmap pairs and 300-480 page faults per run, 2.4-3.2 ms of system time in a 36-38 ms
run. ``with_room`` calls its function from a frame for which CPython maps one large chunk, and the rest
of that chunk holds the frames of the call: it is mapped once per call.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TypeVar

T = TypeVar("T")

# The calling frame's value-stack slots (8 bytes each; its bytecode uses two). CPython maps a chunk of the
# next power of two above (frame + 1,000 slots) * 8 bytes, here 256 KiB, and puts the frame at its start:
# ~135 KiB are left for the call's frames (a run's fit in less than 60 KiB).
ROOM_SLOTS = 15_500


def with_room(fn: Callable[[], T]) -> T:
    """``fn()``, called with room on the frame stack."""
    return fn()


# a larger value stack than the bytecode needs is harmless: the frame is only bigger
with_room.__code__ = with_room.__code__.replace(co_stacksize=ROOM_SLOTS)

__all__ = ["ROOM_SLOTS", "with_room"]
