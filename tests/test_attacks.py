"""semplan under attack: what a hostile user tries, each defect found on main with the test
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


# -- 3. printing and every writer of values is bounded (--limit output) ---------------------------------

SHARED = ("(defun dbl (x n) (if (= n 0) x (dbl (append x x) (- n 1)))) "
          "(defun rep (x n acc) (if (= n 0) acc (rep x (- n 1) (cons x acc)))) "
          "(defvar *big* (rep (dbl (list 1) 16) 64 nil))")   # 64 references to one 65,536-element list


@pytest.mark.parametrize("args", [
    ["eval", "-e", SHARED + " *big*"],                                     # the value printed
    ["eval", "--json", "-e", SHARED + " (defun f (x) 1) (f *big*)"],       # a task argument in JSON
    ["eval", "-e", SHARED + " (length (format nil \"~a ~s\" *big* *big*))"],   # format
    ["eval", "-e", SHARED + " (print *big*)"],                             # print
])
def test_printing_shared_structure_is_bounded(args):
    start = time.monotonic()
    result = runner.invoke(app, ["--limit", "output=200000", *args])
    assert result.exit_code in (1, 2) and "output-exhausted" in result.stdout + result.stderr
    assert len(result.stdout) < 400_000
    assert time.monotonic() - start < 30


def test_an_exploration_does_not_store_a_giant_task_argument(tmp_path):
    program = tmp_path / "big.lisp"
    program.write_text(SHARED + " (defun f (x) 1) (f *big*)")
    db = tmp_path / "big.sqlite"
    result = runner.invoke(app, ["--limit", "output=200000", "explore", "--program", str(program), "--runs", "1",
                                 "--db", f"sqlite:///{db}", "--json"])
    assert result.exit_code == 0, result.stderr
    store = TraceStore(f"sqlite:///{db}", readonly=True)
    try:
        rows = store.query("SELECT status, failure_type FROM runs")[1]
    finally:
        store.close()
    assert rows == [("failed", "output-exhausted")]
    assert db.stat().st_size < 1_000_000


def test_the_output_limit_is_a_limit():
    from semplan.limits import parse_limits

    assert parse_limits(["output=1000"]).output == 1000
    small = runner.invoke(app, ["--limit", "output=50", "eval", "-e", "(print \"0123456789012345678901234567890123456789xxxxxxxxxxxxxxx\")"])
    assert small.exit_code == 1 and "output-exhausted" in small.stderr


# -- 4. memory: a program that hoards ends with memory-exhausted --------------------------------------

def test_a_hoarding_program_ends_with_memory_exhausted():
    program = ("(defun dbl (x n) (if (= n 0) x (dbl (append x x) (- n 1)))) "
               "(defun hoard (acc n) (if (= n 0) (length acc) (hoard (cons (dbl (list n) 19) acc) (- n 1)))) "
               "(hoard nil 1000)")
    start = time.monotonic()
    result = runner.invoke(app, ["--limit", "memory=3e8", "eval", "-e", program])
    assert result.exit_code in (1, 2) and "memory-exhausted" in result.stderr, result.stderr
    assert time.monotonic() - start < 30


def test_a_hoarding_program_on_ray_ends_with_memory_exhausted(tmp_path):
    """A Ray actor is not forked from the command, so it takes the bound itself."""
    pytest.importorskip("ray")
    from semplan.experiment import Spec, explore
    from semplan.limits import Limits

    program = ("(defun dbl (x n) (if (= n 0) x (dbl (append x x) (- n 1)))) "
               "(defun hoard (acc n) (if (= n 0) (length acc) (hoard (cons (dbl (list n) 19) acc) (- n 1)))) "
               "(hoard nil 1000)")
    start = time.monotonic()
    done = explore(Spec(program, "program"), 1, workers=1, executor="ray", limits=Limits(memory=300_000_000),
                   db=f"sqlite:///{tmp_path / 'ray.sqlite'}")
    row = done.rows[0]
    assert row["status"] == "failed" and row["failure_type"] == "memory-exhausted", row
    assert time.monotonic() - start < 60


def test_the_memory_bound_is_lifted_after_the_command():
    import resource

    before = resource.getrlimit(resource.RLIMIT_AS)
    assert runner.invoke(app, ["--limit", "memory=3e8", "eval", "-e", "(+ 1 2)"]).exit_code == 0
    assert resource.getrlimit(resource.RLIMIT_AS) == before


# -- 8. raised limits the interpreter cannot honour are refused at start ---------------------------------

@pytest.mark.parametrize("limit,name", [("depth=30000", "depth"), ("nesting=20010", "nesting")])
def test_limits_past_the_stack_are_refused(limit, name):
    result = runner.invoke(app, ["--limit", limit, "eval", "-e", "1"])
    assert result.exit_code == 2
    assert f"--limit {limit}: this process's stack" in result.stderr and f"at most {name}=" in result.stderr


def test_the_deepest_allowed_recursion_through_mapcar_does_not_crash(tmp_path):
    """At the largest depth the check allows, recursion through a builtin (a C frame per level) ends with
    the failure stack-exhausted, in a process of its own (a crash would be exit -11)."""
    import subprocess
    import sys

    from semplan.limits import DEFAULT_LIMITS, max_depth

    deepest = max_depth(DEFAULT_LIMITS.nesting)
    program = "(defun f (n) (if (= n 0) 0 (car (mapcar #'f (list (- n 1))))))" + f" (f {deepest + 5})"
    done = subprocess.run([sys.executable, "-m", "semplan", "--limit", f"depth={deepest}", "--limit", "steps=1e8",
                           "--limit", "seconds=25", "eval", "-e", program], capture_output=True, text=True, timeout=60)
    assert done.returncode == 1 and "stack-exhausted" in done.stderr, (done.returncode, done.stderr[-300:])


# -- 2. a worker that dies is counted, retried once (alone), recorded; the exploration ends ----------------

def _killing_job(job):
    """A pool job that kills its worker process for seed 2 (as a crashing interpreter would)."""
    import signal

    from semplan.experiment import exploration

    if job.seed == 2:
        os.kill(os.getpid(), signal.SIGKILL)
    return exploration._WORKER.run(job)


def test_an_exploration_ends_when_a_seed_kills_its_worker(tmp_path, monkeypatch):
    from semplan.experiment import Spec, exploration, explore

    monkeypatch.setattr(exploration, "_pool_job", _killing_job)   # the forked workers inherit it
    start = time.monotonic()
    done = explore(Spec("(+ 1 2)", "program"), 5, workers=2, db=f"sqlite:///{tmp_path / 'd.sqlite'}")
    assert time.monotonic() - start < 120
    by_seed = {r["seed"]: r for r in done.rows}
    assert sorted(by_seed) == [0, 1, 2, 3, 4]
    assert by_seed[2]["status"] == "error" and "died" in by_seed[2]["error"]
    assert all(by_seed[s]["status"] == "ok" for s in (0, 1, 3, 4))   # the others ran again, alone, and held
    assert any("seed 2" in e for e in done.errors)


# -- 7. workers die with their parent --------------------------------------------------------------------

PARENT = """
import sys
from semplan.experiment import Spec, explore
from semplan.limits import Limits
explore(Spec("(defun dbl (x n) (if (= n 0) x (dbl (append x x) (- n 1)))) (defvar *l* (dbl (list 1) 14)) "
             "(dolist (a *l*) (dolist (b *l*) (+ a b)))", "program"), 8, workers=2,
        db=sys.argv[1], force_workers=True, limits=Limits(steps=10**10, seconds=40))
