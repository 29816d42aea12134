"""Explorations: statistics, the trace store, resume, workers, executors, parameters."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from semplan.cli import app
from semplan.experiment import Spec, explore, stats
from semplan.experiment.worker import Job, Worker
from semplan.lisp import to_string
from semplan.pipeline import single
from semplan.pipeline.settings import RunSettings
from semplan.plan.tasks import to_data
from semplan.traces import TraceStore, packing
from semplan.traces.store import task_rows

EXAMPLES = Path(__file__).parent.parent / "examples"
TRAY = (EXAMPLES / "set-table-for-four-tray.semspec").read_text()
runner = CliRunner()


def spec():
    return Spec(TRAY, "semspec")


# -- statistics against hand-computed values --------------------------------------------------------

def test_table_1_grouping_and_statistics():
    rows = [{"pattern": "2+2", "distance": d, "goal_reached": True} for d in (17.0, 18.0, 19.0)]
    rows += [{"pattern": "3+1", "distance": d, "goal_reached": True} for d in (20.0, 22.0)]
    rows += [{"pattern": "3+1", "distance": 99.0, "goal_reached": False}]   # not counted
    table = {r["pattern"]: r for r in stats.by_pattern(rows)}
    assert table["2+2"] == {"pattern": "2+2", "count": 3, "mean": 18.0, "stdev": 1.0, "min": 17.0, "max": 19.0}
    assert table["3+1"]["count"] == 2 and table["3+1"]["mean"] == 21.0
    assert table["3+1"]["stdev"] == pytest.approx(2 ** 0.5)
    assert [r["pattern"] for r in stats.by_pattern(rows)] == ["2+2", "3+1"]


def test_welch_t_test_against_a_hand_computed_value():
    a, b = [17.0, 18.0, 19.0], [20.0, 22.0]
    # t = (18 - 21) / sqrt(1/3 + 2/2) = -3 / sqrt(4/3)
    w = stats.welch(a, b)
    assert w["t"] == pytest.approx(-3 / (4 / 3) ** 0.5)
    assert 0 < w["p"] < 1
    assert stats.welch([1.0], b) == {"t": None, "p": None}


def test_by_param_picks_the_best_reliable_value():
    rows = [{"param": "k", "value": "1", "distance": d, "goal_reached": True} for d in (10.0, 11.0, 12.0)]
    rows += [{"param": "k", "value": "2", "distance": d, "goal_reached": True} for d in (20.0, 21.0, 22.0)]
    rows += [{"param": "k", "value": "3", "distance": 5.0, "goal_reached": ok} for ok in (True, False, False)]
    table, best = stats.by_param(rows, "k")
    assert best["value"] == 1   # 3 drives least, but reaches the goal only a third of the time
    two = next(t for t in table if t["value"] == 2)
    assert two["welch_vs_best"]["t"] == pytest.approx((11.0 - 21.0) / (2 / 3) ** 0.5)
    assert next(t for t in table if t["value"] == 3)["success_rate"] == pytest.approx(1 / 3)


# -- the store ------------------------------------------------------------------------------------------

def test_task_rows_match_the_runs_task_tree(tmp_path):
    worker = Worker(spec())
    try:
        record = worker.run(Job(3))
        result = single.project(worker.prepared, worker.world, RunSettings(seed=3))
    finally:
        worker.close()
    # one row per node, in the tree's order, with what the node holds
    nodes = list(result.result.tasks.root.walk())
    made = task_rows(result.result.tasks.root)
    assert len(made) == len(nodes) and any(n.failure is not None for n in nodes)
    for node, row in zip(nodes, made, strict=True):
        failure = node.failure.to_json() if node.failure is not None else None
        assert row == {"node": node.id, "parent": node.parent.id if node.parent else None, "name": node.name,
                       "kind": node.kind, "args": json.dumps([to_string(a) for a in node.args]),
                       "status": node.status, "failure": failure["type"] if failure else None,
                       "failure_args": json.dumps(failure["args"]) if failure else None,
                       "start": node.start, "end": node.end,
                       "arg_values": json.dumps([to_data(a) for a in node.args]),
                       "outcome": node.outcome, "steps": node.steps}
    store = TraceStore(f"sqlite:///{tmp_path / 'r.sqlite'}")
    key = store.create_exploration("spec", TRAY, "kitchen", {}, "null", 0, 1)
    run_id = store.save({**record, "exploration": key})
    rows = store.task_rows(run_id)
    assert len(rows) == len(packing.rows(record["tree"])) > 50
    by_node = {r["node"]: r for r in rows}
    assert by_node[0]["name"] == "top-level" and by_node[0]["parent"] is None
    handler = next(r for r in rows if r["name"] == "handle container-full" or r["kind"] == "handler")
    assert by_node[handler["parent"]]["node"] == handler["parent"]
    for r in rows:
        if r["parent"] is not None:
            parent = by_node[r["parent"]]
            assert parent["start"] < r["start"] and (r["end"] < parent["end"] or parent["end"] == -1)
    columns, data = store.query("SELECT COUNT(*) FROM events WHERE kind = 'on-tray'")
    assert data[0][0] == 4   # every cup went on the tray once
    # on SQLite the rows go straight through the driver: every column comes back as given
    for name in ("tasks", "events"):
        head, stored = store.query(f"SELECT * FROM {name} WHERE run_id = {run_id}")
        given = packing.rows(record["tree"]) if name == "tasks" else record[name]
        assert [{c: dict(zip(head, row, strict=True))[c] for c in given[0]} for row in stored] == given
    store.close()


def test_runs_are_made_with_what_they_reuse_out_of_the_collectors_way(tmp_path, monkeypatch):
    import gc

    from semplan.experiment.worker import frozen_heap
    assert gc.get_freeze_count() == 0
    with frozen_heap():
        frozen = gc.get_freeze_count()
        assert frozen > 0
        with frozen_heap():   # nested: the outer one decides
            assert gc.get_freeze_count() == frozen
        assert gc.get_freeze_count() == frozen
    assert gc.get_freeze_count() == 0   # the collector has it all back
    seen = []
    monkeypatch.setattr(Worker, "run", lambda self, job, run=Worker.run: seen.append(gc.get_freeze_count()) or run(self, job))
    explore(spec(), 2, workers=1, db=f"sqlite:///{tmp_path / 'f.sqlite'}")
    assert len(seen) == 2 and all(n > 0 for n in seen) and gc.get_freeze_count() == 0


def test_same_results_with_one_and_two_workers(tmp_path):
    one = explore(spec(), 6, seed=10, workers=1, db=f"sqlite:///{tmp_path / 'one.sqlite'}")
    two = explore(spec(), 6, seed=10, workers=2, db=f"sqlite:///{tmp_path / 'two.sqlite'}")
    key = ["seed", "distance", "pattern", "navigations", "picks", "places", "goal_satisfied", "failure_type"]
    assert [[r[k] for k in key] for r in one.rows] == [[r[k] for k in key] for r in two.rows]
    assert [r["seed"] for r in one.rows] == list(range(10, 16))


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="workers are forked from the loaded scene on Linux only")
def test_pool_workers_start_from_the_scene_the_parent_loaded(tmp_path, monkeypatch):
    """Forked workers get a copy of the parent's loaded scene and prepared program: one world is
    loaded in all (in the parent), and the records are those of one worker."""
    import semplan.pipeline.worlds as worker_module  # the one place worlds are opened

    log = tmp_path / "loads"
    real = worker_module.World

    def logged(*args, **kwargs):
        with open(log, "a") as f:
            f.write(f"{os.getpid()}\n")
        return real(*args, **kwargs)

    monkeypatch.setattr(worker_module, "World", logged)   # inherited by the forked workers
    e = explore(spec(), 4, seed=3, workers=2, db=f"sqlite:///{tmp_path / 'p.sqlite'}")
    assert log.read_text().split() == [str(os.getpid())]
    assert sorted(r["seed"] for r in e.rows) == [3, 4, 5, 6] and all(r["status"] == "ok" for r in e.rows)


def test_an_unexpected_error_is_recorded_and_the_exploration_goes_on(tmp_path, monkeypatch):
    import semplan.pipeline.single as run_module

    real = run_module.project

    def flaky(prepared, world, settings):
        if settings.seed == 2:
            raise RuntimeError("the simulator broke")
        return real(prepared, world, settings)

    monkeypatch.setattr(run_module, "project", flaky)
    e = explore(spec(), 4, workers=1, db=f"sqlite:///{tmp_path / 'e.sqlite'}")
    status = {r["seed"]: r["status"] for r in e.rows}
    assert status[2] == "error" and all(status[s] != "error" for s in (0, 1, 3))
    assert "the simulator broke" in next(r["error"] for r in e.rows if r["seed"] == 2)
    assert e.summary()["errors"] == 1


_POOL = None   # the pool of the test below, for its forked worker to find


def _send_half_a_result_and_die() -> None:
    """In a pool worker: start a result message on the pool's result pipe, then end mid-message."""
    import struct

    writer = _POOL._result_queue._writer
    os.write(writer.fileno(), struct.pack("!i", 1000) + b"x" * 10)   # 10 of the 1,000 bytes announced
    os._exit(1)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the worker finds the pool through fork")
