"""The arm's reachability map: where the gripper, pointing down, can be put relative to the arm's base.

With the hand pointing down, what the arm reaches depends only on the target's horizontal distance
``r`` from the arm's first joint axis and its height ``dz`` above the first joint (the shoulder frame,
``shoulder_frame``): turning the first joint turns the
target around the axis, and turning the last one turns the hand about its own (pointing-down) axis.
So the map is a grid over (r, dz), solved once per arm model and mount by iterated IK from the arm's
home pose (as a pose is solved at run time: no joint limits, the same iterations and tolerance), in a
PyBullet client of its own; it is cached on disk (``$SEMPLAN_CACHE_DIR``,
else ``$XDG_CACHE_HOME/semplan``, i.e. ``~/.cache/semplan``) under a key made from the arm's
kinematics, the end-effector link, the mount and the grid.

A query answers from the four grid nodes around the point: all reached means reachable, none reached
means unreachable, a mix (the workspace's edge) means unsure, and the caller runs IK there. A reached
node's joints, turned to the target's bearing and the hand's yaw, seed the IK of a pose the arm is then
really put in, so it converges in a call or two.

Measured against IK from the home pose at 2,000 random points around the arm: where the map says
reachable, IK from its seed always reaches; IK from home at the target's bearing fails at over a quarter of
those (it does not converge: what the map corrects). Where the map says unreachable, IK from home
reaches about 4% of the points, all within 0.3 m of the arm's axis and 0.3-0.7 m below its shoulder
(near the floor beside the robot's own base, where convergence depends on the bearing).
"""

from __future__ import annotations

import hashlib
import json
import math
import sys
from array import array
from collections.abc import Sequence
from dataclasses import dataclass
from enum import StrEnum
from pathlib import Path

from semplan.world.simulation.bullet import connect, pb, pybullet_data
from semplan.world.simulation.cache import cache_folder, read_small, write_whole

VERSION = 2
STEP = 0.01                 # grid spacing (m) in r and dz
R_MAX = 0.96                # the grid covers 0 <= r <= R_MAX ...
DZ_MIN, DZ_MAX = -1.20, 0.80  # ... and DZ_MIN <= dz <= DZ_MAX above the shoulder
DOWN = (math.pi, 0.0)       # roll, pitch of a gripper pointing down

Joints = tuple[float, ...]


class Reachability(StrEnum):
    """How "could the arm reach this from there?" is answered: from the map, or by IK each time
    (slower, for comparison)."""

    MAP = "map"
    IK = "ik"


@dataclass(frozen=True)
class ArmModel:
    """What the map is computed for: the arm's URDF, its end-effector link, the IK tolerance and where
    the arm is mounted on the base (its offset ahead of the base's centre and its height)."""

    model: str
    ee_link: int
    joints: tuple[int, ...]
    home: Joints
    tolerance: float
    mount: float
    height: float


@dataclass(frozen=True)
class ReachMap:
    """Solved grid nodes over (r, dz): node ``k = i * nz + j`` is the gripper, pointing down with yaw 0,
    at ``(r_i, 0, dz_j)`` in the shoulder frame; ``reached[k]`` says whether IK put it there, and then
    ``node(k)`` is the joints that did (``width`` of them, stored flat in ``joints``)."""

    key: str
    step: float
    dz_min: float
    nr: int
    nz: int
    wrist_sign: float       # d(hand yaw) / d(last joint): +1 or -1
    width: int
    reached: bytes          # 1 or 0 for every node
    joints: array           # node k's joints at [k * width, (k + 1) * width); zeros where not reached

    def node(self, k: int) -> Joints | None:
        """The joints solved for node ``k``, or ``None`` where IK did not reach it."""
        if not self.reached[k]:
            return None
        w = self.width
        return tuple(self.joints[k * w:(k + 1) * w])

    def _cell(self, r: float, dz: float) -> tuple[int, int] | None:
        """The grid cell (r, dz) lies in, by its lowest node (i, j); ``None`` outside the grid."""
        i, j = math.floor(r / self.step), math.floor((dz - self.dz_min) / self.step)
        return (i, j) if 0 <= i < self.nr - 1 and 0 <= j < self.nz - 1 else None

    def verdict(self, r: float, dz: float) -> bool | None:
        """True: the gripper reaches (r, dz); False: it does not; None: unsure (run IK)."""
        cell = self._cell(r, dz)
        if cell is None:
            return None
        nz, s = self.nz, self.reached
        k = cell[0] * nz + cell[1]   # the cell's four nodes: k, the next in r, the next in dz, both
        reached = s[k] + s[k + nz] + s[k + 1] + s[k + nz + 1]
        return True if reached == 4 else False if reached == 0 else None

    def seed(self, r: float, dz: float, bearing: float, hand_yaw: float) -> Joints | None:
        """Joints near a solution for a target at (r, dz), ``bearing`` radians round the arm's axis, the
        hand turned to ``hand_yaw`` (both in the shoulder frame): the nearest reached node, turned."""
        cell = self._cell(r, dz)
        if cell is None:
            return None
        i, j = cell
        corners = ((i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1))
        fi, fj = r / self.step, (dz - self.dz_min) / self.step
        # the reached node nearest (r, dz); of equally near ones, the first in (i, j) order
        best: tuple[float, tuple[int, int]] | None = None
        for c in corners:
            if self.reached[c[0] * self.nz + c[1]]:
                key = ((c[0] - fi) ** 2 + (c[1] - fj) ** 2, c)
                if best is None or key < best:
                    best = key
        if best is None:
            return None
        q = self.node(best[1][0] * self.nz + best[1][1])
        assert q is not None
        turn = (hand_yaw - bearing + math.pi) % (2 * math.pi) - math.pi
        return (q[0] + bearing, *q[1:6], q[6] + self.wrist_sign * turn)