"""


def _children(pid: int) -> list[int]:
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                found.append(int(entry.name))
    return found


@pytest.mark.skipif(not Path("/proc").is_dir(), reason="needs Linux's /proc")
def test_workers_die_with_their_parent(tmp_path):
    import signal
    import subprocess
    import sys

    parent = subprocess.Popen([sys.executable, "-c", PARENT, f"sqlite:///{tmp_path / 'o.sqlite'}"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 60
        workers: list[int] = []
        while time.monotonic() < deadline and len(workers) < 2:
            time.sleep(0.2)
            workers = _children(parent.pid)
        assert len(workers) >= 2, "the parent started no workers"
        time.sleep(1.0)   # the workers are running their first seeds
        os.kill(parent.pid, signal.SIGKILL)
        parent.wait(timeout=10)
        deadline = time.monotonic() + 10   # a run would go on for 40 s
        alive = workers
        while alive and time.monotonic() < deadline:
            time.sleep(0.2)
            alive = [w for w in workers if Path(f"/proc/{w}").exists()
                     and "Z" not in (Path(f"/proc/{w}/stat").read_text().rsplit(")", 1)[1].split()[:1] or [""])]
        assert not alive, f"workers {alive} outlived their parent"
    finally:
        if parent.poll() is None:
            parent.kill()


# -- 10. writers never destroy: a temporary file beside the target, renamed when whole -------------------

@pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs /dev/full")
@pytest.mark.parametrize("fmt", ["csv", "jsonl", "parquet"])
def test_export_to_a_full_device_is_exit_2_and_leaves_it(store_url, fmt):
    import stat

    result = runner.invoke(app, ["export", "first", "--db", store_url, "--format", fmt, "-o", "/dev/full"])
    assert result.exit_code == 2 and "/dev/full: cannot be written" in result.stderr, result.stderr
    assert stat.S_ISCHR(os.stat("/dev/full").st_mode)


def test_a_failed_export_leaves_the_old_file(store_url, tmp_path, monkeypatch):
    from semplan.traces import export

    target = tmp_path / "mine.csv"
    target.write_text("what the user had\n")

    def half_then_full(records, fmt, handle, *rest):
        handle.write("seed,distance\n")
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(export, "_write_text", half_then_full)
    result = runner.invoke(app, ["export", "first", "--db", store_url, "-o", str(target)])
    assert result.exit_code == 2 and f"{target}: cannot be written: No space left on device" in result.stderr
    assert target.read_text() == "what the user had\n"
    assert [p.name for p in tmp_path.iterdir() if p.name != "runs.sqlite"] == ["mine.csv"]   # no temporary left


def test_outputs_replace_whole_files_and_keep_their_mode(tmp_path):
    from semplan.outputs import OutputError, open_output, write_text

    target = tmp_path / "kept.txt"
    target.write_text("old")
    target.chmod(0o640)
    write_text(target, "new")
    assert target.read_text() == "new" and (target.stat().st_mode & 0o777) == 0o640
    with pytest.raises(OutputError, match="kept.txt: cannot be written"):
        with open_output(target) as handle:
            handle.write("partial")
            raise ValueError("the library broke")
    assert target.read_text() == "new" and len(list(tmp_path.iterdir())) == 1
    with pytest.raises(OutputError, match="cannot be written"):
        write_text(tmp_path / "no-such-folder" / "x.txt", "x")


@pytest.mark.parametrize("plot", ["x.txt", "noformat"])
def test_an_unsupported_plot_format_is_refused_before_the_work(tmp_path, plot):
    start = time.monotonic()
    result = runner.invoke(app, ["explore", "-f", "examples/set-table-for-four-tray.semspec", "--runs", "1",
                                 "--db", f"sqlite:///{tmp_path / 'p.sqlite'}", "--plot", str(tmp_path / plot)])
    assert result.exit_code == 2 and "names no image format; expected one of .png" in result.stderr
    assert time.monotonic() - start < 10 and not (tmp_path / "p.sqlite").exists()


def test_a_plot_is_written_under_its_own_name(tmp_path):
    from semplan.experiment.plot import plot_exploration

    plot_exploration([{"goal_reached": True, "distance": 3.0, "pattern": "2+2"}], None, tmp_path / "d.svg")
    assert (tmp_path / "d.svg").read_text().lstrip().startswith("<?xml") and len(list(tmp_path.iterdir())) == 1


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs /dev/full")
def test_save_params_to_a_full_disk_is_exit_2(tmp_path):
    result = runner.invoke(app, ["explore", "examples/set-table-for-four-tray.semspec", "--runs", "1",
                                 "--db", f"sqlite:///{tmp_path / 's.sqlite'}", "--save-params", "/dev/full"])
    assert result.exit_code == 2 and "/dev/full: cannot be written" in result.stderr, result.stderr


# -- 5, 9. loaders never fetch and never open what is not a regular file the user named ------------------

@pytest.fixture
def listener():
    """A local HTTP server that counts the requests it gets (and answers none for 20 s: a hang)."""
    import http.server
    import threading

    hits: list[str] = []

    class Hang(http.server.BaseHTTPRequestHandler):
        def do_GET(self):
            hits.append(self.path)
            time.sleep(20)

        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Hang)
    server.daemon_threads = True
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}", hits
    server.shutdown()
    server.server_close()


def _interpret_with(ontology: Path):
    return runner.invoke(app, ["interpret", "-f", "examples/add.semspec", "-r", "examples/arithmetic.rules",
                               "--ontology", str(ontology)])


@pytest.mark.parametrize("body", [
    '{{"@context": "{url}/context.jsonld", "@id": "http://x/A"}}',
    '[{{"@context": ["{url}/c1", {{"a": "http://x/"}}], "@id": "http://x/A"}}]',
    '{{"@context": {{"@import": "{url}/c2"}}, "@id": "http://x/A"}}',
    '{{"@context": "file:///etc/hostname", "@id": "http://x/A"}}',
])
def test_a_json_ld_context_is_never_fetched(tmp_path, listener, body):
    url, hits = listener
    onto = tmp_path / "mine.jsonld"
    onto.write_text(body.format(url=url))
    start = time.monotonic()
    result = _interpret_with(onto)
    assert result.exit_code == 2 and "names a document to fetch" in result.stderr and "mine.jsonld:1:" in result.stderr
    assert hits == [] and time.monotonic() - start < 10


@pytest.mark.parametrize("body", [
    '<?xml version="1.0"?>\n<!DOCTYPE rdf:RDF SYSTEM "{url}/owl.dtd">\n<rdf:RDF '
    'xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#"/>',
    '<?xml version="1.0"?>\n<!DOCTYPE r [<!ENTITY e SYSTEM "{url}/e">]>\n<r>&e;</r>',
])
def test_xml_entities_and_external_dtds_are_refused(tmp_path, listener, body):
    url, hits = listener
    onto = tmp_path / "mine.owl"
    onto.write_text(body.format(url=url))
    result = _interpret_with(onto)
    assert result.exit_code == 2 and "mine.owl:2:1" in result.stderr and hits == []


def test_owl_imports_are_not_followed(tmp_path, listener):
    url, hits = listener
    onto = tmp_path / "mine.ttl"
    onto.write_text(f"@prefix owl: <http://www.w3.org/2002/07/owl#> .\n@prefix rdfs: "
                    f"<http://www.w3.org/2000/01/rdf-schema#> .\n<http://x/o> a owl:Ontology ; owl:imports <{url}/gum.owl> .\n"
                    f"<http://x/Mine> rdfs:subClassOf <http://x/Thing> .\n")
    start = time.monotonic()
    result = _interpret_with(onto)
    assert result.exit_code == 0, result.stderr
    assert hits == [] and time.monotonic() - start < 15


def _scene_with(tmp_path: Path, model: str, robot: str | None = None) -> Path:
    text = (Path("src/semplan/data/scenes/kitchen.yaml").read_text()
            .replace("model: models/serving-tray.urdf", f"model: {model}"))
    if robot is not None:
        text = text.replace("model: franka_panda/panda.urdf", f"model: {robot}")
    scene = tmp_path / "scene.yaml"
    scene.write_text(text)
    return scene


@pytest.mark.parametrize("model", ["{tmp}/folder.urdf", "models", "/dev/zero", "/dev/null"])
def test_a_model_that_is_not_a_regular_file_is_a_located_error(tmp_path, model):
    (tmp_path / "folder.urdf").mkdir()
    (tmp_path / "models").mkdir()
    scene = _scene_with(tmp_path, model.format(tmp=tmp_path))
    result = runner.invoke(app, ["run", "--program", "examples/trips.lisp", "--scene", str(scene)])
    assert result.exit_code == 2 and f"{scene}: object tray: the model" in result.stderr
    assert "is not a regular file" in result.stderr


@pytest.mark.parametrize("mesh,expected", [
    ("/dev/zero", "outside the model's folder"),
    ("../../../../etc/hostname", "outside the model's folder"),
    ("http://127.0.0.1:9/m.obj", "is a URL"),
    ("sub", "is not a regular file"),
])
def test_a_mesh_outside_the_models_folder_is_refused(tmp_path, mesh, expected):
    (tmp_path / "sub").mkdir()
    urdf = tmp_path / "tray.urdf"
    urdf.write_text(Path("src/semplan/data/scenes/models/serving-tray.urdf").read_text().replace(
        "<box size", f'<mesh filename="{mesh}"/><box size', 1))
    scene = _scene_with(tmp_path, str(urdf))
    result = runner.invoke(app, ["run", "--program", "examples/trips.lisp", "--scene", str(scene)])
    assert result.exit_code == 2 and expected in result.stderr, result.stderr


def test_a_robot_model_that_is_a_folder_is_refused(tmp_path):
    (tmp_path / "arm").mkdir()
    scene = _scene_with(tmp_path, "models/serving-tray.urdf", robot=str(tmp_path / "arm"))
    result = runner.invoke(app, ["run", "--program", "examples/trips.lisp", "--scene", str(scene)])
    assert result.exit_code == 2 and "robot.model: the model" in result.stderr


# -- 8, 12. names and references: exact, printable, bounded; store rm and vacuum -------------------------

def test_wildcards_in_a_reference_match_nothing(store_url):
    for ref in ("%", "_", "%%", "f%", "_irst"):
        result = runner.invoke(app, ["export", ref, "--db", store_url])
        assert result.exit_code == 2 and "no such exploration" in result.stderr, ref
    assert runner.invoke(app, ["export", "first", "--db", store_url]).exit_code == 0


@pytest.mark.parametrize("name,expected", [
    ("latest", "reserved"), ("LATEST", "reserved"), ("", "empty or blank"), ("   ", "empty or blank"),
    ("a\x1b[2Jb", "control character U+001B"), ("two\nlines", "control character U+000A"),
    ("x" * 201, "at most 200"),
])
def test_names_an_exploration_cannot_have(tmp_path, name, expected):
    db = tmp_path / "n.sqlite"
    result = runner.invoke(app, ["explore", "examples/set-table-for-four-tray.semspec", "--runs", "1",
                                 "--db", f"sqlite:///{db}", "--name", name])
    assert result.exit_code == 2 and expected in result.stderr
    from semplan.traces.store import StoreError

    store = TraceStore(f"sqlite:///{tmp_path / 'api.sqlite'}")
    try:
        with pytest.raises(StoreError, match=expected.split()[0]):
            store.create_exploration("s", "(x)", "kitchen", {}, "null", 0, 1, name=name)
    finally:
        store.close()


def test_control_characters_in_a_store_never_reach_the_terminal(store_url):
    store = TraceStore(store_url)
    try:
        with store.engine.begin() as conn:
            conn.exec_driver_sql("UPDATE explorations SET scene = 'k\x1b]0;owned\x07\x1b[2J'")
    finally:
        store.close()
    result = _query(store_url, "SELECT scene FROM explorations")
    assert result.exit_code == 0 and "\x1b" not in result.stdout and "\\x1b" in result.stdout


def test_a_long_reference_is_an_error_not_a_crash(store_url):
    result = runner.invoke(app, ["export", "a" * 60_000, "--db", store_url])
    assert result.exit_code == 2 and "a reference of 60000 characters" in result.stderr
    result = _query(store_url, "--exploration", "b" * 60_000, "SELECT * FROM runs WHERE exploration = :exploration")
    assert result.exit_code == 2 and "at most 200" in result.stderr


def test_a_run_id_past_the_integers_is_exit_2(store_url):
    result = runner.invoke(app, ["show", "99999999999999999999", "--db", store_url])
    assert result.exit_code == 2


def test_store_rm_removes_one_exploration_only_with_yes(store_url):
    store = TraceStore(store_url)
    other = store.create_exploration("spec", "(y)", "kitchen", {}, "null", 0, 1, name="second")
    store.save({**_record(0), "exploration": other})
    store.close()
    refused = runner.invoke(app, ["store", "rm", "first", "--db", store_url])
    assert refused.exit_code == 2 and "add --yes" in refused.stderr and _runs(store_url) == 2
    assert runner.invoke(app, ["store", "rm", "latest", "--yes", "--db", store_url]).exit_code == 2
    assert runner.invoke(app, ["store", "rm", "%", "--yes", "--db", store_url]).exit_code == 2
    done = runner.invoke(app, ["store", "rm", "first", "--yes", "--db", store_url])
    assert done.exit_code == 0 and "removed exploration" in done.stdout and "2 runs" in done.stdout
    listed = runner.invoke(app, ["store", "ls", "--json", "--db", store_url])
    import json

    assert [e["name"] for e in json.loads(listed.stdout)] == ["second"]
    assert _query(store_url, "SELECT COUNT(*) AS n FROM runs", "--json").stdout.count('"n": 1') == 1
    assert runner.invoke(app, ["store", "vacuum", "--db", store_url]).exit_code == 0


def test_vacuum_gives_the_space_back(tmp_path):
    url = f"sqlite:///{tmp_path / 'v.sqlite'}"
    store = TraceStore(url)
    key = store.create_exploration("spec", "(x)", "kitchen", {}, "null", 0, 1, name="big")
    store.save({**_record(0), "exploration": key, "program": "x" * 3_000_000})
    store.close()
    before = (tmp_path / "v.sqlite").stat().st_size
    assert runner.invoke(app, ["store", "rm", "big", "--yes", "--db", url]).exit_code == 0
    result = runner.invoke(app, ["store", "vacuum", "--db", url])
    assert result.exit_code == 0 and "bytes freed" in result.stdout
    assert (tmp_path / "v.sqlite").stat().st_size < before / 4


# -- 12. the lower items: a locked store, a WAL store -----------------------------------------------------

def test_timeout_bounds_the_wait_for_a_locked_store(tmp_path):
    import sqlite3

    url = f"sqlite:///{tmp_path / 'l.sqlite'}"
    TraceStore(url).close()
    holder = sqlite3.connect(tmp_path / "l.sqlite", isolation_level=None)
    holder.execute("BEGIN EXCLUSIVE")
    try:
        start = time.monotonic()
        result = _query(url, "--timeout", "1", "SELECT COUNT(*) FROM runs")
        assert result.exit_code == 2 and "locked" in result.stderr
        assert time.monotonic() - start < 8
    finally:
        holder.execute("ROLLBACK")
        holder.close()


def test_a_query_on_a_wal_store_leaves_no_files(tmp_path):
    import sqlite3

    url = f"sqlite:///{tmp_path / 'w.sqlite'}"
    store = TraceStore(url)
    store.create_exploration("s", "(x)", "kitchen", {}, "null", 0, 1, name="w")
    store.close()
    connection = sqlite3.connect(tmp_path / "w.sqlite")
    connection.execute("PRAGMA journal_mode=WAL")
    connection.close()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["w.sqlite"]
    assert _query(url, "SELECT COUNT(*) FROM explorations").exit_code == 0
    assert runner.invoke(app, ["export", "w", "--db", url]).exit_code == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["w.sqlite"]


def test_a_lexicon_value_that_is_not_a_word_is_refused(tmp_path):
    lexicon = tmp_path / "mine.yaml"
    for body, where in (("nouns:\n  bowl: {a: 1}\n", "nouns.bowl: expected a word, got a mapping"),
                        ("nouns:\n  bowl: [x, y]\n", "nouns.bowl: expected a word, got a list"),
                        ("generic: [[thing]]\n", "generic: expected a word, got a list")):
        lexicon.write_text(body)
        result = runner.invoke(app, ["parse", "--lexicon", str(lexicon), "bring me the bowl"])
        assert result.exit_code == 2 and where in result.stderr, result.stderr


def test_an_error_about_a_long_sentence_stays_a_line_long():
    result = runner.invoke(app, ["parse", "pick up the " + "cup " * 20_000 + "zzzq"])
    assert result.exit_code == 2 and "unknown word 'zzzq'" in result.stderr
    assert len(result.stderr) < 2000
    word = runner.invoke(app, ["parse", "pick up the " + "x" * 100_000])
    assert word.exit_code == 2 and len(word.stderr) < 2000


# -- 6. the report's data cannot close or comment out its script (fixed before; held here end to end) -----

def test_a_report_of_a_hostile_program_keeps_its_script(store_url, tmp_path):
    store = TraceStore(store_url)
    try:
        with store.engine.begin() as conn:
            conn.exec_driver_sql("UPDATE explorations SET source = '(print \"<!--<script></script>\")'")
    finally:
        store.close()
    page = tmp_path / "r.html"
    result = runner.invoke(app, ["report", "first", "--db", store_url, "-o", str(page)])
    assert result.exit_code == 0, result.stderr
    text = page.read_text()
    assert "<!--<script>" not in text and text.count("</script>") == text.count("<script")


# -- further attacks, as a table: each ends within 30 s with exit 1 or 2 and a located message, in bounded
# memory, writing nothing but its named outputs (run in a process of its own: its peak RSS is its own) ----

KITCHEN = Path("src/semplan/data/scenes/kitchen.yaml").resolve().read_text()
BOMB = "a: &a [x, x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"{c}: &{c} [*{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}]\n"
    for p, c in zip("abcdefgh", "bcdefghi"))
DEEP_CALLS = "(defun f (n) (f (+ n 1))) (f 0)"
STORE_QUERY = ["query", "--db", "sqlite:///runs.sqlite"]

# (name, arguments, files to write first, the message's pattern: where, and what)
ATTACKS = [
    # store queries
    ("query-attach-second", STORE_QUERY + ["SELECT 1; ATTACH DATABASE 'x.db' AS x"], {}, r"query:1:11: a second"),
    ("query-attach", STORE_QUERY + ["ATTACH DATABASE 'x.db' AS x"], {}, r"only SELECT"),
    ("query-vacuum-into", STORE_QUERY + ["VACUUM INTO 'copy.db'"], {}, r"only SELECT"),
    ("query-with-vacuum", STORE_QUERY + ["WITH a AS (SELECT 1) SELECT 1; VACUUM INTO 'c.db'"], {}, r"query:1:\d+"),
    ("query-load-extension", STORE_QUERY + ["SELECT load_extension('/tmp/x.so')"], {}, r"query failed: not authorized"),
    ("query-pragma-write", STORE_QUERY + ["SELECT * FROM pragma_journal_mode('delete')"], {}, r"query failed"),
    ("query-endless-cte", STORE_QUERY + ["--timeout", "1", "WITH RECURSIVE c(x) AS (SELECT 1 UNION ALL SELECT x + 1 "
                                         "FROM c) SELECT COUNT(*) FROM c"], {}, r"time limit of 1 s"),
    ("query-huge-blob", STORE_QUERY + ["SELECT randomblob(2000000000)"], {}, r"more than \d+ bytes"),
    ("query-huge-zeroblob", STORE_QUERY + ["SELECT length(zeroblob(500000000))"], {}, r"more than \d+ bytes"),
    ("query-many-rows-bytes", STORE_QUERY + ["--max-bytes", "5000", "--limit", "100000", "WITH RECURSIVE c(x) AS "
                                             "(SELECT 1 UNION ALL SELECT x + 1 FROM c) SELECT x FROM c"], {},
     r"more than 5000 bytes"),
    ("query-unclosed-comment", STORE_QUERY + ["SELECT 1 /* ; DELETE FROM runs"], {}, r"query:1:10: this comment"),
    ("query-unclosed-string", STORE_QUERY + ["SELECT 'a; DELETE FROM runs"], {}, r"query:1:8: this quoted text"),
    ("query-missing-parameter", STORE_QUERY + ["SELECT * FROM runs WHERE id = :nothing"], {}, r"query failed"),
    ("query-wildcard-exploration", STORE_QUERY + ["--exploration", "%", "SELECT * FROM runs WHERE exploration = "
                                                  ":exploration"], {}, r"--exploration %: no such exploration"),
    ("query-no-store", ["query", "--db", "sqlite:///missing.sqlite", "SELECT 1"], {}, r"missing.sqlite: no such"),
    ("query-not-a-store", ["query", "--db", "sqlite:///prog.lisp", "SELECT 1"], {"prog.lisp": "(+ 1 2)"},
     r"prog.lisp"),
    ("query-closed-port", ["query", "--db", "postgresql+psycopg://u:p@127.0.0.1:9/x", "SELECT 1"], {},
     r"127.0.0.1:9/x: cannot open"),
    ("query-unknown-driver", ["query", "--db", "nosuchdb://x/y", "SELECT 1"], {}, r"nosuchdb://x/y"),
    # programs
    ("program-endless-recursion", ["eval", "-e", DEEP_CALLS], {}, r"stack-exhausted.*\n\s+at: top-level > f"),
    ("program-shared-print", ["--limit", "output=100000", "eval", "-e", SHARED + " (print *big*)"], {},
     r"output-exhausted"),
    ("program-hoard", ["--limit", "memory=3e8", "eval", "-e", "(defun dbl (x n) (if (= n 0) x (dbl (append x x) "
                       "(- n 1)))) (defun h (acc n) (h (cons (dbl (list n) 18) acc) (+ n 1))) (h nil 0)"], {},
     r"memory-exhausted"),
    ("program-huge-integer", ["eval", "-e", "(expt 7 (expt 7 7))"], {}, r"resource-exhausted: expt"),
    ("program-doubling-string", ["eval", "-e", "(defun s (x) (s (format nil \"~a~a\" x x))) (s \"ab\")"], {},
     r"output-exhausted.*\n\s+at: top-level > s"),
    ("program-unclosed", ["eval", "prog.lisp"], {"prog.lisp": "(defun f (x)\n  (+ x 1)\n"}, r"prog.lisp:1:1: unclosed"),
    ("program-nesting", ["eval", "prog.lisp"], {"prog.lisp": "(" * 5000 + ")" * 5000},
     r"prog.lisp:1:\d+: nested more than 400"),
    ("program-too-large", ["--limit", "file_bytes=1000", "eval", "prog.lisp"], {"prog.lisp": "1 " * 2000},
     r"prog.lisp: larger than 1000 bytes"),
    ("program-not-utf8", ["eval", "prog.lisp"], {"prog.lisp": b"(print \"\xff\xfe\")"}, r"prog.lisp:1:\d+: not UTF-8"),
    ("program-python-escape", ["eval", "-e", "(__import__ \"os\")"], {}, r"unknown-function __import__"),
    ("program-attribute", ["eval", "-e", "(funcall 'car.__class__ nil)"], {}, r"at: top-level"),
    ("program-retry-forever", ["eval", "-e", "(with-failure-handling ((failure (e) (retry))) (fail object-not-found))"],
     {}, r"at: top-level"),
    ("program-handler-loop", ["--limit", "seconds=2", "eval", "-e", "(defun l () (with-failure-handling "
                              "((resource-exhausted (e) (l))) (l))) (l)"], {}, r"at: top-level"),
    ("program-printing-loop", ["--limit", "output=100000", "eval", "-e", "(defun p (n) (princ \"xxxxxxxxxx\") "
                               "(p (+ n 1))) (p 0)"], {}, r"output-exhausted|stack-exhausted"),
    ("program-deep-data-json", ["--limit", "output=100000", "eval", "--json", "-e", "(defun nest (x n) (if (= n 0) x "
                                "(nest (list x x) (- n 1)))) (defun f (x) 1) (f (nest 1 40))"], {}, r"output-exhausted"),
    # limits themselves
    ("limit-depth-past-stack", ["--limit", "depth=1e9", "eval", "-e", "1"], {}, r"--limit depth=1000000000: this "),
    ("limit-negative", ["--limit", "steps=-1", "eval", "-e", "1"], {}, r"--limit 'steps=-1': expected a positive"),
    ("limit-nan", ["--limit", "seconds=nan", "eval", "-e", "1"], {}, r"--limit 'seconds=nan'"),
    ("limit-unknown", ["--limit", "bogus=1", "eval", "-e", "1"], {}, r"--limit 'bogus=1': expected NAME=VALUE"),
    # rule files
    ("rules-unclosed", ["interpret", "-f", "{examples}/add.semspec", "-r", "bad.rules"], {"bad.rules": "(:- [(:a . ?x)"},
     r"bad.rules:1:\d+"),
    ("rules-cycle", ["interpret", "-f", "{examples}/add.semspec", "--no-shipped-rules", "-r", "cycle.rules"],
     {"cycle.rules": "(:- [(:a . arithmetic-op) ...] [(:a . other-op) ...])\n"
                     "(:- [(:a . other-op) ...] [(:a . arithmetic-op) ...])\n"}, r"cycle.rules:\d+"),
    ("rules-device", ["--limit", "file_bytes=1000", "interpret", "-f", "{examples}/add.semspec", "-r", "/dev/zero"],
     {}, r"/dev/zero"),
    ("rules-python-in-consequent", ["interpret", "-f", "{examples}/add.semspec", "--no-shipped-rules", "-r", "py.rules"],
     {"py.rules": "(:- [(:a . ?x) ...] [(:fn . ,(__import__ \"os\")) (:args . nil)])\n"}, r"py.rules:1:\d+"),
    ("rules-huge-consequent", ["--limit", "output=100000", "interpret", "-f", "{examples}/add.semspec",
                               "--no-shipped-rules", "-r", "k.lisp", "-r", "big.rules"],
     {"k.lisp": "(defun dbl (x n) (if (= n 0) x (dbl (append x x) (- n 1))))\n"
                "(defun rep (x n acc) (if (= n 0) acc (rep x (- n 1) (cons x acc))))\n",
      "big.rules": "(:- [(:a . arithmetic-op) (:operands . ?args)]\n"
                   "    [(:fn . list) (:args . ,(rep (dbl (list 1) 16) 64 nil))])\n(declare-keys :a :operands)\n"},
     r"big.rules:1:1"),
    # scenes
    ("scene-yaml-bomb", ["parse", "--scene", "bomb.yaml", "pick up the cup"], {"bomb.yaml": BOMB},
     r"bomb.yaml:\d+:\d+: .*more than"),
    ("scene-recursive-alias", ["parse", "--scene", "loop.yaml", "pick up the cup"],
     {"loop.yaml": "name: &n [*n]\n"}, r"loop.yaml"),
    ("scene-many-objects", ["parse", "--scene", "many.yaml", "pick up the cup"],
     {"many.yaml": KITCHEN.replace("repeat: cups\n    name: cup-{i}", "repeat: 1000000\n    name: cup-{i}")},
     r"many.yaml:\d+:\d+"),
    ("scene-nan-pose", ["parse", "--scene", "nan.yaml", "pick up the cup"],
     {"nan.yaml": KITCHEN.replace("pose: [-1.6, 0.0, 0.0]", "pose: [.nan, 0.0, 0.0]")}, r"nan.yaml:\d+:\d+"),
    ("scene-not-a-mapping", ["parse", "--scene", "list.yaml", "pick up the cup"], {"list.yaml": "[1, 2]\n"},
     r"list.yaml"),
    ("scene-model-device", ["run", "--program", "{examples}/trips.lisp", "--scene", "dev.yaml"],
     {"dev.yaml": KITCHEN.replace("model: models/serving-tray.urdf", "model: /dev/zero")},
     r"dev.yaml: object tray: the model '/dev/zero' is not a regular file"),
    # lexicons
    ("lexicon-mapping-value", ["parse", "--lexicon", "lex.yaml", "bring me the bowl"],
     {"lex.yaml": "nouns:\n  bowl: {a: 1}\n"}, r"lex.yaml: nouns.bowl: expected a word"),
    ("lexicon-bomb", ["parse", "--lexicon", "lex.yaml", "pick up the cup"], {"lex.yaml": BOMB},
     r"lex.yaml:\d+:\d+"),
    ("lexicon-unknown-section", ["parse", "--lexicon", "lex.yaml", "pick up the cup"],
     {"lex.yaml": "spells: {x: y}\n"}, r"lex.yaml: unknown section 'spells'"),
    ("sentence-long-word", ["parse", "pick up the " + "q" * 100_000], {}, r"unknown word"),
    # ontologies
    ("ontology-remote-context", ["interpret", "-f", "{examples}/add.semspec", "-r", "{examples}/arithmetic.rules",
                                 "--ontology", "o.jsonld"],
     {"o.jsonld": '{"@context": "http://127.0.0.1:9/c", "@id": "http://x/A"}'}, r"o.jsonld:1:\d+: the JSON-LD"),
    ("ontology-entity", ["interpret", "-f", "{examples}/add.semspec", "-r", "{examples}/arithmetic.rules",
                         "--ontology", "o.owl"],
     {"o.owl": '<?xml version="1.0"?>\n<!DOCTYPE r [<!ENTITY a "aaaa">]>\n<r>&a;</r>'}, r"o.owl:2:1"),
    ("ontology-bad-turtle", ["interpret", "-f", "{examples}/add.semspec", "-r", "{examples}/arithmetic.rules",
                             "--ontology", "o.ttl"], {"o.ttl": "@prefix x: <http://x/ .\nx:a x:b"},
     r"o.ttl: cannot read the OWL file"),
    # CLI options and writers
    ("explore-zero-runs", ["explore", "{examples}/set-table-for-four-tray.semspec", "--runs", "0", "--db",
                           "sqlite:///e.sqlite"], {}, r"--runs|runs must be"),
    ("explore-many-workers", ["explore", "{examples}/set-table-for-four-tray.semspec", "--workers", "100000",
                              "--db", "sqlite:///e.sqlite"], {}, r"--workers 100000"),
    ("explore-name-latest", ["explore", "{examples}/set-table-for-four-tray.semspec", "--name", "latest",
                             "--db", "sqlite:///e.sqlite"], {}, r"--name latest: reserved"),
    ("explore-plot-text", ["explore", "{examples}/set-table-for-four-tray.semspec", "--plot", "p.txt",
                           "--db", "sqlite:///e.sqlite"], {}, r"--plot p.txt: the suffix '.txt'"),
    ("export-unknown-format", ["export", "first", "--db", "sqlite:///runs.sqlite", "--format", "xml"], {},
     r"--format xml"),
    ("export-no-folder", ["export", "first", "--db", "sqlite:///runs.sqlite", "-o", "no/such/x.csv"], {},
     r"no/such/x.csv: the folder no/such does not exist"),
    ("report-full-disk", ["report", "first", "--db", "sqlite:///runs.sqlite", "-o", "/dev/full"], {},
     r"/dev/full: cannot be written"),
    ("show-negative", ["show", "-5", "--db", "sqlite:///runs.sqlite"], {}, r"-5|No such option"),
    ("store-rm-wildcard", ["store", "rm", "f%", "--yes", "--db", "sqlite:///runs.sqlite"], {},
     r"store rm f%: no such exploration"),
]


@pytest.fixture(scope="module")
def attack_store(tmp_path_factory):
    """A small store every attack that needs one gets a copy of."""
    path = tmp_path_factory.mktemp("store") / "runs.sqlite"
    store = TraceStore(f"sqlite:///{path}")
    key = store.create_exploration("spec", "(x)", "kitchen", {}, "null", 0, 2, name="first")
    for seed in (0, 1):
        store.save({**_record(seed), "exploration": key})
    store.close()
    return path


# runs ``python -m semplan ARGS`` and, as the process ends, writes its peak resident size (VmHWM, of this
# process alone: a forked child's rusage would count the pytest process it was forked from) to $PEAK_FILE
PEAK = """
import atexit, os, runpy, sys
def peak():
    with open("/proc/self/status") as status, open(os.environ["PEAK_FILE"], "w") as out:
        out.write(next((l.split()[1] for l in status if l.startswith("VmHWM")), "0"))
