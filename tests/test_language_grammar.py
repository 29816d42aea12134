"""Classes of phrasing the strict grammar reads: declaratives
with a going verb, corrections that name a whole phrase after the command, going on to a second place
with no verb. Each test's sentences are this file's own, not the benchmark's command files."""

import math

import pytest

from semplan.language import SentenceError, parse
from semplan.lisp import Symbol, to_string
from semplan.pipeline import choose
from semplan.pipeline.settings import RunSettings
from semplan.pipeline.single import project
from semplan.world import World, load_scene


def read(sentence):
    return [to_string(r.without("note") if "note" in r else r) for r in parse(sentence, scene="kitchen")]


def same(sentence, plain):
    assert read(sentence) == read(plain), sentence


@pytest.mark.parametrize("sentence, plain", [
    ("the yellow mug goes to the tray", "put the yellow mug on the tray"),
    ("the mugs go over to the dining table", "put the mugs on the dining table"),
    ("the green cup moves to the kitchen table", "put the green cup on the kitchen table"),
    ("make sure the blue cups go to the tray", "put the blue cups on the tray"),
])
def test_a_thing_said_before_a_going_verb_is_where_it_should_go(sentence, plain):
    same(sentence, plain)


def test_a_thing_named_then_a_comma_and_a_command_is_still_the_command_s_it():
    same("the green mug, carry it to the tray", "carry the green mug to the tray")


@pytest.mark.parametrize("sentence, plain", [
    ("carry the green mug to the tray. no wait, make that the yellow mug", "carry the yellow mug to the tray"),
    ("bring the blue cup over to the kitchen table, sorry, the red one", "bring the red cup to the kitchen table"),
    ("move the yellow cup onto the tray, I mean the green cup", "move the green cup onto the tray"),
    # the phrase right before the correction: the plain rule, unchanged
    ("move the tray, sorry, the red cup to the dining table", "move the red cup to the dining table"),
    ("put the blue cup on the tray, no, on the dining table", "put the blue cup on the dining table"),
])
def test_a_correction_said_after_the_command_replaces_the_phrase_of_its_kind(sentence, plain):
    same(sentence, plain)


def test_a_correction_of_a_place_by_a_place_is_still_the_place():
    same("set the red cup down on the tray, sorry, the kitchen table", "put the red cup on the kitchen table")


@pytest.mark.parametrize("sentence, plain", [
    ("drive to the dining table and the kitchen table", "go to the dining table and go to the kitchen table"),
    ("head to the tray, then the dining table", "go to the tray, then go to the dining table"),
])
def test_going_on_to_another_place_keeps_the_going_verb(sentence, plain):
    same(sentence, plain)


def test_an_unknown_word_in_a_correction_is_still_named():
    with pytest.raises(SentenceError, match="spoon"):
        parse("take the red cup to the tray. actually make that the spoon", scene="kitchen")


@pytest.mark.parametrize("sentence, seen", [
    ("lift the cup on the left", "(an object (type cup) (side left))"),
    ("pick up the rightmost mug", "(an object (type cup) (side right))"),
    ("grab the closest cup", "(an object (type cup) (side near))"),
    ("pick up the mug beside the tray", "(an object (type cup) (near (an object (type tray))))"),
    ("take the thing right of the tray to the dining table", "(an object (rightof (an object (type tray))))"),
])
def test_which_thing_a_side_or_a_neighbour_tells_is_left_to_when_the_robot_looks(sentence, seen):
    assert seen in read(sentence)[0]


def test_a_side_of_things_whose_places_the_scene_fixes_is_still_told_before():
    assert read("go to the left table") == read("go to the kitchen table")
    with pytest.raises(SentenceError, match="cannot tell which place is meant"):
        parse("go to the table next to the tray", scene="kitchen")


def _seen_from_start(world, name):
    x0, y0, yaw = world.scene.robot.start
    (x, y, _), _ = world.pose(world.bodies[name].id)
    return -math.sin(yaw) * (x - x0) + math.cos(yaw) * (y - y0)


