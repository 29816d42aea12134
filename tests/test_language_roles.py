"""The reading by semantic roles (semplan.language.roles): where the strict grammar and the robust
reader stop at a word out of place, each clause's verb, objects and prepositional phrases are written
in the grammar's order and read by the strict reader; a content word with no role, or two candidates
for one role, is a refusal naming them; it never reads what the others refuse for another reason."""

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from semplan.cli import app
from semplan.language import SentenceError, load_lexicon, parse
from semplan.language.lexicon import SentenceError as LexiconSentenceError
from semplan.language.parser import _readings, _scene_words, _stamp
from semplan.language.roles import NotByRoles, is_grammar_stop, role_readings
from semplan.limits import DEFAULT_LIMITS
from semplan.lisp import to_string
from semplan.lisp.types import Keyword as K
from semplan.semspec.semspec import Semspec

runner = CliRunner()


def plain(sentence):
    """The readings as text, without the reader's notes."""
    return [to_string(Semspec([(k, v) for k, v in r.items() if k != K("note")])) for r in parse(sentence, scene="kitchen")]


def notes(sentence):
    return " ".join(str(v) for r in parse(sentence, scene="kitchen") for k, v in r.items() if k == K("note"))


def by_roles(sentence):
    """The readings by roles of the sentence's tokens as the lexicon reads them, as text without notes."""
    lexicon = load_lexicon().reading_scene(_scene_words("kitchen", _stamp("kitchen")))
    readings = role_readings(sentence, lexicon.read(sentence), lexicon,
                             lambda r: _readings(sentence, r, lexicon, DEFAULT_LIMITS.readings))
    return [to_string(Semspec([(k, v) for k, v in r.items() if k != K("note")])) for r in readings]


def refusal(sentence):
    with pytest.raises(SentenceError) as info:
        parse(sentence, scene="kitchen")
    return info.value.message


# -- each mechanism, with the plain command it must mean -------------------------------------------

@pytest.mark.parametrize("sentence, canonical", [
    ("the green cup on the tray place", "place the green cup on the tray"),                 # the verb last
    ("the yellow cup and the blue cup onto the tray carry",                                # verb last, joined objects
     "carry the yellow cup and the blue cup onto the tray"),
    ("from the kitchen table carry the blue cup to the tray",                               # a source before the verb
     "carry the blue cup to the tray from the kitchen table"),
    ("move to the tray the green cup", "move the green cup to the tray"),                   # "move to" split: a moved object
    ("move to the dining table the yellow cup from the kitchen table",
     "move the yellow cup from the kitchen table to the dining table"),
    ("carry the green cup and the yellow cup both onto the tray",                           # a quantifier said again
     "carry the green cup and the yellow cup onto the tray"),
    ("place the yellow cup right onto the tray", "place the yellow cup onto the tray"),     # an intensifier
    ("the blue cup pick up, then onto the tray put it",                                     # two clauses, each verb last
     "pick up the blue cup, then put it onto the tray"),
    ("the yellow cup the dining table carry", "carry the yellow cup to the dining table"),  # furniture: the goal
    ("carry the kitchen table the green cup", "carry the green cup to the kitchen table"),
    ("yellow cup kitchen table", "yellow cup to the kitchen table"),                        # no verb: a thing, its place
    ("cup blue kitchen table", "blue cup to the kitchen table"),                            # a colour after its noun
    ("go to the dining table, the green cup find", "go to the dining table, find the green cup"),   # a clause per verb
    ("grab the yellow cup and the green cup, then onto the tray put both",                 # a quantifier as the object
     "grab the yellow cup and the green cup, then put them onto the tray"),
    ("the yellow cup, carefully, to the dining table, carry it",                            # a topic, then "it"
     "the yellow cup, carry it to the dining table carefully"),
    ("the yellow cup, it to the dining table carry", "the yellow cup, carry it to the dining table"),
    ("the green cup from the kitchen table fetch me", "fetch me the green cup from the kitchen table"),  # for whom
])
def test_a_sentence_read_by_roles_means_its_canonical_command(sentence, canonical):
    assert plain(sentence) == plain(canonical)
    assert "read by roles as" in notes(sentence)


def test_the_note_says_the_canonical_command_and_the_words_skipped():
    said = notes("carry the green cup and the yellow cup both onto the tray")
    assert "read by roles as 'carry the green cup and the yellow cup onto the tray'" in said
    assert "skipped 'both'" in said
    assert "skipped 'right'" in notes("place the yellow cup right onto the tray")


def test_a_sentence_the_strict_grammar_reads_is_not_read_by_roles():
    assert "read by roles" not in notes("place the green cup on the tray")
    assert "read by roles" not in notes("on the tray, put the green cup")   # the grammar's own place-first form


# -- refusals ---------------------------------------------------------------------------------------

def test_two_objects_with_nothing_joining_them_are_ambiguous_and_both_named():
    message = refusal("carry the green cup the tray")
    assert "ambiguous" in message and "'the green cup'" in message and "'the tray'" in message


@pytest.mark.parametrize("sentence", [
    "pick up the green cup the kitchen table",    # a verb that takes no goal: two objects
    "the dining table the kitchen table put",     # both furniture
    "the tray the blue cup",                      # both movable, no verb
])
def test_two_noun_phrases_are_a_thing_and_its_place_only_where_one_is_furniture(sentence):
    message = refusal(sentence)
    assert "ambiguous" in message or "unexpected" in message
    assert "read by roles as" not in message


def test_a_place_said_with_no_preposition_is_noted():
    assert "read 'the dining table' as where it goes" in notes("the yellow cup the dining table carry")
    assert "read 'blue' as said of 'cup'" in notes("cup blue kitchen table")


