"""Words inside noun phrases: real words are never "corrected" into other words, colour names beyond
the scene's own words (a shade of a basic colour, or refused naming the word), from shipped tables."""

import gzip
from importlib import resources

import pytest

from semplan.language import SentenceError, parse
from semplan.language.colournames import colour_phrase, ish
from semplan.language.colourtable import table_text
from semplan.language.modelshapes import model_extent
from semplan.language.normalise import sound_key, sounds_like
from semplan.language.realwords import is_english, words_text
from semplan.lisp import to_string


def read(sentence):
    return [to_string(r) for r in parse(sentence, scene="kitchen")]


def refusal(sentence):
    with pytest.raises(SentenceError) as error:
        parse(sentence, scene="kitchen")
    return error.value.message


# -- real words stay what they are ------------------------------------------------------------------

def test_real_words_are_english_and_typos_are_not():
    assert all(is_english(w) for w in ("light", "form", "tale", "bowl", "flat"))
    assert not any(is_english(w) for w in ("grren", "teh", "tabel", "bloo", "cuup", "l1ght"))


@pytest.mark.parametrize("sentence, word", [
    ("put the light cup on the tray", "light"),       # not "eight"
    ("bring the hot cup to the tray", "hot"),         # not "hoy"/"to"-like neighbours
    ("fetch the cap from the tray", "cap"),           # a real word one edit from "cup"
    ("move the pink mat to the tray", "mat"),
])
def test_a_real_word_is_not_made_another(sentence, word):
    assert repr(word) in refusal(sentence)


def test_a_typo_that_is_no_word_is_still_corrected():
    (reading,) = read("plaec the grren cup on teh tray")
    assert "(color green)" in reading and "read 'grren' as 'green'" in reading


def test_a_real_word_completing_a_phrase_is_read_as_its_word():
    (reading,) = read("take the blue cup to the dinning table")   # "dinning" is a form of "din"
    assert "destination-table" in reading and "read 'dinning' as 'dining'" in reading


def test_the_words_table_is_what_lemminflect_gives():
    shipped = (resources.files("semplan") / "data" / "lexicon" / "words.txt.gz").read_bytes()
    assert gzip.decompress(shipped).decode("ascii") == words_text(), "run: python -m semplan.language.realwords"


# -- colour names -----------------------------------------------------------------------------------

def test_the_colour_table_is_what_the_script_makes():
    shipped = (resources.files("semplan") / "data" / "lexicon" / "colours.tsv").read_text(encoding="utf-8")
    assert shipped == table_text(), "run: python -m semplan.language.colourtable"


@pytest.mark.parametrize("words, terms", [
    (["crimson"], ("red",)), (["navy"], ("blue",)), (["emerald"], ("green",)), (["mustard"], ("yellow",)),
    (["sky", "blue"], ("blue",)), (["grass-green"], ("green",)), (["golden-yellow"], ("yellow",)),
    (["pale", "blue"], ("blue",)), (["deep", "red"], ("red",)), (["bluish"], ("blue",)),
    (["reddish"], ("red",)), (["yellowish", "green"], ("green",)), (["blue-green"], ("blue", "green")),
])
def test_colour_phrases_name_basic_terms(words, terms):
    assert colour_phrase([*words, "mug"]) == (len(words), terms)


def test_words_that_are_no_colour_name_none():
    assert colour_phrase(["light", "mug"]) is None and colour_phrase(["tray"]) is None
    assert ish("fish") is None and ish("greenish") == "green" and ish("orangey") == "orange"


@pytest.mark.parametrize("sentence, colour, said", [
    ("set the scarlet mug on the tray", "red", "scarlet"),
    ("carry the dark-blue cup over to the tray", "blue", "dark-blue"),
    ("could you move the pale yellow cup onto the tray", "yellow", "pale yellow"),
    ("pick up the greenish one", "green", "greenish"),
    ("put the mug that is ruby on the tray", "red", "ruby"),
])
def test_a_colour_name_is_read_as_its_scene_colour_with_a_note(sentence, colour, said):
    (reading,) = read(sentence)
    assert f"(color {colour})" in reading and f"read {said!r} as {colour!r}" in reading


@pytest.mark.parametrize("sentence, said, term", [
    ("put the violet cup on the tray", "violet", "purple"),
    ("bring me the chocolate mug", "chocolate", "brown"),
    ("put the lilac cup on the tray", "lilac", None),      # between blue and purple
    ("take the teal cup to the dining table", "teal", None),
])
def test_a_colour_the_scene_lacks_or_between_two_is_refused_naming_the_word(sentence, said, term):
    message = refusal(sentence)
    assert repr(said) in message
    assert (f"no {term} cup" in message or f"no {term} mug" in message) if term else ("between" in message)


def test_a_colour_name_standing_as_a_noun_is_a_thing_not_a_colour():
    assert "'lemon'" in refusal("put the lemon on the tray")


# -- sound-alike misspellings -----------------------------------------------------------------------

@pytest.mark.parametrize("a, b", [("bloo", "blue"), ("grean", "green"), ("yello", "yellow"), ("trey", "tray"),
                                  ("kup", "cup"), ("tabbel", "table"), ("oranj", "orange"), ("purpel", "purple")])
def test_sound_alike_spellings_share_a_key(a, b):
    assert sound_key(a) == sound_key(b)


