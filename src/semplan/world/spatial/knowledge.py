"""What a scene tells without simulating it: its objects, the goal's objects and places.

Interpretation uses it (``,(get-obj tableset 4)`` runs before any projection), and so does the
projection, so both answer alike.
"""

from __future__ import annotations

from collections.abc import Collection, Mapping
from typing import TYPE_CHECKING, Any

from semplan.errors import SemplanError
from semplan.lisp.errors import failure
from semplan.lisp.printer import to_string
from semplan.lisp.types import Designator, Symbol
from semplan.world.scene import Scene
from semplan.world.spatial import words
from semplan.world.spatial.locations import SIDES

if TYPE_CHECKING:
    from semplan.world.spatial.resolution import Resolution


def object_designator(name: str, type_: str) -> Designator:
    return Designator("an", Symbol("object"), ((Symbol("type"), Symbol(type_)), (Symbol("name"), Symbol(name))))


class SceneKnowledge:
    """Answers the knowledge builtins (scene-objects, goal-objects, goal-locations, objects-for,
    things-for, places-for) from a scene."""

    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        self.describing = Describing(scene)

    def objects_for(self, ctx: Any, desig: Any, onto: Any = None) -> tuple:
        return self.describing.objects_for(ctx, desig, onto)

    def things_for(self, ctx: Any, desig: Any) -> tuple:
        return self.describing.things_for(ctx, desig)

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
        raise failure("designator-error", obj, message=f"support-of: {name} stands on nothing the scene knows")



    # -- the home: people, rooms and things in words ------------------------------------------
    def person_for(self, ctx: Any, who: Any) -> Designator:
        """The person a phrase means: ``me`` (the speaker), a name, or ``(a person (name N))`` as
        ``(a person (name N))`` by the scene's name; ``(a person (in ROOM))`` as it is (found there)."""
        if isinstance(who, Designator) and who.kind.name == "person" and _prop(who, "name") is None:
            room = _prop(who, "in")
            if room is not None and self.describing.room_meant(room) is None:
                return _fail(who, f"person-for: the scene has no room {to_string(room)}")
            if not self.scene.people:
                return _fail(who, "person-for: the scene has no people")
            return who
        name = _prop(who, "name") if isinstance(who, Designator) else who
        said = to_string(name, readably=False)
        person = self.scene.person(said)
        if person is None:
            known = ", ".join(p.name for p in self.scene.people)
            if said == "me":
                return _fail(who, "person-for: the scene does not say who 'me' is (it has no speaker)")
            return _fail(who, f"person-for: the scene has no person {said!r}"
                              f" (people: {known})" if known else f"person-for: the scene has no people ({said!r})")
        return Designator("a", Symbol("person"), ((Symbol("name"), Symbol(person.name)),))

    def recipients_for(self, ctx: Any, who: Any, what: Any) -> tuple:
        """The person ``who`` means, once for each object ``what`` asks for (a transport's placements)."""
        person = self.person_for(ctx, who)
        return tuple(person for _ in self.objects_for(ctx, what))

    def other_rooms(self, ctx: Any, who: Any) -> tuple:
        """The rooms to search for a person who is not where the scene expects them: every room but that
        one, nearest to it first (by their middles), as ``(a room (name R))``."""
        person = self.person_for(ctx, who)
        name = _prop(person, "name")
        if name is None and _prop(person, "in") is not None:
            return ()   # "the person in the bedroom" is looked for there, and nowhere else
        expected = self.scene.person(name.name) if isinstance(name, Symbol) else None
        home = self.scene.room_named(expected.room) if expected is not None and expected.room else None
        rooms = [r for r in self.scene.rooms if home is None or r.name != home.name]
        if home is not None:
            middle = ((home.x[0] + home.x[1]) / 2, (home.y[0] + home.y[1]) / 2)
            rooms.sort(key=lambda r: (abs((r.x[0] + r.x[1]) / 2 - middle[0]) + abs((r.y[0] + r.y[1]) / 2 - middle[1])))
        return tuple(Designator("a", Symbol("room"), ((Symbol("name"), Symbol(r.name)),)) for r in rooms)

    def place_of(self, ctx: Any, desig: Any) -> Any:
        """Where the base goes to see what a question's phrase describes: into the room it is in
        (``(a location (in ROOM))``), else near the thing it is on."""
        for relation in ("on", "in"):
            where = _prop(desig, relation) if isinstance(desig, Designator) else None
            if where is not None and self.describing.room_meant(where) is not None:
                return Designator("a", Symbol("location"), ((Symbol("in"), where),))
            if where is not None:
                return Designator("a", Symbol("location"), ((Symbol("near"), where),))
        return _fail(desig, f"place-of: {to_string(desig)} says no place (on or in something)")

    def holder_of(self, ctx: Any, location: Any) -> Any:
        """The movable thing (a tray) a location ``(on X)`` puts things on, or nil: known during a run."""
        return ()

    def things_on(self, ctx: Any, holder: Any) -> tuple:
        """The objects standing on ``holder`` now: known during a run."""
        return _fail(holder, "things-on: what stands where is known during a run")

    def words_for(self, ctx: Any, things: Any) -> str:
        """Things in words, as the robot says them (``words``): one thing, or a list of them."""
        if type(things) is tuple:
            return words.list_words(self.scene, things)
        return words.thing_words(self.scene, things)

    def count_words(self, ctx: Any, n: Any, desig: Any) -> str:
        """"2 cups on the dining table" (``words``)."""
        if type(n) is not int:
            return _fail(n, f"count-words: expected a number, got {to_string(n)}")
        return words.count_words(self.scene, n, desig)

    def where_words(self, ctx: Any, desig: Any) -> str:
        """"on the tray" (``words``)."""
        return words.where_words(self.scene, desig)


