"""How each movable model rests: how far above a surface its origin stays, and where it touches the
ground (its sole). Measured once by dropping the model onto a plane in a PyBullet client of its own (so
nothing else in a scene can disturb the measurement), and cached beside the arm's reach map under a
key made from what the measurement depends on: the model's collision shapes and dynamics as PyBullet
loaded them, the contents of its mesh files, its scale, the PyBullet build and this module's version.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from semplan.world.simulation.bullet import connect, pb, pybullet_data
from semplan.world.simulation.cache import cache_folder, read_small, write_whole

VERSION = 1
DROP_STEPS = 240   # simulated steps (1 s) a model with mass settles on the plane


@dataclass(frozen=True)
class Rest:
    """How a model rests on a flat surface: its origin ``offset`` above it, and its ``sole`` as (x, y)
    points in its own frame (the centre first)."""

    offset: float
    sole: tuple[tuple[float, float], ...]


def rests(models: Mapping[tuple[str, float], tuple[str, int]], cid: dict, folder: Path | None = None
          ) -> dict[tuple[str, float], Rest]:
    """How each ``(model, scale)`` rests, given its URDF path and a body of it loaded in the client
    ``cid``: read from the cache folder, else measured (all missing models in one client) and written
    there."""
    folder = cache_folder() if folder is None else folder
    out: dict[tuple[str, float], Rest] = {}
    keys = {m: rest_key(body, m[1], cid) for m, (_, body) in models.items()}
    for m, key in keys.items():
        found = _read(folder / f"rest-{key}.json", key)
        if found is not None:
            out[m] = found
    missing = {m: path for m, (path, _) in models.items() if m not in out}
    if missing:
        for m, rest in measure(missing).items():
            out[m] = rest
            _write(folder / f"rest-{keys[m]}.json", keys[m], rest)
    return {m: out[m] for m in models}   # in the order asked


def rest_key(body: int, scale: float, cid: dict) -> str:
    """The cache key of a loaded model: every link's collision shapes and dynamics, the bytes of the
    mesh files the shapes were made from, the scale, the PyBullet build and the module's version."""
    parts: list[object] = [VERSION, DROP_STEPS, _pybullet_build(), scale]
    meshes: dict[str, str] = {}
    for link in range(-1, pb.getNumJoints(body, **cid)):
        shapes = pb.getCollisionShapeData(body, link, **cid)
        parts.append((link, tuple(s[2:] for s in shapes), pb.getDynamicsInfo(body, link, **cid)))
        for s in shapes:
            name = s[4].decode() if isinstance(s[4], bytes) else s[4]
            if name and name not in meshes:
                meshes[name] = _file_hash(name)
    parts.append(sorted((Path(n).name, h) for n, h in meshes.items()))
    return hashlib.sha256(repr(parts).encode()).hexdigest()[:24]


def measure(models: Mapping[tuple[str, float], str]) -> dict[tuple[str, float], Rest]:
    """Drop each ``(model, scale)`` (its URDF path given) onto a plane, one at a time, in a new client."""
    client = connect()
    cid = {"physicsClientId": client}
    out = {}
    try:
        pb.setAdditionalSearchPath(pybullet_data.getDataPath(), **cid)
        pb.setGravity(0, 0, -9.81, **cid)
        unseen = pb.URDF_IGNORE_VISUAL_SHAPES   # a client nobody looks at
        plane = pb.loadURDF("plane.urdf", (0, 0, 0), flags=unseen, **cid)
        for (model, scale), path in models.items():
            bid = pb.loadURDF(path, (0, 0, 1), globalScaling=scale, flags=unseen, **cid)
            lo, _ = pb.getAABB(bid, -1, **cid)
            pos, _ = pb.getBasePositionAndOrientation(bid, **cid)
            pb.resetBasePositionAndOrientation(bid, (0, 0, pos[2] - lo[2] + 0.002), (0, 0, 0, 1), **cid)
            if pb.getDynamicsInfo(bid, -1, **cid)[0] > 0:
                for _ in range(DROP_STEPS):
                    pb.stepSimulation(**cid)
            pos, orn = pb.getBasePositionAndOrientation(bid, **cid)
            out[(model, scale)] = Rest(pos[2], tuple(_sole(bid, plane, pos, orn, cid)))
            pb.removeBody(bid, **cid)
    finally:
        pb.disconnect(client)
    return out


def _sole(bid: int, plane: int, pos: tuple, orn: tuple, cid: dict) -> list[tuple[float, float]]:
    """Where a resting body touches the ground, as (x, y) points in its own frame (a mug's round bottom,
    not the corners of its bounding box): rays cast upwards on a grid under it, the hits within 3 mm of
    its lowest point; returned are the centre and the extreme points in eight directions, 3 mm inwards."""
    lo, hi = pb.getAABB(bid, -1, **cid)
    pb.resetBasePositionAndOrientation(plane, (0, 0, -5), (0, 0, 0, 1), **cid)  # out of the rays' way
    n = 21
    starts, ends = [], []
    for i in range(n):
        for j in range(n):
            x = lo[0] + (hi[0] - lo[0]) * (i + 0.5) / n
            y = lo[1] + (hi[1] - lo[1]) * (j + 0.5) / n
            starts.append((x, y, lo[2] - 0.05))
            ends.append((x, y, lo[2] + 0.02))
    hits = [h for h in pb.rayTestBatch(starts, ends, **cid) if h[0] == bid]
    pb.resetBasePositionAndOrientation(plane, (0, 0, 0), (0, 0, 0, 1), **cid)
    if not hits:
        return []
    bottom = min(h[3][2] for h in hits)
    inv_pos, inv_orn = pb.invertTransform(pos, orn)
    local = [pb.multiplyTransforms(inv_pos, inv_orn, h[3], (0, 0, 0, 1))[0][:2]
             for h in hits if h[3][2] <= bottom + 0.003]
    cx = sum(p[0] for p in local) / len(local)
    cy = sum(p[1] for p in local) / len(local)
    out = [(cx, cy)]
    for k in range(8):
        a = k * math.pi / 4
        x, y = max(local, key=lambda p: (p[0] - cx) * math.cos(a) + (p[1] - cy) * math.sin(a))
        d = math.hypot(x - cx, y - cy)
        f = max(0.0, d - 0.003) / d if d > 1e-9 else 0.0
        out.append((cx + (x - cx) * f, cy + (y - cy) * f))
    return out


def _pybullet_build() -> tuple[int, int, int]:
    """PyBullet's API version and its compiled module's size and time: another build is another key."""
    st = os.stat(pb.__file__)
    return pb.getAPIVersion(), st.st_size, st.st_mtime_ns


def _file_hash(name: str) -> str:
    try:
        return hashlib.sha256(Path(name).read_bytes()).hexdigest()
    except OSError:
        return "unreadable"


def _read(path: Path, key: str) -> Rest | None:
    raw = read_small(path, 1 << 20)
    if raw is None:
        return None
    try:
        data = json.loads(raw)
        if data.get("key") != key:
            return None
        rest = Rest(float(data["offset"]), tuple((float(x), float(y)) for x, y in data["sole"]))
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return None   # damaged: measured again
    if not all(math.isfinite(v) for v in (rest.offset, *(c for p in rest.sole for c in p))):
        return None   # (JSON may say NaN or Infinity)
    return rest


def _write(path: Path, key: str, rest: Rest) -> None:
    data = {"key": key, "offset": rest.offset, "sole": [list(p) for p in rest.sole]}
    write_whole(path, json.dumps(data).encode())
