"""What a scene tells without simulating it: its objects, the goal's objects and places.

Interpretation uses it (``,(get-obj tableset 4)`` runs before any projection), and so does the
projection, so both answer alike.
"""

from __future__ import annotations

from typing import Any

from semplan.lisp.printer import to_string
from semplan.lisp.types import Designator, Symbol
from semplan.world.scene import Scene


def object_designator(name: str, type_: str) -> Designator:
    return Designator("an", Symbol("object"), ((Symbol("type"), Symbol(type_)), (Symbol("name"), Symbol(name))))


class SceneKnowledge:
    """Answers the knowledge builtins (scene-objects, goal-objects, goal-locations) from a scene."""

    def __init__(self, scene: Scene) -> None:
        self.scene = scene

    def scene_objects(self, ctx: Any, type_: Any = None) -> tuple:
        want = None if type_ is None else to_string(type_, readably=False)
        return tuple(object_designator(o.name, o.type) for o in self.scene.objects if want in (None, o.type))

    def goal_objects(self, ctx: Any) -> tuple:
        types = {o.name: o.type for o in self.scene.objects}
        return tuple(object_designator(g.object, types[g.object]) for g in self.scene.goal)

    def goal_locations(self, ctx: Any) -> tuple:
        return tuple(Designator("a", Symbol("location"), ((Symbol("name"), Symbol(g.location)),))
                     for g in self.scene.goal)

    def support_of(self, ctx: Any, obj: Any) -> Symbol:
        name = to_string(obj.get("name") if isinstance(obj, Designator) else obj, readably=False)
        for o in self.scene.objects:
            if o.name == name:
                return Symbol(o.on)
        from semplan.lisp.errors import failure

        raise failure("designator-error", obj, message=f"support-of: {name} stands on nothing the scene knows")
