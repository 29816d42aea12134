"""The one place a run's world is opened: a scene loaded into a new PyBullet world, closed on leaving."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

from semplan.limits import DEFAULT_LIMITS, Limits
from semplan.world.scene import Scene, load_scene
from semplan.world.simulation.world import World


@contextmanager
def opened_world(scene: str | Scene = "kitchen", scene_params: dict[str, Any] | None = None, *,
                 gui: bool = False, visuals: bool = False, limits: Limits = DEFAULT_LIMITS) -> Iterator[World]:
    """``scene`` (a shipped name, a scene file or a loaded ``Scene``) in a new world, with the PyBullet
    window if ``gui`` and with the models' looks only if it is shown or ``visuals``; closed afterwards.
    ``SceneError`` and ``DisplayError`` propagate."""
    loaded = scene if isinstance(scene, Scene) else load_scene(scene, scene_params, limits)
    world = World(loaded, gui=gui, visuals=gui or visuals)
    try:
        yield world
    finally:
        world.close()
