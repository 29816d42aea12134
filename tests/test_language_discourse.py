"""The discourse layer (semplan.language.discourse): where no reader reads a sentence, its clauses of
context (reasons, feelings, plans, times, who it is for, states of things) are dropped with a note and
its requests read alone; "it", "them" and "there" may mean a thing of the scene the context named; a
wish for what the scene lacks, a context alone and an unknown content word in a request stay refused."""

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

import semplan.language.discourse as discourse
from semplan.cli import app
from semplan.language import SentenceError, load_lexicon, parse
from semplan.language.discourse import MAX_CLAUSES, _Sentence, clauses, discourse_words
from semplan.language.parser import _scene_words, _stamp, _Utterance
from semplan.lisp import to_string
from semplan.lisp.types import Keyword as K
from semplan.semspec.semspec import Semspec

runner = CliRunner()


def plain(sentence):
    """The readings as text, without the readers' notes."""
    return [to_string(Semspec([(k, v) for k, v in r.items() if k != K("note")])) for r in parse(sentence, scene="kitchen")]


def notes(sentence):
    return " ".join(str(v) for r in parse(sentence, scene="kitchen") for k, v in r.items() if k == K("note"))


def refusal(sentence):
    with pytest.raises(SentenceError) as info:
        parse(sentence, scene="kitchen")
    return info.value.message


def told(sentence):
    """Each clause of the sentence as said, and whether it was told context."""
    s = _Sentence(sentence, load_lexicon().reading_scene(_scene_words("kitchen", _stamp("kitchen"))), discourse_words())
    return [(" ".join(w.text for w in s.words[c.lo:c.hi]), c.context) for c in clauses(s)]


# -- context dropped: the request means what it means said alone -----------------------------------

@pytest.mark.parametrize("sentence, command, context", [
    # a person's statement: a feeling, a plan, a habit
    ("My wife is a nurse and she works nights, so carry the blue cup to the dining table.",
     "carry the blue cup to the dining table", "'My wife is a nurse' and 'she works nights'"),
    ("my sister and I are hungry, bring the red cup to the dining table",
     "bring the red cup to the dining table", "'my sister and I are hungry'"),
    # reasons and conditions
    ("As we are short on space, move the tray onto the dining table.", "move the tray onto the dining table",
     "'As we are short on space'"),
    ("Because my daughter loves green, put the green mug on the tray.", "put the green mug on the tray",
     "'Because my daughter loves green'"),
    # times said of people
    ("Bring the yellow cup to the dining table before the guests arrive.",
     "bring the yellow cup to the dining table", "'before the guests arrive'"),
    ("When my husband gets home we will eat, so put the red cup on the dining table.",
     "put the red cup on the dining table", "'When my husband gets home we will eat'"),
    ("fetch the green cup from the kitchen table while I wash my hands", "fetch the green cup from the kitchen table",
     "'while I wash my hands'"),
    # a state of the scene's things, said by a verb the lexicon lacks or a copula
    ("The kitchen table looks crowded, take the green mug to the dining table.",
     "take the green mug to the dining table", "'The kitchen table looks crowded'"),
    ("the tray is spotless now; go to the dining table", "go to the dining table", "'the tray is spotless now'"),
    # "X's" before no noun is "X is"; a possessive's noun, whatever else it may be; a person's own verb
    ("the tray's getting crowded, go to the dining table", "go to the dining table", "'the tray's getting crowded'"),
    ("my arms are sore, could you carry the red mug to the dining table",
     "carry the red mug to the dining table", "'my arms are sore'"),
    ("put the blue mug on the tray, this is the one I drink from", "put the blue mug on the tray",
     "'this is the one I drink from'"),
    # how a thing should be, not where: the request sees to it
    ("the tray has to be clear for the cups, so carry the green mug to the dining table",
     "carry the green mug to the dining table", "'the tray has to be clear for the cups'"),
    # a rhetorical question
    ("how come the yellow mug is never clean? move the blue mug to the tray", "move the blue mug to the tray",
     "'how come the yellow mug is never clean'"),
])
def test_context_clauses_are_dropped_and_named(sentence, command, context):
    assert plain(sentence) == plain(command)
    assert f"took {context} as context" in notes(sentence)


