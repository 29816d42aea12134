"""End to end: the shipped rules turn the paper's semspecs into programs that run."""

from pathlib import Path

import pytest

import semplan
from semplan.lisp import to_string
from semplan.pipeline.settings import RunSettings
from semplan.pipeline.single import ProgramError, prepare, project
from semplan.rules import print_listing
from semplan.semspec import read_semspec_file
from semplan.world import World, load_scene

EXAMPLES = Path(__file__).parent.parent / "examples"


@pytest.fixture(scope="module")
def world():
    w = World(load_scene("kitchen"))
    yield w
    w.close()


def prepared(world, name):
    return prepare(read_semspec_file(EXAMPLES / name), world.scene)


def test_tray_program_has_the_papers_failure_handling(world):
    p = prepared(world, "set-table-for-four-tray.semspec")
    listing = print_listing(p.program, p.prelude, width=1000)
    assert "(defun use-tray (&key actee placement action) (with-failure-handling ((container-full (n)" in listing
    assert "(with-failure-handling ((desig-not-resolved (e) (fetch (tray)) (fail container-full picked)))" in listing
    assert "(defun transport* (obj loc) (use-tray :actee obj :placement loc :action (lambda (ob lc) " \
           "(transport ob lc :precede find-pick :follow place-objects))))" in listing
    assert [s.phase for s in p.interpretation.steps] == ["idiom", "fusion", "fusion", "fusion", "execution"]


def test_tray_reaches_the_goal_for_95_of_100_seeds(world):
    p = prepared(world, "set-table-for-four-tray.semspec")
    results = [project(p, world, RunSettings(seed=s)) for s in range(100)]
    reached = [r for r in results if r.success and r.goal_reached]
    assert len(reached) >= 95, [r.failure.describe() for r in results if not r.success]
    assert all(sum(r.metrics.tray_loads) == 4 for r in reached)
    two_trips = next(r for r in reached if len(r.metrics.tray_loads) == 2)
    handled = [n for n in two_trips.result.tasks.root.walk() if n.kind == "handler"]
    assert any(n.name == "handle container-full" and n.status == "succeeded" for n in handled)
    assert all(len(r.metrics.tray_loads) == 1 for r in reached if r.metrics.tray_loads == [4])


def test_without_the_tray_one_pick_and_one_place_per_cup(world):
    p = prepared(world, "set-table-for-four.semspec")
    for seed in range(5):
        r = project(p, world, RunSettings(seed=seed))
        assert r.success and r.goal_reached
        assert (r.metrics.picks, r.metrics.places, r.metrics.tray_loads) == (4, 4, [])


def test_for_two_moves_two_cups(world):
    r = project(prepared(world, "set-table-for-two-tray.semspec"), world, RunSettings(seed=1))
    assert r.success and r.goal == (2, 4)
    assert sum(r.metrics.tray_loads) == 2
    placed = {o for o, _ in r.metrics.grasps if o.startswith("cup")}
    assert placed == {"cup-1", "cup-2"}


def test_set_the_table_means_the_whole_table_set(world):
    r = project(prepared(world, "set-table.semspec"), world, RunSettings(seed=2))
    assert r.success and r.goal == (4, 4)


def test_gently_rebinds_grasp_strength(world):
    gentle = project(prepared(world, "set-table-for-four-gently.semspec"), world, RunSettings(seed=3))
    plain = project(prepared(world, "set-table-for-four.semspec"), world, RunSettings(seed=3))
    assert gentle.success and plain.success
    assert {s for _, s in gentle.metrics.grasps} == {0.5}
    assert {s for _, s in plain.metrics.grasps} == {1.0}


def test_max_tray_load_parameter(world):
    p = prepared(world, "set-table-for-four-tray.semspec")
    for seed in range(4):
        r = project(p, world, RunSettings(seed=seed, params={"max-tray-load": 1}))
        assert r.success and r.metrics.tray_loads == [1, 1, 1, 1]
    with pytest.raises(ProgramError, match="reads no \\*colour\\*"):
        project(p, world, RunSettings(seed=0, params={"colour": 2}))
    stuck = project(p, world, RunSettings(seed=0, params={"max-tray-load": 0}))
    assert stuck.failure.type.name == "manipulation-failure"


def test_python_api_accepts_semspecs_text_and_paths():
    text = (EXAMPLES / "set-table-for-two-tray.semspec").read_text()
    a = semplan.run(read_semspec_file(EXAMPLES / "set-table-for-two-tray.semspec"), scene="kitchen", seed=4)
    b = semplan.run(text.split("\n", 1)[1], seed=4)
    c = semplan.run(EXAMPLES / "set-table-for-two-tray.semspec", seed=4, params={"max-tray-load": 2})
    assert a.to_json()["distance"] == b.to_json()["distance"] == c.to_json()["distance"]
    assert a.to_json()["program"].startswith("[(:fn . (defun perform (objects places)")
    program = semplan.run(EXAMPLES / "set-table-tray.lisp", seed=4)
    assert program.success and "program" not in program.to_json()
    assert to_string(a.result.value) != ""