def test_the_cup_on_the_left_is_the_one_leftmost_where_the_robot_started_and_beside_is_nearest():
    world = World(load_scene("kitchen"), visuals=False)
    try:
        left = choose("lift the leftmost cup", world=world, seeds=1).chosen
        beside = choose("pick up the cup next to the tray", world=world, seeds=1).chosen
        assert left is not None and beside is not None
        for seed in (0, 1):
            world.reset(seed)
            cups = [o.name for o in world.scene.objects if o.type == "cup"]
            leftmost = max(cups, key=lambda n: _seen_from_start(world, n))
            tray = world.pose(world.bodies["tray"].id)[0]
            nearest = min(cups, key=lambda n: math.dist(world.pose(world.bodies[n].id)[0][:2], tray[:2]))
            result = project(left.program, world, RunSettings(seed=seed))
            assert result.success and result.metrics.grasps[-1][0] == leftmost
            result = project(beside.program, world, RunSettings(seed=seed))
            assert result.success and result.metrics.grasps[-1][0] == nearest
    finally:
        world.close()


@pytest.mark.parametrize("sentence, plain", [
    # a part said after its place, or alone (of the place named last)
    ("set the green cup on the kitchen table at the near end", "put the green cup on the near end of the kitchen table"),
    ("put the yellow mug on the kitchen table, on the right side", "put the yellow mug on the right of the kitchen table"),
    ("carry the red cup over to the kitchen table and put it down at the far corner",
     "carry the red cup to the kitchen table and put it on the corner of the kitchen table"),
    ("drive to the kitchen table and leave the blue mug on the edge",
     "go to the kitchen table and put the blue mug on the edge of the kitchen table"),
    ("put the green cup on the far end of the kitchen table and the red cup on the near end",
     "put the green cup on the far end of the kitchen table and put the red cup on the near end of the kitchen table"),
    ("put the red cup on the kitchen table in the centre of the long side",
     "put the red cup on the side of the kitchen table"),
    # "it" as a place: what was moved before; "there": the place named last
    ("carry the tray over to the kitchen table, then set the green cup on it", "carry the tray to the kitchen table, "
     "then put the green cup on the tray"),
    ("lift the tray and put the blue and the yellow cup on it", "lift the tray and put the blue and the yellow cup on "
     "the tray"),
    ("take the green cup to the kitchen table, then bring the red cup there",
     "take the green cup to the kitchen table, then bring the red cup to the kitchen table"),
    # shorthand, contractions, fillers
    ("yellow mug -> tray", "put the yellow mug on the tray"),
    ("carry cups to the kitchen table w/ the tray", "carry the cups to the kitchen table with the tray"),
    ("wheres the green mug", "find the green mug"),
    ("move the red mug to the tray, either one will do", "move the red mug to the tray"),
    ("could you move the yellow cup over there onto the tray", "move the yellow cup onto the tray"),
    # corrections of a phrase by a phrase with "one"
    ("carry the red mug, or rather the green one, to the tray", "carry the green mug to the tray"),
    ("lift the blue one, correction, the yellow one", "lift the yellow one"),
])
def test_parts_pronouns_shorthand_and_corrections(sentence, plain):
    same(sentence, plain)


def test_a_part_with_no_place_named_before_is_still_refused():
    with pytest.raises(SentenceError):
        parse("put the red cup at the far end", scene="kitchen")


def test_a_self_correction_says_what_it_took_back():
    note = parse("lift the green, no, the yellow cup", scene="kitchen")[0]["note"]
    assert "taking back 'the green'" in note


@pytest.mark.parametrize("sentence, plain", [
    ("carry the green cup to the tray and leave the others where they are", "carry the green cup to the tray"),
    ("move the yellow mug onto the tray; the rest can stay put", "move the yellow mug onto the tray"),
    ("lift the red cup, keep the tray as it is", "lift the red cup"),
    ("bring the tray over to the kitchen table, leaving the mugs alone", "bring the tray to the kitchen table"),
    ("put one cup on the tray and leave the rest on the table", "put one cup on the tray"),
    ("carry all the mugs to the tray, except keep the green and yellow ones",
     "carry all the mugs except the green one and the yellow one to the tray"),
])
def test_a_clause_asking_things_to_stay_as_they_are_asks_nothing(sentence, plain):
    same(sentence, plain)
    assert "as leaving them as they are" in parse(sentence, scene="kitchen")[0].get("note", "") or "except" in sentence


