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


def _props(d) -> dict:
    return {p[0].name: p[1] for p in d.properties}


@pytest.mark.parametrize("said, key, target", [
    ("lift whichever mug is closest to the tray", "nearest", "tray"),
    ("grab the one nearer to the tray", "nearest", "tray"),
    ("take the cup that's furthest away from the tray over to the dining table", "farthest", "tray"),
    ("hand me the mug farthest from the tray", "farthest", "tray"),
])
def test_a_superlative_of_distance_after_its_noun_is_an_order_not_a_place(said, key, target):
    (s, *_) = parse(said, scene=KITCHEN)
    actee = s.get("actee")
    assert _props(_props(actee)[key])["type"] == Symbol(target)
    assert "near" not in _props(actee)


@pytest.mark.parametrize("said, pole, rank", [
    ("grab the third mug from the right", "right", 3),
    ("pick the first cup from the left up", "left", 1),
    ("set the mug nearest the edge down on the tray", "edge", None),
    ("lift the cup closest to the edge of the kitchen table", "edge", None),
])
def test_orders_the_run_measures_are_a_side_and_a_rank(said, pole, rank):
    (s, *_) = parse(said, scene=KITCHEN)
    props = _props(s.get("actee"))
    assert props["side"] == Symbol(pole) and props.get("rank") == rank


@pytest.mark.parametrize("said, word", [
    ("grab the sixth mug from the left", "sixth"),
    ("bring the middle mug to the dining table", "middle"),
])
def test_an_order_that_picks_no_one_thing_is_refused_saying_why(said, word):
    with pytest.raises(SentenceError, match=word):
        parse(said, scene=KITCHEN)


def test_a_superlative_is_never_where_a_thing_goes():
    with pytest.raises(SentenceError, match="which thing"):
        parse("move the mug closest to the tray", scene=KITCHEN)


def test_an_order_among_one_thing_is_that_thing_and_the_note_says_so():
    (s, *_) = parse("lift the tray closest to the edge", scene=KITCHEN)
    assert _props(s.get("actee"))["name"] == Symbol("tray")
    assert "one tray" in str(s.get("note"))


def test_the_others_after_a_step_stay_a_step_of_their_own():
    (s, *_) = parse("set the yellow mug onto the tray and the others onto the dining table", scene=KITCHEN)
    assert _colours(s.get("first").get("actee")) == ["yellow"]
    assert len(s.get("then").get("actee")) == 3


@pytest.mark.parametrize("said, kept", [
    ("carry the mugs, all but the yellow one, over to the dining table", 3),
    ("move the cups, except for the red one and the green one, onto the dining table", 2),
    ("shift the mugs, but not the blue one, to the dining table", 3),
])
def test_an_exception_set_off_in_commas_after_a_plural_takes_its_things_out(said, kept):
    (s, *_) = parse(said, scene=KITCHEN)
    actee = s.get("actee")
    assert isinstance(actee, tuple) and len(actee) == kept


@pytest.mark.parametrize("said, kept", [
    ("the mug that isn't blue, isn't red and isn't green: carry it over to the dining table", 1),
    ("move the cups that are not yellow and not green onto the dining table", 2),
    ("take the mugs which are not red, not blue over to the dining table", 2),
])
def test_an_exception_said_again_leaves_out_one_more(said, kept):
    (s, *_) = parse(said, scene=KITCHEN)
    actee = s.get("actee")
    assert len(actee) == kept if isinstance(actee, tuple) else kept == 1


def test_a_superlative_of_distance_among_one_thing_is_that_thing_noted():
    (s, *_) = parse("lift the tray nearest the red cup", scene=KITCHEN)
    assert _props(s.get("actee"))["name"] == Symbol("tray") and "one tray" in str(s.get("note"))


@pytest.mark.parametrize("said, kept", [
    ("shift the mugs onto the tray but keep the yellow one over here", "yellow"),
    ("carry all the mugs to the dining table, but leave the green one right there on the kitchen table", "green"),
    ("place every cup on the tray but keep the red one where it is", "red"),
])
def test_a_thing_kept_where_it_is_after_a_plural_is_left_out_not_a_place(said, kept):
    (s, *_) = parse(said, scene=KITCHEN)
    assert s.get("recipient") is None   # "here" is where the kept one stays, not "to me"
    colour = {o.name: o.color for o in KITCHEN.objects}
    left = [colour[dict((p[0].name, p[1]) for p in d.properties)["name"].name] for d in s.get("actee")]
    assert kept not in left and len(left) == 3
    assert "stays" in str(s.get("note"))
    (relation, target), *_ = s.get("placement").properties
    assert dict((p[0].name, p[1]) for p in target.properties)["type"].name in ("tray", "table")


@pytest.mark.parametrize("said, left", [
    ("set the ones that aren't yellow on the tray", {"red", "green", "blue"}),
    ("hand me those which are not green and not blue", {"red", "yellow"}),
    ("put the ones apart from the red one onto the dining table", {"green", "blue", "yellow"}),
])
def test_the_ones_with_nothing_named_before_are_every_thing_of_the_kind_less_the_exception(said, left):
    (s, *_) = parse(said, scene=KITCHEN)
    colour = {o.name: o.color for o in KITCHEN.objects}
    names = [dict((p[0].name, p[1]) for p in d.properties)["name"].name for d in s.get("actee")]
    assert {colour[n] for n in names} == left and "tray" not in names
    assert "as every cup" in str(s.get("note"))


@pytest.mark.parametrize("said", [
    "carry the remaining mugs over to the dining table",
    "now put the rest of the cups onto the tray please",
])
def test_the_rest_with_nothing_named_before_is_all_of_them_noted(said):
    (s, *_) = parse(said, scene=KITCHEN)
    assert dict((p[0].name, p[1]) for p in s.get("actee").properties)["quantity"] == Symbol("all")
    assert "nothing named before is left out" in str(s.get("note"))


@pytest.mark.parametrize("said", [
    "set the other mugs on the tray",          # "other" says some were meant before: none was
    "grab a mug and then put the rest of the mugs on the tray",   # which mug is not told: not all of them
])
def test_the_rest_after_a_thing_not_told_apart_stays_refused(said):
    with pytest.raises(SentenceError):
        parse(said, scene=KITCHEN)


@pytest.mark.parametrize("said, side", [
    ("grab the last mug from the left", "right"),
    ("hand me the last one from the right", "left"),
])
def test_the_last_from_a_side_is_the_first_from_the_other(said, side):
    (s, *_) = parse(said, scene=KITCHEN)
    props = dict((p[0].name, p[1]) for p in s.get("actee").properties)
    assert props["side"] == Symbol(side) and props["rank"] == 1


def test_an_order_from_a_side_said_with_one_is_an_order_not_a_place():
    (s, *_) = parse("set the third one from the left on the tray", scene=KITCHEN)
    props = dict((p[0].name, p[1]) for p in s.get("actee").properties)
    assert props["side"] == Symbol("left") and props["rank"] == 3 and "on" not in props
