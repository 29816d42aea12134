"""Instructions as people say them: words that carry nothing for the action, typos and contractions,
morphology, verbs by class, noun phrases the scene resolves, clause structure, and the bugs of reading."""

import json

import pytest
from typer.testing import CliRunner

from semplan.cli import app
from semplan.language import SentenceError, load_lexicon, parse
from semplan.language.morphology import plurals, verb_forms
from semplan.language.normalise import levenshtein, near_words, nearest
from semplan.language.verbclasses import VerbTableError, senses_of_classes
from semplan.lisp import to_string

runner = CliRunner()


def read(sentence, **kw):
    return [to_string(r) for r in parse(sentence, scene="kitchen", **kw)]


def same(sentence, plain):
    assert read(sentence) == read(plain), sentence


# -- robust reading ---------------------------------------------------------------------------------

@pytest.mark.parametrize("sentence, plain", [
    ("hey robot, put the red cup on the tray", "put the red cup on the tray"),
    ("Tiago, put the red cup on the tray", "put the red cup on the tray"),
    ("hey Tiago put the red cup on the tray", "put the red cup on the tray"),
    ("put the red cup on the tray, Tiago.", "put the red cup on the tray"),
    ("uh put the um red cup on the uh tray", "put the red cup on the tray"),
    ("okay so put the red cup on the tray", "put the red cup on the tray"),
    ("I would like for you to put the red cup on the tray", "put the red cup on the tray"),
    ("I need you to put the red cup on the tray, thanks", "put the red cup on the tray"),
    ("go ahead and put the red cup on the tray", "put the red cup on the tray"),
    ("would you mind putting the red cup on the tray", "put the red cup on the tray"),
    ("put my red cup on the tray", "put the red cup on the tray"),
    ("put this red cup on that tray", "put the red cup on the tray"),
    ("the red cup goes on the tray", "put the red cup on the tray"),
    ("I want the red cup on the tray", "put the red cup on the tray"),
    ("make sure the red cup is on the tray", "put the red cup on the tray"),
    ("the tray needs the red cup", "put the red cup on the tray"),
])
def test_words_that_carry_nothing_for_the_action_never_stop_a_parse(sentence, plain):
    assert read(sentence)[0] == read(plain)[0]


def test_an_unknown_content_word_is_still_a_refusal_that_names_it():
    with pytest.raises(SentenceError, match="unknown word 'spatula'"):
        parse("hey robot, put the spatula on the tray", scene="kitchen")
    with pytest.raises(SentenceError, match="unknown words 'living room'"):
        parse("go to the living room", scene="kitchen")
    with pytest.raises(SentenceError, match="unknown word 'fork'"):   # "for" is one edit away, but fits nowhere
        parse("bring me a fork", scene="kitchen")


@pytest.mark.parametrize("sentence, word", [("teapot, tray", "teapot"), ("lamp, the dining table. go", "lamp"),
                                            ("spoon, put the red cup on the tray", "spoon")])
def test_an_english_word_before_a_comma_is_no_name_addressing_the_robot(sentence, word):
    with pytest.raises(SentenceError, match=f"unknown word '{word}'"):
        parse(sentence, scene="kitchen")


@pytest.mark.parametrize("sentence, plain, note", [
    ("take the red cup fro the kitchen table", "take the red cup from the kitchen table", "read 'fro' as 'from'"),
    ("goto the dining table", "go to the dining table", "read 'goto' as 'go to'"),
    ("pls move the grren cup to the dinning table", "move the green cup to the dining table",
     "read 'grren' as 'green'; read 'dinning' as 'dining'"),
    ("move the cup thats on the kitchen table to the tray", "move the cup on the kitchen table to the tray",
     "read 'thats' as 'that is'"),
])
def test_typos_are_corrected_where_one_word_is_nearest_and_the_reading_says_so(sentence, plain, note):
    reading = parse(sentence, scene="kitchen")[0]
    assert reading["note"] == note
    assert to_string(reading.without("note")) == read(plain)[0]


