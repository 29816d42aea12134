"""What a scene lets adjectives mean before anything runs: sizes measured from the models (the same model
at a larger scale is bigger; of different models, the larger box), shapes from the models' boxes ("flat",
"tall", "long", "wide"), and left/right/near/far seen from where the robot starts, for things whose
place the scene fixes (furniture; an object's place is random until the robot looks)."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from semplan.errors import SemplanError
from semplan.language.modelshapes import model_extent

SAME = 0.01   # m (or scale): measures closer than this do not tell things apart


SHAPE_APART = 0.1   # a thing is the most so of a shape when the next is at least 10% less so
SHAPES: dict[str, Callable[[tuple[float, float, float]], float]] = {   # larger: more so (a box's x, y, z)
    "big": lambda e: e[0] * e[1] * e[2], "small": lambda e: -e[0] * e[1] * e[2],
    "flat": lambda e: -e[2] / max(e[0], e[1], 1e-9), "tall": lambda e: e[2], "low": lambda e: -e[2],
    "long": lambda e: max(e[0], e[1]), "wide": lambda e: min(e[0], e[1]), "narrow": lambda e: -min(e[0], e[1]),
}


class AdjectiveError(SemplanError, ValueError):
    """An adjective that does not pick out a thing in the scene: says why."""


@dataclass(frozen=True)
class Thing:
    """A scene thing as adjectives see it: its model and scale (its size), and its place where fixed."""

    name: str
    type: str
    color: str | None
    furniture: bool
    model: str
    scale: float
    position: tuple[float, float] | None
    owner: str | None = None
    holds: tuple[tuple[str, int], ...] = ()   # the scene's ``holds``: at most n things of a type fit on it
    on: str | None = None                     # what an object stands on at the start
    model_file: str | None = None             # the model as found (next to the scene, or pybullet_data's)

    def extent(self) -> tuple[float, float, float] | None:
        """Its bounding box's lengths (x, y, z in metres, scaled), measured from its model; None if unknown."""
        box = model_extent(self.model_file or self.model)
        return None if box is None else (box[0] * self.scale, box[1] * self.scale, box[2] * self.scale)


