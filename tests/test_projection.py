"""The PyBullet projection: designators, plans, reasoning queries, carrying, determinism."""

import json
import math
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from semplan.bench.figures import SEMSPEC
from semplan.experiment.worker import Job, SourceKind, Spec, Worker
from semplan.lisp import read_all, to_string
from semplan.pipeline.projecting import project_forms, project_program
from semplan.pipeline.settings import RunSettings
from semplan.world import World, load_scene
from semplan.world.simulation.bullet import pb
from semplan.world.spatial.navigation import Rect, path_length, shortest_path

ROOT = Path(__file__).parent.parent
TRAY_PROGRAM = (ROOT / "examples" / "set-table-tray.lisp").read_text()


@pytest.fixture(scope="module")
def world():
    w = World(load_scene("kitchen"))
    yield w
    w.close()


def run(world, text, seed=0):
    result, projection = project_forms(read_all(text), world, RunSettings(seed=seed))
    return result, projection


def failure_of(world, text, seed=0):
    result, _ = run(world, text, seed)
    assert result.failure is not None, "expected a failure"
    return result.failure.type.name


# -- navigation ----------------------------------------------------------------------------

def test_path_around_a_table_matches_the_hand_computed_length():
    table = Rect(-0.75, -0.5, 0.75, 0.5).grown(0.25)           # 1.5 m x 1.0 m, robot half-width 0.25
    path = shortest_path((0.0, -1.0), (0.0, 1.0), [table])
    # (0,-1) -> corner (1.0,-0.75) -> corner (1.0,0.75) -> (0,1)
    expected = 2 * math.hypot(1.0, 0.25) + 1.5
    assert path_length(path) == pytest.approx(expected, abs=1e-3)
    assert shortest_path((0.0, -2.0), (3.0, -2.0), [table]) == [(0.0, -2.0), (3.0, -2.0)]
    assert shortest_path((0.0, 0.0), (3.0, 0.0), [table]) is None   # starting inside the table


def test_go_to_distance_is_the_path_around_the_tables(world):
    result, projection = run(world, "(go-to (a location (pose (1.6 1.4 0.0))))")
    assert result.failure is None
    # from (-1.6,-1.4) to (1.6,1.4): the straight line cuts both tables (grown by the base's half width
    # 0.25 m: x up to -0.599 and from 0.599, y within +-0.751), so the path bends at those two corners
    a, b = (-0.599, -0.751), (0.599, 0.751)
    expected = math.dist((-1.6, -1.4), a) + math.dist(a, b) + math.dist(b, (1.6, 1.4))
    assert result.metrics.distance == pytest.approx(expected, abs=2e-3)
    assert result.metrics.distance > math.hypot(3.2, 2.8)
    result, _ = run(world, "(go-to (a location (pose (-1.6 1.4 0.0))))")
    assert result.metrics.distance > 2.8 + 1e-3   # around the source table, not through it


@given(st.lists(st.tuples(st.floats(-2.0, 2.0), st.floats(-2.0, 2.0)), min_size=2, max_size=40))
def test_a_drive_map_keeps_distances_from_recent_starts_and_finds_the_same_paths(points):
    from semplan.world.simulation.world import KEPT_TREES, drive_map
    room = Rect(-2.5, -2.5, 2.5, 2.5)
    tables = [Rect(-1.0, -0.6, 0.2, 0.4), Rect(0.6, -1.5, 1.4, 1.5)]
    drive = drive_map(tables, room, 0.25)
    for start, goal in zip(points, points[1:]):
        assert drive.path(start, goal) == shortest_path(start, goal, drive.obstacles, drive.bounds)
        assert len(drive.trees) <= KEPT_TREES


def test_go_to_into_furniture_fails(world):
    assert failure_of(world, "(go-to (a location (pose (-1.6 0.0 0.0))))") == "navigation-pose-unreachable"
    assert failure_of(world, "(go-to (a location (name cup-goal-1)))") == "navigation-pose-unreachable"


# -- object designators ------------------------------------------------------------------------

def test_object_designators_resolve_by_type_name_and_colour(world):
    result, projection = run(world, """
      (list (an object (type cup)) (an object (type cup) (name cup-2)) (an object (color yellow)) (an object (type tray)))""")
    bodies = [projection.resolution.resolve_object(d).name for d in result.result.value]
    assert bodies == ["cup-1", "cup-2", "cup-4", "tray"]