def test_that_s_and_a_typo_two_edits_away_are_not_guessed():
    assert "note" not in parse("move the cup that's on the kitchen table to the tray", scene="kitchen")[0]   # no typo
    with pytest.raises(SentenceError, match="unknown word 'jellaw'"):   # two edits from "yellow"
        parse("pick up the jellaw cup", scene="kitchen")
    assert levenshtein("fro", "from") == 1 and levenshtein("fro", "for") == 1   # a swap is one edit
    assert levenshtein("tabbel", "table") == 2
    assert nearest("fro", ["from", "for", "four"]) == (None, 0)   # two as near: the sentence decides
    assert near_words("fro", ["from", "for", "four"]) == ("for", "from")   # the swap first
    assert nearest("tabel", ["table"]) == ("table", 1)


def test_the_typo_note_reaches_the_parse_output_and_the_run_explains_it():
    result = runner.invoke(app, ["parse", "pick up the red cup fro the kitchen table"])
    assert result.exit_code == 0 and "read 'fro' as 'from'" in result.stdout
    result = runner.invoke(app, ["run", "pick up the red cup fro the kitchen table", "--json", "--seeds", "1"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert "read 'fro' as 'from'" in data["choice"]["candidates"][0]["semspec"] and data["success"]


# -- morphology ----------------------------------------------------------------------------------

def test_every_noun_has_its_plural_and_every_verb_its_forms():
    assert plurals("cup") == ("cups",) and plurals("knife") == ("knives",) and plurals("glass") == ("glasses",)
    assert "picked up" in verb_forms("pick up") and "brought" in verb_forms("bring")
    assert read("set the table for one person") == read("set the table for one")
    assert read("set the table for two people") == read("set the table for two persons") == read("set the table for two")


def test_a_user_lexicon_gets_the_same_morphology(tmp_path):
    extra = tmp_path / "extra.yaml"
    extra.write_text("verbs:\n  shove: [affectingspatialaction, move]\nnouns:\n  beaker: cup\n")
    lexicon = load_lexicon(extra)
    (reading,) = parse("shoving the beakers to the dining table", lexicon, scene="kitchen")
    assert to_string(reading).startswith("[(:affectingspatialaction . move) (:actee . (an object (type cup) "
                                         "(quantity all)))")


def test_a_scene_s_types_and_colours_are_words(tmp_path):
    scene = tmp_path / "ducks.yaml"
    scene.write_text("""
room: {x: [-3, 3], y: [-3, 3]}
furniture:
  - {name: counter, type: table, model: table/table.urdf, pose: [0.0, 1.2, 0.0], aliases: [the counter]}
objects:
  - {name: duck-1, type: duck, model: objects/mug.urdf, on: counter, color: orange, region: [[-0.3, 0.3], [-0.3, 0.3]]}
robot: {model: franka_panda/panda.urdf, start: [1.5, 0.0, 3.14]}
""")
    (reading,) = parse("pick up the orange duck", scene=scene)
    assert to_string(reading) == "[(:dispositivematerialaction . pick) (:actee . (an object (type duck) (color orange)))]"
    (reading,) = parse("pick up all the ducks", scene=scene)
    assert "(quantity all)" in to_string(reading)


# -- verbs by meaning ----------------------------------------------------------------------------

@pytest.mark.parametrize("sentence, plain", [
    ("sit the red cup on the tray", "put the red cup on the tray"),
    ("set the red cup on the tray", "put the red cup on the tray"),
    ("stand the red cup on the tray", "put the red cup on the tray"),
    ("leave the red cup on the dining table", "put the red cup on the dining table"),
    ("drop the red cup off at the dining table", "put the red cup on the dining table"),
    ("transfer the red cup to the dining table", "move the red cup to the dining table"),
    ("hold the red cup", "grasp the red cup"),
    ("walk to the dining table", "go to the dining table"),
    ("move towards the dining table", "go to the dining table"),
    ("park near the dining table", "go to the dining table"),
    ("visit the dining table", "go to the dining table"),
    ("turn to the dining table", "go to the dining table"),
    ("retrieve the red cup", "pick up the red cup"),
    ("spot the red cup", "find the red cup"),
])
def test_verbs_by_class_read_as_their_plain_verb(sentence, plain):
    assert read(sentence) == read(plain)


def test_clear_moves_everything_on_a_place_and_unsupported_actions_are_refused():
    (reading,) = parse("clear the kitchen table onto the dining table", scene="kitchen")
    assert to_string(reading["actee"]) == \
        "(an object (quantity all) (on (an object (type table) (name source-table))))"
    with pytest.raises(SentenceError, match="'restock': semplan's robot can move"):
        parse("restock the tray", scene="kitchen")
    with pytest.raises(SentenceError, match="'clear' needs a place"):
        parse("clear the kitchen table", scene="kitchen")


def test_a_verb_class_table_names_its_mistakes():
    with pytest.raises(VerbTableError, match="already a member of a"):
        senses_of_classes({"a": {"process": "x", "value": "y", "members": ["go"]},
                           "b": {"process": "x", "value": "z", "members": ["go"]}}, "t.yaml")
    with pytest.raises(VerbTableError, match="unknown field 'member'"):
        senses_of_classes({"a": {"process": "x", "value": "y", "member": ["go"]}}, "t.yaml")


# -- noun phrases --------------------------------------------------------------------------------

def test_size_adjectives_that_do_not_tell_things_apart_are_refused():
    with pytest.raises(SentenceError, match="'small' does not tell the cups apart: they are all the same size"):
        parse("pick up the small cup", scene="kitchen")
    assert read("pick up the small red cup") == ["[(:dispositivematerialaction . pick) (:actee . (an object (type cup) "
                                                 "(color red) (name cup-1)))]"]   # only one red cup


def test_left_and_right_are_seen_from_the_robot():
    assert read("go to the right table") == read("go to the dining table")   # the robot faces +y from x=-1.6
    assert read("go to the left table") == read("go to the kitchen table")
    assert "(side left)" in read("pick up the left cup")[0]   # which cup: told once the robot looks
    with pytest.raises(SentenceError, match="'left' does not tell the cups apart"):
        parse("pick up the left cups", scene="kitchen")


def test_noun_modifiers_parts_of_places_and_generic_nouns():
    same("move the blue coffee mug to the other table", "move the blue cup to the other table")
    # a part of a place is a region of it now (it was read as the whole table, with a note)
    (reading,) = parse("put the red cup at the end of the dining table", scene="kitchen")
    assert to_string(reading) == read("put the red cup on the dining table")[0][:-3] + " (part end)))]"
    assert "(an object (on (an object (type tray))))" in read("pick up the thing on the tray")[0]
    assert "(an object (color red))" in read("put the red one on the tray")[0]


# -- clause structure ----------------------------------------------------------------------------

@pytest.mark.parametrize("sentence, plain", [
    ("on the dining table, put the blue cup", "put the blue cup on the dining table"),
    ("put on the tray the blue cup", "put the blue cup on the tray"),
    ("after you pick up the red cup, go to the dining table", "pick up the red cup and go to the dining table"),
    ("go to the dining table after you pick up the red cup", "pick up the red cup and go to the dining table"),
    ("once you have the green cup take it to the dining table", "take the green cup to the dining table"),
    ("pick up the red cup go to the dining table", "pick up the red cup and go to the dining table"),
    ("go get the red cup", "get the red cup"),
    ("go and grab the red cup", "grab the red cup"),
    ("put the red and the blue cup on the dining table", "put the red cup and the blue cup on the dining table"),
    ("there is a cup on the kitchen table, bring it to the dining table",
     "bring the cup on the kitchen table to the dining table"),
])
def test_clause_structures_read_as_their_plain_sentence(sentence, plain):
    readings = read(sentence)
    assert readings[0] in read(plain) and set(readings) <= set(read(plain))


def test_here_is_the_speaker_and_come_back_returns_where_the_robot_started():
    assert "(:recipient . me)" in read("bring the red cup here")[0]
    (reading,) = parse("take the red cup to the dining table then come back", scene="kitchen")
    assert to_string(reading["then"]) == \
        "[(:nonaffectingdirectedmotion . go) (:destination . (a location (near (an object (type table) " \
        "(name source-table)))))]"
    assert "where the robot started" in reading["note"]


def test_it_as_a_place_is_the_place_named_before():
    (reading,) = parse("go to the dining table and put the red cup on it", scene="kitchen")
    assert "(on (an object (type table) (name destination-table)))" in to_string(reading["then"]["placement"])


# -- the bugs of reading and ranking -------------------------------------------------------------

def test_a_plural_object_picked_up_and_put_somewhere_is_one_transport_of_each():
    (reading,) = parse("take the cups from the kitchen table and put them on the dining table", scene="kitchen")
    assert to_string(reading).startswith("[(:affectingspatialaction . put) (:actee . (an object (type cup) "
                                         "(quantity all) (on (an object (type table) (name source-table)))))")
    result = runner.invoke(app, ["run", "take the cups from the kitchen table and put them on the dining table",
                                 "--json", "--seeds", "1"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["success"] and data["instruction_goal"]["satisfied"] == data["instruction_goal"]["total"] == 4


def test_take_the_cup_on_a_table_with_no_cup_there_is_refused_not_swapped():
    assert read("take the cup on the dining table") == [
        "[(:dispositivematerialaction . pick) (:actee . (an object (type cup) (on (an object (type table) "
        "(name destination-table)))))]"]
    result = runner.invoke(app, ["run", "take the cup on the dining table"])
    assert result.exit_code == 2 and "no cup on destination-table" in " ".join(result.stderr.split())


def test_a_swap_away_from_the_literal_reading_is_explained():
    from semplan.pipeline.choice import choose

    choice = choose("bring the cups over to the dining table on the tray", seeds=1)
    assert choice.chosen is not None and choice.chosen.reading == 2
    assert "not reading 1, the sentence as it first reads" in choice.reason and "refused" in choice.reason


def test_find_furniture_is_read_as_finding_it():   # the plan drives to it and perceives it
    assert read("find the dining table") == [
        "[(:dispositivematerialaction . find) (:actee . (an object (type table) (name destination-table)))]"]


def test_the_shipped_forms_file_is_what_lemminflect_gives_the_shipped_lexicon():
    from importlib import resources

    from semplan.language.formstable import forms_text, shipped_words

    shipped = (resources.files("semplan") / "data" / "lexicon" / "forms.yaml").read_text(encoding="utf-8")
    assert shipped == forms_text(*shipped_words()), "run: python -m semplan.language.formstable"


@pytest.mark.parametrize("sentence, plain", [
    ("go to the dining table and put the blue cup there", "go to the dining table and put the blue cup on it"),
    ("red cup on the tray please", "put the red cup on the tray"),
    ("the red cup, put it on the tray", "put the red cup on the tray"),
    ("take the red cup, walk to the dining table and put the cup down",
     "take the red cup, walk to the dining table and put the red cup on the dining table"),
    ("carry two cups at a time to the dining table", "carry the cups two at a time to the dining table"),
    ("put the cups on the dining table for me", "put the cups on the dining table"),
    ("find me the green cup", "find the green cup"),
    ("could you bring both the red and the blue cups to the dining table",
     "bring the red cup and the blue cup to the dining table"),
    ("set up the dining table for two", "set the table for two"),
])
def test_more_everyday_structures_read_as_their_plain_sentence(sentence, plain):
    def bare(r):
        return r.split(' (:note . ')[0].rstrip("]")
    assert bare(read(plain)[0]) in {bare(r) for r in read(sentence)}


def test_ordinals_count_in_the_scene_s_order_and_past_its_end_are_refused():
    assert "(name cup-2)" in read("pick up the second cup")[0]
    assert "(name cup-4)" in read("put the last cup on the tray")[0]
    with pytest.raises(SentenceError, match="'fifth': the scene has 4 cups, not 5"):
        parse("pick up the fifth cup", scene="kitchen")
    same("first, pick up the red cup and then put it on the tray", "pick up the red cup and then put it on the tray")


def test_some_of_what_was_picked_up_is_moved_by_itself():
    (reading,) = parse("take the cups from the kitchen table and put one of them on the tray", scene="kitchen")
    assert to_string(reading["actee"]) == \
        "(an object (type cup) (on (an object (type table) (name source-table))) (quantity 1))"
    assert to_string(reading["placement"]) == "(a location (on (an object (type tray))))"


def test_a_thing_described_by_what_it_stands_beside_is_found_when_the_robot_looks():
    assert "(near (an object (type tray)))" in read("pick up the cup next to the tray")[0]
    assert "(near (an object (type tray)))" in read("put the cup next to the tray")[0]   # a place: fine


@pytest.mark.parametrize("sentence, plain", [
    ("put the red cup on the tray, then the blue cup", "put the red cup on the tray, then put the blue cup on the tray"),
    ("take the red cup to the dining table and the blue cup too",
     "take the red cup to the dining table and take the blue cup to the dining table"),
    ("find the green cup in the kitchen", "find the green cup"),   # the scene itself: no place within it
    ("can the red cup go on the tray", "put the red cup on the tray"),
    ("please be careful and put the red cup on the tray", "put the red cup on the tray gently"),
    ("stand next to the dining table", "go to the dining table"),
    ("move yourself to the dining table", "go to the dining table"),
])
def test_gapping_the_scene_itself_and_more_frames(sentence, plain):
    assert read(sentence) == read(plain)


def test_the_scene_s_name_as_a_destination_is_still_refused():
    with pytest.raises(SentenceError, match="'kitchen' is understood only as part of 'kitchen table'"):
        parse("bring the cup to the kitchen", scene="kitchen")


@pytest.mark.parametrize("sentence, plain", [
    ("take all the cups to the dining table using the tray, two at a time",
     "take all the cups to the dining table using the tray two at a time"),
    ("hey there robot, grab the blue cup for me, would you?", "grab the blue cup"),
    ("could you do me a favor and bring the red cup to the dining table", "bring the red cup to the dining table"),
    ("im gonna need the red cup on the dining table", "put the red cup on the dining table"),
    ("move the cup right next to the tray", "move the cup next to the tray"),
    ("take the red cup to the dining table, then bring the blue cup there",
     "take the red cup to the dining table, then bring the blue cup to the dining table"),
])
def test_spoken_frames_and_phrases_set_off_by_commas(sentence, plain):
    def bare(r):
        return r.split(' (:note . ')[0].rstrip("]")
    assert bare(read(sentence)[0]) == bare(read(plain)[0])


def test_sides_said_after_the_noun_and_there_with_nothing_named():
    assert read("go to the table on your right") == read("go to the dining table")
    assert read("go to the table in front of you") == read("go to the kitchen table")   # straight ahead at the start
    with pytest.raises(SentenceError, match="'over there' refers to no place named before it: say which place"):
        parse("go over there and get the red cup", scene="kitchen")
    (reading,) = parse("take the green cup and carry it over to the other table, then put it down", scene="kitchen")
    assert "(on (an object (type table) (name destination-table)))" in to_string(reading["then"]["then"])


@pytest.mark.parametrize("sentence, plain", [
    ("search the kitchen table for the red cup", "find the red cup on the kitchen table"),
    ("can i have the red cup on the dining table", "put the red cup on the dining table"),
    ("could the blue cup be moved to the dining table", "put the blue cup on the dining table"),
    ("let the red cup be on the tray", "put the red cup on the tray"),
])
def test_searching_a_place_for_a_thing_and_goals_said_as_wishes(sentence, plain):
    assert read(sentence)[0] == read(plain)[0]