class ProjectedKnowledge(SceneKnowledge):
    """The scene's knowledge during a run: what an object stands on now is read from the world."""

    def __init__(self, resolution: Resolution) -> None:
        super().__init__(resolution.world.scene)
        self.resolution = resolution

    def holder_of(self, ctx: Any, location: Any) -> Any:
        """The movable thing a location ``(on X)`` (with no part) puts things on, by name, or nil when
        it is on furniture or is another kind of location."""
        if not isinstance(location, Designator) or location.kind.name != "location" or \
                [p[0].name for p in location.properties] != ["on"]:
            return ()
        target = location.properties[0][1]
        if not isinstance(target, Designator) or target.kind.name != "object":
            return ()
        body = self.resolution.resolve_object(target)
        return object_designator(body.name, body.type) if body.movable else ()

    def things_on(self, ctx: Any, holder: Any) -> tuple:
        """Object designators, by name, for what stands on ``holder`` now (directly or on what it carries)."""
        world = self.resolution.world
        body = self.resolution.resolve_object(holder)
        return tuple(object_designator(b.name, b.type) for b in world.bodies.values()
                     if b.movable and b.name != body.name and b.name != self.resolution.state.held
                     and body.name in world.resting_on(b.name))

    def support_of(self, ctx: Any, obj: Any) -> Symbol:
        """The furniture under the object now (else what the scene says it stands on)."""
        world = self.resolution.world
        body = self.resolution.resolve_object(obj)
        (x, y, _), _ = world.pose(body.id)
        for b in world.bodies.values():
            if not b.movable and world.footprint(b.id).contains((x, y)):
                return Symbol(b.name)
        return Symbol(body.support) if body.support else super().support_of(ctx, obj)

PLACES = ("on", "in", "with")   # where an object stands, as a phrase describes it
SEEN = ("side", "near", "nearest", "farthest", *SIDES)   # told only once the robot looks ("the cup on the left", "... next to the tray")


def seen_later(desig: Any, count: int) -> tuple:
    """"The cup on the left", "the thing next to the tray": which object is meant is told only once the
    robot looks (where each stands is random until then), so the object is described, not named, and
    the plan resolves it where it sees it; ``count`` such designators, or none for a phrase the scene
    tells before (by type, colour, name or where it stands)."""
    if not isinstance(desig, Designator) or not any(_prop(desig, r) is not None for r in SEEN):
        return ()
    kept = tuple(p for p in desig.properties if p[0].name != "quantity")
    return tuple(Designator(desig.article, desig.kind, kept) for _ in range(count))


def _onto(location: Any) -> Any:
    """What a place ``(a location (on X) ...)`` puts things on (X), or None."""
    if not isinstance(location, Designator) or location.kind.name != "location":
        return None
    target = _prop(location, "on")
    return target if isinstance(target, Designator) and target.kind.name == "object" else None


