"""Scene files (YAML): room, rooms and doorways, furniture, objects, people, the robot, named locations,
the goal, randomization.

``load_scene`` validates everything and names the field of a bad value with its file, line and column
(``kitchen.yaml:21:11: objects[2].pose: expected 3 numbers``). Entries with ``repeat: PARAM`` expand
once per ``i`` in 1..PARAM, with ``{i}`` in names replaced; parameters scale a scene (``cups: 8``).
"""

from __future__ import annotations

import difflib
import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from semplan.errors import SemplanError
from semplan.inputs import InputError, compose_yaml, read_input
from semplan.limits import DEFAULT_LIMITS, Limits


class SceneError(SemplanError, ValueError):
    """A scene file that does not describe a scene; the message names the field."""


@dataclass(frozen=True)
class Furniture:
    name: str
    type: str
    model: str
    pose: tuple[float, float, float]
    yaw: float = 0.0
    scale: float = 1.0
    aliases: tuple[str, ...] = ()   # how instructions may name it: "the dining table"


@dataclass(frozen=True)
class SceneObject:
    name: str
    type: str
    model: str
    on: str
    region: tuple[tuple[float, float], tuple[float, float]]
    yaw: tuple[float, float] = (0.0, 0.0)
    scale: float = 1.0
    color: str | None = None
    aliases: tuple[str, ...] = ()
    owner: str | None = None        # whose it is: "my mug" is the speaker's
    mass: float = 0.3         # kg
    fragility: float = 0.0    # 0: unbreakable .. 1: breaks under the lightest grasp (docs/scenes.md)
    holds: tuple[tuple[str, int], ...] = ()   # (type, n): at most n things of that type fit on it at once

    def capacity(self, kind: str) -> int | None:
        """How many things of type ``kind`` fit on this object at once, if the scene says."""
        return next((n for t, n in self.holds if t == kind), None)


# What an object of a type weighs (kg) and how fragile it is when the scene does not say.
TYPE_DEFAULTS: dict[str, tuple[float, float]] = {
    "cup": (0.25, 0.6), "mug": (0.35, 0.5), "glass": (0.2, 0.8), "bowl": (0.4, 0.6), "plate": (0.45, 0.7),
    "bottle": (0.9, 0.4), "box": (1.2, 0.0), "tray": (0.6, 0.0), "book": (0.8, 0.0), "can": (0.4, 0.0),
    "vase": (0.6, 0.8), "jug": (2.5, 0.3),
}
DEFAULT_MASS, DEFAULT_FRAGILITY = 0.3, 0.0


@dataclass(frozen=True)
class Room:
    """A named axis-aligned region of the floor; walls stand on its border except at doorways."""

    name: str
    x: tuple[float, float]
    y: tuple[float, float]
    aliases: tuple[str, ...] = ()

    def contains(self, x: float, y: float) -> bool:
        return self.x[0] <= x <= self.x[1] and self.y[0] <= y <= self.y[1]


@dataclass(frozen=True)
class Doorway:
    """A gap of ``width`` metres in the wall between two rooms, centred at ``at``."""

    between: tuple[str, str]
    at: tuple[float, float]
    width: float = 0.9


@dataclass(frozen=True)
class Person:
    """Someone in the scene: where they stand (``pose``: x, y, yaw; with ``poses`` one of them, chosen per
    seed), the room the instructions assume they are in (``room``; by default the room of the first pose)."""

    name: str
    poses: tuple[tuple[float, float, float], ...]
    room: str | None = None
    aliases: tuple[str, ...] = ()
    model: str = "models/person.urdf"   # a simple shipped body; any URDF standing on its origin, z up


@dataclass(frozen=True)
class RobotSpec:
    model: str
    start: tuple[float, float, float]
    footprint: tuple[float, float] = (0.5, 0.5)
    arm_height: float = 0.35


@dataclass(frozen=True)
class NamedLocation:
    """A fixed place: a pose (x, y, z) on a support, or a base pose."""

    name: str
    pose: tuple[float, float, float]
    support: str | None = None
    yaw: float = 0.0


@dataclass(frozen=True)
class PlacesAlong:
    """Places spread along a table's two long sides (the first half on one side, the rest on the
    other); their poses come from the table's real extent once it is loaded."""

    names: tuple[str, ...]
    table: str
    inset: float = 0.15
    spacing: float = 0.3