def test_leaving_a_thing_somewhere_is_still_putting_it_there():
    same("leave the green mug on the kitchen table", "put the green mug on the kitchen table")
    with pytest.raises(SentenceError):
        parse("leave the others", scene="kitchen")   # nothing named before: no reading


def test_several_exceptions_are_all_left_out():
    reading = read("move all the cups except the red and the blue one to the tray")[0]
    assert "cup-1" not in reading and "cup-3" not in reading and "cup-2" in reading and "cup-4" in reading


@pytest.mark.parametrize("sentence, plain, note", [
    ("carry the yellow cup to the kitchen tabel", "carry the yellow cup to the kitchen table",
     "read 'kitchen tabel' as 'kitchen table'"),
    ("put the blue cup on the dinning tbale", "put the blue cup on the dining table", "as 'dining table'"),
    ("lift th red cup", "lift the red cup", "read 'th' as 'the'"),
    ("grab the yelow mug", "grab the yellow mug", "read 'yelow' as 'yellow'"),
    ("lift the grean cup", "lift the green cup", "read 'grean' as 'green'"),       # not 'great' (nothing)
    ("lok for the yellow cup", "look for the yellow cup", "read 'lok' as 'look'"),  # a verb phrase's word
    ("mov the blue cup to the tray", "move the blue cup to the tray", "read 'mov' as 'move'"),  # not 'mop'
])
def test_misspellings_inside_phrases_and_the_likelier_of_two_corrections(sentence, plain, note):
    same(sentence, plain)
    assert note in parse(sentence, scene="kitchen")[0]["note"]


def test_a_word_two_edits_from_a_phrase_s_word_is_not_guessed():
    with pytest.raises(SentenceError, match="dining"):
        parse("put the cup on the dining tbel", scene="kitchen")


@pytest.mark.parametrize("sentence, plain", [
    ("kitchen table, the yellow mug", "put the yellow mug on the kitchen table"),
    ("yellow cup onto the tray, green cup onto the kitchen table",
     "put the yellow cup onto the tray and put the green cup onto the kitchen table"),
    ("the green mug, carry it, kitchen table", "carry the green mug to the kitchen table"),
])
def test_goals_said_without_a_verb_in_a_note_s_style(sentence, plain):
    same(sentence, plain)


@pytest.mark.parametrize("sentence, plain", [
    ("bring the tray with the green cup on it to the kitchen table",
     "put the green cup on the tray, then bring the tray to the kitchen table"),
    ("the tray should go to the kitchen table, with three mugs on it",
     "put three mugs on the tray, then put the tray on the kitchen table"),
])
def test_a_thing_with_things_on_it_that_are_not_there_yet_is_loaded_first(sentence, plain):
    assert read(plain)[0] in read(sentence)


def test_a_thing_with_things_on_it_is_still_also_a_description():
    readings = read("carry the tray with the yellow cup on it to the kitchen table")
    assert any("(with (an object (type cup) (color yellow)))" in r for r in readings)


@pytest.mark.parametrize("sentence, plain", [
    ("set three places at the dining table", "set the dining table for three"),
    ("could you set 2 place settings", "set the table for 2"),
    ("lay the dining table with the blue and the yellow mugs", "put the blue and the yellow mugs on the dining table"),
    ("set the table with all the cups, please", "put all the cups on the table"),
    ("make the kitchen table ready for two", "set the kitchen table for two"),
    ("carry the green mug over to one of the places on the dining table", "carry the green mug to the dining table"),
    ("put one mug at a place setting on the dining table", "put one mug on the dining table"),
])
def test_setting_a_table_as_people_say_it(sentence, plain):
    same(sentence, plain)


def test_a_thing_at_each_place_is_not_read_as_one_thing():
    # one thing at each place of a table is the table set (one at each place), never one mug; the note says so
    readings = parse("put a mug at every place on the dining table", scene="kitchen")
    assert readings[0].get("dispositivematerialaction") == Symbol("set")
    assert "setting" in str(readings[0].get("note"))
    with pytest.raises(SentenceError):   # one named thing cannot be at each place
        parse("put the red mug at every place on the dining table", scene="kitchen")


