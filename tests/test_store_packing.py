"""Packed task trees: the same answers as the rows they replace (queries, show, export), stores from
before packing still open, read and grow, and --keep-trees."""

import csv
import gzip
import io
import json
import sqlite3
from pathlib import Path

import pyarrow.parquet as pq
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from semplan.cli import app
from semplan.cli.query import QUESTIONS
from semplan.errors import SemplanError
from semplan.experiment import Spec, explore
from semplan.experiment.keeping import KeepTrees, KeepTreesError, parse_keep_trees
from semplan.experiment.worker import Job, Worker
from semplan.traces import TraceStore, columnar, export, packing

EXAMPLES = Path(__file__).parent.parent / "examples"
TRAY = (EXAMPLES / "set-table-for-four-tray.semspec").read_text()
# written by semplan before trees were packed (main at b1337b2):
#   semplan explore -f examples/set-table-for-four-tray.semspec --runs 2 --seed 3 --name before-packing
BEFORE = Path(__file__).parent / "fixtures" / "store-before-packing.sqlite.gz"
runner = CliRunner()


def spec():
    return Spec(TRAY, "semspec")


def old_store(tmp_path: Path) -> tuple[Path, str]:
    path = tmp_path / "before.sqlite"
    path.write_bytes(gzip.decompress(BEFORE.read_bytes()))
    return path, f"sqlite:///{path}"


def cli(*args: str) -> str:
    result = runner.invoke(app, list(args))
    assert result.exit_code == 0, result.stderr
    return result.stdout


# -- packing -------------------------------------------------------------------------------------------

texts = st.one_of(st.none(), st.text(max_size=8))
arguments = st.lists(st.one_of(st.text(max_size=6), st.integers(), st.none(),
                               st.dictionaries(st.text(max_size=3), st.integers(), max_size=2)), max_size=3)


@st.composite
def task_rows(draw):
    count = draw(st.integers(1, 12))
    out = []
    for node in range(count):
        out.append({"node": node, "parent": None if node == 0 else draw(st.integers(0, node - 1)),
                    "name": draw(st.text(max_size=8)), "kind": draw(st.sampled_from(["call", "handler", "root"])),
                    "args": "[" + ", ".join(json.dumps(a) for a in draw(arguments)) + "]",
                    "status": draw(st.sampled_from(["succeeded", "failed"])), "failure": draw(texts),
                    "failure_args": draw(st.one_of(st.none(), st.just("[]"), st.just('["x", 1]'))),
                    "start": draw(st.integers(0, 10**6)), "end": draw(st.integers(-1, 10**6)),
                    "arg_values": "[" + ", ".join(json.dumps(a) for a in draw(arguments)) + "]",
                    "outcome": draw(st.sampled_from([None, "retry", "return"])), "steps": draw(st.integers(0, 99))})
    return out


@settings(max_examples=60, deadline=None)
@given(task_rows())
def test_packed_rows_come_back_as_they_were(rows):
    packed = packing.pack_rows(rows)
    assert packing.rows(packed) == rows
    zdict = packing.document(packing.pack_rows(rows[:1]))
    for data, fmt, dictionary in ((packing.compress(packed), packing.ZLIB, None),
                                  (packing.compress(packed, zdict), packing.ZLIB, zdict),
                                  (packing.json_rows(packed), packing.JSON_ROWS, None),
                                  (packing.compress(packed, fmt=packing.TEXTS), packing.TEXTS, None),
                                  (packing.compress(packed, zdict, packing.TEXTS), packing.TEXTS, zdict)):
        assert [dict(zip(packing.COLUMNS, r, strict=True)) for r in packing.unpack(data, fmt, dictionary)] == rows


def test_a_damaged_tree_is_a_named_error():
    with pytest.raises(packing.PackError, match="cannot be unpacked"):
        packing.unpack(b"not zlib", packing.ZLIB)
    with pytest.raises(packing.PackError, match="newer"):
        packing.unpack(b"[]", 9)


# -- the same runs, kept as rows and packed ------------------------------------------------------------

@pytest.fixture(scope="module")
def both_stores(tmp_path_factory):
    """Seeds 102-104 (one fails) and a run that raised, written by today's code into a store that keeps
    rows (as stores did before packing) and into a packed one: the same records, both ways."""
    folder = tmp_path_factory.mktemp("both")
    worker = Worker(spec())
    try:
        records = [worker.run(Job(seed)) for seed in (102, 103, 104)]
    finally:
        worker.close()
    records.append({"seed": 105, "param": "", "value": "", "params": "{}", "status": "error", "success": False,
                    "goal_reached": False, "error": "RuntimeError: a run that raised", "tree": None, "events": []})
    urls = []
    for name, packed in (("rows", False), ("packed", True)):
        url = f"sqlite:///{folder / name}.sqlite"
        store = TraceStore(url, packed=packed)
        assert store.packed is packed
        key = store.create_exploration("spec", TRAY, "kitchen", {}, "null", 102, 4, name="same")
        for record in records:
            store.save({**record, "exploration": key})
        store.close()
        urls.append(url)
    return urls, folder


