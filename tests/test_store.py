"""The trace store as a user relies on it: append-only named explorations, resume,
overwrite, concurrent writers, read-only questions, export with typed columns, bad URLs."""

import csv
import io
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
from semplan.experiment import Spec, explore
from semplan.experiment.exploration import ExploreError
from semplan.traces import TraceStore
from semplan.traces.store import StoreError

EXAMPLES = Path(__file__).parent.parent / "examples"
TRAY_FILE = EXAMPLES / "set-table-for-four-tray.semspec"
TRAY = TRAY_FILE.read_text()
runner = CliRunner()


def spec():
    return Spec(TRAY, "semspec")


def _count(db: str, sql: str = "SELECT COUNT(*) FROM runs") -> int:
    store = TraceStore(db, readonly=True)
    try:
        return store.query(sql)[1][0][0]
    finally:
        store.close()


def test_explorations_are_append_only_and_each_has_its_own_id(tmp_path):
    db = f"sqlite:///{tmp_path / 'a.sqlite'}"
    first = explore(spec(), 2, seed=0, db=db)
    second = explore(spec(), 2, seed=0, db=db)            # the same spec again: a new exploration
    third = explore(spec(), 3, seed=5, db=db)             # another seed and count
    assert len({first.key, second.key, third.key}) == 3
    assert _count(db) == 7
    assert [r["seed"] for r in TraceStore(db).rows(first.key)] == [0, 1]
    assert [r["seed"] for r in third.rows] == [5, 6, 7]


def test_names_resume_and_overwrite(tmp_path):
    db = f"sqlite:///{tmp_path / 'n.sqlite'}"
    named = explore(spec(), 2, db=db, name="baseline")
    assert named.name == "baseline" and named.summary()["exploration"] == named.key
    with pytest.raises(StoreError, match="named 'baseline' exists"):
        explore(spec(), 2, db=db, name="baseline")
    resumed = explore(spec(), 3, db=db, resume="baseline")   # runs only seed 2
    assert resumed.key == named.key and resumed.ran == 1 and [r["seed"] for r in resumed.rows] == [0, 1, 2]
    again = explore(spec(), 3, db=db, resume=named.key[:6])  # an id prefix works too: nothing left to run
    assert again.ran == 0 and len(again.rows) == 3
    other = Spec(TRAY, "semspec", params=(("max-tray-load", "2"),))
    with pytest.raises(ExploreError, match="ran another source"):
        explore(other, 3, db=db, resume="baseline")
    with pytest.raises(ExploreError, match="no exploration"):
        explore(spec(), 3, db=db, resume="nothing-like-this")
    replaced = explore(spec(), 1, db=db, name="baseline", overwrite=True)
    assert replaced.key != named.key and _count(db) == 1
    with pytest.raises(ExploreError, match="needs the --name"):
        explore(spec(), 1, db=db, overwrite=True)


def test_explore_json_names_the_exploration_and_cli_errors_exit_2(tmp_path):
    db = f"sqlite:///{tmp_path / 'c.sqlite'}"
    result = runner.invoke(app, ["explore", str(TRAY_FILE), "--runs", "1", "--db", db, "--json", "--name", "one"])
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["name"] == "one" and len(data["exploration"]) == 12
    again = runner.invoke(app, ["explore", str(TRAY_FILE), "--runs", "1", "--db", db, "--name", "one"])
    assert again.exit_code == 2 and "--resume one" in again.stderr
    assert runner.invoke(app, ["explore", str(TRAY_FILE), "--db", db, "--resume", "nope"]).exit_code == 2
    many = runner.invoke(app, ["explore", str(TRAY_FILE), "--db", db, "--workers", str((os.cpu_count() or 1) + 1)])
    assert many.exit_code == 2 and "--force-workers" in many.stderr
    for bad in (["--runs", "0"], ["--seed", "-1"], ["--seed", "99999999999999999999"], ["--workers", "0"]):
        assert runner.invoke(app, ["explore", str(TRAY_FILE), "--db", db, *bad]).exit_code == 2, bad


