"""Descriptions by exclusion: a list of things less an exception ("the red cup and the blue cup but not
the green one"), and an exception that names what the scene lacks, refused naming it."""

import pytest

from semplan.language import SentenceError, parse
from semplan.lisp.types import Designator, Symbol
from semplan.world import load_scene

KITCHEN = load_scene("kitchen")


def _colours(actee) -> list[str]:
    things = actee if isinstance(actee, tuple) else (actee,)
    return [dict((p[0].name, p[1]) for p in d.properties)["color"].name for d in things]


@pytest.mark.parametrize("said, colours, note", [
    ("carry the yellow mug and the green mug over to the kitchen table but not the red one", ["yellow", "green"], True),
    ("take the blue, the yellow and the red cup but not the yellow one onto the tray", ["blue", "red"], False),
    ("could you shift the green cup and the red cup, not the blue one, to the dining table", ["green", "red"], None),
])
def test_a_list_less_an_exception_is_the_things_listed_but_those_it_names(said, colours, note):
    (s, *_) = parse(said, scene=KITCHEN)
    assert _colours(s.get("actee")) == colours
    if note is not None:   # a contrast said in commas is the contrast pass's, with its own note
        assert ("left as it is" in str(s.get("note"))) is note


@pytest.mark.parametrize("said", [
    "move each cup apart from the pink one onto the dining table",
    "put the red mug and the green mug but not the pink one on the tray",
])
def test_an_exception_the_scene_lacks_is_refused_naming_it(said):
    with pytest.raises(SentenceError, match="pink"):
        parse(said, scene=KITCHEN)


def test_an_exception_of_a_whole_kind_still_keeps_the_others():
    (s, *_) = parse("move all the mugs except for the yellow and the blue one to the dining table", scene=KITCHEN)
    actee = s.get("actee")
    assert isinstance(actee, tuple) and len(actee) == 2
    assert all(isinstance(d, Designator) and d.get("name") in (Symbol("cup-1"), Symbol("cup-2")) for d in actee)