def test_every_question_and_task_query_answers_alike(both_stores):
    (rows_url, packed_url), _ = both_stores
    with sqlite3.connect(rows_url.removeprefix("sqlite:///")) as raw:
        assert raw.execute("SELECT type FROM sqlite_master WHERE name = 'tasks'").fetchone() == ("table",)
    with sqlite3.connect(packed_url.removeprefix("sqlite:///")) as raw:
        assert raw.execute("SELECT type FROM sqlite_master WHERE name = 'tasks'").fetchone() == ("view",)
    for question in QUESTIONS:
        answers = [cli("query", "--db", url, "--question", question, "--exploration", "same", "--json")
                   for url in (rows_url, packed_url)]
        assert answers[0] == answers[1]
    failures = json.loads(cli("query", "--db", packed_url, "--question", "failures", "--json"))
    assert failures and all(f["handled"] > 0 for f in failures)
    for sql in ("SELECT * FROM tasks", "SELECT * FROM tasks ORDER BY run_id DESC, node DESC LIMIT 50",
                "SELECT name, kind, COUNT(*), SUM(steps), MAX(\"end\") FROM tasks GROUP BY name, kind ORDER BY 1, 2",
                "SELECT t.args, t.arg_values, r.seed FROM tasks t JOIN runs r ON r.id = t.run_id "
                "WHERE t.failure IS NOT NULL ORDER BY r.seed, t.node",
                "SELECT typeof(node), typeof(parent), typeof(args), typeof(start), COUNT(*) FROM tasks GROUP BY 1, 2, 3, 4"):
        answers = [cli("query", "--db", url, sql, "--json", "--limit", "100000") for url in (rows_url, packed_url)]
        assert answers[0] == answers[1] and len(json.loads(answers[0])) >= 2, sql


def test_show_and_export_answer_alike(both_stores):
    (rows_url, packed_url), folder = both_stores
    for run_id in ("1", "2", "3"):
        assert cli("show", run_id, "--db", rows_url, "--json") == cli("show", run_id, "--db", packed_url, "--json")
        assert cli("show", run_id, "--db", rows_url) == cli("show", run_id, "--db", packed_url)
    for url in (rows_url, packed_url):
        assert runner.invoke(app, ["show", "4", "--db", url]).exit_code == 2   # the run that raised has no tree
    for table in ("tasks", "events", "runs"):
        for fmt in ("csv", "jsonl", "parquet"):
            made = []
            for name, url in (("rows", rows_url), ("packed", packed_url)):
                target = folder / f"{name}-{table}.{fmt}"
                cli("export", "same", "--db", url, "--table", table, "--format", fmt, "-o", str(target))
                made.append(_comparable(target, fmt, table))
            assert made[0] == made[1] and len(made[0]) >= 4, (table, fmt)
    assert cli("export", "same", "--db", rows_url, "--table", "tasks", "--format", "jsonl") == \
        cli("export", "same", "--db", packed_url, "--table", "tasks", "--format", "jsonl")


def _comparable(path: Path, fmt: str, table: str) -> list:
    """An export's rows, without what differs between two stores written at different times."""
    if fmt == "parquet":
        data = pq.read_table(path)
        rows = data.to_pylist()
        schema = [(f.name, str(f.type)) for f in data.schema]
    elif fmt == "jsonl":
        rows = [json.loads(line) for line in path.read_text().splitlines()]
        schema = []
    else:
        rows = list(csv.DictReader(io.StringIO(path.read_text())))
        schema = []
    if table == "runs":
        rows = [{k: v for k, v in r.items() if k not in ("exploration", "finished")} for r in rows]
    return [schema, *rows]


def test_the_packed_trees_are_small(both_stores):
    (rows_url, packed_url), _ = both_stores
    with sqlite3.connect(rows_url.removeprefix("sqlite:///")) as raw:
        rows = raw.execute("SELECT SUM(LENGTH(name) + LENGTH(args) + LENGTH(arg_values) + 40) FROM tasks").fetchone()[0]
    with sqlite3.connect(packed_url.removeprefix("sqlite:///")) as raw:
        packed = raw.execute("SELECT SUM(LENGTH(data)) FROM trees").fetchone()[0]
        dictionary = raw.execute("SELECT SUM(LENGTH(data)) FROM tree_dicts").fetchone()[0]
    assert packed * 8 < rows and dictionary < rows / 2   # one dictionary per exploration, about one tree


