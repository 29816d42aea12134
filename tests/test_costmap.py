"""Base poses resolved as costmaps (best first, deterministic), go-to that does not drive when it
need not, the paper's tray (three at most, three sometimes), tray-full only from the tray, go-arounds."""

import json
from collections import Counter
from pathlib import Path

import pytest
from typer.testing import CliRunner

from semplan.cli import app
from semplan.lisp import Designator, Symbol, failure, read_all
from semplan.pipeline.projecting import project_forms
from semplan.pipeline.settings import RunSettings
from semplan.pipeline.single import run as run_semspec
from semplan.world import World, load_scene
from semplan.world.scene import SceneError, parse_scene
from semplan.world.simulation.projection import Projection
from semplan.world.simulation.world import yaw_quat
from semplan.world.spatial.costmap import BaseCosts, base_generator
from semplan.world.spatial.locations import placement_generator
from semplan.world.spatial.navigation import Rect
from semplan.world.spatial.paths import go_arounds, side_of

runner = CliRunner()
TRAY = ("[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 4)]) "
        "(:manner . [(:affectingspatialaction . use) (:actee . tray)])]")


@pytest.fixture(scope="module")
def world():
    w = World(load_scene("kitchen"))
    yield w
    w.close()


def cup(name="cup-1"):
    return Designator("an", Symbol("object"), ((Symbol("type"), Symbol("cup")), (Symbol("name"), Symbol(name))))


def near(*targets):
    value = targets[0] if len(targets) == 1 else tuple(targets)
    return Designator("a", Symbol("location"), ((Symbol("near"), value),))


def on_tray():
    tray = Designator("an", Symbol("object"), ((Symbol("type"), Symbol("tray")),))
    return Designator("a", Symbol("location"), ((Symbol("on"), tray),))


def test_go_to_a_location_already_satisfied_does_not_move(world):
    result, proj = project_forms(read_all("(go-to (a location (near (an object (name cup-1)))))"
                                          "(go-to (a location (near (an object (name cup-1)))))"), world, RunSettings(seed=3))
    assert result.failure is None
    assert result.metrics.navigations == 1        # the second go-to is satisfied where the robot stands
    assert len(result.metrics.path) >= 2
    moved = result.metrics.distance
    result, proj = project_forms(read_all("(go-to (a location (near (an object (name cup-1)))))"), world, RunSettings(seed=3))
    assert result.metrics.distance == pytest.approx(moved)


def test_base_poses_come_best_first_by_driving_distance(world):
    for seed in range(4):
        proj = Projection(world, seed).resolution
        start = world.robot.pose[:2]
        costs = BaseCosts(candidates=8, drive_weight=100.0, target_weight=0.0)
        poses = [s for _, s in zip(range(8), base_generator(proj, near(cup("cup-2")), costs))]
        drives = [world.drive.distance(start, s[:2]) for s in poses]
        assert len(poses) >= 2
        assert drives[0] == pytest.approx(min(drives))   # the batch is ranked, not "the first sample"


def test_more_candidates_drive_less_than_the_first_valid_sample(world):
    def drive(candidates):
        total = 0.0
        for seed in range(6):
            proj = Projection(world, seed).resolution
            start = world.robot.pose[:2]
            s = next(base_generator(proj, near(cup("cup-3")), BaseCosts(candidates=candidates)))
            total += world.drive.distance(start, s[:2])
        return total
    assert drive(10) < drive(1)


def test_resolution_is_deterministic_for_a_seed(world):
    def poses(seed):
        proj = Projection(world, seed).resolution
        return [s for _, s in zip(range(5), base_generator(proj, near(cup("cup-1"), cup("cup-2")), BaseCosts()))]
    assert poses(7) == poses(7)
    assert poses(7) != poses(8)


def test_a_pose_serving_more_targets_ranks_first(world):
    proj = Projection(world, 2).resolution
    first = next(base_generator(proj, near(cup("cup-1"), cup("cup-2")), BaseCosts()))
    robot = world.robot
    both = [robot.reachable_from((first[0], first[1], first[3]), world.grasp_point(world.bodies[n].id))
            for n in ("cup-1", "cup-2")]
    assert both[0]
    # whenever some candidate of the batch reaches both cups, the chosen one does
    proj = Projection(world, 2).resolution
    batch = [s for _, s in zip(range(10), base_generator(proj, near(cup("cup-1"), cup("cup-2")), BaseCosts()))]
    any_both = any(robot.reachable_from((s[0], s[1], s[3]), world.grasp_point(world.bodies["cup-2"].id))
                   for s in batch)
    assert both[1] or not any_both


def test_a_base_location_near_an_object_described_by_where_it_stands_is_near_that_object(world):
    described = ("(go-to (a location (near (an object (type cup) (color blue) "
                 "(on (an object (type table) (name source-table)))))))")
    result, proj = project_forms(read_all(described), world, RunSettings(seed=5))
    assert result.failure is None, result.failure
    pose = proj.world.robot.pose
    named, proj = project_forms(read_all("(go-to (a location (near (an object (name cup-3)))))"), world, RunSettings(seed=5))
    assert named.failure is None and proj.world.robot.pose == pose    # the blue cup's base pose
    # only a location's own (on ...) is standing on something
    on = project_forms(read_all("(go-to (a location (on (an object (name source-table)))))"), world, RunSettings(seed=5))[0]
    assert on.failure.type.name == "designator-error" and "cannot stand on" in on.failure.message


