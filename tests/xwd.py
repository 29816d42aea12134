"""Reading an X window dump: the framebuffer file Xvfb keeps with ``-fbdir``, which is what a virtual
screen shows (the PyBullet window included), for screenshots of ``--gui`` runs without a real display.
"""

from __future__ import annotations

import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import matplotlib.image
import numpy as np


def read_xwd(path: str | Path) -> np.ndarray:
    """The image of a 24/32-bit TrueColor XWD file as an (height, width, 3) uint8 array."""
    data = Path(path).read_bytes()
    if len(data) < 100:
        raise ValueError(f"{path}: not an XWD file (too short)")
    fields = struct.unpack(">25I", data[:100])
    header_size, _, _, _, width, height = fields[:6]
    byte_order, bits_per_pixel, bytes_per_line = fields[7], fields[11], fields[12]
    red_mask, green_mask, blue_mask, ncolors = fields[14], fields[15], fields[16], fields[19]
    if bits_per_pixel != 32:
        raise ValueError(f"{path}: {bits_per_pixel} bits per pixel (only 32 is read)")
    start = header_size + 12 * ncolors
    raw = np.frombuffer(data, dtype="<u4" if byte_order == 0 else ">u4", count=height * bytes_per_line // 4,
                        offset=start).reshape(height, bytes_per_line // 4)[:, :width]
    out = np.empty((height, width, 3), dtype=np.uint8)
    for i, mask in enumerate((red_mask, green_mask, blue_mask)):
        shift = (mask & -mask).bit_length() - 1
        out[..., i] = (raw & mask) >> shift
    return out



def shoot_gui_run(argv: list[str], png: str | Path, settle: float = 1.5, timeout: float = 300.0,
                  size: tuple[int, int] = (1024, 768)) -> np.ndarray:
    """Run ``semplan ARGV --gui --hold ...`` on a virtual screen of its own (Xvfb) and save what the
    screen shows while the window is held open after the run to ``png``; returns the image.

    ``argv`` is the command after ``semplan`` (``["run", "--program", "p.lisp", "--speed", "0"]``).
    """
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        raise RuntimeError("Xvfb is not installed (Debian: apt-get install xvfb)")
    with tempfile.TemporaryDirectory() as fbdir:
        number = next(n for n in range(90, 200) if not Path(f"/tmp/.X11-unix/X{n}").exists()
                      and not Path(f"/tmp/.X{n}-lock").exists())
        server = subprocess.Popen([xvfb, f":{number}", "-screen", "0", f"{size[0]}x{size[1]}x24", "-fbdir", fbdir,
                                   "-nolisten", "tcp"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            deadline = time.monotonic() + 10
            while not Path(f"/tmp/.X11-unix/X{number}").exists():
                if time.monotonic() > deadline or server.poll() is not None:
                    raise RuntimeError("Xvfb did not start")
                time.sleep(0.05)
            env = {**os.environ, "DISPLAY": f":{number}"}
            hold = settle + 3.0
            run = subprocess.Popen([sys.executable, "-m", "semplan", *argv, "--gui", "--hold", str(hold)], env=env,
                                   stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            assert run.stderr is not None
            start = time.monotonic()
            said: list[str] = []
            for line in run.stderr:
                said.append(line)
                if "the window stays open" in line or time.monotonic() - start > timeout:
                    break
            time.sleep(settle)
            image = read_xwd(Path(fbdir) / "Xvfb_screen0")
            rest = run.communicate(timeout=timeout)[1] or ""
            if run.returncode != 0:
                raise RuntimeError(f"semplan {' '.join(argv)} --gui failed: {(''.join(said) + rest)[-1000:]}")
        finally:
            server.terminate()
            server.wait(timeout=10)
    matplotlib.image.imsave(str(png), image)
    return image


__all__ = ["read_xwd", "shoot_gui_run"]
