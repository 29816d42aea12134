"""Projection: the light-weight simulation backend of the robot interface (section 2.3).

The base teleports (the distance it would have driven is the collision-free path length), the arm snaps
to IK solutions, physics runs only to check that a placed object is stable, and designators are
resolved against what the robot perceives. One ``Projection`` is one run on a restored ``World``: it
acts (``Robot``), asking a ``Resolution`` what designators denote and ``Carrying`` to move what the
gripper holds, and tells its observers (metrics) what it did.
"""

from __future__ import annotations

import math
import random
from collections.abc import Sequence
from typing import Any

from semplan.lisp.errors import failure
from semplan.lisp.printer import to_string
from semplan.lisp.types import Designator, Symbol
from semplan.plan.manner import Manner
from semplan.plan.robot import Acted
from semplan.world.simulation.body import HOME
from semplan.world.simulation.carrying import Carrying
from semplan.world.simulation.events import RunObserver
from semplan.world.simulation.grip import breaks, grip_force, slips
from semplan.world.simulation.world import Body, RunState, World, yaw_quat
from semplan.world.spatial.costmap import BaseCosts, base_generator
from semplan.world.spatial.locations import kind_of, own_half_extents, person_named, placement_generator
from semplan.world.spatial.resolution import Resolution
from semplan.world.views.live import LiveView

HEARING = 3.0           # m: how near a person must be to hear what the robot says (in the same room)
UNSTABLE_MOVE = 0.005   # m
UNSTABLE_TILT = 0.15    # rad
TRAY_TRIP = 0.5         # m a tray moves for a trip to count


