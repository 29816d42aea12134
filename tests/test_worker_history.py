"""A run depends on its seed alone: not on the runs its worker made before it, so not on how many
workers share an exploration's seeds."""

from pathlib import Path

from semplan.experiment import Spec, explore
from semplan.experiment.worker import Job, Worker
from semplan.traces import TraceStore, packing

TRAY = (Path(__file__).parent.parent / "examples" / "set-table-for-four-tray.semspec").read_text()
SAME = ("seed", "status", "success", "goal_reached", "failure_type", "failure_args", "distance", "navigations",
        "picks", "places", "tray_loads", "pattern", "goal_satisfied", "goal_total", "tray_poses", "program")


def _tree(record: dict) -> list[dict]:
    return packing.rows(record["tree"])


def test_a_run_is_the_same_after_another_run_in_its_worker():
    """Seed 109 after seed 100 in one worker was a different run (a place settled in 6 physics steps, not
    4): which body Bullet's broadphase listed first, an order the earlier run had shaped, decided what
    a rejected placement sample recorded."""
    fresh, used = Worker(Spec(TRAY, "semspec")), Worker(Spec(TRAY, "semspec"))
    try:
        alone = fresh.run(Job(109))
        used.run(Job(100))
        after = used.run(Job(109))
    finally:
        fresh.close()
        used.close()
    assert _tree(after) == _tree(alone)
    assert {k: after.get(k) for k in SAME} == {k: alone.get(k) for k in SAME}
    assert after["events"] == alone["events"]


def test_one_and_two_workers_store_the_same_trees(tmp_path):
    stored = []
    for workers in (1, 2):
        url = f"sqlite:///{tmp_path / f'w{workers}.sqlite'}"
        exploration = explore(Spec(TRAY, "semspec"), 4, seed=100, workers=workers, db=url)
        store = TraceStore(url, readonly=True)
        try:
            seeds = {r["id"]: r["seed"] for r in exploration.rows}
            trees = {seeds[run_id]: [{k: v for k, v in row.items() if k != "run_id"} for row in rows]
                     for run_id, rows in store.iter_tasks(exploration.key)}
        finally:
            store.close()
        stored.append(([{k: r[k] for k in SAME} for r in exploration.rows], trees))
    assert stored[0] == stored[1] and sorted(stored[0][1]) == [100, 101, 102, 103]
