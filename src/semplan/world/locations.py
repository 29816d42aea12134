"""Location designators, resolved as CRAM does: generators propose samples, validators reject them.

``(a location (on X))`` samples uniformly over X's top surface and rejects poses where the object would
collide with what is there; ``(a location (near X))`` samples around the first target (base poses for
``go-to``, surface positions for ``place``) and rejects those in collision, or (for the base) from which
the target is out of reach; ``(a location (name N))`` and ``(a location (pose (x y z)))`` are fixed.
After ``max_rejections`` consecutive rejected samples a generator is exhausted (``desig-not-resolved``).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from semplan.lisp.errors import failure
from semplan.lisp.printer import to_string
from semplan.lisp.types import Designator, Symbol

if TYPE_CHECKING:
    from semplan.world.projection import Projection

Sample = tuple[float, float, float, float]  # x, y, z, yaw


@dataclass
class Solutions:
    """The valid samples a generator produced so far (shared by a designator and its next-solutions)."""

    generator: Iterator[Sample]
    found: list[Sample] = field(default_factory=list)

    def get(self, index: int) -> Sample | None:
        while len(self.found) <= index:
            nxt = next(self.generator, None)
            if nxt is None:
                return None
            self.found.append(nxt)
        return self.found[index]


def sampler(propose: Callable[[], Sample | None], valid: Callable[[Sample], bool], limit: int) -> Iterator[Sample]:
    """Yield valid proposals; stop after ``limit`` consecutive rejections (or when ``propose`` gives None)."""
    rejected = 0
    while rejected < limit:
        s = propose()
        if s is None:
            return
        if valid(s):
            rejected = 0
            yield s
        else:
            rejected += 1


def fixed(sample: Sample, valid: Callable[[Sample], bool]) -> Iterator[Sample]:
    if valid(sample):
        yield sample


def kind_of(desig: Any, plan: str) -> tuple[str, Any]:
    """The single spatial relation of a location designator: ("on", X), ("near", X), ("name", N), ("pose", P)."""
    if type(desig) is not Designator or desig.kind.name != "location":
        raise failure("designator-error", desig, message=f"{plan}: expected a location designator, "
                                                          f"got {to_string(desig)}")
    relations = [p for p in desig.properties if p[0].name in ("on", "near", "name", "pose")]
    if len(relations) != 1:
        raise failure("designator-error", desig, message=f"{plan}: a location needs exactly one of on, near, "
                                                          f"name, pose: {to_string(desig)}")
    prop = relations[0]
    value = prop[1] if len(prop) == 2 else tuple(prop[1:])
    return prop[0].name, value


def target_point(proj: Projection, target: Any, plan: str) -> tuple[tuple[float, float, float], str | None]:
    """Where a near/on target is (x, y, z) and the furniture or object it stands on."""
    if type(target) is tuple:
        if not target:
            raise failure("designator-error", target, message=f"{plan}: near an empty list")
        return target_point(proj, target[0], plan)
    if type(target) is Designator and target.kind.name == "object":
        body = proj.resolve_object(target)
        (x, y, z), _ = proj.world.pose(body.id)
        return (x, y, proj.world.top(body.id)), body.support if body.movable else body.name
    if type(target) is Designator and target.kind.name == "location":
        kind, value = kind_of(target, plan)
        if kind == "name":
            loc = proj.named_location(value, plan)
            return loc.pose, loc.support
        if kind == "pose":
            xyz = _xyz(value, plan)
            return xyz, None
        if kind == "on":
            return target_point(proj, value, plan)
        raise failure("designator-error", target, message=f"{plan}: near a near-location is not supported")
    if isinstance(target, Symbol):
        if target.name in proj.world.bodies:
            body = proj.world.bodies[target.name]
            (x, y, _), _ = proj.world.pose(body.id)
            return (x, y, proj.world.top(body.id)), body.support if body.movable else body.name
        if target.name in proj.world.locations:
            loc = proj.world.locations[target.name]
            return loc.pose, loc.support
    raise failure("designator-error", target, message=f"{plan}: cannot locate {to_string(target)}")


def _xyz(value: Any, plan: str) -> tuple[float, float, float]:
    if type(value) is tuple and len(value) in (2, 3) and all(type(v) in (int, float) for v in value):
        return (float(value[0]), float(value[1]), float(value[2]) if len(value) == 3 else 0.0)
    raise failure("designator-error", value, message=f"{plan}: a pose is (x y z), got {to_string(value)}")


def base_generator(proj: Projection, desig: Designator) -> Iterator[Sample]:
    """Base poses (x, y, 0, yaw) for ``go-to``."""
    kind, value = kind_of(desig, "go-to")
    world, rng, limit = proj.world, proj.state.rng, proj.max_rejections
    robot = world.robot

    def base_ok(s: Sample) -> bool:
        x, y, _, yaw = s
        r = min(world.scene.robot.footprint) / 2
        if not (world.room.x0 + r <= x <= world.room.x1 - r and world.room.y0 + r <= y <= world.room.y1 - r):
            return False
        if any(o.grown(r + 0.02).contains((x, y)) for o in world.obstacles):
            return False  # furniture footprints (a base cannot drive under a table top)
        saved = robot.pose
        robot.teleport((x, y, yaw))
        hit = robot.base_collides(proj.carried_ids())
        robot.teleport(saved)
        return hit is None

    if kind in ("name", "pose"):
        if kind == "name":
            loc = proj.named_location(value, "go-to")
            sample = (loc.pose[0], loc.pose[1], 0.0, loc.yaw)
        else:
            x, y, z = _xyz(value, "go-to")
            sample = (x, y, 0.0, 0.0)
        return fixed(sample, base_ok)
    if kind == "on":
        raise failure("designator-error", desig, message="go-to: the base cannot stand on something; use near")
    (tx, ty, tz), _ = target_point(proj, value, "go-to")
    # the arm must reach both a grasp at the target's top and a place just above it
    heights = (tz - 0.01, tz + 0.12)

    def propose() -> Sample:
        theta = rng.uniform(0.0, 2 * math.pi)
        radius = rng.uniform(0.35, 0.95)
        x, y = tx + radius * math.cos(theta), ty + radius * math.sin(theta)
        return (x, y, 0.0, math.atan2(ty - y, tx - x))

    def valid(s: Sample) -> bool:
        return base_ok(s) and all(robot.reachable_from((s[0], s[1], s[3]), (tx, ty, z)) for z in heights)

    return sampler(propose, valid, limit)


def placement_generator(proj: Projection, desig: Designator, obj: Any) -> Iterator[Sample]:
    """Object poses (x, y, z, yaw) for placing the body ``obj`` at ``desig``."""
    kind, value = kind_of(desig, "place")
    world, rng, limit = proj.world, proj.state.rng, proj.max_rejections
    yaw = proj.object_yaw(obj)
    if kind == "name":
        loc = proj.named_location(value, "place")
        support = world.bodies[loc.support].id if loc.support else None
        return fixed((loc.pose[0], loc.pose[1], loc.pose[2], yaw), lambda s: proj.placement_free(obj, s, support))
    if kind == "pose":
        x, y, z = _xyz(value, "place")
        return fixed((x, y, z, yaw), lambda s: proj.placement_free(obj, s, None))
    if kind == "on":
        support_body = _support_body(proj, value)
        lo, hi = world.aabb(support_body.id)

        def propose_on() -> Sample:
            return on_surface(world, support_body.id, rng.uniform(lo[0], hi[0]), rng.uniform(lo[1], hi[1]), yaw)

        return sampler(propose_on, lambda s: proj.placement_free(obj, s, support_body.id), limit)
    (tx, ty, _), support_name = target_point(proj, value, "place")
    if support_name is None or support_name not in world.bodies:
        raise failure("designator-error", desig, message="place: near a target that stands on nothing")
    support = world.bodies[support_name].id
    others = value if type(value) is tuple else (value,)
    reserved = proj.reserved_places(support_name, others)

    def propose_near() -> Sample:
        theta = rng.uniform(0.0, 2 * math.pi)
        radius = rng.uniform(0.1, 0.45)
        return on_surface(world, support, tx + radius * math.cos(theta), ty + radius * math.sin(theta), yaw)

    def valid_near(s: Sample) -> bool:
        r = world.radius(obj.id) / 2 + 0.06
        if any(math.dist((s[0], s[1]), p) < r for p in reserved):
            return False
        return proj.placement_free(obj, s, support)

    return sampler(propose_near, valid_near, limit)


def on_surface(world: Any, support: int, x: float, y: float, yaw: float) -> Sample:
    """A sample at (x, y) on ``support``'s surface (z is NaN when (x, y) is off it: the validators reject it)."""
    z = world.surface_z(support, x, y)
    return (x, y, math.nan if z is None else z, yaw)


def _support_body(proj: Projection, value: Any) -> Any:
    if type(value) is Designator and value.kind.name == "object":
        return proj.resolve_object(value)
    if isinstance(value, Symbol) and value.name in proj.world.bodies:
        return proj.world.bodies[value.name]
    raise failure("designator-error", value, message=f"place: on what? {to_string(value)}")
