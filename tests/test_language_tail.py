"""The long tail of how people say a command: verbs by class, hedges and openers that carry nothing,
corrections across sentences, the things not named before, the places of a table, remarks and
questions read as the requests they make, and refusals that name what is lacking. Each test's
sentences are this file's own, not the benchmark's command files."""

import pytest

from semplan.language import SentenceError, load_lexicon, parse
from semplan.lisp import Symbol, to_string
from semplan.pipeline import choose
from semplan.pipeline.settings import RunSettings
from semplan.pipeline.single import project
from semplan.world import World, load_scene


def read(sentence):
    return [to_string(r.without("note") if "note" in r else r) for r in parse(sentence, scene="kitchen")]


def note(sentence):
    return str(parse(sentence, scene="kitchen")[0].get("note"))


def same(sentence, plain):
    assert read(sentence)[0] == read(plain)[0], sentence


@pytest.mark.parametrize("sentence, plain", [
    ("nudge the yellow mug over to the tray", "move the yellow mug to the tray"),
    ("drag the tray to the kitchen table", "move the tray to the kitchen table"),
    ("scooch the blue cup onto the tray", "move the blue cup onto the tray"),
    ("dash over to the kitchen table", "go to the kitchen table"),
    ("pop over to the dining table", "go to the dining table"),
    ("jog the red cup over to the tray", "carry the red cup to the tray"),
    ("plunk the green cup on the kitchen table", "put the green cup on the kitchen table"),
    ("lob the blue mug onto the tray", "put the blue mug onto the tray"),
    ("schlep the tray to the dining table", "carry the tray to the dining table"),
    ("take a peek at the red mug", "find the red mug"),
])
def test_verbs_of_a_class_mean_what_the_class_means(sentence, plain):
    same(sentence, plain)


def test_every_form_of_a_verb_of_a_class_is_known():
    lexicon = load_lexicon()
    for form in ("shoves", "shoved", "shoving", "scoots", "scooted", "hurried", "nudging", "lobbed"):
        assert lexicon.entries[form][0].startswith("VERB_"), form


@pytest.mark.parametrize("sentence, plain, skipped", [
    ("just carry the tray to the kitchen table instead", "carry the tray to the kitchen table", "instead"),
    ("move the blue cup to the tray, honestly", "move the blue cup to the tray", "honestly"),
    ("grab the bloody red cup", "grab the red cup", "bloody"),
    ("lift the tray lol", "lift the tray", "lol"),
    ("for the umpteenth time, go to the kitchen table", "go to the kitchen table", "umpteenth"),
    ("head to the dining table on the double", "go to the dining table", "on the double"),
    ("at the end of the day, the green cup has to be on the tray", "put the green cup on the tray", "at the end"),
])
def test_hedges_speed_words_and_openers_are_skipped_and_said(sentence, plain, skipped):
    same(sentence, plain)
    assert skipped in note(sentence).lower()


def test_an_opener_is_only_a_sentence_s_first_words():
    # "at the end" is a part of a place where it is not a sentence's opening words
    assert "(part end)" in read("put the green cup at the end of the kitchen table")[0]


def test_a_held_letter_is_read_as_the_word_and_said():
    same("liiift the yellow cup", "lift the yellow cup")
    assert "read 'liiift' as 'lift'" in note("liiift the yellow cup")


@pytest.mark.parametrize("sentence, plain", [
    ("is there a way you could lift the blue mug", "lift the blue mug"),
    ("do you reckon you could move the tray to the kitchen table", "move the tray to the kitchen table"),
    ("would it be a problem to fetch the green cup", "fetch the green cup"),
    ("I can't see the yellow cup", "find the yellow cup"),
    ("have you seen the tray?", "find the tray"),
    ("is the blue cup on the kitchen table?", "find the blue cup on the kitchen table"),
    ("the red mug is on the tray I think, could you check", "find the red mug on the tray"),
])
def test_questions_and_indirect_requests_are_the_requests_they_make(sentence, plain):
    same(sentence, plain)


@pytest.mark.parametrize("sentence, plain", [
    ("Nope, not that one. The blue mug. Lift it.", "lift the blue mug"),
    ("Not this one! The red cup. Carry it to the tray.", "carry the red cup to the tray"),
    ("lift the green cup. wrong one, the yellow one.", "lift the yellow cup"),
])
def test_a_correction_across_sentences_takes_back_or_goes_and_is_said(sentence, plain):
    same(sentence, plain)
    assert "taking back" in note(sentence) or "nothing said before it" in note(sentence)


