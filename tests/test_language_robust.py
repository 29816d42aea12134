"""Classes of phrasing people use with home robots, each read as its plain command: request frames and
fillers, self-corrections and repeats, typos by a swap of letters (and by what the sentence allows),
relative clauses, where a thing stands said as a clause, verb gaps, using a thing, filling verbs,
goals said without a verb, and the refusals that must stay refusals. The examples are this file's own,
not the benchmark's command files."""

import pytest

from semplan.language import SentenceError, load_lexicon, parse
from semplan.language.normalise import near_words, swapped
from semplan.lisp import to_string


def read(sentence):
    return [to_string(r.without("note") if "note" in r else r) for r in parse(sentence, scene="kitchen")]


def same(sentence, plain):
    assert read(sentence) == read(plain), sentence


@pytest.mark.parametrize("sentence, plain", [
    # request frames, vocatives, politeness, fillers, discourse markers
    ("excuse me, could you possibly move the green cup to the tray", "move the green cup to the tray"),
    ("what I want you to do is pick up the blue cup", "pick up the blue cup"),
    ("alright then, be a dear and fetch the tray", "fetch the tray"),
    ("it's time to set the table for three", "set the table for three"),
    ("you're going to carry the yellow cup to the dining table", "carry the yellow cup to the dining table"),
    ("would you be able to bring the red cup over to the dining table, if that's ok",
     "bring the red cup to the dining table"),
    ("yeah so um could you grab the blue cup", "grab the blue cup"),
    # self-corrections and repeats
    ("move the green, no, the yellow cup to the tray", "move the yellow cup to the tray"),
    ("move the green cup, sorry, the yellow cup to the tray", "move the yellow cup to the tray"),
    ("move the yellow cup to the tray, I mean to the dining table", "move the yellow cup to the dining table"),
    ("pick up the blue no the red cup", "pick up the red cup"),
    ("fetch the the tray", "fetch the tray"),
    ("grab the uh the um blue cup", "grab the blue cup"),
    # relative clauses
    ("move the mug which is green to the tray", "move the green mug to the tray"),
    ("pick up the cups that are yellow", "pick up the yellow cups"),
    ("take the cup which is on the tray to the dining table", "take the cup on the tray to the dining table"),
    # where the thing stands, said as a clause of its own
    ("pick up the green cup, it is on the kitchen table", "pick up the green cup on the kitchen table"),
    ("pick up the green cup its on the kitchen table", "pick up the green cup on the kitchen table"),
    # using a thing
    ("use the tray to carry the cups to the dining table", "carry the cups to the dining table using the tray"),
    ("by using the tray, carry the cups to the dining table", "carry the cups to the dining table using the tray"),
    ("carry the cups to the dining table and use the tray", "carry the cups to the dining table using the tray"),
    # goals said without a verb, the place first
    ("onto the dining table, the yellow cup", "put the yellow cup on the dining table"),
    ("to the tray with the green cup please", "put the green cup on the tray"),
    ("yellow cup, tray", "put the yellow cup on the tray"),
    # a thing named, then "it" as the subject of its goal
    ("the yellow cup, it goes on the tray", "put the yellow cup on the tray"),
    ("the cups, they need to go to the dining table", "put the cups on the dining table"),
    # a pronoun before its noun
    ("once you have it, move the green cup to the tray", "move the green cup to the tray"),
    # a question as a command: with no place, bringing is to the speaker
    ("can you bring the yellow cup?", "bring me the yellow cup"),
    ("move the green cup to the tray when you have a minute", "move the green cup to the tray"),
    # quantifiers, an exception said after the place, a perfect tense
    ("move each mug to the tray", "move all the mugs to the tray"),
    ("fetch every single cup from the kitchen table", "fetch all the cups from the kitchen table"),
    ("carry the mugs onto the tray except the green one", "carry the mugs except the green one onto the tray"),
    ("after you have lifted the red cup, put it on the tray", "after you lift the red cup, put it on the tray"),
    # appositives, dashes, colour words, hyphenated words
    ("carry the mug, the green one, to the tray", "carry the green mug to the tray"),
    ("fetch the yellow cup, the one on the kitchen table", "fetch the yellow cup on the kitchen table"),
    ("alright robot - move the blue cup to the tray - cheers", "move the blue cup to the tray"),
    ("move the blue coloured mug to the tray", "move the blue mug to the tray"),
    ("move the yellow-coloured mug to the tray", "move the yellow mug to the tray"),
    ("put the blue cup on the tray, but be careful", "gently put the blue cup on the tray"),
    # filling verbs: the object is where things go
    ("fill the tray with the blue cup", "put the blue cup on the tray"),
    ("stock the dining table with three cups", "put three cups on the dining table"),
    # verbs and frames
    ("nab the yellow cup", "pick up the yellow cup"),
    ("plop the blue cup on the tray", "put the blue cup on the tray"),
    ("take a look at the green cup", "find the green cup"),
    ("clear the cups off the kitchen table onto the tray", "move the cups from the kitchen table onto the tray"),
])
def test_a_phrasing_reads_as_its_plain_command(sentence, plain):
    same(sentence, plain)


