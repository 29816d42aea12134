"""PyBullet, quietly: its C library prints a build banner (at import and at each connect) into the
output of every command. ``connect()`` opens a DIRECT client with the banner silenced."""

import contextlib
import os
import sys


@contextlib.contextmanager
def _silenced_stdout():  # noqa: ANN202
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        yield
        try:  # anything left in C's buffers goes nowhere too
            import ctypes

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


def connect() -> int:
    """A new DIRECT (windowless) physics client."""
    with _silenced_stdout():
        return pb.connect(pb.DIRECT)


__all__ = ["connect", "pb", "pybullet_data"]