@dataclass(frozen=True)
class GoalItem:
    object: str
    location: str
    tolerance: float = 0.03


@dataclass
class Scene:
    name: str
    room: tuple[tuple[float, float], tuple[float, float]]
    furniture: list[Furniture]
    objects: list[SceneObject]
    robot: RobotSpec
    locations: list[NamedLocation | PlacesAlong]
    goal: list[GoalItem]
    parameters: dict[str, Any] = field(default_factory=dict)
    source: str = "<scene>"
    settings: dict[str, Any] = field(default_factory=dict)   # the program's parameters in this scene
    folder: str | None = None        # where relative model paths are looked up first
    rooms: list[Room] = field(default_factory=list)
    doorways: list[Doorway] = field(default_factory=list)
    people: list[Person] = field(default_factory=list)
    speaker: str | None = None       # the person who gives the instructions ("me")

    def room_at(self, x: float, y: float) -> Room | None:
        """The room the floor point (x, y) lies in (the first declared, where rooms share a border)."""
        return next((r for r in self.rooms if r.contains(x, y)), None)

    def room_named(self, name: str) -> Room | None:
        """A room by its name or one of its aliases (case-insensitive)."""
        key = name.lower()
        return next((r for r in self.rooms if r.name == name or key in r.aliases), None)

    def room_of_thing(self, name: str) -> str | None:
        """The room a furniture stands in, or an object at the start (the room of what it stands on)."""
        on = next((o.on for o in self.objects if o.name == name), name)
        f = next((f for f in self.furniture if f.name == on), None)
        room = None if f is None else self.room_at(f.pose[0], f.pose[1])
        return None if room is None else room.name

    def person(self, name: str) -> Person | None:
        """A person by name or alias (case-insensitive); ``me`` is the speaker."""
        key = name.lower()
        if key == "me" and self.speaker is not None:
            key = self.speaker.lower()
        return next((p for p in self.people if p.name.lower() == key or key in p.aliases), None)

    def model_path(self, model: str) -> str:
        """A model path as PyBullet should load it: next to the scene file, else among the shipped
        scenes' models (a copy of ``kitchen.yaml`` finds its tray), else as given (a pybullet_data model
        or a path)."""
        if not Path(model).is_absolute():
            for folder in (self.folder, str(resources.files("semplan") / "data" / "scenes")):
                if folder is not None and (Path(folder) / model).is_file():
                    return str(Path(folder) / model)
        return model

    def location_support(self, name: str) -> str | None:
        """The furniture a named location is on (``None``: unknown, or on nothing)."""
        for loc in self.locations:
            if isinstance(loc, PlacesAlong) and name in loc.names:
                return loc.table
            if isinstance(loc, NamedLocation) and loc.name == name:
                return loc.support
        return None


# -- reading with positions ----------------------------------------------------------------------


class _Node:
    """A YAML value with where it was written."""

    def __init__(self, value: Any, line: int, col: int, keys: dict[str, _Node] | None = None) -> None:
        self.value = value
        self.line = line
        self.col = col
        self.keys = keys or {}   # for a mapping: where each key was written


def _compose(node: yaml.Node) -> _Node:
    line, col = node.start_mark.line + 1, node.start_mark.column + 1
    if isinstance(node, yaml.MappingNode):
        keys = {str(k.value): _Node(k.value, k.start_mark.line + 1, k.start_mark.column + 1) for k, _ in node.value}
        return _Node({str(k.value): _compose(v) for k, v in node.value}, line, col, keys)
    if isinstance(node, yaml.SequenceNode):
        return _Node([_compose(v) for v in node.value], line, col)
    value = yaml.SafeLoader.construct_scalar(yaml.SafeLoader(""), node)  # type: ignore[arg-type]
    try:
        resolved = yaml.safe_load(value) if node.tag != "tag:yaml.org,2002:str" or node.style is None else value
    except yaml.YAMLError:   # a scalar YAML cannot type ("="): its text, which the checks then judge
        resolved = value
    if isinstance(node, yaml.ScalarNode) and node.style in ("'", '"'):
        resolved = value
    return _Node(resolved, line, col)


# The fields each mapping of a scene file may have (docs/scenes.md: fields).
TOP_FIELDS = ("name", "parameters", "settings", "room", "rooms", "doorways", "furniture", "objects", "people",
              "speaker", "robot", "locations", "goal")
