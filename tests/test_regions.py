"""Parts of places as location regions: a furniture's top measured in its own frame (any yaw), the
regions its parts mean (seen from where the robot starts where that matters), placing within a part,
standing by one, the instruction's goal checking the part, and the reader's refusal where a part
makes no sense."""

import dataclasses
import json
import math

import pytest
from typer.testing import CliRunner

from semplan.cli import app
from semplan.goals.request import condition_met, request_for
from semplan.language import SentenceError, parse
from semplan.lisp import Designator, Symbol
from semplan.world import World, load_scene
from semplan.world.simulation.projection import Projection
from semplan.world.simulation.world import yaw_quat
from semplan.world.spatial.costmap import BaseCosts, base_generator
from semplan.world.spatial.locations import placement_generator
from semplan.world.spatial.parts import PARTS
from semplan.world.spatial.regions import Box2, Top, inside, regions, stands_by

runner = CliRunner()
YAW = 0.7   # the dining table turned: its own frame is not the world's


def _table(name="destination-table"):
    return Designator("an", Symbol("object"), ((Symbol("type"), Symbol("table")), (Symbol("name"), Symbol(name))))


def _location(relation, part, name="destination-table"):
    return Designator("a", Symbol("location"), ((Symbol(relation), _table(name)), (Symbol("part"), Symbol(part))))


@pytest.fixture(scope="module")
def turned():
    scene = load_scene("kitchen")
    furniture = [dataclasses.replace(f, yaw=YAW) if f.name == "destination-table" else f for f in scene.furniture]
    world = World(dataclasses.replace(scene, furniture=furniture), visuals=False)
    yield world
    world.close()


@pytest.fixture(scope="module")
def kitchen():
    world = World(load_scene("kitchen"), visuals=False)
    yield world
    world.close()


def _same_axis(a, b):
    return abs(math.remainder(a - b, math.pi)) < 0.01


def test_a_turned_tables_top_is_measured_in_its_own_frame(turned):
    top = turned.tops["destination-table"]
    assert _same_axis(top.yaw, YAW)
    assert abs(top.half_u - 0.75) < 0.003 and abs(top.half_v - 0.5) < 0.003   # table.urdf: 1.5 x 1.0 m
    assert math.dist((top.x, top.y), (1.6, 0.0)) < 0.003


@pytest.mark.parametrize("part", PARTS)
def test_places_sampled_for_a_part_of_a_turned_table_stay_inside_that_part(turned, part):
    projection = Projection(turned, seed=3)
    res = projection.resolution
    cup = turned.bodies["cup-1"]
    top = turned.tops["destination-table"]
    boxes = regions(top, part, turned.scene.robot.start)
    samples = []
    for sample in placement_generator(res, _location("on", part), cup):
        samples.append(sample)
        if len(samples) == 12:
            break
    assert len(samples) == 12
    for x, y, z, _ in samples:
        assert inside(top, boxes, x, y, eps=1e-6)
        assert abs(z - top.z) < 0.01
    # and they are spread over the part, not one spot (an end: both ends are used)
    if part == "end":
        assert {top.local(x, y)[0] > 0 for x, y, _, _ in samples} == {True, False}


def test_the_whole_top_is_never_a_part_a_sample_can_leave(turned):
    """A sample off the part's boxes (the middle of a turned table, drawn in the world's frame) would
    show up here: the middle's box is small and turned."""
    top = turned.tops["destination-table"]
    (box,) = regions(top, "middle", turned.scene.robot.start)
    corner_u, corner_v = box.u1 + 0.05, box.v1 + 0.05
    assert not inside(top, (box,), *top.world(corner_u, corner_v), eps=0.0)
    assert inside(top, (box,), *top.world(box.u1 - 0.01, box.v1 - 0.01), eps=0.0)


def test_left_right_near_and_far_are_seen_from_where_the_robot_starts():
    top = Top(0.0, 0.0, 0.0, 0.75, 0.5, 0.6)
    in_front = (0.0, -3.0, math.pi / 2)           # looking at the long side, along +y
    (left,) = regions(top, "left", in_front)
    (right,) = regions(top, "right", in_front)
    assert left == Box2(-0.75, -0.5, -0.45, 0.5) and right == Box2(0.45, -0.5, 0.75, 0.5)
    assert regions(top, "near-side", in_front) == (Box2(-0.75, -0.5, 0.75, -0.25),)
    assert regions(top, "far-side", in_front) == (Box2(-0.75, 0.25, 0.75, 0.5),)
    at_an_end = (-3.0, 0.0, 0.0)                  # looking along the table, along +x
    assert regions(top, "near-end", at_an_end) == (Box2(-0.75, -0.5, -0.45, 0.5),)
    assert regions(top, "left", at_an_end) == (Box2(-0.75, 0.25, 0.75, 0.5),)    # +y: on the robot's left
    # the robot's own yaw does not matter, where it stands does (it looks at the table)
    assert regions(top, "left", (-3.0, 0.0, 2.0)) == regions(top, "left", at_an_end)
    turned = Top(0.0, 0.0, math.pi / 2, 0.75, 0.5, 0.6)   # long axis along world y
    (left,) = regions(turned, "left", in_front)           # looking along it: its left long side
    assert left == Box2(-0.75, 0.25, 0.75, 0.5) and turned.world(*left.centre)[0] < 0


