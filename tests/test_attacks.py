"""semplan under attack: what a hostile user tries (issue 33), each defect found on main with the test
that reproduced it, and a table of further attacks that must each end within 30 s with exit 1 or 2, a
located message, bounded memory and nothing written outside the named outputs.

The store tests run on SQLite and, when ``SEMPLAN_TEST_POSTGRES`` names a PostgreSQL database (CI
starts one), on PostgreSQL too, each in a schema of its own that is dropped afterwards.
"""

from __future__ import annotations

import os
import time
import uuid
from pathlib import Path

import pytest
from typer.testing import CliRunner

from semplan.cli import app
from semplan.traces import TraceStore
from semplan.traces.statement import StatementError, single_statement

runner = CliRunner()
POSTGRES = os.environ.get("SEMPLAN_TEST_POSTGRES")
BACKENDS = ["sqlite", pytest.param("postgresql", marks=pytest.mark.skipif(
    not POSTGRES, reason="set SEMPLAN_TEST_POSTGRES to a PostgreSQL URL (CI starts one)"))]


def _record(seed: int) -> dict:
    return {"seed": seed, "param": "", "value": "", "params": "{}", "status": "ok", "success": True,
            "goal_reached": True, "distance": 1.5, "pattern": "2+2", "tray_loads": "[2, 2]", "tasks": [], "events": []}


@pytest.fixture(params=BACKENDS)
def store_url(request, tmp_path):
    """A store with one exploration ("first") of two runs, on each backend."""
    if request.param == "sqlite":
        url = f"sqlite:///{tmp_path / 'runs.sqlite'}"
        schema = None
    else:
        from sqlalchemy import create_engine

        schema = f"attacks_{uuid.uuid4().hex[:10]}"
        admin = create_engine(POSTGRES)
        with admin.begin() as conn:
            conn.exec_driver_sql(f"CREATE SCHEMA {schema}")
        url = f"{POSTGRES}{'&' if '?' in POSTGRES else '?'}options=-csearch_path%3D{schema}"
    store = TraceStore(url)
    key = store.create_exploration("spec", "(x)", "kitchen", {}, "null", 0, 2, name="first")
    for seed in (0, 1):
        store.save({**_record(seed), "exploration": key})
    store.close()
    yield url
    if schema is not None:
        with admin.begin() as conn:
            conn.exec_driver_sql(f"DROP SCHEMA {schema} CASCADE")
        admin.dispose()


def _runs(url: str) -> int:
    store = TraceStore(url)
    try:
        return len(store.rows(store.exploration_row("first")["key"]))
    finally:
        store.close()


def _query(url: str, *args: str):
    return runner.invoke(app, ["query", "--db", url, *args])


# -- 1. the read-only query: one statement, a read-only transaction it cannot end or alter -------------

@pytest.mark.parametrize("sql", [
    "SELECT 1; COMMIT; DELETE FROM runs",
    "SELECT 1; DELETE FROM runs",
    "SELECT 1;\nCOMMIT;\nDELETE FROM runs",
    "SELECT 1 /* ; */ ; DELETE FROM runs",
    "SELECT ';' ; DELETE FROM runs",
    "SELECT 1 -- a comment\n; DELETE FROM runs",
    "WITH d AS (DELETE FROM runs RETURNING id) SELECT * FROM d",
    "SELECT 1; COMMIT; COPY (SELECT 'x') TO '/tmp/semplan-attack-copy.txt'",
])
def test_a_query_cannot_write(store_url, sql):
    result = _query(store_url, sql)
    assert result.exit_code == 2, result.stdout
    assert "error:" in result.stderr
    assert _runs(store_url) == 2
    assert not Path("/tmp/semplan-attack-copy.txt").exists()


def test_a_second_statement_is_refused_where_it_starts(store_url):
    result = _query(store_url, "SELECT 1;\n  DELETE FROM runs")
    assert result.exit_code == 2 and "query:2:3: a second statement starts here" in result.stderr
    one = _query(store_url, "SELECT COUNT(*) AS n FROM runs; -- done\n")
    assert one.exit_code == 0 and "2" in one.stdout


