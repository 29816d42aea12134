"""Projection: the light-weight simulation backend of the robot interface (section 2.3).

The base teleports (the distance it would have driven is the collision-free path length), the arm snaps
to IK solutions, physics runs only to check that a placed object is stable, and designators are
resolved against what the robot perceives. One ``Projection`` is one run on a restored ``World``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from semplan.lisp.errors import failure
from semplan.lisp.printer import to_string
from semplan.lisp.types import Designator, Symbol
from semplan.plan.tasks import Kind
from semplan.world.body import HOME
from semplan.world.bullet import pb
from semplan.world.costmap import BaseCosts, base_generator
from semplan.world.knowledge import SceneKnowledge
from semplan.world.live import LiveView
from semplan.world.locations import Solutions, kind_of, placement_generator
from semplan.world.navigation import DistanceTree, distance_tree, path_length, shortest_path, tree_distance
from semplan.world.scene import GoalItem, NamedLocation
from semplan.world.world import Body, RunState, World, yaw_quat

UNSTABLE_MOVE = 0.005   # m
UNSTABLE_TILT = 0.15    # rad
CLEARANCE = 0.01        # m between placed objects
FOV = math.radians(60)


@dataclass
class Metrics:
    """What a run measured."""

    distance: float = 0.0
    navigations: int = 0
    picks: int = 0
    places: int = 0
    tray_loads: list[int] = field(default_factory=list)
    path: list[tuple[float, float]] = field(default_factory=list)
    perceptions: list[tuple[str, str]] = field(default_factory=list)
    grasps: list[tuple[str, float]] = field(default_factory=list)   # (object, *grasp-strength* used)
    tray_poses: list[list[tuple[str, tuple[float, float, float]]]] = field(default_factory=list)  # per trip
    go_arounds: dict[str, int] = field(default_factory=dict)   # furniture -> times the base went around it


class Projection:
    """Implements ``semplan.plan.robot.Robot`` in a ``World``, for one seeded run."""

    def __init__(self, world: World, seed: int, max_rejections: int = 30,
                 preferred: dict[str, list[tuple[float, float, float]]] | None = None,
                 view: LiveView | None = None) -> None:
        self.world = world
        self.view = view   # the GUI following the run, or None
        self.state: RunState = world.reset(seed)
        self.max_rejections = max_rejections
        self.metrics = Metrics(path=[world.robot.pose[:2]])
        self.solutions: dict[int, tuple[Designator, Solutions, int]] = {}
        self.grasp: tuple[Any, Any] | None = None
        self.relative: dict[str, tuple[Any, Any]] = {}
        self.tray_picked_at: tuple[float, float] | None = None
        self.picked_yaw: dict[str, float] = {}   # objects are put down the way they were picked up
        self.knowledge = SceneKnowledge(world.scene)
        # poses (x, y, yaw in the support's frame) to try first when placing on a support of a type
        self.preferred = preferred or {}
        self._loading: list[tuple[str, tuple[float, float, float]]] = []

    # -- designators ----------------------------------------------------------------------------
    def resolve_object(self, desig: Any, visible_only: bool = False) -> Body:
        """The body an object designator denotes; equal designators get different objects when they can."""
        if type(desig) is not Designator or desig.kind.name != "object":
            raise failure("designator-error", desig, message=f"expected an object designator, got {to_string(desig)}")
        bound = self.state.bindings.get(id(desig))
        if bound is not None:
            return self.world.bodies[bound[1]]
        wanted = {}
        for prop in desig.properties:
            key = prop[0].name
            if key not in ("type", "name", "color", "colour"):
                raise failure("designator-error", desig, message=f"unknown object property {key} "
                                                                 f"(known: type, name, color)")
            wanted["color" if key == "colour" else key] = to_string(prop[1], readably=False)
        matches = [b for b in self.world.bodies.values()
                   if all((b.name if k == "name" else b.type if k == "type" else b.color) == v for k, v in wanted.items())]
        if visible_only:
            matches = [b for b in matches if self.visible(b)]
        if not matches:
            raise failure("perception-object-not-found", desig,
                          message=f"no {'visible ' if visible_only else ''}object matches {to_string(desig)}")
        taken = {name for _, name in self.state.bindings.values()}
        body = next((b for b in matches if b.name not in taken), matches[0])
        self.state.bindings[id(desig)] = (desig, body.name)
        return body

    def named_location(self, value: Any, plan: str) -> NamedLocation:
        name = to_string(value, readably=False)
        loc = self.world.locations.get(name)
        if loc is None:
            raise failure("designator-error", value, message=f"{plan}: no location named {name} "
                                                             f"(known: {', '.join(sorted(self.world.locations))})")
        return loc

    def _solutions(self, desig: Designator, make: Any) -> tuple[Solutions, int]:
        entry = self.solutions.get(id(desig))
        if entry is None:
            entry = (desig, Solutions(make()), 0)
            self.solutions[id(desig)] = entry
        return entry[1], entry[2]

    def resolved(self, desig: Designator) -> tuple[tuple[float, float, float], str | None] | None:
        """Where a location designator resolved to (its current solution), if it has been resolved."""
        entry = self.solutions.get(id(desig))
        if entry is None or not entry[1].found or len(entry[1].found) <= entry[2]:
            return None
        x, y, z, _ = entry[1].found[entry[2]]
        return (x, y, z), None

    def next_solution(self, ctx: Any, desig: Any) -> Designator:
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

    # -- geometry helpers --------------------------------------------------------------------------
    def carried_ids(self) -> set[int]:
        held = self.state.held
        if held is None:
            return set()
        names = [held] + self.world.children(self.state, held)
        return {self.world.bodies[n].id for n in names}

    def object_yaw(self, body: Body) -> float:
        if body.name in self.picked_yaw and self.state.held == body.name:
            return self.picked_yaw[body.name]
        _, (x, y, z, w) = self.world.pose(body.id)
        return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))

    def placement_free(self, body: Body, s: tuple[float, float, float, float], support: int | None) -> bool:
        """Would ``body`` at sample ``s`` rest on ``support`` without touching anything else?

        Contacts are checked first (they reject most samples on a crowded support), then whether the
        whole footprint stands on the support's surface at the sample's height."""
        x, y, z, yaw = s
        world = self.world
        if math.isnan(z):
            return False
        pos = (x, y, z + world.rest_offset.get(body.model, 0.0))
        saved = world.pose(body.id)
        world.set_pose(body.id, pos, yaw_quat(yaw))
        try:
            lo, hi = world.aabb(body.id)
            ignore = {world.robot.arm, world.robot.base} | (self.carried_ids() - {body.id})
            for other, _ in pb.getOverlappingObjects([v - CLEARANCE for v in lo], [v + CLEARANCE for v in hi],
                                                     **world.cid) or []:
                if other == body.id or other in ignore:
                    continue
                if other == support:
                    # standing on it is fine; pressing into a wall or rim of it is not
                    if any(p[8] < -0.002 and abs(p[7][2]) < 0.9
                           for p in pb.getClosestPoints(body.id, other, 0.0, **world.cid)):
                        return False
                    continue
                if pb.getClosestPoints(body.id, other, CLEARANCE, **world.cid):
                    return False
            return support is None or self._rests_flat(body, lo, hi, support, s)
        finally:
            world.set_pose(body.id, *saved)

    def _rests_flat(self, body: Body, lo: tuple, hi: tuple, support: int, s: tuple) -> bool:
        """Does the object's sole (where it touches the ground, measured once per model) stand on
        ``support``'s surface at the sample's height (not over an edge or a rim)? Rays straight down at
        the sole's points; walls it would press into are found by the contact check."""
        world = self.world
        x, y, z, yaw = s
        world.set_pose(body.id, (0.0, 0.0, -20.0), (0, 0, 0, 1))  # out of the rays' way
        sole = world.soles.get(body.model)
        if sole:
            c, n = math.cos(yaw), math.sin(yaw)
            points = [(x + c * px - n * py, y + n * px + c * py) for px, py in sole]
        else:
            inset = 0.003
            xs, ys = (lo[0] + inset, hi[0] - inset), (lo[1] + inset, hi[1] - inset)
            points = [(xs[i], ys[j]) for i in (0, 1) for j in (0, 1)] + [((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2)]
        top = z + 0.03  # from just above the surface: the arm never reaches that low over it
        hits = pb.rayTestBatch([(px, py, top) for px, py in points], [(px, py, z - 0.05) for px, py in points],
                               **world.cid)
        return all(h[0] == support and abs(h[3][2] - z) < 0.005 for h in hits)

    def reserved_places(self, support: str) -> list[tuple[float, float]]:
        """Named places on ``support`` that no object occupies (objects may be put there later)."""
        out = []
        carried = self.carried_ids()
        for loc in self.world.locations.values():
            if loc.support != support:
                continue
            if any(self._rests_at(b, loc) for b in self.world.bodies.values() if b.movable and b.id not in carried):
                continue
            out.append(loc.pose[:2])
        return out

    def _rests_at(self, body: Body, loc: NamedLocation) -> bool:
        (x, y, z), _ = self.world.pose(body.id)
        return math.dist((x, y), loc.pose[:2]) < 0.05 and abs(z - loc.pose[2]) < 0.05

    def visible(self, body: Body) -> bool:
        """Can the robot's camera (on the base, 1.1 m up, looking ahead) see ``body``'s centre?"""
        return self.visible_from(self.world.robot.pose, body)

    def visible_from(self, base: tuple[float, float, float], body: Body) -> bool:
        """Would the camera see ``body``'s centre with the base at ``base`` (x, y, yaw)?"""
        if body.name == self.state.held or body.id in self.carried_ids():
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

    def reachable_place(self, body: Body, s: tuple[float, float, float, float]) -> bool:
        """Could the arm, from where the base stands, put the held ``body`` down at sample ``s``?"""
        if self.grasp is None or self.state.held != body.name:
            return False
        grip = self._grip_for(self._rest_pose(body, s), s[3])
        robot = self.world.robot
        return robot.reachable_from(robot.pose, grip)

    # -- carrying ---------------------------------------------------------------------------------
    def _carry_to(self, pose: tuple[float, float, float]) -> None:
        """Put the base at ``pose``, with what it carries."""
        self.world.robot.teleport(pose)
        self._follow()

    def _moving(self, name: str) -> dict[int, tuple]:
        """The poses of ``name`` and of what rests on it (what a pick or place moves)."""
        world = self.world
        return {world.bodies[n].id: world.pose(world.bodies[n].id)
                for n in [name, *world.children(self.state, name)]}

    def _bring_children(self, name: str) -> None:
        """Put what rests on ``name`` (transitively) where it rests relative to it."""
        world = self.world
        for child in world.children(self.state, name):
            parent = self.state.attached[child]
            ppos, porn = world.pose(world.bodies[parent].id)
            cpos, corn = pb.multiplyTransforms(ppos, porn, *self.relative[child])
            world.set_pose(world.bodies[child].id, cpos, corn)

    def _follow(self) -> None:
        """Move what the gripper holds, and what rests on it, to where the gripper is now."""
        held = self.state.held
        if held is None or self.grasp is None:
            return
        world = self.world
        gpos, gorn = world.robot.gripper()
        pos, orn = pb.multiplyTransforms(gpos, gorn, *self.grasp)
        world.set_pose(world.bodies[held].id, pos, orn)
        self._bring_children(held)

    def _remember_children(self, name: str) -> None:
        world = self.world
        for child in world.children(self.state, name):
            parent = self.state.attached[child]
            ppos, porn = world.pose(world.bodies[parent].id)
            inv = pb.invertTransform(ppos, porn)
            self.relative[child] = pb.multiplyTransforms(*inv, *world.pose(world.bodies[child].id))

    # -- the robot interface ---------------------------------------------------------------------------
    @staticmethod
    def _record(ctx: Any, *resolved: Any) -> None:
        """Show the plan's task node with its arguments as resolved (names and poses found)."""
        tasks = getattr(ctx, "tasks", None)
        if tasks is not None and tasks.current.kind == Kind.PLAN:
            tasks.current.args = resolved

    def go_to(self, ctx: Any, location: Designator) -> Any:
        costs = self.costs(ctx)
        sols, index = self._solutions(location, lambda: base_generator(self, location, costs))
        sample = sols.get(index)
        if sample is None:
            if kind_of(location, "go-to")[0] in ("name", "pose"):
                raise failure("navigation-pose-unreachable", location,
                              message="go-to: the base does not fit there")
            raise failure("desig-not-resolved", location,
                          message=f"go-to: no base pose found ({self.max_rejections} samples rejected)")
        x, y, _, yaw = sample
        start = self.world.robot.pose
        if (x, y, yaw) != start:   # a location the robot already satisfies: it does not move
            path = self.drive_path(start[:2], (x, y))
            if path is None:
                raise failure("navigation-pose-unreachable", location, message="go-to: no collision-free path")
            self.metrics.distance += path_length(path)
            self.metrics.path.extend(path[1:])
            self.metrics.navigations += 1
            if self.view is not None:
                self.view.drive(path, start, (x, y, yaw), self._carry_to)
            self._carry_to((x, y, yaw))
        pose = (round(x, 4), round(y, 4), round(yaw, 4))
        self._record(ctx, Designator("a", Symbol("location"), ((Symbol("pose"), pose),)))
        return (Symbol("pose"), *pose)

    def costs(self, ctx: Any) -> BaseCosts:
        """The base-pose costs bound in the running program (``*base-candidates*`` ...), else defaults."""
        dynamic = getattr(ctx, "dynamic", None)
        return BaseCosts.read(dynamic) if dynamic is not None else BaseCosts()

    def drive_path(self, start: tuple[float, float], goal: tuple[float, float]) -> list | None:
        """The shortest path the base's footprint can drive around the furniture, or ``None``."""
        drive = self.world.drive
        return shortest_path(start, goal, drive.obstacles, drive.bounds, drive.graph)

    def drive_distance(self, start: tuple[float, float], goal: tuple[float, float]) -> float | None:
        """How far the base drives from ``start`` to ``goal`` (``None``: no path)."""
        path = self.drive_path(start, goal)
        return None if path is None else path_length(path)

    def drive_distances(self, start: tuple[float, float]) -> Callable[[tuple[float, float]], float | None]:
        """``drive_distance`` from one ``start`` to many goals (the corners' distances found once)."""
        drive = self.world.drive
        tree: DistanceTree | None = distance_tree(start, drive.obstacles, drive.graph)
        return lambda goal: None if tree is None else tree_distance(tree, goal, drive.obstacles)

    def perceive(self, ctx: Any, obj: Designator) -> Designator:
        body = self.resolve_object(obj, visible_only=True)
        if not self.visible(body):
            raise failure("perception-object-not-found", obj, message=f"perceive: {body.name} is not in view")
        self.metrics.perceptions.append((body.name, to_string(obj)))
        resolved = self._resolved(obj, body)
        self._record(ctx, resolved)
        return resolved

    def _resolved(self, desig: Designator, body: Body) -> Designator:
        """``desig`` with what resolution found: the object's name and pose (bound to the same object)."""
        (x, y, z), _ = self.world.pose(body.id)
        props = tuple(p for p in desig.properties if p[0].name not in ("name", "pose"))
        out = Designator(desig.article, desig.kind, props + ((Symbol("name"), Symbol(body.name)),
                                                            (Symbol("pose"), (round(x, 3), round(y, 3), round(z, 3)))))
        self.state.bindings[id(out)] = (out, body.name)
        return out

    def pick(self, ctx: Any, obj: Designator) -> Any:
        body = self.resolve_object(obj)
        world, robot = self.world, self.world.robot
        if self.state.held == body.name:   # already in the hand: nothing to do
            return self._resolved(obj, body)
        if self.state.held is not None:
            raise failure("gripping-failed", obj, message=f"pick: the gripper already holds {self.state.held}")
        if not body.movable:
            raise failure("gripping-failed", obj, message=f"pick: {body.name} cannot be lifted")
        (ox, oy, _), _ = world.pose(body.id)
        target = world.grasp_point(body.id)
        if not robot.reach(target):
            raise failure("manipulation-pose-unreachable", obj, message=f"pick: {body.name} is out of reach")
        gpos, gorn = robot.gripper()
        inv = pb.invertTransform(gpos, gorn)
        self.grasp = pb.multiplyTransforms(*inv, *world.pose(body.id))
        self.picked_yaw[body.name] = self.object_yaw(body)
        self.state.attached.pop(body.name, None)
        self._remember_children(body.name)
        self.state.held = body.name
        if body.type == "tray":
            self.tray_picked_at = (ox, oy)
        before = self._moving(body.name) if self.view is not None else {}
        robot.set_joints(HOME)
        self._follow()
        if self.view is not None:   # shown gliding into the gripper, then put exactly where it was put
            self.view.glide(before, self._moving(body.name))
            self._follow()
        self.metrics.picks += 1
        strength = ctx.dynamic.get(Symbol("*grasp-strength*"), 1.0) if ctx is not None else 1.0
        self.metrics.grasps.append((body.name, strength))
        resolved = self._resolved(obj, body)
        self._record(ctx, resolved)
        return resolved

    def place(self, ctx: Any, obj: Designator, location: Designator) -> Any:
        body = self.resolve_object(obj)
        world, robot = self.world, self.world.robot
        if self.state.held != body.name:
            raise failure("manipulation-failure", obj, message=f"place: not holding {body.name}")
        candidates = self.costs(ctx).candidates
        sols, index = self._solutions(location, lambda: placement_generator(self, location, body, candidates))
        unreachable = 0
        while True:
            sample = sols.get(index)
            if sample is None:
                if unreachable:
                    raise failure("manipulation-pose-unreachable", location,
                                  message=f"place: every place found for {body.name} is out of reach")
                raise failure("desig-not-resolved", location, message=f"place: no free place for {body.name}")
            pos = self._rest_pose(body, sample)
            grip = self._grip_for(pos, sample[3])
            if robot.reach(grip):
                break
            unreachable += 1
            index += 1
            if unreachable >= self.max_rejections:
                raise failure("manipulation-pose-unreachable", location,
                              message=f"place: {location} is out of reach from here")
        self.solutions[id(location)] = (location, sols, index)
        self._remember_children(body.name)
        before = self._moving(body.name) if self.view is not None else {}
        world.set_pose(body.id, pos, yaw_quat(sample[3]))
        support = self._support_at(body)
        self.state.held = None
        self.grasp = None
        if support is not None:
            self.state.attached[body.name] = support
            if world.bodies[support].type == "tray":
                self._loading.append((body.name, self.relative_pose(body, world.bodies[support])))
        children = world.children(self.state, body.name)
        self._bring_children(body.name)   # what rested on it comes along to the new place
        if body.type == "tray" and children and self.tray_picked_at is not None \
                and math.dist(self.tray_picked_at, pos[:2]) > 0.5:
            self.metrics.tray_loads.append(len(children))
            self.metrics.tray_poses.append(self._loading)
            self._loading = []
        robot.set_joints(HOME)
        if self.view is not None:   # shown gliding there, then put exactly where it was put
            after = self._moving(body.name)
            self.view.glide({b: p for b, p in before.items() if b in after}, after)
            world.set_pose(body.id, pos, yaw_quat(sample[3]))
            self._bring_children(body.name)
        self.metrics.places += 1
        self._check_stable(body, children)
        (x, y, z), _ = world.pose(body.id)
        where = Designator("a", Symbol("location"), ((Symbol("pose"), (round(x, 3), round(y, 3), round(z, 3))),))
        self._record(ctx, self._resolved(obj, body), where)
        return where

    def relative_pose(self, body: Body, support: Body) -> tuple[float, float, float]:
        """``body``'s (x, y, yaw) in ``support``'s frame."""
        (sx, sy, _), _ = self.world.pose(support.id)
        (x, y, _), _ = self.world.pose(body.id)
        syaw, yaw = self.object_yaw(support), self.object_yaw(body)
        c, s = math.cos(-syaw), math.sin(-syaw)
        dx, dy = x - sx, y - sy
        return (round(c * dx - s * dy, 4), round(s * dx + c * dy, 4), round(yaw - syaw, 4))

    def _rest_pose(self, body: Body, sample: tuple[float, float, float, float]) -> tuple[float, float, float]:
        x, y, z, _ = sample
        return (x, y, z + self.world.rest_offset.get(body.model, 0.0))

    def _grip_for(self, pos: tuple, yaw: float) -> tuple[float, float, float]:
        """Where the gripper must be for ``body`` to end at ``pos`` (the grasp's offset kept)."""
        assert self.grasp is not None
        inv = pb.invertTransform(*self.grasp)
        gpos, _ = pb.multiplyTransforms(pos, yaw_quat(yaw), *inv)
        return gpos

    def _support_at(self, body: Body) -> str | None:
        """The movable object ``body`` now rests on (cups on the tray), if any."""
        (x, y, z), _ = self.world.pose(body.id)
        lo, _ = self.world.aabb(body.id)
        hits = pb.rayTest((x, y, lo[2] + 0.02), (x, y, lo[2] - 0.05), **self.world.cid)
        for hit in hits:
            other = self.world.by_id.get(hit[0])
            if other is not None and other.movable and other.name != body.name:
                return other.name
        return None

    def _check_stable(self, body: Body, children: list[str]) -> None:
        """Switch physics on briefly: the placed object (or, if it is static, what it carries) must stay put."""
        world = self.world

        def dynamic(b: Body) -> bool:
            return pb.getDynamicsInfo(b.id, -1, **world.cid)[0] > 0

        checked = [body] if dynamic(body) else [b for b in (world.bodies[n] for n in children) if dynamic(b)]
        for b in checked:
            with world.robot.stowed():
                moved, tilted = world.settle(b.id)
            if moved > UNSTABLE_MOVE or tilted > UNSTABLE_TILT:
                raise failure("object-unstable", Symbol(b.name),
                              message=f"place: {b.name} moved {moved * 1000:.0f} mm, tilted {tilted:.2f} rad")

    def holding(self, ctx: Any) -> Any:
        if self.state.held is None:
            return ()
        return Designator("an", Symbol("object"), ((Symbol("name"), Symbol(self.state.held)),))

    def robot_pose(self, ctx: Any) -> Any:
        x, y, yaw = self.world.robot.pose
        return (round(x, 4), round(y, 4), round(yaw, 4))

    # -- designator resolution and knowledge as builtins ---------------------------------------------
    def reference(self, ctx: Any, location: Designator, obj: Designator | None) -> Any:
        """Resolve ``location`` now: a place for ``obj``, or (without ``obj``) a base pose."""
        costs = self.costs(ctx)
        if obj is None:
            sols, index = self._solutions(location, lambda: base_generator(self, location, costs))
        else:
            body = self.resolve_object(obj)
            sols, index = self._solutions(location,
                                          lambda: placement_generator(self, location, body, costs.candidates))
        sample = sols.get(index)
        if sample is None:
            raise failure("desig-not-resolved", location,
                          message=f"reference: no solution ({self.max_rejections} samples rejected)")
        return tuple(round(v, 4) for v in sample)

    def scene_objects(self, ctx: Any, type_: Any = None) -> tuple:
        return self.knowledge.scene_objects(ctx, type_)

    def goal_objects(self, ctx: Any) -> tuple:
        return self.knowledge.goal_objects(ctx)

    def goal_locations(self, ctx: Any) -> tuple:
        return self.knowledge.goal_locations(ctx)

    def objects_for(self, ctx: Any, desig: Any) -> tuple:
        return self.knowledge.objects_for(ctx, desig)

    def places_for(self, ctx: Any, location: Any, what: Any) -> tuple:
        return self.knowledge.places_for(ctx, location, what)

    def support_of(self, ctx: Any, obj: Any) -> Symbol:
        """What an object stands on now (the furniture under it)."""
        body = self.resolve_object(obj)
        (x, y, _), _ = self.world.pose(body.id)
        for b in self.world.bodies.values():
            if not b.movable and self.world.footprint(b.id).contains((x, y)):
                return Symbol(b.name)
        return Symbol(body.support) if body.support else self.knowledge.support_of(ctx, obj)

    # -- the goal -------------------------------------------------------------------------------
    def goal(self) -> tuple[int, int]:
        """How many goal items hold: (satisfied, total)."""
        return sum(map(self.item_holds, self.world.scene.goal)), len(self.world.scene.goal)

    def item_holds(self, item: GoalItem) -> bool:
        """Whether a goal item's object stands at its place (within its tolerance), not in the gripper."""
        if self.state.held == item.object:
            return False
        loc = self.world.locations[item.location]
        (x, y, z), _ = self.world.pose(self.world.bodies[item.object].id)
        return math.dist((x, y), loc.pose[:2]) <= item.tolerance and abs(z - loc.pose[2]) < 0.1
