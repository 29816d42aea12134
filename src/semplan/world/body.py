"""The robot's body: a mobile base that teleports and a Franka Panda arm mounted on it.

Arm joints are set instantly from iterated inverse kinematics; a target counts as reached when the
gripper ends within 5 mm of it. What the gripper holds follows it, and so does what rests on that.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from semplan.world.bullet import pb
from semplan.world.scene import RobotSpec, SceneError

if TYPE_CHECKING:
    from semplan.world.world import World

EE_LINK = 11            # panda_grasptarget
ARM_JOINTS = tuple(range(7))
FINGERS = (9, 10)
HOME = (0.0, -0.6, 0.0, -2.4, 0.0, 1.9, 0.785)
REACH_TOLERANCE = 0.005
DOWN = (math.pi, 0.0)    # roll, pitch of a gripper pointing down


class RobotBody:
    """Base + arm; ``pose`` is the base (x, y, yaw)."""

    def __init__(self, world: World, spec: RobotSpec) -> None:
        self.world = world
        self.spec = spec
        cid = world.cid
        hx, hy = spec.footprint[0] / 2, spec.footprint[1] / 2
        h = spec.arm_height / 2
        shape = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=(hx, hy, h), **cid)
        visual = pb.createVisualShape(pb.GEOM_BOX, halfExtents=(hx, hy, h), rgbaColor=(0.3, 0.3, 0.35, 1), **cid)
        self.base = pb.createMultiBody(0, shape, visual, (0, 0, h), **cid)
        try:
            self.arm = pb.loadURDF(spec.model, (0, 0, spec.arm_height), useFixedBase=True, **cid)
        except pb.error:
            raise SceneError(f"{world.scene.source}: robot.model: cannot load {spec.model!r} (a pybullet_data "
                             f"model or a URDF path)") from None
        self.mount = hx * 0.8   # the arm sits at the front of the base
        self.pose = spec.start
        self.joints = HOME

    # -- the base ---------------------------------------------------------------------------
    def reset(self) -> None:
        self.teleport(self.spec.start)
        self.set_joints(HOME)

    def teleport(self, pose: tuple[float, float, float]) -> None:
        """Put the base at (x, y, yaw) and the arm on it; carried objects follow."""
        x, y, yaw = pose
        w = self.world
        q = (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))
        pb.resetBasePositionAndOrientation(self.base, (x, y, self.spec.arm_height / 2), q, **w.cid)
        ax, ay = x + self.mount * math.cos(yaw), y + self.mount * math.sin(yaw)
        pb.resetBasePositionAndOrientation(self.arm, (ax, ay, self.spec.arm_height), q, **w.cid)
        self.pose = (x, y, yaw)

    def base_collides(self, ignore: set[int] = frozenset()) -> int | None:
        return self.world.collides(self.base, ignore | {self.arm}, margin=0.02)

    # -- the arm ------------------------------------------------------------------------------
    def set_joints(self, q: tuple[float, ...]) -> None:
        pb.resetJointStatesMultiDof(self.arm, list(ARM_JOINTS), [[v] for v in q[:7]], **self.world.cid)
        self.joints = tuple(q[:7])

    def gripper(self) -> tuple[tuple[float, float, float], tuple[float, float, float, float]]:
        state = pb.getLinkState(self.arm, EE_LINK, computeForwardKinematics=True, **self.world.cid)
        return state[4], state[5]

    def reach(self, target: tuple[float, float, float], yaw: float = 0.0, iterations: int = 8) -> bool:
        """Set the arm so the gripper points down at ``target``; False (arm unchanged) if not within 5 mm."""
        x, y, z = target
        bx, by, _ = self.pose
        ax, ay = bx + self.mount * math.cos(self.pose[2]), by + self.mount * math.sin(self.pose[2])
        horizontal = math.hypot(x - ax, y - ay)
        # the Panda's shoulder is 0.333 m above its base and its wrist reaches about 0.85 m from there;
        # with the hand pointing down the wrist sits 0.107 m above the grasp point
        wrist = math.hypot(horizontal, z + 0.107 - (self.spec.arm_height + 0.333))
        if wrist > 0.85 or horizontal < 0.15:
            return False  # out of the arm's workspace: no IK needed
        cid = self.world.cid
        orn = pb.getQuaternionFromEuler((DOWN[0], DOWN[1], yaw))
        before = self.joints
        for k in range(iterations):
            q = pb.calculateInverseKinematics(self.arm, EE_LINK, target, orn, maxNumIterations=20,
                                              residualThreshold=1e-3, **cid)
            self.set_joints(q)
            pos, _ = self.gripper()
            error = math.dist(pos, target)
            if error <= REACH_TOLERANCE:
                return True
            if k >= 2 and error > 0.03:
                break  # not converging: out of reach
        self.set_joints(before)
        return False

    def stowed(self) -> _Stowed:
        """A context in which the arm is out of the scene (while physics checks a placed object)."""
        return _Stowed(self)

    def reachable_from(self, base: tuple[float, float, float], target: tuple[float, float, float]) -> bool:
        """Could the arm reach ``target`` with the base at ``base``? (The robot does not move.)"""
        saved_pose, saved_joints = self.pose, self.joints
        x, y, yaw = base
        q = (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))
        mount = (x + self.mount * math.cos(yaw), y + self.mount * math.sin(yaw), self.spec.arm_height)
        pb.resetBasePositionAndOrientation(self.arm, mount, q, **self.world.cid)  # only the arm: IK needs no more
        self.pose = base
        ok = self.reach(target)
        self.teleport(saved_pose)
        self.set_joints(saved_joints)
        return ok


class _Stowed:
    def __init__(self, body: RobotBody) -> None:
        self.body = body

    def __enter__(self) -> None:
        pb.resetBasePositionAndOrientation(self.body.arm, (0, 0, -30), (0, 0, 0, 1), **self.body.world.cid)

    def __exit__(self, *exc: object) -> None:
        self.body.teleport(self.body.pose)