ROOM_FIELDS = ("x", "y")
ROOMS_FIELDS = ("name", "aliases", "x", "y")
DOORWAY_FIELDS = ("between", "at", "width")
PERSON_FIELDS = ("name", "aliases", "pose", "poses", "room", "model")
FURNITURE_FIELDS = ("name", "type", "model", "pose", "yaw", "scale", "aliases", "repeat")
OBJECT_FIELDS = ("name", "type", "model", "on", "region", "yaw", "scale", "color", "colors", "aliases", "mass",
                 "fragility", "repeat", "owner", "holds")
ROBOT_FIELDS = ("model", "start", "footprint", "arm-height")
ALONG_FIELDS = ("name", "along", "inset", "spacing", "repeat")
PLACE_FIELDS = ("name", "pose", "support", "yaw", "repeat")
GOAL_FIELDS = ("object", "location", "tolerance", "repeat")


def _holds(r: _Reader, m: dict[str, _Node], path: str, scale: float) -> tuple[tuple[str, int], ...]:
    """An object's ``holds`` ({type: n}: at most n things of that type fit on it at once). It is stated
    for the model's own size: an object the scene scales (scale other than 1) has no stated capacity."""
    node = m.get("holds")
    if node is None:
        return ()
    if not isinstance(node.value, dict) or not node.value:
        raise r.fail(node, f"{path}.holds", "expected a mapping of types to counts ({cup: 3})")
    out = []
    for kind, count in node.value.items():
        n = count.value
        if isinstance(n, bool) or not isinstance(n, int) or n < 0:
            raise r.fail(count, f"{path}.holds.{kind}", f"expected a whole number >= 0, got {_plain(count)!r}")
        out.append((str(kind), n))
    return tuple(out) if scale == 1.0 else ()


def _plain(value: Any) -> Any:
    """A composed YAML value without positions, for messages."""
    if isinstance(value, _Node):
        return _plain(value.value)
    if isinstance(value, list):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    return value


class _Reader:
    def __init__(self, source: str, params: dict[str, Any], max_entries: int = DEFAULT_LIMITS.scene_objects) -> None:
        self.source = source
        self.params = params
        self.max_entries = max_entries

    def fields(self, owner: _Node, allowed: tuple[str, ...], path: str) -> None:
        """Every key of the mapping ``owner`` is one of ``allowed``; a typo is named with the nearest field."""
        for key, node in owner.value.items():
            node = owner.keys.get(key, node)
            if key in allowed:
                continue
            near = difflib.get_close_matches(key, allowed, n=1, cutoff=0.6)
            hint = f"did you mean {near[0]!r}? " if near else ""
            where = f"{path}.{key}" if path else key
            raise self.fail(node, where, f"unknown field ({hint}expected one of: {', '.join(allowed)})")

    def positive(self, node: _Node, path: str, allow_zero: bool = False) -> float:
        value = self.number(node, path)
        if value < 0 or (value == 0 and not allow_zero):
            raise self.fail(node, path, f"expected a number {'>= 0' if allow_zero else '> 0'}, got {value:g}")
        return value

    def fail(self, node: _Node | None, path: str, message: str) -> SceneError:
        where = f"{self.source}:{node.line}:{node.col}: " if node is not None else f"{self.source}: "
        return SceneError(f"{where}{path}: {message}")

    def mapping(self, node: _Node, path: str) -> dict[str, _Node]:
        if not isinstance(node.value, dict):
            raise self.fail(node, path, "expected a mapping of fields")
        return node.value

    def get(self, m: dict[str, _Node], key: str, path: str, parent: _Node) -> _Node:
        """The required field ``key`` of mapping ``m`` (a located "missing" error without it)."""
        found = m.get(key)
        if found is None:
            raise self.fail(parent, f"{path}.{key}" if path else key, "missing")
        return found

    def number(self, node: _Node, path: str) -> float:
        value = node.value
        if isinstance(value, str) and value in self.params:   # a scene parameter's name: its value
            value = self.params[value]
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise self.fail(node, path, f"expected a number (or a scene parameter's name), got {_plain(node)!r}")
        return float(value)

    def numbers(self, node: _Node, path: str, n: int) -> tuple[float, ...]:
        if not isinstance(node.value, list) or len(node.value) != n:
            raise self.fail(node, path, f"expected {n} numbers")
        return tuple(self.number(x, f"{path}[{i}]") for i, x in enumerate(node.value))

    def text(self, node: _Node, path: str) -> str:
        if not isinstance(node.value, str | int) or isinstance(node.value, bool):
            raise self.fail(node, path, f"expected a name, got {_plain(node)!r}")
        return str(node.value)

    def range2(self, node: _Node, path: str, strict: bool = False) -> tuple[float, float]:
        lo, hi = self.numbers(node, path, 2)
        if lo > hi or (strict and lo == hi):
            raise self.fail(node, path, f"expected [low, high] with low {'<' if strict else '<='} high, "
                                        f"got [{lo:g}, {hi:g}]")
        return (lo, hi)

    def aliases(self, m: dict[str, _Node], path: str, i: int) -> tuple[str, ...]:
        node = m.get("aliases")
        if node is None:
            return ()
        if not isinstance(node.value, list):
            raise self.fail(node, f"{path}.aliases", "expected a list of phrases")
        return tuple(_name(self.text(a, f"{path}.aliases"), i).lower() for a in node.value)

    def expand(self, node: _Node, path: str) -> list[tuple[str, dict[str, _Node], int, _Node]]:
        """The entries of a list, with ``repeat: PARAM`` entries expanded: (path, fields, i, node)."""
        if not isinstance(node.value, list):
            raise self.fail(node, path, "expected a list")
        out = []
        for k, item in enumerate(node.value):
            p = f"{path}[{k}]"
            m = self.mapping(item, p)
            rep = m.get("repeat")
            if rep is None:
                out.append((p, m, 0, item))
                continue
            count = self.params.get(str(rep.value)) if isinstance(rep.value, str) else rep.value
            if isinstance(count, bool) or not isinstance(count, int) or count < 0:
                raise self.fail(rep, f"{p}.repeat", f"expected a scene parameter or a count, got {_plain(rep)!r}")
            if len(out) + count > self.max_entries:
                raise self.fail(rep, f"{p}.repeat", f"{count} entries: a scene holds at most {self.max_entries} "
                                                    f"entries per list (--limit scene_objects=N raises it)")
            for i in range(1, count + 1):
                out.append((p, m, i, item))
        if len(out) > self.max_entries:
            raise self.fail(node, path, f"{len(out)} entries: a scene holds at most {self.max_entries} entries "
                                        f"per list (--limit scene_objects=N raises it)")
        return out