def _prop(desig: Designator, key: str) -> Any:
    for p in desig.properties:
        if p[0].name == key:
            return p[1] if len(p) == 2 else p[1:]
    return None


def _fail(desig: Any, message: str) -> Any:
    raise failure("designator-error", desig, message=message)


class DescriptionError(SemplanError, ValueError):
    """A phrase that denotes nothing the scene has, fewer things than it asks for, or furniture
    where something movable is meant."""


def phrase(desig: Any) -> str:
    """A designator in words: ``(an object (type cup) (color red) (on ...))`` is "the red cup on ..."."""
    if type(desig) is tuple and desig:
        return " and ".join(phrase(d) for d in desig)
    if not isinstance(desig, Designator):
        return to_string(desig, readably=False)
    name, kind = _prop(desig, "name"), _prop(desig, "type")
    colour, quantity = _prop(desig, "color"), _prop(desig, "quantity")
    noun = to_string(kind, readably=False) if kind is not None else "thing"
    if name is not None and kind is not None and colour is None:
        words = [to_string(name, readably=False)]
    else:
        det = "the" if quantity is None else "all the" if quantity == Symbol("all") else str(quantity)
        plural = quantity == Symbol("all") or (isinstance(quantity, int) and quantity != 1)
        words = [det, *([to_string(colour, readably=False)] if colour is not None else []),
                 noun + ("s" if plural else "")]
    for relation in ("on", "in", "with", "nearest", "farthest"):
        where = _prop(desig, relation)
        if isinstance(where, Designator):
            words += [{"farthest": "farthest from"}.get(relation, relation), phrase(where)]
    return " ".join(words)


