"""What a model's shape is, measured before anything runs: the bounding box of its URDF's geometry
(boxes, cylinders, spheres and OBJ meshes, visual and collision alike, placed by their origins and the
links' fixed joints), times the scene's scale. Shape adjectives ("the flat thing", "the tall table")
compare these boxes, as size adjectives compare scales."""

from __future__ import annotations

import functools
import importlib.util
import math
import xml.etree.ElementTree as ElementTree
from pathlib import Path

from semplan.errors import SemplanError
from semplan.limits import DEFAULT_LIMITS
from semplan.world.simulation.models import checked_model

Box = tuple[tuple[float, float, float], tuple[float, float, float]]


def data_folder() -> str:
    """pybullet_data's folder (found without importing it), where a scene's plain model names are."""
    spec = importlib.util.find_spec("pybullet_data")
    return next(iter(spec.submodule_search_locations)) if spec and spec.submodule_search_locations else ""


@functools.lru_cache(maxsize=256)
def model_extent(path: str, folder: str | None = None) -> tuple[float, float, float] | None:
    """The model's bounding box (x, y, z lengths in metres, at scale 1), or None where the file cannot
    be measured (not a URDF, a model that fails its checks, no geometry of any size)."""
    search = data_folder()
    try:
        checked_model(path, search, "model", "the scene", folder)
    except SemplanError:
        return None
    given = Path(path)
    found = next((p for p in ([given] if given.is_absolute() else [given, *(Path(f) / given for f in (folder, search) if f)])
                  if p.is_file()), None)
    if found is None or found.suffix.lower() != ".urdf":
        return None
    try:
        root = ElementTree.fromstring(found.read_text(encoding="utf-8", errors="replace"))
    except ElementTree.ParseError:
        return None
    offsets = _link_offsets(root)
    boxes = [_placed(box, _origin(element), offsets.get(link.get("name") or "", (0.0, 0.0, 0.0)))
             for link in root.iter("link") for element in (*link.iter("visual"), *link.iter("collision"))
             for box in [_geometry_box(element.find("geometry"), found.parent)] if box is not None]
    if not boxes:
        return None
    lo = tuple(min(b[0][k] for b in boxes) for k in range(3))
    hi = tuple(max(b[1][k] for b in boxes) for k in range(3))
    extent = (hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2])
    return extent if min(extent) > 0 else None   # a box of no size (a size not given right) measures nothing


def _numbers(text: str | None, default: tuple[float, ...]) -> tuple[float, ...]:
    try:
        values = tuple(float(v) for v in (text or "").split())
    except ValueError:
        return default
    return values if len(values) == len(default) and all(math.isfinite(v) for v in values) else default


def _origin(element: ElementTree.Element) -> tuple[tuple[float, ...], tuple[float, ...]]:
    origin = element.find("origin")
    if origin is None:
        return (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
    return _numbers(origin.get("xyz"), (0.0, 0.0, 0.0)), _numbers(origin.get("rpy"), (0.0, 0.0, 0.0))


def _link_offsets(root: ElementTree.Element) -> dict[str, tuple[float, float, float]]:
    """Each link's place relative to the root link, by its joints' origins (their turns left out)."""
    parent = {}
    for joint in root.iter("joint"):
        p, c = joint.find("parent"), joint.find("child")
        if p is not None and c is not None:
            parent[c.get("link") or ""] = (p.get("link") or "", _origin(joint)[0])
    offsets: dict[str, tuple[float, float, float]] = {}
    for link in parent:
        x = y = z = 0.0
        seen, at = set(), link
        while at in parent and at not in seen:
            seen.add(at)
            at, (dx, dy, dz) = parent[at]
            x, y, z = x + dx, y + dy, z + dz
        offsets[link] = (x, y, z)
    return offsets


def _geometry_box(geometry: ElementTree.Element | None, folder: Path) -> Box | None:
    """The geometry's box about its own origin."""
    if geometry is None:
        return None
    for shape in geometry:
        if shape.tag == "box":
            x, y, z = (v / 2 for v in _numbers(shape.get("size"), (0.0, 0.0, 0.0)))
            return (-x, -y, -z), (x, y, z)
        if shape.tag == "cylinder":
            r, h = float(shape.get("radius") or 0), float(shape.get("length") or 0) / 2
            return (-r, -r, -h), (r, r, h)
        if shape.tag == "sphere":
            r = float(shape.get("radius") or 0)
            return (-r, -r, -r), (r, r, r)
        if shape.tag == "mesh":
            scale = _numbers(shape.get("scale"), (1.0, 1.0, 1.0))
            box = _mesh_box(str(folder / (shape.get("filename") or "").removeprefix("package://")))
            if box is None:
                return None
            lo, hi = box
            corners = [tuple(c * s for c, s in zip(corner, scale)) for corner in (lo, hi)]
            return (tuple(min(a, b) for a, b in zip(*corners)), tuple(max(a, b) for a, b in zip(*corners)))  # type: ignore[return-value]
    return None


@functools.lru_cache(maxsize=256)
def _mesh_box(path: str) -> Box | None:
    """An OBJ mesh's bounding box, from its vertices (other formats: None)."""
    file = Path(path)
    if file.suffix.lower() != ".obj" or not file.is_file() or file.stat().st_size > DEFAULT_LIMITS.file_bytes:
        return None
    xs: list[float] = []
    ys: list[float] = []
    zs: list[float] = []
    for line in file.read_text(encoding="utf-8", errors="replace").splitlines():
        if line.startswith("v "):
            parts = line.split()
            try:
                x, y, z = float(parts[1]), float(parts[2]), float(parts[3])
            except (IndexError, ValueError):
                continue
            xs.append(x)
            ys.append(y)
            zs.append(z)
    if not xs:
        return None
    return (min(xs), min(ys), min(zs)), (max(xs), max(ys), max(zs))


def _placed(box: Box, origin: tuple[tuple[float, ...], tuple[float, ...]], offset: tuple[float, float, float]) -> Box:
    """A box turned by its origin's roll, pitch and yaw and moved to its origin and its link's place."""
    (x, y, z), (roll, pitch, yaw) = origin
    corners = [(a, b, c) for a in (box[0][0], box[1][0]) for b in (box[0][1], box[1][1]) for c in (box[0][2], box[1][2])]
    cr, sr, cp, sp, cy, sy = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch), math.cos(yaw), math.sin(yaw)
    turned = [(cy * cp * a + (cy * sp * sr - sy * cr) * b + (cy * sp * cr + sy * sr) * c,
               sy * cp * a + (sy * sp * sr + cy * cr) * b + (sy * sp * cr - cy * sr) * c,
               -sp * a + cp * sr * b + cp * cr * c) for a, b, c in corners]
    moved = [(a + x + offset[0], b + y + offset[1], c + z + offset[2]) for a, b, c in turned]
    return (tuple(min(p[k] for p in moved) for k in range(3)), tuple(max(p[k] for p in moved) for k in range(3)))  # type: ignore[return-value]


__all__ = ["data_folder", "model_extent"]