def test_stopping_a_pool_whose_worker_died_mid_result_ends_its_manager_thread():
    """A worker ended while sending a result left the pool's manager thread waiting for the rest of the
    message, and the process hung at exit after the exploration was saved (SIGTERM, 1 stop in 15)."""
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor

    from semplan.experiment import exploration

    global _POOL
    pool = ProcessPoolExecutor(max_workers=1, mp_context=mp.get_context("fork"))
    _POOL = pool
    manager_writer = None
    try:
        future = pool.submit(_send_half_a_result_and_die)
        manager = pool._executor_manager_thread
        manager_writer = pool._result_queue._writer
        deadline = time.time() + 30
        while any(p.is_alive() for p in pool._processes.values()) and time.time() < deadline:
            time.sleep(0.05)
        time.sleep(0.2)   # the manager thread is in the half message now
        start = time.perf_counter()
        exploration._stop(pool)
        assert time.perf_counter() - start < 15
        manager.join(timeout=5)
        assert not manager.is_alive()
        assert future.done()
    finally:
        _POOL = None
        if manager_writer is not None and not manager_writer.closed:
            manager_writer.close()   # should the thread still wait, let it go: pytest must exit


def test_a_worker_that_dies_is_replaced(tmp_path, monkeypatch):
    marker = tmp_path / "died"
    real = Worker.run

    def dying(self, job):
        if job.seed == 3 and not marker.exists():
            marker.write_text("x")
            os._exit(1)
        return real(self, job)

    monkeypatch.setattr(Worker, "run", dying)   # inherited by the forked workers
    e = explore(spec(), 6, workers=2, db=f"sqlite:///{tmp_path / 'd.sqlite'}")
    assert marker.exists()
    assert sorted(r["seed"] for r in e.rows) == list(range(6))
    assert all(r["status"] != "error" for r in e.rows)


