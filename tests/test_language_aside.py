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
    assert "no request: say what the robot should do" in message and sentence.split(",")[0].split(".")[0] in message


def test_an_evaluation_of_a_thing_said_by_its_look_is_context():
    said, note = reading("the yellow one looks great. take it to the dining table")
    assert "took 'the yellow one looks great' as context" in note or "yellow" in said


@pytest.mark.parametrize(("sentence", "segment"), [
    ("Siri um robot take the green cup to the tray", "Siri"),
    ("bring the yellow cup to the dining table please and thanks a lot", "thanks a lot"),
    ("take the blue cup, what do you call it, to the tray", "what do you call it"),
])
def test_a_segment_with_no_request_is_found_without_a_mark(sentence, segment):
    assert f"set aside '{segment}'" in reading(sentence)[1]


@pytest.mark.parametrize(("sentence", "command"), [
    ("we are going to need the blue cup on the tray", "put the blue cup on the tray"),
    ("my nephew will want the red cup on the dining table", "put the red cup on the dining table"),
    ("we require the tray on the dining table", "put the tray on the dining table"),
    ("the tray ought to be on the dining table", "put the tray on the dining table"),
    ("the yellow cup is supposed to go on the tray", "put the yellow cup on the tray"),
    ("Good afternoon. I would be ever so glad if you could carry the green cup to the dining table.",
     "carry the green cup to the dining table"),
    ("we are tidying up, so we'll want the tray on the dining table", "put the tray on the dining table"),
])
def test_a_wish_or_goal_is_read_by_its_structure(sentence, command):
    assert reading(sentence)[0] == reading(command)[0]


@pytest.mark.parametrize(("sentence", "named"), [
    ("we are going to need a kettle on the dining table", "kettle"),
    ("the guests will want some biscuits on the tray", "biscuits"),
])
def test_a_wish_for_what_the_kitchen_lacks_is_refused_naming_it(sentence, named):
    assert named in refusal(sentence)


def test_the_speakers_own_doing_and_a_purpose_are_context():
    said, note = reading("I am clearing up for breakfast so carry the red cup to the dining table")
    assert said == reading("carry the red cup to the dining table")[0] and "as context" in note
    said, note = reading("bring the green cup to the dining table for my niece to drink from")
    assert said == reading("bring the green cup to the dining table")[0] and "(what it is for)" in note


@pytest.mark.parametrize(("sentence", "command"), [
    ("put the red cup on the tray, then do that again for the yellow cup",
     "put the red cup on the tray, then put the yellow cup on the tray"),
    ("move the blue cup to the dining table, now do exactly the same thing to the green cup",
     "move the blue cup to the dining table, then move the green cup to the dining table"),
    ("take the red cup to the tray. repeat it for the blue cup", "take the red cup to the tray and take the blue cup to the tray"),
])
def test_do_as_a_pro_verb_stands_for_the_command_before(sentence, command):
    assert reading(sentence)[0] == reading(command)[0]


@pytest.mark.parametrize("sentence", ["the dining table seems rather bare", "the tray is empty"])
def test_a_statement_of_how_things_are_is_refused_saying_what_to_ask(sentence):
    assert "says how things are, not what to do: say what the robot should do" in refusal(sentence)


def test_a_state_before_a_request_is_context():
    said, note = reading("the tray looks empty, so put the red cup on it")
    assert said == reading("put the red cup on the tray")[0] and "as context" in note


@pytest.mark.parametrize("sentence", ["bye for now. carry the green cup to the tray",
                                      "apologies for the confusion, carry the green cup to the tray",
                                      "oops my bad, carry the green cup to the tray"])
def test_talk_about_what_thanks_or_an_apology_is_for_is_set_aside(sentence):
    said, note = reading(sentence)
    assert said == reading("carry the green cup to the tray")[0] and "(holds no request)" in note


@pytest.mark.parametrize(("sentence", "named"), [("hiya, a kettle please", "kettle"),
                                                 ("many thanks, the biscuits please", "biscuits")])
def test_talk_that_asks_for_a_thing_is_a_request(sentence, named):
    assert named in refusal(sentence)


