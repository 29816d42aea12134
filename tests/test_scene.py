"""Scene files: the shipped kitchen, parameters, and errors that name the field."""

from pathlib import Path

import pytest

from semplan.world import SceneError, load_scene, parse_scene, shipped_scenes
from semplan.world.scene import PlacesAlong

KITCHEN = (Path(__file__).parent.parent / "src" / "semplan" / "data" / "scenes" / "kitchen.yaml").read_text()


def test_kitchen_is_the_papers_figure_3():
    scene = load_scene("kitchen")
    assert "kitchen" in shipped_scenes()
    assert [f.name for f in scene.furniture] == ["source-table", "destination-table"]
    assert [o.name for o in scene.objects] == ["tray", "cup-1", "cup-2", "cup-3", "cup-4"]
    assert {o.on for o in scene.objects} == {"source-table"}
    assert [o.color for o in scene.objects[1:]] == ["red", "green", "blue", "yellow"]
    (along,) = scene.locations
    assert isinstance(along, PlacesAlong) and along.names == ("cup-goal-1", "cup-goal-2", "cup-goal-3", "cup-goal-4")
    assert [(g.object, g.location) for g in scene.goal] == [(f"cup-{i}", f"cup-goal-{i}") for i in range(1, 5)]


@pytest.mark.parametrize("cups", [8, 16])
def test_cups_parameter_scales_the_task(cups):
    scene = load_scene("kitchen", {"cups": cups})
    assert sum(o.type == "cup" for o in scene.objects) == cups
    assert len(scene.locations[0].names) == cups and len(scene.goal) == cups


@pytest.mark.parametrize("old, new, words", [
    ("pose: [1.6, 0.0, 0.0]", "pose: [1.6, 0.0]", "furniture[1].pose: expected 3 numbers"),
    ("pose: [-1.6, 0.0, 0.0]", "pose: [-1.6, zero, 0.0]", "furniture[0].pose[1]: expected a number"),
    ("on: source-table\n    region: [[-0.55", "on: sofa\n    region: [[-0.55", "objects[0].on: unknown furniture 'sofa'"),
    ("region: [[-0.65, 0.65], [-0.4, 0.4]]", "region: [[0.65, -0.65], [-0.4, 0.4]]", "objects[1].region[0]: expected [low, high]"),
    ("start: [-1.6, -1.4, 1.5708]", "start: [-1.6, -1.4]", "robot.start: expected 3 numbers"),
    ("    location: cup-goal-{i}", "    location: cup-place-{i}", "goal[0].location: unknown location 'cup-place-1'"),
    ("  - repeat: cups\n    name: cup-{i}", "  - repeat: mugs\n    name: cup-{i}", "objects[1].repeat: expected a scene parameter"),
    ("room:", "rom:", "rom: unknown field (did you mean 'room'?"),
    ("arm-height: 0.45", "arm-hieght: 0.45", "robot.arm-hieght: unknown field (did you mean 'arm-height'?"),
    ("colors: [red", "colours: [red", "objects[1].colours: unknown field (did you mean 'colors'?"),
    ("    tolerance: 0.03", "    tolerence: 0.03", "goal[0].tolerence: unknown field (did you mean 'tolerance'?"),
    ("  x: [-4.0, 4.0]", "  x: [-4.0, 4.0]\n  z: [0, 3]", "room.z: unknown field (expected one of: x, y)"),
    ("    inset: 0.1", "    inset: -0.1", "locations[0].inset: expected a number >= 0, got -0.1"),
    ("    spacing: 0.3", "    spacing: [1]", "locations[0].spacing: expected a number (or a scene parameter's name), "
                                            "got [1]"),
    ("  footprint: [0.5, 0.5]", "  footprint: [0.5, 0]", "robot.footprint: expected two sizes > 0"),
    ("  arm-height: 0.45", "  arm-height: 45", "robot.arm-height: expected a height in metres (0-3), got 45"),
    ("    scale: tray-scale", "    scale: 0", "objects[0].scale: expected a number > 0, got 0"),
    ("  cups: 4 ", "  cups: [4] ", "parameters.cups: expected a number, a name or true/false, got [4]"),
    ("  y: [-3.0, 3.0]", "  y: [3.0, 3.0]", "room.y: expected [low, high] with low < high, got [3, 3]"),
    ("    name: cup-goal-{i}", "    name: cup-goal-{i}\n    sides: 2", "locations[0].sides: unknown field"),
])
def test_bad_scene_fields_are_named_with_line_and_column(old, new, words):
    assert old in KITCHEN
    with pytest.raises(SceneError) as info:
        parse_scene(KITCHEN.replace(old, new, 1), "k.yaml")
    message = str(info.value)
    assert words in message, message
    assert message.startswith("k.yaml:")


def test_scene_file_errors():
    with pytest.raises(SceneError, match="unknown scene 'garage'"):
        load_scene("garage")
    with pytest.raises(SceneError, match="not valid YAML"):
        parse_scene("room: [", "bad.yaml")
    with pytest.raises(SceneError, match="unknown scene parameter"):
        load_scene("kitchen", {"plates": 3})
    with pytest.raises(SceneError, match="unknown field"):
        parse_scene(KITCHEN + "\nweather: sunny\n", "k.yaml")
