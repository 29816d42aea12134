"""The benchmarks' code computes the figures their targets judge (small counts; no timing is asserted:
performance is measured by the benchmarks, never by tests), and their scripts refuse bad counts."""

import itertools
import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from semplan.bench import cups, home, speedup, targets
from semplan.bench.figures import SEMSPEC, TARGETS
from semplan.experiment.worker import Spec, Worker
from semplan.world import World, load_scene

BENCHMARKS = Path(__file__).parent.parent / "benchmarks"


def test_a_target_names_the_figure_it_judges_and_says_met_or_not_met():
    figures = {"floor_ratio": 1.97, "speedup_share_of_ceiling": 0.94, "ratio_16_to_4": 4.4}
    judged = targets.judge(figures, {k: TARGETS[k] for k in ("floor_ratio", "speedup_1_to_2", "ratio_16_to_4")})
    assert judged["floor_ratio"] == {"figure": "floor_ratio", "value": 1.97,
                                     "target": "<= 2.0x the PyBullet floor (no regression)", "met": True}
    assert judged["speedup_1_to_2"]["figure"] == "speedup_share_of_ceiling"
    assert judged["speedup_1_to_2"]["met"] is False                        # 0.94 < 0.95
    assert judged["ratio_16_to_4"]["met"] is True                          # the bound itself is within it
    assert not TARGETS["floor_ratio"].met({"floor_ratio": 2.01})
    assert TARGETS["speedup_1_to_2"].met({"speedup_share_of_ceiling": 0.95})
    assert not targets.below("x", 5.0, "< 5").met({"x": 5.0}) and targets.below("x", 5.0, "< 5").met({"x": 4.9})
    assert (targets.verdict(True), targets.verdict(False)) == ("met", "not met")


def test_the_share_of_the_ceiling_is_the_speed_up_over_it():
    assert speedup.share_of_ceiling(1.71, 1.80) == pytest.approx(0.95)
    with pytest.raises(ValueError):
        speedup.share_of_ceiling(1.5, 0.0)


def test_the_speed_up_is_measured_with_its_ceiling_in_the_same_call(tmp_path, monkeypatch):
    """The co-running rounds first, then the explorations on 1 and 2 workers; the share is computed
    from those two figures (whatever their values on a busy machine)."""
    order = []
    real_corunning, real_explore = speedup.corunning, speedup.explore
    monkeypatch.setattr(speedup, "corunning", lambda *a, **k: order.append("corunning") or real_corunning(*a, **k))
    monkeypatch.setattr(speedup, "explore",
                        lambda spec, runs, **k: order.append(f"explore {k['workers']}") or real_explore(spec, runs, **k))
    worker = Worker(Spec(SEMSPEC, "semspec"))
    try:
        result = speedup.speedup_against_ceiling(worker, 2, tmp_path, seeds=[0], rounds=1, pairs=1)
    finally:
        worker.close()
    assert order == ["corunning", "explore 1", "explore 2"]
    shared = result["corunning"]
    assert result["speedup_ceiling"] == shared["speedup_ceiling"] == pytest.approx(2 / shared["slowdown"])
    assert result["share_of_ceiling"] == pytest.approx(result["speedup"] / result["speedup_ceiling"])
    assert result["share_of_ceiling_after_start"] == pytest.approx(result["speedup_after_start"]
                                                                   / result["speedup_ceiling"])
    assert result["runs"] == 2 and result["pairs"] == 1
    assert result["runs_per_s_1_worker"] > 0 and result["runs_per_s_2_workers"] > 0
    for bad in ({"runs": 1}, {"pairs": 0}):
        with pytest.raises(ValueError):
            speedup.worker_speedup(Spec(SEMSPEC, "semspec"), **{"runs": 2, "pairs": 1, **bad}, folder=tmp_path)