@pytest.mark.parametrize("sentence, first, then", [
    ("move the red cup to the tray and the blue cup to the dining table",
     "move the red cup to the tray", "move the blue cup to the dining table"),
    ("put the green cup on the dining table, the yellow cup on the tray",
     "put the green cup on the dining table", "put the yellow cup on the tray"),
    ("drive to the dining table and then to the kitchen table", "drive to the dining table",
     "drive to the kitchen table"),
])
def test_a_second_command_without_its_verb_has_the_verb_before(sentence, first, then):
    (reading,) = parse(sentence, scene="kitchen")
    assert to_string(reading["first"]) == read(first)[0]
    assert to_string(reading["then"]) == read(then)[0]


@pytest.mark.parametrize("sentence", ["put the mugs on the tray and then carry it to the dining table",
                                      "load the red and the green cup onto the tray, then take it to the dining table"])
def test_it_after_several_things_is_the_one_thing_named_since(sentence):
    (reading,) = parse(sentence, scene="kitchen")
    assert to_string(reading["then"]["actee"]) == "(an object (type tray))"


def test_a_conjoined_object_is_not_a_gap():
    (reading,) = parse("put the red cup and the blue cup on the tray", scene="kitchen")
    assert "conjunction" not in reading
    assert len(reading["actee"]) == 2


@pytest.mark.parametrize("sentence, typed, meant", [
    ("pick up teh blue cup", "teh", "the"),
    ("move the gren cup to the tray", "gren", "green"),
    ("put the yellow cpu on the tray", "cpu", "cup"),
    ("move the red cup ot the tray", "ot", "to"),
    ("carry the rde cup to the tray", "rde", "red"),
    ("carry the red cup fro the kitchen table to the tray", "fro", "from"),   # "for" leaves no reading
    ("set the table fro four", "fro", "for"),
])
def test_a_typo_is_read_as_the_word_a_swap_or_the_sentence_makes_clear(sentence, typed, meant):
    (reading,) = parse(sentence, scene="kitchen")
    assert reading["note"] == f"read {typed!r} as {meant!r}"


def test_a_swap_of_letters_is_the_likeliest_of_several_near_words():
    assert swapped("teh", "the") and not swapped("teh", "tea") and not swapped("the", "the")
    assert near_words("teh", ["tea", "the", "ten"])[0] == "the"
    assert near_words("ot", ["of", "on", "to"]) == ("to",)   # two letters: a swap only
    assert near_words("xq", ["of", "on"]) == ()