def test_equal_designators_resolve_to_different_objects(world):
    result, projection = run(world, "(list (an object (type cup)) (an object (type cup)) "
                                    "(an object (type cup)) (an object (type cup)))")
    names = [projection.resolution.resolve_object(d).name for d in result.result.value]
    assert sorted(names) == ["cup-1", "cup-2", "cup-3", "cup-4"]


def test_object_designator_failures(world):
    assert failure_of(world, "(perceive (an object (type spoon)))") == "perception-object-not-found"
    assert failure_of(world, "(perceive (an object (type cup) (size big)))") == "designator-error"
    assert failure_of(world, "(pick 'cup-1)") == "designator-error"


def test_perceive_needs_the_object_in_view(world):
    # from the start pose the robot faces the source table: the cups are in view
    assert run(world, "(perceive (an object (type cup) (name cup-1)))")[0].failure is None
    facing_away = "(go-to (a location (pose (-1.6 -1.4 -1.5708)))) (perceive (an object (name cup-1)))"
    assert failure_of(world, facing_away) == "perception-object-not-found"


# -- location designators ------------------------------------------------------------------------

def test_near_and_on_locations_resolve_and_are_valid(world):
    result, projection = run(world, """
      (defvar *cup* (an object (name cup-1)))
      (go-to (a location (near *cup*)))
      (pick *cup*)
      (list (robot-pose) (reference (a location (on (an object (type tray)))) *cup*))""")
    assert result.failure is None, result.failure
    (x, y, yaw), (px, py, pz, _) = result.result.value
    tray = world.bodies["tray"]
    lo, hi = world.aabb(tray.id)
    assert lo[0] <= px <= hi[0] and lo[1] <= py <= hi[1]          # on the tray
    assert not any(r.grown(0.25).contains((x, y)) for r in world.obstacles)   # base clear of furniture


def test_contacts_found_in_a_run_of_rejections_reject_only_what_pybullet_would():
    """A place is rejected without PyBullet when a contact found while nothing moved is that near:
    over random places among crowded cups (91 of 300 are rejected so), every such rejection is one the
    full check makes too; the contacts are forgotten once a sample is taken."""
    import random as rnd

    from semplan.world.simulation.projection import Projection
    from semplan.world.spatial.resolution import Contacts
    from semplan.world.spatial.samples import sampler
    w = World(load_scene("kitchen", {"cups": 16}))
    try:
        res = Projection(w, 3).resolution
        cup = w.bodies["cup-1"]
        table = w.bodies[cup.support].id
        (cx, cy, _), _ = w.pose(w.bodies["cup-2"].id)
        rng, contacts, reused, agreed = rnd.Random(5), Contacts(), 0, 0
        for _ in range(300):   # among the cups around cup-2
            x, y = cx + rng.uniform(-0.2, 0.2), cy + rng.uniform(-0.2, 0.2)
            z = w.surface_z(table, x, y)
            sample = (x, y, math.nan if z is None else z, 0.0)
            full = res.placement_free(cup, sample, table)
            if not math.isnan(sample[2]) and contacts.certain(
                    cup.id, (x, y, sample[2] + w.rest_offset[cup.name]), 0.0):
                reused += 1
            assert res.placement_free(cup, sample, table, contacts) == full
            agreed += 1
        assert agreed == 300 and reused > 30
    finally:
        w.close()
    forgotten = Contacts()
    forgotten.add(1, (0.0, 0.0, 0.0), 0.0, -0.02)
    assert forgotten.certain(1, (0.01, 0.0, 0.0), 0.0) and not forgotten.certain(1, (0.01, 0.0, 0.0), 0.5)
    assert not forgotten.certain(2, (0.01, 0.0, 0.0), 0.0) and not forgotten.certain(1, (0.03, 0.0, 0.0), 0.0)
    samples = sampler(lambda: (0.0, 0.0, 0.0, 0.0), lambda s: True, 5, resumed=forgotten.clear)
    next(samples)
    assert forgotten.found
    next(samples)   # going on after a yield: what the sample was used for may have moved things
    assert not forgotten.found


def test_next_solution_gives_another_sample(world):
    result, _ = run(world, """
      (let* ((spot (a location (on source-table))) (cup (an object (name cup-1))))
        (list (reference spot cup) (reference (next-solution spot) cup)))""")
    first, second = result.result.value
    assert first != second


