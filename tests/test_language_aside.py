"""Segments that hold no request (semplan.language.discourse): a greeting, thanks, an apology, an address,
foreign or filler words, a remark on what is said, and punctuation said aloud are set aside and said so in
the note; a segment that asks for a thing or an action the kitchen lacks is never set aside; a sentence of
nothing but such segments is refused naming them."""

import pytest

from semplan.language import SentenceError, parse
from semplan.lisp import to_string
from semplan.lisp.types import Keyword as K
from semplan.semspec.semspec import Semspec


def reading(sentence):
    """The first reading as text without its note, and its note."""
    r = parse(sentence, scene="kitchen")[0]
    return to_string(Semspec([(k, v) for k, v in r.items() if k != K("note")])), str(r.get("note") or "")


def refusal(sentence):
    with pytest.raises(SentenceError) as info:
        parse(sentence, scene="kitchen")
    return info.value.message


@pytest.mark.parametrize(("sentence", "aside", "command"), [
    ("good afternoon, carry the yellow cup to the tray", "good afternoon", "carry the yellow cup to the tray"),
    ("hiya! fetch the green cup please", "hiya", "fetch the green cup"),
    ("forgive the interruption, but would you grab the red cup?", "forgive the interruption", "grab the red cup"),
    ("pardon my spelling, put the blue cup on the tray", "pardon my spelling", "put the blue cup on the tray"),
    ("my apologies. move the tray to the dining table", "my apologies", "move the tray to the dining table"),
    ("dear lady, put the blue cup on the tray", "dear lady", "put the blue cup on the tray"),
    ("kind sir, take the tray to the dining table", "kind sir", "take the tray to the dining table"),
    ("thank you for the help, put the green cup on the tray", "thank you for the help",
     "put the green cup on the tray"),
    ("excuse the mess. fetch the red cup", "excuse the mess", "fetch the red cup"),
    ("xie xie ni. put the green cup on the tray", "xie xie ni", "put the green cup on the tray"),
])
def test_a_segment_that_holds_no_request_is_set_aside_and_said(sentence, aside, command):
    said, note = reading(sentence)
    assert f"set aside '{aside}'" in note.lower() and "(holds no request)" in note
    assert said == reading(command)[0]


@pytest.mark.parametrize(("sentence", "command"), [
    ("put the green cup on the tray semicolon then the red cup on the dining table full stop",
     "put the green cup on the tray; then the red cup on the dining table."),
    ("take the yellow cup to the dining table exclamation mark", "take the yellow cup to the dining table!"),
])
def test_punctuation_said_aloud_is_that_mark(sentence, command):
    said, note = reading(sentence)
    assert "punctuation said aloud" in note
    assert said == reading(command)[0]


def test_a_punctuation_word_after_a_determiner_is_a_word():
    assert "period" in refusal("put the period on the tray")


@pytest.mark.parametrize(("sentence", "named"), [
    ("good afternoon, pour me a tea", "tea"),          # a request for what the kitchen lacks: named
    ("hiya, I'd love a biscuit", "biscuit"),
    ("thanks, fetch me my slippers", "slippers"),
    ("sorry to interrupt, open the oven", "open"),
    ("honey, some biscuits please", "biscuits"),
    ("excuse me, polish the cups", "polish"),
])
def test_a_request_for_what_the_kitchen_lacks_is_never_set_aside(sentence, named):
    message = refusal(sentence)
    assert named in message and "holds no request" not in message


@pytest.mark.parametrize("sentence", ["good afternoon", "hiya, sweetheart", "pardon my spelling. cheers"])
def test_nothing_but_segments_without_a_request_is_refused_naming_them(sentence):
    message = refusal(sentence)
    assert "holds no request" in message and sentence.split(",")[0].split(".")[0] in message


def test_an_evaluation_of_a_thing_said_by_its_look_is_context():
    said, note = reading("the yellow one looks great. take it to the dining table")
    assert "took 'the yellow one looks great' as context" in note or "yellow" in said
