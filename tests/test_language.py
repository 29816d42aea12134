"""The English front end: every construction, with its expected semspec."""

import pytest

from semplan.language import parse
from semplan.lisp import to_string

SINGLE = [
    ('set the table',
     '[(:dispositivematerialaction . set) (:actee . table)]'),
    ('set the table for two',
     '[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 2)])]'),
    ('set the table for four using the tray',
     '[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 4)]) (:manner . [(:affectingspatialaction . use) (:actee . tray)])]'),
    ('please set the table for two with the tray.',
     '[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 2)]) (:manner . [(:affectingspatialaction . use) (:actee . tray)])]'),
    ('set the table carefully',
     '[(:dispositivematerialaction . set) (:actee . table) (:manner . gently)]'),
    ('set the table for four using the tray two at a time',
     '[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 4)]) (:extent . [(:quantity . 2)]) (:manner . [(:affectingspatialaction . use) (:actee . tray)])]'),
    ('move the cup to the other table',
     '[(:affectingspatialaction . move) (:actee . (an object (type cup))) (:placement . (a location (on (an object (type table) (name destination-table)))))]'),
    ('move the red cup onto the dining table',
     '[(:affectingspatialaction . move) (:actee . (an object (type cup) (color red))) (:placement . (a location (on (an object (type table) (name destination-table)))))]'),
    ('bring a mug to the table',
     '[(:affectingspatialaction . bring) (:actee . (an object (type cup))) (:placement . (a location (on (an object (type table)))))]'),
    ('carry all the cups to the other table',
     '[(:affectingspatialaction . carry) (:actee . (an object (type cup) (quantity all))) (:placement . (a location (on (an object (type table) (name destination-table)))))]'),
    ('take two cups to the other table',
     '[(:affectingspatialaction . take) (:actee . (an object (type cup) (quantity 2))) (:placement . (a location (on (an object (type table) (name destination-table)))))]'),
    ('transport the blue cup to the dining table',   # the English verb means moving
     '[(:affectingspatialaction . move) (:actee . (an object (type cup) (color blue))) (:placement . (a location (on (an object (type table) (name destination-table)))))]'),
    ('put the cup on the tray',
     '[(:affectingspatialaction . put) (:actee . (an object (type cup))) (:placement . (a location (on (an object (type tray)))))]'),
    ('place the green mug on the tray',
     '[(:affectingspatialaction . place) (:actee . (an object (type cup) (color green))) (:placement . (a location (on (an object (type tray)))))]'),
    ('put the cup into the tray',
     '[(:affectingspatialaction . put) (:actee . (an object (type cup))) (:placement . (a location (on (an object (type tray)))))]'),
    ('put the cup near the tray',
     '[(:affectingspatialaction . put) (:actee . (an object (type cup))) (:placement . (a location (near (an object (type tray)))))]'),
    ('put the cup next to the tray',
     '[(:affectingspatialaction . put) (:actee . (an object (type cup))) (:placement . (a location (near (an object (type tray)))))]'),
    ('put the cup in front of the tray',
     '[(:affectingspatialaction . put) (:actee . (an object (type cup))) (:placement . (a location (infront (an object (type tray)))))]'),
    ('put the cup behind the tray',
     '[(:affectingspatialaction . put) (:actee . (an object (type cup))) (:placement . (a location (behind (an object (type tray)))))]'),
    ('put the cup left of the tray',
     '[(:affectingspatialaction . put) (:actee . (an object (type cup))) (:placement . (a location (leftof (an object (type tray)))))]'),
    ('put the cup right of the tray',
     '[(:affectingspatialaction . put) (:actee . (an object (type cup))) (:placement . (a location (rightof (an object (type tray)))))]'),
    ('bring both cups to the other table',
     '[(:affectingspatialaction . bring) (:actee . (an object (type cup) (quantity 2))) (:placement . (a location (on (an object (type table) (name destination-table)))))]'),
    ('carry four cups to the dining table using the tray',
     '[(:affectingspatialaction . carry) (:actee . (an object (type cup) (quantity 4))) (:placement . (a location (on (an object (type table) (name destination-table))))) (:manner . [(:affectingspatialaction . use) (:actee . tray)])]'),
    ('bring the cups to the other table gently',
     '[(:affectingspatialaction . bring) (:actee . (an object (type cup) (quantity all))) (:placement . (a location (on (an object (type table) (name destination-table))))) (:manner . gently)]'),
    ('pick up the cup',
     '[(:dispositivematerialaction . pick) (:actee . (an object (type cup)))]'),
    ('pick up the yellow cup gently',
     '[(:dispositivematerialaction . pick) (:actee . (an object (type cup) (color yellow))) (:manner . gently)]'),
    ('grasp the mug',
     '[(:dispositivematerialaction . grasp) (:actee . (an object (type cup)))]'),
    ('go to the tray',
     '[(:nonaffectingdirectedmotion . go) (:destination . (a location (near (an object (type tray)))))]'),
    ('go to the other table',
     '[(:nonaffectingdirectedmotion . go) (:destination . (a location (near (an object (type table) (name destination-table)))))]'),
    ('pick up the cup and put it on the tray',
     '[(:conjunction . and) (:first . [(:dispositivematerialaction . pick) (:actee . (an object (type cup)))]) (:then . [(:affectingspatialaction . put) (:actee . (an object (type cup))) (:placement . (a location (on (an object (type tray)))))])]'),
    ('grasp the cup and move it to the other table',
     '[(:conjunction . and) (:first . [(:dispositivematerialaction . grasp) (:actee . (an object (type cup)))]) (:then . [(:affectingspatialaction . move) (:actee . (an object (type cup))) (:placement . (a location (on (an object (type table) (name destination-table)))))])]'),
    ('Put the red cup on the tray.',
     '[(:affectingspatialaction . put) (:actee . (an object (type cup) (color red))) (:placement . (a location (on (an object (type tray)))))]'),
    ('bring 2 cups to the other table',
     '[(:affectingspatialaction . bring) (:actee . (an object (type cup) (quantity 2))) (:placement . (a location (on (an object (type table) (name destination-table)))))]'),
    ('set the table for two using the tray',
     '[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 2)]) (:manner . [(:affectingspatialaction . use) (:actee . tray)])]'),
    ('go near the other table',
     '[(:nonaffectingdirectedmotion . go) (:destination . (a location (near (an object (type table) (name destination-table)))))]'),
    ('take the cup to the source table',
     '[(:affectingspatialaction . take) (:actee . (an object (type cup))) (:placement . (a location (on (an object (type table) (name source-table)))))]'),
    ('put the mugs onto the tray',
     '[(:affectingspatialaction . put) (:actee . (an object (type cup) (quantity all))) (:placement . (a location (on (an object (type tray)))))]'),
]


