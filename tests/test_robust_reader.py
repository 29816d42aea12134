"""The robust reader (semplan.language.robust): where the strict grammar finds no reading, frames that
carry no action meaning are rewritten and the sentence read again; unknown content words stay refusals
that name them; the strict reading always comes first."""

import json

import pytest
from typer.testing import CliRunner

from semplan.cli import app
from semplan.language import SentenceError, load_lexicon, parse
from semplan.language.normalise import expand, words_of
from semplan.language.parser import _scene_words, _stamp
from semplan.language.robust import preferred_error, rewrite, robust_readings, robust_words
from semplan.lisp import to_string
from semplan.lisp.types import Keyword as K
from semplan.semspec.semspec import Semspec

runner = CliRunner()


def plain_readings(sentence):
    """The readings as text, without the reader's notes."""
    return [to_string(Semspec([(k, v) for k, v in r.items() if k != K("note")])) for r in parse(sentence, scene="kitchen")]


def notes(sentence):
    return " ".join(str(v) for r in parse(sentence, scene="kitchen") for k, v in r.items() if k == K("note"))


def rewritten(sentence):
    lexicon = load_lexicon().reading_scene(_scene_words("kitchen", _stamp("kitchen")))
    words, _ = expand(words_of(sentence), lexicon.contractions)
    return " ".join(w.text for w in rewrite(words, lexicon, robust_words()).words)


# -- the rewriting steps, one class of phrasing each --------------------------------------------------

@pytest.mark.parametrize("sentence, words", [
    ("I was hoping you could find the green cup", "find the green cup"),               # a request's frame
    ("we were wondering if you might fetch the tray", "fetch the tray"),
    ("what I want is the red cup on the tray", "i want the red cup on the tray"),      # a cleft
    ("the first thing I need is the tray on the table", "i need the tray on the table"),
    ("where is the blue cup", "find the blue cup"),                                    # a question
    ("check where the blue cup is", "find the blue cup"),
    ("could you see if the cup is on the tray", "find the cup on the tray"),
    ("move the cup 2 the dining table", "move the cup to the dining table"),           # texting digits
    ("place the mug atop the tray", "place the mug on top of the tray"),               # a synonym
    ("move the blue cup, sorry I mean the yellow cup, to the table", "move the yellow cup to the table"),
    ("put it on the tray or something", "put it on the tray"),                         # a hedge
    ("put the red cup on the tray then", "put the red cup on the tray"),               # a tail
    ("if you would be so kind, find the tray", "find the tray"),                       # politeness as a condition
    ("after you have picked up the cup, bring it here", "after you picked up the cup , bring it here"),
    ("go on over to the dining table", "go over to the dining table"),                 # a particle
    ("make your way over to the dining table", "make your way to the dining table"),   # inside a phrase
    ("the red cup needs to end up on the tray", "the red cup end up on the tray"),     # a modal before a goal
    ("the cup should be moved to the tray", "the cup should go to the tray"),          # a passive goal
    ("the red cup please, onto the tray", "the red cup onto the tray"),
    ("pick up the cup closest to you", "pick up the closest cup"),
    ("Right, so, take the tray", "take the tray"),                                     # openers
    ("move the cup - the red one - to the table", "move the red cup to the table"),    # an apposition
    ("move the cup (the one on the tray) to the table", "move the cup on the tray to the table"),
    ("um, put, uh, the green cup on the, um, tray", "um , put uh the green cup on the um tray"),   # pauses
    ("I'd like the red cup to be on the tray", "i would like the red cup on the tray"),
    ("move the red cup so that it is on the tray", "move the red cup on the tray"),
    ("you are going to want to move the cup to the table", "move the cup to the table"),
    ("it would be nice if the cup were on the tray", "the cup should be on the tray"),
    ("move the red cup to the table and do the same with the blue cup",
     "move the red cup to the table and move the blue cup to the table"),              # a repeat
    ("we are having guests soon, so please bring the cups", "please bring the cups"),  # a context
    ("dinner is almost ready. set the table for two", "set the table for two"),
    ("put the red cup on the tray so I can carry it later", "put the red cup on the tray"),   # a reason
    ("step one, pick up the cup. step two, put it on the tray", "pick up the cup . put it on the tray"),
    ("1. pick up the cup 2. put it on the tray", "pick up the cup . put it on the tray"),   # a list
    ("task: find the tray", "find the tray"),
    ("move the cup to the table, that would be great", "move the cup to the table"),   # a remark
    ("pick up the cup with your gripper", "pick up the cup"),                          # the robot's own body
    ("put the cup on the tray and when you are done take the tray to the table",
     "put the cup on the tray and then take the tray to the table"),                   # a sequel
    ("the cups all need to go on the tray", "all the cups need to go on the tray"),    # a floating quantifier
    ("put a cup, doesn't matter which one, on the tray", "put a cup on the tray"),     # "n't", a remark
    ("see if you can put the cup on the tray", "put the cup on the tray"),             # a frame, not a question
    ("I said put the cup on the tray", "put the cup on the tray"),                     # an irregular frame verb
    ("I'm wondering whether you could put the cup on the tray", "put the cup on the tray"),
    ("your job: get the cup onto the tray", "get the cup onto the tray"),
    ("so what I need is for the cup to go on the tray", "so i need the cup on the tray"),
])
def test_each_frame_is_rewritten(sentence, words):
    assert rewritten(sentence) == words