def _name(text: str, i: int) -> str:
    return text.replace("{i}", str(i)) if i else text


def parse_scene(text: str, source: str = "<scene>", *, overrides: dict[str, Any] | None = None,
                folder: str | None = None, limits: Limits = DEFAULT_LIMITS) -> Scene:
    """Build a scene from YAML text; ``overrides`` replace its ``parameters`` (``{"cups": 8}``);
    relative model paths are looked up in ``folder`` first."""
    try:
        root_yaml = compose_yaml(text, source, limits.yaml_nodes)
    except InputError as e:
        raise SceneError(str(e)) from None
    if root_yaml is None:
        raise SceneError(f"{source}: empty scene file")
    root = _compose(root_yaml)
    r0 = _Reader(source, {})
    top = r0.mapping(root, "scene")
    params: dict[str, Any] = {}
    if "parameters" in top:
        for k, v in r0.mapping(top["parameters"], "parameters").items():
            if isinstance(v.value, list | dict) or v.value is None:
                raise r0.fail(v, f"parameters.{k}", f"expected a number, a name or true/false, got {_plain(v)!r}")
            params[k] = v.value
    for k, v in (overrides or {}).items():
        if k not in params:
            known = ", ".join(sorted(params)) or "none"
            raise SceneError(f"{source}: parameters.{k}: unknown scene parameter (known: {known})")
        try:
            if isinstance(params[k], int | float) and not isinstance(params[k], bool):
                if isinstance(v, bool) or not isinstance(v, int | float | str):
                    raise ValueError(v)
                if isinstance(params[k], int) and isinstance(v, float) and not v.is_integer():
                    raise ValueError(v)
                params[k] = type(params[k])(v)
            else:
                params[k] = v
        except (ValueError, OverflowError):
            kind = "a whole number" if isinstance(params[k], int) else "a number"
            raise SceneError(f"{source}: parameters.{k}: expected {kind}, got {getattr(v, 'name', v)!s}") from None
    r = _Reader(source, params, limits.scene_objects)

    r.fields(root, TOP_FIELDS, "")
    if "name" in top:
        r.text(top["name"], "name")
    room_m = r.mapping(r.get(top, "room", "", root), "room")
    r.fields(top["room"], ROOM_FIELDS, "room")
    room = (r.range2(r.get(room_m, "x", "room", top["room"]), "room.x", strict=True),
            r.range2(r.get(room_m, "y", "room", top["room"]), "room.y", strict=True))

    furniture = []
    for p, m, i, node in r.expand(r.get(top, "furniture", "", root), "furniture"):
        r.fields(node, FURNITURE_FIELDS, p)
        pose = r.numbers(r.get(m, "pose", p, node), f"{p}.pose", 3)
        furniture.append(Furniture(
            name=_name(r.text(r.get(m, "name", p, node), f"{p}.name"), i),
            type=r.text(m["type"], f"{p}.type") if "type" in m else "furniture",
            model=r.text(r.get(m, "model", p, node), f"{p}.model"),
            pose=(pose[0], pose[1], pose[2]),
            yaw=r.number(m["yaw"], f"{p}.yaw") if "yaw" in m else 0.0,
            scale=r.positive(m["scale"], f"{p}.scale") if "scale" in m else 1.0,
            aliases=r.aliases(m, p, i)))
    names = {f.name for f in furniture}

    objects = []
    for p, m, i, node in r.expand(r.get(top, "objects", "", root), "objects"):
        r.fields(node, OBJECT_FIELDS, p)
        if "color" in m and "colors" in m:
            raise r.fail(m["colors"], f"{p}.colors", "give either color or colors, not both")
        on_node = r.get(m, "on", p, node)
        on = r.text(on_node, f"{p}.on")
        if on not in names:
            raise r.fail(on_node, f"{p}.on", f"unknown furniture {on!r} (known: {', '.join(sorted(names))})")
        region_node = r.get(m, "region", p, node)
        if not isinstance(region_node.value, list) or len(region_node.value) != 2:
            raise r.fail(region_node, f"{p}.region", "expected [[x-low, x-high], [y-low, y-high]]")
        region = (r.range2(region_node.value[0], f"{p}.region[0]"), r.range2(region_node.value[1], f"{p}.region[1]"))
        colors = m.get("colors")
        color = None
        if colors is not None:
            if not isinstance(colors.value, list) or not colors.value:
                raise r.fail(colors, f"{p}.colors", "expected a list of colour names")
            color = r.text(colors.value[(max(i, 1) - 1) % len(colors.value)], f"{p}.colors")
        elif "color" in m:
            color = r.text(m["color"], f"{p}.color")
        otype = r.text(r.get(m, "type", p, node), f"{p}.type")
        mass, fragility = TYPE_DEFAULTS.get(otype, (DEFAULT_MASS, DEFAULT_FRAGILITY))
        if "mass" in m:
            mass = r.positive(m["mass"], f"{p}.mass")
            if mass > 100:
                raise r.fail(m["mass"], f"{p}.mass", f"expected a mass in kg (0-100), got {mass:g}")
        if "fragility" in m:
            fragility = r.number(m["fragility"], f"{p}.fragility")
            if not 0 <= fragility <= 1:
                raise r.fail(m["fragility"], f"{p}.fragility", f"expected a number from 0 to 1, got {fragility:g}")
        scale = r.positive(m["scale"], f"{p}.scale") if "scale" in m else 1.0
        objects.append(SceneObject(
            name=_name(r.text(r.get(m, "name", p, node), f"{p}.name"), i),
            type=otype,
            model=r.text(r.get(m, "model", p, node), f"{p}.model"),
            on=on, region=region, mass=mass, fragility=fragility,
            yaw=r.range2(m["yaw"], f"{p}.yaw") if "yaw" in m else (0.0, 0.0),
            scale=scale,
            color=color, aliases=r.aliases(m, p, i),
            owner=r.text(m["owner"], f"{p}.owner").lower() if "owner" in m else None,
            holds=_holds(r, m, p, scale)))
    _unique([o.name for o in objects] + list(names), "objects", source)

    robot_node = r.get(top, "robot", "", root)
    rm = r.mapping(robot_node, "robot")
    r.fields(robot_node, ROBOT_FIELDS, "robot")
    start = r.numbers(r.get(rm, "start", "robot", robot_node), "robot.start", 3)
    fp = r.numbers(rm["footprint"], "robot.footprint", 2) if "footprint" in rm else (0.5, 0.5)
    if min(fp) <= 0:
        raise r.fail(rm["footprint"], "robot.footprint", f"expected two sizes > 0 (metres), got {list(fp)}")
    arm_height = r.positive(rm["arm-height"], "robot.arm-height") if "arm-height" in rm else 0.35
    if arm_height > 3:
        raise r.fail(rm["arm-height"], "robot.arm-height", f"expected a height in metres (0-3), got {arm_height:g}")
    robot = RobotSpec(model=r.text(r.get(rm, "model", "robot", robot_node), "robot.model"),
                      start=(start[0], start[1], start[2]), footprint=(fp[0], fp[1]), arm_height=arm_height)

    furniture_by_name = {f.name: f for f in furniture}
    locations = _locations(r, top, furniture_by_name)
    all_location_names = [n for loc in locations for n in (loc.names if isinstance(loc, PlacesAlong) else [loc.name])]
    _unique(all_location_names, "locations", source)
    location_names = set(all_location_names)
    object_names = {o.name for o in objects}
    goal = []
    if "goal" in top:
        for p, m, i, node in r.expand(top["goal"], "goal"):
            r.fields(node, GOAL_FIELDS, p)
            obj = _name(r.text(r.get(m, "object", p, node), f"{p}.object"), i)
            loc = _name(r.text(r.get(m, "location", p, node), f"{p}.location"), i)
            if obj not in object_names:
                raise r.fail(m["object"], f"{p}.object", f"unknown object {obj!r}")
            if loc not in location_names:
                raise r.fail(m["location"], f"{p}.location", f"unknown location {loc!r}")
            tol = r.positive(m["tolerance"], f"{p}.tolerance") if "tolerance" in m else 0.03
            goal.append(GoalItem(obj, loc, tol))
    rooms = _rooms(r, top, room)
    doorways = _doorways(r, top, rooms)
    people = _people(r, top, rooms)
    _unique([x.name for x in rooms] + [x.name for x in people] + [o.name for o in objects] + list(names),
            "rooms, people, objects and furniture", source)
    speaker = None
    if "speaker" in top:   # a name (whose "my" things are); with people declared, one of them
        speaker = r.text(top["speaker"], "speaker").lower()
        if people and speaker not in {x.name.lower() for x in people}:
            known = ", ".join(x.name for x in people)
            raise r.fail(top["speaker"], "speaker", f"unknown person {speaker!r} (people: {known})")
    return Scene(name=str(top["name"].value) if "name" in top else Path(source).stem, room=room,
                 furniture=furniture, objects=objects, robot=robot, locations=locations, goal=goal,
                 parameters=params, source=source, settings=_settings(r, top), folder=folder,
                 rooms=rooms, doorways=doorways, people=people, speaker=speaker)


