"""Instructions as people write them (tests/fixtures/instructions.yaml): the semspec each is read as,
the refusal each impossible request gets, and a third of them run end to end, judged by what the
sentence asked (the instruction's own goal), not by the scene's goal."""

import json
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from semplan.cli import app
from semplan.goals.request import RequestError, check_request, request_for
from semplan.language import SentenceError, load_lexicon, parse
from semplan.lisp.printer import to_string
from semplan.pipeline.choice import choose, learn
from semplan.pipeline.single import prepare
from semplan.pipeline.single import run as single_run
from semplan.world import World, load_scene

TABLE = yaml.safe_load((Path(__file__).parent / "fixtures" / "instructions.yaml").read_text(encoding="utf-8"))
INSTRUCTIONS = TABLE["instructions"]
REFUSALS = TABLE["refusals"]
runner = CliRunner()


@pytest.fixture(scope="module")
def kitchen():
    world = World(load_scene("kitchen"))
    yield world
    world.close()


def _not_refused(readings, world):
    out = []
    for r in readings:
        try:
            request_for(r, world)
        except RequestError:
            continue
        out.append(r)
    return out


def test_the_table_covers_at_least_80_instructions_and_a_third_run_end_to_end():
    assert len(INSTRUCTIONS) + len(REFUSALS) >= 80
    assert sum(bool(e.get("run")) for e in INSTRUCTIONS + REFUSALS) * 3 >= len(INSTRUCTIONS + REFUSALS)


@pytest.mark.parametrize("entry", INSTRUCTIONS, ids=[e["say"] for e in INSTRUCTIONS])
def test_each_instruction_reads_as_its_semspec(entry, kitchen):
    readings = parse(entry["say"], scene=kitchen.scene)
    assert len(readings) == entry.get("readings", 1)
    kept = _not_refused(readings, kitchen)
    assert kept and to_string(kept[0]) == entry["semspec"]


@pytest.mark.parametrize("entry", REFUSALS, ids=[e["say"] for e in REFUSALS])
def test_each_impossible_request_is_refused_naming_what_is_missing(entry, kitchen):
    try:
        readings = parse(entry["say"], scene=kitchen.scene)
    except SentenceError as e:
        assert entry["refused"] in e.message
        return
    messages = []
    for r in readings:
        with pytest.raises(RequestError) as info:
            request_for(r, kitchen)
        messages.append(str(info.value))
    assert entry["refused"] in load_lexicon().numbers_as_said(messages[0], entry["say"])   # as the user sees it


RUN = [e for e in INSTRUCTIONS if e.get("run")]


