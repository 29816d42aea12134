"""Base poses for ``go-to``, resolved as CRAM's location costmaps resolve them: constraints, costs, best first.

A ``(a location (near T1 T2 ...))`` designator for the base combines
- hard constraints (validators): the base fits (inside the room, off the furniture, touching nothing);
  the arm reaches the first target from there; an object target is visible from there (perception
  follows ``go-to`` in the plans);
- a soft constraint: as many of the other targets as possible are reachable too (it ranks first);
- costs: ``drive-weight`` x the length of the furniture-aware path from where the robot stands, plus
  ``target-weight`` x the mean distance to the targets it serves.

``(a location (near TABLE) (part P))`` stands the base by that part of the table's top (``regions``):
the nearest point of the top to the base lies in the part, and the arm reaches the part from there.

Candidates are proposed as CRAM proposes them, uniformly around the first target (a direction, then a
distance beyond the furniture, within arm's reach); ``base-candidates`` valid ones are ranked and given
best first, so the choice among valid poses is never "the first sample". Where the robot already stands
is a candidate that drives nothing: a ``go-to`` it already satisfies does not move. CRAM stops a
generator after 30 consecutive rejections; so does this one (``max_rejections``).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from semplan.lisp.errors import failure
from semplan.lisp.types import Designator
from semplan.plan.manner import Manner
from semplan.world.spatial.locations import (
    exit_distance,
    kind_of,
    part_boxes,
    person_named,
    room_named,
    support_body,
    target_point,
    xyz,
)
from semplan.world.spatial.parts import part_of
from semplan.world.spatial.regions import stands_by
from semplan.world.spatial.samples import Sample, fixed

if TYPE_CHECKING:
    from semplan.world.spatial.resolution import Resolution


@dataclass(frozen=True)
class BaseCosts:
    """The parameters of base-pose resolution (the manner's ``base-candidates``, ``drive-weight`` and
    ``target-weight``)."""

    candidates: int = Manner.base_candidates        # valid poses ranked per resolution
    drive_weight: float = Manner.drive_weight       # cost per metre the base drives to the pose
    target_weight: float = Manner.target_weight     # cost per metre between the pose and the targets

    @classmethod
    def of(cls, manner: Manner) -> BaseCosts:
        return cls(manner.base_candidates, manner.drive_weight, manner.target_weight)

    @classmethod
    def read(cls, dynamic: Mapping[Any, Any]) -> BaseCosts:
        """The costs a program's dynamic bindings give (``Manner.read``: a bad value is a ``type-error``)."""
        return cls.of(Manner.read(dynamic))


@dataclass(frozen=True)
class Target:
    """A point the arm must reach from the base pose, and the body to see there (object targets)."""

    point: tuple[float, float, float]
    body: Any = None


def targets_of(res: Resolution, value: Any) -> list[Target]:
    """The targets of ``(near VALUE)``: one, or each element of a list, in order."""
    items = value if type(value) is tuple else (value,)
    if not items:
        raise failure("designator-error", value, message="go-to: near an empty list")
    out = []
    for item in items:
        (tx, ty, tz), _ = target_point(res, item, "go-to")
        if person_named(res, item) is not None:   # the arm reaches the hand-over point
            out.append(Target((tx, ty, tz)))
        elif type(item) is Designator and item.kind.name == "object":
            # the arm reaches for a grasp at the object's top
            out.append(Target((tx, ty, tz - 0.01), res.resolve_object(item)))
        else:
            out.append(Target((tx, ty, tz + 0.1)))  # a place: the hand goes just above it
    return out


def _reach_point(t: Target, x: float, y: float) -> tuple[float, float, float]:
    """A place is validated 3 cm beyond its centre (what is put there sticks out by that much)."""
    if t.body is not None:
        return t.point
    tx, ty, tz = t.point
    d = math.hypot(tx - x, ty - y) or 1.0
    return (tx + 0.03 * (tx - x) / d, ty + 0.03 * (ty - y) / d, tz)


@dataclass
class Candidate:
    """A valid base pose with what it serves and costs."""

    sample: Sample
    served: int
    cost: float
    order: int

    def key(self) -> tuple[int, float, int]:
        return (-self.served, self.cost, self.order)