def test_grasping_an_object_described_by_where_it_stands_holds_it():
    result = runner.invoke(app, ["run", "grasp the blue cup on the kitchen table", "--json", "--seeds", "2"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["success"] and data["grasps"][0]["object"] == "cup-3"
    assert data["instruction_goal"] == {"satisfied": 1, "total": 1, "unmet": []}


def test_bad_base_cost_parameters_are_named_failures():
    for value in (0, -1, "x"):
        with pytest.raises(Exception) as e:
            BaseCosts.read({Symbol("*base-candidates*"): value if value != "x" else Symbol("x")})
        assert "base-candidates" in e.value.message
    assert BaseCosts.read({Symbol("*drive-weight*"): 2}).drive_weight == 2


def test_base_parameters_come_from_the_scene_and_param_overrides_them(world):
    assert world.scene.settings["base-candidates"] == 10
    result = run_semspec(TRAY, world=world, seed=1, params={"base-candidates": "0"})
    assert result.failure is not None and result.failure.type.name == "type-error"
    one = run_semspec(TRAY, world=world, seed=1, params={"base-candidates": "1"})
    ten = run_semspec(TRAY, world=world, seed=1)
    assert one.metrics.distance != ten.metrics.distance


def _capacity(world, seed):
    proj = Projection(world, seed).resolution
    n = 0
    for name in ("cup-1", "cup-2", "cup-3", "cup-4"):
        body = world.bodies[name]
        s = next(placement_generator(proj, on_tray(), body), None)
        if s is None:
            break
        world.set_pose(body.id, proj.carrying.rest_pose(body, s), yaw_quat(s[3]))
        proj.state.attached[name] = "tray"
        n += 1
    return n


def test_the_kitchen_tray_holds_three_at_most_and_three_only_sometimes(world):
    counts = Counter(_capacity(world, seed) for seed in range(300))
    assert counts[4] == 0
    assert counts[3] > 0
    assert counts[2] > counts[3]


def test_natural_tray_runs_never_carry_four(world):
    loads = []
    for seed in range(30):
        result = run_semspec(TRAY, world=world, seed=seed)
        loads.extend(result.metrics.tray_loads)
    assert loads and max(loads) <= 3
    assert 4 not in loads


def test_a_failed_drive_while_holding_a_cup_is_not_tray_full(world, monkeypatch):
    """Seeds 102 and 115: pick-place's fallback found no base pose while a cup was held; the
    plan read that as "tray full" and tried to fetch the tray with a full gripper."""
    original_go_to, original_place = Projection.go_to, Projection.place
    placed = {"n": 0}

    def go_to(self, location, manner):
        if self.state.held is not None and self.state.held.startswith("cup"):
            raise failure("desig-not-resolved", location, message="test: no base pose")
        return original_go_to(self, location, manner)

    def place(self, obj, location, manner):
        target = location.get("on")
        if isinstance(target, Designator) and placed["n"] == 0:
            placed["n"] += 1   # the first on-tray place is out of reach: pick-place drives
            raise failure("manipulation-pose-unreachable", location, message="test: out of reach")
        return original_place(self, obj, location, manner)

    monkeypatch.setattr(Projection, "go_to", go_to)
    monkeypatch.setattr(Projection, "place", place)
    result = run_semspec(TRAY, world=world, seed=4)
    assert result.failure is not None
    assert result.failure.type.name == "object-not-loaded"
    names = json.dumps(result.result.tasks.root.to_json())
    assert "handle container-full" not in names and "gripping-failed" not in names


def test_go_arounds_are_counted_from_the_path():
    table = Rect(0.85, -0.5, 2.35, 0.5)
    assert side_of(table, (1.5, -0.8)) == "-" and side_of(table, (1.5, 0.8)) == "+"
    assert side_of(table, (0.5, 0.0)) == "end" and side_of(table, (-1.5, 0.0)) is None
    around = [(1.5, -0.8), (0.5, -0.8), (0.5, 0.8), (1.5, 0.8)]
    assert go_arounds(around, table) == 1
    assert go_arounds(around + around[::-1], table) == 2
    # arriving at the far side from elsewhere is not going around
    assert go_arounds([(-1.6, -0.8), (0.5, 0.8), (1.5, 0.8), (-1.6, 0.8), (1.5, -0.8)], table) == 0


def test_a_2_2_run_does_not_go_around_the_destination_table_and_a_3_1_run_does(world):
    seen = {}
    for seed in range(100):
        result = run_semspec(TRAY, world=world, seed=seed)
        if result.goal_reached:
            pattern = "+".join(map(str, result.metrics.tray_loads))
            seen.setdefault(pattern, []).append(result.metrics.go_arounds["destination-table"])
        if 1 in seen.get("3+1", []) and len(seen.get("2+2", [])) >= 10:
            break
    assert max(seen["2+2"]) == 0
    assert "3+1" in seen and 1 in seen["3+1"]


def test_scene_settings_and_parameter_references():
    text = """
parameters: {size: 1.5}
settings: {base-candidates: 4, drive-weight: size}
room: {x: [-2, 2], y: [-2, 2]}
furniture:
  - {name: t, model: table/table.urdf, pose: [0, 0, 0], scale: size}
objects: []
robot: {model: franka_panda/panda.urdf, start: [0, -1.2, 1.57]}
"""
    scene = parse_scene(text, "s.yaml")
    assert scene.settings == {"base-candidates": 4, "drive-weight": 1.5}
    assert scene.furniture[0].scale == 1.5
    with pytest.raises(SceneError, match=r"s.yaml:3:\d+: settings.x: expected a number, a name or true/false, got a list"):
        parse_scene(text.replace("settings: {base-candidates: 4, drive-weight: size}",
                                 "settings: {base-candidates: 4, x: [1, 2]}"), "s.yaml")
    with pytest.raises(SceneError, match="parameters.size: expected a number, got big"):
        parse_scene(text, "s.yaml", overrides={"size": "big"})
    with pytest.raises(SceneError, match=r"furniture\[0\].scale"):
        parse_scene(text.replace("scale: size", "scale: sizes"), "s.yaml")


def test_scene_models_are_found_next_to_the_scene(world):
    assert world.scene.model_path("models/serving-tray.urdf").endswith("scenes/models/serving-tray.urdf")
    assert world.scene.model_path("table/table.urdf") == "table/table.urdf"


def test_explore_varies_a_scene_parameter(tmp_path):
    spec = tmp_path / "tray.semspec"
    spec.write_text(TRAY)
    db = f"sqlite:///{tmp_path / 'runs.sqlite'}"
    result = runner.invoke(app, ["explore", str(spec), "--runs", "2", "--vary", "tray-scale=0.9,1.2", "--db", db,
                                 "--json"])
    assert result.exit_code == 0, result.output
    summary = json.loads(result.output)
    assert {c["value"] for c in summary["contrast_by_param"]} == {0.9, 1.2}
    assert summary["runs"] == 4
    bad = runner.invoke(app, ["explore", str(spec), "--runs", "1", "--vary", "tray-scale=0.9,abc", "--db", db])
    assert bad.exit_code == 2 and "tray-scale" in bad.output


def test_demo_prints_table_1_the_comparison_the_baseline_and_the_follow_up(tmp_path):
    db = f"sqlite:///{tmp_path / 'demo.sqlite'}"
    result = runner.invoke(app, ["demo", "--runs", "4", "--follow-up", "2", "--workers", "1", "--db", db,
                                 "--plot", str(tmp_path / "demo.png"), "--report", str(tmp_path / "demo.html")])
    assert result.exit_code == 0, result.output
    for text in ("Table 1", "paper", "2+2 against 3+1", "no-tray baseline", "loads of four: 0",
                 "ways to set the table", "best found", f"wrote {tmp_path / 'demo.html'}: the natural runs"):
        assert text in result.output
    assert (tmp_path / "demo.png").exists() and "Table 1" in (tmp_path / "demo.html").read_text()
    bad_report = runner.invoke(app, ["demo", "--runs", "2", "--db", db, "--report", str(tmp_path / "no" / "r.html")])
    assert bad_report.exit_code == 2 and "does not exist" in bad_report.output
    for bad in (["--runs", "0"], ["--follow-up", "-1"], ["--workers", "0"]):
        result = runner.invoke(app, ["demo", *bad, "--db", db])
        # click's wording ("0 is not in the range x>=1"); typer 0.29 said "greater than or equal"
        assert result.exit_code == 2 and any(w in result.output for w in ("at least", "greater than or equal",
                                                                          "not in the range"))


def test_demo_follows_the_scene_it_is_given(tmp_path):
    """Nothing in the demo is the kitchen's: a scene with the tables farther apart gives other tables."""
    from importlib import resources

    text = (resources.files("semplan") / "data" / "scenes" / "kitchen.yaml").read_text()
    far = tmp_path / "far.yaml"
    far.write_text(text.replace("pose: [1.6, 0.0, 0.0]", "pose: [2.6, 0.0, 0.0]"))
    outputs = []
    for scene in ("kitchen", str(far)):
        db = f"sqlite:///{tmp_path / (Path(scene).stem + '.sqlite')}"
        result = runner.invoke(app, ["demo", "--runs", "3", "--follow-up", "0", "--workers", "1", "--scene", scene,
                                     "--db", db, "--plot", str(tmp_path / "p.png"), "--report", str(tmp_path / "r.html")])
        assert result.exit_code == 0, result.output
        outputs.append(result.output.split("the paper's comparison")[0])
    assert outputs[0] != outputs[1]
    bad = runner.invoke(app, ["demo", "--scene", str(tmp_path / "missing.yaml"), "--db", "sqlite://"])
    assert bad.exit_code == 2 and "missing.yaml" in bad.output
