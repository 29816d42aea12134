"""Carrying: what the gripper holds, what rests on what, and moving it all with the robot.

The gripper keeps the grasp (the object's pose in the gripper's frame) from the moment of the pick;
what stands on a carried object (cups on the tray) keeps its pose relative to what carries it. A held
object is kept as level as it stood when picked (it turns with the wrist about the vertical only: the
arm's IK, ~1 cm and a few degrees off, must not tip a carried tray and what stands on it). Objects
are put down the way they were picked up.
"""

from __future__ import annotations

import math
from typing import Any

from semplan.world.simulation.bullet import pb
from semplan.world.simulation.world import Body, RunState, World, yaw_quat


class Carrying:
    """The carrying bookkeeping of one run in ``world`` (its ``state`` says who holds and carries what)."""

    def __init__(self, world: World, state: RunState) -> None:
        self.world = world
        self.state = state
        self.grasp: tuple[Any, Any] | None = None          # the held object's pose in the gripper's frame
        self.relative: dict[str, tuple[Any, Any]] = {}     # a carried child's pose in its parent's frame
        self.picked_yaw: dict[str, float] = {}
        self.upright: dict[str, Any] = {}   # a held object's orientation when picked, its heading taken out

    def carried_ids(self) -> set[int]:
        """The bodies the gripper moves: what it holds and what rests on that."""
        held = self.state.held
        if held is None:
            return set()
        names = [held] + self.world.children(self.state, held)
        return {self.world.bodies[n].id for n in names}

    def object_yaw(self, body: Body) -> float:
        """``body``'s heading (while held: the heading it had when picked up)."""
        if body.name in self.picked_yaw and self.state.held == body.name:
            return self.picked_yaw[body.name]
        return _yaw(self.world.pose(body.id)[1])

    def turn_to(self, body: Body, yaw: float) -> None:
        """Turn the held ``body`` about the vertical through it to heading ``yaw`` (the wrist turns): it
        is put down facing that way from now on."""
        world = self.world
        gpos, gorn = world.robot.gripper()
        pos, orn = world.pose(body.id)
        turn = yaw_quat(yaw - self.object_yaw(body))
        _, turned = pb.multiplyTransforms((0.0, 0.0, 0.0), turn, (0.0, 0.0, 0.0), orn)
        inv = pb.invertTransform(gpos, gorn)
        self.grasp = pb.multiplyTransforms(*inv, pos, turned)
        self.picked_yaw[body.name] = yaw
        self.follow()

    def take(self, body: Body) -> None:
        """The gripper, at ``body``'s grasp point now, holds it (and what rests on it comes along)."""
        world = self.world
        gpos, gorn = world.robot.gripper()
        inv = pb.invertTransform(gpos, gorn)
        self.grasp = pb.multiplyTransforms(*inv, *world.pose(body.id))
        self.picked_yaw[body.name] = self.object_yaw(body)
        _, orn = world.pose(body.id)
        self.upright[body.name] = pb.multiplyTransforms((0.0, 0.0, 0.0), yaw_quat(-_yaw(orn)), (0.0, 0.0, 0.0), orn)[1]
        self.state.taken_from[body.name] = frozenset(world.resting_on(body.name))
        self.state.attached.pop(body.name, None)
        self.remember_children(body.name)
        self.state.held = body.name

    def release(self, body: Body, pos: tuple[float, float, float], yaw: float) -> str | None:
        """Put the held ``body`` at ``pos`` facing ``yaw``, with what rests on it; returns the movable
        object it now stands on (the tray), if any."""
        self.remember_children(body.name)
        self.world.set_pose(body.id, pos, yaw_quat(yaw))
        support = self.support_at(body)
        self.state.held = None
        self.grasp = None
        if support is not None:
            self.state.attached[body.name] = support
        return support

    def carry_to(self, pose: tuple[float, float, float]) -> None:
        """Put the base at ``pose``, with what it carries."""
        self.world.robot.teleport(pose)
        self.follow()

    def moving(self, name: str) -> dict[int, tuple]:
        """The poses of ``name`` and of what rests on it (what a pick or place moves)."""
        world = self.world
        return {world.bodies[n].id: world.pose(world.bodies[n].id)
                for n in [name, *world.children(self.state, name)]}

    def bring_children(self, name: str) -> None:
        """Put what rests on ``name`` (transitively) where it rests relative to it."""
        world = self.world
        for child in world.children(self.state, name):
            parent = self.state.attached[child]
            ppos, porn = world.pose(world.bodies[parent].id)
            cpos, corn = pb.multiplyTransforms(ppos, porn, *self.relative[child])
            world.set_pose(world.bodies[child].id, cpos, corn)

    def follow(self) -> None:
        """Move what the gripper holds, and what rests on it, to where the gripper is now."""
        held = self.state.held
        if held is None or self.grasp is None:
            return
        world = self.world
        gpos, gorn = world.robot.gripper()
        pos, orn = pb.multiplyTransforms(gpos, gorn, *self.grasp)
        upright = self.upright.get(held)
        if upright is not None:   # level as when picked: only the heading follows the gripper
            orn = pb.multiplyTransforms((0.0, 0.0, 0.0), yaw_quat(_yaw(orn)), (0.0, 0.0, 0.0), upright)[1]
        world.set_pose(world.bodies[held].id, pos, orn)
        self.bring_children(held)

    def remember_children(self, name: str) -> None:
        """Note where what rests on ``name`` stands relative to what carries it."""
        world = self.world
        for child in world.children(self.state, name):
            parent = self.state.attached[child]
            ppos, porn = world.pose(world.bodies[parent].id)
            inv = pb.invertTransform(ppos, porn)
            self.relative[child] = pb.multiplyTransforms(*inv, *world.pose(world.bodies[child].id))

    def rest_pose(self, body: Body, sample: tuple[float, float, float, float]) -> tuple[float, float, float]:
        """Where ``body``'s base frame is when it stands at place sample ``sample``."""
        x, y, z, _ = sample
        return (x, y, z + self.world.rest_offset.get(body.name, 0.0))

    def grip_for(self, pos: tuple, yaw: float) -> tuple[float, float, float]:
        """Where the gripper must be for the held object to end at ``pos`` (the grasp's offset kept)."""
        assert self.grasp is not None
        inv = pb.invertTransform(*self.grasp)
        gpos, _ = pb.multiplyTransforms(pos, yaw_quat(yaw), *inv)
        return gpos

    def relative_pose(self, body: Body, support: Body) -> tuple[float, float, float]:
        """``body``'s (x, y, yaw) in ``support``'s frame."""
        (sx, sy, _), _ = self.world.pose(support.id)
        (x, y, _), _ = self.world.pose(body.id)
        syaw, yaw = self.object_yaw(support), self.object_yaw(body)
        c, s = math.cos(-syaw), math.sin(-syaw)
        dx, dy = x - sx, y - sy
        return (round(c * dx - s * dy, 4), round(s * dx + c * dy, 4), round(yaw - syaw, 4))

    def support_at(self, body: Body) -> str | None:
        """The movable object ``body`` now rests on (cups on the tray), if any."""
        (x, y, _), _ = self.world.pose(body.id)
        lo, _ = self.world.aabb(body.id)
        hits = pb.rayTest((x, y, lo[2] + 0.02), (x, y, lo[2] - 0.05), **self.world.cid)
        for hit in hits:
            other = self.world.by_id.get(hit[0])
            if other is not None and other.movable and other.name != body.name:
                return other.name
        return None


def _yaw(orn: Any) -> float:
    """The heading (rotation about the vertical) of orientation ``orn``."""
    x, y, z, w = orn
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