Bounds = tuple[tuple[float, float], tuple[float, float]]


def _rooms(r: _Reader, top: dict, room: Bounds) -> list[Room]:
    """``rooms:``: named rectangles inside ``room``, not overlapping (they may share borders)."""
    if "rooms" not in top:
        return []
    out: list[Room] = []
    for p, m, i, node in r.expand(top["rooms"], "rooms"):
        r.fields(node, ROOMS_FIELDS, p)
        x = r.range2(r.get(m, "x", p, node), f"{p}.x", strict=True)
        y = r.range2(r.get(m, "y", p, node), f"{p}.y", strict=True)
        if x[0] < room[0][0] - 1e-9 or x[1] > room[0][1] + 1e-9 or y[0] < room[1][0] - 1e-9 \
                or y[1] > room[1][1] + 1e-9:
            raise r.fail(node, p, f"a room must lie within room: x {list(room[0])}, y {list(room[1])}")
        new = Room(_name(r.text(r.get(m, "name", p, node), f"{p}.name"), i), x, y, r.aliases(m, p, i))
        for old in out:
            if min(x[1], old.x[1]) - max(x[0], old.x[0]) > 1e-6 and min(y[1], old.y[1]) - max(y[0], old.y[0]) > 1e-6:
                raise r.fail(node, p, f"room {new.name!r} overlaps room {old.name!r}")
        out.append(new)
    return out