class Describing:
    """What the English front end's noun phrases denote in a scene (``objects-for``, ``places-for``).
    ``moved`` names, for an object, what else it may stand on by now: an earlier command of the same
    instruction may have put it there ("put the red cup on the dining table, then pick up the cup on
    the dining table"); ``may_stand`` adds to it."""

    def __init__(self, scene: Scene, moved: Mapping[str, frozenset[str]] | None = None) -> None:
        self.scene = scene
        self.moved: dict[str, frozenset[str]] = dict(moved or {})
        self._on = {o.name: o.on for o in scene.objects}   # where each object stands at the start

    def may_stand(self, name: str, supports: Collection[str]) -> None:
        """``name`` may stand on any of ``supports`` now, as well as where it stood before."""
        self.moved[name] = self.moved.get(name, frozenset()) | frozenset(supports)

    def supports(self, name: str) -> frozenset[str]:
        """What a scene object may stand on, directly or on what carries it (a cup put on the tray is on
        the tray's table too); furniture: itself, where what is put near it stands."""
        ons = self._on
        if name not in ons:
            return frozenset((name,))
        out: set[str] = set()
        todo = [name]
        while todo:
            thing = todo.pop()
            for under in {ons[thing]} | self.moved.get(thing, frozenset()):
                if under not in out:
                    out.add(under)
                    if under in ons:
                        todo.append(under)
        return frozenset(out)

    def things(self, desig: Designator) -> list[tuple[str, str, frozenset[str]]]:
        """(name, type, what it may stand on) of the scene's objects and furniture a designator
        describes."""
        kind = _prop(desig, "type")
        name = _prop(desig, "name")
        colour = _prop(desig, "color")
        out: list[tuple[str, str, frozenset[str]]] = []
        for o in self.scene.objects:
            if (kind is None or o.type == kind.name) and (name is None or o.name == name.name) and \
                    (colour is None or o.color == colour.name):
                out.append((o.name, o.type, self.supports(o.name)))
        if colour is None:
            for f in self.scene.furniture:
                if (kind is None or f.type == kind.name) and (name is None or f.name == name.name):
                    out.append((f.name, f.type, frozenset()))
        for relation in SIDES + ("near", "nearest", "farthest"):   # "the cup next to the tray": there must be a tray
            where = _prop(desig, relation)
            if isinstance(where, Designator) and not self.things(where):
                return []
        for relation in PLACES:
            where = _prop(desig, relation)
            room = self.room_meant(where) if relation == "in" else None
            if room is not None:   # in the kitchen: what stands (or may stand by now) in that room
                out = [t for t in out if any(self.scene.room_of_thing(s) == room for s in t[2] | {t[0]})]
            elif isinstance(where, Designator):
                if relation == "with":   # the table with the tray: what the tray stands on
                    holders = frozenset().union(*(t[2] for t in self.things(where)))
                    out = [t for t in out if t[0] in holders]
                else:
                    places = {t[0] for t in self.things(where)}
                    out = [t for t in out if t[2] & places]
        return out

    def surface_in(self, room: str) -> str | None:
        """The furniture of a room things are put on when only the room is said: its first table, else
        its first counter, shelf or nightstand (``None``: it has none)."""
        inside = [f for f in self.scene.furniture if self.scene.room_of_thing(f.name) == room]
        for kinds in (("table",), ("counter", "shelf", "nightstand")):
            found = next((f.name for f in inside if f.type in kinds), None)
            if found is not None:
                return found
        return None

    def room_meant(self, where: Any) -> str | None:
        """The scene's room a relation's value names (a room's name or alias, as a symbol, a string or
        ``(a location (name ROOM))``), else ``None``."""
        if isinstance(where, Designator) and where.kind.name in ("location", "room"):
            where = _prop(where, "name")
        if isinstance(where, Symbol | str):
            room = self.scene.room_named(where.name if isinstance(where, Symbol) else where)
            return None if room is None else room.name
        return None

    def denoted(self, desig: Any, movable: bool = True) -> tuple[tuple[str, ...], int]:
        """The names of the scene things a phrase may mean and how many of them it asks for (``all``:
        every one; a number: that many of them; none: one); several phrases ("the red mug and the blue
        mug") ask for what each asks for. ``movable``: only objects, not furniture."""
        if type(desig) is tuple and desig:
            parts = [self.denoted(d, movable) for d in desig]
            names = tuple(dict.fromkeys(n for found, _ in parts for n in found))
            return names, min(len(names), sum(count for _, count in parts))
        if not isinstance(desig, Designator):
            raise DescriptionError(f"{to_string(desig)} is not a thing")
        things = self.things(desig)
        if not things:
            raise DescriptionError(f"the scene has no {phrase(desig).removeprefix('all ').removeprefix('the ')}"
                                   f"{self._what_there_is(desig)}")
        if movable:
            furniture = {f.name for f in self.scene.furniture}
            things = [t for t in things if t[0] not in furniture]
            if not things:
                raise DescriptionError(f"{phrase(desig)} is furniture: it cannot be picked up or moved")
        names = tuple(t[0] for t in things)
        quantity = _prop(desig, "quantity")
        if quantity == Symbol("all"):
            return names, len(names)
        count = quantity if isinstance(quantity, int) else 1
        if count > len(names):
            raise DescriptionError(f"the scene has {len(names)} {phrase(desig).split(' ', 1)[-1]}, not {count}")
        return names, count

    def _what_there_is(self, desig: Designator) -> str:
        """The colours there are, when a phrase asks for one the scene's things of that type lack."""
        kind, colour = _prop(desig, "type"), _prop(desig, "color")
        colours = sorted({o.color for o in self.scene.objects if o.color and (kind is None or o.type == kind.name)})
        if colours and colour is not None and colour.name not in colours:
            return f" (its {kind.name if kind else 'thing'}s are {', '.join(colours)})"
        return ""

    def objects_for(self, ctx: Any, desig: Any, onto: Any = None) -> tuple:
        """Object designators, by name, for what a phrase asks for (the first of those it may mean);
        for an object described by where nothing like it stands yet, ``stood_later``. ``onto``: the
        place they are to be put (``(a location (on X))``); a phrase of no type ("the one on the far
        right onto the tray") does not mean X itself."""
        if not isinstance(desig, Designator) and not (type(desig) is tuple and desig):
            return _fail(desig, f"objects-for: expected an object designator, got {to_string(desig)}")
        try:
            names, count = self.denoted(desig)
        except DescriptionError as e:
            return self.stood_later(desig) or _fail(desig, str(e))
        target = _onto(onto) if isinstance(desig, Designator) and _prop(desig, "type") is None \
            and _prop(desig, "name") is None else None
        seen = seen_later(desig, count)
        if seen and target is not None:
            return tuple(Designator(d.article, d.kind, (*d.properties, (Symbol("other-than"), target))) for d in seen)
        if seen:
            return seen
        if target is not None:
            try:
                itself = set(self.denoted(target, movable=False)[0])
            except DescriptionError:
                itself = set()
            if len([n for n in names if n not in itself]) >= count:
                names = tuple(n for n in names if n not in itself)
        types = {o.name: o.type for o in self.scene.objects}
        return tuple(object_designator(n, types[n]) for n in names[:count])

    def stood_later(self, desig: Any) -> tuple:
        """"The cup on the dining table" when no cup stands there at the start: an earlier command of
        the instruction may put one there (the instruction's request refuses it when none does), so
        the object is described, not named, and found where it stands when the robot acts. The
        phrase's count of such objects (one, or a number; not ``all``, which the scene cannot count
        before), or nothing when something other than where it stands is missing."""
        if not isinstance(desig, Designator) or not any(_prop(desig, r) is not None for r in PLACES):
            return ()
        quantity = _prop(desig, "quantity")
        if quantity == Symbol("all"):
            return ()
        kept = tuple(p for p in desig.properties if p[0].name in ("type", "name", "color", *PLACES))
        anywhere = Designator(desig.article, desig.kind, tuple(p for p in kept if p[0].name not in PLACES)
                              + tuple(p for p in desig.properties if p[0].name == "quantity"))
        try:
            self.denoted(anywhere)
        except DescriptionError:
            return ()
        count = quantity if isinstance(quantity, int) else 1
        return tuple(Designator(desig.article, desig.kind, kept) for _ in range(count))

    def things_for(self, ctx: Any, desig: Any) -> tuple:
        """Designators, by name, for the objects or the furniture a phrase asks for: what the robot may
        look for (finding a table is driving to it and seeing it), where ``objects-for`` is what it may
        move. Objects come first: "the thing on the tray" is an object when one is there."""
        if not isinstance(desig, Designator) and not (type(desig) is tuple and desig):
            return _fail(desig, f"things-for: expected an object designator, got {to_string(desig)}")
        try:
            names, count = self.denoted(desig, movable=False)
            furniture = {f.name for f in self.scene.furniture}
            if not furniture.issuperset(names):
                names, count = self.denoted(desig)
        except DescriptionError as e:
            return self.stood_later(desig) or _fail(desig, str(e))
        seen = seen_later(desig, count)
        if seen:
            return seen
        types = {o.name: o.type for o in self.scene.objects} | {f.name: f.type for f in self.scene.furniture}
        return tuple(object_designator(n, types[n]) for n in names[:count])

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
        room = self.room_meant(target) if target.kind.name == "room" else None
        if room is not None:   # "take the cup to the kitchen": onto the room's table (or what it has)
            surface = self.surface_in(room)
            if surface is None:
                return _fail(location, f"places-for: nothing in the {room} to put things on")
            return tuple(Designator("a", Symbol("location"), ((Symbol("on"), Symbol(surface)),)) for _ in objects)
        things = self.things(target)
        furniture = {f.name for f in self.scene.furniture}
        tables = [t for t in things if t[0] in furniture]
        later = () if things else self.stood_later(target)
        if not things and not later:
            return _fail(location, f"nothing in the scene is {to_string(target)}")
        part = _prop(location, "part")
        if relation.name == "on" and tables and part is not None:   # a part of the table: a region of its top
            chosen = self.support_meant(tuple(t[0] for t in tables))
            return tuple(Designator("a", Symbol("location"), ((Symbol("on"), Symbol(chosen)), (Symbol("part"), part)))
                         for _ in objects)
        if relation.name == "on" and tables:
            chosen = self.support_meant(tuple(t[0] for t in tables))
            goals = {g.object: g.location for g in self.scene.goal}
            out = []
            for o in objects:
                name = _prop(o, "name")   # none: an object found where it stands later (stood_later)
                place = goals.get(name.name) if isinstance(name, Symbol) else None
                if place is not None and self.scene.location_support(place) == chosen:
                    out.append(Designator("a", Symbol("location"), ((Symbol("name"), Symbol(place)),)))
                else:
                    out.append(Designator("a", Symbol("location"), ((Symbol("on"), Symbol(chosen)),)))
            return tuple(out)
        # near the red cup on the dining table, put there earlier: found where it stands then
        thing = later[0] if later else object_designator(things[0][0], things[0][1])
        modality = relation.name if relation.name in ("on", *SIDES) else "near"
        return tuple(Designator("a", Symbol("location"), ((Symbol(modality), thing),)) for _ in objects)