@pytest.mark.parametrize("sentence, expected", SINGLE)
def test_sentences_give_their_semspec(sentence, expected):
    readings = parse(sentence, scene="kitchen")
    assert [to_string(r) for r in readings] == [expected]


def test_the_issues_example_reading():
    (reading,) = parse("set the table for two using the tray", scene="kitchen")
    assert to_string(reading) == ("[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 2)]) "
                                  "(:manner . [(:affectingspatialaction . use) (:actee . tray)])]")


def test_put_the_cup_on_the_tray_on_the_table_has_every_reading():
    readings = {to_string(r) for r in parse("put the cup on the tray on the table", scene="kitchen")}
    assert readings == {
        # on the tray that is on the table
        "[(:affectingspatialaction . put) (:actee . (an object (type cup))) "
        "(:placement . (a location (on (an object (type tray) (on (an object (type table)))))))]",
        # on the tray, using the table
        "[(:affectingspatialaction . put) (:actee . (an object (type cup))) "
        "(:placement . (a location (on (an object (type tray))))) "
        "(:manner . [(:affectingspatialaction . use) (:actee . table)])]",
        # on the table, carried on the tray
        "[(:affectingspatialaction . put) (:actee . (an object (type cup))) "
        "(:placement . (a location (on (an object (type table))))) "
        "(:manner . [(:affectingspatialaction . use) (:actee . tray)])]",
        # the cup that is on the tray, on the table
        "[(:affectingspatialaction . put) (:actee . (an object (type cup) (on (an object (type tray))))) "
        "(:placement . (a location (on (an object (type table)))))]",
    }