@pytest.mark.parametrize("sentence, message", [
    ("put the blue cup in the sink", "unknown word 'sink'"),          # not "the pink": no noun follows
    ("take the cup to the kitchen sink", "unknown words 'kitchen sink'"),
    ("move the yellow cup to the coffee table", "the scene has no coffee table"),
    ("please follow me", "'follow'"),
    ("give the tray to the visitor", None),                           # read; the scene has nobody (the run refuses)
    ("fill the tray", "'fill' needs what to put there"),
    ("pick up the mauve cup", r"'mauve' \(read as pink\): the scene has no pink cup"),
])
def test_what_the_kitchen_lacks_is_still_named(sentence, message):
    if message is None:
        (reading,) = parse(sentence, scene="kitchen")
        assert reading.get("recipient").name == "the visitor"
        return
    with pytest.raises(SentenceError, match=message):
        parse(sentence, scene="kitchen")


def test_a_colour_the_scene_lacks_is_a_colour_not_an_unknown_word():
    (reading,) = parse("pick up the purple cup", scene="kitchen")
    assert "purple" in to_string(reading)


def test_an_unquoted_yes_or_no_in_a_user_lexicon_is_named(tmp_path):
    extra = tmp_path / "words.yaml"
    extra.write_text("corrections: [no, oops]\n", encoding="utf-8")
    with pytest.raises(SentenceError, match="corrections: False is how YAML reads an unquoted"):
        load_lexicon(extra)


OWNED = """name: owned
room: {x: [-3.0, 3.0], y: [-3.0, 3.0]}
speaker: Anna
furniture:
  - {name: source-table, type: table, model: table/table.urdf, pose: [-1.2, 0.0, 0.0], aliases: [the kitchen table]}
  - {name: destination-table, type: table, model: table/table.urdf, pose: [1.2, 0.0, 0.0], aliases: [the dining table]}
objects:
  - {name: mug-anna, type: cup, model: objects/mug.urdf, color: red, owner: Anna, on: source-table,
     region: [[-0.3, 0.3], [-0.3, 0.3]]}
  - {name: mug-ben, type: cup, model: objects/mug.urdf, color: blue, owner: ben, on: source-table,
     region: [[-0.3, 0.3], [-0.3, 0.3]]}
  - {name: mug-robot, type: cup, model: objects/mug.urdf, color: green, owner: robot, on: source-table,
     region: [[-0.3, 0.3], [-0.3, 0.3]]}
  - {name: tray, type: tray, model: models/serving-tray.urdf, on: source-table, region: [[-0.3, 0.3], [-0.3, 0.3]]}
robot: {model: franka_panda/panda.urdf, start: [-1.2, -1.2, 1.5708]}
"""


@pytest.fixture
def owned(tmp_path):
    path = tmp_path / "owned.yaml"
    path.write_text(OWNED, encoding="utf-8")
    return path


def test_my_is_the_speakers_and_your_the_robots_where_the_scene_says_whose_things_are(owned):
    (mine,) = parse("put my mug on the dining table", scene=owned)
    assert to_string(mine["actee"]) == "(an object (type cup) (name mug-anna))"
    (yours,) = parse("bring your cup to the dining table", scene=owned)
    assert to_string(yours["actee"]) == "(an object (type cup) (name mug-robot))"
    with pytest.raises(SentenceError, match="'my': none of the scene's trays is anna's"):
        parse("fetch my tray", scene=owned)
    with pytest.raises(SentenceError, match="'my': none of the scene's cups is anna's"):
        parse("pick up my blue mug", scene=owned)   # the blue one is Ben's
    (plain,) = parse("put my mug on the dining table", scene="kitchen")   # nobody owns anything: the mug
    assert to_string(plain["actee"]) == "(an object (type cup))"


def test_whose_things_are_without_who_speaks_is_named(owned):
    owned.write_text(OWNED.replace("speaker: Anna\n", ""), encoding="utf-8")
    with pytest.raises(SentenceError, match="not who is speaking"):
        parse("put my mug on the tray", scene=owned)


def test_an_owner_that_is_not_a_name_is_a_located_scene_error(owned):
    from semplan.world.scene import SceneError, load_scene

    owned.write_text(OWNED.replace("owner: ben", "owner: [ben]"), encoding="utf-8")
    with pytest.raises(SceneError, match=r"objects\[1\]\.owner"):
        load_scene(owned)
