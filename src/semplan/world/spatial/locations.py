"""Location designators for placing, resolved as CRAM does: generators propose samples, validators reject them.

``(a location (on X))`` samples uniformly over X's top surface and rejects poses where the object would
collide with what is there (section 4.2: the first valid sample is taken, as the paper says);
``(a location (near T1 T2 ...))`` samples around the first target on the surface it stands on, rejects
poses in collision or on free named places, and ranks the valid ones: reachable from where the robot
stands (when it holds the object), then nearest to all the targets on average; ``(a location (name N))``
and ``(a location (pose (x y z)))`` are fixed; ``(a location (leftof X))`` (rightof, infront, behind) is
near X on that side, seen from where the robot stood when it was given the instruction;
``(a location (on TABLE) (part P))`` samples within that part of the table's top (``regions``: in
the furniture's own frame), and as a target it is the middle of the part nearest the robot. After
``max_rejections`` consecutive rejected samples a generator is exhausted (``desig-not-resolved``); within
such a run of rejections nothing moves, so the contacts found so far reject samples near them without
asking PyBullet again (``resolution.Contacts``). Base poses for ``go-to`` are in ``costmap``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from typing import Any

from semplan.lisp.errors import failure
from semplan.lisp.printer import to_string
from semplan.lisp.types import Designator, Symbol
from semplan.world.spatial.parts import part_of
from semplan.world.spatial.regions import Box2, Top, regions, within
from semplan.world.spatial.resolution import Contacts, Resolution
from semplan.world.spatial.samples import Sample, fixed, sampler

SIDES = ("leftof", "rightof", "infront", "behind")
SIDE_STEP = 0.25   # m: where a base looks for "left of X" before the place is chosen
SIDE_DRAWS = 64    # draws for a sample on the asked side of X, before the validators see one
PACKING_DRAWS = 60  # valid poses ranked for one packed toward an end of a tray ...
PACKING_TRIES = 300  # ... drawn until this many in a row were rejected (what is left free may be small)


def on_side(side: str, dx: float, dy: float, yaw: float) -> bool:
    """Whether the offset (dx, dy) from a thing lies on ``side`` of it for a viewer facing ``yaw``:
    within the 90-degree wedge around that direction (left of, right of, in front of: towards the
    viewer, behind: away from it)."""
    ux, uy = side_vector(side, yaw)
    along, across = dx * ux + dy * uy, -dx * uy + dy * ux
    return along > 0.0 and abs(across) < along


def side_vector(side: str, yaw: float) -> tuple[float, float]:
    """The unit direction of ``side`` for a viewer facing ``yaw``."""
    turn = {"leftof": math.pi / 2, "rightof": -math.pi / 2, "infront": math.pi, "behind": 0.0}[side]
    return math.cos(yaw + turn), math.sin(yaw + turn)


def kind_of(desig: Any, plan: str) -> tuple[str, Any]:
    """The single spatial relation of a location designator: ("on", X), ("near", X), ("name", N), ("pose", P)."""
    if type(desig) is not Designator or desig.kind.name != "location":
        raise failure("designator-error", desig, message=f"{plan}: expected a location designator, "
                                                          f"got {to_string(desig)}")
    relations = [p for p in desig.properties if p[0].name in ("on", "near", "in", "name", "pose", *SIDES)]
    if len(relations) != 1:
        raise failure("designator-error", desig, message=f"{plan}: a location needs exactly one of on, near, in, "
                                                          f"{', '.join(SIDES)}, name, pose: {to_string(desig)}")
    prop = relations[0]
    value = prop[1] if len(prop) == 2 else tuple(prop[1:])
    return prop[0].name, value


def target_point(res: Resolution, target: Any, plan: str) -> tuple[tuple[float, float, float], str | None]:
    """Where a near/on target is (x, y, z) and the furniture or object it stands on."""
    if type(target) is tuple:
        if not target:
            raise failure("designator-error", target, message=f"{plan}: near an empty list")
        return target_point(res, target[0], plan)
    if type(target) is Designator and target.kind.name == "object":
        body = res.resolve_object(target)
        x, y, z = res.world.grasp_point(body.id)
        return (x, y, z + 0.01), standing_on(res, body)
    if type(target) is Designator and target.kind.name == "location":
        resolved = res.resolved(target)
        if resolved is not None:  # near a location already resolved: near where it resolved to
            return resolved
        kind, value = kind_of(target, plan)
        if kind == "name":
            loc = res.named_location(value, plan)
            return loc.pose, loc.support
        if kind == "pose":
            return xyz(value, plan), None
        if kind == "in":   # in a room: its middle
            room = room_named(res, value, plan)
            return ((room.x[0] + room.x[1]) / 2, (room.y[0] + room.y[1]) / 2, 0.0), None
        part = part_of(target)
        if part is not None:   # a part of X: the middle of the part nearest the robot
            return part_point(res, target, value, part, plan)
        (x, y, z), support = target_point(res, value, plan)  # on X, near X: where X is
        if kind in SIDES:   # left of X (not yet resolved): a little way to that side of X
            ux, uy = side_vector(kind, res.world.scene.robot.start[2])
            return (x + SIDE_STEP * ux, y + SIDE_STEP * uy, z), support
        return (x, y, z), support
    person = person_named(res, target)
    if person is not None:   # a person: where an object is handed to them
        return res.world.handover_point(res.state, person), None
    if isinstance(target, Symbol):
        if target.name in res.world.bodies:
            body = res.world.bodies[target.name]
            (x, y, _), _ = res.world.pose(body.id)
            return (x, y, res.world.top(body.id)), standing_on(res, body)
        if target.name in res.world.locations:
            loc = res.world.locations[target.name]
            return loc.pose, loc.support
    raise failure("designator-error", target, message=f"{plan}: cannot locate {to_string(target)}")


def person_named(res: Resolution, value: Any) -> str | None:
    """The scene person a target names (``anna``, ``me``, or ``(a person (name anna))``; a person
    designator the camera has bound to someone, ``(a person (in bedroom))``), else ``None``."""
    if type(value) is Designator and value.kind.name == "person":
        bound = res.state.bindings.get(id(value))
        value = bound[1] if bound is not None else value.get("name")
    if isinstance(value, Symbol | str):
        person = res.world.scene.person(value.name if isinstance(value, Symbol) else value)
        return None if person is None else person.name
    return None


def room_named(res: Resolution, value: Any, plan: str) -> Any:
    """The scene's room ``(in ROOM)`` names (a ``designator-error`` naming the rooms there are, if none)."""
    if type(value) is Designator and value.kind.name in ("room", "location") and value.get("name") is not None:
        value = value.get("name")   # (a room (name kitchen)), as the reader gives a room
    room = res.world.scene.room_named(to_string(value, readably=False)) if isinstance(value, Symbol | str) else None
    if room is None:
        known = ", ".join(r.name for r in res.world.scene.rooms) or "the scene has none"
        raise failure("designator-error", value, message=f"{plan}: in what room? {to_string(value)} (rooms: {known})")
    return room