def base_ok(res: Resolution) -> Callable[[Sample], bool]:
    """The base fits at a sample: inside the room, off the furniture, touching nothing."""
    world = res.world
    robot = world.robot
    r = min(world.scene.robot.footprint) / 2
    room = world.room
    under = [o.grown(r + 0.02) for o in world.obstacles]

    def ok(s: Sample) -> bool:
        x, y, _, yaw = s
        if not (room.x0 + r <= x <= room.x1 - r and room.y0 + r <= y <= room.y1 - r):
            return False
        if any(o.contains((x, y)) for o in under):
            return False  # furniture footprints (a base cannot drive under a table top)
        return robot.base_collides_at((x, y, yaw), res.carrying.carried_ids()) is None
    return ok


def base_generator(res: Resolution, desig: Designator, costs: BaseCosts) -> Iterator[Sample]:
    """Base poses (x, y, 0, yaw) for ``go-to``, best first."""
    kind, value = kind_of(desig, "go-to")
    fits = base_ok(res)
    if kind in ("name", "pose"):
        if kind == "name":
            loc = res.named_location(value, "go-to")
            sample = (loc.pose[0], loc.pose[1], 0.0, loc.yaw)
        else:
            x, y, _ = xyz(value, "go-to")
            sample = (x, y, 0.0, 0.0)
        return fixed(sample, fits)
    if kind == "on":
        raise failure("designator-error", desig, message="go-to: the base cannot stand on something; use near")
    if kind == "in":
        return _in_room(res, room_named(res, value, "go-to"), costs, fits)
    part = part_of(desig)
    if part is not None:
        return _by_part(res, desig, value, part, costs, fits)
    return _ranked(res, targets_of(res, value), costs, fits)


def _in_room(res: Resolution, room: Any, costs: BaseCosts, fits: Callable[[Sample], bool]) -> Iterator[Sample]:
    """Base poses in a room (``(a location (in kitchen))``): uniform over its floor, where the base fits,
    ranked by the distance driven from where the robot stands (where it stands, if in the room)."""
    world, rng, robot = res.world, res.state.rng, res.world.robot
    margin = min(world.scene.robot.footprint) / 2 + 0.05
    x0, x1, y0, y1 = room.x[0] + margin, room.x[1] - margin, room.y[0] + margin, room.y[1] - margin
    here = robot.pose
    current = (here[0], here[1], 0.0, here[2])
    if room.contains(here[0], here[1]) and fits(current):
        yield current
    drive_to = world.drive.distances(robot.pose[:2])
    (cx, cy) = ((room.x[0] + room.x[1]) / 2, (room.y[0] + room.y[1]) / 2)
    rejected, order = 0, 0
    while rejected < res.max_rejections:
        batch: list[Candidate] = []
        while len(batch) < costs.candidates and rejected < res.max_rejections:
            x, y = rng.uniform(x0, x1), rng.uniform(y0, y1)
            s = (x, y, 0.0, math.atan2(cy - y, cx - x))   # facing into the room
            drive = drive_to((x, y)) if x0 <= x1 and y0 <= y1 and fits(s) else None
            if drive is None:
                rejected += 1
                continue
            rejected = 0
            order += 1
            batch.append(Candidate(s, 0, costs.drive_weight * drive, order))
        batch.sort(key=Candidate.key)
        yield from (c.sample for c in batch)


def _by_part(res: Resolution, desig: Designator, value: Any, part: str, costs: BaseCosts,
             fits: Callable[[Sample], bool]) -> Iterator[Sample]:
    """Base poses by a part of a furniture ("go to the end of the table"): the arm reaches the middle of
    one of the part's boxes, and the nearest point of the top to the base lies in that part."""
    if type(value) is tuple:
        raise failure("designator-error", desig, message="go-to: a part of one thing, not of several")
    body = support_body(res, value)
    top, boxes = part_boxes(res, body, part)
    firsts = [Target((*top.world(*b.centre), top.z + 0.1)) for b in boxes]
    robot = res.world.robot

    def reaches(s: Sample) -> bool:   # some point of the part, 5 cm in from its side nearest the base
        u, v = top.local(s[0], s[1])
        for b in boxes:
            inset_u, inset_v = min(0.05, (b.u1 - b.u0) / 2), min(0.05, (b.v1 - b.v0) / 2)
            point = top.world(min(max(u, b.u0 + inset_u), b.u1 - inset_u), min(max(v, b.v0 + inset_v), b.v1 - inset_v))
            if robot.reachable_from((s[0], s[1], s[3]), (*point, top.z + 0.1)):
                return True
        return False

    def by(s: Sample) -> bool:
        return fits(s) and stands_by(top, boxes, s[0], s[1])
    return _ranked(res, firsts[:1], costs, by, alternatives=firsts, reaches=reaches)