def test_setting_a_table_with_the_tray_still_uses_the_tray():
    same("set the table with the tray", "set the table using the tray")


@pytest.mark.parametrize("sentence, seen", [
    ("lift the mug closest to the tray", "(an object (type cup) (nearest (an object (type tray))))"),
    ("lift the green mug closest to the tray", "(an object (type cup) (color green) (name cup-2))"),   # the one green mug
    ("grab the one nearest the tray", "(an object (nearest (an object (type tray))))"),
    ("put the three cups nearest you on the dining table", "(an object (type cup) (side near) (quantity 3))"),
    ("pick up the mug farthest from you", "(an object (type cup) (side far))"),
])
def test_nearest_to_a_thing_or_to_the_robot_is_told_when_it_looks(sentence, seen):
    assert seen in read(sentence)[0]


def test_the_table_with_the_mugs_on_it_is_where_they_stand_when_going_there():
    assert "(with (an object (type cup)))" in read("drive to the table with the mugs on it")[0]


def test_the_n_nearest_cups_are_n_different_cups():
    world = World(load_scene("kitchen"), visuals=False)
    try:
        chosen = choose("put the two cups nearest you on the dining table", world=world, seeds=1).chosen
        assert chosen is not None
        world.reset(0)
        x0, y0, _ = world.scene.robot.start
        cups = sorted((o.name for o in world.scene.objects if o.type == "cup"),
                      key=lambda n: math.dist(world.pose(world.bodies[n].id)[0][:2], (x0, y0)))
        result = project(chosen.program, world, RunSettings(seed=0))
        assert result.success and sorted(g[0] for g in result.metrics.grasps) == sorted(cups[:2])
    finally:
        world.close()


@pytest.mark.parametrize("sentence, plain", [
    ("walk the green cup over to the kitchen table", "carry the green cup to the kitchen table"),
    ("put the yellow and green cups on the tray and roll it to the kitchen table",
     "put the yellow and green cups on the tray and carry the tray to the kitchen table"),
    ("observe the blue mug", "find the blue mug"),
    ("Friday could you lift the yellow cup", "lift the yellow cup"),
    ("go and stand in front of the dining table", "go to the dining table"),
    ("take a look around the kitchen table for the red cup", "search the kitchen table for the red cup"),
])
def test_verbs_by_class_and_a_name_before_a_request(sentence, plain):
    same(sentence, plain)


def test_an_unknown_name_not_before_a_request_is_still_unknown():
    with pytest.raises(SentenceError, match="unknown word 'friday'"):
        parse("Friday lift the yellow cup", scene="kitchen")


@pytest.mark.parametrize("sentence, plain", [
    ("carry the red mug to the tray, no wait, carry the yellow one", "carry the yellow mug to the tray"),
    ("move the green cup onto the tray, sorry, lift the blue cup", "lift the blue cup"),
    ("put the blue cup on the tray, oops, put it on the kitchen table", "put the blue cup on the kitchen table"),
])
def test_a_correction_followed_by_a_command_takes_back_the_command_before(sentence, plain):
    same(sentence, plain)


@pytest.mark.parametrize("sentence, plain", [
    ("I would like the kitchen table set for two", "set the kitchen table for two"),
    ("what I want is the mugs on the tray except the green one", "put the mugs except the green one on the tray"),
])
def test_wishes_with_the_verb_after_the_thing_and_exceptions_after_the_place(sentence, plain):
    assert read(sentence)[0] == read(plain)[0]   # the first reading (a wish has others: to the speaker)


def test_the_table_with_the_mugs_on_it_is_a_place_the_robot_finds_and_the_cup_nearest_it_is_the_held_one():
    world = World(load_scene("kitchen"), visuals=False)
    try:
        for sentence in ("drive to the table with the mugs on it", "lift the cup nearest you and put it on the tray"):
            chosen = choose(sentence, world=world, seeds=1).chosen
            assert chosen is not None
            assert project(chosen.program, world, RunSettings(seed=0)).success, sentence
    finally:
        world.close()


def test_a_thing_named_then_a_request_with_no_comma_is_the_request_s_it():
    same("the green mug can you lift it", "lift the green mug")