def standing_on(res: Resolution, body: Any) -> str | None:
    """The furniture a body stands on now (furniture: itself), directly or on what carries it: what is
    put near it goes there. An object in the gripper: what it was taken from."""
    if not body.movable:
        return str(body.name)
    held = body.name == res.state.held
    under = res.state.taken_from.get(body.name, frozenset()) if held else res.world.resting_on(body.name)
    return next((b.name for b in res.world.bodies.values() if b.name in under and not b.movable), body.support)


def xyz(value: Any, plan: str) -> tuple[float, float, float]:
    if type(value) is tuple and len(value) in (2, 3) and all(type(v) in (int, float) for v in value):
        return (float(value[0]), float(value[1]), float(value[2]) if len(value) == 3 else 0.0)
    raise failure("designator-error", value, message=f"{plan}: a pose is (x y z), got {to_string(value)}")


def placement_generator(res: Resolution, desig: Designator, obj: Any, candidates: int = 10) -> Iterator[Sample]:
    """Object poses (x, y, z, yaw) for placing the body ``obj`` at ``desig``; ``candidates`` valid
    "near" poses are ranked at a time."""
    kind, value = kind_of(desig, "place")
    world, rng, limit = res.world, res.state.rng, res.max_rejections
    yaw = res.carrying.object_yaw(obj)
    if kind == "name":
        loc = res.named_location(value, "place")
        support = world.bodies[loc.support].id if loc.support else None
        return fixed((loc.pose[0], loc.pose[1], loc.pose[2], yaw), lambda s: res.placement_free(obj, s, support))
    if kind == "pose":
        x, y, z = xyz(value, "place")
        return fixed((x, y, z, yaw), lambda s: res.placement_free(obj, s, None))
    if kind == "in":
        raise failure("designator-error", desig, message="place: in a room is no place to put a thing; say on what")
    part = part_of(desig)
    if kind == "on" and part is not None:
        return _on_part(res, obj, support_body(res, value), part, yaw)
    if kind == "on":
        on_body = support_body(res, value)
        lo, hi = world.aabb(on_body.id)
        olo, ohi = world.aabb(obj.id)
        hx, hy = (ohi[0] - olo[0]) / 2, (ohi[1] - olo[1]) / 2   # keep the object's footprint over the support
        x0, x1 = (lo[0] + hx, hi[0] - hx) if hi[0] - lo[0] > 2 * hx else ((lo[0] + hi[0]) / 2,) * 2
        y0, y1 = (lo[1] + hy, hi[1] - hy) if hi[1] - lo[1] > 2 * hy else ((lo[1] + hi[1]) / 2,) * 2

        preferred = list(res.preferred.get(on_body.type, ()))
        (sx, sy, _), _ = world.pose(on_body.id)
        syaw = res.carrying.object_yaw(on_body)

        frame = world.turned(on_body.name) if not on_body.movable else None
        if frame is not None:   # a turned furniture: over its top in its own frame
            margin = max(hx, hy)
            u0, u1 = (-frame.hu + margin, frame.hu - margin) if frame.hu > margin else (0.0, 0.0)
            v0, v1 = (-frame.hv + margin, frame.hv - margin) if frame.hv > margin else (0.0, 0.0)

        def propose_on() -> Sample:
            if preferred:  # poses a parameter store found good (section 4.2) come first
                dx, dy, dyaw = preferred.pop(0)
                c, s = math.cos(syaw), math.sin(syaw)
                return on_surface(world, on_body.id, sx + c * dx - s * dy, sy + s * dx + c * dy, syaw + dyaw)
            if frame is not None:
                x, y = frame.world(rng.uniform(u0, u1), rng.uniform(v0, v1))
                return on_surface(world, on_body.id, x, y, yaw)
            return on_surface(world, on_body.id, rng.uniform(x0, x1), rng.uniform(y0, y1), yaw)

        contacts = Contacts()   # within a run of rejected samples nothing moves: what they touched stays
        return sampler(propose_on, lambda s: res.placement_free(obj, s, on_body.id, contacts), limit,
                       resumed=contacts.clear)
    side = kind if kind in SIDES else None
    viewer = res.world.scene.robot.start[2]
    (tx, ty, _), support_name = target_point(res, value, "place")
    if support_name is None or support_name not in world.bodies:
        raise failure("designator-error", desig, message="place: near a target that stands on nothing")
    support = world.bodies[support_name].id
    reserved = res.reserved_places(support_name)
    others = [target_point(res, t, "place")[0] for t in (value if type(value) is tuple else (value,))]

    olo, ohi = world.aabb(obj.id)
    hx, hy = (ohi[0] - olo[0]) / 2, (ohi[1] - olo[1]) / 2
    slo, shi = world.aabb(support)
    # within 0.5 m of the first target, with the object's footprint over the support
    x0, x1 = max(tx - 0.5, slo[0] + hx), min(tx + 0.5, shi[0] - hx)
    y0, y1 = max(ty - 0.5, slo[1] + hy), min(ty + 0.5, shi[1] - hy)

    def propose_near() -> Sample | None:
        if x0 > x1 or y0 > y1:
            return None
        x, y = rng.uniform(x0, x1), rng.uniform(y0, y1)
        # "left of X": drawn from that side of X only, as a costmap for it would (a sample off the
        # side is not a rejection: the side's costmap has nothing there)
        for _ in range(SIDE_DRAWS if side is not None else 0):
            if side is None or on_side(side, x - tx, y - ty, viewer):
                break
            x, y = rng.uniform(x0, x1), rng.uniform(y0, y1)
        return on_surface(world, support, x, y, yaw)

    # on a turned furniture, the object's footprint as it would stand there (turned to the sample's
    # yaw) keeps the room too: its box now, in the gripper, may be turned otherwise. (On furniture
    # that is not turned the box alone is used, as it always was: the kitchen's figures stay.)
    turned = reserved and world.turned(support_name) is not None
    own_u, own_v = own_half_extents(world, obj) if turned else (0.0, 0.0)

    def valid_near(s: Sample) -> bool:
        if side is not None and not on_side(side, s[0] - tx, s[1] - ty, viewer):
            return False
        # keep room for an object (a cup with its handle, ~10 cm) at every free place on this support
        if any(_rect_distance(px, py, s[0] - hx, s[1] - hy, s[0] + hx, s[1] + hy) < 0.1 or
               (turned and _turned_distance(px, py, s, own_u, own_v) < 0.1) for px, py in reserved):
            return False
        return res.placement_free(obj, s, support, contacts)

    contacts = Contacts()
    held = res.state.held == obj.name

    def rank(s: Sample) -> tuple[bool, float]:
        # what the arm can put down from here first (no drive), then the pose nearest all the targets
        # (a tray put down among its cups' places stays reachable from where they are unloaded)
        here = not held or res.reachable_place(obj, s)
        return (not here, sum(math.dist(s[:2], t[:2]) for t in others) / len(others))

    return ranked(sampler(propose_near, valid_near, limit, resumed=contacts.clear), candidates, rank)


