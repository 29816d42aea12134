"""Parts of a furniture's top as location regions: "the end of the table", "the middle of the table",
"the left side of the table". A part is a set of rectangles in the furniture's own frame (it may stand
at any yaw), measured from its top surface; placing samples within them, a base stands by them, and
the instruction's goal checks that a thing ended in them.

The parts: ``end`` (either short end: a thing put "on the end" may stand at either, and the robot
drives to the one nearer it), ``side`` (either long side), ``middle`` (the central third of
the length, half the width), ``corner`` (any of the four), ``edge`` (the border: ends and sides),
``near-end`` / ``far-end`` and ``near-side`` / ``far-side`` (the end or side nearer or farther from
where the robot starts), and ``left`` / ``right``: the end or side whose outward direction is most to
the left (right) as the robot sees the table from where it starts (looking at the table's centre).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from semplan.world.simulation.bullet import pb
from semplan.world.spatial.parts import PARTS

DEPTH = 0.3        # m: how far an end or side reaches in from its edge (at most 40% of the length, half the width)
STEP = 0.01        # m between the rays that measure a top


@dataclass(frozen=True)
class Box2:
    """A rectangle in a top's own frame: ``u`` along its long axis, ``v`` across it (metres from its centre)."""

    u0: float
    v0: float
    u1: float
    v1: float

    def contains(self, u: float, v: float, eps: float = 1e-6) -> bool:
        return self.u0 - eps <= u <= self.u1 + eps and self.v0 - eps <= v <= self.v1 + eps

    @property
    def centre(self) -> tuple[float, float]:
        return ((self.u0 + self.u1) / 2, (self.v0 + self.v1) / 2)

    @property
    def area(self) -> float:
        return max(self.u1 - self.u0, 0.0) * max(self.v1 - self.v0, 0.0)


