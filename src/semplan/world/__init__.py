"""Light-weight projection in PyBullet, in three parts by job: ``simulation`` (the world, the robot's
body, carrying, the projection backend), ``spatial`` (designator resolution, costmaps, navigation,
reachability) and ``views`` (pictures and the live GUI).

Scenes (``load_scene``, ``Scene``) are plain data and load at once; ``World`` and ``Projection`` load
PyBullet on first use, so reading a scene, as ``semplan parse`` does, does not start a simulator.
"""

from semplan.lazy import lazy_names
from semplan.world.scene import Scene, SceneError, load_scene, parse_scene, shipped_scenes

__getattr__, __dir__ = lazy_names(__name__, {"Projection": "semplan.world.simulation.projection",
                                             "World": "semplan.world.simulation.world"})

__all__ = ["Projection", "Scene", "SceneError", "World", "load_scene", "parse_scene", "shipped_scenes"]