def from_solutions(key: str, step: float, dz_min: float, nr: int, nz: int, wrist_sign: float,
                   solutions: Sequence[Joints | None], width: int) -> ReachMap:
    """A map from each node's solved joints (``None``: not reached)."""
    zeros = (0.0,) * width
    return ReachMap(key, step, dz_min, nr, nz, wrist_sign, width, bytes(q is not None for q in solutions),
                    array("d", [v for q in solutions for v in (zeros if q is None else q)]))


def shoulder_frame(body: int, joints: Sequence[int], cid: dict) -> tuple[float, float, float, float]:
    """The arm's shoulder frame in the world, (x, y, z, yaw): where its first joint's axis meets the
    first link's frame, turned as that frame is with the first joint at zero. (It is measured, not
    taken from the URDF: PyBullet places a base by its centre of mass, not by its link frame.)"""
    first = joints[0]
    saved = pb.getJointState(body, first, **cid)[0]
    pb.resetJointState(body, first, 0.0, **cid)
    state = pb.getLinkState(body, first, computeForwardKinematics=True, **cid)
    pb.resetJointState(body, first, saved, **cid)
    (x, y, z), orn = state[4], state[5]
    return x, y, z, pb.getEulerFromQuaternion(orn)[2]


def map_key(arm: ArmModel, kinematics: Sequence[object]) -> str:
    """The cache key: the arm's joints as PyBullet reads them from the model, the end-effector link,
    the tolerance, the mount, the grid and this module's version."""
    text = repr((VERSION, STEP, R_MAX, DZ_MIN, DZ_MAX, arm.ee_link, arm.joints, arm.home, arm.tolerance,
                 round(arm.mount, 6), round(arm.height, 6), tuple(kinematics)))
    return hashlib.sha256(text.encode()).hexdigest()[:24]


def kinematics_of(body: int, cid: dict) -> list[object]:
    """The arm's joints as loaded (names, types, limits, axes, frames): what the map depends on."""
    out: list[object] = []
    for k in range(pb.getNumJoints(body, **cid)):
        info = pb.getJointInfo(body, k, **cid)
        out.append((info[1], info[2], info[8], info[9], info[13], info[14], info[15], info[16]))
    return out


def reach_map(arm: ArmModel, kinematics: Sequence[object], folder: Path | None = None) -> ReachMap:
    """The map for ``arm``: read from the cache folder (``cache.cache_folder``), else solved and written
    there (a folder that cannot be written only costs the solving again next time)."""
    key = map_key(arm, kinematics)
    folder = cache_folder() if folder is None else folder
    path = folder / f"reach-{key}.bin"
    loaded = _read(path, key, len(arm.joints))
    if loaded is not None:
        return loaded
    solved = solve_map(arm, key)
    _write(path, solved)
    return solved


