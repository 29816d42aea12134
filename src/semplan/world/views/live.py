"""Watching a run in the PyBullet GUI: the base drives its path (teleports shown as short motions a
person can follow), objects glide to where they are put, the path is drawn, the camera stays on the
robot and the running task's name floats above it.

The view only sets poses the run sets anyway, ending on exactly the same values, and never steps the
physics: a run with the view gives the same trace and figures as one without.
"""

from __future__ import annotations

import math
import sys
import time
from typing import Any

from semplan.world.simulation.bullet import pb

BASE_SPEED = 0.5      # m/s: how fast the base is shown driving at --speed 1
TURN_SPEED = 1.5      # rad/s
GLIDE = 0.6           # s: how long an object takes to move into the gripper or onto its place
FPS = 30


COLORS = {"red": (0.85, 0.2, 0.2, 1), "green": (0.2, 0.7, 0.3, 1), "blue": (0.2, 0.4, 0.9, 1),
          "yellow": (0.95, 0.8, 0.2, 1), "white": (0.95, 0.95, 0.95, 1), "black": (0.1, 0.1, 0.1, 1)}


def color_objects(world: Any) -> None:
    """Give objects with a scene colour that colour in pictures (a world without visuals has none)."""
    if not world.visuals:
        return
    for body in world.bodies.values():
        rgba = COLORS.get(body.color or "")
        if rgba is not None:
            pb.changeVisualShape(body.id, -1, rgbaColor=rgba, **world.cid)


class LiveView:
    """The GUI following one run; ``speed`` 1.0 is real time, 2.0 twice as fast, 0 as fast as possible."""

    def __init__(self, world: Any, speed: float = 1.0) -> None:
        self.world = world
        self.speed = speed
        self.cid = world.cid
        self._text = -1
        self._task = ""
        pb.configureDebugVisualizer(pb.COV_ENABLE_GUI, 0, **self.cid)
        self.follow_camera()

    # -- what the run calls ------------------------------------------------------------------------
    def task(self, name: str) -> None:
        """Show the task now running above the robot."""
        self._task = name
        self._label()

    def drive(self, path: list[tuple[float, float]], start: tuple[float, float, float],
              end: tuple[float, float, float], move: Any) -> None:
        """Show the base driving ``path`` from ``start`` to ``end``; ``move(pose)`` puts it (and what it
        carries) at a pose. The caller puts it at ``end`` afterwards, as without the view."""
        points = [start[:2]] + [tuple(p) for p in path[1:]] if path else [start[:2], end[:2]]
        for a, b in zip(points, points[1:]):
            pb.addUserDebugLine((a[0], a[1], 0.02), (b[0], b[1], 0.02), (0.1, 0.35, 0.9), 3, **self.cid)
        yaw = start[2]
        for a, b in zip(points, points[1:]):
            heading = math.atan2(b[1] - a[1], b[0] - a[0])
            yaw = self._turn(a, yaw, heading, move)
            length = math.dist(a, b)
            frames = max(1, int(length / BASE_SPEED * FPS))
            for k in range(1, frames + 1):
                t = k / frames
                move((a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, yaw))
                self._frame()
        self._turn(end[:2], yaw, end[2], move)

    def glide(self, before: dict[int, tuple], after: dict[int, tuple]) -> None:
        """Show bodies moving from their ``before`` poses to their ``after`` poses; the caller then puts
        them where the run put them, with the same calls as without the view."""
        frames = max(1, int(GLIDE * FPS))
        for k in range(1, frames + 1):
            t = k / frames
            for bid, (p0, o0) in before.items():
                p1, o1 = after[bid]
                pos = tuple(a + (b - a) * t for a, b in zip(p0, p1))
                orn = pb.getQuaternionSlerp(o0, o1, t)
                pb.resetBasePositionAndOrientation(bid, pos, orn, **self.cid)
            self._frame()

    def hold(self, seconds: float) -> None:
        """Keep the window open (``seconds`` < 0: until Enter is pressed); says so on stderr."""
        self._label()
        sys.stderr.write("the run is over; the window stays open "
                         + ("until Enter is pressed\n" if seconds < 0 else f"for {seconds:g} s\n"))
        sys.stderr.flush()
        if seconds < 0:
            input("press Enter to close the window ")
            return
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            time.sleep(0.05)

    # -- drawing -----------------------------------------------------------------------------------
    def _turn(self, at: tuple, yaw: float, heading: float, move: Any) -> float:
        delta = (heading - yaw + math.pi) % (2 * math.pi) - math.pi
        frames = max(1, int(abs(delta) / TURN_SPEED * FPS))
        for k in range(1, frames + 1):
            move((at[0], at[1], yaw + delta * k / frames))
            self._frame()
        return yaw + delta

    def follow_camera(self) -> None:
        x, y, _ = self.world.robot.pose
        pb.resetDebugVisualizerCamera(4.0, 35.0, -45.0, (x, y, 0.4), **self.cid)

    def _label(self) -> None:
        x, y, _ = self.world.robot.pose
        kwargs: dict[str, Any] = {"textColorRGB": (0.1, 0.1, 0.1), "textSize": 1.6}
        if self._text >= 0:
            kwargs["replaceItemUniqueId"] = self._text
        self._text = pb.addUserDebugText(self._task, (x, y, 1.4), **kwargs, **self.cid)

    def _frame(self) -> None:
        self.follow_camera()
        self._label()
        if self.speed > 0:
            time.sleep(1.0 / FPS / self.speed)


__all__ = ["COLORS", "LiveView", "color_objects"]