def test_on_a_full_tray_is_not_resolved(world):
    """Four cups rarely fit on the tray: placing them one by one ends in desig-not-resolved."""
    fill = """
      (defun load (cup)
        (go-to (a location (near cup))) (pick cup)
        (go-to (a location (near (an object (type tray)))))
        (place cup (a location (on (an object (type tray))))))
      (mapcar #'load (list (an object (name cup-1)) (an object (name cup-2)) (an object (name cup-3))
                           (an object (name cup-4))))"""
    failures = [run(world, fill, seed)[0].failure for seed in range(6)]
    assert "desig-not-resolved" in {f.type.name for f in failures if f is not None}


def test_fixed_locations(world):
    result, projection = run(world, """
      (defvar *cup* (an object (name cup-1)))
      (go-to (a location (near *cup*))) (pick *cup*)
      (go-to (a location (near (a location (name cup-goal-1)))))
      (place *cup* (a location (name cup-goal-1)))""")
    assert result.failure is None, result.failure
    assert result.goal == (1, 4)
    assert failure_of(world, "(go-to (a location (name nowhere)))") == "designator-error"


# -- manipulation -----------------------------------------------------------------------------------

def test_pick_out_of_reach(world):
    # from the start pose, cups on the far side of the source table are out of the arm's reach
    assert failure_of(world, "(go-to (a location (pose (-1.6 -2.5 1.5708)))) (pick (an object (name cup-1)))") \
        == "manipulation-pose-unreachable"


def test_pick_with_a_full_hand(world):
    program = """(defvar *a* (an object (name cup-1))) (defvar *b* (an object (name cup-2)))
                 (go-to (a location (near *a*))) (pick *a*) (pick *b*)"""
    assert failure_of(world, program) == "gripping-failed"


def test_an_unstable_place_is_detected(world):
    program = """
      (defvar *cup* (an object (name cup-1)))
      (go-to (a location (near *cup*))) (pick *cup*)
      (let ((here (reference (a location (near *cup*)) *cup*)))
        (place *cup* (a location (pose ((first here) (second here) (+ (third here) 0.08))))))"""
    assert failure_of(world, program) == "object-unstable"


def test_objects_start_resting_on_their_supports(world):
    """Put on the support's surface (not on its box, a collision margin above it), nothing sinks."""
    for seed in (0, 7):
        world.reset(seed)
        before = {i: world.pose(i)[0] for i in world.dynamic_ids}
        for _ in range(60):
            pb.stepSimulation(**world.cid)
        assert max(math.dist(world.pose(i)[0], p) for i, p in before.items()) < 1e-4


def test_a_body_put_at_a_pose_is_at_rest(world):
    """``set_pose`` is one reset: Bullet zeroes a multibody's base velocity with it (every body a scene
    loads is one). Should a PyBullet version stop doing so, this fails."""
    world.reset(0)
    for body in world.bodies.values():
        pb.resetBaseVelocity(body.id, (0.3, -0.2, 0.1), (1.0, 2.0, -3.0), **world.cid)
        world.set_pose(body.id, *world.pose(body.id))
        assert pb.getBaseVelocity(body.id, **world.cid) == ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0)), body.name


def test_settling_simulates_what_the_object_may_touch_and_leaves_the_rest_where_it_is(world):
    world.reset(0)
    cup1, cup2, cup3 = (world.bodies[f"cup-{i}"].id for i in (1, 2, 3))
    (x, y, z), orn = world.pose(cup1)
    far = world.pose(cup3)
    world.set_pose(cup2, (x + 0.06, y, z), orn)   # 6 cm apart: their boxes overlap (in contact, pushed apart)
    moved, _ = world.settle(cup1)
    assert moved > 0.001   # pushed: cup-2 took part in the simulation
    assert math.dist(world.pose(cup2)[0], (x + 0.06, y, z)) > 0.001
    # away from both: where it was (to the last bits of a quaternion Bullet normalizes), and at rest
    (pos, q), (pos0, q0) = world.pose(cup3), far
    assert math.dist(pos, pos0) < 1e-12 and math.dist(q, q0) < 1e-12
    assert pb.getBaseVelocity(cup3, **world.cid) == ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))


