"""Light-weight projection in PyBullet: scenes, the world, the robot's body, designator resolution,
carrying, navigation distance, and the robot interface a run acts through.

Scenes (``load_scene``, ``Scene``) are plain data and load at once; the names that need PyBullet
(``World``, ``Projection``) load PyBullet on first use (PEP 562), so reading a
scene, as ``semplan parse`` does, does not start a simulator.
"""

import importlib
from typing import Any

from semplan.world.scene import Scene, SceneError, load_scene, parse_scene, shipped_scenes

_SIMULATOR = {"Projection": "semplan.world.projection", "World": "semplan.world.world"}


def __getattr__(name: str) -> Any:
    module = _SIMULATOR.get(name)
    if module is None:
        raise AttributeError(f"module 'semplan.world' has no attribute {name!r}")
    return getattr(importlib.import_module(module), name)


__all__ = ["Projection", "Scene", "SceneError", "World", "load_scene", "parse_scene", "shipped_scenes"]
