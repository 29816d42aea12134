"""The arm's reachability map: its answers agree with IK, it is cached and found again, a run is the
same whether the map was just solved or read, and a run does not depend on the runs before it."""

import json
import math
import random
from dataclasses import replace
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from semplan.lisp import read_all
from semplan.pipeline.projecting import project_forms
from semplan.pipeline.settings import RunSettings
from semplan.world import World, load_scene
from semplan.world.simulation.body import HOME
from semplan.world.spatial.navigation import (
    Rect,
    corner_graph,
    distance_tree,
    path_length,
    shortest_path,
    tree_distance,
)
from semplan.world.spatial.reachability import ArmModel, map_key

TRAY_PROGRAM = Path(__file__).parent.parent / "examples" / "set-table-tray.lisp"


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    return tmp_path_factory.mktemp("reach-cache")


@pytest.fixture(scope="module")
def world(cache):
    w = World(load_scene("kitchen"), reach_cache=cache)
    yield w
    w.close()


def test_the_map_is_solved_once_and_written_to_the_cache(world, cache):
    files = list(cache.glob("reach-*"))
    assert len(files) == 1 and world.robot.map.key in files[0].name
    head, _, body = files[0].read_bytes().partition(b"\n")
    meta = json.loads(head)
    n = meta["nr"] * meta["nz"]
    assert meta["key"] == world.robot.map.key and len(body) == n + 8 * n * meta["width"]
    m = world.robot.map
    reached = sum(m.node(k) is not None for k in range(n))
    assert 0 < reached < n     # some of the grid is out of reach
    assert all(len(m.node(k)) == 7 for k in range(n) if m.reached[k])


def test_a_second_world_reads_the_same_map(world, cache):
    again = World(load_scene("kitchen"), reach_cache=cache)
    try:
        assert again.robot.map == world.robot.map
    finally:
        again.close()


@pytest.mark.parametrize("damage", ["not json", "cut short", "bad flags", "no joints", "another grid", "a list"])
def test_a_damaged_cache_file_is_solved_again(world, cache, tmp_path, damage):
    key = world.robot.map.key
    good = (cache / f"reach-{key}.bin").read_bytes()
    head, _, body = good.partition(b"\n")
    meta = json.loads(head)
    n, nr = meta["nr"] * meta["nz"], meta["nr"]

    def told(**change):
        return json.dumps({**meta, **change}).encode() + b"\n"

    bad = {"not json": b"{not json\n" + body, "cut short": good[:-8],
           "bad flags": head + b"\n" + b"\x02" + body[1:],
           # consistent in itself, but not what the arm needs: no joints to seed IK with, a smaller grid
           "no joints": told(width=0) + body[:n],
           "another grid": told(nz=meta["nz"] - 1) + body[:n - nr] + body[n:n + 8 * 7 * (n - nr)],
           "a list": b"[1, 2]\n" + body}[damage]
    (tmp_path / f"reach-{key}.bin").write_bytes(bad)
    w = World(load_scene("kitchen"), reach_cache=tmp_path)
    try:
        assert w.robot.map == world.robot.map       # the same map, solved again
        assert (tmp_path / f"reach-{key}.bin").read_bytes() == good  # and written whole
    finally:
        w.close()


def test_the_key_names_the_model_and_the_mount():
    arm = ArmModel("franka_panda/panda.urdf", 11, tuple(range(7)), HOME, 0.005, 0.2, 0.35)
    kin = [("joint", 0)]
    assert map_key(arm, kin) == map_key(arm, list(kin))
    assert map_key(arm, kin) != map_key(replace(arm, mount=0.25), kin)
    assert map_key(arm, kin) != map_key(replace(arm, height=0.5), kin)
    assert map_key(arm, kin) != map_key(arm, [("joint", 1)])


def test_the_maps_answers_agree_with_ik(world):
    """Where the map says reachable, IK from its seed reaches the point (within 5 mm); where it says
    not, IK from the home pose does not either, but for a few points close to the arm's base and well
    below its shoulder (where IK's convergence depends on the bearing)."""
    robot = world.robot
    world.reset(0)
    rng = random.Random(7)
    base = robot.pose
    said = {True: 0, False: 0, None: 0}
    missed = []
    for _ in range(300):
        r, dz = rng.uniform(0.15, 0.9), rng.uniform(-0.7, 0.5)
        bearing = rng.uniform(-math.pi, math.pi)
        sx, sy, sz, syaw = robot.shoulder
        x, y, yaw = base
        ox = x + math.cos(yaw) * sx - math.sin(yaw) * sy
        oy = y + math.sin(yaw) * sx + math.cos(yaw) * sy
        target = (ox + r * math.cos(yaw + syaw + bearing), oy + r * math.sin(yaw + syaw + bearing), sz + dz)
        verdict = robot._verdict(base, target)
        said[verdict] += 1
        robot.set_joints(HOME)
        if verdict is True:
            assert robot.reach(target, only_seed=True), (r, dz, bearing)
            pos, orn = robot.gripper()
            assert math.dist(pos, target) <= 0.005
        elif verdict is False and _ik_from_home(robot, target):
            missed.append((r, dz))
    assert said[True] > 30 and said[False] > 30 and said[None] < 60
    assert len(missed) <= 0.05 * said[False]
    assert all(r < 0.3 and dz < -0.25 for r, dz in missed), missed