@pytest.mark.parametrize("sql,dialect,kept", [
    ("SELECT 'a;b'", "sqlite", "SELECT 'a;b'"),
    ("SELECT 'it''s; fine';", "sqlite", "SELECT 'it''s; fine'"),
    ('SELECT 1 AS "a;b"', "sqlite", 'SELECT 1 AS "a;b"'),
    ("SELECT 1 AS [a;b]", "sqlite", "SELECT 1 AS [a;b]"),
    ("SELECT $x$ ; $x$", "postgresql", "SELECT $x$ ; $x$"),
    ("SELECT $$;$$ ;  ", "postgresql", "SELECT $$;$$"),
    ("SELECT /* /* ; */ ; */ 1", "postgresql", "SELECT /* /* ; */ ; */ 1"),
    ("SELECT E'\\'; '", "postgresql", "SELECT E'\\'; '"),
    ("SELECT $1", "postgresql", "SELECT $1"),
])
def test_one_statement_is_found_as_the_database_reads_it(sql, dialect, kept):
    assert single_statement(sql, dialect) == kept


@pytest.mark.parametrize("sql,dialect", [
    ("SELECT /* /* */ ; DELETE FROM runs */", "sqlite"),       # SQLite's comments do not nest
    ("SELECT 'a' ; DELETE FROM runs", "postgresql"),
    ("SELECT $a$ x $a$; DELETE FROM runs", "postgresql"),
    ("SELECT '\\'; DELETE FROM runs --'", "postgresql"),         # a backslash is plain in '...'
    ("SELECT 'never closed", "sqlite"),
    ("SELECT $q$ never closed", "postgresql"),
    ("SELECT 1 /* never closed", "postgresql"),
])
def test_a_second_statement_or_an_open_string_is_refused(sql, dialect):
    with pytest.raises(StatementError, match=r"query:1:\d+: "):
        single_statement(sql, dialect)


def test_a_statement_cannot_reset_its_time_limit(store_url):
    if store_url.startswith("sqlite"):
        sql = ("WITH RECURSIVE c(x) AS (SELECT 1 UNION ALL SELECT x + 1 FROM c) SELECT COUNT(*) FROM c")
    else:
        sql = "SELECT set_config('statement_timeout', '0', false) AS t, pg_sleep(12) AS s"
    start = time.monotonic()
    result = _query(store_url, "--timeout", "1", sql)
    assert result.exit_code == 2 and "time limit of 1 s" in result.stderr
    assert time.monotonic() - start < 8


@pytest.mark.parametrize("store_url", BACKENDS[1:], indirect=True)
def test_postgresql_rows_drawn_past_the_deadline_are_stopped(store_url):
    """A statement that lowers its own session's timeout for the FETCHes that draw its rows."""
    sql = ("SELECT set_config('statement_timeout', '0', true) AS t, pg_sleep(0.3) AS s "
           "FROM generate_series(1, 100)")
    start = time.monotonic()
    result = _query(store_url, "--timeout", "1.5", sql)
    assert result.exit_code == 2 and "time limit" in result.stderr
    assert time.monotonic() - start < 10


@pytest.mark.parametrize("store_url", BACKENDS[1:], indirect=True)
def test_postgresql_session_stays_read_only(store_url):
    result = _query(store_url, "--json", "SELECT set_config('default_transaction_read_only', 'off', false) AS a")
    assert result.exit_code in (0, 2)
    store = TraceStore(store_url, readonly=True)
    try:
        rows = store.query("SELECT current_setting('transaction_read_only') AS a, "
                           "current_setting('default_transaction_read_only') AS b")[1]
        assert rows == [("on", "on")]
        with pytest.raises(Exception, match="read-only"):
            store.query("SELECT nextval(pg_get_serial_sequence('runs', 'id'))")
    finally:
        store.close()
    assert _runs(store_url) == 2


def test_query_results_are_bounded_in_bytes(store_url):
    blob = "randomblob(3000000)" if store_url.startswith("sqlite") else "repeat('x', 3000000)"
    result = _query(store_url, "--max-bytes", "1000000", f"SELECT {blob} AS b")
    assert result.exit_code == 2 and "more than 1000000 bytes" in result.stderr
    many = _query(store_url, "--max-bytes", "100000", "--limit", "100000",
                  "SELECT a.id FROM runs a, runs b, runs c, runs d, runs e, runs f, runs g, runs h, runs i, "
                  "runs j, runs k, runs l, runs m, runs n, runs o")
    assert many.exit_code == 2 and "more than 100000 bytes" in many.stderr