@pytest.mark.parametrize("sentence, plain", [
    ("set the kitchen table for the two of us", "set the kitchen table for two"),
    ("move one of the four mugs to the tray", "move one of the mugs to the tray"),
    ("lift the yellow cup from next to the tray", "lift the yellow cup near the tray"),
    ("carry the tray across to the kitchen table", "carry the tray to the kitchen table"),
    ("locate the exact location of the green mug", "locate the green mug"),
    ("Head to: the kitchen table", "head to the kitchen table"),
    ("place two mugs out on the kitchen table", "place two mugs on the kitchen table"),
    ("carry the entire tray to the kitchen table", "carry the tray to the kitchen table"),
])
def test_phrase_shapes_the_grammar_reads(sentence, plain):
    if "from next to" in sentence:   # where it is taken from is also said: its source
        assert "(:source . (a location (near (an object (type tray)))))" in read(sentence)[0]
        return
    same(sentence, plain)


def test_a_part_of_a_set_keeps_its_count_and_says_the_whole_went():
    assert "(quantity 3)" in read("take three of the four cups to the tray")[0]
    assert "three of the cups" in note("take three of the four cups to the tray")


@pytest.mark.parametrize("sentence", [
    "lay one cup at every setting on the kitchen table",
    "I'd like a mug at each of the places on the kitchen table",
])
def test_one_thing_at_each_place_is_the_table_set(sentence):
    reading = parse(sentence, scene="kitchen")[0]
    assert reading.get("dispositivematerialaction") == Symbol("set")
    assert "setting" in note(sentence)


def test_a_place_by_its_order_is_any_place_and_said():
    same("put the green mug at the third place on the kitchen table", "put the green mug on the kitchen table")
    assert "not told apart by their order" in note("put the green mug at the third place on the kitchen table")


def test_a_place_by_an_order_past_the_scenes_places_is_refused_naming_it():
    with pytest.raises(SentenceError, match="no seventh place: the scene has 4 places"):
        parse("put the blue mug at the seventh place on the dining table", scene="kitchen")
    same("put the blue mug at the fourth place on the dining table", "put the blue mug on the dining table")


def test_places_said_last_are_those_of_the_place_named_before():
    same("the mugs on the kitchen table, at their places", "the mugs on the kitchen table")


def test_one_named_thing_at_each_place_is_refused():
    with pytest.raises(SentenceError):
        parse("put the yellow cup at each place on the kitchen table", scene="kitchen")


@pytest.mark.parametrize("sentence, kept", [
    ("put the blue cup on the tray, then take the rest of the cups to the dining table", 3),
    ("the green mug goes on the tray and the others go to the kitchen table", 3),
    ("move the red and the yellow cup to the tray, then the other two to the dining table", 2),
])
def test_the_things_not_named_before_are_all_the_others_by_name(sentence, kept):
    last = read(sentence)[0].split(":then")[-1]
    assert last.count("(name cup-") == kept
    assert "except" in note(sentence)


def test_the_other_one_where_several_are_left_is_refused_by_count():
    with pytest.raises(SentenceError, match="3 cups are left"):
        parse("lift the green cup, then the other one", scene="kitchen")


def test_others_with_nothing_named_before_stay_unread():
    with pytest.raises(SentenceError):   # no kind said: which are "the others" is not told
        parse("take the others to the tray", scene="kitchen")
    # a kind said ("the rest of the cups") with nothing named before: all of them, noted
    same("take the rest of the cups to the tray", "take all the cups to the tray")


@pytest.mark.parametrize("sentence, plain", [
    ("carry the tray to the dining table, it is way too heavy for me", "carry the tray to the dining table"),
    ("put the yellow mug on the kitchen table, that would look great there", "put the yellow mug on the kitchen table"),
    ("put the mugs on the kitchen table, the tray looks so lonely there", "put the mugs on the kitchen table"),
])
def test_a_remark_on_how_a_thing_seems_asks_for_nothing_and_is_said(sentence, plain):
    same(sentence, plain)
    assert "a remark that asks for nothing" in note(sentence)


def test_a_remark_that_names_a_thing_is_not_skipped_as_a_remark():
    # "it is red" holds a colour of the lexicon's: not a remark (what other readers make of it is theirs)
    try:
        assert "a remark that asks for nothing" not in note("put the cup on the tray, it is red")
    except SentenceError:
        pass