def _doorways(r: _Reader, top: dict, rooms: list[Room]) -> list[Doorway]:
    """``doorways:``: each on the border two rooms share, within that shared stretch."""
    if "doorways" not in top:
        return []
    by_name = {x.name: x for x in rooms}
    out = []
    for p, m, _, node in r.expand(top["doorways"], "doorways"):
        r.fields(node, DOORWAY_FIELDS, p)
        between = r.get(m, "between", p, node)
        if not isinstance(between.value, list) or len(between.value) != 2:
            raise r.fail(between, f"{p}.between", "expected [room, room]")
        a, b = (r.text(v, f"{p}.between") for v in between.value)
        for name, v in zip((a, b), between.value, strict=True):
            if name not in by_name:
                raise r.fail(v, f"{p}.between", f"unknown room {name!r} (rooms: {', '.join(by_name) or 'none'})")
        at_x, at_y = r.numbers(r.get(m, "at", p, node), f"{p}.at", 2)
        width = r.positive(m["width"], f"{p}.width") if "width" in m else 0.9
        if _shared_wall(by_name[a], by_name[b], (at_x, at_y), width) is None:
            raise r.fail(m["at"], f"{p}.at", f"[{at_x:g}, {at_y:g}] with width {width:g} is not on the wall "
                                              f"{a!r} and {b!r} share")
        out.append(Doorway((a, b), (at_x, at_y), width))
    return out