def _ranked(res: Resolution, targets: list[Target], costs: BaseCosts,
            fits: Callable[[Sample], bool], alternatives: list[Target] | None = None,
            reaches: Callable[[Sample], bool] | None = None) -> Iterator[Sample]:
    """Valid base poses, best first; ``alternatives``: first targets any of which will do (a part of
    a table with two ends), one drawn per proposal; ``reaches``: whether the arm reaches what it must
    from a pose (default: the first target)."""
    world, rng, robot = res.world, res.state.rng, res.world.robot
    first, rest = targets[0], targets[1:]
    firsts = alternatives or [first]
    clearance = min(world.scene.robot.footprint) / 2 + 0.03
    # the furniture each target is over (a ray from it leaves no other): the base stands beyond it
    overs = [[r for r in (o.grown(clearance) for o in world.obstacles) if r.contains(f.point[:2], eps=0.0)]
             for f in firsts]
    start = robot.pose[:2]
    near, far = robot.mount + 0.3, robot.mount + 0.8

    def propose() -> Sample:
        # uniform around the first target: a direction, then a distance beyond the furniture along it
        k = rng.randrange(len(firsts)) if len(firsts) > 1 else 0
        tx, ty, _ = firsts[k].point
        over = overs[k]
        theta = rng.uniform(0.0, 2 * math.pi)
        dx, dy = math.cos(theta), math.sin(theta)
        clear = 0.0
        for rect in over:
            clear = max(clear, exit_distance(rect, tx, ty, dx, dy))
        lo, hi = max(clear, near), far
        radius = rng.uniform(lo, hi) if lo < hi else hi + 1.0  # beyond reach: the validator rejects it
        x, y = tx + radius * dx, ty + radius * dy
        return (x, y, 0.0, math.atan2(ty - y, tx - x))

    def serves(s: Sample, t: Target) -> bool:
        return robot.reachable_from((s[0], s[1], s[3]), _reach_point(t, s[0], s[1]))

    def serves_first(s: Sample) -> bool:
        return reaches(s) if reaches is not None else serves(s, first)

    def valid(s: Sample) -> bool:
        if not serves_first(s) or not fits(s):   # the reachability map first: it is the cheaper test
            return False
        return first.body is None or res.visible_from((s[0], s[1], s[3]), first.body)

    def candidate(s: Sample, drive: float, order: int) -> Candidate:
        head = first if alternatives is None else min(firsts, key=lambda f: math.dist(s[:2], f.point[:2]))
        served = [head] + [t for t in rest if serves(s, t)]
        near = sum(math.dist(s[:2], t.point[:2]) for t in served) / len(served)
        return Candidate(s, len(served) - 1, costs.drive_weight * drive + costs.target_weight * near, order)

    here = robot.pose
    current = (here[0], here[1], 0.0, here[2])
    batch: list[Candidate] = []
    if serves_first(current) and (first.body is None or res.visible_from(here, first.body)) \
            and (alternatives is None or fits(current)):
        stay = candidate(current, 0.0, -1)
        if stay.served == len(rest):
            yield current  # nothing serves more targets, and nothing drives less
        else:
            batch.append(stay)  # it competes with the samples: one may serve more
    rejected, order = 0, 0
    drive_to = res.world.drive.distances(start)
    while rejected < res.max_rejections:
        sampled = 0
        while sampled < costs.candidates and rejected < res.max_rejections:
            s = propose()
            drive = drive_to(s[:2]) if valid(s) else None
            if drive is None:
                rejected += 1
                continue
            rejected = 0
            sampled += 1
            order += 1
            batch.append(candidate(s, drive, order))
        batch.sort(key=Candidate.key)
        yield from (c.sample for c in batch)
        batch = []