@pytest.mark.parametrize("sentence, command, phrase", [
    ("Take the blue cup to the dining table this evening.", "take the blue cup to the dining table",
     "'this evening' as context (a time)"),
    ("set the table tonight", "set the table", "'tonight' as context (a time)"),
    ("put the red cup on the tray in a few minutes", "put the red cup on the tray",
     "'in a few minutes' as context (a time)"),
    ("Place the yellow cup on the tray for my daughter.", "place the yellow cup on the tray",
     "'for my daughter' as context (the scene has no person it is for)"),
])
def test_times_and_beneficiaries_inside_a_request(sentence, command, phrase):
    assert plain(sentence) == plain(command)
    assert f"took {phrase}" in notes(sentence)


def test_clauses_are_told_by_word_classes():
    assert told("my grandpa naps after lunch, so grab the red mug") == [
        ("my grandpa naps", True), ("after lunch", True), ("so grab the red mug", False)]
    assert told("I want the red cup on the tray because it is my favourite") == [
        ("i want the red cup on the tray", False), ("because it is my favourite", True)]
    # a joining word splits only before a new subject: things joined by "and" are one clause
    # "so" before an adjective is a degree, no clause's start
    assert told("the kitchen table is so cluttered, move the red cup to the dining table")[0] == (
        "the kitchen table is so cluttered", True)
    assert told("put the red cup and the blue cup on the tray") == [("put the red cup and the blue cup on the tray", False)]
    # "there is" saying where a thing of the scene is, and a goal said of a thing, are no context
    assert told("there is a cup on the tray, bring it here") == [("there is a cup on the tray", False),
                                                                 ("bring it here", False)]
    assert told("the mugs are dirty, they should go on the tray")[1] == ("they should go on the tray", False)


# -- referents named in the context --------------------------------------------------------------------

@pytest.mark.parametrize("sentence, command, read", [
    ("My brother broke the red mug yesterday, so carry it to the dining table.",
     "carry the red mug to the dining table", "'it' as 'the red mug'"),
    ("We both use the yellow cups, so put them on the tray.", "put the yellow cups on the tray",
     "'them' as 'the yellow cups'"),
    ("The red cup and the blue cup are dirty, put them on the tray.",
     "put the red cup and the blue cup on the tray", "'them' as 'the red cup and the blue cup'"),
    ("My uncle is sitting at the dining table, please take the green cup there.",
     "take the green cup to the dining table", "'there' as 'the dining table'"),
    ("my niece is reading at the dining table, bring the green mug over",
     "bring the green mug over to the dining table", "'over' as 'over to the dining table'"),
    ("the tray is empty at last, put the yellow cup and the blue cup on it",
     "put the yellow cup and the blue cup on the tray", "'it' as 'the tray'"),
    # furniture is never what is moved: "it" is the thing, not the table it stands on
    ("why is the green cup still on the kitchen table? bring it to the dining table",
     "bring the green cup to the dining table", "'it' as 'the green cup'"),
])
def test_pronouns_mean_what_the_context_named(sentence, command, read):
    assert plain(sentence) == plain(command)
    assert f"read {read}, named in the context" in notes(sentence)


def test_a_pronoun_that_may_mean_two_things_is_refused_naming_both():
    message = refusal("The red cup and the blue cup are dirty, put it on the tray.")
    assert "'it' may mean 'the red cup' or 'the blue cup'" in message


def test_a_thing_the_lexicon_lacks_in_the_context_is_no_referent():
    assert "'kettle'" in refusal("The kettle is on the tray, carry it to the dining table.")


def test_the_request_keeps_its_own_referents():
    # "there" after a place the request names is that place; the context's table is not taken
    assert plain("I am tired, go to the kitchen table and put the red cup there") == \
        plain("go to the kitchen table and put the red cup there")


