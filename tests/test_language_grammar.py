"""Classes of phrasing the strict grammar reads (issue 30, the reader's misses by class): declaratives
with a going verb, corrections that name a whole phrase after the command, going on to a second place
with no verb. Each test's sentences are this file's own, not the benchmark's command files."""

import pytest

from semplan.language import SentenceError, parse
from semplan.lisp import to_string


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
