"""The home: walls and doorways, rooms as places to go and to look, people, grip consequences of
manners, and furniture at any yaw."""

import json
import math
from pathlib import Path

import pytest
from typer.testing import CliRunner

from semplan.bench.figures import SEMSPEC
from semplan.cli import app
from semplan.lisp import read_all
from semplan.lisp.errors import Failure
from semplan.lisp.types import Designator, Symbol
from semplan.pipeline.projecting import project_forms
from semplan.pipeline.settings import RunSettings
from semplan.pipeline.single import prepare, project
from semplan.semspec import read_semspec
from semplan.world import World, load_scene, parse_scene
from semplan.world.scene import Doorway, Room
from semplan.world.simulation.grip import BREAK_SCALE, HOLD_PER_FORCE, breaks, slips
from semplan.world.spatial.knowledge import Describing
from semplan.world.spatial.rooms import wall_lines

ROOT = Path(__file__).parent.parent
runner = CliRunner()


@pytest.fixture(scope="module")
def apartment():
    w = World(load_scene("apartment"), visuals=False)
    yield w
    w.close()


def run(world, text, seed=0):
    result, projection = project_forms(read_all(text), world, RunSettings(seed=seed))
    return result, projection


# -- walls and doorways ------------------------------------------------------------------------

def test_walls_stand_on_shared_borders_with_gaps_at_doorways():
    rooms = [Room("a", (0.0, 2.0), (0.0, 2.0)), Room("b", (2.0, 4.0), (0.0, 2.0))]
    lines = wall_lines(rooms, [Doorway(("a", "b"), (2.0, 1.0), 0.8)], ((0.0, 4.0), (0.0, 2.0)))
    assert lines == [("x", 2.0, 0.0, 0.6), ("x", 2.0, 1.4, 2.0)]   # the outer border needs no wall
    assert wall_lines(rooms, [], ((0.0, 4.0), (0.0, 2.0))) == [("x", 2.0, 0.0, 2.0)]


def test_a_path_between_rooms_goes_through_doorways(apartment):
    doorways = apartment.scene.doorways
    path = apartment.drive.path((-3.8, 0.6), (3.0, -1.0))    # kitchen to bedroom
    assert path is not None
    for a, b in zip(path, path[1:]):
        for w in apartment.walls:                              # no segment through a wall
            assert not w.crosses(a, b)
    crossings = [d for d in doorways if any(_passes(a, b, d) for a, b in zip(path, path[1:]))]
    assert len(crossings) >= 2   # out of the kitchen, into the bedroom
    assert apartment.drive.distance((-3.8, 0.6), (3.0, -1.0)) > math.dist((-3.8, 0.6), (3.0, -1.0)) + 0.5


def _passes(a, b, d):
    """Does segment a-b cross doorway d's wall line within its gap?"""
    for k in (0, 1):
        lo, hi = sorted((a[k], b[k]))
        if lo < d.at[k] < hi:
            t = (d.at[k] - a[k]) / (b[k] - a[k])
            if abs(a[1 - k] + t * (b[1 - k] - a[1 - k]) - d.at[1 - k]) <= d.width / 2:
                return True
    return False


# -- rooms in designators ---------------------------------------------------------------------------

def test_going_to_a_room_stands_the_base_in_it(apartment):
    for room in ("kitchen", "bedroom", "living-room"):
        result, projection = run(apartment, f"(go-to (a location (in {room})))")
        assert result.failure is None
        x, y, _ = apartment.robot.pose
        assert apartment.room_of(x, y) == room


def test_an_object_in_a_room_is_looked_for_there(apartment):
    result, projection = run(apartment, "(go-to (a location (near (an object (type mug) (in living-room)))))"
                                        "(perceive (an object (type mug) (in living-room)))"
                                        "(pick (an object (type mug) (in living-room)))")
    assert result.failure is None and projection.state.held == "mug-2"
    result, _ = run(apartment, "(pick (an object (type mug) (in bedroom)))")
    assert result.failure.type.name == "perception-object-not-found"
    result, _ = run(apartment, "(go-to (a location (in attic)))")
    assert result.failure.type.name == "designator-error" and "rooms: kitchen" in result.failure.message