@pytest.mark.parametrize("sentence, command", [
    ("five guests are coming tonight, set the table", "set the table for five"),
    ("could you lay the dining table, it is only the three of us", "lay the dining table for three"),
    ("get the table ready, two friends are dropping by", "get the table ready for two"),
])
def test_the_people_the_context_counts_are_whom_the_table_is_set_for(sentence, command):
    assert plain(sentence) == plain(command)
    assert "the people the context counts" in notes(sentence)


def test_a_count_of_the_tables_own_stays():
    assert plain("my parents are visiting with my sister, set the table for two") == plain("set the table for two")


# -- honesty ------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("sentence, named", [
    ("I'd love a spatula, fetch it from the kitchen table.", "'spatula'"),     # a wish for what the scene lacks
    ("we need a saucer, put the red cup on it", "'saucer'"),
    ("my neighbour wants the kettle, bring it here", "'kettle'"),
    ("My cousin is coming, so wash the red mug.", "'wash'"),                    # a request's unknown verb
    ("The dining table is bare, so juggle the red mug.", "'juggle'"),
    ("since we are eating soon, put the red cup on the sideboard", "'sideboard'"),   # a request's unknown noun
])
def test_what_the_request_lacks_is_still_named(sentence, named):
    assert named in refusal(sentence)


@pytest.mark.parametrize("sentence", ["Honestly I'm exhausted.", "my dad always drinks from the red mug",
                                      "because the dining table is empty"])
def test_context_alone_is_no_command(sentence):
    refusal(sentence)


def test_the_impossible_stays_impossible():
    # read, and refused by the scene before any run, as the plain request is
    result = runner.invoke(app, ["run", "I'm parched, so could you put the white mug on the dining table?"])
    assert result.exit_code == 2
    assert "no white cup" in result.output


def test_the_number_of_clauses_is_bounded():
    many = ", ".join(["my aunt is asleep"] * MAX_CLAUSES) + ", put the red cup on the tray"
    assert "as context" not in refusal(many)   # not split: what the readers said stands
    few = ", ".join(["my aunt is asleep"] * (MAX_CLAUSES - 1)) + ", put the red cup on the tray"
    assert plain(few) == plain("put the red cup on the tray")


def test_sentences_the_readers_read_are_left_alone():
    for sentence in ("put the red cup on the tray", "there is a cup on the tray, bring it here",
                     "could you bring me the red mug?"):
        assert "as context" not in notes(sentence)


CONTEXTS = ["my {p} is {a}", "my {p} always {v} in the evening", "since my {p} is {a}", "because we are {a}",
            "while I {v}", "the kitchen table looks {a}", "I am {a} and my {p} is {a}", "before my {p} {v}s"]
PEOPLE = ["father", "sister", "flatmate", "boss", "grandson", "neighbour"]
ADJECTIVES = ["sleepy", "grumpy", "starving", "late", "busy", "cheerful", "messy"]
VERBS = ["cook", "read", "nap", "study", "paint", "knit"]
REQUESTS = ["put the red cup on the tray", "carry the green mug to the dining table", "go to the kitchen table",
            "pick up the yellow cup", "find the blue cup", "set the table for two"]


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(CONTEXTS), st.sampled_from(PEOPLE), st.sampled_from(ADJECTIVES), st.sampled_from(VERBS),
       st.sampled_from(REQUESTS), st.sampled_from([", so ", ", ", ". ", "; so please "]), st.booleans())
def test_property_context_around_a_request_leaves_its_meaning(context, person, adjective, verb, command, joint, after):
    said = context.format(p=person, a=adjective, v=verb)
    sentence = f"{command}, {said}" if after and not said.startswith(("the", "I", "my")) else f"{said}{joint}{command}"
    assert plain(sentence) == plain(command)
    said = notes(sentence)   # the robust reader takes some of these first, and says so
    assert "context" in said or "the reason given" in said


# -- the note in parse, run and --explain ------------------------------------------------------------------

SAID = "My grandma is staying with us and she loves the green mug, so carry it to the dining table"