def solve_map(arm: ArmModel, key: str = "") -> ReachMap:
    """Solve every grid node by IK from the arm's home pose, in a client of its own. (Seeding a node from
    its solved neighbour reaches further, but into folded arm poses no robot would take.)"""
    nr, nz = _grid()
    client = connect()
    cid = {"physicsClientId": client}
    try:
        pb.setAdditionalSearchPath(pybullet_data.getDataPath(), **cid)
        body = pb.loadURDF(arm.model, (0, 0, 0), useFixedBase=True, flags=pb.URDF_IGNORE_VISUAL_SHAPES, **cid)
        _set(body, arm, arm.home, cid)
        sx, sy, sz, syaw = shoulder_frame(body, arm.joints, cid)
        c, n = math.cos(syaw), math.sin(syaw)
        orn = pb.getQuaternionFromEuler((DOWN[0], DOWN[1], syaw))
        solutions: list[Joints | None] = [None] * (nr * nz)
        for i in range(nr):
            for j in range(nz):
                target = (sx + c * i * STEP, sy + n * i * STEP, sz + DZ_MIN + j * STEP)
                solutions[i * nz + j] = solve_pose(body, arm, target, orn, arm.home, cid)
        sign = _wrist_sign(body, arm, solutions, cid)
    finally:
        pb.disconnect(client)
    return from_solutions(key, STEP, DZ_MIN, nr, nz, sign, solutions, len(arm.joints))


def _set(body: int, arm: ArmModel, q: Sequence[float], cid: dict) -> None:
    pb.resetJointStatesMultiDof(body, list(arm.joints), [[v] for v in q[:len(arm.joints)]], **cid)


def solve_pose(body: int, arm: ArmModel, target: Sequence[float], orn: Sequence[float], seed: Sequence[float],
               cid: dict, iterations: int = 8) -> Joints | None:
    """Iterated IK from ``seed``: the joints that put the gripper within the tolerance of ``target``
    (the arm is left there), else ``None`` (the arm is left wherever IK stopped)."""
    _set(body, arm, seed, cid)
    for k in range(iterations):
        q = pb.calculateInverseKinematics(body, arm.ee_link, target, orn, maxNumIterations=20,
                                          residualThreshold=1e-3, **cid)
        _set(body, arm, q, cid)
        pos = pb.getLinkState(body, arm.ee_link, computeForwardKinematics=True, **cid)[4]
        error = math.dist(pos, target)
        if error <= arm.tolerance:
            return tuple(float(v) for v in q[:len(arm.joints)])
        if k >= 2 and error > 0.03:
            return None   # not converging from this start
    return None


def _wrist_sign(body: int, arm: ArmModel, solutions: list[Joints | None], cid: dict) -> float:
    """Which way the hand turns when the last joint does (measured at the first solved node)."""
    q = next((s for s in solutions if s is not None), None)
    if q is None:
        return 1.0
    yaws = []
    for dq in (0.0, 0.3):
        _set(body, arm, (*q[:-1], q[-1] + dq), cid)
        orn = pb.getLinkState(body, arm.ee_link, computeForwardKinematics=True, **cid)[5]
        yaws.append(pb.getEulerFromQuaternion(orn)[2])
    turn = (yaws[1] - yaws[0] + math.pi) % (2 * math.pi) - math.pi
    return 1.0 if turn > 0 else -1.0


def _grid() -> tuple[int, int]:
    """The grid's node counts in r and in dz."""
    return int(round(R_MAX / STEP)) + 1, int(round((DZ_MAX - DZ_MIN) / STEP)) + 1


def _read(path: Path, key: str, width: int) -> ReachMap | None:
    """The map cached at ``path`` (a line of JSON saying what it is, then every node's reached flag and
    its ``width`` joints as doubles), or ``None`` when it is absent, damaged or another map."""
    data = read_small(path, 64 << 20)
    if data is None:
        return None
    nr, nz = _grid()
    n = nr * nz
    try:
        head, _, body = data.partition(b"\n")
        meta = json.loads(head)
        if (meta.get("key"), meta.get("byteorder"), meta.get("nr"), meta.get("nz"), meta.get("width"),
                meta.get("step"), meta.get("dz_min")) != (key, sys.byteorder, nr, nz, width, STEP, DZ_MIN) \
                or meta.get("wrist_sign") not in (1.0, -1.0):
            return None
        reached, joints = body[:n], array("d")
        joints.frombytes(body[n:])
    except (OSError, ValueError, TypeError, AttributeError):
        return None   # damaged: solved again
    if len(reached) != n or reached.translate(None, b"\x00\x01") or len(joints) != n * width:
        return None
    return ReachMap(key, STEP, DZ_MIN, nr, nz, float(meta["wrist_sign"]), width, reached, joints)


def _write(path: Path, m: ReachMap) -> None:
    head = {"key": m.key, "step": m.step, "dz_min": m.dz_min, "nr": m.nr, "nz": m.nz, "width": m.width,
            "wrist_sign": m.wrist_sign, "byteorder": sys.byteorder}
    write_whole(path, json.dumps(head).encode() + b"\n" + m.reached + m.joints.tobytes())


__all__ = ["ArmModel", "ReachMap", "Reachability", "from_solutions", "kinematics_of", "map_key", "reach_map",
           "shoulder_frame", "solve_map", "solve_pose"]