@dataclass(frozen=True)
class Top:
    """A furniture's top surface in its own frame: its centre, the yaw of its long axis, its half
    length and half width, and its height."""

    x: float
    y: float
    yaw: float
    half_u: float
    half_v: float
    z: float

    def local(self, x: float, y: float) -> tuple[float, float]:
        """World (x, y) in the top's frame (u, v)."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        dx, dy = x - self.x, y - self.y
        return (c * dx + s * dy, -s * dx + c * dy)

    def world(self, u: float, v: float) -> tuple[float, float]:
        """The top's (u, v) in the world (x, y)."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return (self.x + c * u - s * v, self.y + s * u + c * v)

    def direction(self, u: float, v: float) -> tuple[float, float]:
        """A direction in the top's frame as a world direction."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return (c * u - s * v, s * u + c * v)

    @property
    def whole(self) -> Box2:
        return Box2(-self.half_u, -self.half_v, self.half_u, self.half_v)


def top_of(world: Any, body: Any) -> Top:
    """The top of ``body`` measured in its own frame: rays straight down along its own axes from the
    centre of its box find where its top surface ends (any model, at any yaw)."""
    lo, hi = world.aabb(body.id)
    cx, cy = (lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2
    _, orn = world.pose(body.id)
    yaw = pb.getEulerFromQuaternion(orn)[2]
    reach = math.hypot(hi[0] - lo[0], hi[1] - lo[1]) / 2 + STEP
    n = int(reach / STEP) + 1
    top = hi[2]
    extents = []
    def last_hit(dx: float, dy: float, first: float, step: float, count: int) -> float:
        """How far along (dx, dy) from the centre the top goes, in ``count`` rays ``step`` apart from ``first``."""
        starts = [(cx + (first + k * step) * dx, cy + (first + k * step) * dy, top + 0.05) for k in range(count)]
        hits = pb.rayTestBatch(starts, [(x, y, top - 0.6) for x, y, _ in starts], **world.cid)
        k = 0
        while k < count and hits[k][0] == body.id:
            k += 1
        return first + max(k - 1, 0) * step

    for angle in (0.0, math.pi, math.pi / 2, -math.pi / 2):
        dx, dy = math.cos(yaw + angle), math.sin(yaw + angle)
        coarse = last_hit(dx, dy, 0.0, STEP, n)
        extents.append(last_hit(dx, dy, coarse, STEP / 10, 11))   # to the millimetre
    plus_u, minus_u, plus_v, minus_v = extents
    c, s = math.cos(yaw), math.sin(yaw)
    du, dv = (plus_u - minus_u) / 2, (plus_v - minus_v) / 2   # the top's own centre
    x, y = cx + c * du - s * dv, cy + s * du + c * dv
    half_u, half_v = (plus_u + minus_u) / 2, (plus_v + minus_v) / 2
    surface = world.surface_z(body.id, x, y)
    z = top if surface is None else surface
    if half_v > half_u:   # its long axis runs along its own y
        return Top(x, y, yaw + math.pi / 2, half_v, half_u, z)
    return Top(x, y, yaw, half_u, half_v, z)


def _ends(top: Top) -> tuple[Box2, Box2]:
    length, width = top.half_u, top.half_v
    d = min(DEPTH, 0.4 * length)
    return (Box2(length - d, -width, length, width), Box2(-length, -width, -length + d, width))


def _sides(top: Top) -> tuple[Box2, Box2]:
    length, width = top.half_u, top.half_v
    d = min(DEPTH, 0.5 * width)
    return (Box2(-length, width - d, length, width), Box2(-length, -width, length, -width + d))


def regions(top: Top, part: str, viewer: tuple[float, float, float]) -> tuple[Box2, ...]:
    """The rectangles (in ``top``'s frame) that ``part`` means, seen by a robot standing at ``viewer``
    (x, y, yaw) where that matters (near, far, left, right)."""
    ends, sides = _ends(top), _sides(top)
    if part == "end":
        return ends
    if part == "side":
        return sides
    if part == "middle":
        return (Box2(-top.half_u / 3, -top.half_v / 2, top.half_u / 3, top.half_v / 2),)
    if part == "corner":
        e, s = ends, sides
        return tuple(Box2(max(a.u0, b.u0), max(a.v0, b.v0), min(a.u1, b.u1), min(a.v1, b.v1)) for a in e for b in s)
    if part == "edge":
        return ends + sides
    vx, vy, vyaw = viewer
    if part in ("near-end", "far-end", "near-side", "far-side"):
        pair = ends if part.endswith("end") else sides
        distance = [math.dist((vx, vy), top.world(*b.centre)) for b in pair]
        nearer = 0 if distance[0] <= distance[1] else 1
        return (pair[nearer if part.startswith("near") else 1 - nearer],)
    if part in ("left", "right"):
        sx, sy = top.x - vx, top.y - vy
        norm = math.hypot(sx, sy)
        sight = (sx / norm, sy / norm) if norm > 1e-6 else (math.cos(vyaw), math.sin(vyaw))
        want = (-sight[1], sight[0]) if part == "left" else (sight[1], -sight[0])
        strips = (*ends, *sides)
        normals = ((1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0))
        scores = [sum(a * b for a, b in zip(top.direction(*n), want)) for n in normals]
        return (strips[max(range(4), key=lambda i: (scores[i], -i))],)
    raise ValueError(f"unknown part {part!r} (known: {', '.join(PARTS)})")


def within(boxes: tuple[Box2, ...], margin: float, top: Top) -> tuple[Box2, ...]:
    """The boxes shrunk to keep a thing ``margin`` from the top's outer edges (its footprint stays on it)."""
    out = []
    for b in boxes:
        shrunk = Box2(max(b.u0, -top.half_u + margin), max(b.v0, -top.half_v + margin),
                      min(b.u1, top.half_u - margin), min(b.v1, top.half_v - margin))
        if shrunk.u0 <= shrunk.u1 and shrunk.v0 <= shrunk.v1:
            out.append(shrunk)
    return tuple(out)


def inside(top: Top, boxes: tuple[Box2, ...], x: float, y: float, eps: float = 0.01) -> bool:
    """Whether world (x, y) lies in one of the boxes."""
    u, v = top.local(x, y)
    return any(b.contains(u, v, eps) for b in boxes)


def stands_by(top: Top, boxes: tuple[Box2, ...], x: float, y: float) -> bool:
    """Whether a base at world (x, y) stands by the part: the nearest point of the top lies in one of
    the boxes; for a box inside the top (the middle), it lies straight across from the box (facing it
    from the middle of an edge)."""
    u, v = top.local(x, y)
    qu, qv = min(max(u, -top.half_u), top.half_u), min(max(v, -top.half_v), top.half_v)
    for b in boxes:
        edge = b.u0 <= -top.half_u + 1e-6 or b.u1 >= top.half_u - 1e-6 or \
            b.v0 <= -top.half_v + 1e-6 or b.v1 >= top.half_v - 1e-6
        if b.contains(qu, qv, 1e-6) if edge else (b.u0 <= qu <= b.u1 or b.v0 <= qv <= b.v1):
            return True
    return False


__all__ = ["Box2", "Top", "inside", "regions", "stands_by", "top_of", "within"]