def _shared_wall(a: Room, b: Room, at: tuple[float, float], width: float) -> str | None:
    """``"x"`` (a wall at constant x) or ``"y"`` if a doorway of ``width`` at ``at`` fits in the border
    rooms ``a`` and ``b`` share; else ``None``."""
    eps = 1e-6
    for ax, lo_a, hi_a, lo_b, hi_b, other_a, other_b, k in (
            ("x", a.x[1], a.x[0], b.x[0], b.x[1], a.y, b.y, 0), ("y", a.y[1], a.y[0], b.y[0], b.y[1], a.x, b.x, 1)):
        wall = lo_a if abs(lo_a - lo_b) < eps else hi_a if abs(hi_a - hi_b) < eps else None
        if wall is None or abs(at[k] - wall) > eps:
            continue
        lo, hi = max(other_a[0], other_b[0]), min(other_a[1], other_b[1])
        along = at[1 - k]
        if lo - eps <= along - width / 2 and along + width / 2 <= hi + eps:
            return ax
    return None


def _people(r: _Reader, top: dict, rooms: list[Room]) -> list[Person]:
    if "people" not in top:
        return []
    by_name = {x.name: x for x in rooms}
    out = []
    for p, m, i, node in r.expand(top["people"], "people"):
        r.fields(node, PERSON_FIELDS, p)
        if "pose" in m and "poses" in m:
            raise r.fail(m["poses"], f"{p}.poses", "give either pose or poses, not both")
        if "poses" in m:
            if not isinstance(m["poses"].value, list) or not m["poses"].value:
                raise r.fail(m["poses"], f"{p}.poses", "expected a list of [x, y, yaw]")
            raw = [r.numbers(v, f"{p}.poses[{k}]", 3) for k, v in enumerate(m["poses"].value)]
        else:
            raw = [r.numbers(r.get(m, "pose", p, node), f"{p}.pose", 3)]
        poses = tuple((a, b, c) for a, b, c in raw)
        room = None
        if "room" in m:
            room = r.text(m["room"], f"{p}.room")
            if room not in by_name:
                raise r.fail(m["room"], f"{p}.room", f"unknown room {room!r} (rooms: {', '.join(by_name) or 'none'})")
        elif rooms:
            first = next((x for x in rooms if x.contains(poses[0][0], poses[0][1])), None)
            room = first.name if first is not None else None
        model = r.text(m["model"], f"{p}.model") if "model" in m else "models/person.urdf"
        out.append(Person(_name(r.text(r.get(m, "name", p, node), f"{p}.name"), i), poses, room,
                          r.aliases(m, p, i), model))
    return out


def _settings(r: _Reader, top: dict) -> dict[str, Any]:
    """``settings: {base-candidates: 10, ...}``: values the program's dynamic variables take in this
    scene (numbers, names or booleans; ``--param`` overrides them)."""
    if "settings" not in top:
        return {}
    out = {}
    for k, v in r.mapping(top["settings"], "settings").items():
        value = v.value
        if isinstance(value, str) and value in r.params:
            value = r.params[value]
        if value is not None and not isinstance(value, int | float | str | bool):
            got = "a list" if isinstance(value, list) else "a mapping" if isinstance(value, dict) else repr(value)
            raise r.fail(v, f"settings.{k}", f"expected a number, a name or true/false, got {got}")
        if isinstance(value, float) and not math.isfinite(value):
            raise r.fail(v, f"settings.{k}", f"expected a finite number, got {value!r}")
        out[k.strip("*")] = value
    return out