def test_parse_prints_the_note():
    result = runner.invoke(app, ["parse", SAID])
    assert result.exit_code == 0, result.output
    assert "took 'My grandma is staying with us' and 'she loves the green mug' as context" in result.output
    assert "read 'it' as 'the green mug', named in the context" in result.output


def test_run_and_explain_print_the_note():
    result = runner.invoke(app, ["run", SAID, "--seed", "0", "--json"])
    assert result.exit_code == 0, result.output
    assert "as context" in json.loads(result.output)["choice"]["candidates"][0]["semspec"]
    explained = runner.invoke(app, ["run", SAID, "--seed", "0", "--seeds", "1", "--explain"])
    assert explained.exit_code == 0, explained.output
    assert "took 'My grandma is staying with us'" in explained.output


# -- speed: what is known is not read again, and the outcome is the same -------------------------------------

def outcome(sentence):
    """The readings as text, or the refusal's message and where it points."""
    try:
        return [to_string(r) for r in parse(sentence, scene="kitchen")]
    except SentenceError as e:
        return (e.message, e.position)


UNREAD = ["my uncle is visiting, so polish the zither on the tray", "we are late, bring the ocarina to me",
          "since the kitchen table is crowded, put the red cup on the credenza",
          "the guests arrive at six, so kindly put the green mug on the tray",
          "my flatmate is asleep, quietly carry the red cup to the dining table",
          "because it is late, fetch the spoons and carry them to the dining table",
          "I am tired, so gently grab the blue cup", "my niece is here, bring the red cup over to the sofa"]


@pytest.mark.parametrize("sentence", UNREAD)
def test_a_request_that_keeps_an_unknown_word_is_refused_as_reading_it_would(sentence, monkeypatch):
    fast = outcome(sentence)
    monkeypatch.setattr(discourse, "_still_unknown", lambda words, error: False)
    assert outcome(sentence) == fast


def test_only_a_word_no_reader_may_rewrite_is_known_unread():
    assert discourse._unread("zither")
    assert not discourse._unread("kindly")      # a form a reader may skip or take the lemma of
    assert not discourse._unread("actually")    # the robust reader's own


def test_an_utterance_reads_each_text_once_and_its_readers_get_their_own_tokens():
    lexicon = _Utterance.of(load_lexicon())
    first = lexicon.read("put the red cup on the tray")
    first.tokens.pop()
    assert len(lexicon.read("put the red cup on the tray").tokens) == len(first.tokens) + 1
    for _ in range(2):
        with pytest.raises(SentenceError, match="zither"):
            lexicon.read("put the zither on the tray")
    assert len(lexicon._reads) == 2


# -- a request's referring word and the context's things ------------------------------------------------------

@pytest.mark.parametrize("sentence, named", [
    ("We have run out of coasters, so bring one over", "'coasters'"),
    ("there are no more teaspoons, fetch some from the kitchen table", "'teaspoons'"),
    ("my daughter dropped her spatula, could you pick it up", "'spatula'"),
    ("I have no clean ladles, bring me one", "'ladles'"),
])
def test_a_referring_word_for_a_thing_the_lexicon_lacks_is_refused_naming_it(sentence, named):
    assert named in refusal(sentence)


def test_one_of_the_kind_the_context_named():
    said = "my guests are thirsty and we have few cups left, please bring one to the dining table"
    assert plain(said) == plain("bring a cup to the dining table")
    assert "read 'one' as 'a cup'" in notes(said)
    # a count or a pronoun of the readers' stays theirs
    assert plain("I am thirsty, bring me one of the mugs") == plain("bring me one of the mugs")


# -- a clause that says how the request's thing looks says which thing ------------------------------------------

@pytest.mark.parametrize("sentence, command", [
    ("carry the mug to the dining table, it is yellow", "carry the yellow mug to the dining table"),
    ("pick up the cup. It's the green one.", "pick up the green cup"),
    ("move the cups onto the tray, they are the blue ones", "move the blue cups onto the tray"),
    ("fetch the cup from the kitchen table; this one is red", "fetch the red cup from the kitchen table"),
])
def test_a_description_after_the_request_narrows_its_thing(sentence, command):
    assert plain(sentence) == plain(command)
    assert "as saying which" in notes(sentence)


