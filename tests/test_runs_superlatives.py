"""Superlatives and orders resolved in the world when the robot looks: ``(nearest X)``, ``(farthest X)``,
``(side edge)``, ``(side middle)`` and ``(rank N)`` order the things a designator describes, as seen
from where the robot started; the run picks the first of them."""

import math

import pytest

from semplan.lisp.printer import to_string
from semplan.pipeline import choose
from semplan.pipeline.settings import RunSettings
from semplan.pipeline.single import project
from semplan.semspec.reading import read_semspec
from semplan.world import World, load_scene
from semplan.world.simulation.carrying import Carrying
from semplan.world.spatial.regions import top_of
from semplan.world.spatial.resolution import Resolution


@pytest.fixture(scope="module")
def kitchen():
    world = World(load_scene("kitchen"), visuals=False)
    yield world
    world.close()


def _cups(world):
    return [b for b in world.bodies.values() if b.type == "cup"]


def _gap(world, body, target) -> float:
    (x, y, _), _ = world.pose(body.id)
    lo, hi = world.aabb(target.id)
    return math.hypot(max(lo[0] - x, 0.0, x - hi[0]), max(lo[1] - y, 0.0, y - hi[1]))


def _left(world, body) -> float:   # to the robot's left, seen from where it started
    x0, y0, yaw = world.scene.robot.start
    (x, y, _), _ = world.pose(body.id)
    return -math.sin(yaw) * (x - x0) + math.cos(yaw) * (y - y0)


def read(text):
    """A designator written in the plan language."""
    return read_semspec(f"[(:actee . {text})]").get("actee")


def _order(world, seed, text):
    state = world.reset(seed)
    desig = read(text)
    return [b.name for b in Resolution(world, state, Carrying(world, state)).matching(desig)]


@pytest.mark.parametrize("seed", [0, 3, 7])
def test_nearest_and_farthest_order_by_the_gap_to_what_they_name(kitchen, seed):
    order = _order(kitchen, seed, "(an object (type cup) (nearest (an object (type tray))))")
    tray = kitchen.bodies["tray"]
    assert order == [b.name for b in sorted(_cups(kitchen), key=lambda b: _gap(kitchen, b, tray))]
    far = _order(kitchen, seed, "(an object (type cup) (farthest (an object (type tray))))")
    assert far == order[::-1]


@pytest.mark.parametrize("seed", [1, 4])
def test_a_rank_from_a_side_is_the_nth_seen_from_the_robots_start(kitchen, seed):
    order = _order(kitchen, seed, "(an object (type cup) (side right) (rank 2))")
    by_right = [b.name for b in sorted(_cups(kitchen), key=lambda b: _left(kitchen, b))]
    assert order[0] == by_right[1]


def test_the_cup_closest_to_the_edge_is_nearest_an_edge_of_its_table(kitchen):
    order = _order(kitchen, 5, "(an object (type cup) (side edge))")
    table = kitchen.bodies["source-table"]
    top = top_of(kitchen, table)

    def to_edge(b):
        u, v = top.local(*kitchen.pose(b.id)[0][:2])
        return min(top.half_u - abs(u), top.half_v - abs(v))

    assert order[0] == min(_cups(kitchen), key=to_edge).name


def test_a_rank_past_the_things_there_are_is_a_failure_that_says_so(kitchen):
    with pytest.raises(Exception) as caught:
        _order(kitchen, 0, "(an object (type cup) (side left) (rank 6))")
    assert "designator-error" in str(caught.value) and "only 4 things" in getattr(caught.value, "message", "")


def test_the_new_properties_print_and_read_back():
    for text in ("(an object (type cup) (nearest (an object (type tray))))", "(an object (type cup) (side left) (rank 2))",
                 "(an object (type cup) (farthest (an object (type tray))))", "(an object (type cup) (side edge))"):
        assert to_string(read(text)) == text


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_picking_the_cup_nearest_the_tray_picks_that_cup(kitchen, seed):
    choice = choose("grab whichever cup is closest to the tray", world=kitchen, seeds=1)
    assert choice.chosen is not None
    kitchen.reset(seed)
    tray = kitchen.bodies["tray"]
    nearest = min(_cups(kitchen), key=lambda b: _gap(kitchen, b, tray)).name
    result = project(choice.chosen.program, kitchen, RunSettings(seed=seed))
    assert result.success and result.metrics.grasps[0][0] == nearest


def test_the_middle_one_is_the_middle_of_them_from_left_to_right(kitchen):
    order = _order(kitchen, 2, "(an object (type cup) (other-than (an object (color red))) (side middle))")
    three = sorted((b for b in _cups(kitchen) if b.color != "red"), key=lambda b: _left(kitchen, b))
    assert order[0] == three[1].name


def test_sides_are_seen_from_the_start_wherever_the_robot_stands_when_it_looks(kitchen):
    text = "(an object (type cup) (side left) (rank 2))"
    state = kitchen.reset(6)
    before = [b.name for b in Resolution(kitchen, state, Carrying(kitchen, state)).matching(read(text))]
    x, y, yaw = kitchen.scene.robot.start
    kitchen.robot.teleport((x + 1.5, y - 1.0, yaw + math.pi))   # turned round, elsewhere
    after = [b.name for b in Resolution(kitchen, state, Carrying(kitchen, state)).matching(read(text))]
    assert after == before