def _locations(r: _Reader, top: dict, furniture: dict[str, Furniture]
               ) -> list[NamedLocation | PlacesAlong]:
    if "locations" not in top:
        return []
    entries = r.expand(top["locations"], "locations")
    out: list[NamedLocation | PlacesAlong] = []
    groups: dict[int, list[tuple[str, dict, int, _Node]]] = {}
    for entry in entries:
        groups.setdefault(id(entry[3]), []).append(entry)
    for group in groups.values():
        p, m, _, node = group[0]
        r.fields(node, ALONG_FIELDS if "along" in m else PLACE_FIELDS, p)
        if "along" in m:
            table = r.text(m["along"], f"{p}.along")
            if table not in furniture:
                raise r.fail(m["along"], f"{p}.along", f"unknown furniture {table!r}")
            inset = r.positive(m["inset"], f"{p}.inset", allow_zero=True) if "inset" in m else 0.15
            spacing = r.positive(m["spacing"], f"{p}.spacing") if "spacing" in m else 0.3
            names = [_name(r.text(r.get(mm, "name", pp, nn), f"{pp}.name"), i) for pp, mm, i, nn in group]
            out.append(PlacesAlong(tuple(names), table, inset, spacing))
            continue
        for pp, mm, i, nn in group:
            pose = r.numbers(r.get(mm, "pose", pp, nn), f"{pp}.pose", 3)
            support = r.text(mm["support"], f"{pp}.support") if "support" in mm else None
            if support is not None and support not in furniture:
                raise r.fail(mm["support"], f"{pp}.support", f"unknown furniture {support!r}")
            out.append(NamedLocation(_name(r.text(r.get(mm, "name", pp, nn), f"{pp}.name"), i),
                                     (pose[0], pose[1], pose[2]), support,
                                     r.number(mm["yaw"], f"{pp}.yaw") if "yaw" in mm else 0.0))
    return out


def places_along(spec: PlacesAlong, center: tuple[float, float], half: tuple[float, float], top: float,
                 yaw: float) -> list[NamedLocation]:
    """Poses for ``spec`` on a table top of half extents ``half`` (local x the long side) at ``center``."""
    n = len(spec.names)
    first = (n + 1) // 2
    out = []
    hx, hy = half
    cos, sin = math.cos(yaw), math.sin(yaw)
    for k, name in enumerate(spec.names):
        side, j, count = (-1.0, k, first) if k < first else (1.0, k - first, n - first)
        step = min(spec.spacing, (2 * hx - 0.2) / max(count, 1))
        lx = (j - (count - 1) / 2) * step
        ly = side * (hy - spec.inset)
        x = center[0] + cos * lx - sin * ly
        y = center[1] + sin * lx + cos * ly
        out.append(NamedLocation(name, (x, y, top), spec.table, yaw + (math.pi / 2 if side < 0 else -math.pi / 2)))
    return out


def _unique(names: list[str], what: str, source: str) -> None:
    seen = set()
    for n in names:
        if n in seen:
            raise SceneError(f"{source}: {what}: the name {n!r} is used twice")
        seen.add(n)


def load_scene(name_or_path: str | Path, overrides: dict[str, Any] | None = None,
               limits: Limits = DEFAULT_LIMITS) -> Scene:
    """A shipped scene by name (``kitchen``) or a scene file by path, read within ``limits``."""
    path = Path(name_or_path)
    if path.suffix in (".yaml", ".yml") or path.exists():
        try:
            text = read_input(path, limits.file_bytes)
        except InputError as e:
            raise SceneError(str(e)) from None
        return parse_scene(text, str(path), overrides=overrides, folder=str(path.parent), limits=limits)
    shipped = resources.files("semplan") / "data" / "scenes" / f"{name_or_path}.yaml"
    if not shipped.is_file():
        raise SceneError(f"unknown scene {str(name_or_path)!r}: give a shipped scene name "
                         f"({', '.join(shipped_scenes())}) or a .yaml file")
    return parse_scene(shipped.read_text(encoding="utf-8"), f"{name_or_path}.yaml", overrides=overrides,
                       folder=str(resources.files("semplan") / "data" / "scenes"), limits=limits)


def shipped_scenes() -> list[str]:
    folder = resources.files("semplan") / "data" / "scenes"
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml"))
