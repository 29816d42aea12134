"""Things in words, as the robot says them: "the red cup", "2 cups on the dining table", "on the tray".

The plans build a question's answer with these from what the robot perceived (``words-for``,
``count-words``, ``where-words``), and the instruction's goal checks the answer against the same
words made from what is really there, so the two agree exactly when the robot saw right.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from semplan.lisp.printer import to_string
from semplan.lisp.types import Designator, Symbol
from semplan.world.scene import Scene

WHERE = ("on", "in")   # the relations a question's place is given by


def _prop(desig: Designator, key: str) -> Any:
    return next((p[1] for p in desig.properties if p[0].name == key), None)


def _text(value: Any) -> str:
    return value.name if isinstance(value, Symbol) else to_string(value, readably=False)


def name_words(scene: Scene, name: str) -> str:
    """A scene thing's, room's or person's name as said: its first alias ("the dining table"), else
    its name with spaces ("the coffee table"); people by name ("Anna")."""
    person = next((p for p in scene.people if p.name == name), None)
    if person is not None:
        return person.name.capitalize()
    things: list[Any] = [*scene.furniture, *scene.objects, *scene.rooms]
    thing = next((t for t in things if t.name == name), None)
    aliases = [a for a in getattr(thing, "aliases", ()) if a.startswith("the ")]
    return aliases[0] if aliases else "the " + name.replace("-", " ")


def thing_words(scene: Scene, desig: Any) -> str:
    """One thing in words: a movable object by colour and type ("the red cup"), furniture, a room or a
    person by name ("the dining table", "the kitchen", "Anna")."""
    if isinstance(desig, Symbol):
        return name_words(scene, desig.name)
    if not isinstance(desig, Designator):
        return to_string(desig, readably=False)
    name, kind, colour = _prop(desig, "name"), _prop(desig, "type"), _prop(desig, "color")
    movable = {o.name for o in scene.objects}
    if name is not None and (desig.kind.name in ("room", "person") or _text(name) not in movable):
        return name_words(scene, _text(name))
    words = ["the", *([_text(colour)] if colour is not None else []), _text(kind) if kind is not None else "thing"]
    return " ".join(words)


def list_words(scene: Scene, things: Sequence[Any]) -> str:
    """Several things in words, in the scene's order: "the red cup, the blue cup and the tray"; none:
    "nothing"."""
    if not things:
        return "nothing"
    order = {o.name: i for i, o in enumerate(scene.objects)}

    def key(d: Any) -> tuple[int, str]:
        name = _prop(d, "name") if isinstance(d, Designator) else None
        text = _text(name) if name is not None else ""
        return (order.get(text, len(order)), text)

    words = [thing_words(scene, d) for d in sorted(things, key=key)]
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " and " + words[-1]


def where_words(scene: Scene, desig: Any) -> str:
    """Where a question looks, in words: "on the tray", "in the kitchen" (empty where it says none)."""
    if not isinstance(desig, Designator):
        return ""
    for relation in WHERE:
        where = _prop(desig, relation)
        if where is not None:
            return f"{relation} {thing_words(scene, where)}"
    return ""


def count_words(scene: Scene, n: int, desig: Any) -> str:
    """How many of a kind, in words, with where: "2 cups on the dining table", "1 cup", "no bowls"."""
    kind = _prop(desig, "type") if isinstance(desig, Designator) else None
    colour = _prop(desig, "color") if isinstance(desig, Designator) else None
    noun = _text(kind) if kind is not None else "thing"
    number = "no" if n == 0 else str(n)
    words = [number, *([_text(colour)] if colour is not None else []), noun + ("" if n == 1 else "s")]
    where = where_words(scene, desig)
    return " ".join(words + ([where] if where else []))
