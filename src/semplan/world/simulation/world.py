"""The projection world: a scene loaded once into a PyBullet client, restored (never rebuilt) per run.

``World`` owns the bodies and the reasoning queries the simulator answers: collision (AABB prefilter,
then exact), surface heights, stability (physics switched on briefly, stopping once the object rests),
and what rests on what, so that carried objects take what stands on them along.
"""

from __future__ import annotations

import math
import random
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from semplan.world.scene import NamedLocation, Person, PlacesAlong, Scene, SceneError, places_along
from semplan.world.simulation.body import RobotBody
from semplan.world.simulation.bullet import connect, pb, pybullet_data
from semplan.world.simulation.calibration import rests
from semplan.world.simulation.contacts import Box, aabb
from semplan.world.simulation.display import DisplayError, display_problem
from semplan.world.simulation.models import checked_model
from semplan.world.spatial.navigation import (
    CornerGraph,
    DistanceTree,
    Obstacle,
    Point,
    Rect,
    Turned,
    corner_graph,
    distance_tree,
    path_length,
    shortest_path,
    tree_distance,
)
from semplan.world.spatial.reachability import Reachability
from semplan.world.spatial.regions import Top, top_of
from semplan.world.spatial.rooms import walls

Pose = tuple[tuple[float, float, float], tuple[float, float, float, float]]

NEAR = 0.05   # m: the objects whose boxes come this close to a settling one are simulated with it
WALL_HEIGHT = 1.2   # m
HANDOVER_REACH = 0.45    # m in front of a person where the robot's hand meets theirs
HANDOVER_HEIGHT = 0.95   # m above the floor
EYES = 1.1               # m: the height of the robot's camera


@dataclass
class Body:
    """A loaded scene body: furniture or a movable object."""

    name: str
    id: int
    type: str
    movable: bool
    color: str | None = None
    support: str | None = None        # what it rests on (a furniture or object name)
    model: str = ""
    mass: float = 0.0                 # kg (objects: the scene's, or their type's default)
    fragility: float = 0.0            # 0: unbreakable .. 1


@dataclass
class RunState:
    """What changes during one run (reset by ``World.reset``)."""

    rng: random.Random
    attached: dict[str, str] = field(default_factory=dict)    # child -> the object it rests on
    held: str | None = None
    bindings: dict[int, tuple[object, str]] = field(default_factory=dict)   # id(designator) -> it, its object
    bound: set[str] = field(default_factory=set)   # the objects some designator is bound to
    taken_from: dict[str, frozenset[str]] = field(default_factory=dict)   # object -> what it stood on when picked
    people: dict[str, tuple[float, float, float]] = field(default_factory=dict)   # person -> pose in this run
    grip: float = 0.0          # the force of the grasp holding ``held``
    broken: set[str] = field(default_factory=set)   # objects a grasp broke
    handed: dict[str, str] = field(default_factory=dict)   # object -> the person it was handed to

    def bind(self, desig: object, name: str) -> None:
        """``desig`` stands for the object ``name`` from now on (a binding is never undone in a run)."""
        self.bindings[id(desig)] = (desig, name)
        self.bound.add(name)


