"""The robot's body: a mobile base that teleports and a Franka Panda arm mounted on it.

Arm joints are set instantly from iterated inverse kinematics; a target counts as reached when the
gripper ends within 5 mm of it. Whether a target *could* be reached is answered from the arm's
reachability map (``reachability.py``), with IK only where the map is unsure; IK for a pose the arm is
put in starts from the map's joints for that point. What the gripper holds follows it, and so does what
rests on that.
"""

from __future__ import annotations

import math
from pathlib import Path

from semplan.world.scene import RobotSpec, SceneError
from semplan.world.simulation.bullet import pb, pybullet_data
from semplan.world.simulation.contacts import first_contact
from semplan.world.simulation.models import checked_model
from semplan.world.spatial.reachability import (
    ArmModel,
    Reachability,
    ReachMap,
    kinematics_of,
    reach_map,
    shoulder_frame,
    solve_pose,
)

EE_LINK = 11            # panda_grasptarget
ARM_JOINTS = tuple(range(7))
FINGERS = (9, 10)
HOME = (0.0, -0.6, 0.0, -2.4, 0.0, 1.9, 0.785)
REACH_TOLERANCE = 0.005
DOWN = (math.pi, 0.0)    # roll, pitch of a gripper pointing down


class RobotBody:
    """Base + arm; ``pose`` is the base (x, y, yaw). ``reachability`` says how "could the arm reach
    this from there?" is answered: from the reachability map (``"map"``, the default, cached in
    ``cache``), or by IK from the arm's joints each time (``"ik"``: slower, for comparison)."""

    def __init__(self, cid: dict, spec: RobotSpec, *, source: str = "<scene>",
                 reachability: Reachability = Reachability.MAP, cache: Path | None = None,
                 visuals: bool = True) -> None:
        self.cid = cid
        self.spec = spec
        hx, hy = spec.footprint[0] / 2, spec.footprint[1] / 2
        h = spec.arm_height / 2
        shape = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=(hx, hy, h), **cid)
        visual = pb.createVisualShape(pb.GEOM_BOX, halfExtents=(hx, hy, h), rgbaColor=(0.3, 0.3, 0.35, 1),
                                      **cid) if visuals else -1
        self.base = pb.createMultiBody(0, shape, visual, (0, 0, h), **cid)
        model = checked_model(spec.model, pybullet_data.getDataPath(), "robot.model", source)
        try:
            self.arm = pb.loadURDF(model, (0, 0, spec.arm_height), useFixedBase=True,
                                   flags=0 if visuals else pb.URDF_IGNORE_VISUAL_SHAPES, **cid)
        except pb.error:
            raise SceneError(f"{source}: robot.model: cannot load {spec.model!r} (a pybullet_data "
                             f"model or a URDF path)") from None
        # the arm is put where IK says, never driven: no joint motors for a physics step to solve
        self.free_joints = [j for j in range(pb.getNumJoints(self.arm, **cid))
                            if pb.getJointInfo(self.arm, j, **cid)[2] != pb.JOINT_FIXED]
        pb.setJointMotorControlArray(self.arm, self.free_joints, pb.VELOCITY_CONTROL,
                                     forces=[0.0] * len(self.free_joints), **cid)
        self.mount = hx * 0.8   # the arm sits at the front of the base
        self.pose = spec.start
        self.joints: tuple[float, ...] = HOME
        arm = ArmModel(spec.model, EE_LINK, ARM_JOINTS, HOME, REACH_TOLERANCE, self.mount, spec.arm_height)
        self.model = arm
        self.map: ReachMap | None = reach_map(arm, kinematics_of(self.arm, cid), cache) \
            if reachability == Reachability.MAP else None
        self.teleport((0.0, 0.0, 0.0))
        self.set_joints(HOME)
        self.shoulder = shoulder_frame(self.arm, ARM_JOINTS, cid)   # in the base's frame
        self.teleport(spec.start)

    # -- the base ---------------------------------------------------------------------------
    def reset(self) -> None:
        self.teleport(self.spec.start)
        self.set_joints(HOME)

    def teleport(self, pose: tuple[float, float, float]) -> None:
        """Put the base at (x, y, yaw) and the arm on it (what it carries: `Carrying.carry_to`)."""
        x, y, yaw = pose
        q = self._put_base(pose)
        ax, ay = x + self.mount * math.cos(yaw), y + self.mount * math.sin(yaw)
        pb.resetBasePositionAndOrientation(self.arm, (ax, ay, self.spec.arm_height), q, **self.cid)
        self.pose = (x, y, yaw)

    def base_collides(self, ignore: frozenset[int] | set[int] = frozenset()) -> int | None:
        return first_contact(self.base, self.cid, ignore | {self.arm}, margin=0.02, links=0)

    def base_collides_at(self, pose: tuple[float, float, float],
                         ignore: frozenset[int] | set[int] = frozenset()) -> int | None:
        """What the base would touch at ``pose`` (x, y, yaw); the robot stays where it is. Only the base
        is put there and back: the arm is no part of the test."""
        self._put_base(pose)
        try:
            return self.base_collides(ignore)
        finally:
            self._put_base(self.pose)

    def _put_base(self, pose: tuple[float, float, float]) -> tuple[float, float, float, float]:
        """Put the base alone at (x, y, yaw); returns its orientation."""
        x, y, yaw = pose
        q = (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))
        pb.resetBasePositionAndOrientation(self.base, (x, y, self.spec.arm_height / 2), q, **self.cid)
        return q

    # -- the arm ------------------------------------------------------------------------------
    def set_joints(self, q: tuple[float, ...]) -> None:
        pb.resetJointStatesMultiDof(self.arm, list(ARM_JOINTS), [[v] for v in q[:7]], **self.cid)
        self.joints = tuple(q[:7])

    def gripper(self) -> tuple[tuple[float, float, float], tuple[float, float, float, float]]:
        state = pb.getLinkState(self.arm, EE_LINK, computeForwardKinematics=True, **self.cid)
        return state[4], state[5]

    def _arm_frame(self, base: tuple[float, float, float],
                   target: tuple[float, float, float]) -> tuple[float, float, float]:
        """``target`` in the arm's shoulder frame with the robot's base at ``base``: (r, dz, bearing)."""
        dx, dy = self._from_shoulder(base, target)
        return math.hypot(dx, dy), target[2] - self.shoulder[2], math.atan2(dy, dx) - base[2] - self.shoulder[3]

    def _from_shoulder(self, base: tuple[float, float, float],
                       target: tuple[float, float, float]) -> tuple[float, float]:
        """How far ``target`` lies from the shoulder in x and y, with the robot's base at ``base``."""
        bx, by, yaw = base
        sx, sy = self.shoulder[0], self.shoulder[1]
        c, n = math.cos(yaw), math.sin(yaw)
        return target[0] - (bx + c * sx - n * sy), target[1] - (by + n * sx + c * sy)

    def _verdict(self, base: tuple[float, float, float], target: tuple[float, float, float]) -> bool | None:
        """Reachable from ``base`` (True / False), or unsure (None): the workspace bound, then the map."""
        dx, dy = self._from_shoulder(base, target)   # (r, dz) as _arm_frame has them: no bearing needed
        r, dz = math.hypot(dx, dy), target[2] - self.shoulder[2]
        # the Panda's wrist reaches about 0.85 m from its shoulder; with the hand pointing down the wrist
        # sits 0.107 m above the grasp point; the hand does not work over the arm's own base
        if math.hypot(r, dz + 0.107) > 0.85 or r < 0.15:
            return False  # out of the arm's workspace: no IK needed
        return self.map.verdict(r, dz) if self.map is not None else None

    def reach(self, target: tuple[float, float, float], yaw: float = 0.0, iterations: int = 8,
              only_seed: bool = False) -> bool:
        """Set the arm so the gripper points down at ``target``; False (arm unchanged) if not within 5 mm.
        IK starts from the map's joints for the point, then (unless ``only_seed``) from the arm's joints
        now."""
        if self._verdict(self.pose, target) is False:
            return False
        r, dz, bearing = self._arm_frame(self.pose, target)
        seed = self.map.seed(r, dz, bearing, yaw - self.pose[2] - self.shoulder[3]) if self.map is not None else None
        orn = pb.getQuaternionFromEuler((DOWN[0], DOWN[1], yaw))
        before = self.joints
        for start in ((seed,) if only_seed and seed is not None else (seed, before)):
            if start is None:
                continue
            q = solve_pose(self.arm, self.model, target, orn, start, self.cid, iterations)
            if q is not None:
                self.joints = q
                return True
        self.set_joints(before)
        return False

    def stowed(self) -> _Stowed:
        """A context in which the arm is out of the scene (while physics checks a placed object)."""
        return _Stowed(self)

    def reachable_from(self, base: tuple[float, float, float], target: tuple[float, float, float]) -> bool:
        """Could the arm reach ``target`` with the base at ``base``? The map answers; where it is unsure,
        IK is tried with the arm moved there (and put back: the robot does not move)."""
        verdict = self._verdict(base, target)
        if verdict is not None:
            return verdict
        saved_pose, saved_joints = self.pose, self.joints
        x, y, yaw = base
        q = (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))
        mount = (x + self.mount * math.cos(yaw), y + self.mount * math.sin(yaw), self.spec.arm_height)
        pb.resetBasePositionAndOrientation(self.arm, mount, q, **self.cid)  # only the arm: IK needs no more
        self.pose = base
        ok = self.reach(target, only_seed=True)   # the nearest solved node is the best start there is
        self.teleport(saved_pose)
        self.set_joints(saved_joints)
        return ok