@dataclass(frozen=True)
class SceneFacts:
    """The things of a scene, where the robot starts (x, y, yaw) and who speaks (whose "my" things are)."""

    things: tuple[Thing, ...]
    robot: tuple[float, float, float]
    speaker: str | None = None

    def owned(self, whose: str, word: str, kind: str | None, colour: str | None) -> tuple[Thing, ...] | None:
        """The things of ``kind`` (and ``colour``) a possessive picks out: the speaker's ("my", "our") or
        the robot's ("your"); ``None`` where the scene says nobody owns anything (then "my cup" is the
        cup); an ``AdjectiveError`` where it says whose things are but none of these are theirs."""
        if not any(t.owner for t in self.things):
            return None
        owner = "robot" if whose == "listener" else self.speaker
        noun = (kind or "thing") + "s"
        if owner is None:
            raise AdjectiveError(f"{word!r}: the scene says whose things are but not who is speaking "
                                 f"(its speaker field)")
        things = tuple(t for t in self.candidates(kind, colour) if t.owner == owner)
        if not things:
            raise AdjectiveError(f"{word!r}: none of the scene's {noun} is {owner}'s")
        return things

    def candidates(self, kind: str | None, colour: str | None) -> list[Thing]:
        return [t for t in self.things if (kind is None or t.type == kind) and (colour is None or t.color == colour)
                and (kind is not None or not t.furniture)]

    def pick(self, adjective: tuple[str, Any], word: str, kind: str | None, colour: str | None,
             plural: bool) -> tuple[Thing, ...]:
        """The things of ``kind`` (and ``colour``) the adjective picks out: the smallest or biggest, the
        leftmost, rightmost, nearest or farthest; an ``AdjectiveError`` where it does not tell them apart."""
        things = self.candidates(kind, colour)
        noun = (kind or "thing") + "s"
        if len(things) <= 1 and adjective[0] != "ordinal":
            return tuple(things)
        dimension, pole = adjective
        if dimension == "ordinal":
            n = int(pole)
            if n > len(things):
                raise AdjectiveError(f"{word!r}: the scene has {len(things)} {noun}, not {n}")
            return (things[n - 1 if n > 0 else -1],)
        if dimension == "size" and len({t.model for t in things}) == 1:
            measures = [t.scale for t in things]
            if max(measures) - min(measures) < SAME:
                raise AdjectiveError(f"{word!r} does not tell the {noun} apart: they are all the same size")
            best = min(measures) if pole == "small" else max(measures)
        elif dimension in ("size", "shape"):   # of different models, or a shape: their measured boxes
            return self._by_shape(things, pole, word, noun, plural)
        else:
            if any(t.position is None for t in things):
                raise AdjectiveError(f"{word!r} does not tell the {noun} apart: where each stands is known "
                                     f"only once the robot looks; name the one meant (by colour or place)")
            measures = [self._seen(t, pole) for t in things]
            if max(measures) - min(measures) < SAME:
                raise AdjectiveError(f"{word!r} does not tell the {noun} apart from where the robot starts")
            best = max(measures)
        chosen = tuple(t for t, m in zip(things, measures) if abs(m - best) < SAME)
        if not plural and len(chosen) > 1:
            raise AdjectiveError(f"{word!r} leaves {len(chosen)} {noun}: name the one meant")
        return chosen

    def _by_shape(self, things: list[Thing], pole: str, word: str, noun: str, plural: bool) -> tuple[Thing, ...]:
        """The things a size or shape adjective picks out by their models' measured boxes ("the flat
        thing", "the tall table", "the big thing" of a tray and cups): the most so, where that stands
        apart from the others by ``SHAPE_APART`` of its measure."""
        extents = [t.extent() for t in things]
        if any(e is None for e in extents):
            raise AdjectiveError(f"{word!r}: semplan cannot measure the {noun}' models; name the one meant")
        measures = [SHAPES[pole](e) for e in extents if e is not None]
        ranked = sorted(measures, reverse=True)
        best = ranked[0]
        chosen = tuple(t for t, m in zip(things, measures) if best - m <= SHAPE_APART * abs(best))
        if len(chosen) == len(things):
            raise AdjectiveError(f"{word!r} does not tell the {noun} apart: their shapes are alike in that")
        if not plural and len(chosen) > 1:
            raise AdjectiveError(f"{word!r} leaves {len(chosen)} {noun}: name the one meant")
        return chosen

    def start_furniture(self) -> Thing | None:
        """The furniture nearest where the robot starts: where "come back" returns to."""
        x, y, _ = self.robot
        furniture = [t for t in self.things if t.furniture and t.position is not None]
        if not furniture:
            return None
        return min(furniture, key=lambda t: math.hypot(t.position[0] - x, t.position[1] - y))  # type: ignore[index]

    def _seen(self, thing: Thing, pole: str) -> float:
        """How far ``thing`` is toward ``pole`` as the robot sees it from its start (larger: more so)."""
        assert thing.position is not None
        x, y, yaw = self.robot
        dx, dy = thing.position[0] - x, thing.position[1] - y
        lateral = -math.sin(yaw) * dx + math.cos(yaw) * dy   # positive: to the robot's left
        ahead = math.cos(yaw) * dx + math.sin(yaw) * dy       # positive: in front of the robot
        distance = math.hypot(dx, dy)
        facing = ahead / distance if distance else 1.0             # 1: straight ahead, -1: straight behind
        return {"left": lateral, "right": -lateral, "far": distance, "near": -distance, "front": facing,
                "back": -facing}[pole]


def scene_facts(scene: Any) -> SceneFacts:
    """The facts adjectives need from a ``Scene``."""
    found = getattr(scene, "model_path", lambda model: model)
    things = [Thing(f.name, f.type, None, True, f.model, f.scale, (f.pose[0], f.pose[1]), model_file=found(f.model))
              for f in scene.furniture]
    things += [Thing(o.name, o.type, o.color, False, o.model, o.scale, None, getattr(o, "owner", None),
                     tuple(getattr(o, "holds", ())), getattr(o, "on", None), found(o.model))
               for o in scene.objects]
    return SceneFacts(tuple(things), tuple(scene.robot.start), getattr(scene, "speaker", None))


__all__ = ["AdjectiveError", "SceneFacts", "Thing", "scene_facts"]
