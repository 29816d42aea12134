"""How speech and texting shape a command: the listener named as the command's subject, words said
twice or a command begun again, a preface before a colon, going somewhere for a thing, and words typed
without their vowels. Each test's sentences are this file's own, not the benchmark's command files."""

import pytest

from semplan.language import SentenceError, load_lexicon, parse
from semplan.language.normalise import abbreviated, skeleton
from semplan.lisp import to_string


def read(sentence):
    return [to_string(r.without("note") if "note" in r else r) for r in parse(sentence, scene="kitchen")]


def note(sentence):
    return str(parse(sentence, scene="kitchen")[0].get("note"))


def same(sentence, plain):
    assert read(sentence)[0] == read(plain)[0], sentence


@pytest.mark.parametrize("sentence, plain", [
    ("you carry the tray over to the kitchen table", "carry the tray over to the kitchen table"),
    ("now you put the green mug on the tray, then you lift the tray", "now put the green mug on the tray, then lift the tray"),
    ("first you lift the tray, next you put it on the dining table",
     "first lift the tray, next put it on the dining table"),
    ("you find the blue cup you bring it to the tray", "find the blue cup and bring it to the tray"),
    ("ok you go to the dining table and you pick up the yellow mug",
     "ok go to the dining table and pick up the yellow mug"),
])
def test_the_listener_as_the_subject_of_a_step_is_the_step(sentence, plain):
    same(sentence, plain)
    assert "'you" in note(sentence)


def test_the_listener_inside_a_description_is_not_a_command():
    with pytest.raises(SentenceError):
        parse("bring the mug you lifted", scene="kitchen")


@pytest.mark.parametrize("sentence, plain", [
    ("pick up the pick up the green mug", "pick up the green mug"),
    ("move the tray to the to the dining table", "move the tray to the dining table"),
    ("carry it carry the yellow cup to the tray", "carry the yellow cup to the tray"),
    ("find the green one the green cup", "find the green cup"),
])
def test_a_speech_repair_is_read_as_the_words_said_last(sentence, plain):
    same(sentence, plain)


def test_a_thing_said_again_with_another_colour_is_not_merged():
    with pytest.raises(SentenceError):
        parse("lift the green one the blue mug", scene="kitchen")


@pytest.mark.parametrize("sentence, plain", [
    ("here is how it works: carry the tray to the kitchen table", "carry the tray to the kitchen table"),
    ("listen closely: find the yellow mug", "find the yellow mug"),
    ("chapter one: lift the tray. chapter two: put it on the dining table",
     "lift the tray. put it on the dining table"),
])
def test_a_preface_before_a_colon_only_opens_the_command(sentence, plain):
    same(sentence, plain)
    said = note(sentence)      # the robust reader's preface, or the discourse layer's context: each names what it drops
    prefaces = [part.rsplit(". ", 1)[-1].split(":")[0] for part in sentence.split(": ")[:-1]]
    assert all(f"'{p}'" in said for p in prefaces), said


def test_a_preface_that_asks_for_an_action_of_its_own_is_refused():
    with pytest.raises(SentenceError, match="polish"):
        parse("polish it: move the cup to the tray", scene="kitchen")


@pytest.mark.parametrize("sentence, plain", [
    ("head back for the yellow mug", "get the yellow mug"),
    ("then run over for the tray and carry it to the dining table",
     "then get the tray and carry it to the dining table"),
])
def test_going_for_a_thing_is_getting_it(sentence, plain):
    same(sentence, plain)


def test_going_for_what_the_scene_lacks_is_refused():
    with pytest.raises(SentenceError, match="walk"):
        parse("go for a walk", scene="kitchen")


@pytest.mark.parametrize("word, meant", [("tbl", "table"), ("grn", "green"), ("ktchn", "kitchen"), ("mg", "mug")])
def test_a_word_typed_without_its_vowels_is_the_one_word_it_abbreviates(word, meant):
    assert skeleton(meant) == word
    assert abbreviated(word, ["table", "green", "kitchen", "mug", "tray"]) == meant


def test_an_abbreviation_two_words_fit_is_no_word():
    assert abbreviated("grn", ["green", "grain"]) is None
    assert abbreviated("tray", ["tray"]) is None   # has a vowel: not an abbreviation


def test_abbreviations_in_a_command_are_read_and_said():
    same("lift the grn mg off the tray", "lift the green mug off the tray")
    same("lift the green mug off the dining tbl", "lift the green mug off the dining table")
    assert "read 'dining tbl' as 'dining table'" in note("lift the green mug off the dining tbl")


# -- references -------------------------------------------------------------------------------------
def test_the_same_one_is_the_thing_named_before():
    same("lift the yellow mug, then move the same one to the tray", "lift the yellow mug, then move it to the tray")
    assert "read 'the same one' as 'it'" in note("lift the yellow mug, then move the same one to the tray")