def test_a_base_stands_by_a_part_when_the_nearest_point_of_the_top_is_in_it():
    top = Top(0.0, 0.0, 0.0, 0.75, 0.5, 0.6)
    viewer = (0.0, -3.0, math.pi / 2)
    end, middle = regions(top, "end", viewer), regions(top, "middle", viewer)
    assert stands_by(top, end, -1.1, 0.0) and stands_by(top, end, 0.6, -0.9)
    assert not stands_by(top, end, 0.0, -0.9)
    assert stands_by(top, middle, 0.0, -0.9) and not stands_by(top, middle, 0.6, -0.9)


@pytest.mark.parametrize("part, turn", [("end", True), ("left", True), ("far-side", True), ("corner", True),
                                        ("middle", False), ("end", False), ("right", False)])
def test_go_to_a_part_of_a_table_stands_the_base_by_it(turned, kitchen, part, turn):
    world = turned if turn else kitchen
    projection = Projection(world, seed=1)
    top = world.tops["destination-table"]
    boxes = regions(top, part, world.scene.robot.start)
    poses = []
    for pose in base_generator(projection.resolution, _location("near", part), BaseCosts()):
        poses.append(pose)
        if len(poses) == 5:
            break
    assert poses
    for x, y, _, _ in poses:
        assert stands_by(top, boxes, x, y)
        assert not inside(top, (top.whole,), x, y, eps=0.0)   # beside the table, never over it


def test_the_goal_of_a_part_holds_only_in_that_part(kitchen):
    (semspec,) = parse("put the red cup on the end of the dining table", scene=kitchen.scene)
    request = request_for(semspec, kitchen)
    (condition,) = request.conditions
    assert (condition.relation, condition.target, condition.part) == ("on", "destination-table", "end")
    assert condition.to_json()["part"] == "end"
    state = kitchen.reset(0)
    red = next(b for b in kitchen.bodies.values() if b.color == "red")
    top = kitchen.tops["destination-table"]

    def put_at(u, v):
        x, y = top.world(u, v)
        kitchen.set_pose(red.id, (x, y, top.z + kitchen.rest_offset[red.name]), yaw_quat(0.0))
        return condition_met(condition, kitchen, state, (), ())

    assert put_at(0.0, 0.0) == 0      # on the table, in its middle: not at an end
    assert put_at(0.6, 0.1) == 1
    assert put_at(-0.6, -0.2) == 1    # either end
    kitchen.reset(0)


def test_a_chain_without_parts_asks_what_it_asked_before(kitchen):
    (semspec,) = parse("put the red cup on the dining table", scene=kitchen.scene)
    (condition,) = request_for(semspec, kitchen).conditions
    assert condition.part is None and "part" not in condition.to_json()


def test_put_the_red_cup_on_the_end_of_the_dining_table_runs_and_ends_there():
    result = runner.invoke(app, ["run", "put the red cup on the end of the dining table", "--json", "--seeds", "2"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["success"] is True
    assert data["instruction_goal"] == {"satisfied": 1, "total": 1, "unmet": []}
    (asked,) = data["choice"]["candidates"][0]["request"]
    assert asked["part"] == "end" and asked["phrase"] == "the red cup on an end of destination-table"


def test_run_explain_says_the_part_asked_for():
    result = runner.invoke(app, ["run", "move to the left of the dining table", "--explain"])
    assert result.exit_code == 0, result.output
    assert "asks: the robot by the left side of destination-table" in result.stdout
    assert "asked 1/1" in result.stdout


@pytest.mark.parametrize("sentence, word", [("put the red cup on the end of the cup", "the end of"),
                                            ("go to the middle of the tray", "the middle of")])
def test_a_part_of_what_is_not_furniture_is_refused_naming_the_word(sentence, word):
    result = runner.invoke(app, ["run", sentence])
    assert result.exit_code == 2
    assert f"'{word}'" in result.stderr and "is not furniture" in result.stderr
    assert "Traceback" not in result.output


def test_a_part_is_read_as_a_location_with_a_part(kitchen):
    (put,) = parse("put the green cup in the middle of the other table", scene=kitchen.scene)
    placement = put.get("placement")
    assert placement.properties[1] == (Symbol("part"), Symbol("middle"))
    (go,) = parse("go to the end of the kitchen table", scene=kitchen.scene)
    assert go.get("destination").properties == ((Symbol("near"), _table("source-table")),
                                                (Symbol("part"), Symbol("end")))
    with pytest.raises(SentenceError, match="is not furniture"):
        parse("put the red cup on the end of the cup", scene=kitchen.scene)