atexit.register(peak)
sys.argv = ["semplan"] + sys.argv[1:]
runpy.run_module("semplan", run_name="__main__")
"""


def _tree(folder: Path) -> dict[str, float]:
    return {str(p.relative_to(folder)): p.stat().st_mtime for p in folder.rglob("*")}


@pytest.mark.parametrize("name,args,files,where", ATTACKS, ids=[a[0] for a in ATTACKS])
def test_attack(name, args, files, where, tmp_path, attack_store):
    import re
    import shutil
    import subprocess
    import sys

    work, logs = tmp_path / "work", tmp_path / "logs"
    work.mkdir()
    logs.mkdir()
    if any("runs.sqlite" in a for a in args):
        shutil.copy(attack_store, work / "runs.sqlite")
    for file, content in files.items():
        (work / file).write_bytes(content if isinstance(content, bytes) else content.encode())
    examples = str(Path("examples").resolve())
    argv = [a.replace("{examples}", examples) for a in args]
    before = _tree(work)
    peak_file = tmp_path / "peak"
    env = {**os.environ, "SEMPLAN_LOG_DIR": str(logs), "PYTHONPATH": str(Path("src").resolve()),
           "PEAK_FILE": str(peak_file)}
    start = time.monotonic()
    with open(tmp_path / "out", "wb") as out, open(tmp_path / "err", "wb") as err:
        done = subprocess.run([sys.executable, "-c", PEAK, *argv], cwd=work, stdout=out, stderr=err, env=env,
                              timeout=60)
    seconds = time.monotonic() - start
    stderr = (tmp_path / "err").read_text(errors="replace")
    peak_mb = int(peak_file.read_text() or 0) / 1024 if peak_file.exists() else float("nan")
    process = done
    report = os.environ.get("SEMPLAN_ATTACK_REPORT")
    if report:
        with open(report, "a") as handle:
            handle.write(f"{name}\t{process.returncode}\t{seconds:.1f}\t{peak_mb:.0f}\n")
    assert process.returncode in (1, 2), (process.returncode, stderr[-500:])
    assert seconds < 30
    assert "Traceback" not in stderr and not list(logs.iterdir())
    assert re.search(where, stderr), stderr[-800:]
    assert peak_mb < 1200, peak_mb   # (nan, no figure, fails too)
    assert _tree(work) == before, "the attack wrote or changed files"


@pytest.mark.parametrize("store_url", BACKENDS[1:], indirect=True)
def test_the_documented_read_only_role_answers_and_cannot_write(store_url):
    """docs/store.md's role, made for the test's schema: questions work, writes are refused by the server."""
    from sqlalchemy import create_engine
    from sqlalchemy.engine import make_url

    schema = store_url.split("search_path%3D")[1]
    role = f"reader_{uuid.uuid4().hex[:8]}"
    admin = create_engine(POSTGRES)
    database = make_url(POSTGRES).database
    with admin.begin() as conn:
        for sql in (f"CREATE ROLE {role} LOGIN PASSWORD 'pw'", f"GRANT CONNECT ON DATABASE {database} TO {role}",
                    f"GRANT USAGE ON SCHEMA {schema} TO {role}",
                    f"GRANT SELECT ON ALL TABLES IN SCHEMA {schema} TO {role}",
                    f"ALTER ROLE {role} SET default_transaction_read_only = on",
                    f"ALTER ROLE {role} SET statement_timeout = '60s'"):
            conn.exec_driver_sql(sql)
    try:
        url = make_url(store_url).set(username=role, password="pw").render_as_string(hide_password=False)
        asked = _query(url, "--json", "SELECT COUNT(*) AS n FROM runs")
        assert asked.exit_code == 0 and '"n": 2' in asked.stdout, asked.stderr
        store = TraceStore(url, readonly=True)
        try:
            with pytest.raises(Exception, match="permission denied|read-only"):
                with store.engine.begin() as conn:
                    conn.exec_driver_sql("SET TRANSACTION READ WRITE")
                    conn.exec_driver_sql("DELETE FROM runs")
        finally:
            store.close()
        assert _runs(store_url) == 2
    finally:
        with admin.begin() as conn:
            conn.exec_driver_sql(f"DROP OWNED BY {role}")
            conn.exec_driver_sql(f"DROP ROLE {role}")
        admin.dispose()


# -- fuzz: the statement finder never crashes, and a second statement never slips through ----------------

from hypothesis import given, settings  # noqa: E402 - the fuzz part of this file
from hypothesis import strategies as st  # noqa: E402

FRAGMENTS = st.sampled_from(["SELECT", " ", "1", "'a;b'", "'", '"x;y"', '"', "--c;\n", "\n", "/* ; */", "/*", "*/",
                             "$$;$$", "$t$ ; $t$", "$", "E'\\';'", "[a;b]", "`q;`", "x", ",", "(", ")", "''"])


@settings(max_examples=300, deadline=None)
@given(st.lists(FRAGMENTS, max_size=12), st.sampled_from(["sqlite", "postgresql"]))
def test_the_statement_finder_takes_any_text(parts, dialect):
    text = "".join(parts)
    try:
        kept = single_statement(text, dialect)
    except StatementError as e:
        assert e.line >= 1 and e.column >= 1
        return
    assert text.strip().startswith(kept) or kept == text.strip()


@settings(max_examples=200, deadline=None)
@given(st.lists(FRAGMENTS, max_size=8), st.sampled_from(["sqlite", "postgresql"]))
def test_a_second_statement_after_a_closed_first_is_always_found(parts, dialect):
    first = "".join(parts)
    try:
        single_statement(first, dialect)
    except StatementError:
        return   # the first is not closed: nothing to add to
    with pytest.raises(StatementError, match="a second statement|never closed"):
        single_statement(first + "\n;DELETE FROM runs", dialect)
