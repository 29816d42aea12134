"""What a scene tells without simulating it: its objects, the goal's objects and places.

Interpretation uses it (``,(get-obj tableset 4)`` runs before any projection), and so does the
projection, so both answer alike.
"""

from __future__ import annotations

from typing import Any

from semplan.lisp.printer import to_string
from semplan.lisp.types import Designator, Symbol
from semplan.world.locations import SIDES
from semplan.world.scene import Scene


def object_designator(name: str, type_: str) -> Designator:
    return Designator("an", Symbol("object"), ((Symbol("type"), Symbol(type_)), (Symbol("name"), Symbol(name))))


class SceneKnowledge:
    """Answers the knowledge builtins (scene-objects, goal-objects, goal-locations, objects-for,
    places-for) from a scene."""

    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        self.describing = Describing(scene)

    def objects_for(self, ctx: Any, desig: Any) -> tuple:
        return self.describing.objects_for(ctx, desig)

    def places_for(self, ctx: Any, location: Any, what: Any) -> tuple:
        return self.describing.places_for(ctx, location, what)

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


def _prop(desig: Designator, key: str) -> Any:
    for p in desig.properties:
        if p[0].name == key:
            return p[1] if len(p) == 2 else p[1:]
    return None


def _fail(desig: Any, message: str) -> Any:
    from semplan.lisp.errors import failure

    raise failure("designator-error", desig, message=message)


class Describing:
    """What the English front end's noun phrases denote in a scene (``objects-for``, ``places-for``)."""

    def __init__(self, scene: Scene) -> None:
        self.scene = scene

    def things(self, desig: Designator) -> list[tuple[str, str, str | None]]:
        """(name, type, where it stands) of the scene's objects and furniture a designator describes."""
        kind = _prop(desig, "type")
        name = _prop(desig, "name")
        colour = _prop(desig, "color")
        out = []
        for o in self.scene.objects:
            if (kind is None or o.type == kind.name) and (name is None or o.name == name.name) and \
                    (colour is None or o.color == colour.name):
                out.append((o.name, o.type, o.on))
        if colour is None:
            for f in self.scene.furniture:
                if (kind is None or f.type == kind.name) and (name is None or f.name == name.name):
                    out.append((f.name, f.type, None))
        for relation in ("on", "in", "with"):
            where = _prop(desig, relation)
            if isinstance(where, Designator):
                if relation == "with":   # the table with the tray: what the tray stands on
                    holders = {t[2] for t in self.things(where)}
                    out = [t for t in out if t[0] in holders]
                else:
                    places = {t[0] for t in self.things(where)}
                    out = [t for t in out if t[2] in places]
        return out

    def objects_for(self, ctx: Any, desig: Any) -> tuple:
        if type(desig) is tuple and desig:   # "both the red mug and the blue mug": each one's objects
            found = [o for d in desig for o in self.objects_for(ctx, d)]
            return tuple(dict.fromkeys(found))
        if not isinstance(desig, Designator):
            return _fail(desig, f"objects-for: expected an object designator, got {to_string(desig)}")
        things = [t for t in self.things(desig) if any(o.name == t[0] for o in self.scene.objects)]
        quantity = _prop(desig, "quantity")
        if not things:
            return _fail(desig, f"nothing in the scene is {to_string(desig)}")
        if isinstance(quantity, int):
            if len(things) < quantity:
                return _fail(desig, f"only {len(things)} things are {to_string(desig)}, not {quantity}")
            things = things[:quantity]
        elif quantity is None:
            things = things[:1]
        return tuple(object_designator(n, t) for n, t, _ in things)

    def support_meant(self, names: tuple[str, ...]) -> str:
        """Of several tables, "the table" is the one the scene's goal sets."""
        if len(names) > 1:
            wanted = {self.scene.location_support(g.location) for g in self.scene.goal}
            return next((n for n in names if n in wanted), names[0])
        return names[0]

    def places_for(self, ctx: Any, location: Any, what: Any) -> tuple:
        """A location for each object ``what`` describes: the goal's place for it on the table meant, or
        a place on (or near) what the location names."""
        objects = self.objects_for(ctx, what)
        if not isinstance(location, Designator) or not location.properties:
            return _fail(location, f"places-for: expected a location designator, got {to_string(location)}")
        relation, target = location.properties[0][0], location.properties[0][1]
        if not isinstance(target, Designator):
            return _fail(location, f"places-for: near what? {to_string(location)}")
        things = self.things(target)
        furniture = {f.name for f in self.scene.furniture}
        tables = [t for t in things if t[0] in furniture]
        if not things:
            return _fail(location, f"nothing in the scene is {to_string(target)}")
        if relation.name == "on" and tables:
            chosen = self.support_meant(tuple(t[0] for t in tables))
            goals = {g.object: g.location for g in self.scene.goal}
            out = []
            for o in objects:
                name = to_string(_prop(o, "name"), readably=False)
                place = goals.get(name)
                if place is not None and self.scene.location_support(place) == chosen:
                    out.append(Designator("a", Symbol("location"), ((Symbol("name"), Symbol(place)),)))
                else:
                    out.append(Designator("a", Symbol("location"), ((Symbol("on"), Symbol(chosen)),)))
            return tuple(out)
        name, type_, _ = things[0]
        thing = object_designator(name, type_)
        modality = relation.name if relation.name in ("on", *SIDES) else "near"
        return tuple(Designator("a", Symbol("location"), ((Symbol(modality), thing),)) for _ in objects)
