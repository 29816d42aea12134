"""PyBullet, quietly: its C library prints a build banner (at import and at each connect) into the
output of every command. ``connect()`` opens a DIRECT client with the banner silenced."""

import contextlib
import io
import os
import sys


@contextlib.contextmanager
def _silenced_stdout():
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        yield
        try:  # anything left in C's buffers goes nowhere too
            import ctypes  # noqa: PLC0415 - only where a C library buffered output

            ctypes.CDLL(None).fflush(None)
        except (OSError, AttributeError):
            pass
    finally:
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        os.close(devnull)
        for fd in saved:
            os.close(fd)


with _silenced_stdout():
    import pybullet as pb
    import pybullet_data


def connect(gui: bool = False) -> int:
    """A new DIRECT (windowless) physics client, or (``gui``) one with the PyBullet window, whose threads
    keep printing from C: their output goes to stderr, so that stdout stays the command's."""
    if gui:
        _c_output_to_stderr()
    with _silenced_stdout():
        if gui:
            return pb.connect(pb.GUI, options="--width=1024 --height=768")
        return pb.connect(pb.DIRECT)


def _c_output_to_stderr() -> None:
    """Point file descriptor 1 at stderr and give Python's ``sys.stdout`` a descriptor of its own."""
    try:
        if sys.stdout.fileno() != 1:
            return
    except (AttributeError, OSError, ValueError):
        return   # stdout is captured (tests): nothing to protect
    sys.stdout.flush()
    own = os.dup(1)
    os.dup2(2, 1)
    sys.stdout = io.TextIOWrapper(io.FileIO(own, "w"), encoding=sys.stdout.encoding, line_buffering=True)


__all__ = ["connect", "pb", "pybullet_data"]