def test_a_place_is_free_where_only_the_object_itself_stands(world):
    """Checking a place casts rays down at the object's sole; where the object itself now stands in
    their way it is taken out of it: its own place is free, a place another cup stands on is not, and
    the check leaves it where it was."""
    from semplan.world.simulation.projection import Projection
    projection = Projection(world, 0)
    res = projection.resolution
    cup1, cup2 = world.bodies["cup-1"], world.bodies["cup-2"]
    table = world.bodies[cup1.support].id
    (x, y, z), orn = world.pose(cup1.id)
    yaw = math.atan2(2 * orn[3] * orn[2], 1 - 2 * orn[2] ** 2)
    def unmoved() -> bool:   # to the last bits of a quaternion Bullet normalizes
        (p, q), p0, q0 = world.pose(cup1.id), (x, y, z), orn
        return math.dist(p, p0) < 1e-12 and math.dist(q, q0) < 1e-12

    assert res.placement_free(cup1, (x, y, z - world.rest_offset[cup1.name], yaw), table)
    assert unmoved()
    (x2, y2, z2), _ = world.pose(cup2.id)
    assert not res.placement_free(cup1, (x2, y2, z2 - world.rest_offset[cup2.name], yaw), table)
    assert unmoved()


def test_the_arm_sleeps_out_of_the_scene_while_physics_runs_and_comes_back_as_it_was(world):
    """The arm has no joint motors (it is put where IK says, never driven: motors were most of a
    physics step); stowed while an object settles, it sleeps out of the scene (physics leaves it out
    after the first step) and comes back with its joints exactly as before, simulated again."""
    world.reset(0)
    robot = world.robot
    robot.set_joints((0.1, -0.5, 0.2, -2.2, 0.1, 1.8, 0.7))
    before = pb.getJointStates(robot.arm, robot.free_joints, **world.cid)
    gripper = robot.gripper()
    with robot.stowed():
        pb.stepSimulation(**world.cid)
        first = pb.getJointStates(robot.arm, robot.free_joints, **world.cid)
        assert first != before   # limp: no motor held it
        for _ in range(30):
            pb.stepSimulation(**world.cid)
        assert [s[0] for s in pb.getJointStates(robot.arm, robot.free_joints, **world.cid)] == [s[0] for s in first]
    assert pb.getJointStates(robot.arm, robot.free_joints, **world.cid) == before
    assert robot.gripper() == gripper
    for _ in range(2):   # Bullet wakes a body at the step after it is told to
        pb.stepSimulation(**world.cid)
    assert pb.getJointStates(robot.arm, robot.free_joints, **world.cid) != before   # awake again
    robot.set_joints((0.1, -0.5, 0.2, -2.2, 0.1, 1.8, 0.7))


def test_a_world_without_its_visuals_simulates_the_same_and_says_it_cannot_be_pictured(world, tmp_path):
    from semplan.pipeline import single
    from semplan.pipeline.single import ProgramError
    from semplan.world.views.render import view
    bare = World(load_scene("kitchen"), visuals=False)
    try:
        prepared = single.prepare(SEMSPEC, bare.scene)
        for seed in (0, 5):
            seen = single.project(prepared, world, RunSettings(seed=seed)).to_json()
            unseen = single.project(prepared, bare, RunSettings(seed=seed)).to_json()
            assert unseen == seen
        with pytest.raises(ValueError, match="cannot be pictured"):
            view(bare, tmp_path / "x.png")
        with pytest.raises(ProgramError, match="render needs a world with its visuals"):
            single.project(prepared, bare, RunSettings(render=str(tmp_path / "r")))
    finally:
        bare.close()
    with pytest.raises(ValueError, match="needs its visuals"):
        World(load_scene("kitchen"), gui=True, visuals=False)


def test_cups_move_with_the_carried_tray(world):
    program = """
      (defvar *cup* (an object (name cup-1)))
      (defvar *tray* (an object (type tray)))
      (go-to (a location (near *cup*))) (pick *cup*)
      (go-to (a location (near *tray*)))
      (place *cup* (a location (on *tray*)))
      (pick *tray*)
      (go-to (a location (near (a location (name cup-goal-2)))))"""
    result, projection = run(world, program)
    assert result.failure is None, result.failure
    cup = world.pose(world.bodies["cup-1"].id)[0]
    tray = world.pose(world.bodies["tray"].id)[0]
    assert math.dist(cup[:2], tray[:2]) < 0.25           # still on the tray
    assert cup[0] > 0.5 and tray[0] > 0.5                # both came to the destination side


# -- runs -----------------------------------------------------------------------------------------------