# -- through the CLI -----------------------------------------------------------------------------------

def _semplan(*args):
    """The installed console script of this environment."""
    return [str(Path(sys.executable).parent / "semplan"), *args]


def test_resume_after_a_killed_exploration_gives_the_uninterrupted_results(tmp_path):
    db = f"sqlite:///{tmp_path / 'k.sqlite'}"
    args = ["explore", str(EXAMPLES / "set-table-for-four-tray.semspec"), "--runs", "14", "--db", db, "--json"]
    started = args + ["--name", "killed"]
    proc = subprocess.Popen(_semplan(*started), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    deadline = time.time() + 120
    saved = 0
    while time.time() < deadline and proc.poll() is None:
        time.sleep(0.3)
        try:
            saved = TraceStore(db).query("SELECT COUNT(*) FROM runs")[1][0][0]
        except Exception:
            saved = 0
        if saved >= 3:
            break
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert 3 <= saved < 14
    resumed = runner.invoke(app, args + ["--resume", "killed"])
    assert resumed.exit_code == 0, resumed.stderr
    full_db = f"sqlite:///{tmp_path / 'full.sqlite'}"
    full = runner.invoke(app, ["explore", str(EXAMPLES / "set-table-for-four-tray.semspec"), "--runs", "14",
                               "--db", full_db, "--json"])
    ignore = ("exploration", "name")
    assert ({k: v for k, v in json.loads(resumed.stdout).items() if k not in ignore}
            == {k: v for k, v in json.loads(full.stdout).items() if k not in ignore})
    assert json.loads(resumed.stdout)["runs"] == 14 and json.loads(resumed.stdout)["name"] == "killed"


def test_ctrl_c_stops_cleanly_with_what_finished_saved(tmp_path):
    db = f"sqlite:///{tmp_path / 'c.sqlite'}"
    # far more runs than can finish before the signal, however loaded the machine (a run takes ~0.1 s)
    # Ctrl-C as a terminal sends it: a suite started in the background (``cmd &`` with no job control)
    # ignores SIGINT, and an ignored signal stays ignored in the processes it starts
    proc = subprocess.Popen(_semplan("explore", str(EXAMPLES / "set-table-for-four-tray.semspec"), "--runs", "5000",
                                     "--db", db, "--json"), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.time() + 120
    while time.time() < deadline:
        time.sleep(0.3)
        try:
            store = TraceStore(db, readonly=True)
            try:
                if store.query("SELECT COUNT(*) FROM runs")[1][0][0] >= 2:
                    break
            finally:
                store.close()
        except Exception:   # not made yet
            pass
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    data = json.loads(out)
    assert data["interrupted"] is True and 2 <= data["runs"] < 5000
    assert f"--resume {data['exploration']} continues".encode() in err


def test_vary_save_params_and_params_round_trip(tmp_path):
    db = f"sqlite:///{tmp_path / 'v.sqlite'}"
    saved = tmp_path / "best.yaml"
    result = runner.invoke(app, ["explore", str(EXAMPLES / "set-table-for-four-tray.semspec"), "--runs", "4",
                                 "--vary", "max-tray-load=1,4", "--db", db, "--json", "--save-params", str(saved),
                                 "--plot", str(tmp_path / "p.png")])
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["runs"] == 8 and [row["value"] for row in data["by_param"]] == [1, 4]
    ones = next(row for row in data["by_param"] if row["value"] == 1)
    assert ones["runs"] == 4
    assert data["best"]["param"] == "max-tray-load"
    assert (tmp_path / "p.png").stat().st_size > 1000
    import yaml
    stored = yaml.safe_load(saved.read_text())
    assert stored["params"] == {"max-tray-load": data["best"]["value"]}
    assert len(stored["tray_poses"]) == max(stored["from_run"]["tray_loads"])
    # a later run places cups on the tray at those poses first
    run = runner.invoke(app, ["run", "-f", str(EXAMPLES / "set-table-for-four-tray.semspec"), "--params", str(saved),
                              "--seed", "20", "--json"])
    assert run.exit_code == 0, run.stderr
    first = stored["tray_poses"][0]
    from semplan.pipeline import run as run_api
    r = run_api(EXAMPLES / "set-table-for-four-tray.semspec", seed=20,
                preferred={"tray": [tuple(p) for p in stored["tray_poses"]]})
    placed = [pose for trip in r.metrics.tray_poses for _, pose in trip]
    assert any(abs(p[0] - first[0]) < 1e-3 and abs(p[1] - first[1]) < 1e-3 for p in placed)


def test_query_questions_and_sql(tmp_path):
    db = f"sqlite:///{tmp_path / 'q.sqlite'}"
    explore(spec(), 3, db=db)
    result = runner.invoke(app, ["query", "--db", db, "--question", "cups-on-tray", "--json"])
    assert result.exit_code == 0
    rows = json.loads(result.stdout)
    assert len(rows) == 3 and all(sum(json.loads(r["tray_loads"])) == 4 for r in rows)
    result = runner.invoke(app, ["query", "--db", db, "--question", "failures", "--json"])
    handled = {r["handled_failure"] for r in json.loads(result.stdout)}
    assert "desig-not-resolved" in handled or "container-full" in handled
    result = runner.invoke(app, ["query", "--db", db, "SELECT COUNT(*) AS n FROM runs", "--json"])
    assert json.loads(result.stdout) == [{"n": 3}]
    assert runner.invoke(app, ["query", "--db", db, "DELETE FROM runs"]).exit_code == 2
    assert runner.invoke(app, ["query", "--db", db, "SELECT nope FROM runs"]).exit_code == 2
    assert runner.invoke(app, ["query", "--db", db, "--question", "weather"]).exit_code == 2
    assert runner.invoke(app, ["query", "--db", f"sqlite:///{tmp_path / 'none.sqlite'}", "--question",
                               "failures"]).exit_code == 2


def test_explore_bad_input_exits_2(tmp_path):
    semspec = str(EXAMPLES / "set-table-for-four-tray.semspec")
    assert runner.invoke(app, ["explore", semspec, "--vary", "max-tray-load"]).exit_code == 2
    assert runner.invoke(app, ["explore", semspec, "--param", "colour=2"]).exit_code == 2
    assert runner.invoke(app, ["explore", semspec, "--executor", "slurm"]).exit_code == 2
    bad = tmp_path / "bad.semspec"
    bad.write_text("[(:a . 1)")
    result = runner.invoke(app, ["explore", str(bad)])
    assert result.exit_code == 2 and "bad.semspec:1:1" in result.stderr


def test_ray_gives_the_same_results_as_the_local_pool(tmp_path):
    pytest.importorskip("ray")
    local = explore(spec(), 4, seed=30, workers=2, db=f"sqlite:///{tmp_path / 'l.sqlite'}")
    ray_run = explore(spec(), 4, seed=30, workers=2, executor="ray", db=f"sqlite:///{tmp_path / 'r.sqlite'}")
    key = ["seed", "distance", "pattern", "goal_satisfied"]
    assert [[r[k] for k in key] for r in local.rows] == [[r[k] for k in key] for r in ray_run.rows]


@pytest.mark.skipif(not os.environ.get("SEMPLAN_TEST_POSTGRES"), reason="set SEMPLAN_TEST_POSTGRES to a URL")
def test_postgresql_store(tmp_path):
    url = os.environ["SEMPLAN_TEST_POSTGRES"]
    first = explore(spec(), 2, seed=40, db=url)
    resumed = explore(spec(), 3, seed=40, db=url, resume=first.key)     # runs only seed 42
    assert [r["seed"] for r in resumed.rows] == [40, 41, 42] and resumed.ran == 1
    local = explore(spec(), 3, seed=40, db=f"sqlite:///{tmp_path / 'same.sqlite'}")
    assert [r["distance"] for r in resumed.rows] == [r["distance"] for r in local.rows]
    assert len(first.rows) == 2
    written = runner.invoke(app, ["query", "--db", url, "WITH x AS (SELECT 1) DELETE FROM runs"])
    assert written.exit_code == 2 and len(explore(spec(), 3, seed=40, db=url, resume=first.key).rows) == 3
    result = runner.invoke(app, ["query", "--db", url, "--question", "failures", "--json"])
    assert result.exit_code == 0 and isinstance(json.loads(result.stdout), list)


def test_bench_reports_every_figure(monkeypatch):
    result = runner.invoke(app, ["bench", "--runs", "12", "--json"])
    assert result.exit_code == 0, result.stderr
    figures = json.loads(result.stdout)
    for key in ("run_median_ms", "interpret_ms", "db_write_share", "runs_per_s_1_worker", "runs_per_s_2_workers",
                "speedup_1_to_2", "speedup_1_to_2_after_start", "speedup_1_to_2_all_runs", "wall_s_340_runs_2_workers",
                "first_run_saved_s_1_worker", "first_run_saved_s_2_workers", "cli_help_s",
                "cli_parse_s", "corunning_alone_ms", "corunning_together_ms", "corunning_slowdown"):
        assert figures[key] is not None and figures[key] > 0
    assert figures["speedup_ceiling_1_to_2"] == pytest.approx(2 / figures["corunning_slowdown"])
    assert figures["reached_goal"] >= 10
    assert 0 < figures["floor_ms"] < figures["floor_run_median_ms"] and figures["floor_ratio"] > 1
    assert figures["floor_16_cups_ms"] > figures["floor_ms"] and figures["floor_16_to_4"] > 1   # more calls
    assert figures["pybullet_calls_per_run"]["calculateInverseKinematics"] > 0
    assert set(figures["targets"]) >= {"floor_ratio", "wall_s_340_runs_2_workers", "speedup_1_to_2",
                                       "ratio_16_to_4"}
    assert all(isinstance(t["met"], bool) for t in figures["targets"].values())
    import semplan.bench.figures as bench_module

    monkeypatch.setattr(bench_module, "bench", lambda runs, progress=None: figures)  # the table of those figures
    table = runner.invoke(app, ["bench", "--runs", "12"])
    assert table.exit_code == 0 and "PyBullet floor" in table.stdout and "met" in table.stdout
    assert f"{figures['floor_ratio']:.2f}x" in table.stdout
    assert f"{figures['floor_16_to_4']:.2f}x" in table.stdout
    assert f"{figures['first_run_saved_s_2_workers']:.2f} s" in table.stdout
    assert f"{figures['speedup_ceiling_1_to_2']:.2f}x" in table.stdout
    assert runner.invoke(app, ["bench", "--runs", "0"]).exit_code == 2


def test_corunning_times_the_same_runs_alone_and_in_two_processes_at_once(monkeypatch):
    """The slowdown is the two processes' time per run over this one's, and the ceiling 2 / slowdown;
    each process makes every run (one to warm up, then the timed ones)."""
    from semplan.bench import corunning as module

    worker = Worker(spec())
    try:
        timed = []
        real = module.run_seconds
        monkeypatch.setattr(module, "run_seconds", lambda w, seeds: timed.append(os.getpid()) or real(w, seeds))
        figures = module.corunning(worker, [0, 1], rounds=2)
        assert figures["seeds"] == [0, 1] and figures["rounds"] == 2
        assert timed == [os.getpid()] * 3   # alone, (together), alone, (together), alone: here
        assert figures["alone_ms"] > 0 and figures["together_ms"] > 0 and figures["slowdown"] > 0
        assert figures["speedup_ceiling"] == pytest.approx(2 / figures["slowdown"])
        for seeds, rounds in (([], 1), ([0], 0)):
            with pytest.raises(ValueError):
                module.corunning(worker, seeds, rounds=rounds)
        # a process that breaks says so in the parent, and the other one does not wait for it forever
        parent = os.getpid()
        monkeypatch.setattr(module, "run_seconds", lambda w, seeds: real(w, seeds) if os.getpid() == parent else 1 / 0)
        with pytest.raises(RuntimeError, match="ZeroDivisionError"):
            module.corunning(worker, [0])
        monkeypatch.setattr(Worker, "run", lambda self, job: os._exit(3) if os.getpid() != parent else {})
        start = time.perf_counter()
        with pytest.raises(RuntimeError, match="without an answer"):
            module.corunning(worker, [0])
        assert time.perf_counter() - start < 30
    finally:
        worker.close()


def test_the_corunning_benchmark_prints_its_figures_and_refuses_bad_counts():
    script = Path(__file__).parent.parent / "benchmarks" / "bench_corunning.py"
    done = subprocess.run([sys.executable, str(script), "--seeds", "1", "--rounds", "1", "--json"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    figures = json.loads(done.stdout)
    assert figures["rounds"] == 1 and figures["seeds"] == [0]
    assert figures["speedup_ceiling"] == pytest.approx(2 / figures["slowdown"])
    for bad in (["--seeds", "0"], ["--rounds", "x"], ["--seeds", "-2"]):
        refused = subprocess.run([sys.executable, str(script), *bad], capture_output=True, text=True, timeout=60)
        assert refused.returncode == 2 and "expected a whole number of at least 1" in refused.stderr, bad
        assert "Traceback" not in refused.stderr


def test_the_floor_replays_exactly_the_calls_a_run_makes():
    from semplan.bench.floor import record_calls, replay_seconds
    from semplan.world import World, load_scene

    world = World(load_scene("kitchen"))
    try:
        _, calls = record_calls(lambda: world.reset(3))
        cup = world.bodies["cup-1"].id
        recorded = world.pose(cup)
        world.reset(4)
        assert world.pose(cup) != recorded
        assert calls[0][0] == "restoreState" and replay_seconds(calls) > 0
        assert world.pose(cup) == recorded        # the replay made the same calls: the same state
    finally:
        world.close()


def test_kinds_and_executors_are_named_values_and_an_unknown_one_is_refused(tmp_path):
    from semplan.experiment.exploration import Executor, ExploreError
    from semplan.experiment.worker import SourceKind

    assert Spec("(+ 1 2)", "program").kind is SourceKind.PROGRAM
    with pytest.raises(ValueError):
        Spec("(+ 1 2)", "sentence")
    with pytest.raises(ExploreError, match="expected local or ray"):
        explore(Spec("(+ 1 2)", "program"), 1, executor="threads", db=f"sqlite:///{tmp_path / 'x.sqlite'}")
    assert not (tmp_path / "x.sqlite").exists()   # refused before the store is opened
    assert Executor("ray") is Executor.RAY
