"""Commands that read right and must also run as asked: more on a tray than it holds is refused before
the run, a tray whose first cups leave no room is made room on, a chain whose next part needs the
gripper puts down what the first left in it, and a place described by how many things stand on it."""

import json

import pytest
from typer.testing import CliRunner

from semplan.cli import app
from semplan.goals.request import RequestError, request_for
from semplan.language import parse
from semplan.world import World, load_scene
from semplan.world.scene import SceneError, parse_scene

runner = CliRunner()

# "set the table for four using the tray" (the paper's natural plan) as main projected it before the
# tray's recovery existed: distance, tray loads, picks, places and the first places' poses. The
# recovery acts only in the default manner's failure path, so these runs stay exactly as they were
# (but for the tenths of a millimetre a held tray kept level, not tipped by the arm's IK, moved them).
NATURAL = {
    0: (15.134, [2, 2], 12, 12, ["(a location (pose (-1.989 -0.016 0.628)))",
                                  "(a location (pose (-2.026 -0.003 0.639)))",
                                  "(a location (pose (-1.897 -0.023 0.639)))"]),
    1: (13.8214, [2, 2], 12, 12, None),
    2: (23.558, [2, 2], 12, 12, None),
}


@pytest.fixture(scope="module")
def kitchen():
    world = World(load_scene("kitchen"))
    yield world


def _run(*args: str) -> dict:
    result = runner.invoke(app, ["run", *args, "--json"])
    assert result.exit_code in (0, 1), result.output
    return json.loads(result.stdout)


def _places(node: dict) -> list[str]:
    own = [node["result"]] if node["name"] == "place" and node["status"] == "succeeded" else []
    return own + [p for c in node.get("children", []) for p in _places(c)]


@pytest.mark.parametrize("seed", sorted(NATURAL))
def test_the_natural_tray_runs_are_those_they_were(seed):
    data = _run("-f", "examples/set-table-for-four-tray.semspec", "--seed", str(seed))
    distance, loads, picks, places, first = NATURAL[seed]
    assert (data["distance"], data["tray_loads"], data["picks"], data["places"]) == (distance, loads, picks, places)
    if first is not None:
        assert _places(data["tasks"])[:3] == first


@pytest.mark.parametrize("said", ["put every cup onto the tray", "put 4 mugs onto the tray",
                                  "place the red, green, blue and yellow cups on the tray"])
def test_more_than_a_tray_holds_is_refused_naming_how_many_fit(kitchen, said):
    (s,) = [r for r in parse(said, scene=kitchen.scene)][:1]
    with pytest.raises(RequestError, match="the tray holds at most 3 cups at once, not 4"):
        request_for(s, kitchen)


def test_what_a_tray_holds_is_not_refused(kitchen):
    for said in ("put two cups onto the tray", "place 3 mugs on the tray", "put the blue cup on the tray"):
        (s, *_) = parse(said, scene=kitchen.scene)
        assert request_for(s, kitchen) is not None


SCENE = """
name: tiny
room: {x: [-3, 3], y: [-3, 3]}
furniture:
  - {name: t, type: table, model: table/table.urdf, pose: [0, 0, 0]}
objects:
  - {name: tray, type: tray, model: models/serving-tray.urdf, on: t, region: [[0, 0], [0, 0]], HOLDS}
robot: {model: franka_panda/panda.urdf, start: [0, -1.4, 1.5708]}
"""


def test_a_scene_says_what_an_object_holds_and_bad_values_are_located():
    scene = parse_scene(SCENE.replace("HOLDS", "holds: {cup: 2, bowl: 1}"), "tiny.yaml")
    tray = next(o for o in scene.objects if o.name == "tray")
    assert (tray.capacity("cup"), tray.capacity("bowl"), tray.capacity("mug")) == (2, 1, None)
    scaled = parse_scene(SCENE.replace("HOLDS", "scale: 1.2, holds: {cup: 2}"), "tiny.yaml")
    assert next(o for o in scaled.objects if o.name == "tray").capacity("cup") is None   # stated for scale 1
    for bad in ("holds: {cup: -1}", "holds: {cup: two}", "holds: [cup]"):
        with pytest.raises(SceneError, match=r"tiny.yaml:\d+:\d+: objects\[0\]\.holds"):
            parse_scene(SCENE.replace("HOLDS", bad), "tiny.yaml")


def test_a_tray_whose_first_cups_leave_no_room_is_made_room_on():
    # seed 0: the sampled spots of the first two cups leave no room for a third; the plan takes them
    # off, packs them against the tray's end and puts the third beside them
    data = _run("place three of the cups onto the tray", "--seed", "0")
    assert data["success"], data["failure"]
    assert data["instruction_goal"]["satisfied"] == data["instruction_goal"]["total"]
    assert "make-room" in json.dumps(data["tasks"])


def test_the_next_part_of_a_chain_puts_down_what_the_first_left_in_the_gripper():
    data = _run("fetch the tray, then put the yellow cup and the red cup on it", "--seed", "1")
    assert data["success"], data["failure"]
    assert data["instruction_goal"]["unmet"] == []
    assert "set-down-held" in json.dumps(data["tasks"])


def test_a_place_described_by_how_many_things_stand_on_it_is_found():
    data = _run("drive to the table with the mugs", "--seed", "2")
    assert data["success"], data["failure"]


def test_a_cup_that_tips_where_it_was_let_go_is_taken_again_to_the_next_spot():
    # seed 3: the second cup tips against the first on the tray; it is taken again and put elsewhere
    data = _run("place three of the cups onto the tray", "--seed", "3")
    assert data["success"], data["failure"]
    assert "handle object-unstable" in json.dumps(data["tasks"])
