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
        x, y, z = proj.world.grasp_point(body.id)
        return (x, y, z + 0.01), body.support if body.movable else body.name
    if type(target) is Designator and target.kind.name == "location":
        resolved = proj.resolved(target)
        if resolved is not None:  # near a location already resolved: near where it resolved to
            return resolved
        kind, value = kind_of(target, plan)
        if kind == "name":
            loc = proj.named_location(value, plan)
            return loc.pose, loc.support
        if kind == "pose":
            xyz = _xyz(value, plan)
            return xyz, None
        return target_point(proj, value, plan)  # on X, near X: where X is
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
    first = value[0] if type(value) is tuple and value else value
    # the arm must reach a grasp at an object's top, or a place just above a location
    reach_z = tz - 0.01 if type(first) is Designator and first.kind.name == "object" else tz + 0.1
    clearance = min(world.scene.robot.footprint) / 2 + 0.03
    grown = [o.grown(clearance) for o in world.obstacles]

    def propose() -> Sample:
        # like a costmap: a direction, then a distance beyond the furniture along it, within arm's reach
        theta = rng.uniform(0.0, 2 * math.pi)
        dx, dy = math.cos(theta), math.sin(theta)
        clear = max((_exit_distance(rect, tx, ty, dx, dy) for rect in grown), default=0.0)
        lo, hi = max(clear, robot.mount + 0.3), robot.mount + 0.8
        radius = rng.uniform(lo, hi) if lo < hi else hi + 1.0  # beyond reach: the validator rejects it
        x, y = tx + radius * dx, ty + radius * dy
        return (x, y, 0.0, math.atan2(ty - y, tx - x))

    # a place is validated 3 cm beyond its centre: what is put there sticks out of it by that much
    beyond = 0.0 if type(first) is Designator and first.kind.name == "object" else 0.03

    def valid(s: Sample) -> bool:
        if not base_ok(s):
            return False
        d = math.hypot(tx - s[0], ty - s[1]) or 1.0
        target = (tx + beyond * (tx - s[0]) / d, ty + beyond * (ty - s[1]) / d, reach_z)
        return robot.reachable_from((s[0], s[1], s[3]), target)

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
        olo, ohi = world.aabb(obj.id)
        hx, hy = (ohi[0] - olo[0]) / 2, (ohi[1] - olo[1]) / 2   # keep the object's footprint over the support
        x0, x1 = (lo[0] + hx, hi[0] - hx) if hi[0] - lo[0] > 2 * hx else ((lo[0] + hi[0]) / 2,) * 2
        y0, y1 = (lo[1] + hy, hi[1] - hy) if hi[1] - lo[1] > 2 * hy else ((lo[1] + hi[1]) / 2,) * 2

        preferred = list(proj.preferred.get(support_body.type, ()))
        (sx, sy, _), _ = world.pose(support_body.id)
        syaw = proj.object_yaw(support_body)

        def propose_on() -> Sample:
            if preferred:  # poses a parameter store found good (section 4.2) come first
                dx, dy, dyaw = preferred.pop(0)
                c, s = math.cos(syaw), math.sin(syaw)
                return on_surface(world, support_body.id, sx + c * dx - s * dy, sy + s * dx + c * dy, syaw + dyaw)
            return on_surface(world, support_body.id, rng.uniform(x0, x1), rng.uniform(y0, y1), yaw)

        return sampler(propose_on, lambda s: proj.placement_free(obj, s, support_body.id), limit)
    (tx, ty, _), support_name = target_point(proj, value, "place")
    if support_name is None or support_name not in world.bodies:
        raise failure("designator-error", desig, message="place: near a target that stands on nothing")
    support = world.bodies[support_name].id
    reserved = proj.reserved_places(support_name)

    olo, ohi = world.aabb(obj.id)
    hx, hy = (ohi[0] - olo[0]) / 2, (ohi[1] - olo[1]) / 2
    slo, shi = world.aabb(support)
    # within 0.5 m of the target, with the object's footprint over the support
    x0, x1 = max(tx - 0.5, slo[0] + hx), min(tx + 0.5, shi[0] - hx)
    y0, y1 = max(ty - 0.5, slo[1] + hy), min(ty + 0.5, shi[1] - hy)

    def propose_near() -> Sample | None:
        if x0 > x1 or y0 > y1:
            return None
        return on_surface(world, support, rng.uniform(x0, x1), rng.uniform(y0, y1), yaw)

    def valid_near(s: Sample) -> bool:
        # keep room for an object (a cup with its handle, ~10 cm) at every free place on this support
        if any(_rect_distance(px, py, s[0] - hx, s[1] - hy, s[0] + hx, s[1] + hy) < 0.1 for px, py in reserved):
            return False
        return proj.placement_free(obj, s, support)

    return sampler(propose_near, valid_near, limit)


def _rect_distance(px: float, py: float, x0: float, y0: float, x1: float, y1: float) -> float:
    """Distance from a point to a rectangle (0 inside)."""
    return math.hypot(max(x0 - px, 0.0, px - x1), max(y0 - py, 0.0, py - y1))


def _exit_distance(rect: Any, x: float, y: float, dx: float, dy: float) -> float:
    """How far from (x, y) along (dx, dy) a ray leaves ``rect`` (0 if (x, y) is outside it)."""
    if not rect.contains((x, y), eps=0.0):
        return 0.0
    ts = []
    if dx > 1e-9:
        ts.append((rect.x1 - x) / dx)
    elif dx < -1e-9:
        ts.append((rect.x0 - x) / dx)
    if dy > 1e-9:
        ts.append((rect.y1 - y) / dy)
    elif dy < -1e-9:
        ts.append((rect.y0 - y) / dy)
    return min(ts) + 0.01 if ts else 0.0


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