def test_the_sound_alike_is_the_one_nearest():
    assert sounds_like("bloo", ["blue", "block", "bowl"]) == "blue"
    assert sounds_like("kup", ["cup", "keep"]) == "cup"          # one edit before two
    assert sounds_like("kop", ["cup", "cap"]) is None             # two as near: none
    assert sounds_like("zzz", ["cup"]) is None


@pytest.mark.parametrize("sentence, note", [
    ("please grab the bloo mug and set it on the tray", "read 'bloo' as 'blue', as it sounds"),
    ("take the yello cup to the dining tabbel", "read 'dining tabbel' as 'dining table'"),
])
def test_a_sound_alike_misspelling_is_read_as_its_word_and_noted(sentence, note):
    (reading,) = read(sentence)
    assert note in reading


def test_a_real_word_homophone_is_read_only_between_determiner_and_noun():
    (reading,) = read("carry the blew mug to the tray")
    assert "(color blue)" in reading and "read 'blew' as 'blue', as it sounds" in reading
    assert "'read'" in refusal("read the tray")          # a verb's place: never
    assert "'blew'" in refusal("put the cup that blew on the tray")


# -- shape adjectives measured from the models ------------------------------------------------------

def test_a_model_is_measured_from_its_urdf():
    x, y, z = model_extent(str(resources.files("semplan") / "data" / "scenes" / "models" / "serving-tray.urdf"))
    assert (round(x, 3), round(y, 3), round(z, 3)) == (0.35, 0.17, 0.04)
    assert model_extent("no/such/model.urdf") is None


def test_a_model_that_cannot_be_measured_has_no_extent(tmp_path):
    (tmp_path / "broken.urdf").write_text("<robot name='x'><link name='a'><visual>", encoding="utf-8")
    (tmp_path / "empty.urdf").write_text("<robot name='x'><link name='a'/></robot>", encoding="utf-8")
    (tmp_path / "odd.urdf").write_text("<robot name='x'><link name='a'><visual><geometry><box size='nan 1'/>"
                                       "</geometry></visual></link></robot>", encoding="utf-8")
    for name in ("broken.urdf", "empty.urdf", "odd.urdf"):
        assert model_extent(str(tmp_path / name)) is None, name


@pytest.mark.parametrize("sentence, scene, name", [
    ("put the big flat thing on the dining table", "kitchen", "tray"),    # of different models: their boxes
    ("set the flattest object on the sofa", "apartment", "tray"),
    ("walk over to the low table", "apartment", "coffee-table"),
])
def test_shape_adjectives_pick_the_thing_measured_most_so(sentence, scene, name):
    (reading,) = parse(sentence, scene=scene)
    assert f"(name {name})" in to_string(reading)


@pytest.mark.parametrize("sentence, message", [
    ("put the flat cup on the tray", "does not tell the cups apart"),     # one model, one scale
    ("take the tall thing to the tray", "leaves 4 things"),              # the cups, alike
])
def test_shape_adjectives_that_tell_nothing_apart_are_refused(sentence, message):
    assert message in refusal(sentence)


# -- a refusal blames the right word ------------------------------------------------------------------

@pytest.mark.parametrize("sentence, starts, note", [
    ("set the grean mug on the large table", "'large' does not tell the tables apart", "read 'grean' as 'green'"),
    ("put the bloo cup on the flattest table", "'flattest' does not tell the tables apart", "read 'bloo' as 'blue'"),
    ("put the yello cup on the second tray", "'second': the scene has 1 trays", "read 'yello' as 'yellow'"),
    ("rinse the yello cup", "'rinse': semplan's robot can", "read 'yello' as 'yellow'"),
    ("put the tall kup on the tray", "'tall' does not tell the cups apart", "read 'kup' as 'cup'"),
])
def test_a_corrected_sentence_that_fails_elsewhere_says_why_with_the_correction(sentence, starts, note):
    message = refusal(sentence)
    assert message.startswith(starts) and note in message and "unknown word" not in message


@pytest.mark.parametrize("sentence, word", [
    ("carry the bloo cup onto the blorf", "blorf"),     # an unknown word elsewhere is named
    ("put the blue cup fro the table", "fro"),          # the failure is at the correction ('put' ... for)
    ("put the bloo cup fro the table", "fro"),          # of two corrections, the one it fails at
])
def test_a_corrected_sentence_that_fails_at_a_word_names_that_word(sentence, word):
    assert refusal(sentence).startswith(f"unknown word {word!r}")


@pytest.mark.parametrize("sentence, lacking", [
    ("hand me the violet mug", "'violet' (read as purple): the scene has no purple mug;"),
    ("put the cup on the mauve tray", "'mauve' (read as pink): the scene has no pink tray;"),
    ("put the violet tall cups on the tray", "the scene has no purple cups;"),     # past its adjectives
    ("put the cup on the violet dining table", "the scene has no purple dining table;"),   # a thing's name
    ("move the violet one to the tray", "the scene has no purple thing;"),        # no noun said
])
def test_a_colour_the_scene_lacks_is_refused_naming_the_word_and_the_thing(sentence, lacking):
    assert lacking in refusal(sentence)


def test_a_lacking_colour_of_an_unread_sentence_names_the_noun_said():
    assert refusal("No! The orange mug, I said. Move the orange one.").startswith("the scene has no orange mug;")
