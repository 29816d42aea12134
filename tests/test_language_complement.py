"""The things an instruction has not named yet (the reader's ``_others``): "the rest of the cups", "the
other two", "the remaining ones" are the things of that type the sentence did not name before; a count
that does not match what is left is refused."""

import pytest

from semplan.language import SentenceError, parse
from semplan.lisp.types import Designator
from semplan.world import load_scene

KITCHEN = load_scene("kitchen")   # cups 1-4: red, green, blue, yellow


def _names(value) -> list[str]:
    things = value if type(value) is tuple else (value,)
    return [d.get("name").name for d in things if isinstance(d, Designator)]


def _last_actee(said: str):
    s = parse(said, scene=KITCHEN)[0]
    while s.get("then") is not None:
        s = s.get("then")
    return s.get("actee")


@pytest.mark.parametrize(("said", "left"), [
    ("carry the yellow cup to the dining table, then bring over the rest of the cups", ["cup-1", "cup-2", "cup-3"]),
    ("put the red mug and the blue mug onto the tray, then take the other two to the dining table", ["cup-2", "cup-4"]),
    ("move the green cup to the other table. then the remaining ones onto the tray", ["cup-1", "cup-3", "cup-4"]),
    ("put the red cup on the tray, then move the other three to the dining table", ["cup-2", "cup-3", "cup-4"]),
])
def test_what_is_left_is_what_was_not_moved_before(said, left):
    assert _names(_last_actee(said)) == left
    notes = str(parse(said, scene=KITCHEN)[0].get("note"))
    assert "except" in notes   # the reading says which it took them to be


def test_a_count_that_does_not_match_what_is_left_is_refused():
    with pytest.raises(SentenceError):   # three are left: "the other two" is not read as any two of them
        parse("move the blue cup onto the tray and then move the other two to the dining table", scene=KITCHEN)


def test_the_rest_of_nothing_named_is_refused():
    with pytest.raises(SentenceError, match="the rest"):
        parse("put the rest onto the tray", scene=KITCHEN)


def test_leaving_the_others_is_still_leaving_them():
    (s, *_) = parse("take the red cup to the dining table and leave the others where they are", scene=KITCHEN)
    assert s.get("then") is None and s.get("actee").get("color").name == "red"
    assert "leaving them" in str(s.get("note"))
