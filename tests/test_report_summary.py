"""The report summarizes: counts over every run from the database, a bounded sample of runs in detail
(the best, the worst, one of each failure type), and a page whose size does not grow with the runs."""

import json
import random
import shutil
import subprocess
from pathlib import Path

import pytest
from typer.testing import CliRunner

from semplan.cli import app
from semplan.experiment import Spec, stats
from semplan.experiment.report import SPREAD, render_report, report_data, sample_runs
from semplan.experiment.worker import Job, Worker
from semplan.traces import TraceStore

EXAMPLES = Path(__file__).parent.parent / "examples"
TRAY = (EXAMPLES / "set-table-for-four-tray.semspec").read_text()
NODE = shutil.which("node")
runner = CliRunner()


@pytest.fixture(scope="module")
def records():
    """Two real runs (one fails) to make many stored runs of, without simulating each."""
    worker = Worker(Spec(TRAY, "semspec"))
    try:
        return [worker.run(Job(102)), worker.run(Job(103))]
    finally:
        worker.close()


def fill(url: str, records: list[dict], count: int) -> None:
    """``count`` runs made of ``records``: seeds, distances and patterns varied, a few failures of
    three types and an error."""
    shuffle = random.Random(count)
    store = TraceStore(url)
    key = store.create_exploration("spec", TRAY, "kitchen", {}, "null", 0, count, name="many")
    for seed in range(count):
        ok, failed = records
        record = dict(failed if seed % 50 == 7 else ok)
        record.update(seed=seed, distance=round(10 + 15 * shuffle.random(), 3),
                      pattern=shuffle.choice(["2+2", "3+1", "2+1+1", "1+3"]) if record["goal_reached"] else "")
        if seed % 50 == 7:
            record["failure_type"] = ["desig-not-resolved", "object-not-loaded", "object-dropped"][seed % 3]
        if seed == count - 1:
            record.update(status="error", goal_reached=False, success=False, error="RuntimeError: boom", tree=None)
            if "request_met" in record:
                record["request_met"] = False
        store.save({**record, "exploration": key})
    store.close()


def test_the_sample_holds_the_best_the_worst_and_each_failure(records, tmp_path):
    url = f"sqlite:///{tmp_path / 'r.sqlite'}"
    fill(url, records, 400)
    store = TraceStore(url, readonly=True)
    try:
        data = report_data(store, "many")
        rows = store.summary_rows(data["key"])
    finally:
        store.close()
    assert data["totals"]["runs"] == 400 and data["totals"]["status"]["error"] == 1
    reached = [r for r in rows if stats.asked(r)]   # did what was asked (the request's goal, else the scene's)
    assert data["totals"]["reached"] == len(reached) and 0 < len(reached) < 400
    roles = {r["role"]: r for r in data["runs"]}
    assert roles["best"]["distance"] == round(min(r["distance"] for r in reached), 3)
    assert roles["worst"]["distance"] == round(max(r["distance"] for r in reached), 3)
    assert {"desig-not-resolved", "object-not-loaded", "object-dropped", "error"} <= set(roles)
    assert len(data["runs"]) <= SPREAD + 2 + 4 and len(data["runs"]) >= SPREAD
    escaped = dict(data["failures"]["escaped"])
    assert escaped == {t: sum(1 for r in rows if r["failure_type"] == t) for t in escaped} and len(escaped) == 3
    handled = dict(data["failures"]["handled"])
    assert handled["container-full"] >= 399   # every stored tree handled one (counted over all runs)
    assert sum(h["n"] for h in data["hist"]["by_pattern"]) == len(reached)
    assert all(sum(h["counts"]) == h["n"] for h in data["hist"]["by_pattern"])
    assert set(data["paths"]) <= {str(r["id"]) for r in data["runs"]}


def test_the_page_does_not_grow_with_the_runs(records, tmp_path):
    sizes = []
    for count in (100, 1000):
        url = f"sqlite:///{tmp_path / f'{count}.sqlite'}"
        fill(url, records, count)
        page = tmp_path / f"{count}.html"
        result = runner.invoke(app, ["report", "many", "--db", url, "-o", str(page)])
        assert result.exit_code == 0, result.stderr
        sizes.append(page.stat().st_size)
    assert sizes[1] < sizes[0] * 1.15 and sizes[1] < 2_000_000


def test_sample_runs_is_bounded_and_in_order():
    rows = [{"id": i, "seed": i, "goal_reached": i % 3 != 0, "distance": float(i % 17), "status": "ok",
             "failure_type": f"f{i % 40}" if i % 3 == 0 else None} for i in range(5000)]
    chosen = sample_runs(rows, 10)
    assert len(chosen) <= 10 + 2 + 20 and [r["id"] for r in chosen] == sorted(r["id"] for r in chosen)


@pytest.mark.skipif(NODE is None, reason="no node here to run the page's script (Debian: apt-get install nodejs)")
def test_the_pages_script_draws_the_summary(records, tmp_path):
    url = f"sqlite:///{tmp_path / 'r.sqlite'}"
    fill(url, records, 120)
    store = TraceStore(url, readonly=True)
    try:
        data = report_data(store, "many")
    finally:
        store.close()
    page = tmp_path / "r.html"
    page.write_text(render_report(data))
    made = json.loads(subprocess.run([NODE, str(Path(__file__).parent / "report_dom.js"), str(page)],
                                     capture_output=True, text=True, timeout=60, check=True).stdout)
    assert made["rect"] >= 4 and made["circle"] >= 10   # histograms of every run, points of the sample
    assert made["tr"] >= len(data["runs"])
