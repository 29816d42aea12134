"""Light-weight projection in PyBullet: scenes, the world, the robot's body, designator resolution,
navigation distance, and one projected run."""

from semplan.world.projection import Metrics, Projection
from semplan.world.run import RunResult, project_forms, project_program
from semplan.world.scene import Scene, SceneError, load_scene, parse_scene, shipped_scenes
from semplan.world.world import World

__all__ = ["Metrics", "Projection", "RunResult", "Scene", "SceneError", "World", "load_scene", "parse_scene",
           "project_forms", "project_program", "shipped_scenes"]