def test_the_same_one_with_nothing_named_before_is_refused_saying_so():
    with pytest.raises(SentenceError, match="'the same one' refers to nothing named before it"):
        parse("carry the same one to the tray", scene="kitchen")


def test_another_is_one_not_named_before():
    semspec = read("carry the green mug to the tray and then another one")[0]
    last = semspec.split(":then")[-1]
    assert "(name cup-" in last and "green" not in last
    assert "except the green" in note("carry the green mug to the tray and then another one")


def test_another_with_nothing_named_before_is_any_one():
    same("fetch another mug to the kitchen table", "fetch a mug to the kitchen table")


@pytest.mark.parametrize("sentence", ["carry the blue mug to the tray and this one too",
                                      "lift the tray, then that one as well"])
def test_a_thing_pointed_at_besides_the_one_named_is_refused_asking_which(sentence):
    with pytest.raises(SentenceError, match="cannot see what is pointed at"):
        parse(sentence, scene="kitchen")


# -- wished ends ------------------------------------------------------------------------------------
@pytest.mark.parametrize("sentence, plain", [
    ("we want the tray to have the yellow mug on it", "the tray should have the yellow mug on it"),
    ("the blue mug might go on the kitchen table", "put the blue mug on the kitchen table"),
    ("the tray could go on the dining table", "put the tray on the dining table"),
    ("honestly the yellow cup would look lovely on the tray", "put the yellow cup on the tray"),
    ("the red mug will seem much better next to the tray", "put the red mug next to the tray"),
    ("in the end the blue mug should be on the tray", "put the blue mug on the tray"),
])
def test_a_wished_end_is_a_request(sentence, plain):
    same(sentence, plain)


def test_a_seeming_with_no_place_is_a_remark_not_a_request():
    same("carry the blue mug to the tray, it would look nice there", "carry the blue mug to the tray")


@pytest.mark.parametrize("sentence, plain", [
    ("I need a mug on the kitchen table, the yellow one", "put the yellow mug on the kitchen table"),
    ("the tray needs two mugs, the blue one and the red one", "put the blue mug and the red mug on the tray"),
])
def test_colour_phrases_said_last_say_which_things_they_are(sentence, plain):
    same(sentence, plain)
    assert "said after it" in note(sentence)


def test_colour_phrases_said_last_of_another_number_are_not_merged():
    assert "said after it" not in note("move three mugs to the tray, the blue one and the red one") \
        if _reads("move three mugs to the tray, the blue one and the red one") else True


def _reads(sentence):
    try:
        parse(sentence, scene="kitchen")
    except SentenceError:
        return False
    return True


# -- refusals name what the user said ---------------------------------------------------------------
def test_a_refused_verb_is_named_with_the_unknown_words_after_it():
    with pytest.raises(SentenceError, match="'wipe'.*also unknown: 'underneath'"):
        parse("wipe underneath the kitchen table", scene="kitchen")


def test_a_guess_that_leaves_no_reading_names_the_word_as_typed():
    with pytest.raises(SentenceError, match="'dog"):   # a real word: not guessed at all ("unknown words 'dog around'")
        parse("walk the dog around", scene="kitchen")


# -- holding, texting -------------------------------------------------------------------------------
@pytest.mark.parametrize("sentence, plain", [
    ("continue holding the green mug", "hold the green mug"),
    ("lift the tray and keep it in your hands", "lift the tray and hold it"),
    ("the red cup in the gripper, nothing more", "hold the red cup, nothing more"),
    ("pick up the blue mug in your claw", "pick up the blue mug"),
])
def test_holding_a_thing_is_grasping_it(sentence, plain):
    same(sentence, plain)


@pytest.mark.parametrize("sentence, plain", [
    ("lift the red mug n the tray", "lift the red mug and the tray"),
    ("carry three mugs to the tray, any three, thx", "carry three mugs to the tray"),
])
def test_texting_forms_and_a_choice_left_open(sentence, plain):
    same(sentence, plain)


# -- chores said before their steps, steps not to take ----------------------------------------------
@pytest.mark.parametrize("sentence, plain", [
    ("declutter the kitchen table, the mugs go on the dining table", "the mugs go on the dining table"),
    ("tidy up and carry the tray to the kitchen table", "carry the tray to the kitchen table"),
    ("clear the mugs off the kitchen table and bring them to the tray",
     "take the mugs off the kitchen table and bring them to the tray"),
])
def test_a_chore_said_before_its_steps_is_its_steps(sentence, plain):
    same(sentence, plain)


@pytest.mark.parametrize("sentence", ["tidy up the dining table", "clean the mugs and put them on the tray",
                                      "tidy up, then go to the dining table"])
def test_a_chore_with_no_steps_that_place_things_stays_refused(sentence):
    with pytest.raises(SentenceError):
        parse(sentence, scene="kitchen")