def yaw_quat(yaw: float) -> tuple[float, float, float, float]:
    return (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


KEPT_TREES = 16   # start points a drive map keeps the corners' distances from


@dataclass(frozen=True)
class DriveMap:
    """Where the base's centre may drive: the furniture grown by half the footprint's width, the room
    shrunk by it, and the corners' visibility among them (the furniture never moves: built once)."""

    obstacles: list[Obstacle]
    bounds: Rect
    graph: CornerGraph
    trees: dict[Point, DistanceTree | None] = field(default_factory=dict, compare=False, repr=False)

    def tree(self, start: Point) -> DistanceTree | None:
        """The corners' distances from ``start`` (the last ``KEPT_TREES`` starts' are kept: a go-to
        ranks its candidates, then drives, from the same start)."""
        if start not in self.trees:
            if len(self.trees) >= KEPT_TREES:
                del self.trees[next(iter(self.trees))]
            self.trees[start] = distance_tree(start, self.obstacles, self.graph)
        return self.trees[start]

    def path(self, start: Point, goal: Point) -> list[Point] | None:
        """The shortest path the base's footprint can drive around the furniture, or ``None``."""
        return shortest_path(start, goal, self.obstacles, self.bounds, self.graph, tree_of=self.tree)

    def distance(self, start: Point, goal: Point) -> float | None:
        """How far the base drives from ``start`` to ``goal`` (``None``: no path)."""
        path = self.path(start, goal)
        return None if path is None else path_length(path)

    def distances(self, start: Point) -> Callable[[Point], float | None]:
        """``distance`` from one ``start`` to many goals (the corners' distances found once)."""
        tree = self.tree(start)
        return lambda goal: None if tree is None else tree_distance(tree, goal, self.obstacles)


def drive_map(obstacles: list[Obstacle], room: Rect, half_width: float) -> DriveMap:
    grown = [o.grown(half_width) for o in obstacles]
    bounds = Rect(room.x0 + half_width, room.y0 + half_width, room.x1 - half_width, room.y1 - half_width)
    return DriveMap(grown, bounds, corner_graph(grown, bounds))


class World:
    """A scene in its own PyBullet client: DIRECT (no window), or with ``gui`` the PyBullet window
    (``DisplayError`` when there is no display to open it on). ``reachability`` says how the arm's
    reach is answered (``body.RobotBody``); ``reach_cache`` is the folder where its map and how each
    model rests (``calibration``) are cached (default ``cache.cache_folder()``). Without
    ``visuals`` the models' looks are not loaded (two thirds of the time the first world in a process
    takes to load): the world simulates the same, but cannot be pictured or shown."""

    def __init__(self, scene: Scene, gui: bool = False, *, reachability: Reachability | str = Reachability.MAP,
                 reach_cache: Path | None = None, visuals: bool = True) -> None:
        if reachability not in tuple(Reachability):
            raise ValueError(f"reachability: expected 'map' or 'ik', got {reachability!r}")
        reachability = Reachability(reachability)
        if gui and not visuals:
            raise ValueError("a world shown in a window needs its visuals")
        self.visuals = visuals
        if gui:
            problem = display_problem()
            if problem is not None:
                raise DisplayError(problem)
        self.scene = scene
        self.gui = gui
        self.client = connect(gui)
        self.cid = {"physicsClientId": self.client}
        self.steps = 0   # physics steps simulated since the last reset: the task tree's clock
        pb.setAdditionalSearchPath(pybullet_data.getDataPath(), **self.cid)
        pb.setGravity(0, 0, -9.81, **self.cid)
        # contact pairs sorted every step: in the order Bullet keeps them otherwise, which comes from the
        # runs this client made before, the solver gave a crowded run a few steps more or fewer
        pb.setPhysicsEngineParameter(deterministicOverlappingPairs=1, **self.cid)
        self.bodies: dict[str, Body] = {}
        self.by_id: dict[int, Body] = {}
        for f in scene.furniture:
            bid = self._load(f.model, f.pose, f.yaw, f.scale, fixed=True, what=f"furniture {f.name}")
            self._register(Body(f.name, bid, f.type, False, model=f.model))
        self.walls = walls(scene)
        self.wall_ids = [self._wall(w) for w in self.walls]
        # furniture has a fixed base and nothing moves it: its boxes are read once
        self.fixed_boxes: dict[int, Box] = {b.id: aabb(b.id, self.cid) for b in self.bodies.values()}
        # ... and their boxes in their own frames (a furniture may stand at any yaw)
        self.frames: dict[str, Turned] = {f.name: self._own_box(self.bodies[f.name].id, f.yaw) for f in scene.furniture}
        # ... and their tops in their own frames, measured before anything stands on them (parts of places)
        self.tops: dict[str, Top] = {b.name: top_of(self, b) for b in self.bodies.values()}
        for o in scene.objects:
            table = self.bodies[o.on]
            lo, hi = self.aabb(table.id)
            start = ((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, hi[2] + 0.2)
            bid = self._load(o.model, start, 0.0, o.scale, fixed=False, what=f"object {o.name}")
            self._register(Body(o.name, bid, o.type, True, o.color, o.on, o.model, o.mass, o.fragility))
        # people stand where a run puts them (``reset``); their bodies are not furniture or objects
        self.people: dict[str, int] = {
            p.name: self._load(p.model, (p.poses[0][0], p.poses[0][1], 0.0), p.poses[0][2], 1.0, fixed=True,
                               what=f"person {p.name}") for p in scene.people}
        self.links = {b.id: pb.getNumJoints(b.id, **self.cid) for b in self.bodies.values()}  # besides the base
        # a movable body's top in its own frame (a tray's ends and middle), measured with nothing near it
        self.own_tops: dict[str, Top] = {b.name: self._own_top(b) for b in self.bodies.values() if b.movable}
        self.dynamic_ids = [b.id for b in self.bodies.values()
                            if b.movable and pb.getDynamicsInfo(b.id, -1, **self.cid)[0] > 0]
        self.rest_offset: dict[str, float] = {}   # a movable body's name -> how far above a surface it rests
        self.soles: dict[str, list[tuple[float, float]]] = {}   # ... and where it touches the ground
        self.locations: dict[str, NamedLocation] = {}
        for loc in scene.locations:
            for named in self._expand_location(loc):
                self.locations[named.name] = named
        self.fixed_obstacles = [self.floor_shape(b.name) for b in self.bodies.values() if not b.movable] + self.walls
        (x0, x1), (y0, y1) = scene.room
        self.room = Rect(x0, y0, x1, y1)
        self._drives: dict[tuple[int, ...], tuple[list[Obstacle], DriveMap]] = {}
        self.obstacles, self.drive = self._drive_for(tuple(0 for _ in scene.people))
        self.robot = RobotBody(self.cid, scene.robot, source=scene.source, reachability=reachability,
                               cache=reach_cache, visuals=visuals)
        self._calibrate(reach_cache)
        self._saved = pb.saveState(**self.cid)

    # -- building ---------------------------------------------------------------------------
    def _load(self, model: str, pos: tuple, yaw: float, scale: float, fixed: bool, what: str) -> int:
        path = checked_model(self.scene.model_path(model), pybullet_data.getDataPath(), what, self.scene.source,
                             self.scene.folder)
        try:
            return pb.loadURDF(path, pos, yaw_quat(yaw), useFixedBase=fixed,
                               globalScaling=scale, flags=0 if self.visuals else pb.URDF_IGNORE_VISUAL_SHAPES,
                               **self.cid)
        except pb.error:
            raise SceneError(f"{self.scene.source}: {what}: cannot load model {model!r} "
                             f"(a pybullet_data model or a URDF path)") from None

    def _wall(self, r: Rect) -> int:
        """A wall as a fixed box body (the camera and the base's collision checks see it)."""
        half = ((r.x1 - r.x0) / 2, (r.y1 - r.y0) / 2, WALL_HEIGHT / 2)
        shape = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, **self.cid)
        visual = pb.createVisualShape(pb.GEOM_BOX, halfExtents=half, rgbaColor=(0.8, 0.8, 0.78, 1), **self.cid) \
            if self.visuals else -1
        centre = ((r.x0 + r.x1) / 2, (r.y0 + r.y1) / 2, WALL_HEIGHT / 2)
        return pb.createMultiBody(0, shape, visual, centre, **self.cid)

    def _own_box(self, bid: int, yaw: float) -> Turned:
        """The body's box in its own frame (its extents as it stands unturned), placed at its yaw."""
        pos, orn = self.pose(bid)
        pb.resetBasePositionAndOrientation(bid, pos, (0, 0, 0, 1), **self.cid)
        lo, hi = aabb(bid, self.cid)
        pb.resetBasePositionAndOrientation(bid, pos, orn, **self.cid)
        du, dv = (lo[0] + hi[0]) / 2 - pos[0], (lo[1] + hi[1]) / 2 - pos[1]
        c, s = math.cos(yaw), math.sin(yaw)
        return Turned(pos[0] + c * du - s * dv, pos[1] + s * du + c * dv, yaw, (hi[0] - lo[0]) / 2,
                      (hi[1] - lo[1]) / 2)

    def turned(self, name: str) -> Turned | None:
        """A furniture's own-frame box if it stands turned by other than a quarter turn (else its world
        box is its box: ``None``)."""
        frame = self.frames.get(name)
        if frame is None or abs((frame.yaw + math.pi / 4) % (math.pi / 2) - math.pi / 4) < 1e-3:
            return None
        return frame

    def floor_shape(self, name: str) -> Obstacle:
        """The floor a body takes: its box, turned as the furniture is turned."""
        frame = self.turned(name)
        return frame if frame is not None else self.footprint(self.bodies[name].id)

    def _drive_for(self, chosen: tuple[int, ...]) -> tuple[list[Obstacle], DriveMap]:
        """The obstacles and drive map with each person at their pose ``chosen[k]`` (built once per
        choice: a scene has few)."""
        found = self._drives.get(chosen)
        if found is None:
            people = [_person_rect(p, p.poses[k]) for p, k in zip(self.scene.people, chosen, strict=True)]
            obstacles = self.fixed_obstacles + people
            found = self._drives[chosen] = (obstacles, drive_map(obstacles, self.room,
                                                                 min(self.scene.robot.footprint) / 2))
        return found

    def _register(self, body: Body) -> None:
        self.bodies[body.name] = body
        self.by_id[body.id] = body

    def _expand_location(self, loc: NamedLocation | PlacesAlong) -> list[NamedLocation]:
        if isinstance(loc, NamedLocation):
            return [loc]
        table = self.bodies[loc.table]
        lo, hi = self.aabb(table.id)
        frame = self.turned(table.name)
        if frame is not None:   # in the table's own frame
            half, yaw, centre = (frame.hu, frame.hv), frame.yaw, (frame.cx, frame.cy)
            if half[1] > half[0]:
                half, yaw = (half[1], half[0]), yaw + math.pi / 2
            return places_along(loc, centre, half, hi[2], yaw)
        half = ((hi[0] - lo[0]) / 2, (hi[1] - lo[1]) / 2)
        yaw = 0.0
        if half[1] > half[0]:  # the long side runs along y
            half, yaw = (half[1], half[0]), math.pi / 2
        return places_along(loc, ((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2), half, hi[2], yaw)

    def _calibrate(self, cache: Path | None) -> None:
        """How far above a surface each movable body's origin rests, and its sole, as its model at its
        scale rests (``calibration``: measured once per model and scale)."""
        movable = [(b, (b.model, self._scale(b))) for b in self.bodies.values() if b.movable]
        models = {m: b for b, m in movable}
        found = rests({m: (self.scene.model_path(m[0]), b.id) for m, b in models.items()}, self.cid, cache)
        for b, m in movable:
            rest = found[m]
            self.rest_offset[b.name] = rest.offset
            self.soles[b.name] = list(rest.sole)

    def _scale(self, body: Body) -> float:
        return next((o.scale for o in self.scene.objects if o.name == body.name), 1.0)

    # -- runs -----------------------------------------------------------------------------------
    def reset(self, seed: int) -> RunState:
        """Restore the built scene and randomize the objects' poses for ``seed``."""
        pb.restoreState(self._saved, **self.cid)
        self._forget_contacts()
        self.steps = 0
        state = RunState(random.Random(seed))
        placed: dict[str, list[tuple[float, float, float]]] = {}
        for o in self.scene.objects:
            body = self.bodies[o.name]
            table = self.bodies[o.on]
            lo, hi = self.aabb(table.id)
            cx, cy = (lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2
            radius = self.radius(body.id)
            others = placed.setdefault(o.on, [])
            frame = self.turned(o.on)
            for _ in range(500):
                if frame is not None:   # the region is in the support's own frame
                    u, v = state.rng.uniform(*o.region[0]), state.rng.uniform(*o.region[1])
                    x, y = frame.world(u, v)
                    fits = frame.grown(-radius).contains((x, y), eps=0.0)
                else:
                    x = cx + state.rng.uniform(*o.region[0])
                    y = cy + state.rng.uniform(*o.region[1])
                    fits = lo[0] + radius <= x <= hi[0] - radius and lo[1] + radius <= y <= hi[1] - radius
                if fits and all(math.dist((x, y), (px, py)) > radius + pr + 0.01 for px, py, pr in others):
                    break
            else:
                raise SceneError(f"{self.scene.source}: objects: no room for {o.name} on {o.on}")
            others.append((x, y, radius))
            yaw = state.rng.uniform(*o.yaw) if o.yaw[1] > o.yaw[0] else o.yaw[0]
            # on the support's surface where it is (a ray), as a placed object is put: its box's top
            # lies a collision margin above it, and an object put there would hang a millimetre high
            surface = self.surface_z(table.id, x, y)
            z = (hi[2] if surface is None else surface) + self.rest_offset[body.name]
            self.set_pose(body.id, (x, y, z), yaw_quat(yaw))
        if self.scene.people:   # where each person is in this run (a draw of its own: objects keep theirs)
            pick = random.Random(f"people-{seed}")
            chosen = tuple(pick.randrange(len(p.poses)) for p in self.scene.people)
            for p, k in zip(self.scene.people, chosen, strict=True):
                px, py, pyaw = p.poses[k]
                state.people[p.name] = (px, py, pyaw)
                self.set_pose(self.people[p.name], (px, py, 0.0), yaw_quat(pyaw))
            self.obstacles, self.drive = self._drive_for(chosen)
        self.robot.reset()
        return state

    def _forget_contacts(self) -> None:
        """Drop the contact points Bullet keeps from step to step (they warm-start its solver and survive
        ``restoreState``): with every movable body far from everything, a collision pass forgets them,
        so that a run depends on its seed alone, not on the runs this client made before it."""
        movable = [b.id for b in self.bodies.values() if b.movable]
        poses = [self.pose(i) for i in movable]
        self._park(movable)
        pb.performCollisionDetection(**self.cid)
        for i, (pos, orn) in zip(movable, poses):
            pb.resetBasePositionAndOrientation(i, pos, orn, **self.cid)

    def _park(self, ids: list[int]) -> None:
        """Put bodies far from everything and from each other: out of every contact."""
        for k, i in enumerate(ids):
            pb.resetBasePositionAndOrientation(i, (1000.0 + 10.0 * k, 1000.0, 1000.0), (0, 0, 0, 1), **self.cid)

    # -- queries ------------------------------------------------------------------------------------
    def aabb(self, bid: int) -> Box:
        box = self.fixed_boxes.get(bid)
        return box if box is not None else aabb(bid, self.cid, self.links.get(bid))

    def footprint(self, bid: int) -> Rect:
        lo, hi = self.aabb(bid)
        return Rect(lo[0], lo[1], hi[0], hi[1])

    def radius(self, bid: int) -> float:
        """Half the larger horizontal extent (a circle that holds the body in any yaw)."""
        lo, hi = self.aabb(bid)
        return math.hypot(hi[0] - lo[0], hi[1] - lo[1]) / 2

    def pose(self, bid: int) -> Pose:
        return pb.getBasePositionAndOrientation(bid, **self.cid)  # type: ignore[return-value]

    def set_pose(self, bid: int, pos: tuple, orn: tuple) -> None:
        """Put a body at a pose, at rest (Bullet zeroes a multibody's base velocity as it resets the pose;
        every body here is one, and a test checks it)."""
        pb.resetBasePositionAndOrientation(bid, pos, orn, **self.cid)

    def grasp_point(self, bid: int) -> tuple[float, float, float]:
        """Where the gripper takes a body: above the middle of its extent, 1 cm below its top."""
        lo, hi = self.aabb(bid)
        return ((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, hi[2] - 0.01)

    def top(self, bid: int) -> float:
        return self.aabb(bid)[1][2]

    def surface_z(self, support: int, x: float, y: float) -> float | None:
        """The height of ``support``'s top surface at (x, y) (a downward ray), or ``None`` if off it."""
        top = self.top(support)
        hits = pb.rayTestBatch([(x, y, top + 0.05)], [(x, y, top - 0.6)], **self.cid)
        for hit in hits:
            if hit[0] == support:
                return hit[3][2]
        return None

    def children(self, state: RunState, name: str) -> list[str]:
        """What rests on ``name``, transitively."""
        out = []
        for child, parent in state.attached.items():
            if parent == name:
                out.append(child)
                out.extend(self.children(state, child))
        return out

    def _own_top(self, body: Body) -> Top:
        """``body``'s top relative to its own pose (offsets in its frame), measured lifted clear of
        everything and put back where it was."""
        pos, orn = self.pose(body.id)
        lifted = (pos[0], pos[1], pos[2] + 10.0)
        self.set_pose(body.id, lifted, (0.0, 0.0, 0.0, 1.0))
        try:
            t = top_of(self, body)
        finally:
            self.set_pose(body.id, pos, orn)
        return Top(t.x - lifted[0], t.y - lifted[1], t.yaw, t.half_u, t.half_v, t.z - lifted[2])

    def top_now(self, name: str) -> Top:
        """The top of ``name`` where it stands now: a furniture's as measured, a movable body's
        (a tray's) moved with it."""
        own = self.own_tops.get(name)
        if own is None:
            return self.tops[name]
        (x, y, z), orn = self.pose(self.bodies[name].id)
        yaw = pb.getEulerFromQuaternion(orn)[2]
        c, s = math.cos(yaw), math.sin(yaw)
        return Top(x + c * own.x - s * own.y, y + s * own.x + c * own.y, yaw + own.yaw, own.half_u, own.half_v,
                   z + own.z)

    def resting_on(self, name: str) -> set[str]:
        """Everything ``name`` stands on now, directly or through what carries it (a cup on the tray on
        the table is on both): the bodies under its centre whose top is at its bottom (a tray's rim may
        be up to 6 cm above the floor a cup stands on)."""
        body = self.bodies[name]
        (x, y, _), _ = self.pose(body.id)
        bottom = self.aabb(body.id)[0][2]
        out = set()
        for other in self.bodies.values():
            if other.id == body.id:
                continue
            lo, hi = self.aabb(other.id)
            if lo[0] <= x <= hi[0] and lo[1] <= y <= hi[1] and hi[2] - 0.06 <= bottom <= hi[2] + 0.03:
                out.add(other.name)
        return out

    def settle(self, bid: int, max_steps: int = 120) -> tuple[float, float]:
        """Simulate until ``bid`` is at rest; return how far it moved (m) and tilted (rad).

        Only ``bid`` and the objects it may touch are simulated: those whose boxes come within ``NEAR``
        of its box, or of one of theirs. The others rest where they are: they wait far apart, out of
        every contact, and are put back afterwards (contacts of resting objects were most of the cost
        of a step on a crowded table, for nothing)."""
        (p0, o0) = self.pose(bid)
        near = self._near(bid)
        resting = [(i, self.pose(i)) for i in self.dynamic_ids if i not in near]
        hide = self.gui and bool(resting)   # a window is not to show them leave and come back
        if hide:
            pb.configureDebugVisualizer(pb.COV_ENABLE_RENDERING, 0, **self.cid)
        self._park([i for i, _ in resting])
        rest = 0
        try:
            for _ in range(max_steps):
                pb.stepSimulation(**self.cid)
                self.steps += 1
                v, w = pb.getBaseVelocity(bid, **self.cid)
                if math.hypot(*v) < 0.005 and math.hypot(*w) < 0.05:
                    rest += 1
                    if rest >= 3:
                        break
                else:
                    rest = 0
        finally:
            for i, (pos, orn) in resting:
                self.set_pose(i, pos, orn)
            if hide:
                pb.configureDebugVisualizer(pb.COV_ENABLE_RENDERING, 1, **self.cid)
        (p1, o1) = self.pose(bid)
        tilt = _tilt(o1)
        return math.dist(p0, p1), max(0.0, tilt - _tilt(o0))

    def _near(self, bid: int) -> set[int]:
        """``bid`` and the objects whose boxes come within ``NEAR`` of its box, or of one of theirs."""
        boxes = {i: self.aabb(i) for i in self.dynamic_ids if i != bid}
        near, todo = {bid}, [self.aabb(bid)]
        while todo:
            lo, hi = todo.pop()
            for other, (olo, ohi) in list(boxes.items()):
                if (olo[0] - NEAR <= hi[0] and lo[0] - NEAR <= ohi[0] and olo[1] - NEAR <= hi[1]
                        and lo[1] - NEAR <= ohi[1] and olo[2] - NEAR <= hi[2] and lo[2] - NEAR <= ohi[2]):
                    near.add(other)
                    todo.append(boxes.pop(other))
        return near

    # -- rooms and people ---------------------------------------------------------------------------
    def room_of(self, x: float, y: float) -> str | None:
        """The name of the room the floor point (x, y) is in (``None``: in none, or no rooms)."""
        room = self.scene.room_at(x, y)
        return None if room is None else room.name

    def room_of_body(self, name: str) -> str | None:
        """The room an object or a furniture stands in now."""
        (x, y, _), _ = self.pose(self.bodies[name].id)
        return self.room_of(x, y)

    def person(self, name: str) -> Person:
        """The scene's person by name or alias (``me``: the speaker); ``KeyError`` if none."""
        person = self.scene.person(name)
        if person is None:
            raise KeyError(name)
        return person

    def person_pose(self, state: RunState, name: str) -> tuple[float, float, float]:
        """Where the person stands in this run (x, y, yaw)."""
        person = self.person(name)
        return state.people.get(person.name, person.poses[0])

    def person_body_pose(self, name: str) -> tuple[float, float, float]:
        """Where the person's body stands now (x, y, yaw), as the last reset put it."""
        (x, y, _), (qx, qy, qz, qw) = self.pose(self.people[self.person(name).name])
        return (x, y, math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz)))

    def person_room(self, state: RunState, name: str) -> str | None:
        """The room the person is in, in this run."""
        x, y, _ = self.person_pose(state, name)
        return self.room_of(x, y)

    def person_where_expected(self, state: RunState, name: str) -> bool:
        """Is the person in the room the scene says the instructions assume (always, without one)?"""
        person = self.person(name)
        return person.room is None or self.person_room(state, name) == person.room

    def handover_point(self, state: RunState, name: str) -> tuple[float, float, float]:
        """Where an object is handed to the person: ``HANDOVER_REACH`` in front of them, at hand height."""
        x, y, yaw = self.person_pose(state, name)
        return (x + HANDOVER_REACH * math.cos(yaw), y + HANDOVER_REACH * math.sin(yaw), HANDOVER_HEIGHT)

    def handover_reachable(self, state: RunState, name: str, base: tuple[float, float, float] | None = None) -> bool:
        """Can the arm reach the person's hand-over point from ``base`` (default: where the robot stands)?"""
        return self.robot.reachable_from(self.robot.pose if base is None else base, self.handover_point(state, name))

    def person_visible(self, state: RunState, name: str, base: tuple[float, float, float] | None = None,
                       fov: float = math.radians(60)) -> bool:
        """Would the robot's camera see the person (their chest) from ``base`` (default: where it stands)?"""
        person = self.person(name)
        x, y, yaw = self.robot.pose if base is None else base
        px, py, _ = self.person_pose(state, name)
        bearing = math.atan2(py - y, px - x)
        if abs((bearing - yaw + math.pi) % (2 * math.pi) - math.pi) > fov:
            return False
        bid = self.people[person.name]
        lo, hi = aabb(bid, self.cid)
        centre = ((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, min(EYES, (lo[2] + hi[2]) / 2 + 0.3))
        hit = pb.rayTest((x, y, EYES), centre, **self.cid)[0][0]
        return hit in (bid, self.robot.arm, self.robot.base)

    def close(self) -> None:
        if pb.isConnected(self.client):
            pb.disconnect(self.client)


def _person_rect(person: Person, pose: tuple[float, float, float]) -> Rect:
    """The floor a person standing at ``pose`` takes (a circle's box: they may turn)."""
    x, y, _ = pose
    r = 0.3
    return Rect(x - r, y - r, x + r, y + r)


def _tilt(orn: tuple[float, float, float, float]) -> float:
    """The angle between the body's up axis and the world's."""
    x, y, z, w = orn
    up_z = 1 - 2 * (x * x + y * y)
    return math.acos(max(-1.0, min(1.0, up_z)))