def test_a_correction_replaces_the_last_phrase_with_its_head_and_nothing_else():
    assert rewritten("take the red cup to the dining table, no wait, the blue cup") == \
        "take the blue cup to the dining table"
    # the head decides: "the blue cup" replaces the cup, not the tray said after it
    assert rewritten("put the red cup on the tray, i mean the blue cup") == "put the blue cup on the tray"


# -- whole readings: the same semspec as the plain command, with a note of what was done --------------

@pytest.mark.parametrize("sentence, plain", [
    ("I was hoping you could find the green cup", "find the green cup"),
    ("alright listen up, I need the red cup over on the dining table", "put the red cup on the dining table"),
    ("so basically what I want is the red cup on the tray", "put the red cup on the tray"),
    ("pls move the yellow cup 2 the dining table", "move the yellow cup to the dining table"),
    ("kindly place the blue mug atop the tray", "place the blue cup on the tray"),
    ("move the blue cup, sorry I mean the yellow cup to the dining table, please", "move the yellow cup to the dining table"),
    ("would you mind taking the red mug to the dining table when you get a second",
     "take the red cup to the dining table"),
    ("if it isn't too much trouble, bring the red cup to the dining table", "bring the red cup to the dining table"),
    ("robot can you go on over to the dining table", "go to the dining table"),
    ("the cup that is red should be moved to the dining table", "put the red cup on the dining table"),
    ("Where is the blue cup?", "find the blue cup"),
    ("pick up whichever cup is red", "pick up the red cup"),
    ("put the red cup on the tray gingerly", "put the red cup on the tray"),
])
def test_a_robust_reading_means_what_the_plain_command_means(sentence, plain):
    assert plain_readings(sentence)[0] == plain_readings(plain)[0]
    assert notes(sentence)   # and says what it did


def test_an_unknown_adverb_is_skipped_and_said():
    assert "skipped 'gingerly'" in notes("put the red cup on the tray gingerly")


def test_a_sentence_the_strict_grammar_reads_is_not_rewritten():
    # "then" at the end is a tail the robust reader would skip; the strict reading comes first and
    # carries no robust note
    assert "skipped" not in notes("put the red cup on the tray and then go to the dining table")


# -- honest refusals --------------------------------------------------------------------------------

