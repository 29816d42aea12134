"""The paper's rule examples (sections 3.1, 3.4, 4.1), interpreted and executed."""

from pathlib import Path

import pytest

from fakerobot import FakeRobot
from semplan.lisp import to_string
from semplan.plan import PlanContext, evaluate, plan_language
from semplan.plan.robot import Robot
from semplan.rules import execute, interpret, listing_forms, load_rules, print_listing, rules_from_text
from semplan.semspec import read_semspec, read_semspec_file

ROOT = Path(__file__).parent.parent
FIXTURES = Path(__file__).parent / "fixtures"


@pytest.fixture(scope="module")
def arithmetic():
    return load_rules([ROOT / "examples" / "arithmetic.rules"])


@pytest.fixture(scope="module")
def transport():
    return load_rules([FIXTURES / "transport.rules", FIXTURES / "tableset.lisp"])


def test_op_defaults_to_plus(arithmetic):
    result = interpret(read_semspec_file(ROOT / "examples" / "add.semspec"), arithmetic)
    assert to_string(result.program["fn"]) == "(defun op (a b &key (f +)) (f a b))"
    assert execute(result.program, arithmetic).value == 7


def test_div_rewrites_op_with_the_manner(arithmetic):
    result = interpret(read_semspec_file(ROOT / "examples" / "divide.semspec"), arithmetic)
    assert [s.rule for s in result.steps] == ["arithmetic.rules:5", "arithmetic.rules:11", "arithmetic.rules:24"]
    assert result.program["fn"].name.name == "div"
    assert "(op a b :f /)" in to_string(result.program["fn"])
    assert execute(result.program, arithmetic).value == 3


def test_div_handles_the_zero_divisor(arithmetic):
    result = interpret(read_semspec_file(ROOT / "examples" / "divide-by-zero.semspec"), arithmetic)
    run = execute(result.program, arithmetic)
    assert run.failure is None and run.output == '"Zero divisor!"\n'
    assert [n.kind for n in run.tasks.root.walk()].count("handler") == 1


TRAY = ("[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . {n})]) "
        "(:manner . [(:dispositivematerialaction . use) (:actee . tray)])]")
NO_TRAY = "[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . {n})])]"


def test_set_the_table_using_the_tray_builds_the_tray_program(transport):
    result = interpret(read_semspec(TRAY.format(n=2)), transport)
    rules = [s.rule for s in result.steps]
    assert rules == ["transport.rules:6", "transport.rules:65", "transport.rules:15",
                     "transport.rules:25", "transport.rules:119"]
    assert [s.path for s in result.steps][1] == ("manner",)
    assert to_string(result.program["fn"]) == "(defun perform (objects places) (transport* objects places))"
    forms = listing_forms(result.program)
    assert [to_string(f[1]) for f in forms[:-1]] == ["transport", "use-tray", "place-objects", "find-pick",
                                                     "transport*", "perform"]
    fn = to_string(forms[-3])
    assert fn.startswith("(defun transport* (obj loc) (use-tray :actee obj :placement loc :action (lambda (ob lc)")
    assert ":precede find-pick :follow place-objects" in fn
    assert to_string(result.program["args"][0]) == "((an object (type cup) (name cup-1)) " \
                                                    "(an object (type cup) (name cup-2)))"


def test_parser_style_manner_key_matches_through_the_ontology(transport):
    """:affectingspatialaction is a GUM sub-concept of the rule's :dispositivematerialaction."""
    text = TRAY.format(n=2).replace("(:manner . [(:dispositivematerialaction", "(:manner . [(:affectingspatialaction")
    result = interpret(read_semspec(text), transport)
    assert [s.rule for s in result.steps][1] == "transport.rules:65"


def test_tray_program_runs_two_trips_with_container_full_handled(transport):
    robot = FakeRobot(tray_capacity=3)
    assert isinstance(robot, Robot)
    result = interpret(read_semspec(TRAY.format(n=4)), transport)
    run = execute(result.program, transport, robot=robot)
    assert run.failure is None, run.failure
    assert robot.trips == [3, 1]
    assert robot.delivered == {f"cup-{i}": f"(a location (name cup-goal-{i}))" for i in range(1, 5)}
    handled = [n.args[0].name for n in run.tasks.root.walk() if n.kind == "handler"]
    assert handled == ["desig-not-resolved", "container-full"]


def test_tray_with_room_for_all_makes_one_trip(transport):
    robot = FakeRobot(tray_capacity=4)
    run = execute(interpret(read_semspec(TRAY.format(n=4)), transport).program, transport, robot=robot)
    assert run.failure is None and robot.trips == [4]


def test_default_manner_picks_and_places_each_object(transport):
    result = interpret(read_semspec(NO_TRAY.format(n=3)), transport)
    assert "(for-all :actee obj :placement loc" in print_listing(result.program, width=1000)
    robot = FakeRobot()
    run = execute(result.program, transport, robot=robot)
    assert run.failure is None
    assert [a for a, *_ in robot.log].count("pick") == 3 and [a for a, *_ in robot.log].count("place") == 3
    assert len(robot.delivered) == 3


def test_without_a_world_the_plans_fail_with_no_world(transport):
    run = execute(interpret(read_semspec(NO_TRAY.format(n=1)), transport).program, transport)
    assert run.failure.type.name == "no-world"


def test_gently_rebinds_grasp_strength(transport):
    rules = load_rules([FIXTURES / "grasp.rules", FIXTURES / "transport.rules", FIXTURES / "tableset.lisp"])
    plain = interpret(read_semspec("[(:dispositivematerialaction . grasp) (:actee . cup)]"), rules)
    gentle = interpret(read_semspec("[(:dispositivematerialaction . grasp) (:manner . gently) (:actee . cup)]"), rules)
    assert to_string(gentle.steps[-2].after["dispositivematerialaction"]).startswith(
        "(defun grasp* (o) (let ((*grasp-strength*")
    assert to_string(execute(plain.program, rules).value) == "(grasped cup 40)"
    assert to_string(execute(gentle.program, rules).value) == "(grasped cup 10.0)"


def test_section_3_1_sketch_top_level_versus_manner_scope():
    rules = rules_from_text("""
    ((:-
      [(:action . use) (:actee . tray)]
      [(:fn . (defun use (o) (list 'used o)))
       (:args . (an object (type tray)))]))
    ((:-
      [(:action . use) (:actee . tray)]
      [(:precede . (defun find () (perceive (an object (type tray)))))])
      (:@ :thing* :manner))
    (:- [(:action . carry) (:manner . [(:precede . ?p)])] [(:fn . ?p) (:args . nil)])
    """)
    top = interpret(read_semspec("[(:action . use) (:actee . tray)]"), rules)
    assert to_string(execute(top.program, rules).value) == "(used (an object (type tray)))"
    inner = interpret(read_semspec("[(:action . carry) (:manner . [(:action . use) (:actee . tray)])]"), rules)
    assert to_string(inner.program["fn"]) == "(defun find () (perceive (an object (type tray))))"
    assert inner.steps[0].path == ("manner",)


def test_the_listing_is_the_same_program(transport):
    program = interpret(read_semspec(TRAY.format(n=4)), transport).program
    direct, listed = FakeRobot(3), FakeRobot(3)
    execute(program, transport, robot=direct)
    text = print_listing(program, transport.knowledge)
    run = evaluate(text, "<listing>", PlanContext(plan_language(), robot=listed))
    assert run.failure is None, run.failure
    assert listed.log == direct.log and listed.trips == [3, 1]
