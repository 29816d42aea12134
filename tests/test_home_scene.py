"""The home's scene fields: rooms, doorways, people, the speaker, mass and fragility, and their errors."""

from pathlib import Path

import pytest

from semplan.world import SceneError, load_scene, parse_scene
from semplan.world.scene import TYPE_DEFAULTS

APARTMENT = (Path(__file__).parent.parent / "src" / "semplan" / "data" / "scenes" / "apartment.yaml").read_text()


def test_the_apartment_has_five_rooms_two_people_and_a_speaker():
    scene = load_scene("apartment")
    assert {r.name for r in scene.rooms} == {"kitchen", "dining-room", "corridor", "living-room", "bedroom"}
    assert [p.name for p in scene.people] == ["anna", "bob"] and scene.speaker == "anna"
    assert scene.person("me").name == "anna" and scene.person("Bob").name == "bob"
    assert scene.room_named("the living room").name == "living-room"
    assert scene.room_at(3.0, 3.0).name == "living-room" and scene.room_at(0.0, 0.0).name == "corridor"
    types = {o.type for o in scene.objects}
    assert {"cup", "mug", "tray", "bowl", "bottle", "box"} <= types


def test_mass_and_fragility_come_from_the_type_unless_given():
    scene = load_scene("apartment")
    cup = next(o for o in scene.objects if o.type == "cup")
    assert (cup.mass, cup.fragility) == TYPE_DEFAULTS["cup"]
    text = APARTMENT.replace("    type: bowl\n    model: models/bowl.urdf\n    color: white\n",
                             "    type: bowl\n    model: models/bowl.urdf\n    color: white\n    mass: 2.5\n"
                             "    fragility: 0.9\n", 1)
    bowl = next(o for o in parse_scene(text, "a.yaml").objects if o.name == "bowl-1")
    assert (bowl.mass, bowl.fragility) == (2.5, 0.9)


def test_the_kitchen_has_no_rooms_or_people():
    scene = load_scene("kitchen")
    assert scene.rooms == [] and scene.people == [] and scene.speaker is None


@pytest.mark.parametrize("old, new, words", [
    ("speaker: anna", "speaker: carl", "speaker: unknown person 'carl' (people: anna, bob)"),
    ("room: living-room}", "room: attic}", "people[0].room: unknown room 'attic'"),
    ("between: [kitchen, corridor]", "between: [kitchen, garage]", "doorways[1].between: unknown room 'garage'"),
    ("at: [-1.0, 2.6]", "at: [-1.5, 2.6]", "doorways[1].at: [-1.5, 2.6] with width 1 is not on the wall"),
    ("at: [-1.0, 2.6], width: 1.0", "at: [-1.0, 3.8], width: 1.0", "is not on the wall 'kitchen' and 'corridor'"),
    ("x: [1.0, 6.0], y: [0.0, 4.0]", "x: [0.5, 6.0], y: [0.0, 4.0]", "room 'living-room' overlaps room 'corridor'"),
    ("x: [1.0, 6.0], y: [0.0, 4.0]", "x: [1.0, 7.0], y: [0.0, 4.0]", "rooms[3]: a room must lie within room"),
    ("{name: anna, aliases: [anna], pose: [2.4, 3.0, -1.5708]", "{name: anna, aliases: [anna], pose: [2.4, 3.0]",
     "people[0].pose: expected 3 numbers"),
    ("    color: green\n", "    color: green\n    fragility: 2\n", "objects[4].fragility: expected a number from 0 to 1"),
    ("    color: green\n", "    color: green\n    mass: -1\n", "objects[4].mass: expected a number > 0"),
    ("    color: green\n", "    color: green\n    weight: 1\n", "objects[4].weight: unknown field"),
    ("{name: anna, aliases: [anna]", "{name: tray, aliases: [anna]", "the name 'tray' is used twice"),
])
def test_bad_home_fields_are_named(old, new, words):
    assert old in APARTMENT
    with pytest.raises(SceneError) as info:
        parse_scene(APARTMENT.replace(old, new, 1), "a.yaml")
    assert words in str(info.value), str(info.value)
