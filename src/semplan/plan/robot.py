"""The two interfaces plans run on, and the builtins that reach them.

``Robot`` (CRAM's process modules): ``go-to``, ``perceive``, ``pick``, ``place``, ``holding`` and
``robot-pose`` are task-tree nodes that delegate to ``ctx.robot`` (the PyBullet projection, a real
robot), and so do ``reference`` and ``next-solution`` (designator resolution); a robot in a home
(``HomeRobot``) adds ``say``, ``hand-over`` and ``perceive-all``; a robot whose wrist turns what it
holds has ``turn_held`` (the plan ``turn-held``). ``WorldKnowledge``: what
the rules may ask about the scene (``scene-objects``, ``goal-objects``, ``goal-locations``,
``support-of``, ``objects-for``, ``things-for``, ``places-for``; in a home ``person-for``, ``recipients-for``,
``other-rooms``, ``place-of``, ``words-for``, ``count-words``, ``where-words``), answered by ``ctx.knowledge`` (the scene's
description while interpreting; while a run is projected, that description with what an object
stands on read from the world). Without them, they fail with ``no-world``.

The plans hand the robot the ``Manner`` the program binds (``semplan.plan.manner``); a robot that
resolved its arguments (an object's name and pose, the base pose chosen) returns them in ``Acted``,
and the plan layer shows them on the plan's task node.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

from semplan.lisp.errors import failure
from semplan.lisp.functions import Builtin
from semplan.lisp.types import Designator, Symbol
from semplan.plan.manner import Manner, manner_of
from semplan.plan.tasks import Kind


@dataclass(frozen=True)
class Acted:
    """What a basic plan returns (``value``) and its arguments as the robot resolved them (``resolved``)."""

    value: Any
    resolved: tuple


@runtime_checkable
class Robot(Protocol):
    """What a backend provides; each method signals plan failures (``semplan.lisp.Failure``). The
    acting ones may return ``Acted`` (the value and the resolved arguments) or the value alone."""

    def go_to(self, location: Designator, manner: Manner) -> Any: ...

    def perceive(self, obj: Designator) -> Any: ...

    def pick(self, obj: Designator, manner: Manner) -> Any: ...

    def place(self, obj: Designator, location: Designator, manner: Manner) -> Any: ...

    def holding(self) -> Any: ...

    def robot_pose(self) -> Any: ...

    def reference(self, location: Designator, obj: Designator | None, manner: Manner) -> Any: ...

    def next_solution(self, location: Designator) -> Designator: ...


@runtime_checkable
class HomeRobot(Protocol):
    """What a robot in a home adds: ``say`` a text (recorded where the run is kept),
    ``hand_over`` the object it holds to a person it stands by, ``perceive_all`` the objects a
    designator describes that the camera sees from here (a question's answer comes from them)."""

    def say(self, text: str) -> Any: ...

    def hand_over(self, obj: Designator, person: Designator, manner: Manner) -> Any: ...

    def perceive_all(self, desig: Designator) -> Any: ...


@runtime_checkable
class WorldKnowledge(Protocol):
    """What the rules may ask about the scene; each method signals plan failures when it cannot answer."""

    def scene_objects(self, ctx: Any, type_: Any = None) -> tuple: ...

    def goal_objects(self, ctx: Any) -> tuple: ...

    def goal_locations(self, ctx: Any) -> tuple: ...

    def support_of(self, ctx: Any, obj: Any) -> Symbol: ...

    def objects_for(self, ctx: Any, desig: Any) -> tuple: ...

    def things_for(self, ctx: Any, desig: Any) -> tuple: ...

    def places_for(self, ctx: Any, location: Any, what: Any) -> tuple: ...


def _robot(ctx: Any, plan: str) -> Robot:
    robot = getattr(ctx, "robot", None)
    if robot is None:
        raise failure("no-world", Symbol(plan), message=f"{plan}: no world to act in (run with a scene)")
    return robot


def _designator(value: Any, plan: str, kind: str) -> Designator:
    if type(value) is not Designator:
        raise failure("designator-error", value,
                      message=f"{plan}: expected {kind} designator such as (an {kind} ...)")
    return value


def _done(ctx: Any, outcome: Any) -> Any:
    """The plan's value; resolved arguments are shown on the plan's task node."""
    if type(outcome) is not Acted:
        return outcome
    tasks = getattr(ctx, "tasks", None)
    if tasks is not None and tasks.current.kind == Kind.PLAN:
        tasks.current.args = outcome.resolved
    return outcome.value


def _go_to(ctx: Any, location: Any) -> Any:
    robot = _robot(ctx, "go-to")
    return _done(ctx, robot.go_to(_designator(location, "go-to", "location"), manner_of(ctx)))


def _perceive(ctx: Any, obj: Any) -> Any:
    robot = _robot(ctx, "perceive")
    return _done(ctx, robot.perceive(_designator(obj, "perceive", "object")))


def _pick(ctx: Any, obj: Any) -> Any:
    robot = _robot(ctx, "pick")
    return _done(ctx, robot.pick(_designator(obj, "pick", "object"), manner_of(ctx)))


def _place(ctx: Any, obj: Any, location: Any) -> Any:
    robot = _robot(ctx, "place")
    return _done(ctx, robot.place(_designator(obj, "place", "object"), _designator(location, "place", "location"),
                                  manner_of(ctx)))


def _holding(ctx: Any) -> Any:
    return _robot(ctx, "holding").holding()


def _robot_pose(ctx: Any) -> Any:
    return _robot(ctx, "robot-pose").robot_pose()


def _next_solution(ctx: Any, desig: Any) -> Any:
    robot = _robot(ctx, "next-solution")
    return robot.next_solution(_designator(desig, "next-solution", "location"))


def _say(ctx: Any, text: Any) -> Any:
    """Say ``text`` (a string) where the robot is: the robot's ``say`` records it (task tree, run)."""
    if not isinstance(text, str):
        raise failure("type-error", text, message="say: expected a string to say")
    return _done(ctx, _home_robot(ctx, "say").say(text))


def _hand_over(ctx: Any, obj: Any, person: Any) -> Any:
    robot = _home_robot(ctx, "hand-over")
    return _done(ctx, robot.hand_over(_designator(obj, "hand-over", "object"), _person(person, "hand-over"),
                                      manner_of(ctx)))


def _perceive_all(ctx: Any, desig: Any) -> Any:
    robot = _home_robot(ctx, "perceive-all")
    return _done(ctx, robot.perceive_all(_designator(desig, "perceive-all", "object")))


def _turn_held(ctx: Any, obj: Any, across: Any) -> Any:
    """Turn the held ``obj`` so that its longer side lies across ``across``'s (a robot whose wrist turns:
    the projection's ``turn_held``)."""
    robot = _robot(ctx, "turn-held")
    turn = getattr(robot, "turn_held", None)
    if turn is None:
        raise failure("no-world", Symbol("turn-held"), message="turn-held: this robot cannot turn what it holds")
    return _done(ctx, turn(_designator(obj, "turn-held", "object"), _designator(across, "turn-held", "object")))


def _person(value: Any, plan: str) -> Designator:
    if type(value) is not Designator or value.kind != Symbol("person"):
        raise failure("designator-error", value, message=f"{plan}: expected a person designator such as "
                                                         f"(a person (name anna))")
    return value


def _home_robot(ctx: Any, plan: str) -> Any:
    """A robot that speaks, hands things to people and looks at everything in a place (``HomeRobot``)."""
    robot = _robot(ctx, plan)
    if not isinstance(robot, HomeRobot):
        raise failure("no-world", Symbol(plan), message=f"{plan}: this robot cannot {plan}")
    return robot


def _asking(method: str, name: str) -> Any:
    """The builtin ``name``: ``ctx.knowledge``'s answer to ``method``."""
    def call(ctx: Any, *args: Any) -> Any:
        knowledge = getattr(ctx, "knowledge", None)
        if knowledge is None:
            raise failure("no-world", Symbol(name), message=f"{name}: no world to know about (run with a scene)")
        answer = getattr(knowledge, method)
        try:
            inspect.signature(answer).bind(ctx, *args)   # wrong arguments are the program's failure
        except TypeError as e:
            raise failure("type-error", message=f"{name}: {e}") from None
        return answer(ctx, *args)
    return call


def _reference(ctx: Any, desig: Any, obj: Any = None) -> Any:
    """Resolve a location designator now (for placing ``obj`` when given, else for the base)."""
    robot = _robot(ctx, "reference")
    return robot.reference(_designator(desig, "reference", "location"),
                           None if obj is None else _designator(obj, "reference", "object"), manner_of(ctx))


def plan_builtins() -> dict[Symbol, Builtin]:
    """The basic plans (task-tree nodes), designator resolution, and the world's knowledge."""
    table: dict[str, Callable[..., Any]] = {"go-to": _go_to, "perceive": _perceive, "pick": _pick, "place": _place,
             "holding": _holding, "robot-pose": _robot_pose, "say": _say, "hand-over": _hand_over,
             "perceive-all": _perceive_all, "turn-held": _turn_held}
    out = {Symbol(name): Builtin(name, fn, needs_context=True, task=True, simulator=True)
           for name, fn in table.items()}
    out[Symbol("next-solution")] = Builtin("next-solution", _next_solution, needs_context=True, simulator=True)
    out[Symbol("reference")] = Builtin("reference", _reference, needs_context=True, simulator=True)
    for name, method in (("scene-objects", "scene_objects"), ("goal-objects", "goal_objects"),
                         ("goal-locations", "goal_locations"), ("support-of", "support_of"),
                         ("objects-for", "objects_for"), ("things-for", "things_for"),
                         ("places-for", "places_for"), ("person-for", "person_for"),
                         ("recipients-for", "recipients_for"), ("other-rooms", "other_rooms"),
                         ("place-of", "place_of"), ("words-for", "words_for"), ("count-words", "count_words"),
                         ("where-words", "where_words"), ("holder-of", "holder_of"), ("things-on", "things_on")):
        out[Symbol(name)] = Builtin(name, _asking(method, name), needs_context=True, simulator=True)
    return out
