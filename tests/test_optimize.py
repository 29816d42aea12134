"""Experiments judged by the request, parameter search (``semplan optimize``), learning checked on
held-out seeds, and how close the demo is to the paper (issue 32)."""

import json
import sqlite3

from typer.testing import CliRunner

from semplan.cli import app
from semplan.experiment import stats
from semplan.traces.store import TraceStore

runner = CliRunner()


# -- experiments judged by the request -----------------------------------------------------------------

def test_explore_counts_the_runs_that_did_what_the_sentence_asked(tmp_path):
    db = f"sqlite:///{tmp_path / 'runs.sqlite'}"
    result = runner.invoke(app, ["explore", "move the red cup to the dining table", "--runs", "2", "--db", db,
                                 "--json"])
    assert result.exit_code == 0, result.output
    summary = json.loads(result.stdout)
    assert summary["judged_by"] == "request"
    assert summary["succeeded"] == 2                 # the cup is on the dining table every time
    assert summary["scene_goal_reached"] == 0        # the scene's goal (the table set for four) is not
    assert sum(p["count"] for p in summary["by_pattern"]) == 2   # Table 1 is over the runs that did it
    rows = TraceStore(db).rows(summary["exploration"])
    assert [(r["request_met"], r["request_satisfied"], r["request_total"]) for r in rows] == [(True, 1, 1)] * 2
    asked = runner.invoke(app, ["query", "--question", "cups-on-tray", "--db", db, "--json"])
    assert [r["asked"] for r in json.loads(asked.stdout)] == [1, 1]
    patterns = runner.invoke(app, ["query", "--question", "patterns", "--db", db, "--json"])
    assert json.loads(patterns.stdout)[0]["count"] == 2
    text = runner.invoke(app, ["explore", "move the red cup to the dining table", "--runs", "1", "--db", db])
    assert "1 runs, 1 did what was asked (0 reached the scene's goal), 0 errors" in text.stdout


def test_a_program_is_judged_by_the_scene_goal():
    rows = [{"goal_reached": True, "request_met": None}, {"goal_reached": False}, {"goal_reached": False,
                                                                                    "request_met": True}]
    assert [stats.asked(r) for r in rows] == [True, False, True]


def test_an_older_store_without_the_request_columns_reads_them_as_unknown(tmp_path):
    path = tmp_path / "old.sqlite"
    db = f"sqlite:///{path}"
    result = runner.invoke(app, ["explore", "move the red cup to the dining table", "--runs", "1", "--db", db,
                                 "--json", "--name", "old"])
    assert result.exit_code == 0, result.output
    with sqlite3.connect(path) as conn:   # as an older semplan wrote it: no request columns
        for column in ("request_met", "request_satisfied", "request_total"):
            conn.execute(f"ALTER TABLE runs DROP COLUMN {column}")
    store = TraceStore(db, readonly=True)
    try:
        (row,) = store.rows(store.exploration_row("old")["key"])
        assert row["request_met"] is None and row["goal_reached"] is False
        assert store.asked_sql() == "goal_reached"
    finally:
        store.close()
    asked = runner.invoke(app, ["query", "--question", "cups-on-tray", "--db", db, "--json"])
    assert asked.exit_code == 0, asked.output
    assert [r["asked"] for r in json.loads(asked.stdout)] == [0]