def test_a_quantifier_with_no_noun_of_its_own_is_refused_by_name():
    message = refusal("carry the green cup some to the tray")
    assert "'some'" in message


def test_and_between_where_from_and_where_to_is_one_motion():
    said = notes("carry the green cup off the kitchen table and onto the tray")
    assert "read by roles as 'carry the green cup off the kitchen table onto the tray'" in said
    assert "skipped 'and'" in said


def test_a_quantifier_as_the_object_after_one_thing_is_refused():
    assert "'both'" in refusal("grab the yellow cup, then onto the tray put both")


def test_a_content_word_with_no_role_is_refused_by_name():
    message = refusal("the blue cup on the tray left put")
    assert "'left'" in message


@pytest.mark.parametrize("sentence, words", [
    ("the green cup to the tray juggle", "unknown word 'juggle'"),         # an unknown content word
    ("put the cup", "'put' needs a place"),                                   # the semantics' reason
    ("set the table the", "unexpected 'the' here"),                         # a phrase cut short
    ("green cup tray", "unexpected"),                                        # no verb: no roles to give
    ("once at the kitchen table, find the green cup", "unexpected"),         # a time clause with no verb
    ("move the cup to the dining", "'dining' is understood only as part of"),
])
def test_what_the_other_readers_refuse_for_a_reason_stays_refused_as_they_say(sentence, words):
    assert words in refusal(sentence)
    assert "read by roles" not in refusal(sentence)


def test_an_error_of_the_canonical_command_says_it_was_read_by_roles():
    message = refusal("the red cup onto the tray put there")
    assert "two places for one action" in message
    assert "read by roles as 'put the red cup onto the tray there'" in message


def test_only_grammar_stops_are_tried():
    assert is_grammar_stop(LexiconSentenceError("unexpected 'the' here: semplan does not understand ..."))
    assert is_grammar_stop(LexiconSentenceError("the instruction ends too early: expected more words"))
    assert not is_grammar_stop(LexiconSentenceError("unknown word 'juggle'"))
    assert not is_grammar_stop(LexiconSentenceError("'put' needs a place: say where to"))


# -- a property: fillers and the chunks' order change nothing or give no reading -------------------

VERBS = ["carry", "move", "place", "put"]
OBJECTS = ["the red cup", "the blue cup", "the yellow cup", "the green cup"]
PLACES = ["onto the tray", "to the dining table", "on the tray"]
FILLERS = ["please", ",", "now", "just", "um"]


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(VERBS), st.sampled_from(OBJECTS), st.sampled_from(PLACES),
       st.permutations(["V", "O", "P"]), st.lists(st.tuples(st.integers(0, 3), st.sampled_from(FILLERS)), max_size=2))
def test_reordered_chunks_and_fillers_give_the_plain_command_or_nothing(verb, obj, place, order, fillers):
    """Shuffling a plain command's verb, object and place, and putting fillers between them, gives the
    plain command's semspec by roles, or no reading at all: never another meaning. (The reading by
    roles itself, on the sentence's tokens: the readers before it are not what is tried here.)"""
    chunks = [{"V": verb, "O": obj, "P": place}[c] for c in order]
    for at, filler in sorted(fillers, reverse=True):
        chunks.insert(min(at, len(chunks)), filler)
    sentence = " ".join(chunks).strip(" ,")
    try:
        expected = plain(f"{verb} {obj} {place}")
    except SentenceError:   # "carry ... on the tray": the plain command itself has no reading
        return
    try:
        got = by_roles(sentence)
    except (SentenceError, NotByRoles):
        return
    assert got == expected, sentence


# -- end to end through the CLI ---------------------------------------------------------------------

def test_semplan_run_does_a_command_read_by_roles_and_says_so():
    result = runner.invoke(app, ["run", "from the kitchen table carry the blue cup to the tray", "--json",
                                 "--seeds", "1"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["success"]
    assert "read by roles as 'carry the blue cup to the tray from the kitchen table'" in \
        data["choice"]["candidates"][0]["semspec"]


def test_semplan_run_refuses_an_impossible_command_read_by_roles_with_the_scenes_reason():
    result = runner.invoke(app, ["run", "the white cup onto the tray put"])
    assert result.exit_code == 2 and "no white cup" in result.output and "Traceback" not in result.output


def test_semplan_parse_prints_the_reading_by_roles():
    result = runner.invoke(app, ["parse", "the green cup on the tray place"])
    assert result.exit_code == 0, result.output
    assert "read by roles as 'place the green cup on the tray'" in result.output


WORDS = ["put", "carry", "move to", "pick up", "find", "go to", "the", "a", "both", "all", "red", "blue", "cup",
         "cups", "tray", "the dining table", "kitchen table", "it", "them", "on", "onto", "to", "from", "with",
         "using", "and", "then", ",", "after you", "gently", "right", "two", "at a time", "for", "me", "there"]


@settings(max_examples=60, deadline=None)
@given(st.lists(st.sampled_from(WORDS), min_size=1, max_size=12))
def test_any_sequence_of_known_words_is_read_or_refused_never_a_crash(words):
    """Whatever order known words come in, the readers (the reading by roles last) give readings or a
    SentenceError, and a reading by roles keeps every content word the sentence said."""
    sentence = " ".join(words)
    try:
        readings = parse(sentence, scene="kitchen")
    except SentenceError:
        return
    for r in readings:
        note = str(r.get("note")) if K("note") in r else ""
        if "read by roles as" in note:
            said = note.split("read by roles as '", 1)[1].split("'", 1)[0]
            for content in ("red", "blue", "cup", "tray", "dining table", "kitchen table"):
                assert (content in sentence) == (content in said), (sentence, said)