# -- a store from before packing -------------------------------------------------------------------------

def test_a_store_from_before_packing_opens_reads_and_grows(tmp_path):
    path, url = old_store(tmp_path)
    with sqlite3.connect(path) as raw:
        stored = raw.execute("SELECT * FROM tasks ORDER BY run_id, node").fetchall()
    store = TraceStore(url, readonly=True)
    assert not store.packed and len(stored) > 100
    assert [tuple(r.values()) for r in store.task_rows(1) + store.task_rows(2)] == stored
    store.close()
    answered = json.loads(cli("query", "--db", url, "SELECT * FROM tasks ORDER BY run_id, node", "--json",
                              "--limit", "10000"))
    assert [tuple(r.values()) for r in answered] == stored
    tree = json.loads(cli("show", "1", "--db", url, "--json"))["tasks"]
    assert tree["name"] == "top-level" and tree["children"]
    exported = cli("export", "before-packing", "--db", url, "--table", "tasks", "--format", "jsonl").splitlines()
    assert len(exported) == len(stored) and json.loads(exported[0])["node"] == 0
    assert json.loads(cli("query", "--db", url, "--question", "failures", "--json"))
    # resumed, the old store gets the new run's tree as rows of its tasks table
    resumed = explore(spec(), 3, seed=3, db=url, resume="before-packing")
    assert resumed.ran == 1 and len(resumed.rows) == 3
    store = TraceStore(url)
    assert not store.packed and len(store.task_rows(3)) > 50
    assert store.exploration_row("before-packing")["keep_trees"] is None   # recorded before the choice existed
    store.close()


# -- --keep-trees --------------------------------------------------------------------------------------

def test_keep_trees_choices():
    ok = {"status": "ok", "goal_reached": True}
    failed = {"status": "failed", "goal_reached": False}
    assert parse_keep_trees(None) == KeepTrees() and str(parse_keep_trees("sample:3")) == "sample:3"
    for bad in ("some", "sample", "sample:0", "sample:x", "failed:2"):
        with pytest.raises(KeepTreesError, match="expected all, failed or sample:N"):
            parse_keep_trees(bad)
    sample = parse_keep_trees("sample:3")
    assert [i for i in range(10) if sample.keeps(ok, i, 10)] == [0, 4, 7]   # 3 of 10, spread
    assert all(sample.keeps(failed, i, 10) for i in range(10))
    assert all(sample.keeps(ok, i, 2) for i in range(2))
    assert not parse_keep_trees("failed").keeps(ok, 0, 1) and parse_keep_trees("failed").keeps(failed, 0, 1)


def test_keep_trees_failed_stores_only_the_failed_runs_trees(tmp_path):
    db = f"sqlite:///{tmp_path / 'k.sqlite'}"
    result = runner.invoke(app, ["explore", "-f", str(EXAMPLES / "set-table-for-four-tray.semspec"), "--runs", "3",
                                 "--seed", "102", "--db", db, "--keep-trees", "failed", "--name", "k", "--json"])
    assert result.exit_code == 0, result.stderr
    with_trees = json.loads(cli("query", "--db", db, "SELECT r.seed, r.status, COUNT(t.node) AS nodes FROM runs r "
                                "LEFT JOIN tasks t ON t.run_id = r.id GROUP BY r.seed ORDER BY r.seed", "--json"))
    assert [(r["seed"], r["nodes"] > 0) for r in with_trees] == [(102, False), (103, True), (104, False)]
    assert json.loads(cli("query", "--db", db, "SELECT COUNT(*) AS n FROM events", "--json"))[0]["n"] > 20
    assert json.loads(cli("query", "--db", db, "SELECT keep_trees FROM explorations", "--json")) == \
        [{"keep_trees": "failed"}]
    assert runner.invoke(app, ["show", "1", "--db", db]).exit_code == 2
    assert runner.invoke(app, ["explore", "-f", str(EXAMPLES / "set-table-for-four-tray.semspec"), "--runs", "4",
                               "--seed", "102", "--db", db, "--resume", "k", "--keep-trees", "all"]).exit_code == 2
    assert runner.invoke(app, ["explore", "-f", str(EXAMPLES / "set-table-for-four-tray.semspec"), "--runs", "1",
                               "--db", db, "--keep-trees", "most"]).exit_code == 2


