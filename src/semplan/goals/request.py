"""What an instruction asks for: the conditions its semspec says must hold when the robot is done
(which objects end where, what the robot holds, where it stands), derived before any projection and
checked after each one, so a reading is judged by what the sentence asked and not by the scene's goal.
A chain of commands asks each step's conditions of the moment that step is done (``steps.StepEnds``
checks them then; what ended no step is checked at the end of the run).

A request the scene cannot give (an object it does not have, nobody to bring a thing to, a tray put on
itself) is refused with ``RequestError`` before anything runs.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any, TypeAlias

from semplan.errors import SemplanError
from semplan.goals.scene import item_holds
from semplan.lisp.printer import to_string
from semplan.lisp.types import Designator, Symbol
from semplan.semspec.semspec import Semspec
from semplan.world.simulation.world import RunState, World
from semplan.world.spatial import words
from semplan.world.spatial.knowledge import Describing, DescriptionError, phrase
from semplan.world.spatial.locations import SIDES, on_side
from semplan.world.spatial.navigation import Rect
from semplan.world.spatial.parts import part_of, part_words
from semplan.world.spatial.regions import inside, regions, stands_by

PLACED = ("on", "in", "near", *SIDES)   # relations of an object to where it was put
NEAR = 0.5        # m between footprints: an object put "near" something (the sampler's own radius)
ROBOT_NEAR = 1.2  # m from the base's centre to a thing's footprint: the robot is "at" it
HOLDS_AREA = 2.0  # a movable thing holds another whose footprint is at most this much smaller
WORDS = {"leftof": "left of", "rightof": "right of", "infront": "in front of"}
MOVING = ("move", "bring", "carry", "take", "put", "place", "transport")


Shape: TypeAlias = "int | tuple[Shape, Shape]"   # a chain's steps: a step's number, or (first, then)


class RequestError(SemplanError, ValueError):
    """An instruction that asks for what the scene does not have: names what is missing."""


@dataclass(frozen=True)
class Condition:
    """``count`` of the ``candidates`` (object names) must stand in ``relation`` to ``target`` when
    step ``step`` of the instruction is done; ``phrase`` is how the instruction said it. Robot
    conditions have no candidates, but ``robot-near`` may have the things the phrase may mean ("the
    table with the tray", when an earlier step may have moved the tray): near any of them will do."""

    relation: str          # on in near leftof rightof infront behind at holds perceived robot-near at-a-time
                           # handed handed-in in-room seen-in robot-in robot-by-person said answered (the home's)
    candidates: tuple[str, ...]
    count: int
    target: str | int | None
    phrase: str
    step: int = 0          # which command of a chain asked for it (in the order said)
    part: str | None = None   # on (robot-near): in (by) that part of the target's top ("the end of the table")
    query: Any = None      # answered: (how-many | what, the phrase asked about), answered from the world

    @property
    def slot(self) -> tuple:
        """What a later command about the same thing replaces ("pick up the cup, then put it ...")."""
        if self.relation in ("holds", "robot-near", "at-a-time", "robot-in", "robot-by-person"):
            return ("robot-near",) if self.relation != "at-a-time" and self.relation != "holds" else (self.relation,)
        if self.relation in ("said", "answered", "seen-in"):
            return (self.relation, self.candidates, self.target, self.phrase)
        if self.relation == "perceived":
            return ("perceived", self.candidates)
        return ("where", self.candidates)

    def to_json(self) -> dict[str, Any]:
        out = {"relation": self.relation, "objects": list(self.candidates), "count": self.count,
               "target": self.target, "phrase": self.phrase}
        if self.query is not None:
            out["query"] = self.query[0]
        return out if self.part is None else {**out, "part": self.part}


@dataclass(frozen=True)
class Request:
    """The conditions an instruction asks for, in the order it asked; ``shape`` is how its commands
    are chained (a single command: step 0)."""

    conditions: tuple[Condition, ...]
    shape: Shape = 0

    @property
    def steps(self) -> int:
        """How many commands the instruction chains."""
        return _count_steps(self.shape)

    @property
    def total(self) -> int:
        return sum(c.count for c in self.conditions)

    def to_json(self) -> list[dict[str, Any]]:
        return [c.to_json() for c in self.conditions]


@dataclass(frozen=True)
class RequestCheck:
    """How much of a request holds at the end of one run."""

    satisfied: int
    total: int
    unmet: tuple[str, ...]

    @property
    def met(self) -> bool:
        return self.satisfied == self.total

    @property
    def rate(self) -> float:
        return self.satisfied / self.total if self.total else 1.0

    def to_json(self) -> dict[str, Any]:
        return {"satisfied": self.satisfied, "total": self.total, "unmet": list(self.unmet)}


# -- deriving ---------------------------------------------------------------------------------
def request_for(semspec: Any, world: World) -> Request | None:
    """The conditions ``semspec`` asks for in ``world``'s scene, or ``None`` when its form says nothing
    semplan can check (a rule author's own keys). Raises ``RequestError`` for what the scene lacks."""
    if not isinstance(semspec, Semspec):
        return None
    found = _chained(semspec, world, Describing(world.scene), [0])
    if found is None:
        return None
    conditions, shape = found
    kept: list[Condition] = []
    for c in conditions:   # a later command about the same thing replaces the earlier one
        kept = [r for k in kept for r in ((k,) if not _replaces(c, k) else _rest(k, c))]
        kept.append(c)
    return Request(tuple(kept), shape)


def _rest(earlier: Condition, later: Condition) -> tuple[Condition, ...]:
    """What of ``earlier`` still holds once ``later`` says what becomes of some of its things: "put the
    cups on the tray, then put the red one on the table" still asks the other cups on the tray. Only
    where ``earlier`` asks for all its things and ``later`` names exactly its own (a choice, "two of
    the cups", leaves it open which of them the later command is about: the earlier is replaced)."""
    rest = tuple(n for n in earlier.candidates if n not in later.candidates)
    if earlier.relation not in PLACED or not rest or len(rest) == len(earlier.candidates) or \
            earlier.count != len(earlier.candidates) or later.count != len(later.candidates):
        return ()
    return (replace(earlier, candidates=rest, count=len(rest),
                    phrase=f"{earlier.phrase} (but not {', '.join(later.candidates)})"),)


def _count_steps(shape: Shape) -> int:
    return 1 if isinstance(shape, int) else _count_steps(shape[0]) + _count_steps(shape[1])


def _chained(s: Semspec, world: World, describing: Describing,
             counter: list[int]) -> tuple[list[Condition], Shape] | None:
    """The conditions of a command or a chain of them, each marked with its step, and the chain's
    shape; ``describing`` knows where earlier commands may have put things by now (a later command's
    "the cup on the dining table" may be the one an earlier one put there); ``counter`` numbers the
    steps in the order said."""
    if s.get("conjunction") is not None:
        first, then = s.get("first"), s.get("then")
        if not isinstance(first, Semspec) or not isinstance(then, Semspec):
            return None
        a = _chained(first, world, describing, counter)
        b = _chained(then, world, describing, counter)
        return None if a is None or b is None else (a[0] + b[0], (a[1], b[1]))
    step = counter[0]
    counter[0] += 1
    conditions = _conditions(s, world, describing)
    if conditions is None:
        return None
    _moved_by(conditions, world, describing)
    return [replace(c, step=step) for c in conditions], step


def _moved_by(conditions: list[Condition], world: World, describing: Describing) -> None:
    """What a command puts somewhere may stand there for the commands after it."""
    for c in conditions:
        if c.relation in ("on", "in"):
            where = frozenset((str(c.target),))
        elif c.relation == "at":
            where = frozenset(s for s in (world.scene.location_support(str(c.target)),) if s)
        elif c.relation == "in-room":
            where = frozenset(s for s in (describing.surface_in(str(c.target)),) if s)
        elif c.relation in PLACED:    # near something, or beside it: on what that stands on
            where = describing.supports(str(c.target))
        else:
            continue
        for name in c.candidates:
            describing.may_stand(name, where)


def _replaces(later: Condition, earlier: Condition) -> bool:
    """Whether ``later`` says what becomes of what ``earlier`` was about: the same slot, or an object
    held and then put somewhere (or put somewhere and then picked up again)."""
    if later.slot == earlier.slot:
        return True
    objects = {"holds", "at", *PLACED}
    return (later.relation in objects and earlier.relation in objects
            and bool(set(later.candidates) & set(earlier.candidates)))


def _conditions(s: Semspec, world: World, describing: Describing) -> list[Condition] | None:
    """The conditions of one command."""
    process = s.keys()[0].name if len(s) else ""
    verb = s.get(process)
    verb = verb.name if isinstance(verb, Symbol) else None
    actee, placement = s.get("actee"), s.get("placement")
    if s.get("recipient") is not None:
        if not world.scene.people:
            who = to_string(s.get("recipient"), readably=False)
            raise RequestError(f"nobody in the scene to bring things to ({who!r}): the scene has no person; "
                               f"say where to put it instead (\"... on the dining table\")")
        if process == "affectingspatialaction" and verb in MOVING and placement is None:
            return [_handed(actee, s.get("recipient"), world, describing)]
        return None
    if process == "saying":
        return _said(s, world, describing)
    if process == "dispositivematerialaction" and verb == "find" and _is_person(actee):
        return [_seen_person(actee, world)]
    if process == "nonaffectingdirectedmotion" and verb == "go":
        where = s.get("destination")
        target = where.properties[0][1] if isinstance(where, Designator) and where.properties else None
        if _is_person(target):
            name = _person_name(target, world)
            return [Condition("robot-by-person", (), 1, name, f"the robot by {_said_name(name)}")]
        if isinstance(target, Designator) and target.kind.name == "room":
            room = _room_name(target, world)
            return [Condition("robot-in", (), 1, room, f"the robot in {words.name_words(world.scene, room)}")]
    if process == "affectingspatialaction" and verb in MOVING and placement is not None:
        _check_manner(s.get("manner"), world, describing)
        out = [_placed(actee, placement, world, describing)]
        extent = s.get("extent")
        if isinstance(extent, Semspec) and isinstance(extent.get("quantity"), int):
            n = extent.get("quantity")
            out.append(Condition("at-a-time", (), 1, n, f"at most {n} carried at a time"))
        return out
    if process == "dispositivematerialaction" and verb in ("pick", "grasp"):
        names, count = _denoted(actee, describing)
        if count > 1:
            raise RequestError(f"{phrase(actee)}: the gripper holds one thing at a time, not {count}")
        return [Condition("holds", names, 1, None, f"holding {phrase(actee)}")]
    if process == "dispositivematerialaction" and verb == "find":
        return _found(actee, world, describing)
    if process == "nonaffectingdirectedmotion" and verb == "go":
        where = s.get("destination")
        if isinstance(where, Designator) and where.properties:
            target = where.properties[0][1]
            names, _ = _denoted(target, describing, movable=False)
            part = part_of(where)
            if part is not None:
                return [_robot_by(names, part, target, world)]
            return [_robot_near(names, f"the robot at {phrase(target)}")]
        return None
    if process == "dispositivematerialaction" and verb == "set" and actee == Symbol("table"):
        goal = world.scene.goal
        client = s.get("client")
        n = client.get("quantity") if isinstance(client, Semspec) else len(goal)
        if not isinstance(n, int):
            return None
        if n > len(goal):
            raise RequestError(f"the table can be set for {len(goal)} here (the scene has {len(goal)} places), "
                               f"not for {n}")
        return [Condition("at", (g.object,), 1, g.location, f"{g.object} at {g.location}") for g in goal[:n]]
    return None


# -- the home: people, speech, questions -----------------------------------------------
def _is_person(value: Any) -> bool:
    return isinstance(value, Designator) and value.kind.name == "person"


def _person_name(who: Any, world: World) -> str:
    """The scene's name of the person a recipient or person designator means; a refusal when none."""
    said = who.get("name") if isinstance(who, Designator) else who
    text = to_string(said, readably=False)
    person = world.scene.person(text)
    if person is None:
        if text == "me":
            raise RequestError("the scene does not say who 'me' is: it has no speaker")
        known = ", ".join(p.name for p in world.scene.people) or "none"
        raise RequestError(f"the scene has no person {text!r} (people: {known})")
    return person.name


def _said_name(name: str) -> str:
    return name.capitalize()


def _room_name(room: Any, world: World) -> str:
    name = room.get("name") if isinstance(room, Designator) else room
    found = world.scene.room_named(to_string(name, readably=False))
    if found is None:
        raise RequestError(f"the scene has no room {to_string(name, readably=False)!r}")
    return found.name


def _handed(actee: Any, recipient: Any, world: World, describing: Describing) -> Condition:
    """"bring me the cup": the cup handed to the speaker."""
    names, count = _denoted(actee, describing)
    if _is_person(recipient) and recipient.get("name") is None:   # "to the person in the bedroom"
        room = _room_name(recipient.get("in"), world)
        return Condition("handed-in", names, count, room,
                         f"{phrase(actee)} handed to someone in {words.name_words(world.scene, room)}")
    person = _person_name(recipient, world)
    return Condition("handed", names, count, person, f"{phrase(actee)} handed to {_said_name(person)}")


def _seen_person(who: Designator, world: World) -> Condition:
    """"find Anna": Anna seen; "find a person in the bedroom": someone seen who is in the bedroom."""
    if who.get("name") is not None:
        name = _person_name(who, world)
        return Condition("perceived", (name,), 1, None, f"{_said_name(name)} seen")
    if not world.scene.people:
        raise RequestError("the scene has no people to find")
    room = _room_name(who.get("in"), world) if who.get("in") is not None else None
    said = f"someone seen in {words.name_words(world.scene, room)}" if room else "someone seen"
    return Condition("seen-in", tuple(p.name for p in world.scene.people), 1, room, said)


def _said(s: Semspec, world: World, describing: Describing) -> list[Condition] | None:
    """"say hello to Anna": Anna hears "hello"; "tell me how many cups ...": the speaker hears the answer
    as what is really there gives it (``words``)."""
    who = s.get("addressee")
    if not _is_person(who) or who.get("name") is None:
        return None
    person = _person_name(who, world)
    verbiage = s.get("verbiage")
    if s.get("saying") == Symbol("greet") and verbiage is None:
        verbiage = "hello"
    if isinstance(verbiage, str):
        return [Condition("said", (person,), 1, verbiage, f"{verbiage!r} said to {_said_name(person)}")]
    if not isinstance(verbiage, Semspec) or not isinstance(verbiage.get("query"), Symbol):
        return None
    query, thing = verbiage.get("query").name, verbiage.get("actee")
    where = next((p[1] for p in thing.properties if p[0].name in ("on", "in")), None) \
        if isinstance(thing, Designator) else None
    if where is None:
        return None
    room = describing.room_meant(where)
    if room is None:
        _denoted(where, describing, movable=False)   # a place the scene has
    if query == "how-many":
        kind = thing.get("type")
        if kind is not None and not any(o.type == kind.name for o in world.scene.objects):
            raise RequestError(f"the scene has no {kind.name}s to count")
    asked = "how many" if query == "how-many" else "what"
    said = f"{asked} {words.where_words(world.scene, thing)}, told to {_said_name(person)}"
    return [Condition("answered", (person,), 1, None, said, query=(query, thing))]


def true_answer(c: Condition, world: World, state: RunState) -> str:
    """The words the answer to an ``answered`` condition's question must contain, as what is really
    there now gives them (``words``: the same words the plans say what the robot saw with)."""
    query, thing = c.query
    kind, colour = thing.get("type"), thing.get("color")
    where = next(p for p in thing.properties if p[0].name in ("on", "in"))
    room = Describing(world.scene).room_meant(where[1])
    if room is None:
        places = set(Describing(world.scene).denoted(where[1], movable=False)[0])
    there = []
    for o in world.scene.objects:
        body = world.bodies[o.name]
        if state.held == o.name or (kind is not None and o.type != kind.name) or \
                (colour is not None and o.color != colour.name):
            continue
        if (world.room_of_body(o.name) == room) if room is not None else bool(places & resting_on(world, o.name)):
            there.append(Designator("an", Symbol("object"), ((Symbol("type"), Symbol(body.type)),
                                                           *(((Symbol("color"), Symbol(o.color)),) if o.color else ()),
                                                           (Symbol("name"), Symbol(o.name)))))
    if query == "how-many":
        return words.count_words(world.scene, len(there), thing)
    return f"{words.list_words(world.scene, there)} {words.where_words(world.scene, thing)}"


def _found(actee: Any, world: World, describing: Describing) -> list[Condition]:
    """Finding a thing is seeing it; finding furniture (which does not come to the robot) is driving to
    it and seeing it. Objects come first where a phrase may mean either."""
    names, count = _denoted(actee, describing, movable=False)
    furniture = {f.name for f in world.scene.furniture}
    seen = f"{phrase(actee)} seen"
    if not furniture.issuperset(names):
        names, count = _denoted(actee, describing)
        return [Condition("perceived", names, count, None, seen)]
    return [_robot_near(names, f"the robot at {phrase(actee)}"),
            Condition("perceived", names, count, None, seen)]


def _robot_near(names: tuple[str, ...], said: str) -> Condition:
    """The robot at the thing a phrase means (at any of them when it may mean several)."""
    return Condition("robot-near", names if len(names) > 1 else (), 1, names[0], said)


def _robot_by(names: tuple[str, ...], part: str, target: Any, world: World) -> Condition:
    """The robot standing by a part of one piece of furniture ("go to the end of the table")."""
    furniture = [n for n in names if not world.bodies[n].movable]
    if not furniture:
        raise RequestError(f"{phrase(target)} is not furniture: it has no {part} to stand by")
    said = f"the robot by {part_words(part)} of {phrase(target)}"
    return Condition("robot-near", tuple(furniture) if len(furniture) > 1 else (), 1, furniture[0], said, part=part)


def _check_manner(manner: Any, world: World, describing: Describing) -> None:
    """A manner "using X" needs an X the robot can carry things with, not furniture."""
    if not isinstance(manner, Semspec) or manner.get("affectingspatialaction") != Symbol("use"):
        return
    tool = manner.get("actee")
    if isinstance(tool, Symbol):
        kinds = {o.type for o in world.scene.objects}
        if tool.name not in kinds and any(f.type == tool.name for f in world.scene.furniture):
            raise RequestError(f"the {tool.name} is furniture: it cannot carry things for the robot")
        if tool.name not in kinds:
            raise RequestError(f"the scene has no {tool.name} to use")
    elif isinstance(tool, Designator):
        _denoted(tool, describing)


def _denoted(desig: Any, describing: Describing, movable: bool = True) -> tuple[tuple[str, ...], int]:
    """The scene things a phrase may mean and how many it asks for; what it lacks is a refusal."""
    try:
        return describing.denoted(desig, movable)
    except DescriptionError as e:
        raise RequestError(str(e)) from None


def _placed(actee: Any, placement: Any, world: World, describing: Describing) -> Condition:
    names, count = _denoted(actee, describing)
    if not isinstance(placement, Designator) or not placement.properties:
        raise RequestError(f"where to? {to_string(placement)} is not a place")
    relation = placement.properties[0][0].name
    target_desig = placement.properties[0][1]
    if isinstance(target_desig, Designator) and target_desig.kind.name == "room":   # "take it to the kitchen"
        room = _room_name(target_desig, world)
        if describing.surface_in(room) is None:
            raise RequestError(f"{words.name_words(world.scene, room)} has nothing to put things on; say on what")
        return Condition("in-room", names, count, room, f"{phrase(actee)} in {words.name_words(world.scene, room)}")
    if relation not in PLACED:
        raise RequestError(f"semplan cannot put things {relation} something")
    targets, _ = _denoted(target_desig, describing, movable=False)
    target = describing.support_meant(targets) if relation in ("on", "in") else targets[0]
    if target in names and count >= len(names):
        raise RequestError(f"{phrase(actee)} cannot be put {relation} itself")
    part = part_of(placement)
    if part is not None:   # "on the end of the table": on it, within that region of its top
        if target not in world.bodies or world.bodies[target].movable:
            raise RequestError(f"{phrase(target_desig)} is not furniture: it has no {part} to put things on")
        text = f"{phrase(actee)} on {part_words(part)} of {phrase(target_desig)}"
        return Condition("on", tuple(n for n in names if n != target), count, target, text, part=part)
    if relation in ("on", "in") and target in world.bodies and world.bodies[target].movable:
        small = [n for n in names if n != target and _area(world, target) < HOLDS_AREA * _area(world, n)]
        if small:
            raise RequestError(f"{phrase(target_desig)} is too small to hold {phrase(actee)}")
        _check_capacity(tuple(n for n in names if n != target), count, target, target_desig, world)
    text = f"{phrase(actee)} {WORDS.get(relation, relation)} {phrase(target_desig)}"
    return Condition(relation, tuple(n for n in names if n != target), count, target, text)


def _check_capacity(names: tuple[str, ...], count: int, target: str, target_desig: Any, world: World) -> None:
    """A request for more things on ``target`` at once than the scene says fit on it (its ``holds``) is
    refused before any run, naming how many fit. Things of several types are refused only when even the
    type that fits most could not be that many."""
    spec = next((o for o in world.scene.objects if o.name == target), None)
    kinds = {world.bodies[n].type for n in names if n in world.bodies}
    if spec is None or not kinds or count <= 0:
        return
    limits = [spec.capacity(k) for k in sorted(kinds)]
    if any(n is None for n in limits):
        return
    most = max(n for n in limits if n is not None)
    if count > most:
        kind = sorted(kinds)[0] if len(kinds) == 1 else "things"
        what = kind if most == 1 or kind == "things" else kind + "s"
        raise RequestError(f"{phrase(target_desig)} holds at most {most} {what} at once, not {count}: "
                           f"that many do not fit on it")


def _area(world: World, name: str) -> float:
    f = world.footprint(world.bodies[name].id)
    return (f.x1 - f.x0) * (f.y1 - f.y0)


# -- checking ---------------------------------------------------------------------------------
def check_request(request: Request, world: World, state: RunState, *, perceived: Collection[str] = (),
                  loads: Sequence[int] = (), ended: Mapping[int, int] | None = None,
                  said: Sequence[tuple[str, tuple[str, ...]]] = (), handed: Sequence[tuple[str, str]] = ()
                  ) -> RequestCheck:
    """Which of ``request``'s conditions hold: ``ended`` maps a condition's index to how many of its
    objects held when its step ended (``steps.StepEnds``); the others are checked in ``world`` now
    (after the run): ``state`` says what the gripper holds, ``perceived`` names the objects the camera
    found, ``loads`` what each tray trip carried."""
    satisfied, unmet = 0, []
    for i, c in enumerate(request.conditions):
        met = ended[i] if ended is not None and i in ended else condition_met(c, world, state, perceived, loads,
                                                                              said=said, handed=handed)
        met = min(c.count, met)
        satisfied += met
        if met < c.count:
            unmet.append(c.phrase if c.count == 1 else f"{c.phrase} ({met} of {c.count})")
    return RequestCheck(satisfied, request.total, tuple(unmet))


def condition_met(c: Condition, world: World, state: RunState, perceived: Collection[str],
                  loads: Sequence[int], *, said: Sequence[tuple[str, tuple[str, ...]]] = (),
                  handed: Sequence[tuple[str, str]] = ()) -> int:
    """How many of ``c``'s objects stand as it asks in ``world`` now (1 or 0 for the robot's own);
    ``said``: what the robot said so far and who heard it, ``handed``: what it handed to whom."""
    if c.relation == "handed":
        return sum((n, str(c.target)) in handed and state.held != n for n in c.candidates)
    if c.relation == "in-room":   # put down in that room (not in the gripper, not handed to someone)
        given = {o for o, _ in handed}
        return sum(state.held != n and n not in given and world.room_of_body(n) == c.target for n in c.candidates)
    if c.relation == "handed-in":   # to whoever was in that room when it was handed over
        return sum(any(o == n and world.person_room(state, p) == c.target for o, p in handed)
                   and state.held != n for n in c.candidates)
    if c.relation == "said":
        return int(any(text == c.target and c.candidates[0] in heard for text, heard in said))
    if c.relation == "answered":
        answer = true_answer(c, world, state)
        return int(any(answer in text and c.candidates[0] in heard for text, heard in said))
    if c.relation == "seen-in":
        return int(any(n in perceived and (c.target is None or world.person_room(state, n) == c.target)
                       for n in c.candidates))
    if c.relation == "robot-in":
        x, y, _ = world.robot.pose
        return int(world.room_of(x, y) == c.target)
    if c.relation == "robot-by-person":
        x, y, _ = world.robot.pose
        px, py, _ = world.person_pose(state, str(c.target))
        return int(math.dist((x, y), (px, py)) <= ROBOT_NEAR)
    if c.relation == "holds":
        return int(state.held in c.candidates)
    if c.relation == "perceived":
        return sum(n in perceived for n in c.candidates)
    if c.relation == "robot-near":
        x, y, _ = world.robot.pose
        return int(any(_gap(world.footprint(world.bodies[n].id), Rect(x, y, x, y)) <= ROBOT_NEAR
                       and (c.part is None or _by_part(world, n, c.part, x, y))
                       for n in c.candidates or (str(c.target),)))
    if c.relation == "at-a-time":
        return int(all(load <= int(c.target or 0) for load in loads))
    placed = [n for n in c.candidates if state.held != n]
    if c.relation == "at":
        return sum(item_holds(world, state, g) for g in world.scene.goal
                   if g.object in c.candidates and g.location == c.target)
    if c.relation in ("on", "in") and c.part is not None:
        return sum(str(c.target) in resting_on(world, n) and _in_part(world, str(c.target), c.part, n)
                   for n in placed)
    if c.relation in ("on", "in"):
        return sum(str(c.target) in resting_on(world, n) for n in placed)
    target = world.bodies[str(c.target)]
    yaw = world.scene.robot.start[2]
    out = 0
    for n in placed:
        body = world.bodies[n]
        if _gap(world.footprint(target.id), world.footprint(body.id)) > NEAR:
            continue
        (tx, ty, _), _ = world.pose(target.id)
        (x, y, _), _ = world.pose(body.id)
        out += c.relation == "near" or on_side(c.relation, x - tx, y - ty, yaw)
    return out


def _in_part(world: World, furniture: str, part: str, name: str) -> bool:
    """Whether object ``name`` stands (its centre) in ``part`` of the furniture's top."""
    top = world.tops[furniture]
    (x, y, _), _ = world.pose(world.bodies[name].id)
    return inside(top, regions(top, part, world.scene.robot.start), x, y)


def _by_part(world: World, furniture: str, part: str, x: float, y: float) -> bool:
    """Whether a base at (x, y) stands by ``part`` of the furniture."""
    top = world.tops[furniture]
    return stands_by(top, regions(top, part, world.scene.robot.start), x, y)


def _gap(a: Rect, b: Rect) -> float:
    """The horizontal distance between two footprints (0 when they overlap)."""
    return math.hypot(max(a.x0 - b.x1, b.x0 - a.x1, 0.0), max(a.y0 - b.y1, b.y0 - a.y1, 0.0))


def resting_on(world: World, name: str) -> set[str]:
    """Everything ``name`` stands on now, directly or through what carries it (``World.resting_on``):
    what an "on" condition asks of a placed object."""
    return world.resting_on(name)