@pytest.mark.parametrize("sentence, plain", [
    ("lift the yellow mug and do not set it down", "lift the yellow mug"),
    ("please don't leave the blue mug on the tray, move it to the kitchen table",
     "move the blue mug to the kitchen table"),
    ("you must not drop the tray, just carry it to the dining table", "just carry the tray to the dining table"),
])
def test_a_step_not_to_take_beside_what_to_do_instead_goes(sentence, plain):
    same(sentence, plain)
    assert "says what to do instead" in note(sentence)


@pytest.mark.parametrize("sentence", ["don't move the blue mug to the tray", "never lift the tray",
                                      "carry the mugs to the dining table but do not use the tray",
                                      "you should not touch the green mug"])
def test_a_step_not_to_take_is_never_read_as_one_to_take(sentence):
    with pytest.raises(SentenceError):
        parse(sentence, scene="kitchen")


@pytest.mark.parametrize("sentence, plain", [
    ("hang on, lift the yellow mug", "lift the yellow mug"),
    ("we are still missing a mug on the tray, the red one", "put the red mug on the tray"),
])
def test_interjections_and_wants_said_as_lacks(sentence, plain):
    same(sentence, plain)


# -- noun phrases said other ways -------------------------------------------------------------------
@pytest.mark.parametrize("sentence, plain", [
    ("lift the mug with a blue colour", "lift the blue mug"),
    ("carry the cup of the green shade to the tray", "carry the green cup to the tray"),
    ("lift the tray that is closest to the kitchen table", "lift the tray closest to the kitchen table"),
    ("fetch the red mug and the blue mug and set them both on the tray",
     "fetch the red mug and the blue mug and set them on the tray"),
])
def test_noun_phrases_said_other_ways(sentence, plain):
    same(sentence, plain)


def test_looking_for_a_thing_there_looks_where_the_robot_went():
    same("walk over to the dining table and check if the blue mug is there",
         "walk over to the dining table and find the blue mug")


def test_a_correction_after_a_phrase_begun_takes_the_phrase_back_too():
    same("carry the green mug to the um no the blue mug to the kitchen table", "carry the blue mug to the kitchen table")


def test_if_not_is_a_condition_not_a_step_not_to_take():
    try:
        parse("look for the green mug and if not there bring the tray", scene="kitchen")
    except SentenceError as e:
        assert "cannot promise" not in e.message


def test_degree_words_carry_nothing_for_the_plan():
    same("slide the tray entirely onto the kitchen table", "slide the tray onto the kitchen table")


# -- numbers in refusals as the user said them -------------------------------------------------------
def test_a_refusal_says_a_number_as_the_user_said_it():
    lexicon = load_lexicon()
    assert lexicon.numbers_as_said("the scene has 4 mugs, not 7", "carry seven mugs") == "the scene has 4 mugs, not seven"
    assert lexicon.numbers_as_said("the scene has 4 mugs, not 7", "carry 7 mugs") == "the scene has 4 mugs, not 7"
    assert lexicon.numbers_as_said("cup-2 is not 2", "lift two mugs") == "cup-2 is not two"


def test_a_refused_request_names_the_number_word_through_the_pipeline():
    from semplan.pipeline import choose

    choice = choose("lay the table for nine guests", seeds=1)
    assert choice.chosen is None
    assert any("nine" in (c.refusal or "") for c in choice.candidates)


def test_a_thing_not_to_touch_beside_a_request_is_left_as_it_is():
    same("do not touch the green mug, carry the blue mug to the tray", "carry the blue mug to the tray")
    assert "leave the green mug alone" in note("do not touch the green mug, carry the blue mug to the tray")


# -- places and counts said other ways --------------------------------------------------------------
@pytest.mark.parametrize("sentence, plain", [
    ("lay the table for each of the two guests", "lay the table for two guests"),
    ("lay all two places", "lay two places"),
    ("carry the green mug to the kitchen table, where we eat", "carry the green mug to the kitchen table"),
    ("move the yellow mug onto the tray where it belongs", "move the yellow mug onto the tray"),
])
def test_places_and_counts_said_other_ways(sentence, plain):
    same(sentence, plain)


def test_a_where_clause_that_names_a_thing_is_not_dropped():
    with pytest.raises(SentenceError):
        parse("carry the green mug to the kitchen table, where the spatula is", scene="kitchen")