def test_the_columnar_parquet_export_equals_the_row_by_row_one(both_stores):
    """The tasks of a packed store go to Parquet as columns from the packed trees; the file holds what
    the row-by-row export writes (a failing run, a run that raised, several record batches)."""
    (_, packed_url), folder = both_stores
    store = TraceStore(packed_url, readonly=True)
    old = export.BATCH
    try:
        key = store.exploration_row("same")["key"]
        for batch in (old, 50):
            export.BATCH = batch
            fast, slow = folder / f"fast-{batch}.parquet", folder / f"slow-{batch}.parquet"
            assert export.export_table(store, key, "tasks", "parquet", fast) == \
                export.write_export(lambda: export.iter_records(store, key, "tasks"), "parquet", slow)
            made = [pq.read_table(p) for p in (fast, slow)]
            assert made[0].schema == made[1].schema and made[0].equals(made[1])
            assert made[0].num_rows > 100 and made[0].column("failure").null_count < made[0].num_rows
            for fmt in ("csv", "jsonl"):   # the text formats from the same columns, byte for byte
                fast, slow = folder / f"fast-{batch}.{fmt}", folder / f"slow-{batch}.{fmt}"
                export.export_table(store, key, "tasks", fmt, fast)
                export.write_export(lambda: export.iter_records(store, key, "tasks"), fmt, slow)
                assert fast.read_bytes() == slow.read_bytes(), fmt
    finally:
        export.BATCH = old
        store.close()


@settings(max_examples=40, deadline=None)
@given(trees=st.lists(task_rows(), min_size=1, max_size=4), batch=st.integers(1, 30))
def test_columnar_batches_give_the_row_by_row_parquet(trees, batch, tmp_path_factory):
    """Arbitrary trees (arguments of mixed shapes, nulls, unsorted node ids): the columns made from
    their packed forms are written as the rows are."""
    folder = tmp_path_factory.mktemp("columnar")
    documents = [(run_id, packing.pack_rows(rows)) for run_id, rows in enumerate(trees, 1)]
    records = [export._typed({"run_id": run_id, **row}, export.JSON_COLUMNS["tasks"])
               for run_id, packed in documents for row in sorted(packing.rows(packed), key=lambda r: r["node"])]
    def fast(path: Path) -> None:
        with export.replacing(path) as temporary:
            export._write_parquet(lambda: columnar.task_batches(documents, batch), temporary, None)

    def slow(path: Path) -> None:
        export.write_export(records, "parquet", path)
    made = []
    old = export.BATCH
    export.BATCH = batch
    try:
        for name, write in (("fast", fast), ("slow", slow)):
            try:
                write(folder / f"{name}.parquet")
                table = pq.read_table(folder / f"{name}.parquet")
                made.append((table.schema, table.to_pylist()))
            except SemplanError as e:   # what Parquet cannot hold (a list of empty objects) fails alike
                made.append(str(e).replace(str(folder / name), ""))
    finally:
        export.BATCH = old
    if not isinstance(made[1], str):   # (a batch of lists of empty objects alone fails row by row)
        assert made[0] == made[1]
    for fmt in ("csv", "jsonl"):
        texts = []
        for columns in (True, False):
            handle = io.StringIO(newline="")
            if columns:
                export.write_text_batches(columnar.task_batches(documents, batch), fmt, handle)
            else:
                export._write_text(records, fmt, handle)
            texts.append(handle.getvalue())
        assert texts[0] == texts[1], fmt


def test_the_failures_question_reads_the_trees_summaries_and_answers_as_the_rows(both_stores):
    """A packed store answers --question failures from trees.handlers (no tree unpacked); an exploration
    with a kept tree that has no summary (written before it) from the tasks rows, with the same answer."""
    (rows_url, packed_url), folder = both_stores
    asked = ["query", "--question", "failures", "--exploration", "same", "--json"]
    expected = cli(*asked, "--db", rows_url)
    assert json.loads(expected)
    store = TraceStore(packed_url, readonly=True)
    key = store.exploration_row("same")["key"]
    assert "trees" in store.handler_nodes_sql(key) and "tasks" not in store.handler_nodes_sql(key)
    store.close()
    older = folder / "older.sqlite"
    older.write_bytes(Path(packed_url.removeprefix("sqlite:///")).read_bytes())
    with sqlite3.connect(older) as raw:
        raw.execute("UPDATE trees SET handlers = NULL WHERE run_id = 1")
    store = TraceStore(f"sqlite:///{older}", readonly=True)
    assert "FROM tasks" in store.handler_nodes_sql(key)
    store.close()
    for url in (packed_url, f"sqlite:///{older}"):
        assert cli(*asked, "--db", url) == expected
