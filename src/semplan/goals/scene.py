"""The scene's goal: which of its items (an object at a named place) hold in a run's world now."""

from __future__ import annotations

import math

from semplan.world.scene import GoalItem
from semplan.world.simulation.world import RunState, World


def item_holds(world: World, state: RunState, item: GoalItem) -> bool:
    """Whether a goal item's object stands at its place (within its tolerance), not in the gripper."""
    if state.held == item.object:
        return False
    loc = world.locations[item.location]
    (x, y, z), _ = world.pose(world.bodies[item.object].id)
    return math.dist((x, y), loc.pose[:2]) <= item.tolerance and abs(z - loc.pose[2]) < 0.1


def goal_count(world: World, state: RunState) -> tuple[int, int]:
    """How many of the scene's goal items hold: (satisfied, total)."""
    goal = world.scene.goal
    return sum(item_holds(world, state, item) for item in goal), len(goal)