def test_the_same_seed_gives_the_same_run(world):
    a = project_program(TRAY_PROGRAM, world, 11).to_json()
    b = project_program(TRAY_PROGRAM, world, 11).to_json()
    assert json.dumps(a, sort_keys=True) == json.dumps(b, sort_keys=True)
    c = project_program(TRAY_PROGRAM, world, 12).to_json()
    assert c["distance"] != a["distance"]


def test_a_crowded_run_does_not_depend_on_the_runs_before_it():
    """With 16 cups, the order Bullet kept its contact pairs in came from the client's earlier runs, and
    the physics clock of a run differed by a few steps with it; the pairs are now sorted every step."""
    spec = Spec(SEMSPEC.replace("(:quantity . 4)", "(:quantity . 16)"), SourceKind.SEMSPEC,
                scene_params=(("cups", 16),))
    fresh, used = Worker(spec), Worker(spec)
    try:
        alone = fresh.run(Job(0))
        used.run(Job(2))
        after = used.run(Job(0))
    finally:
        fresh.close()
        used.close()
    for record in (alone, after):
        record.pop("duration_ms")
    assert json.dumps(after, sort_keys=True, default=str) == json.dumps(alone, sort_keys=True, default=str)


def test_the_hand_written_tray_program_reaches_the_goal(world):
    results = [project_program(TRAY_PROGRAM, world, seed) for seed in range(100)]
    succeeded = [r for r in results if r.success]
    assert len(succeeded) >= 95, [r.failure.describe() for r in results if not r.success]
    for r in succeeded:
        assert sum(r.metrics.tray_loads) == 4
        assert r.goal == (4, 4)
    patterns = {"+".join(map(str, r.metrics.tray_loads)) for r in succeeded}
    assert {"2+2", "3+1"} <= patterns


def test_task_tree_records_the_plans_with_resolved_arguments(world):
    result = project_program(TRAY_PROGRAM, world, 2)
    names = [n.name for n in result.result.tasks.root.walk() if n.kind == "plan"]
    assert {"go-to", "perceive", "pick", "place"} <= set(names)
    goto = next(n for n in result.result.tasks.root.walk() if n.name == "go-to")
    assert to_string(goto.result).startswith("(pose ")
    assert to_string(goto.args[0]).startswith("(a location (pose (")          # the base pose it resolved to
    pick = next(n for n in result.result.tasks.root.walk() if n.name == "pick" and n.status == "succeeded")
    assert "(name " in to_string(pick.args[0]) and "(pose (" in to_string(pick.args[0])
    place = next(n for n in result.result.tasks.root.walk() if n.name == "place" and n.status == "succeeded")
    assert to_string(place.args[1]).startswith("(a location (pose (")


def test_max_rejections_is_configurable(world):
    program = "(reference (a location (on (an object (type tray)))) (an object (name cup-1)))"
    assert project_forms(read_all(program), world, RunSettings(max_rejections=30))[0].failure is None
    result, _ = project_forms(read_all(program), world, RunSettings(max_rejections=0))
    assert result.failure.type.name == "desig-not-resolved"


def test_perceive_returns_the_resolved_designator(world):
    result, _ = run(world, "(perceive (an object (type cup) (color green)))")
    assert to_string(result.result.value).startswith("(an object (type cup) (color green) (name cup-2) (pose (")


def _reference_path(start, goal, obstacles, bounds):
    """The visibility-graph search as it was written before the corner graph was precomputed."""
    import heapq

    from semplan.world.spatial.navigation import _free

    if any(r.contains(start) or r.contains(goal) for r in obstacles):
        return None
    if _free(start, goal, obstacles):
        return [start, goal]
    nodes = [start, goal] + [c for r in obstacles for c in r.corners()
                             if not any(o.contains(c) for o in obstacles)
                             and bounds.x0 <= c[0] <= bounds.x1 and bounds.y0 <= c[1] <= bounds.y1]
    dist, prev, heap, done = {0: 0.0}, {}, [(0.0, 0)], set()
    while heap:
        d, i = heapq.heappop(heap)
        if i in done:
            continue
        done.add(i)
        if i == 1:
            break
        for j in range(len(nodes)):
            if j in done or j == i or not _free(nodes[i], nodes[j], obstacles):
                continue
            nd = d + math.dist(nodes[i], nodes[j])
            if nd < dist.get(j, math.inf):
                dist[j], prev[j] = nd, i
                heapq.heappush(heap, (nd, j))
    if 1 not in dist:
        return None
    path, k = [goal], 1
    while k != 0:
        k = prev[k]
        path.append(nodes[k])
    return path[::-1]


