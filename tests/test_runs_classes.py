"""Commands that read right and must run as asked, by class: filling a thing is as many as fit on it
(the scene's ``holds``), the rest left where they are; a tray the plan makes room on is packed with
each thing turned across it; a spot on a part of a table out of reach is driven to; a thing said in
several phrases that name one is grasped; "bring it back" is to where it was."""

import json

import pytest
from typer.testing import CliRunner

from semplan.cli import app
from semplan.goals.request import RequestError, request_for
from semplan.language import SentenceError, parse
from semplan.lisp.types import Symbol
from semplan.pipeline.projecting import project_program
from semplan.world import World, load_scene

runner = CliRunner()


@pytest.fixture(scope="module")
def kitchen():
    return World(load_scene("kitchen"))


def _quantity(semspec):
    actee = semspec.get("actee")
    return dict((p[0].name, p[1]) for p in actee.properties)["quantity"]


@pytest.mark.parametrize("said", ["fill up the tray with mugs", "please fill the tray with the cups"])
def test_filling_with_all_of_a_kind_is_as_many_as_fit_and_the_note_says_so(kitchen, said):
    (s, *_) = parse(said, scene=kitchen.scene)
    assert _quantity(s) == 3
    assert "3 of the 4" in str(s.get("note"))
    request = request_for(s, kitchen)   # no longer refused as four on a tray that holds three
    assert request is not None and request.conditions[0].count == 3


def test_a_number_said_or_a_plain_put_of_all_is_read_as_said(kitchen):
    (s, *_) = parse("fill the tray with two mugs", scene=kitchen.scene)
    assert _quantity(s) == 2 and s.get("note") is None
    (s, *_) = parse("put all of the mugs onto the tray", scene=kitchen.scene)
    assert _quantity(s) == Symbol("all")
    with pytest.raises(RequestError, match="holds at most 3"):
        request_for(s, kitchen)


def test_filling_runs_and_leaves_the_rest():
    result = runner.invoke(app, ["run", "fill the tray up with cups", "--seed", "1", "--json"])
    data = json.loads(result.stdout)
    assert data["success"], data["failure"]
    assert data["instruction_goal"]["satisfied"] == data["instruction_goal"]["total"]


def test_a_tray_whose_cups_fit_only_turned_is_packed_with_them_turned():
    # seed 24: the cups stand with their handles along the tray's length; packed as they are, three do
    # not fit in either order; turned across it, they do
    result = runner.invoke(app, ["run", "set three mugs onto the tray", "--seed", "24", "--json"])
    data = json.loads(result.stdout)
    assert data["success"], data["failure"]
    assert data["instruction_goal"]["unmet"] == []
    assert "turn-held" in json.dumps(data["tasks"])


def _runs(said: str, seed: int) -> dict:
    result = runner.invoke(app, ["run", said, "--seed", str(seed), "--json"])
    return json.loads(result.stdout)


def test_a_spot_on_a_part_of_a_table_out_of_reach_is_chosen_first_and_driven_to():
    # seed 2: the base stops by the corner nearest it; the spot sampled is at another corner
    data = _runs("place the green mug onto a corner of the kitchen table", 2)
    assert data["success"], data["failure"]
    assert "place-reaching" in json.dumps(data["tasks"])


def test_a_thing_said_in_several_phrases_that_name_one_is_grasped(kitchen):
    data = _runs("grab the red one, the red mug", 0)
    assert data["success"], data["failure"]
    (s, *_) = parse("seize the blue cup and the yellow cup", scene=kitchen.scene)
    with pytest.raises(RequestError, match="one thing at a time, not 2"):
        request_for(s, kitchen)


@pytest.mark.parametrize("said", ["carry the yellow mug over to the dining table, then bring it back",
                                  "lift the green cup and then put it back"])
def test_bringing_a_thing_back_puts_it_where_it_was(kitchen, said):
    (s, *_) = parse(said, scene=kitchen.scene)
    assert "source-table, where it was" in str(s.get("note"))
    placement = s.get("then").get("placement")
    assert "source-table" in str(placement)


def test_back_with_nothing_moved_before_or_bringing_to_the_speaker_is_as_before(kitchen):
    with pytest.raises(SentenceError, match="needs a place"):
        parse("put the mugs back", scene=kitchen.scene)
    (s, *_) = parse("pick up the red cup and bring it back", scene=kitchen.scene)
    assert s.get("then").get("recipient") is not None   # to the one who asks


def test_a_thing_brought_back_stands_where_it_was_at_the_end():
    data = _runs("move the blue mug to the dining table and later bring it back", 1)
    assert data["success"], data["failure"]
    assert data["instruction_goal"]["unmet"] == []


def test_a_thing_of_no_type_put_onto_something_is_not_that_thing_itself():
    # seed 0: the movable thing farthest right is the tray; the one meant is the one right of the rest
    data = _runs("move the one on the far right onto the tray", 0)
    assert data["success"], data["failure"]
    assert data["instruction_goal"]["unmet"] == []
    assert "other-than" in json.dumps(data["tasks"])


def _named(semspec):
    actee = semspec.get("actee")
    return dict((p[0].name, p[1]) for p in actee.properties).get("name")


@pytest.mark.parametrize("said, step, name", [
    ("grab the blue cup, then move the third one to the dining table", "then", "cup-3"),
    ("carry two of the four mugs over to the dining table and put the fourth one on the tray", "then", "cup-4"),
    ("set the first cup onto the tray and the second one onto the dining table", "then", "cup-2"),
])
def test_an_ordinal_one_counts_things_of_the_kind_named_before_it(kitchen, said, step, name):
    (s, *_) = parse(said, scene=kitchen.scene)
    assert _named(s.get(step)) == Symbol(name)   # not counting the tray among the things
    assert "as the" in str(s.get("note")) and "the kind named before it" in str(s.get("note"))


def test_an_ordinal_one_after_furniture_or_with_its_noun_is_as_before(kitchen):
    (s, *_) = parse("go to the dining table and bring me the second cup", scene=kitchen.scene)
    assert "kind named before" not in str(s.get("note"))
    (s, *_) = parse("put the third mug on the tray", scene=kitchen.scene)
    assert _named(s) == Symbol("cup-3") and "kind named before" not in str(s.get("note"))


def test_a_later_command_about_some_of_the_things_leaves_the_rest_asked(kitchen):
    (s, *_) = parse("move the red and the blue mugs onto the dining table, then put the blue one on the tray",
                    scene=kitchen.scene)
    request = request_for(s, kitchen)
    placed = {(c.relation, c.candidates, c.count, c.target) for c in request.conditions}
    assert placed == {("on", ("cup-1",), 1, "destination-table"), ("on", ("cup-3",), 1, "tray")}
    (s, *_) = parse("carry two of the mugs to the dining table, then put the yellow one on the tray",
                    scene=kitchen.scene)   # a choice: which two is open, the earlier is replaced as before
    assert [c.target for c in request_for(s, kitchen).conditions] == ["tray"]


@pytest.mark.parametrize("program, kind, words", [
    ("(turn-held (an object (name cup-1)) (an object (type tray)))", "manipulation-failure", "not holding"),
    ("(turn-held 3 (an object (type tray)))", "designator-error", "turn-held"),
])
def test_turn_held_on_bad_input_is_a_failure_in_the_run_not_a_crash(kitchen, program, kind, words):
    run = project_program(program, kitchen, seed=0)
    assert run.failure is not None and run.failure.type.name == kind and words in run.failure.message
