"""Designator resolution against the world: which body an object designator denotes, what the camera
sees, where an object may be put, and each location designator's solutions.

The location generators (``costmap.base_generator``, ``locations.placement_generator``) ask a
``Resolution`` these questions; the robot interface (``projection.Projection``) acts on the answers.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from semplan.lisp.errors import failure
from semplan.lisp.printer import to_string
from semplan.lisp.types import Designator, Symbol
from semplan.world.scene import NamedLocation
from semplan.world.simulation.bullet import pb
from semplan.world.simulation.carrying import Carrying
from semplan.world.simulation.contacts import overlapping_bodies
from semplan.world.simulation.world import Body, RunState, World, yaw_quat
from semplan.world.spatial.regions import top_of
from semplan.world.spatial.samples import Sample, Solutions

CLEARANCE = 0.01        # m between placed objects
RELATIONS = ("on", "in", "with")   # an object described by where it stands, or by what stands on it
BESIDE = ("near", "leftof", "rightof", "infront", "behind")   # an object described by what it stands beside
ORDERS = ("nearest", "farthest")   # superlatives of distance: "the cup nearest the tray", "... furthest from it"
SEEN = ("side", *ORDERS, *BESIDE)   # told only once the robot looks: which it is, as seen from where the robot started
POLES = ("left", "right", "near", "far", "front", "back", "edge", "middle")   # what ``(side P)`` orders by
SAME = 0.01   # m: measures closer than this do not tell things apart
FOV = math.radians(60)


class Resolution:
    """Resolves designators in ``world`` for one run; ``max_rejections`` consecutive rejected samples
    exhaust a generator; ``preferred`` maps a support type to poses (x, y, yaw in its frame) to try
    first when placing on it."""

    def __init__(self, world: World, state: RunState, carrying: Carrying, max_rejections: int = 30,
                 preferred: dict[str, list[tuple[float, float, float]]] | None = None) -> None:
        self.world = world
        self.state = state
        self.carrying = carrying
        self.max_rejections = max_rejections
        self.preferred = preferred or {}
        self.solutions: dict[int, tuple[Designator, Solutions, int]] = {}
        self._matching: dict[tuple, list[Body]] = {}   # object properties -> the bodies that have them

    # -- objects ----------------------------------------------------------------------------------
    def resolve_object(self, desig: Any, visible_only: bool = False) -> Body:
        """The body an object designator denotes; equal designators get different objects when they can."""
        if type(desig) is not Designator or desig.kind.name != "object":
            raise failure("designator-error", desig, message=f"expected an object designator, got {to_string(desig)}")
        bound = self.state.bindings.get(id(desig))
        if bound is not None:
            return self.world.bodies[bound[1]]
        matches = self.matching(desig)
        if visible_only:
            matches = [b for b in matches if self.visible(b)]
        if not matches:
            raise failure("perception-object-not-found", desig,
                          message=f"no {'visible ' if visible_only else ''}object matches {to_string(desig)}")
        taken = self.state.bound
        body = next((b for b in matches if b.name not in taken), matches[0])
        held = self.state.held
        if held is not None and any(p[0].name in SEEN for p in desig.properties) and any(b.name == held for b in matches):
            body = self.world.bodies[held]   # "take the cup nearest you and put it on the tray": the one in the hand
        self.state.bind(desig, body.name)
        return body

    def matching(self, desig: Designator) -> list[Body]:
        """The bodies an object designator describes now, without binding it: its type, name and colour,
        and where it stands (``(on X)``, ``(in X)``: on what X describes, directly or on what carries
        it, or in the gripper, taken from there; ``(with X)``: what X stands on), as the world is at
        this moment. (The red cup taken from the tray is still "the red cup on the tray" a phrase
        said before: "take the red cup from the tray and put it on the table".)"""
        wanted, where, seen = {}, [], []
        rank = None
        for prop in desig.properties:
            key = prop[0].name
            if key == "rank":   # "the second cup from the left": the n-th in the order the other words give
                rank = prop[1]
                continue
            if key in RELATIONS:
                where.append((key, prop[1]))
                continue
            if key in SEEN:
                seen.append((key, prop[1]))
                continue
            if key == "quantity":   # how many is the plan's to count ("the table with the cups"): any one matches
                continue
            if key == "other-than":   # "the one on the right onto the tray": not the tray itself
                where.append((key, prop[1]))
                continue
            if key not in ("type", "name", "color", "colour"):
                raise failure("designator-error", desig, message=f"unknown object property {key} (known: type, "
                                                                 f"name, color, quantity, other-than, rank, {', '.join((*RELATIONS, *SEEN))})")
            value = prop[1]
            wanted["color" if key == "colour" else key] = value.name if type(value) is Symbol else \
                to_string(value, readably=False)
        asked = tuple(wanted.items())
        matches = self._matching.get(asked)
        if matches is None:   # the scene's bodies and what they are do not change in a run
            matches = self._matching[asked] = [
                b for b in self.world.bodies.values()
                if all((b.name if k == "name" else b.type if k == "type" else b.color) == v for k, v in wanted.items())]
        for relation, value in where:
            room = self.room_meant(value) if relation == "in" else None
            if room is not None:   # in the kitchen: what is in that room now (held: where it was taken)
                matches = [b for b in matches if self.room_of(b) == room]
                continue
            places = {b.name for b in self._related(value, desig)}
            if relation == "other-than":
                matches = [b for b in matches if b.name not in places]
            elif relation == "with":   # the table with the tray: what the tray stands on
                holders = set().union(*(self.world.resting_on(p) for p in places))
                matches = [b for b in matches if b.name in holders]
            else:
                matches = [b for b in matches if places & self._stood_on(b)]
        for relation, value in seen:
            if "type" not in wanted and "name" not in wanted:   # "the thing next to the tray": a movable thing
                matches = [b for b in matches if b.movable]
            matches = self._side_of(value, matches, desig) if relation == "side" else \
                self._by_distance(relation, value, matches, desig) if relation in ORDERS else \
                self._beside(relation, value, matches, desig)
        if rank is not None:
            matches = self._ranked(rank, matches, desig)
        return matches

    def _ranked(self, rank: Any, matches: list[Body], desig: Designator) -> list[Body]:
        """``(rank N)``: the N-th of the bodies in the order the designator's other properties give
        (first); a rank past their number is a failure that says how many there are."""
        if type(rank) is not int or rank < 1:
            raise failure("designator-error", desig, message=f"rank: expected a whole number from 1, got {to_string(rank)}")
        if rank > len(matches):
            raise failure("designator-error", desig, message=f"rank {rank}: only {len(matches)} things match "
                                                             f"{to_string(desig)}")
        return [matches[rank - 1], *matches[:rank - 1], *matches[rank:]]

    def _by_distance(self, order: str, value: Any, matches: list[Body], desig: Designator) -> list[Body]:
        """``(nearest X)``, ``(farthest X)``: the bodies described, the nearest to (farthest from) what X
        names first, by the gap between a body's middle and X's box; X itself is not among them."""
        targets = self._related(value, desig)
        if not targets:
            return []
        boxes = [self.world.aabb(t.id) for t in targets]
        names = {t.name for t in targets}

        def gap(b: Body) -> float:
            (x, y, _), _ = self.world.pose(b.id)
            return min(math.hypot(max(lo[0] - x, 0.0, x - hi[0]), max(lo[1] - y, 0.0, y - hi[1])) for lo, hi in boxes)

        found = [b for b in matches if b.name not in names]
        gaps = {b.name: gap(b) for b in found}
        return sorted(found, key=lambda b: gaps[b.name] if order == "nearest" else -gaps[b.name])

    def _to_edge(self, body: Body) -> float:
        """How far ``body``'s middle is from the nearest edge of the top of the furniture it stands on
        (held: what it was taken from), in that furniture's own frame; no furniture: 0."""
        under = [self.world.bodies[n] for n in self._stood_on(body) if not self.world.bodies[n].movable]
        if not under:
            return 0.0
        top = top_of(self.world, under[0])
        (x, y, _), _ = self.world.pose(body.id)
        u, v = top.local(x, y)
        return min(top.half_u - abs(u), top.half_v - abs(v))

    def _from_start(self, x: float, y: float) -> tuple[float, float]:
        """A point as the robot saw it where it started: (to its left, ahead of it), in metres."""
        x0, y0, yaw = self.world.scene.robot.start
        dx, dy = x - x0, y - y0
        return -math.sin(yaw) * dx + math.cos(yaw) * dy, math.cos(yaw) * dx + math.sin(yaw) * dy

    def _side_of(self, pole: Any, matches: list[Body], desig: Designator) -> list[Body]:
        """"the cup on the left", "the two cups nearest you": the bodies described, the one farthest toward
        that side as seen from where the robot started first (a designator binds the first not taken)."""
        side = pole.name if type(pole) is Symbol else str(pole)
        if side not in POLES:
            raise failure("designator-error", desig, message=f"side: expected {', '.join(POLES[:-1])} or "
                                                             f"{POLES[-1]}, got {to_string(pole)}")
        if not matches:
            return matches
        lefts = sorted(self._from_start(*self.world.pose(b.id)[0][:2])[0] for b in matches)
        middle = (lefts[(len(lefts) - 1) // 2] + lefts[len(lefts) // 2]) / 2   # "the middle one", left to right

        def toward(b: Body) -> float:
            if side == "edge":   # "the cup closest to the edge": of the table it stands on
                return -self._to_edge(b)
            (x, y, _), _ = self.world.pose(b.id)
            left, ahead = self._from_start(x, y)
            distance = math.hypot(left, ahead)
            if side == "middle":
                return -abs(left - middle)
            return {"left": left, "right": -left, "far": distance, "near": -distance,
                    "front": ahead / distance if distance else 1.0, "back": -ahead / distance if distance else -1.0}[side]

        measures = {b.name: toward(b) for b in matches}
        return sorted(matches, key=lambda b: -measures[b.name])

    def _beside(self, relation: str, value: Any, matches: list[Body], desig: Designator) -> list[Body]:
        """"the cup next to the tray", "the cup left of the tray": the bodies described that stand on that
        side of what the value names (as seen from where the robot started), the nearest to it first."""
        targets = self._related(value, desig)
        boxes = [self.world.aabb(t.id) for t in targets]
        names = {t.name for t in targets}
        found = []
        for b in matches:
            if b.name in names:
                continue
            (x, y, _), _ = self.world.pose(b.id)
            for (lo, hi), t in zip(boxes, targets):
                (tx, ty, _), _ = self.world.pose(t.id)
                left, ahead = self._from_start(x, y)
                tleft, tahead = self._from_start(tx, ty)
                if relation == "leftof" and left <= tleft or relation == "rightof" and left >= tleft or \
                        relation == "infront" and ahead >= tahead or relation == "behind" and ahead <= tahead:
                    continue
                gap = math.hypot(max(lo[0] - x, 0.0, x - hi[0]), max(lo[1] - y, 0.0, y - hi[1]))
                found.append((gap, b))
        out: list[Body] = []
        for _, b in sorted(found, key=lambda f: f[0]):
            if b not in out:
                out.append(b)
        return out

    def room_meant(self, value: Any) -> str | None:
        """The scene's room a relation's value names (a symbol or string, or ``(a location (name R))``)."""
        if type(value) is Designator and value.kind.name in ("location", "room"):
            value = value.get("name")
        if isinstance(value, Symbol | str):
            room = self.world.scene.room_named(value.name if isinstance(value, Symbol) else value)
            return None if room is None else room.name
        return None

    def room_of(self, body: Body) -> str | None:
        """The room ``body`` is in now; held, the room of what it was taken from."""
        if body.name == self.state.held:
            taken = [self.world.room_of_body(n) for n in self.state.taken_from.get(body.name, ())
                     if not self.world.bodies[n].movable]
            if taken:
                return taken[0]
        return self.world.room_of_body(body.name)

    def _stood_on(self, body: Body) -> frozenset[str]:
        """What ``body`` stands on now; held, what it stood on when the gripper took it."""
        if body.name == self.state.held:
            return self.state.taken_from.get(body.name, frozenset())
        return frozenset(self.world.resting_on(body.name))

    def _related(self, value: Any, desig: Designator) -> list[Body]:
        """The bodies a relation's value names: an object designator's matches, or a body's name."""
        if type(value) is Designator and value.kind.name == "object":
            return self.matching(value)
        if type(value) is Symbol and value.name in self.world.bodies:
            return [self.world.bodies[value.name]]
        raise failure("designator-error", desig, message=f"where it stands: expected an object designator or "
                                                         f"a body's name, got {to_string(value)}")

    def resolved_object(self, desig: Designator, body: Body) -> Designator:
        """``desig`` with what resolution found: the object's name and pose (bound to the same object)."""
        (x, y, z), _ = self.world.pose(body.id)
        props = tuple(p for p in desig.properties if p[0].name not in ("name", "pose"))
        out = Designator(desig.article, desig.kind, props + ((Symbol("name"), Symbol(body.name)),
                                                            (Symbol("pose"), (round(x, 3), round(y, 3), round(z, 3)))))
        self.state.bind(out, body.name)
        return out

    def visible(self, body: Body) -> bool:
        """Can the robot's camera (on the base, 1.1 m up, looking ahead) see ``body``'s centre?"""
        return self.visible_from(self.world.robot.pose, body)

    def visible_from(self, base: tuple[float, float, float], body: Body) -> bool:
        """Would the camera see ``body``'s centre with the base at ``base`` (x, y, yaw)?"""
        if body.name == self.state.held or body.id in self.carrying.carried_ids():
            return True
        x, y, yaw = base
        lo, hi = self.world.aabb(body.id)
        centre = ((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2)
        bearing = math.atan2(centre[1] - y, centre[0] - x)
        if abs((bearing - yaw + math.pi) % (2 * math.pi) - math.pi) > FOV:
            return False
        hit = pb.rayTest((x, y, 1.1), centre, **self.world.cid)[0][0]
        if hit in (body.id, -1, self.world.robot.arm, self.world.robot.base):
            return True
        # what stands on it (cups on the tray) is part of what is seen
        return any(self.world.bodies[c].id == hit for c in self.world.children(self.state, body.name))

    # -- locations ----------------------------------------------------------------------------------
    def named_location(self, value: Any, plan: str) -> NamedLocation:
        """The scene's location named ``value`` (a ``designator-error`` naming the known ones if none)."""
        name = to_string(value, readably=False)
        loc = self.world.locations.get(name)
        if loc is None:
            raise failure("designator-error", value, message=f"{plan}: no location named {name} "
                                                             f"(known: {', '.join(sorted(self.world.locations))})")
        return loc

    def solutions_of(self, desig: Designator, make: Callable[[], Any]) -> tuple[Solutions, int]:
        """``desig``'s solutions (its generator made by ``make`` on first use) and the current index."""
        entry = self.solutions.get(id(desig))
        if entry is None:
            entry = (desig, Solutions(make()), 0)
            self.solutions[id(desig)] = entry
        return entry[1], entry[2]

    def settle_on(self, desig: Designator, sols: Solutions, index: int) -> None:
        """``desig`` now stands for its solution ``index``."""
        self.solutions[id(desig)] = (desig, sols, index)

    def resolved(self, desig: Designator) -> tuple[tuple[float, float, float], str | None] | None:
        """Where a location designator resolved to (its current solution), if it has been resolved."""
        entry = self.solutions.get(id(desig))
        if entry is None or not entry[1].found or len(entry[1].found) <= entry[2]:
            return None
        x, y, z, _ = entry[1].found[entry[2]]
        return (x, y, z), None

    def next_solution(self, desig: Designator) -> Designator:
        """A new designator for the next sample of ``desig``'s generator."""
        entry = self.solutions.get(id(desig))
        if entry is None:
            raise failure("designator-error", desig, message="next-solution: the designator has not been resolved yet")
        _, sols, index = entry
        if sols.get(index + 1) is None:
            raise failure("desig-not-resolved", desig, message="no further solution")
        new = Designator(desig.article, desig.kind, desig.properties)
        self.solutions[id(new)] = (new, sols, index + 1)
        return new

    # -- places for objects -----------------------------------------------------------------------------
    def placement_free(self, body: Body, s: Sample, support: int | None, contacts: Contacts | None = None) -> bool:
        """Would ``body`` at sample ``s`` rest on ``support`` without touching anything else?

        Contacts are checked first (they reject most samples on a crowded support), then whether the
        whole footprint stands on the support's surface at the sample's height. ``contacts``: the
        contacts found since the world last changed (a generator's run of rejections), used and added to."""
        x, y, z, yaw = s
        world = self.world
        if math.isnan(z):
            return False
        pos = (x, y, z + world.rest_offset.get(body.name, 0.0))
        if contacts is not None and contacts.certain(body.id, pos, yaw):
            return False
        saved = world.pose(body.id)
        world.set_pose(body.id, pos, yaw_quat(yaw))
        try:
            lo, hi = world.aabb(body.id)
            ignore = {world.robot.arm, world.robot.base} | (self.carrying.carried_ids() - {body.id})
            for other in overlapping_bodies([v - CLEARANCE for v in lo], [v + CLEARANCE for v in hi], world.cid):
                if other == body.id or other in ignore:
                    continue
                if other == support:
                    # standing on it is fine; pressing into a wall or rim of it is not
                    if any(p[8] < -0.002 and abs(p[7][2]) < 0.9
                           for p in pb.getClosestPoints(body.id, other, 0.0, **world.cid)):
                        return False
                    continue
                points = pb.getClosestPoints(body.id, other, CLEARANCE, **world.cid)
                if points:
                    if contacts is not None:
                        contacts.add(body.id, pos, yaw, min(p[8] for p in points))
                    return False
        finally:
            world.set_pose(body.id, *saved)
        return support is None or self._rests_flat(body, lo, hi, support, s)

    def clear_of_walls(self, body: Body, s: Sample, support: int, gap: float = CLEARANCE / 2) -> bool:
        """Would ``body`` at sample ``s`` keep ``gap`` from the walls of ``support`` (a tray's rims)? A
        pose that touches one rests on it as much as on the floor, and may tip when let go."""
        x, y, z, yaw = s
        world = self.world
        saved = world.pose(body.id)
        world.set_pose(body.id, (x, y, z + world.rest_offset.get(body.name, 0.0)), yaw_quat(yaw))
        try:
            return not any(abs(p[7][2]) < 0.9 and p[8] < gap
                           for p in pb.getClosestPoints(body.id, support, gap, **world.cid))
        finally:
            world.set_pose(body.id, *saved)

    def _rests_flat(self, body: Body, lo: tuple, hi: tuple, support: int, s: Sample) -> bool:
        """Does the object's sole (where it touches the ground, measured once per model) stand on
        ``support``'s surface at the sample's height (not over an edge or a rim)? Rays straight down at
        the sole's points; walls it would press into are found by the contact check."""
        world = self.world
        x, y, z, yaw = s
        sole = world.soles.get(body.name)
        if sole:
            c, n = math.cos(yaw), math.sin(yaw)
            points = [(x + c * px - n * py, y + n * px + c * py) for px, py in sole]
        else:
            inset = 0.003
            xs, ys = (lo[0] + inset, hi[0] - inset), (lo[1] + inset, hi[1] - inset)
            points = [(xs[i], ys[j]) for i in (0, 1) for j in (0, 1)] + [((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2)]
        top = z + 0.03  # from just above the surface: the arm never reaches that low over it
        starts, ends = [(px, py, top) for px, py in points], [(px, py, z - 0.05) for px, py in points]
        hits = pb.rayTestBatch(starts, ends, **world.cid)
        if any(h[0] == body.id for h in hits):   # the object itself, where it is now, is in the rays' way
            saved = world.pose(body.id)
            world.set_pose(body.id, (0.0, 0.0, -20.0), (0, 0, 0, 1))
            try:
                hits = pb.rayTestBatch(starts, ends, **world.cid)
            finally:
                world.set_pose(body.id, *saved)
        return all(h[0] == support and abs(h[3][2] - z) < 0.005 for h in hits)

    def reserved_places(self, support: str) -> list[tuple[float, float]]:
        """Named places on ``support`` that no object occupies (objects may be put there later)."""
        places = [loc for loc in self.world.locations.values() if loc.support == support]
        if not places:
            return []
        carried = self.carrying.carried_ids()
        resting = [self.world.pose(b.id)[0] for b in self.world.bodies.values() if b.movable and b.id not in carried]
        return [loc.pose[:2] for loc in places if not any(_rests_at(p, loc) for p in resting)]

    def reachable_place(self, body: Body, s: Sample) -> bool:
        """Could the arm, from where the base stands, put the held ``body`` down at sample ``s``?"""
        carrying = self.carrying
        if carrying.grasp is None or self.state.held != body.name:
            return False
        grip = carrying.grip_for(carrying.rest_pose(body, s), s[3])
        robot = self.world.robot
        return robot.reachable_from(robot.pose, grip)


class Contacts:
    """Contacts found between an object put at a sample and another object, while nothing else moves
    (one generator's run of rejected samples). A body's signed distance to another changes no faster
    than the body is moved: where PyBullet found it at distance ``d`` (less than ``CLEARANCE``; below
    zero, in contact that deep), the same body turned the same way is closer than ``CLEARANCE`` anywhere
    within ``CLEARANCE - d`` of that sample (less ``SAFETY`` for the solver's error, at most
    ``REUSE_RADIUS``), and is rejected without asking PyBullet again. Forget them (``clear``) when
    anything moves."""

    SAFETY = 0.005        # m: what PyBullet's distances may be off by, and then some
    REUSE_RADIUS = 0.05   # m: the farthest a found contact is reused

    def __init__(self) -> None:
        self.found: list[tuple[int, float, float, float, float, float]] = []   # body, x, y, z, yaw, radius

    def add(self, body: int, pos: tuple[float, float, float], yaw: float, distance: float) -> None:
        radius = min(CLEARANCE - distance - self.SAFETY, self.REUSE_RADIUS)
        if radius > 0:
            self.found.append((body, pos[0], pos[1], pos[2], yaw, radius))

    def certain(self, body: int, pos: tuple[float, float, float], yaw: float) -> bool:
        """Is ``body`` at ``pos``, turned to ``yaw``, certainly too close to something found before?"""
        x, y, z = pos
        for b, cx, cy, cz, w, r in self.found:
            dx = x - cx
            if -r < dx < r and b == body and w == yaw and dx * dx + (y - cy) ** 2 + (z - cz) ** 2 < r * r:
                return True
        return False

    def clear(self) -> None:
        self.found.clear()


def _rests_at(position: tuple[float, float, float], loc: NamedLocation) -> bool:
    """Does an object at ``position`` stand on the named place ``loc``?"""
    x, y, z = position
    return math.dist((x, y), loc.pose[:2]) < 0.05 and abs(z - loc.pose[2]) < 0.05