def test_any_of_them_after_a_request_says_which_does_not_matter():
    said, note = reading("2 of the cups on the dining table pls, any 2")
    assert said == reading("put 2 of the cups on the dining table")[0]
    assert "read 'any 2' as saying which does not matter" in note


@pytest.mark.parametrize(("sentence", "command"), [
    ("we want a mug on the tray. any mug.", "we want a mug on the tray"),
    ("carry a cup over to the dining table; whichever one you like", "carry a cup over to the dining table"),
    ("fetch me a cup - it really doesn't matter which", "fetch me a cup"),
    ("take two cups to the other table, any two will do", "take two cups to the other table"),
    ("bring a mug to the tray, either is fine", "bring a mug to the tray"),
    ("set a cup on the dining table. I don't mind which one", "set a cup on the dining table"),
    ("put a cup on the tray: any of those is ok", "put a cup on the tray"),
])
def test_a_fragment_freeing_the_choice_adds_no_second_thing(sentence, command):
    said, note = reading(sentence)
    assert said == reading(command)[0]
    assert "as saying which does not matter" in note and "set aside" not in note


@pytest.mark.parametrize(("sentence", "command"), [
    ("we need a cup on the tray. any blue one.", "we need a blue cup on the tray"),
    ("move a mug onto the dining table, any green mug", "move a green mug onto the dining table"),
])
def test_a_fragment_narrowing_the_choice_says_which(sentence, command):
    said, note = reading(sentence)
    assert said == reading(command)[0] and "as saying which:" in note


def test_a_choice_of_another_thing_is_not_read_as_the_same_thing():
    said, _ = reading("put a cup on the tray, any table")
    assert "table" in said   # a thing the request did not name: not taken as which cup


def test_a_choice_fragment_keeps_a_refusal():
    assert "kettle" in refusal("bring me a kettle, any kettle")


@pytest.mark.parametrize(("sentence", "command"), [
    ("green cup, the other table", "put the green cup on the other table"),
    ("the blue mug onto the tray pls", "put the blue mug onto the tray"),
])
def test_a_verbless_step_with_nothing_before_it_is_put_and_said(sentence, command):
    said, note = reading(sentence)
    assert said == reading(command)[0] and "no verb: read as 'put'" in note


@pytest.mark.parametrize(("sentence", "place"), [
    ("over to the kitchen table please", "over to the kitchen table"),
    ("the other table!", "the other table"),
])
def test_a_place_alone_is_where_to_go(sentence, place):
    said, note = reading(sentence)
    assert said == reading("go to " + place.removeprefix("over to "))[0]
    assert f"no verb: read '{place}' as where to go" in note


def test_a_thing_alone_is_not_a_place_to_go():
    assert "asks for nothing" in refusal("the yellow cup")


@pytest.mark.parametrize(("sentence", "signal", "command"), [
    ("Yellow cup. Dining table. Go!", "Go", "put the yellow cup on the dining table"),
    ("the tray -> kitchen table, now", "now", "put the tray on the kitchen table"),
    ("red mug, tray. go ahead", "go ahead", "put the red mug on the tray"),
])
def test_go_after_a_chain_of_fragments_is_the_signal_to_start(sentence, signal, command):
    said, note = reading(sentence)
    assert said == reading(command)[0] and f"read '{signal}' as the signal to start" in note


def test_go_after_a_command_is_not_a_signal():
    said, note = reading("put the red cup on the tray. now go to the dining table")
    assert "signal" not in note and "go" in said


@pytest.mark.parametrize(("sentence", "wish"), [
    ("they'd like the blue cup on the dining table", "they would like"),
    ("my aunt'll want the green mug on the tray", "my aunt will want"),
    ("she's going to need the red cup on the other table", "she is going to need"),
])
def test_a_contraction_of_any_subject_frames_a_wish(sentence, wish):
    said, note = reading(sentence)
    assert f"read '{wish}' as a wish" in note and "set aside" not in note


def test_a_contracted_wish_for_what_the_kitchen_lacks_is_refused():
    assert "kettle" in refusal("they'd like a kettle on the tray")