def test_knowledge_denotes_objects_by_room(apartment):
    bowl = Designator("an", Symbol("object"), ((Symbol("type"), Symbol("bowl")), (Symbol("in"), Symbol("living-room"))))
    names, _ = Describing(apartment.scene).denoted(bowl)
    assert names == ("bowl-2",)


# -- people -------------------------------------------------------------------------------------------

def test_people_stand_where_a_seed_puts_them_and_may_not_be_where_expected(apartment):
    seen = set()
    for seed in range(8):
        state = apartment.reset(seed)
        room = apartment.person_room(state, "bob")
        seen.add(room)
        assert apartment.person_where_expected(state, "bob") == (room == "bedroom")
        assert apartment.person_room(state, "me") == "living-room"   # anna speaks
    assert seen == {"bedroom", "dining-room"}
    assert apartment.reset(3).people == apartment.reset(3).people   # deterministic


def test_the_robot_goes_near_a_person_and_reaches_the_hand_over_point(apartment):
    result, projection = run(apartment, "(go-to (a location (near anna)))")
    assert result.failure is None
    assert apartment.handover_reachable(projection.state, "anna")
    assert apartment.person_visible(projection.state, "anna")
    far = apartment.reset(0)
    assert not apartment.handover_reachable(far, "anna")   # from the start, in the corridor


# -- grip: mass and fragility -------------------------------------------------------------------------------

def test_grip_thresholds():
    assert not breaks(10.0, 0.0) and breaks(BREAK_SCALE * 0.4 + 0.01, 0.6) and not breaks(BREAK_SCALE * 0.4, 0.6)
    assert slips(0.5, HOLD_PER_FORCE * 0.5 + 0.01) and not slips(0.5, HOLD_PER_FORCE * 0.5)


@pytest.fixture(scope="module")
def pantry():
    w = World(load_scene("pantry"), visuals=False)
    yield w
    w.close()


def _set_table(world, manner, seed):
    text = "[(:dispositivematerialaction . set) (:actee . table)" + (f" (:manner . {manner})]" if manner else "]")
    return project(prepare(read_semspec(text), world.scene), world, RunSettings(seed=seed))


def _tree_text(result):
    return json.dumps(result.to_json()["tasks"])


def test_a_default_grasp_breaks_the_vase_in_some_runs_and_drops_the_jug_in_others(pantry):
    ends = {(_set_table(pantry, None, s).failure or type("ok", (), {"type": None})).type for s in range(10)}
    names = {t.name for t in ends if t is not None}
    assert names == {"object-broken", "object-dropped"}


def test_gently_spares_the_vase_and_handles_the_drops_it_brings(pantry):
    handled = 0
    for seed in range(6):
        result = _set_table(pantry, "gently", seed)
        assert not result.metrics.breakages
        assert result.failure is None or result.failure.type.name == "object-dropped"
        if result.failure is None and result.metrics.drops:   # dropped, picked up again, carried on
            handled += 1
            assert "handle object-dropped" in _tree_text(result) and result.goal == (2, 2)
    assert handled >= 1


def test_firmly_holds_the_jug_and_goes_on_when_the_vase_breaks(pantry):
    result = _set_table(pantry, "firmly", 0)
    assert result.failure is None and result.metrics.breakages and not result.metrics.drops
    assert result.goal == (1, 2) and "handle object-broken" in _tree_text(result)


# -- furniture at any yaw -----------------------------------------------------------------------------------

KITCHEN = (ROOT / "src" / "semplan" / "data" / "scenes" / "kitchen.yaml").read_text()