def part_boxes(res: Resolution, body: Any, part: str) -> tuple[Top, tuple[Box2, ...]]:
    """The top of ``body`` (a furniture, or a movable thing such as a tray, where it stands now) and the
    boxes of its ``part``, as the robot sees it from where it started."""
    top = res.world.top_now(body.name)
    try:
        return top, regions(top, part, res.world.scene.robot.start)
    except ValueError as e:
        raise failure("designator-error", Symbol(part), message=str(e)) from None


def part_point(res: Resolution, desig: Any, value: Any, part: str, plan: str) -> tuple[tuple[float, float, float], str]:
    """Where a part of a furniture is: the centre of its box nearest the robot now."""
    body = support_body(res, value) if not (type(value) is Designator and value.kind.name == "location") else None
    if body is None:
        raise failure("designator-error", desig, message=f"{plan}: a part of a location: {to_string(desig)}")
    top, boxes = part_boxes(res, body, part)
    rx, ry, _ = res.world.robot.pose
    points = [top.world(*b.centre) for b in boxes]
    x, y = min(points, key=lambda p: math.dist(p, (rx, ry)))
    return (x, y, top.z), str(body.name)


def _on_part(res: Resolution, obj: Any, support_body: Any, part: str, yaw: float) -> Iterator[Sample]:
    """Object poses within a part of a furniture's top: uniform over the part's boxes (by area), in the
    furniture's own frame, the object's footprint kept on the top; validated as any place on it. On a
    movable thing's top (a tray's, which the plan packs when it makes room), poses also keep clear of
    its rims, and its near or far end is the one pose nearest that end."""
    world, rng = res.world, res.state.rng
    top, boxes = part_boxes(res, support_body, part)
    packing = support_body.movable and part in ("near-end", "far-end")
    if packing:   # on a tray: anywhere on it, as near that end as there is room (below)
        toward = 1.0 if boxes[0].centre[0] > 0 else -1.0
        boxes = (top.whole,)
    olo, ohi = world.aabb(obj.id)
    margin = max(ohi[0] - olo[0], ohi[1] - olo[1]) / 2
    if support_body.movable:   # a tray: its rims, which the contact check keeps things off, bound it
        margin = min(own_half_extents(world, obj))
    kept = within(boxes, margin, top)
    total = sum(b.area for b in kept)

    def propose() -> Sample | None:
        if not kept:
            return None
        pick = rng.uniform(0.0, total)
        box = kept[-1]
        for b in kept:
            if pick <= b.area:
                box = b
                break
            pick -= b.area
        x, y = top.world(rng.uniform(box.u0, box.u1), rng.uniform(box.v0, box.v1))
        return on_surface(world, support_body.id, x, y, yaw)

    contacts = Contacts()
    if not support_body.movable:
        return sampler(propose, lambda s: res.placement_free(obj, s, support_body.id, contacts), res.max_rejections,
                       resumed=contacts.clear)
    samples = sampler(propose, lambda s: res.placement_free(obj, s, support_body.id, contacts) and
                      res.clear_of_walls(obj, s, support_body.id),
                      max(res.max_rejections, PACKING_TRIES) if packing else res.max_rejections, resumed=contacts.clear)
    if not packing:
        return samples

    def to_end(s: Sample) -> float:
        # things put toward one end of a tray pack against it and each other, leaving as much of the
        # rest of its top free as they can: of the valid poses, the one nearest that end first
        return top.half_u - toward * top.local(s[0], s[1])[0]

    def packed() -> Iterator[Sample]:   # the one best: placed from where the arm reaches it, or not at all
        batch = [s for _, s in zip(range(PACKING_DRAWS), samples)]
        if batch:
            yield min(batch, key=to_end)

    return packed()