@pytest.mark.parametrize("sentence, condition", [
    ("look in the cupboard for the blue cup and if not there fetch the tray instead", "if not"),
    ("grab the yellow mug; otherwise take the tray to the kitchen table", "otherwise"),
    ("if you can't find the green cup, bring me the tray", "if you can"),
    ("go to the kitchen table and if the tray isn't on it come back", "if the tray is"),
    ("see whether the red mug is on the tray, and if so carry the tray over to the dining table", "if so"),
    ("take the blue cup to the tray or else bring it to me", "or else"),
])
def test_a_step_that_hangs_on_another_s_outcome_is_refused_naming_the_condition(sentence, condition):
    # neither both steps done nor the condition dropped: a refusal that names it
    with pytest.raises(SentenceError) as caught:
        parse(sentence, scene="kitchen")
    assert caught.value.message.startswith("'" + condition)
    assert "hang on" in caught.value.message


@pytest.mark.parametrize("sentence", [
    "if you don't mind, take the green cup to the tray",
    "if it's no bother, bring me the red mug",
    "when you have a minute, carry the tray to the dining table",
])
def test_politeness_with_a_negation_is_no_condition(sentence):
    assert parse(sentence, scene="kitchen")


@pytest.mark.parametrize("sentence, plain", [
    ("move the blue cup to the kitchen table separately", "move the blue cup to the kitchen table"),
    ("set the red cup on the tray, out of the way", "set the red cup on the tray"),
    ("bring the cups to the dining table individually to save time", "bring the cups to the dining table"),
])
def test_a_way_of_going_that_sets_no_limit_is_said_in_the_note_and_the_things_end_where_asked(sentence, plain):
    same(sentence, plain)
    assert "skipped" in note(sentence)


@pytest.mark.parametrize("sentence, limit", [
    ("take both mugs to the tray at once", "at once"),
    ("carry the green mug and the blue mug to the tray at the same time", "at the same time"),
    ("bring the cups over to the dining table in two trips", "in two trips"),
])
def test_a_limit_on_trips_or_hands_is_not_skipped(sentence, limit):
    # "at once" may be what the gripper cannot do: skipping it would hide the refusal's reason
    try:
        readings = parse(sentence, scene="kitchen")
    except SentenceError:
        return
    assert all(f"skipped '{limit}'" not in str(r.get("note")) for r in readings)


@pytest.mark.parametrize("sentence, plain", [
    ("could I bother you to find the green mug", "find the green mug"),
    ("would it trouble you too much to carry the tray to the dining table", "carry the tray to the dining table"),
    ("I'd be ever so pleased if you put the yellow cup on the tray", "put the yellow cup on the tray"),
    ("we would be most obliged if you carried the red mug to the kitchen table", "carry the red mug to the kitchen table"),
])
def test_a_frame_of_gratitude_or_imposition_is_the_request_s_frame(sentence, plain):
    same(sentence, plain)
    assert "frame" in note(sentence)


def test_a_verb_of_imposition_is_no_action_of_its_own():
    with pytest.raises(SentenceError, match="cat"):
        parse("could you trouble the cat", scene="kitchen")


@pytest.mark.parametrize("sentence, plain", [
    ("bring the tray back where it was, on the dining table", "bring the tray onto the dining table"),
    ("put the yellow cup back where it was: the tray", "put the yellow cup onto the tray"),
    ("return the red cup to where it came from, the dining table", "return the red cup to the dining table"),
])
def test_where_a_thing_came_from_is_the_place_said_after_it(sentence, plain):
    same(sentence, plain)
    assert "read 'where" in note(sentence)


@pytest.mark.parametrize("sentence", ["put the cups back where you found them", "carry the blue mug back where it was before"])
def test_where_a_thing_came_from_with_no_place_said_is_refused_saying_why(sentence):
    with pytest.raises(SentenceError, match="does not know where a thing was before"):
        parse(sentence, scene="kitchen")


@pytest.mark.parametrize("sentence, plain", [
    ("which table is the blue mug on", "find the blue mug"),
    ("what is the tray sitting on?", "find the tray"),
    ("hey, which table are the cups on", "hey, find the cups"),
])
def test_a_question_of_what_a_thing_is_on_asks_to_find_it(sentence, plain):
    same(sentence, plain)
    assert "as 'find" in note(sentence)


@pytest.mark.parametrize("sentence, said", [
    ("grab the cups and carry it all to the dining table", "all of them"),
    ("move it all onto the kitchen table", "all of it"),
])
def test_it_all_is_all_of_what_was_named_or_everything(sentence, said):
    assert f"as '{said}'" in note(sentence)


@pytest.mark.parametrize("sentence, plain", [
    ("put the red cup on the tray if it's not already there", "put the red cup on the tray"),
    ("if they aren't there yet, carry the cups to the dining table", "carry the cups to the dining table"),
])
def test_a_condition_the_one_step_makes_so_either_way_is_said_in_the_note(sentence, plain):
    same(sentence, plain)
    assert "either way" in note(sentence)


def test_a_condition_beside_two_steps_stays_refused():
    with pytest.raises(SentenceError, match="hang on"):
        parse("take the tray to the dining table if it is not there and bring me the red cup", scene="kitchen")
