"""A scene's URDF models checked before PyBullet opens them: the model is a regular file (PyBullet
aborts the process on a folder: ``std::bad_alloc``), of bounded size, declares no XML entities, and
every mesh it names resolves to a regular file inside the model's own folder or pybullet_data — never
a file elsewhere on the machine (``/dev/zero``, ``../../secret``) or a URL."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ElementTree
from pathlib import Path

from semplan.limits import DEFAULT_LIMITS
from semplan.world.scene import SceneError

_DECLARATIONS = re.compile(r"<!(ENTITY|DOCTYPE)", re.IGNORECASE)


def checked_model(path: str, search: str, what: str, source: str, folder: str | None = None,
                  max_bytes: int = DEFAULT_LIMITS.file_bytes) -> str:
    """``path`` (as PyBullet will look for it: as given, else under the scene's ``folder``, else under
    ``search``, pybullet_data) once its file and meshes pass the checks above; a ``SceneError`` naming the
    scene and field otherwise. A path that names nothing is left to PyBullet (whose own error says it
    cannot load it)."""
    found = _resolve(path, [f for f in (folder, search) if f])
    if found is None:
        return path
    if not found.is_file():
        raise SceneError(f"{source}: {what}: the model {path!r} is not a regular file ({_kind(found)})")
    if found.stat().st_size > max_bytes:
        raise SceneError(f"{source}: {what}: the model {path!r} is larger than {max_bytes} bytes")
    if found.suffix.lower() == ".urdf":
        _check_meshes(found, Path(search), what, source, max_bytes)
    return path


def _resolve(path: str, folders: list[str]) -> Path | None:
    given = Path(path)
    for candidate in [given] if given.is_absolute() else [given] + [Path(f) / given for f in folders]:
        if candidate.exists():
            return candidate
    return None


def _kind(path: Path) -> str:
    return "a folder" if path.is_dir() else "a device, pipe or socket"


def _check_meshes(urdf: Path, search: Path, what: str, source: str, max_bytes: int) -> None:
    try:
        text = urdf.read_text(encoding="utf-8", errors="replace")
    except OSError as e:
        raise SceneError(f"{source}: {what}: cannot read the model {str(urdf)!r}: {e.strerror}") from None
    declared = _DECLARATIONS.search(text)
    if declared is not None:
        line = text.count("\n", 0, declared.start()) + 1
        raise SceneError(f"{source}: {what}: {urdf}:{line}: XML entity and DOCTYPE declarations are not allowed "
                         f"in a model")
    try:
        root = ElementTree.fromstring(text)
    except ElementTree.ParseError as e:
        raise SceneError(f"{source}: {what}: {urdf}: not valid XML: {e}") from None
    folders = [urdf.parent.resolve(), search.resolve()]
    for mesh in root.iter("mesh"):
        name = mesh.get("filename") or ""
        local = name.removeprefix("package://")
        if re.match(r"^[a-z][a-z0-9+.-]*://", local, re.IGNORECASE):
            raise SceneError(f"{source}: {what}: {urdf}: the mesh {name!r} is a URL; semplan fetches nothing")
        target = (urdf.parent / local).resolve()
        if not any(target.is_relative_to(f) for f in folders):
            raise SceneError(f"{source}: {what}: {urdf}: the mesh {name!r} is outside the model's folder "
                             f"(and pybullet_data): a model's meshes are its own")
        if target.exists() and not target.is_file():
            raise SceneError(f"{source}: {what}: {urdf}: the mesh {name!r} is not a regular file ({_kind(target)})")
        if target.is_file() and target.stat().st_size > max_bytes:
            raise SceneError(f"{source}: {what}: {urdf}: the mesh {name!r} is larger than {max_bytes} bytes")
