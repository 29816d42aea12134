"""People, speech and questions in a home below the CLI: the reader's semspecs and refusals,
the basic plans say, hand-over and perceive-all and their failures, the knowledge the rules ask, the
words an answer is said in, and a wrong answer judged wrong."""

import pytest

from semplan.goals.request import RequestError, check_request, request_for
from semplan.language import parse
from semplan.language.lexicon import SentenceError
from semplan.lisp.errors import Failure
from semplan.lisp.printer import to_string
from semplan.lisp.reader import read_all
from semplan.lisp.types import Designator, Symbol
from semplan.pipeline.projecting import project_forms, project_program
from semplan.pipeline.settings import RunSettings
from semplan.world import World, load_scene
from semplan.world.spatial import words
from semplan.world.spatial.knowledge import SceneKnowledge


@pytest.fixture(scope="module")
def apartment():
    w = World(load_scene("apartment"), visuals=False)
    yield w
    w.close()


def read(sentence, scene="apartment"):
    return [to_string(s) for s in parse(sentence, scene=scene)]


@pytest.mark.parametrize("sentence, semspec", [
    ("say good night to Bob", '[(:saying . say) (:addressee . (a person (name bob))) (:verbiage . "good night")]'),
    ("tell anna hello", '[(:saying . say) (:addressee . (a person (name anna))) (:verbiage . "hello")]'),
    ("greet me", "[(:saying . greet) (:addressee . (a person (name me)))]"),
    ("find a person in the bedroom", "[(:dispositivematerialaction . find) (:actee . (a person (in (a room (name bedroom)))))]"),
    ("go to the hallway", "[(:nonaffectingdirectedmotion . go) (:destination . (a location (in (a room (name corridor)))))]"),
    ("what is in the kitchen", "[(:saying . say) (:addressee . (a person (name me))) (:verbiage . [(:query . what) "
                               "(:actee . (an object (in (a room (name kitchen))) (quantity all)))])]"),
])
def test_the_reader_gives_the_home_its_semspecs(sentence, semspec):
    assert read(sentence) == [semspec]


def test_him_and_her_are_the_person_named_last_and_her_before_a_noun_is_a_determiner():
    (chain,) = read("find bob and give him the red cup")
    assert "(:recipient . bob)" in chain
    (put,) = read("put her cup on the tray")
    assert "(:actee . (an object (type cup)))" in put


@pytest.mark.parametrize("sentence, words_", [
    ("say", "say what to say"),
    ("how many cups", "say where to look"),
    ("tell her hello", "'her' refers to nobody named before it"),
    ("look for someone on the tray", "finds or goes to a person|looked for in a room"),
])
def test_the_reader_refuses_what_it_cannot_mean(sentence, words_):
    with pytest.raises(SentenceError, match=words_):
        parse(sentence, scene="apartment")


def test_the_kitchen_has_no_people_to_name_and_tables_are_still_set_for_people():
    with pytest.raises(SentenceError, match="unknown word 'anna'"):
        parse("find anna", scene="kitchen")
    for scene in ("kitchen", "apartment"):
        assert read("set the table for two people", scene) == [
            "[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 2)])]"]


def test_knowledge_names_people_and_the_rooms_to_search(apartment):
    k = SceneKnowledge(apartment.scene)
    assert to_string(k.person_for(None, Symbol("me"))) == "(a person (name anna))"
    rooms = [to_string(r.get("name")) for r in k.other_rooms(None, Symbol("bob"))]
    assert rooms[0] in ("living-room", "corridor") and "bedroom" not in rooms and len(rooms) == 4
    with pytest.raises(Failure) as unknown:
        k.person_for(None, Symbol("carl"))
    assert "no person 'carl' (people: anna, bob)" in unknown.value.message
    with pytest.raises(Failure) as nobody:
        SceneKnowledge(load_scene("kitchen")).person_for(None, Symbol("me"))
    assert "no speaker" in nobody.value.message


def test_answers_are_said_in_the_scene_words(apartment):
    scene = apartment.scene
    cup = Designator("an", Symbol("object"), ((Symbol("type"), Symbol("cup")),
                                               (Symbol("on"), Symbol("kitchen-table"))))
    assert words.count_words(scene, 4, cup) == "4 cups on the kitchen table"
    assert words.count_words(scene, 1, cup) == "1 cup on the kitchen table"
    assert words.count_words(scene, 0, cup) == "no cups on the kitchen table"
    seen = [Designator("an", Symbol("object"), ((Symbol("type"), Symbol(t)), (Symbol("color"), Symbol(c)),
                                                (Symbol("name"), Symbol(n))))
            for t, c, n in (("bowl", "white", "bowl-1"), ("mug", "white", "mug-1"))]
    assert words.list_words(scene, seen) == "the white mug and the white bowl"   # in the scene's order
    assert words.list_words(scene, []) == "nothing"


def _run(world, program, seed=0):
    return project_program(program, world, seed=seed)


def test_hand_over_needs_the_object_in_the_gripper_and_the_person_in_view(apartment):
    run = _run(apartment, "(hand-over (an object (name cup-1)) (a person (name anna)))")
    assert run.failure.type.name == "manipulation-failure" and "not holding" in run.failure.message
    far = ("(go-to (a location (near (an object (name cup-1))))) (pick (an object (name cup-1)))"
           "(hand-over (an object (name cup-1)) (a person (name anna)))")
    run = _run(apartment, far)
    assert run.failure.type.name == "person-not-found" and "not in view" in run.failure.message   # from the kitchen
    assert run.metrics.handovers == []


def test_say_takes_a_string_and_is_heard_only_near(apartment):
    assert _run(apartment, "(say 42)").failure.type.name == "type-error"
    run = _run(apartment, '(say "hello")')   # the robot starts in the corridor, nobody near
    assert run.success and run.metrics.speech == [("hello", ())]


def test_a_person_not_where_expected_is_not_found_there(apartment):
    # seed 0: Bob is in the dining room, not in the bedroom where the scene expects him
    run = _run(apartment, "(go-to (a location (near (a person (name bob)))))", seed=0)
    assert run.failure.type.name == "person-not-found" and run.metrics.navigations == 1
    assert apartment.room_of(*apartment.robot.pose[:2]) == "bedroom"


def test_a_wrong_answer_does_not_meet_the_question(apartment):
    (semspec,) = parse("how many cups are on the kitchen table", scene="apartment")
    request = request_for(semspec, apartment)
    wrong = ('(go-to (a location (near (a person (name anna)))))'
             '(say "I see 3 cups on the kitchen table.")')
    run, projection = project_forms(read_all(wrong), apartment, RunSettings(seed=0), request=request)
    assert run.success and not run.instruction.met
    check = check_request(request, apartment, projection.state, said=[("I see 4 cups on the kitchen table.",
                                                                        ("anna",))])
    assert check.met


def test_requests_the_scene_cannot_give_are_refused(apartment):
    (count,) = parse("how many sofas are on the kitchen table", scene="apartment")
    with pytest.raises(RequestError, match="no sofas to count"):
        request_for(count, apartment)