@pytest.mark.parametrize("entry", RUN, ids=[e["say"] for e in RUN])
def test_a_third_run_through_the_cli_and_do_what_they_ask(entry):
    result = runner.invoke(app, ["run", entry["say"], "--json", "--seeds", "2"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    asked = data["instruction_goal"]
    assert asked["total"] >= 1 and asked["satisfied"] == asked["total"] and asked["unmet"] == []


REFUSED_RUN = [e for e in REFUSALS if e.get("run")]


@pytest.mark.parametrize("entry", REFUSED_RUN, ids=[e["say"] for e in REFUSED_RUN])
def test_impossible_requests_exit_2_through_the_cli_before_any_projection(entry):
    result = runner.invoke(app, ["run", entry["say"]])
    assert result.exit_code == 2
    assert entry["refused"] in " ".join(result.stderr.split()) and "Traceback" not in result.output
    assert "seed 0" not in result.stdout   # nothing was run


def test_the_instructions_goal_is_what_it_asked_not_the_scenes_goal():
    result = runner.invoke(app, ["run", "put the red cup on the dining table", "--json"])
    data = json.loads(result.stdout)
    assert data["goal"] == {"satisfied": 1, "total": 4}       # one of the scene's four goal items
    assert data["instruction_goal"] == {"satisfied": 1, "total": 1, "unmet": []}


def test_a_plan_that_succeeds_but_leaves_the_request_unmet_is_reported(tmp_path):
    rules = tmp_path / "lazy.rules"
    rules.write_text(
        "(defrule look-without-looking :score 5 :alternative t\n"
        "  (:- [(:dispositivematerialaction . find) (:actee . ?what)]\n"
        "      [(:fn . (defun drive-only (o) (go-to (a location (near o)))))\n"
        "       (:args (,(one-object (objects-for ?what) ?what)))]))\n"
        "(defrule find-by-looking :score 5 :alternative t\n"
        "  (:- [(:dispositivematerialaction . find) (:actee . ?what)]\n"
        "      [(:fn . (defun look (o) (go-to (a location (near o))) (perceive o)))\n"
        "       (:args (,(one-object (objects-for ?what) ?what)))]))\n", encoding="utf-8")
    result = runner.invoke(app, ["run", "find the red cup", "-r", str(rules), "--explain", "--seeds", "2"])
    assert result.exit_code == 0, result.output
    assert "the program succeeds but leaves undone: the red cup seen" in result.stdout
    assert "does more of what was asked (100% against 0%)" in result.stdout


def test_later_commands_replace_what_earlier_ones_asked_of_the_same_thing(kitchen):
    (first,) = parse("pick up the red cup, then put it on the tray", scene=kitchen.scene)
    request = request_for(first, kitchen)
    assert [c.relation for c in request.conditions] == ["on"]
    (both,) = parse("pick up the red cup and then go to the dining table", scene=kitchen.scene)
    assert [c.relation for c in request_for(both, kitchen).conditions] == ["holds", "robot-near"]


def test_coordinated_and_counted_objects_are_all_asked_for(kitchen):
    (s,) = parse("move both the red mug and the blue mug to the dining table", scene=kitchen.scene)
    (c,) = request_for(s, kitchen).conditions
    assert set(c.candidates) == {"cup-1", "cup-3"} and c.count == 2 and c.target == "destination-table"
    (s,) = parse("put two cups on the tray", scene=kitchen.scene)
    (c,) = request_for(s, kitchen).conditions
    assert len(c.candidates) == 4 and c.count == 2     # any two of the four cups


def test_the_check_counts_only_what_holds_at_the_end(kitchen):
    (s,) = parse("put the red cup on the tray", scene=kitchen.scene)
    request = request_for(s, kitchen)
    before = check_request(request, kitchen, kitchen.reset(0))
    assert (before.satisfied, before.total) == (0, 1) and before.unmet == ("the red cup on the tray",)


def test_a_source_names_where_the_object_is_and_nothing_there_is_refused(kitchen):
    (s,) = parse("bring the cup from the kitchen table to the dining table", scene=kitchen.scene)
    assert "(on (an object (type table) (name source-table)))" in to_string(s.get("actee"))
    assert to_string(s.get("source")) == "(a location (on (an object (type table) (name source-table))))"
    (s,) = parse("take the red cup from the dining table", scene=kitchen.scene)
    with pytest.raises(RequestError, match="no red cup on destination-table"):
        request_for(s, kitchen)


def test_ranking_and_learning_use_the_instructions_goal(kitchen):
    choice = choose("put the cup on the tray on the table", world=kitchen, seeds=2)
    assert choice.chosen.instruction_rate == 1.0
    assert all(c.refused for c in choice.candidates if c.rejected and c.rejected.startswith("refused"))
    scores = learn([choice])
    assert all(isinstance(v, float) for v in scores.values())


def test_sides_are_seen_from_where_the_robot_stood():
    from semplan.world.spatial.locations import on_side

    facing_y = 1.5708   # the kitchen robot's start: its left is -x
    assert on_side("leftof", -0.3, 0.0, facing_y) and not on_side("leftof", 0.3, 0.0, facing_y)
    assert on_side("infront", 0.0, -0.3, facing_y) and on_side("behind", 0.0, 0.3, facing_y)
    assert not on_side("rightof", 0.1, 0.3, facing_y)   # more behind than right of it


def test_a_user_lexicon_adds_sources_people_and_partitives_and_bad_sections_exit_2(tmp_path):
    from semplan.language import load_lexicon

    extra = tmp_path / "extra.yaml"
    extra.write_text("sources: [away from]\npeople: [the guest]\npartitives: [out of]\n", encoding="utf-8")
    (s,) = parse("take two out of the cups away from the kitchen table", load_lexicon(extra), scene="kitchen")
    assert to_string(s.get("source")) == "(a location (on (an object (type table) (name source-table))))"
    (s,) = parse("bring the guest the red cup", load_lexicon(extra), scene="kitchen")
    assert s.get("recipient").name == "the guest"
    for section in ("sources", "people", "partitives"):
        bad = tmp_path / f"bad-{section}.yaml"
        bad.write_text(f"{section}: nope\n", encoding="utf-8")
        with pytest.raises(SentenceError, match=f"{section}: expected a list"):
            load_lexicon(bad)
        result = runner.invoke(app, ["parse", "take the cup", "--lexicon", str(bad)])
        assert result.exit_code == 2 and f"{section}: expected a list" in result.stderr


def test_finding_furniture_is_driving_to_it_and_seeing_it(kitchen):
    (s,) = parse("find the dining table", scene=kitchen.scene)
    near, seen = request_for(s, kitchen).conditions
    assert (near.relation, near.target) == ("robot-near", "destination-table")
    assert (seen.relation, seen.candidates) == ("perceived", ("destination-table",))
    (s,) = parse("find the red cup", scene=kitchen.scene)
    assert [c.relation for c in request_for(s, kitchen).conditions] == ["perceived"]
    result = runner.invoke(app, ["run", "find the dining table", "--json", "--seeds", "2"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["success"] and data["navigations"] == 1 and data["picks"] == 0
    assert data["instruction_goal"] == {"satisfied": 2, "total": 2, "unmet": []}
    # furniture is still not something to pick up or move
    (s,) = parse("pick up the dining table", scene=kitchen.scene)
    with pytest.raises(RequestError, match="furniture"):
        request_for(s, kitchen)


def test_each_step_of_a_chain_is_checked_when_that_step_ends(kitchen):
    said = "go to the kitchen table, find the cup and put it on the dining table"
    (s,) = parse(said, scene=kitchen.scene)
    request = request_for(s, kitchen)
    assert request.shape == (0, (1, 2)) and request.steps == 3
    assert [(c.relation, c.step) for c in request.conditions] == [("robot-near", 0), ("perceived", 1), ("on", 2)]
    result = runner.invoke(app, ["run", said, "--json", "--seeds", "2"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["success"] and data["instruction_goal"] == {"satisfied": 3, "total": 3, "unmet": []}
    x, _ = data["path"][-1]
    assert x > 0.0        # it did end at the dining table: the kitchen table was asked of the first step


def test_a_steps_task_is_found_by_the_chains_shape_and_checked_when_it_closes():
    from semplan.goals.request import Condition, Request
    from semplan.goals.steps import StepEnds
    from semplan.plan.tasks import Kind, Status, TaskTree

    request = Request(tuple(Condition("robot-near", (), 1, "t", f"step {i}", step=i) for i in range(3)), (0, (1, 2)))
    tree, clock = TaskTree(), iter(range(100))
    steps = StepEnds(request, lambda c: next(clock))
    tree.on_close = steps.closed

    def call(name, inner=()):
        node = tree.open(name, ())
        for make in inner:
            make()
        tree.close(node, Status.SUCCEEDED)

    def plan():
        tree.close(tree.open("go-to", (), Kind.PLAN), Status.SUCCEEDED)

    call("in-order", [lambda: call("go-there", [plan]),
                      lambda: call("in-order", [lambda: call("find-object", [plan, lambda: call("helper")]),
                                                lambda: call("perform", [lambda: call("transport", [plan])])])])
    # measured once per step, in the order the steps ended: never for a task inside a step or the chain
    assert steps.met == {0: 0, 1: 1, 2: 2}


def test_what_an_earlier_step_puts_somewhere_is_there_for_the_later_steps(kitchen):
    said = "put the red cup on the dining table, then pick up the cup on the dining table"
    (s,) = parse(said, scene=kitchen.scene)
    assert [c.relation for c in request_for(s, kitchen).conditions] == ["holds"]
    result = runner.invoke(app, ["run", said, "--json", "--seeds", "2"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["success"] and [g["object"] for g in data["grasps"]] == ["cup-1", "cup-1"]   # the red cup, twice
    assert data["instruction_goal"] == {"satisfied": 1, "total": 1, "unmet": []}
    # through what carries it: the cup put on the tray is on the dining table once the tray is
    (s,) = parse("move the red cup to the tray, then move the tray to the dining table, then find the cup "
                 "on the dining table", scene=kitchen.scene)
    assert request_for(s, kitchen).conditions[-1].candidates == ("cup-1",)
    # the table with the tray, once the tray may have gone to the dining table: either table may be meant
    said = "move the tray to the dining table, then go to the table with the tray"
    (s,) = [r for r in parse(said, scene=kitchen.scene) if "(with" in to_string(r)]
    near = request_for(s, kitchen).conditions[-1]
    assert near.relation == "robot-near" and set(near.candidates) == {"source-table", "destination-table"}
    run = single_run(s, world=kitchen, seed=0)
    assert run.success and run.instruction.met and kitchen.robot.pose[0] > 0.0   # at the dining table
    # with no earlier step to put one there, it is still refused
    for alone in ("pick up the cup on the dining table", "put the red cup on the tray, then find the cup "
                  "on the dining table"):
        (s,) = parse(alone, scene=kitchen.scene)
        with pytest.raises(RequestError, match="no cup on destination-table"):
            request_for(s, kitchen)


def test_objects_for_describes_what_only_a_later_moment_may_have_there(kitchen):
    from semplan.lisp import Designator, Failure, Symbol
    from semplan.world.spatial.knowledge import Describing

    def thing(*props):
        return Designator("an", Symbol("object"), tuple((Symbol(k), Symbol(v) if isinstance(v, str) else v)
                                                        for k, v in props))

    describing = Describing(kitchen.scene)
    dining, tray = thing(("name", "destination-table")), thing(("type", "tray"))
    (found,) = describing.objects_for(None, thing(("type", "cup"), ("on", dining)))
    assert to_string(found) == "(an object (type cup) (on (an object (name destination-table))))"
    assert len(describing.objects_for(None, thing(("type", "cup"), ("quantity", 2), ("on", tray)))) == 2
    for missing in (thing(("type", "cup"), ("color", "white"), ("on", tray)),   # no white cup at all
                    thing(("type", "cup"), ("quantity", "all"), ("on", tray)),  # how many is unknown
                    thing(("type", "cup"), ("quantity", 5), ("on", tray))):     # more than there are
        with pytest.raises(Failure):
            describing.objects_for(None, missing)


def test_a_place_near_an_object_an_earlier_step_moved_is_beside_it_where_it_stands_now(kitchen):
    said = "put the red cup on the dining table, then put the blue cup next to the red cup"
    result = runner.invoke(app, ["run", said, "--json", "--seeds", "2"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["success"] and data["instruction_goal"] == {"satisfied": 2, "total": 2, "unmet": []}
    # "near the red cup on the dining table": the cup is described, to be found there when it is
    (s,) = [r for r in parse("put the red cup on the dining table, then put the blue cup near the red cup on "
                             "the dining table", scene=kitchen.scene)
            if "(near (an object (type cup) (color red) (on" in to_string(r)]
    program = prepare(s, kitchen.scene).program_text
    assert "(a location (near (an object (type cup) (color red) (on (an object (type table) " \
           "(name destination-table))))))" in program
    run = single_run(s, world=kitchen, seed=0)
    assert run.success and run.instruction.met


def test_finding_several_things_looks_at_each():
    result = runner.invoke(app, ["run", "find all the cups", "--json", "--seeds", "2"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["success"] and data["picks"] == 0
    assert data["instruction_goal"] == {"satisfied": 4, "total": 4, "unmet": []}