@given(st.lists(st.tuples(st.floats(-3, 3), st.floats(-2, 2), st.floats(0.2, 1.5), st.floats(0.2, 1.5)),
                min_size=1, max_size=4),
       st.tuples(st.floats(-3.9, 3.9), st.floats(-2.9, 2.9)), st.tuples(st.floats(-3.9, 3.9), st.floats(-2.9, 2.9)))
def test_paths_with_the_precomputed_corner_graph_are_the_same_paths(boxes, start, goal):
    from semplan.world.spatial.navigation import corner_graph

    obstacles = [Rect(x, y, x + w, y + h) for x, y, w, h in boxes]
    bounds = Rect(-4, -3, 4, 3)
    graph = corner_graph(obstacles, bounds)
    assert shortest_path(start, goal, obstacles, bounds, graph) == _reference_path(start, goal, obstacles, bounds)


# -- objects described by where they stand ----------------------------------------------------------------

def test_an_object_described_by_where_it_stands_is_what_stands_there_now(world):
    program = """
      (defvar *cup* (an object (name cup-2)))
      (defvar *tray* (an object (type tray)))
      (go-to (a location (near *cup*))) (pick *cup*)
      (go-to (a location (near *tray*)))
      (place *cup* (a location (on *tray*)))
      (list (an object (type cup) (on (an object (type tray))))
            (an object (type cup) (color yellow) (on (an object (type table) (name source-table))))
            (an object (type table) (with (an object (type tray)))))"""
    result, projection = run(world, program)
    assert result.failure is None, result.failure
    names = [projection.resolution.resolve_object(d).name for d in result.result.value]
    assert names == ["cup-2", "cup-4", "source-table"]   # the cup put on the tray; the tray's table
    # on the table through the tray that carries it, and not on a table it does not stand on
    assert {"tray", "source-table"} <= world.resting_on("cup-2")
    gone = run(world, "(perceive (an object (type cup) (on (an object (name destination-table)))))")[0]
    assert gone.failure is not None and gone.failure.type.name == "perception-object-not-found"
    assert "no visible object matches" in gone.failure.message


def test_a_place_beside_something_is_drawn_from_that_side_only(world):
    from semplan.lisp import Designator, Symbol
    from semplan.world.simulation.projection import Projection
    from semplan.world.spatial.locations import on_side, placement_generator

    tray = Designator("an", Symbol("object"), ((Symbol("type"), Symbol("tray")),))
    viewer = world.scene.robot.start[2]
    for side in ("leftof", "rightof", "infront", "behind"):
        res = Projection(world, 0).resolution
        (tx, ty, _), _ = world.pose(world.bodies["tray"].id)
        where = Designator("a", Symbol("location"), ((Symbol(side), tray),))
        samples = [s for _, s in zip(range(5), placement_generator(res, where, world.bodies["cup-1"]))]
        assert samples and all(on_side(side, x - tx, y - ty, viewer) for x, y, _, _ in samples), side
    # seed 0 leaves a strip 0.2 m wide right of the tray, which 30 draws over the whole table missed
    result = run_semspec_sentence(world, "put the red cup to the right of the tray", seed=0)
    assert result.success and result.instruction.met


def run_semspec_sentence(world, said, seed):
    from semplan.language import parse
    from semplan.pipeline.single import run as run_semspec

    (s,) = parse(said, scene=world.scene)
    return run_semspec(s, world=world, seed=seed)


def test_an_object_taken_from_somewhere_is_still_the_one_from_there_while_held(world):
    program = """
      (defvar *cup* (an object (name cup-1)))
      (defvar *tray* (an object (type tray)))
      (go-to (a location (near *cup*))) (pick *cup*)
      (go-to (a location (near *tray*)))
      (place *cup* (a location (on *tray*)))
      (pick *cup*)
      (list (an object (type cup) (color red) (on *tray*))
            (an object (type cup) (color red) (on (an object (type table) (name destination-table)))))"""
    result, projection = run(world, program)
    assert result.failure is None, result.failure
    taken, elsewhere = result.result.value
    assert projection.resolution.resolve_object(taken).name == "cup-1"      # in the hand, from the tray
    assert projection.resolution.matching(elsewhere) == []                  # it was not taken from there
    said = "put the red cup on the tray, then take the red cup from the tray and put it on the dining table"
    run_ = run_semspec_sentence(world, said, seed=0)
    assert run_.success and run_.instruction.met
