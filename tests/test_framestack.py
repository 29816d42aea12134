"""Room on the frame stack: a call whose depth goes up and down stays in one chunk of memory."""

import resource

from semplan.framestack import ROOM_SLOTS, with_room


def _down(n: int) -> int:
    return 0 if n == 0 else 1 + _down(n - 1)


def _up_and_down(times: int = 2000, depth: int = 400) -> int:
    """Go ``depth`` frames deep and back, ``times`` times (400 frames: over 30 KiB, more than a chunk)."""
    return sum(_down(depth) for _ in range(times))


def _faults(fn) -> int:
    before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
    fn()
    return resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before


def test_with_room_returns_what_the_call_returns_and_raises_what_it_raises():
    assert with_room(lambda: 42) == 42
    assert with_room(_up_and_down) == 2000 * 400
    try:
        with_room(lambda: 1 / 0)
    except ZeroDivisionError:
        pass
    else:
        raise AssertionError("the call's exception was lost")
    assert with_room.__code__.co_stacksize == ROOM_SLOTS


def test_a_call_going_up_and_down_maps_no_memory_with_room():
    """Without room, CPython maps and unmaps a chunk of frames each time the depth crosses a chunk's edge
    (a page fault or more each time); with room, the frames stay in the chunk mapped for the call."""
    _up_and_down(20)   # warm up: code and caches
    bare = min(_faults(_up_and_down) for _ in range(3))
    roomy = min(_faults(lambda: with_room(_up_and_down)) for _ in range(3))
    assert bare >= 1000          # the 2,000 trips down crossed a chunk's edge
    assert roomy < bare / 20