def ranked(samples: Iterator[Sample], k: int, key: Callable[[Sample], Any]) -> Iterator[Sample]:
    """``samples`` in batches of ``k``, each batch best first by ``key`` (ties: sampling order)."""
    while True:
        batch = [s for _, s in zip(range(k), samples)]
        if not batch:
            return
        yield from sorted(batch, key=key)


def own_half_extents(world: Any, body: Any) -> tuple[float, float]:
    """A body's half extents in its own frame (its box as it stands unturned)."""
    pos, orn = world.pose(body.id)
    world.set_pose(body.id, pos, (0.0, 0.0, 0.0, 1.0))
    try:
        lo, hi = world.aabb(body.id)
    finally:
        world.set_pose(body.id, pos, orn)
    return (hi[0] - lo[0]) / 2, (hi[1] - lo[1]) / 2


def _turned_distance(px: float, py: float, s: Sample, hu: float, hv: float) -> float:
    """Distance from a point to a footprint of half extents (hu, hv) centred at sample ``s``, turned to its yaw."""
    c, n = math.cos(s[3]), math.sin(s[3])
    dx, dy = px - s[0], py - s[1]
    u, v = c * dx + n * dy, -n * dx + c * dy
    return math.hypot(max(abs(u) - hu, 0.0), max(abs(v) - hv, 0.0))


def _rect_distance(px: float, py: float, x0: float, y0: float, x1: float, y1: float) -> float:
    """Distance from a point to a rectangle (0 inside)."""
    return math.hypot(max(x0 - px, 0.0, px - x1), max(y0 - py, 0.0, py - y1))


def exit_distance(rect: Any, x: float, y: float, dx: float, dy: float) -> float:
    """How far from (x, y) along (dx, dy) a ray leaves ``rect`` (0 if (x, y) is outside it)."""
    if hasattr(rect, "exit"):   # a turned rectangle (navigation.Turned)
        return float(rect.exit(x, y, dx, dy))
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


def support_body(res: Resolution, value: Any) -> Any:
    """The body an ``on`` target names: an object designator's, or a body's name."""
    if type(value) is Designator and value.kind.name == "object":
        return res.resolve_object(value)
    if isinstance(value, Symbol) and value.name in res.world.bodies:
        return res.world.bodies[value.name]
    raise failure("designator-error", value, message=f"place: on what? {to_string(value)}")
