"""Whether the PyBullet window can open here: PyBullet ends the whole process when it cannot, so a
world asks first."""

from __future__ import annotations

import os
from pathlib import Path

from semplan.errors import SemplanError


class DisplayError(SemplanError, RuntimeError):
    """The GUI cannot open: no X display to draw on."""


def display_problem() -> str | None:
    """Why the GUI cannot open here (``None``: it can). PyBullet would end the whole process if it
    tried, so this is checked first."""
    display = os.environ.get("DISPLAY", "")
    if not display:
        return ("--gui needs a display, and DISPLAY is not set. Without a screen, run it under a virtual "
                "one: xvfb-run -a semplan run ... --gui")
    host, _, number = display.partition(":")
    if not host and number:
        n = number.split(".")[0]
        if n.isdigit() and not Path(f"/tmp/.X11-unix/X{n}").exists():
            return (f"--gui: no X server answers on DISPLAY={display} (/tmp/.X11-unix/X{n} is missing). "
                    f"Without a screen, run it under a virtual one: xvfb-run -a semplan run ... --gui")
    return None