def test_carry_the_cups_to_the_table_with_the_tray_has_two_readings():
    readings = {to_string(r) for r in parse("carry the cups to the table with the tray", scene="kitchen")}
    assert readings == {
        "[(:affectingspatialaction . carry) (:actee . (an object (type cup) (quantity all))) "
        "(:placement . (a location (on (an object (type table) (with (an object (type tray)))))))]",
        "[(:affectingspatialaction . carry) (:actee . (an object (type cup) (quantity all))) "
        "(:placement . (a location (on (an object (type table))))) "
        "(:manner . [(:affectingspatialaction . use) (:actee . tray)])]",
    }


def test_it_is_the_last_object_named():
    (reading,) = parse("grasp the red cup and put it on the tray", scene="kitchen")
    assert to_string(reading["first"]["actee"]) == to_string(reading["then"]["actee"]) == \
        "(an object (type cup) (color red))"


@pytest.mark.parametrize("sentence, words", [
    ("set the tabbek", "unknown word 'tabbek' — did you mean 'table'"),   # two edits: suggested, not guessed
    # ("tabbel", two edits but said as "table", is read as it: tests/test_language_npwords.py)
    ("bring the cup to the kichn table", "unknown word 'kichn'"),   # two edits from "kitchen": not guessed
    ("set the table the", "unexpected 'the' here"),
    ("put the cup", "'put' needs a place"),
    ("set the table for", "ends too early"),
    ("put it on the tray", "refers to nothing named before it"),
    ("", "empty instruction"),
    ("juggle the cups", "unknown word 'juggle'"),
    ("move the cup to the dining", "'dining' is understood only as part of 'dining table'"),
])
def test_bad_sentences_are_errors_with_the_word_or_position(sentence, words):
    from semplan.language import SentenceError

    with pytest.raises(SentenceError) as info:
        parse(sentence, scene="kitchen")
    assert words in info.value.describe()


def test_a_user_lexicon_extends_the_shipped_one(tmp_path):
    from semplan.language import load_lexicon

    extra = tmp_path / "extra.yaml"
    extra.write_text("verbs:\n  fetch: [affectingspatialaction, bring]\nnouns:\n  beaker: cup\n"
                     "colours: [purple]\n")
    (reading,) = parse("fetch the purple beaker to the other table", load_lexicon(extra), scene="kitchen")
    assert to_string(reading).startswith("[(:affectingspatialaction . bring) (:actee . (an object (type cup) "
                                         "(color purple)))")
    bad = tmp_path / "bad.yaml"
    bad.write_text("adjectives: [big]\n")
    from semplan.language import SentenceError
    with pytest.raises(SentenceError, match="unknown section 'adjectives'"):
        load_lexicon(bad)


def test_the_scene_adds_its_names_aliases_and_types(tmp_path):
    scene = tmp_path / "mini.yaml"
    scene.write_text("""
room: {x: [-3, 3], y: [-3, 3]}
furniture:
  - {name: counter, type: table, model: table/table.urdf, pose: [0.0, 1.2, 0.0], aliases: [the worktop]}
  - {name: dining, type: table, model: table/table.urdf, pose: [0.0, -1.4, 0.0]}
objects:
  - {name: bowl-1, type: bowl, model: objects/mug.urdf, on: counter, region: [[-0.3, 0.3], [-0.3, 0.3]]}
robot: {model: franka_panda/panda.urdf, start: [1.5, 0.0, 3.14]}
""")
    (reading,) = parse("bring the bowl to the dining", scene=scene)
    assert to_string(reading) == ("[(:affectingspatialaction . bring) (:actee . (an object (type bowl))) "
                                  "(:placement . (a location (on (an object (type table) (name dining)))))]")
    (reading,) = parse("put bowl-1 near the worktop", scene=scene)
    assert to_string(reading["actee"]) == "(an object (type bowl) (name bowl-1))"
    assert to_string(reading["placement"]) == "(a location (near (an object (type table) (name counter))))"
    from semplan.language import SentenceError
    with pytest.raises(SentenceError, match="unknown word 'dining'"):
        parse("move the cup to the dining table", scene=None)   # the kitchen's aliases come with the kitchen


# -- everyday forms: requests, chaining, more verbs, "take" with no place -----------