@pytest.mark.parametrize("sentence, word", [
    ("I was hoping you could put the spoon on the tray", "spoon"),
    ("I'd really appreciate it if the bowl ended up on the dining table", "bowl"),
    ("what I want is the plate on the tray", "plate"),
    ("where is the fork", "fork"),
    ("if it isn't too much trouble, bring the knife to the dining table", "knife"),
    ("put the red cup on the shelf or something", "shelf"),
    ("go on over to the fridge", "fridge"),
    ("I need you to juggle the cups", "juggle"),
    ("pick up whichever bottle is red", "bottle"),
    ("start by opening the drawer", "drawer"),
    ("the first thing I need is the sugar on the tray", "sugar"),
    ("please put the cup in the sink when you get a second", "sink"),
    ("fill the yellow cup with coffee", "coffee"),             # known only before a noun ("coffee mug")
    ("we are having guests soon, so please bring the forks", "forks"),   # a context dropped, the command not
    ("put the red cup in the drawer so I can carry it later", "drawer"),
    ("step one, open the cupboard", "cupboard"),
    ("the fridge is empty, so put the cup in it", "fridge"),   # a context naming a thing is no context
    ("I'm hungry, bring me a sandwich", "sandwich"),
    ("the cups all need to go in the cupboard", "cupboard"),
    ("put the red cup on the tray so the cat can't reach it", "cat cannot"),   # unknown words said together
    ("check where the keys are", "keys"),
    ("could you see if the blue plate is on the kitchen table", "plate"),
    ("I'd be grateful if you moved the chair to the dining table", "chair"),
])
def test_an_unknown_content_word_is_a_refusal_that_names_it(sentence, word):
    with pytest.raises(SentenceError, match=f"'{word}'"):
        parse(sentence, scene="kitchen")


def test_a_verb_semplan_cannot_do_is_named_behind_a_frame():
    with pytest.raises(SentenceError, match="'wash'.*not this"):
        parse("I was hoping you could wash the cup", scene="kitchen")


def test_the_error_that_says_more_wins():
    grammar = SentenceError("unexpected 'i' here: semplan does not understand the sentence from this word on")
    unknown = SentenceError("unknown word 'spoon' (not in the lexicon; add it with --lexicon FILE)")
    scene = SentenceError("nobody in the scene to bring things to ('me')")
    assert preferred_error(grammar, unknown) is unknown
    assert preferred_error(grammar, scene) is scene
    assert preferred_error(scene, grammar) is scene


def test_the_robust_words_are_data_and_hold_no_content_word():
    data = robust_words()
    lexicon = load_lexicon()
    assert data.fillers and data.function_words and data.frame_verbs
    for phrase in data.fillers:   # a filler the lexicon reads as a thing, a colour or a place would hide it
        entry = lexicon.entries.get(" ".join(phrase))
        assert entry is None or entry[0] not in ("NOUN", "NAME", "COLOUR", "PREP", "PREP_DIR", "ON"), phrase


# -- end to end ----------------------------------------------------------------------------------------

def test_a_robust_reading_runs_and_says_what_it_skipped():
    result = runner.invoke(app, ["run", "I was hoping you could put the blue cup on the tray or something",
                                 "--json", "--seeds", "1"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["success"] and "the request's frame" in data["choice"]["candidates"][0]["semspec"]


def test_a_robust_refusal_exits_2_naming_the_word():
    result = runner.invoke(app, ["run", "I was hoping you could put the spoon on the tray"])
    assert result.exit_code == 2 and "unknown word 'spoon'" in result.output


def test_a_very_long_sentence_is_not_rewritten_and_keeps_the_strict_refusal():
    sentence = " ".join(["could you please put the red cup on the tray or something, thanks"] * 20)
    lexicon = load_lexicon().reading_scene(_scene_words("kitchen", _stamp("kitchen")))
    assert robust_readings(sentence, lexicon, lambda r: pytest.fail("no reading is tried")) == []
    with pytest.raises(SentenceError):
        parse(sentence, scene="kitchen")