@pytest.mark.parametrize("sentence, named", [
    ("could you do a handstand on the tray", "handstand"),
    ("please dust around the kitchen table", "'dust'"),
    ("stack the mugs one on top of the other", "'stack'"),
    ("scrub the mugs before supper", "'scrub'" ),
    ("move the purple one", "nothing purple"),
    ("shove the oven to the kitchen table", "'oven'"),
])
def test_a_refusal_names_what_is_lacking(sentence, named):
    with pytest.raises(SentenceError, match=named):
        parse(sentence, scene="kitchen")


def test_the_rest_of_the_cups_end_up_where_they_are_asked_to():
    world = World(load_scene("kitchen"), visuals=False)
    try:
        chosen = choose("put the green cup on the tray, then bring the rest of the cups to the dining table",
                        world=world, seeds=1).chosen
        assert chosen is not None
        result = project(chosen.program, world, RunSettings(seed=0))
        assert result.success
        on_table = {o.name for o in world.scene.objects if o.type == "cup" and o.color != "green"}
        assert {g[0] for g in result.metrics.grasps} >= on_table
    finally:
        world.close()


@pytest.mark.parametrize("sentence, plain", [
    ("kitchen table. head over.", "go to the kitchen table"),
    ("the dining table, drive there", "drive to the dining table"),
    ("lift the yellow mug and the green mug and carry 'em to the tray",
     "lift the yellow mug and the green mug and carry them to the tray"),
    ("dude where's the tray", "find the tray"),
])
def test_a_place_said_before_a_bare_going_verb_and_spoken_forms(sentence, plain):
    same(sentence, plain)


def test_a_thing_said_before_a_going_verb_with_its_own_place_is_not_its_goal():
    assert "(name source-table)" in read("the tray. go to the kitchen table.")[0]


def test_a_refused_verb_that_is_not_the_command_s_is_not_the_reason():
    # "my uncle cooks ...": the verb of a context, not what is asked (read as context, or the unknown word named)
    for sentence in ("my uncle cooks with the red mug, so put it on the tray",
                     "my aunt cooks with the red mug, the tray could do with it"):
        try:
            parse(sentence, scene="kitchen")
        except SentenceError as e:
            assert "'cooks'" not in e.message and "'cook'" not in e.message, e.message


@pytest.mark.parametrize("sentence, plain", [
    ("where did the yellow mug go?", "find the yellow mug"),
    ("where have the cups ended up", "find the cups"),
    ("check that the green cup is on the tray", "find the green cup on the tray"),
    ("could you make it so the tray is on the kitchen table", "put the tray on the kitchen table"),
    ("drive across the kitchen to the dining table", "drive to the dining table"),
])
def test_more_questions_frames_and_paths(sentence, plain):
    same(sentence, plain)


def test_keeping_one_thing_here_while_another_goes_asks_nothing_more():
    same("carry the yellow cup to the tray but keep the green one here on the kitchen table",
         "carry the yellow cup to the tray")
    assert "leaving them as they are" in note("carry the yellow cup to the tray but keep the green one here")
    # where all of them go, keeping one is its exception, never all moved; "here" is where it stays
    same("carry all the cups to the tray but keep the green one here", "carry all the cups except the green one to the tray")


@pytest.mark.parametrize("sentence, plain", [
    ("lay the kitchen table, three settings please", "lay the kitchen table for three"),
    ("set a place for two at the kitchen table", "set the kitchen table for two"),
    ("Right, mugs onto the tray", "put the mugs onto the tray"),
    ("the blue mug would look better on the tray", "put the blue mug on the tray"),
    ("the yellow cup wants to be on the kitchen table", "put the yellow cup on the kitchen table"),
    ("what about carrying the tray to the kitchen table", "carry the tray to the kitchen table"),
    ("quick question: can you lift the red cup", "lift the red cup"),
])
def test_settings_counted_after_openers_and_goals_said_as_wants(sentence, plain):
    same(sentence, plain)


def test_an_arrangement_semplan_does_not_make_is_said_in_the_note():
    same("put the mugs on the kitchen table side by side", "put the mugs on the kitchen table")
    assert "side by side" in note("put the mugs on the kitchen table side by side")


def test_right_before_a_noun_is_still_a_side():
    assert "(side right)" in read("lift the right cup")[0]


def test_a_contrast_says_which_thing_and_goes():
    same("lift the green mug, not the yellow one, and carry it to the tray", "lift the green mug and carry it to the tray")
    assert "saying which" in note("carry the blue cup, not the red one, to the tray")


def test_one_thing_with_an_exception_that_leaves_several_is_refused_not_read_as_all():
    with pytest.raises(SentenceError, match="name the one meant"):
        parse("carry the mug to the tray except the green one", scene="kitchen")
