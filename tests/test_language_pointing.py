"""Places said by pointing: "there", "over there", "back there" are a place said before in the utterance
(a table, the tray, where a thing was taken from), never the thing being moved or one like it; with no
place said before they are refused, asking which place."""

import pytest

from semplan.language import SentenceError, parse
from semplan.lisp.types import Designator, Symbol
from semplan.world import load_scene

KITCHEN = load_scene("kitchen")


def _steps(s) -> list:
    """The commands of a semspec, first to last."""
    if s.get("first") is None:
        return [s]
    return [*_steps(s.get("first")), *_steps(s.get("then"))]


def _where(step) -> Designator:
    (relation, target), *_ = step.get("placement").properties
    assert relation == Symbol("on")
    return target


def _type(d: Designator) -> str:
    return dict((p[0].name, p[1]) for p in d.properties)["type"].name


@pytest.mark.parametrize("said", [
    "could you set the yellow mug over there",
    "I'd like the green one right there please",
    "shove the blue cup back there",
    "go over there and fetch me the red mug",
])
def test_there_with_no_place_said_before_asks_which_place(said):
    with pytest.raises(SentenceError, match="refers to no place named before it: say which place"):
        parse(said, scene=KITCHEN)


@pytest.mark.parametrize("said, kind", [
    ("head over to the kitchen table and then drop the yellow mug there", "table"),
    ("first carry the tray to the dining table, then leave the blue cup over there", "table"),
    ("lift the tray and set the green mug down there", "tray"),
    ("grab the red cup off the tray and afterwards put it back there", "tray"),
])
def test_there_is_the_place_said_before_it(said, kind):
    (s, *_) = parse(said, scene=KITCHEN)
    last = _steps(s)[-1]
    assert _type(_where(last)) == kind
    assert _type(last.get("actee")) != kind


def test_there_is_never_the_thing_moved_nor_one_of_its_kind():
    (s, *_) = parse("put the red cup on the kitchen table, then move the blue cup over there", scene=KITCHEN)
    assert _type(_where(_steps(s)[-1])) == "table"
    with pytest.raises(SentenceError, match="say which place"):   # a cup named before is no place
        parse("take the red cup and put the blue cup there", scene=KITCHEN)


def test_here_is_still_the_speaker():
    (s, *_) = parse("set the yellow mug down over here", scene=KITCHEN)
    assert s.get("recipient") == Symbol("me")
