"""Rooms as the base drives them: walls on the rooms' borders with gaps at the doorways.

A wall is a thin floor rectangle; the drive map treats it as it treats furniture, so the shortest
path between two rooms goes through a doorway and its length is the distance driven. Borders on the
scene's outer ``room`` need no wall (the drive map keeps the base inside it).
"""

from __future__ import annotations

from semplan.world.scene import Doorway, Room, Scene
from semplan.world.spatial.navigation import Rect

WALL = 0.1     # m: a wall's thickness
_EPS = 1e-6


def _merge(spans: list[tuple[float, float]]) -> list[tuple[float, float]]:
    out: list[tuple[float, float]] = []
    for lo, hi in sorted(spans):
        if out and lo <= out[-1][1] + _EPS:
            out[-1] = (out[-1][0], max(out[-1][1], hi))
        else:
            out.append((lo, hi))
    return out


def _cut(spans: list[tuple[float, float]], gap: tuple[float, float]) -> list[tuple[float, float]]:
    out = []
    for lo, hi in spans:
        if gap[1] <= lo or gap[0] >= hi:
            out.append((lo, hi))
            continue
        if gap[0] > lo:
            out.append((lo, gap[0]))
        if gap[1] < hi:
            out.append((gap[1], hi))
    return [s for s in out if s[1] - s[0] > _EPS]


def wall_lines(rooms: list[Room], doorways: list[Doorway], outer: tuple[tuple[float, float], tuple[float, float]]
               ) -> list[tuple[str, float, float, float]]:
    """The walls as (axis, at, from, to): ``("x", 1.0, 0.0, 4.0)`` is a wall along x = 1.0 from y = 0
    to y = 4 (every room border not on ``outer``, less the doorways)."""
    lines: dict[tuple[str, float], list[tuple[float, float]]] = {}
    for r in rooms:
        for axis, at, span in (("x", r.x[0], r.y), ("x", r.x[1], r.y), ("y", r.y[0], r.x), ("y", r.y[1], r.x)):
            bounds = outer[0] if axis == "x" else outer[1]
            if abs(at - bounds[0]) < _EPS or abs(at - bounds[1]) < _EPS:
                continue
            lines.setdefault((axis, round(at, 6)), []).append(span)
    out: list[tuple[str, float, float, float]] = []
    for (axis, at), spans in sorted(lines.items()):
        merged = _merge(spans)
        for d in doorways:
            k = 0 if axis == "x" else 1
            if abs(d.at[k] - at) < _EPS:
                along = d.at[1 - k]
                merged = _cut(merged, (along - d.width / 2, along + d.width / 2))
        out.extend((axis, at, lo, hi) for lo, hi in merged)
    return out


def walls(scene: Scene) -> list[Rect]:
    """The walls of ``scene``'s rooms as floor rectangles ``WALL`` thick, centred on the borders."""
    out = []
    for axis, at, lo, hi in wall_lines(scene.rooms, scene.doorways, scene.room):
        if axis == "x":
            out.append(Rect(at - WALL / 2, lo, at + WALL / 2, hi))
        else:
            out.append(Rect(lo, at - WALL / 2, hi, at + WALL / 2))
    return out