EVERYDAY = [
    ("could you please move the cup to the dining table?", "move the cup to the dining table"),
    ("can you bring the cup to the dining table", "bring the cup to the dining table"),
    ("robot, please bring the cup to the dining table!", "bring the cup to the dining table"),
    ("would you put the cup on the tray", "put the cup on the tray"),
    ("fetch the cup to the dining table", "bring the cup to the dining table"),
    ("get the cup to the dining table", "bring the cup to the dining table"),
    ("deliver two cups to the dining table", "bring two cups to the dining table"),
    ("pick the red cup", "pick up the red cup"),
    ("lift the cup", "pick up the cup"),
    ("take the cup", "pick up the cup"),
    ("transport two cups to the other table", "move two cups to the other table"),
    ("move the cup to the dining table, then move the cup to the kitchen table",
     "move the cup to the dining table and move the cup to the kitchen table"),
    ("move the cup to the dining table and then move the cup to the kitchen table",
     "move the cup to the dining table and move the cup to the kitchen table"),
    ("bring the cup to the dining table. After that, pick up the cup",
     "bring the cup to the dining table and pick up the cup"),
    ("pick up the cup. then put it on the dining table", "pick up the cup and put it on the dining table"),
    ("gently move the cup to the dining table", "move the cup to the dining table gently"),
    ("carefully carry two cups to the dining table", "carry two cups to the dining table carefully"),
    ("put the cup on top of the tray", "put the cup on the tray"),
    ("put the cup on the left of the tray", "put the cup to the left of the tray"),
    ("move any cup to the dining table", "move a cup to the dining table"),
    ("look for the blue cup", "find the blue cup"),
    ("locate the cup", "find the cup"),
    ("navigate to the dining table", "go to the dining table"),
]


@pytest.mark.parametrize("sentence, same_as", EVERYDAY)
def test_everyday_forms_read_as_their_plain_sentence(sentence, same_as):
    assert [to_string(r) for r in parse(sentence, scene="kitchen")] == [to_string(r) for r in parse(same_as, scene="kitchen")]


def test_three_commands_in_a_row_and_a_suggestion_never_offers_the_typed_word():
    (reading,) = parse("move the cup to the dining table, then move the cup to the kitchen table, and then "
                       "move the cup to the dining table", scene="kitchen")
    assert to_string(reading).count("(:affectingspatialaction . move)") == 3
    from semplan.language import SentenceError, load_lexicon

    lexicon = load_lexicon()
    lexicon.entries.pop("pick")    # "pick" only inside "pick up": the hint names the phrase, not "pick"
    with pytest.raises(SentenceError) as info:
        parse("pick the cup", lexicon, scene="kitchen")
    assert "'pick' is understood only as part of 'pick up'" in info.value.describe()
    assert "did you mean 'pick'" not in info.value.describe()


@pytest.mark.parametrize("sentence, picks, places", [
    ("could you please move the cup to the dining table?", 1, 1),
    ("transport two cups to the other table", 2, 2),
    ("take the cup", 1, 0),
    ("pick up the red cup on the table", 1, 0),
    ("bring the cup to the dining table. After that, pick up the cup", 2, 1),
])
def test_everyday_forms_run_end_to_end(sentence, picks, places):
    import json

    from typer.testing import CliRunner

    from semplan.cli import app

    result = CliRunner().invoke(app, ["run", sentence, "--json", "--seeds", "1"])
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["success"] and (data["picks"], data["places"]) == (picks, places)


def test_picking_up_resolves_the_object_before_the_plan_runs_and_several_are_refused():
    from typer.testing import CliRunner

    from semplan.cli import app

    result = CliRunner().invoke(app, ["run", "pick up two cups", "--seeds", "1"])
    assert result.exit_code == 2 and "the gripper holds one thing at a time, not two" in result.stderr   # as said


def test_finding_drives_near_the_object_and_perceives_it():
    import json

    from typer.testing import CliRunner

    from semplan.cli import app

    result = CliRunner().invoke(app, ["run", "look for the blue cup", "--json", "--seeds", "1"])
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    names = []

    def walk(node):
        names.append(node["name"])
        for child in node["children"]:
            walk(child)
    walk(data["tasks"])
    assert data["success"] and data["picks"] == 0 and {"go-to", "perceive"} <= set(names)