def test_two_explorations_at_once_on_one_sqlite_file(tmp_path):
    db = f"sqlite:///{tmp_path / 'both.sqlite'}"
    cmd = [str(Path(sys.executable).parent / "semplan"), "explore", str(TRAY_FILE), "--runs", "6", "--db", db,
           "--json"]
    procs = [subprocess.Popen(cmd + ["--seed", str(s)], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
             for s in (0, 100)]
    outs = [p.communicate(timeout=300) for p in procs]
    assert all(p.returncode == 0 for p in procs), [o[1][-500:] for o in outs]
    keys = {json.loads(o[0])["exploration"] for o in outs}
    assert len(keys) == 2 and _count(db) == 12
    assert _count(db, "SELECT COUNT(DISTINCT exploration) FROM runs") == 2


def test_queries_are_read_only_scoped_and_announce_truncation(tmp_path):
    path = tmp_path / "q.sqlite"
    db = f"sqlite:///{path}"
    first = explore(spec(), 3, db=db, vary=("max-tray-load", ("2", "nil")))
    explore(spec(), 2, seed=50, db=db)          # the latest: a plain exploration
    for sql in ("DELETE FROM runs", "WITH x AS (SELECT 1) DELETE FROM runs", "UPDATE runs SET seed = 0",
                "WITH x AS (SELECT 1) INSERT INTO explorations (key) VALUES ('x')"):
        result = runner.invoke(app, ["query", "--db", db, sql])
        assert result.exit_code == 2, sql
    assert _count(db) == 8
    rows = json.loads(runner.invoke(app, ["query", "--db", db, "--question", "patterns", "--json"]).stdout)
    assert sum(r["count"] for r in rows) <= 2                 # the latest exploration only
    rows = json.loads(runner.invoke(app, ["query", "--db", db, "--question", "patterns", "--exploration",
                                          first.key, "--json"]).stdout)
    assert sum(r["count"] for r in rows) <= 3                 # Table 1: the natural value (nil) only
    escaped = json.loads(runner.invoke(app, ["query", "--db", db, "--question", "cups-on-tray", "--exploration",
                                             first.key, "--json"]).stdout)
    assert {r["value"] for r in escaped} == {"2", "nil"}
    scoped = runner.invoke(app, ["query", "--db", db, "SELECT COUNT(*) AS n FROM runs WHERE exploration = "
                                 ":exploration", "--exploration", first.key, "--json"])
    assert json.loads(scoped.stdout) == [{"n": 6}]
    unknown = runner.invoke(app, ["query", "--db", db, "--question", "patterns", "--exploration", "nothing-so"])
    assert unknown.exit_code == 2 and "--exploration nothing-so: no such exploration" in unknown.stderr
    assert runner.invoke(app, ["query", "--db", db, "SELECT 1", "--timeout", "0"]).exit_code == 2
    assert runner.invoke(app, ["query", "--db", db, "SELECT 1", "--limit", "0"]).exit_code == 2
    truncated = runner.invoke(app, ["query", "--db", db, "SELECT seed, distance FROM runs", "--limit", "5", "--json"])
    data = json.loads(truncated.stdout)
    assert len(data) == 5 and "there are more" in truncated.stderr
    assert isinstance(data[0]["seed"], int) and isinstance(data[0]["distance"], float)
    markup = runner.invoke(app, ["query", "--db", db, "SELECT '[/x]' AS odd, '[bold]b' AS b"])
    assert markup.exit_code == 0 and "[/x]" in markup.stdout
    # no file, no schema: a missing or empty database is an error, not a new store
    missing = tmp_path / "missing.sqlite"
    assert runner.invoke(app, ["query", "--db", f"sqlite:///{missing}", "--question", "failures"]).exit_code == 2
    assert not missing.exists()
    empty = tmp_path / "empty.sqlite"
    empty.write_bytes(b"")
    result = runner.invoke(app, ["query", "--db", f"sqlite:///{empty}", "--question", "failures"])
    assert result.exit_code == 2 and empty.stat().st_size == 0
    before = path.stat().st_mtime_ns
    runner.invoke(app, ["query", "--db", db, "--question", "failures"])
    assert path.stat().st_mtime_ns == before


def test_a_query_past_its_time_limit_is_stopped(tmp_path):
    db = f"sqlite:///{tmp_path / 't.sqlite'}"
    explore(spec(), 1, db=db)
    slow = ("WITH RECURSIVE c(x) AS (SELECT 1 UNION ALL SELECT x + 1 FROM c) SELECT COUNT(*) FROM c")
    start = time.monotonic()
    result = runner.invoke(app, ["query", "--db", db, slow, "--timeout", "0.5"])
    assert result.exit_code == 2 and "time limit" in result.stderr
    assert time.monotonic() - start < 10


def test_export_writes_every_row_typed(tmp_path):
    db = f"sqlite:///{tmp_path / 'e.sqlite'}"
    e = explore(spec(), 3, db=db, name="ex")
    out = runner.invoke(app, ["export", "ex", "--db", db, "--format", "jsonl"])
    assert out.exit_code == 0, out.stderr
    records = [json.loads(line) for line in out.stdout.splitlines()]
    assert len(records) == 3 and records[0]["exploration"] == e.key
    assert isinstance(records[0]["distance"], float) and isinstance(records[0]["tray_loads"], list)
    assert sum(records[0]["tray_loads"]) == 4
    table = list(csv.DictReader(io.StringIO(runner.invoke(app, ["export", "ex", "--db", db]).stdout)))
    assert len(table) == 3 and json.loads(table[0]["tray_loads"]) == records[0]["tray_loads"]
    tasks = runner.invoke(app, ["export", e.key, "--db", db, "--format", "jsonl", "--table", "tasks"])
    rows = [json.loads(line) for line in tasks.stdout.splitlines()]
    assert len(rows) > 100 and all(isinstance(r["args"], list) for r in rows)
    pq = pytest.importorskip("pyarrow.parquet")
    target = tmp_path / "runs.parquet"
    assert runner.invoke(app, ["export", "ex", "--db", db, "--format", "parquet", "-o", str(target)]).exit_code == 0
    read = pq.read_table(target)
    assert read.num_rows == 3 and str(read.schema.field("tray_loads").type) == "list<element: int64>"
    assert str(read.schema.field("distance").type) == "double"
    assert runner.invoke(app, ["export", "ex", "--db", db, "--format", "xls"]).exit_code == 2
    assert runner.invoke(app, ["export", "ex", "--db", db, "--format", "parquet"]).exit_code == 2
    assert runner.invoke(app, ["export", "nope", "--db", db]).exit_code == 2
    bad_table = runner.invoke(app, ["export", "ex", "--db", db, "--table", "nope"])
    assert bad_table.exit_code == 2 and "--table nope: expected one of runs, tasks, events" in bad_table.stderr
    assert runner.invoke(app, ["export", "ex", "--db", db, "-o", str(tmp_path / "no" / "x.csv")]).exit_code == 2


def test_bad_database_urls_exit_2_before_any_run(tmp_path):
    corrupt = tmp_path / "corrupt.sqlite"
    corrupt.write_text("not a database at all, just text " * 100)
    for url in (f"sqlite:///{tmp_path / 'no' / 'x.sqlite'}", "nosuchdialect://x", f"sqlite:///{corrupt}"):
        result = runner.invoke(app, ["explore", str(TRAY_FILE), "--runs", "1", "--db", url])
        assert result.exit_code == 2 and "runs/s" not in result.stderr, (url, result.stderr)
        assert runner.invoke(app, ["query", "--db", url, "SELECT 1"]).exit_code == 2
        assert runner.invoke(app, ["show", "1", "--db", url]).exit_code == 2
        assert runner.invoke(app, ["report", "--db", url, "-o", str(tmp_path / "r.html")]).exit_code == 2


def test_sigterm_stops_the_workers_and_keeps_what_finished(tmp_path):
    db = f"sqlite:///{tmp_path / 's.sqlite'}"
    cmd = [str(Path(sys.executable).parent / "semplan"), "explore", str(TRAY_FILE), "--runs", "200",
           "--workers", str(min(2, os.cpu_count() or 1)), "--db", db, "--json", "--name", "term"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.time() + 120
    while time.time() < deadline:
        time.sleep(0.3)
        try:
            if _count(db) >= 3:
                break
        except Exception:
            pass
    children = subprocess.run(["pgrep", "-P", str(proc.pid)], capture_output=True, text=True).stdout.split()
    assert children or (os.cpu_count() or 1) < 2
    proc.send_signal(signal.SIGTERM)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    data = json.loads(out)
    assert data["interrupted"] and 3 <= data["runs"] < 200 and data["runs"] == _count(db)
    time.sleep(0.5)
    alive = [pid for pid in children if Path(f"/proc/{pid}").exists()
             and "zombie" not in Path(f"/proc/{pid}/status").read_text().lower()]
    assert alive == [], "worker processes outlived the exploration"
    resumed = runner.invoke(app, cmd[1:7] + ["--runs", str(data["runs"] + 1), "--db", db, "--resume", "term",
                                             "--json"])
    assert resumed.exit_code == 0 and json.loads(resumed.stdout)["runs"] == data["runs"] + 1