@pytest.mark.parametrize("yaw", [0.5, 1.0, 2.2, -0.8])
def test_a_turned_destination_table_still_gets_set(yaw, tmp_path):
    text = KITCHEN.replace("    pose: [1.6, 0.0, 0.0]\n", f"    pose: [1.6, 0.0, 0.0]\n    yaw: {yaw}\n")
    world = World(parse_scene(text, "turned.yaml"), visuals=False)
    try:
        top = world.tops["destination-table"]
        for name, loc in world.locations.items():
            u, v = top.local(*loc.pose[:2])
            assert abs(u) < top.half_u and abs(v) < top.half_v, name   # on the turned top
        plain = prepare(read_semspec("[(:dispositivematerialaction . set) (:actee . table) "
                                     "(:client . [(:quantity . 4)])]"), world.scene)
        tray = prepare(read_semspec(SEMSPEC), world.scene)
        for prepared, seed in ((plain, 1), (tray, 0), (tray, 1), (tray, 2), (tray, 3)):
            result = project(prepared, world, RunSettings(seed=seed))
            assert result.failure is None and result.goal == (4, 4), (seed, result.failure)
    finally:
        world.close()


# -- end to end ----------------------------------------------------------------------------------------------

def test_cli_runs_in_the_apartment_and_explores_the_pantry(tmp_path):
    program = tmp_path / "p.lisp"
    program.write_text("(go-to (a location (in kitchen)))\n(go-to (a location (near bob)))\n")
    r = runner.invoke(app, ["run", "--program", str(program), "--scene", "apartment", "--seed", "1", "--json"])
    assert r.exit_code == 0, r.output
    assert json.loads(r.output)["success"] is True
    r = runner.invoke(app, ["explore", "set the table", "--scene", "pantry", "--runs", "6",
                            "--db", f"sqlite:///{tmp_path / 'm.sqlite'}", "--json"])
    assert r.exit_code == 0, r.output
    c = json.loads(r.output)["consequences"]
    assert c["broken"] + c["dropped"] == sum(c["failures"].values()) > 0


# -- manners compose --------------------------------------------------------------------------------------------

def test_an_adverb_and_an_instrument_compose_two_adverbs_do_not():
    r = runner.invoke(app, ["parse", "gently carry the cups to the table using the tray"])
    assert r.exit_code == 0 and "(:manner . (gently [(:affectingspatialaction . use) (:actee . tray)]))" in r.output
    r = runner.invoke(app, ["parse", "gently set the table firmly"])
    assert r.exit_code == 2 and "more than one manner for one action" in r.output


def test_gently_using_the_tray_loads_the_tray_with_a_gentle_grip(tmp_path):
    r = runner.invoke(app, ["run", "gently carry the cups to the table using the tray", "--seed", "3", "--json"])
    assert r.exit_code == 0, r.output
    run = json.loads(r.output[r.output.index("{"):])
    assert run["success"] and run["goal"] == {"satisfied": 4, "total": 4} and run["tray_loads"]
    assert {g["strength"] for g in run["grasps"]} >= {0.5}   # the gentle grip, on the tray's loads too


def test_the_robot_sees_a_person_and_hands_them_what_it_holds(apartment):
    tour = (ROOT / "examples" / "apartment-tour.lisp").read_text()
    result, projection = run(apartment, tour)
    assert result.failure is None and projection.state.held == "bowl-2"
    seen = projection.perceive_person(Symbol("anna")).value
    assert seen.get("name") == Symbol("anna")
    with pytest.raises(Failure) as info:
        projection.perceive_person(Symbol("bob"))   # in another room
    assert info.value.type.name == "person-not-found"
    bowl = Designator("an", Symbol("object"), ((Symbol("name"), Symbol("bowl-2")),))
    projection.hand_over(bowl, Symbol("me"))
    assert projection.state.handed == {"bowl-2": "anna"} and projection.state.held is None
    (x, y, _), _ = apartment.pose(apartment.bodies["bowl-2"].id)
    assert math.dist((x, y), apartment.handover_point(projection.state, "anna")[:2]) < 0.01
    with pytest.raises(Failure) as info:
        projection.hand_over(bowl, Symbol("anna"))   # no longer held
    assert info.value.type.name == "manipulation-failure"
