"""What the robot carries: a held thing is kept level (the arm's IK must not tip a tray and what
stands on it), and "with X, Y and Z on it" after the goal of a carried thing is what it holds."""

import math

import pytest

from semplan.language import parse
from semplan.lisp.types import Symbol
from semplan.pipeline import choose
from semplan.pipeline.settings import RunSettings
from semplan.pipeline.single import project
from semplan.world import World, load_scene


@pytest.fixture(scope="module")
def kitchen():
    world = World(load_scene("kitchen"), visuals=False)
    yield world
    world.close()


def _tilt(orn) -> float:
    """How far an orientation is from upright (rad): the angle between its up axis and the world's."""
    x, y, _, _ = orn
    return 2 * math.asin(min(1.0, math.hypot(x, y)))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_a_lifted_tray_stays_level_and_what_stands_on_it_stays_on_it(kitchen, seed):
    choice = choose("set the yellow mug down on the tray, then lift the tray up", world=kitchen, seeds=1)
    assert choice.chosen is not None
    result = project(choice.chosen.program, kitchen, RunSettings(seed=seed))
    assert result.success
    tray = kitchen.bodies["tray"]
    assert _tilt(kitchen.pose(tray.id)[1]) < 1e-3
    yellow = next(b for b in kitchen.bodies.values() if b.color == "yellow")
    assert "tray" in kitchen.resting_on(yellow.name)


@pytest.mark.parametrize("said, colours", [
    ("carry the tray over to the kitchen table with the blue, red and yellow mugs on it", ("blue", "red", "yellow")),
    ("take the tray to the dining table with the green and the yellow cup in it", ("green", "yellow")),
])
def test_a_list_with_on_it_after_the_goal_is_what_the_carried_thing_holds(kitchen, said, colours):
    (s, *rest) = parse(said, scene=kitchen.scene)
    assert not rest
    first, then = s.get("first"), s.get("then")
    assert first.get("affectingspatialaction") == Symbol("put")
    assert [dict((p[0].name, p[1]) for p in d.properties)["color"] for d in first.get("actee")] == [Symbol(c) for c in colours]
    assert "tray" in str(first.get("placement")) and "tray" in str(then.get("actee"))


def test_a_list_on_it_with_no_with_before_is_still_a_second_command(kitchen):
    (s, *_) = parse("put the red cup on the tray and the blue cup on it", scene=kitchen.scene)
    assert s.get("then").get("affectingspatialaction") is not None
    assert "blue" in str(s.get("then").get("actee"))


def test_filling_with_a_list_puts_each_of_them_there(kitchen):
    (s, *rest) = parse("stock the tray with the yellow, the blue and the green mug", scene=kitchen.scene)
    assert not rest and s.get("affectingspatialaction") == Symbol("put") and len(s.get("actee")) == 3
    assert "tray" in str(s.get("placement"))