def test_a_description_that_contradicts_the_request_is_refused():
    assert "say which one" in refusal("carry the green mug to the dining table, it is blue")


def test_a_description_with_no_one_thing_to_narrow_stays_context():
    said = "put the cup and the mug on the tray, it is red"
    assert "as saying which" not in notes(said)


# -- a thing said alone before a request ------------------------------------------------------------------------

def test_a_thing_said_alone_before_a_request_that_leaves_it_is_noted_as_dropped():
    said = "The green mug. Go to the kitchen table."
    assert plain(said) == plain("go to the kitchen table")
    assert "dropped 'The green mug'" in notes(said)


@pytest.mark.parametrize("sentence", ["the yellow cup. carry it to the dining table",
                                      "the dining table, go there", "the blue mug! pick up the blue mug"])
def test_a_thing_the_request_refers_to_or_repeats_is_not_dropped(sentence):
    assert "dropped" not in notes(sentence)


# -- "you" telling the robot how a thing is done; a request's frame after a subordinate clause ---------------------

@pytest.mark.parametrize("sentence, command", [
    ("you grab the green mug, and then you carry it to the dining table",
     "grab the green mug, and then carry it to the dining table"),
    ("first you pick up the yellow cup, next you put it on the tray", "first pick up the yellow cup, next put it on the tray"),
    ("after breakfast you take the blue mug to the kitchen table", "take the blue mug to the kitchen table"),
])
def test_you_before_a_verb_of_the_robots_asks(sentence, command):
    assert plain(sentence) == plain(command)
    assert "'you" in notes(sentence)   # the discourse layer's note, or the robust reader's where it reads it


@pytest.mark.parametrize("sentence, command", [
    ("as you are near the tray would you pick up the green cup", "pick up the green cup"),
    ("since you are by the dining table can you take the red mug to the kitchen table",
     "take the red mug to the kitchen table"),
])
def test_a_requests_frame_ends_the_subordinate_clause_before_it(sentence, command):
    assert plain(sentence) == plain(command)
    assert "as context" in notes(sentence)


def test_you_in_a_statement_is_no_request():
    assert "what you" not in notes("I know you are busy, so put the red cup on the tray")


# -- a question or a label before the request ------------------------------------------------------------------

@pytest.mark.parametrize("sentence, command", [
    ("are the cups dirty? take them to the kitchen table", "take the cups to the kitchen table"),
    ("is the yellow cup clean? put it on the dining table", "put the yellow cup on the dining table"),
    ("rule number one: carry the tray to the dining table", "carry the tray to the dining table"),
])
def test_a_question_or_a_label_before_the_request_is_context(sentence, command):
    assert plain(sentence) == plain(command)
    assert "as context" in notes(sentence)


def test_a_label_that_names_a_thing_the_lexicon_lacks_is_what_one_refers_to():
    assert "'teapot'" in refusal("teapot: fetch one from the kitchen table")


@pytest.mark.parametrize("sentence, command", [
    ("once my brother arrives the blue cup should go on the dining table", "the blue cup should go on the dining table"),
    ("three more visitors than planned, so move the tray to the dining table", "move the tray to the dining table"),
])
def test_a_subordinate_clause_ends_where_a_goal_begins_and_counts_of_people_are_context(sentence, command):
    assert plain(sentence) == plain(command)
    assert "as context" in notes(sentence)


@pytest.mark.parametrize("sentence, word", [
    ("scrub them: put the cups on the tray", "scrub"),
    ("varnish the tray: then carry it to the dining table", "varnish"),
])
def test_an_unknown_action_said_before_a_colon_is_refused_not_taken_as_talk(sentence, word):
    with pytest.raises(SentenceError, match=word):
        parse(sentence, scene="kitchen")