def _ik_from_home(robot, target):
    """IK without the map, from the home pose (the workspace bound still applies)."""
    saved = robot.map
    robot.map = None
    try:
        robot.set_joints(HOME)
        return robot.reach(target)
    finally:
        robot.map = saved


def test_a_run_is_the_same_with_a_map_just_solved_or_read(world, tmp_path):
    forms = read_all(TRAY_PROGRAM.read_text(), str(TRAY_PROGRAM))
    fresh = World(load_scene("kitchen"), reach_cache=tmp_path)   # solves its map
    try:
        a = project_forms(forms, fresh, RunSettings(seed=5))[0].to_json()
    finally:
        fresh.close()
    b = project_forms(forms, world, RunSettings(seed=5))[0].to_json()            # read from the cache
    assert json.dumps(a, sort_keys=True) == json.dumps(b, sort_keys=True)


def test_a_run_does_not_depend_on_the_runs_before_it(world):
    forms = read_all(TRAY_PROGRAM.read_text(), str(TRAY_PROGRAM))
    first = json.dumps(project_forms(forms, world, RunSettings(seed=11))[0].to_json(), sort_keys=True)
    other = read_all("""(defvar *cup* (an object (name cup-1))) (defvar *tray* (an object (type tray)))
      (go-to (a location (near *cup*))) (pick *cup*) (go-to (a location (near *tray*)))
      (place *cup* (a location (on *tray*))) (pick *tray*)""", "other")
    project_forms(other, world, RunSettings())
    assert json.dumps(project_forms(forms, world, RunSettings(seed=11))[0].to_json(), sort_keys=True) == first


def test_ik_for_every_candidate_is_still_there_to_compare_with(tmp_path):
    forms = read_all(TRAY_PROGRAM.read_text(), str(TRAY_PROGRAM))
    w = World(load_scene("kitchen"), reachability="ik", reach_cache=tmp_path)
    try:
        assert w.robot.map is None and not list(tmp_path.glob("reach-*"))   # no map solved
        assert project_forms(forms, w, RunSettings(seed=1))[0].goal == (4, 4)
    finally:
        w.close()


rects = st.builds(lambda x, y, w, h: Rect(x, y, x + w, y + h),
                  st.floats(-3, 3), st.floats(-3, 3), st.floats(0.1, 1.5), st.floats(0.1, 1.5))
points = st.tuples(st.floats(-4, 4), st.floats(-4, 4))


@settings(max_examples=200, deadline=None)
@given(st.lists(rects, max_size=4), points, st.lists(points, min_size=1, max_size=5))
def test_distances_from_one_start_equal_the_shortest_paths(obstacles, start, goals):
    graph = corner_graph(obstacles)
    tree = distance_tree(start, obstacles, graph)
    for goal in goals:
        path = shortest_path(start, goal, obstacles, None, graph)
        expected = None if path is None else path_length(path)
        got = None if tree is None else tree_distance(tree, goal, obstacles)
        assert got == expected


def test_a_cache_folder_that_cannot_be_written_only_costs_solving_again(world, tmp_path):
    blocked = tmp_path / "a-file"
    blocked.write_text("not a folder")
    w = World(load_scene("kitchen"), reach_cache=blocked / "reach")   # under a file: nothing can be written
    try:
        assert w.robot.map == world.robot.map
        assert blocked.read_text() == "not a folder"
    finally:
        w.close()


def test_an_unknown_way_of_answering_reach_is_refused():
    with pytest.raises(ValueError, match="reachability: expected 'map' or 'ik'"):
        World(load_scene("kitchen"), reachability="guess")


def test_a_seed_is_the_nearest_reached_node_turned_to_the_target():
    """Around (r, dz) the four grid nodes; the nearest one that was reached seeds IK (ties: the first
    in grid order), its first joint turned to the target's bearing and its last to the hand's yaw."""
    from semplan.world.spatial.reachability import from_solutions
    q = tuple(float(k) for k in range(7))
    # 3 x 3 nodes over r and dz, 0.1 apart; only (1, 0) and (0, 1) reached
    solutions = [None] * 9
    solutions[1 * 3 + 0], solutions[0 * 3 + 1] = q, tuple(v + 10 for v in q)
    m = from_solutions("k", 0.1, 0.0, 3, 3, 1.0, solutions, 7)
    assert m.verdict(0.05, 0.05) is None          # two of the four reached: unsure
    assert m.seed(0.08, 0.01, 0.0, 0.0) == q       # (1, 0) is nearer than (0, 1)
    assert m.seed(0.01, 0.08, 0.0, 0.0)[0] == 10.0   # (0, 1) is nearer
    assert m.seed(0.05, 0.05, 0.0, 0.0)[0] == 10.0   # equally near: (0, 1) comes first in grid order
    turned = m.seed(0.08, 0.01, 0.3, 0.5)   # bearing 0.3, the hand 0.2 further round
    assert turned[0] == pytest.approx(0.3) and turned[1:6] == q[1:6] and turned[6] == pytest.approx(6.2)
    assert from_solutions("k", 0.1, 0.0, 3, 3, 1.0, (None,) * 9, 7).seed(0.05, 0.05, 0.0, 0.0) is None