# asleep, Bullet leaves a body out of its steps; awake is its default (it never falls asleep by itself)
_KEEP_ASLEEP = pb.ACTIVATION_STATE_ENABLE_SLEEPING | pb.ACTIVATION_STATE_DISABLE_WAKEUP
_AWAKE = pb.ACTIVATION_STATE_WAKE_UP | pb.ACTIVATION_STATE_ENABLE_WAKEUP | pb.ACTIVATION_STATE_DISABLE_SLEEPING


class _Stowed:
    """The arm out of the scene while physics runs, asleep: it touches nothing down there, and its limp
    links (it has no motors) made a settling step with one cup take 52 µs instead of 38. It comes back
    with its joints exactly as they were."""

    def __init__(self, body: RobotBody) -> None:
        self.body = body
        self.joints: list[tuple[float, float]] = []

    def __enter__(self) -> None:
        body = self.body
        self.joints = [(s[0], s[1]) for s in pb.getJointStates(body.arm, body.free_joints, **body.cid)]
        pb.resetBasePositionAndOrientation(body.arm, (0, 0, -30), (0, 0, 0, 1), **body.cid)
        pb.changeDynamics(body.arm, -1, activationState=_KEEP_ASLEEP, **body.cid)
        pb.changeDynamics(body.arm, -1, activationState=pb.ACTIVATION_STATE_SLEEP, **body.cid)

    def __exit__(self, *exc: object) -> None:
        body = self.body
        pb.changeDynamics(body.arm, -1, activationState=_AWAKE, **body.cid)
        pb.resetJointStatesMultiDof(body.arm, body.free_joints, [[q] for q, _ in self.joints],
                                    targetVelocities=[[v] for _, v in self.joints], **body.cid)
        body.teleport(body.pose)