def test_the_16_cup_figures_are_ratios_of_the_same_seeds_medians():
    """One seed each: the ratios are the 16-cup kitchens' times over the 4-cup one's, the navigations
    counted per cup."""
    result = cups.measure_cups(SEMSPEC, [0], [0])
    assert result["seeds"] == [0] and result["floor_seeds"] == [0]
    for name in ("grown", "crowded"):
        assert result[f"{name}_to_four"] == pytest.approx(result[f"{name}_run_ms"] / result["four_run_ms"])
        assert result[f"{name}_floor_to_four"] == pytest.approx(result[f"{name}_floor_ms"] / result["four_floor_ms"])
        assert result[f"{name}_reached_goal"] in (0, 1)
    assert result["four_navigations_per_cup"] * 4 == int(result["four_navigations_per_cup"] * 4)
    assert result["grown_navigations_per_cup"] * 16 == int(result["grown_navigations_per_cup"] * 16)
    assert cups.median_ratio([1.0, 3.0, 9.0], [2.0, 1.0, 1.0]) == 3.0
    with pytest.raises(ValueError):
        cups.compare_cups({}, [], [0])
    with pytest.raises(ValueError):
        cups.sixteen_cups("[(:actee . table)]")


def _goal_spacing(world: World) -> float:
    """The smallest distance between two goal places."""
    places = [world.locations[g.location].pose for g in world.scene.goal]
    return min(math.dist(a[:2], b[:2]) for a, b in itertools.combinations(places, 2))


def _cup_area(scene) -> float:
    (x0, x1), (y0, y1) = next(o.region for o in scene.objects if o.type == "cup")
    return (x1 - x0) * (y1 - y0)


def test_the_apartment_is_judged_per_basic_action_on_the_kitchen_s_seeds():
    result = home.measure_home(SEMSPEC, [0])
    assert result["seeds"] == [0] and result["home_reached_goal"] in (0, 1)
    assert result["home_to_kitchen_per_action"] == pytest.approx(result["home_action_ms"] / result["kitchen_action_ms"])
    assert home.actions({"navigations": 2, "picks": 1, "places": 1, "events": [{"kind": "perceived"}]}) == 5
    with pytest.raises(ValueError):
        home.compare_home(None, None, [])


def test_the_grown_kitchen_holds_16_cups_as_the_kitchen_holds_4():
    """Same spacing of goal places, same area of table per cup, the same table height; the kitchen
    with 16 cups is crowded by comparison."""
    kitchen, grown, crowded = (World(load_scene(*a), visuals=False) for a in
                               (("kitchen",), (cups.GROWN_SCENE,), ("kitchen", {"cups": 16})))
    try:
        assert len(grown.scene.goal) == 16 and len(kitchen.scene.goal) == 4
        assert _goal_spacing(grown) == pytest.approx(_goal_spacing(kitchen))
        assert _goal_spacing(crowded) < 0.6 * _goal_spacing(kitchen)
        assert _cup_area(grown.scene) / 16 == pytest.approx(_cup_area(kitchen.scene) / 4)
        top = kitchen.top(kitchen.bodies["source-table"].id)
        assert grown.top(grown.bodies["source-table"].id) == pytest.approx(top)
        assert grown.top(grown.bodies["destination-table"].id) == pytest.approx(top)
        grown.reset(0)   # every cup finds room on its table
    finally:
        for w in (kitchen, grown, crowded):
            w.close()


@pytest.mark.parametrize("script, args", [
    ("bench_floor.py", ["--seeds", "0"]), ("bench_cups.py", ["--floor-seeds", "x"]),
    ("bench_speedup.py", ["--runs", "1"]), ("bench_speedup.py", ["--pairs", "-2"]),
    ("bench_projection.py", ["--runs", "0"]), ("bench_corunning.py", ["--rounds", "1.5"]),
    ("bench_pipeline.py", ["--runs"]), ("bench_reach.py", ["--runs", "-1"]), ("bench_lisp.py", ["--seeds", "3"]),
    ("bench_home.py", ["--seeds", "0"]),
])
def test_a_benchmark_refuses_a_bad_count_with_exit_status_2(script, args):
    done = subprocess.run([sys.executable, str(BENCHMARKS / script), *args], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 2, done.stderr
    assert f"{script}: error: " in done.stderr and "Traceback" not in done.stderr


def test_the_floor_benchmark_says_whether_its_ratio_is_within_the_bound():
    done = subprocess.run([sys.executable, str(BENCHMARKS / "bench_floor.py"), "--seeds", "1", "--json"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    figures = json.loads(done.stdout)
    judged = figures["targets"]["floor_ratio"]
    assert judged["value"] == figures["ratio"] and judged["met"] == (figures["ratio"] <= 2.0)
