"""Light-weight projection in PyBullet: scenes, the world, the robot's body, designator resolution,
navigation distance, and one projected run.

Scenes (``load_scene``, ``Scene``) are plain data and load at once; the names that need PyBullet
(``World``, ``Projection``, ``project_forms``, ...) load PyBullet on first use (PEP 562), so reading a
scene, as ``semplan parse`` does, does not start a simulator.
"""

import importlib
from typing import Any

from semplan.world.scene import Scene, SceneError, load_scene, parse_scene, shipped_scenes

_SIMULATOR = {"Metrics": "semplan.world.projection", "Projection": "semplan.world.projection",
              "RunResult": "semplan.world.run", "project_forms": "semplan.world.run",
              "project_program": "semplan.world.run", "World": "semplan.world.world"}


def __getattr__(name: str) -> Any:
    module = _SIMULATOR.get(name)
    if module is None:
        raise AttributeError(f"module 'semplan.world' has no attribute {name!r}")
    return getattr(importlib.import_module(module), name)


__all__ = ["Metrics", "Projection", "RunResult", "Scene", "SceneError", "World", "load_scene", "parse_scene",
           "project_forms", "project_program", "shipped_scenes"]