class Projection:
    """Implements ``semplan.plan.robot.Robot`` in a ``World``, for one seeded run; ``observers`` are
    told each event (``semplan.world.simulation.events.RunObserver``); ``view`` is the GUI following the run."""

    def __init__(self, world: World, seed: int, *, max_rejections: int = 30,
                 preferred: dict[str, list[tuple[float, float, float]]] | None = None,
                 view: LiveView | None = None, observers: Sequence[RunObserver] = ()) -> None:
        self.world = world
        self.view = view
        self.state: RunState = world.reset(seed)
        self.carrying = Carrying(world, self.state)
        self.resolution = Resolution(world, self.state, self.carrying, max_rejections, preferred)
        self.observers = tuple(observers)
        self.tray_picked_at: tuple[float, float] | None = None
        self.seen_people: set[str] = set()   # the people the camera has found in this run
        self.grips = random.Random(f"grip-{seed}")   # each grasp's force: a stream of its own
        for o in self.observers:
            o.started(world.robot.pose)

    def go_to(self, location: Designator, manner: Manner) -> Acted:
        costs = BaseCosts.of(manner)
        res = self.resolution
        self._expect_person(location, manner)
        sols, index = res.solutions_of(location, lambda: base_generator(res, location, costs))
        sample = sols.get(index)
        if sample is None:
            if kind_of(location, "go-to")[0] in ("name", "pose"):
                raise failure("navigation-pose-unreachable", location,
                              message="go-to: the base does not fit there")
            raise failure("desig-not-resolved", location,
                          message=f"go-to: no base pose found ({res.max_rejections} samples rejected)")
        x, y, _, yaw = sample
        start = self.world.robot.pose
        if (x, y, yaw) != start:   # a location the robot already satisfies: it does not move
            self._hold_on(location)
            path = self.world.drive.path(start[:2], (x, y))
            if path is None:
                raise failure("navigation-pose-unreachable", location, message="go-to: no collision-free path")
            for o in self.observers:
                o.drove(path)
            if self.view is not None:
                self.view.drive(path, start, (x, y, yaw), self.carrying.carry_to)
            self.carrying.carry_to((x, y, yaw))
        pose = (round(x, 4), round(y, 4), round(yaw, 4))
        return Acted((Symbol("pose"), *pose), (Designator("a", Symbol("location"), ((Symbol("pose"), pose),)),))

    def perceive(self, obj: Designator) -> Acted:
        if obj.kind == Symbol("person"):
            return self.perceive_person(obj)
        res = self.resolution
        body = res.resolve_object(obj, visible_only=True)
        if not res.visible(body):
            raise failure("perception-object-not-found", obj, message=f"perceive: {body.name} is not in view")
        for o in self.observers:
            o.perceived(body.name, obj)
        resolved = res.resolved_object(obj, body)
        return Acted(resolved, (resolved,))

    def pick(self, obj: Designator, manner: Manner) -> Acted:
        res, carrying = self.resolution, self.carrying
        body = res.resolve_object(obj)
        world, robot = self.world, self.world.robot
        if self.state.held == body.name:   # already in the hand: nothing to do
            resolved = res.resolved_object(obj, body)
            return Acted(resolved, (resolved,))
        if self.state.held is not None:
            raise failure("gripping-failed", obj, message=f"pick: the gripper already holds {self.state.held}")
        if not body.movable:
            raise failure("gripping-failed", obj, message=f"pick: {body.name} cannot be lifted")
        (ox, oy, _), _ = world.pose(body.id)
        if not robot.reach(world.grasp_point(body.id)):
            raise failure("manipulation-pose-unreachable", obj, message=f"pick: {body.name} is out of reach")
        force = grip_force(manner.grasp_strength, self.grips)
        if body.name in self.state.broken:
            raise failure("object-broken", obj, message=f"pick: {body.name} is broken")
        if breaks(force, body.fragility):
            self.state.broken.add(body.name)
            for o in self.observers:
                o.broke(body.name, force)
            raise failure("object-broken", obj, message=f"pick: a grasp of force {force:.2f} broke {body.name} "
                                                        f"(fragility {body.fragility:g})")
        carrying.take(body)
        self.state.grip = force
        if body.type == "tray":
            self.tray_picked_at = (ox, oy)
        before = carrying.moving(body.name) if self.view is not None else {}
        robot.set_joints(HOME)
        carrying.follow()
        if self.view is not None:   # shown gliding into the gripper, then put exactly where it was put
            self.view.glide(before, carrying.moving(body.name))
            carrying.follow()
        for o in self.observers:
            o.picked(body.name, manner)
        resolved = res.resolved_object(obj, body)
        return Acted(resolved, (resolved,))

    def _hold_on(self, location: Designator) -> None:
        """Before the base drives with something in the gripper: a grasp too weak for the load (what it
        holds and what stands on that) lets it slip; it falls to the floor in front of the base."""
        held = self.state.held
        if held is None:
            return
        world = self.world
        load = [held, *world.children(self.state, held)]
        mass = sum(world.bodies[n].mass for n in load)
        if not slips(self.state.grip, mass):
            return
        body = world.bodies[held]
        x, y, yaw = world.robot.pose
        ahead = max(world.scene.robot.footprint) / 2 + world.radius(body.id) + 0.05
        spots = [(x + ahead * math.cos(yaw + turn), y + ahead * math.sin(yaw + turn))
                 for turn in (0.0, math.pi / 2, -math.pi / 2, math.pi)]
        fx, fy = next((p for p in spots if not any(o.contains(p, eps=0.0) for o in world.obstacles)), spots[0])
        self.carrying.release(body, (fx, fy, world.rest_offset.get(held, 0.0)), self.carrying.object_yaw(body))
        self.carrying.bring_children(held)
        self.world.robot.set_joints(HOME)
        for o in self.observers:
            o.dropped(held, self.state.grip)
        raise failure("object-dropped", Symbol(held),
                      message=f"go-to: {held} ({mass:.2f} kg with its load) slipped from a grasp of force "
                              f"{self.state.grip:.2f}")

    def place(self, obj: Designator, location: Designator, manner: Manner) -> Acted:
        res, carrying = self.resolution, self.carrying
        body = res.resolve_object(obj)
        world, robot = self.world, self.world.robot
        if self.state.held != body.name:
            raise failure("manipulation-failure", obj, message=f"place: not holding {body.name}")
        candidates = manner.base_candidates
        sols, index = res.solutions_of(location, lambda: placement_generator(res, location, body, candidates))
        unreachable = 0
        while True:
            sample = sols.get(index)
            if sample is None:
                if unreachable:
                    raise failure("manipulation-pose-unreachable", location,
                                  message=f"place: every place found for {body.name} is out of reach")
                raise failure("desig-not-resolved", location, message=f"place: no free place for {body.name}")
            pos = carrying.rest_pose(body, sample)
            if robot.reach(carrying.grip_for(pos, sample[3])):
                break
            unreachable += 1
            index += 1
            if unreachable >= res.max_rejections:
                raise failure("manipulation-pose-unreachable", location,
                              message=f"place: {location} is out of reach from here")
        res.settle_on(location, sols, index)
        before = carrying.moving(body.name) if self.view is not None else {}
        support = carrying.release(body, pos, sample[3])
        if support is not None and world.bodies[support].type == "tray":
            pose = carrying.relative_pose(body, world.bodies[support])
            for o in self.observers:
                o.loaded(body.name, support, pose)
        children = world.children(self.state, body.name)
        carrying.bring_children(body.name)   # what rested on it comes along to the new place
        if body.type == "tray" and children and self.tray_picked_at is not None \
                and math.dist(self.tray_picked_at, pos[:2]) > TRAY_TRIP:
            for o in self.observers:
                o.carried(body.name, children)
        robot.set_joints(HOME)
        if self.view is not None:   # shown gliding there, then put exactly where it was put
            after = carrying.moving(body.name)
            self.view.glide({b: p for b, p in before.items() if b in after}, after)
            world.set_pose(body.id, pos, yaw_quat(sample[3]))
            carrying.bring_children(body.name)
        for o in self.observers:
            o.placed(body.name)
        _check_stable(world, body, children)
        (x, y, z), _ = world.pose(body.id)
        where = Designator("a", Symbol("location"), ((Symbol("pose"), (round(x, 3), round(y, 3), round(z, 3))),))
        return Acted(where, (res.resolved_object(obj, body), where))

    def turn_held(self, obj: Designator, across: Designator) -> Acted:
        """Turn the held ``obj`` about the vertical so that its longer side (a cup's handle) lies across
        the longer side of ``across`` (the tray it is to be packed on), by the smaller of the two turns
        that do it: things packed side by side along a narrow tray then take least of its length."""
        res, world = self.resolution, self.world
        body = res.resolve_object(obj)
        if self.state.held != body.name:
            raise failure("manipulation-failure", obj, message=f"turn-held: not holding {body.name}")
        holder = res.resolve_object(across)
        hu, hv = own_half_extents(world, holder)
        long_axis = self.carrying.object_yaw(holder) + (0.0 if hu >= hv else math.pi / 2)
        ou, ov = own_half_extents(world, body)
        yaw = long_axis + math.pi / 2 - (0.0 if ou >= ov else math.pi / 2)
        now = self.carrying.object_yaw(body)
        yaw = min((yaw, yaw + math.pi), key=lambda y: abs(math.remainder(y - now, 2 * math.pi)))
        self.carrying.turn_to(body, math.remainder(yaw, 2 * math.pi))
        resolved = res.resolved_object(obj, body)
        return Acted(resolved, (resolved, res.resolved_object(across, holder)))

    # -- the home: people, speech and looking at a place (plan.robot.HomeRobot) -------------------------
    def _expect_person(self, location: Designator, manner: Manner) -> None:
        """Going near a person the camera has not found yet is going where the scene expects them: if they
        are not in that room, the robot goes there, does not find them (``person-not-found``)."""
        props = location.properties
        if len(props) != 1 or props[0][0].name != "near":
            return
        who = props[0][1]
        if type(who) is Designator and who.kind == Symbol("person") and person_named(self.resolution, who) is None:
            # "the person in the bedroom", not seen yet: go into that room and look for them there
            room = who.get("in")
            if room is None:
                raise failure("person-not-found", who, message="go-to: near whom? no one has been seen yet")
            self.go_to(Designator("a", Symbol("location"), ((Symbol("in"), room),)), manner)
            self.perceive_person(who)
            return
        name = person_named(self.resolution, who)
        if name is None or name in self.seen_people or self.world.person_where_expected(self.state, name):
            return
        room = self.world.person(name).room
        self.go_to(Designator("a", Symbol("location"), ((Symbol("in"), Symbol(str(room))),)), manner)
        raise failure("person-not-found", props[0][1], message=f"go-to: {name} is not in the {room}")

    def perceive_person(self, who: Any) -> Acted:
        """Look around for a person: by name (a name, an alias, ``me``, or ``(a person (name N))``), or
        anyone in a room (``(a person (in ROOM))``); their pose, or ``person-not-found``. The first one
        seen is the one a designator stands for from now on."""
        world, state = self.world, self.state
        bound = state.bindings.get(id(who)) if type(who) is Designator else None
        described = type(who) is Designator and who.get("name") is None
        name = bound[1] if bound is not None else None if described else self._person(who)
        where = who.get("in") if type(who) is Designator else None
        room = self.resolution.room_meant(where) if where is not None else None
        if name is not None:
            people = [name]
        else:
            people = [p.name for p in world.scene.people if room is None or world.person_room(state, p.name) == room]
        seen = [p for p in people if world.person_visible(state, p, fov=math.pi)]   # it looks around
        if not seen:
            what = name or (f"anyone in the {room}" if room else "anyone")
            raise failure("person-not-found", who, message=f"perceive: {what} not seen from here")
        self.seen_people.add(seen[0])
        if type(who) is Designator:
            state.bindings[id(who)] = (who, seen[0])
            for o in self.observers:
                o.perceived(seen[0], who)
        x, y, yaw = world.person_pose(state, seen[0])
        resolved = Designator("a", Symbol("person"), ((Symbol("name"), Symbol(seen[0])),
                                                      (Symbol("pose"), (round(x, 3), round(y, 3), round(yaw, 3)))))
        state.bindings[id(resolved)] = (resolved, seen[0])
        return Acted(resolved, (resolved,))

    def say(self, text: str) -> Acted:
        """Say ``text``: heard by the people within ``HEARING`` of the robot, in its room."""
        world, state = self.world, self.state
        x, y, _ = world.robot.pose
        here = world.room_of(x, y)
        hearers = tuple(p.name for p in world.scene.people
                        if math.dist(world.person_pose(state, p.name)[:2], (x, y)) <= HEARING
                        and world.person_room(state, p.name) == here)
        for o in self.observers:
            o.said(text, hearers)
        return Acted(text, (text,))

    def hand_over(self, obj: Designator, person: Any, manner: Manner | None = None) -> Acted:
        """Give the held object to the person: they must be in view and their hand-over point within
        the arm's reach from where the base stands (``go-to (a location (near PERSON))`` first); the
        object is theirs then (held at their hand-over point, out of the gripper)."""
        res, world, state = self.resolution, self.world, self.state
        body = res.resolve_object(obj)
        bound = state.bindings.get(id(person)) if type(person) is Designator else None
        name = bound[1] if bound is not None else self._person(person)
        if state.held != body.name:
            raise failure("manipulation-failure", obj, message=f"hand-over: not holding {body.name}")
        if not world.person_visible(state, name):
            raise failure("person-not-found", person, message=f"hand-over: {name} is not in view here")
        point = world.handover_point(state, name)
        if not world.robot.reach(point):
            raise failure("manipulation-pose-unreachable", person,
                          message=f"hand-over: {name}'s hand is out of reach from here")
        self.carrying.follow()
        pos = (point[0], point[1], point[2] - (world.top(body.id) - world.pose(body.id)[0][2]))
        self.carrying.release(body, pos, self.carrying.object_yaw(body))
        self.carrying.bring_children(body.name)
        state.handed[body.name] = name
        world.robot.set_joints(HOME)
        for o in self.observers:
            o.handed(body.name, name)
        resolved = res.resolved_object(obj, body)
        return Acted(resolved, (resolved, Symbol(name)))

    def perceive_all(self, desig: Designator) -> Acted:
        """The objects ``desig`` describes that the camera sees from here, looking around, each by type,
        colour and name (what a question about a place is answered from)."""
        res = self.resolution
        described = Designator(desig.article, desig.kind, tuple(p for p in desig.properties if p[0].name != "quantity"))
        x, y, yaw = self.world.robot.pose
        around = [(x, y, yaw + k * math.pi / 3) for k in range(6)]   # it looks around, as in a room
        seen = [b for b in res.matching(described) if b.movable and any(res.visible_from(a, b) for a in around)]
        out = []
        for b in seen:
            for o in self.observers:
                o.perceived(b.name, desig)
            props = ((Symbol("type"), Symbol(b.type)),) + (((Symbol("color"), Symbol(b.color)),) if b.color else ()) \
                + ((Symbol("name"), Symbol(b.name)),)
            out.append(Designator("an", Symbol("object"), props))
        return Acted(tuple(out), (desig,))

    def _person(self, person: Any) -> str:
        value = person.get("name") if type(person) is Designator else person
        found = self.world.scene.person(value.name if isinstance(value, Symbol) else str(value))
        if found is None:
            known = ", ".join(p.name for p in self.world.scene.people) or "the scene has nobody"
            raise failure("designator-error", person, message=f"no person {to_string(person)} (people: {known})")
        return found.name

    def holding(self) -> Any:
        if self.state.held is None:
            return ()
        return Designator("an", Symbol("object"), ((Symbol("name"), Symbol(self.state.held)),))

    def robot_pose(self) -> Any:
        x, y, yaw = self.world.robot.pose
        return (round(x, 4), round(y, 4), round(yaw, 4))

    def reference(self, location: Designator, obj: Designator | None, manner: Manner) -> Any:
        """Resolve ``location`` now: a place for ``obj``, or (without ``obj``) a base pose."""
        res = self.resolution
        costs = BaseCosts.of(manner)
        if obj is None:
            sols, index = res.solutions_of(location, lambda: base_generator(res, location, costs))
        else:
            body = res.resolve_object(obj)
            sols, index = res.solutions_of(location,
                                           lambda: placement_generator(res, location, body, costs.candidates))
        sample = sols.get(index)
        if sample is None:
            raise failure("desig-not-resolved", location,
                          message=f"reference: no solution ({res.max_rejections} samples rejected)")
        return tuple(round(v, 4) for v in sample)

    def next_solution(self, location: Designator) -> Designator:
        return self.resolution.next_solution(location)


def _check_stable(world: World, body: Body, children: list[str]) -> None:
    """Switch physics on briefly: the placed object (or, if it is static, what it carries) must stay put."""
    dynamic = world.dynamic_ids
    checked = [body] if body.id in dynamic else [b for b in (world.bodies[n] for n in children) if b.id in dynamic]
    for b in checked:
        with world.robot.stowed():
            moved, tilted = world.settle(b.id)
        if moved > UNSTABLE_MOVE or tilted > UNSTABLE_TILT:
            raise failure("object-unstable", Symbol(b.name),
                          message=f"place: {b.name} moved {moved * 1000:.0f} mm, tilted {tilted:.2f} rad")
