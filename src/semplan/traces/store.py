"""The trace store: every run, its parameters, program, figures, whole task tree and events, in a
database through SQLAlchemy (SQLite by default; any SQLAlchemy URL, e.g. PostgreSQL, works).

Explorations are append-only: each gets its own id (and an optional unique name) and nothing ever
deletes another's rows, except ``delete_exploration`` when a user asks to overwrite a named one.
Runs are committed one by one as they finish, so an interrupted exploration loses only the runs in
flight, and ``done`` tells a resumed one which seeds are already there. ``readonly=True`` opens a
store for questions: it never creates a file or a schema and every statement runs read-only.
"""

from __future__ import annotations

import json
import operator
import os
import sqlite3
import time
import uuid
from collections.abc import Iterable
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from sqlalchemy import (
    Boolean,
    Column,
    DateTime,
    Float,
    ForeignKey,
    Integer,
    MetaData,
    String,
    Table,
    Text,
    UniqueConstraint,
    create_engine,
    delete,
    event,
    func,
    inspect,
    select,
    text,
)
from sqlalchemy.engine import Connection, Engine, make_url
from sqlalchemy.exc import ArgumentError, IntegrityError, SQLAlchemyError

from semplan.errors import SemplanError
from semplan.limits import deep_stack
from semplan.lisp.printer import to_string
from semplan.lisp.types import Designator
from semplan.plan.tasks import TaskNode, to_data

DEFAULT_URL = "sqlite:///semplan-runs.sqlite"
QUERY_SECONDS = 30.0   # the default statement time limit of a read-only query


class StoreError(SemplanError):
    """A trace store that cannot be opened or used as asked (bad URL, not a store, a name taken)."""

    def describe(self) -> str:
        return str(self)


def name_taken(name: str, key: str) -> StoreError:
    """The error for a new exploration whose name exploration ``key`` already has."""
    return StoreError(f"an exploration named {name!r} exists ({key}): --resume {name} continues it, "
                      f"--overwrite replaces it")


metadata = MetaData()

explorations = Table(
    "explorations", metadata,
    Column("key", String(64), primary_key=True),     # the exploration's id
    Column("name", String(200), unique=True),        # optional, chosen by the user
    Column("spec", String(16), index=True),          # what runs: the hash of source, scene, params, vary
    Column("source", Text), Column("scene", String(200)), Column("params", Text),
    Column("vary", String(200)), Column("seed", Integer), Column("runs", Integer), Column("created", DateTime),
)

runs = Table(
    "runs", metadata,
    Column("id", Integer, primary_key=True, autoincrement=True),
    Column("exploration", String(64), ForeignKey("explorations.key"), index=True),
    Column("seed", Integer, nullable=False),
    Column("param", String(100), nullable=False, default=""),
    Column("value", String(200), nullable=False, default=""),
    Column("params", Text),
    Column("status", String(20)),                 # ok | failed | error | timeout
    Column("success", Boolean), Column("goal_reached", Boolean),
    Column("failure_type", String(100)), Column("failure_args", Text), Column("error", Text),
    Column("distance", Float), Column("navigations", Integer), Column("picks", Integer), Column("places", Integer),
    Column("tray_loads", String(200)), Column("pattern", String(200)),
    Column("goal_satisfied", Integer), Column("goal_total", Integer),
    Column("tray_poses", Text), Column("program", Text), Column("duration_ms", Float),
    Column("finished", DateTime),
    UniqueConstraint("exploration", "seed", "param", "value", name="one_run_per_seed"),
)

tasks = Table(
    "tasks", metadata,
    Column("run_id", Integer, ForeignKey("runs.id", ondelete="CASCADE"), index=True),
    Column("node", Integer), Column("parent", Integer), Column("name", String(200)), Column("kind", String(20)),
    Column("args", Text), Column("status", String(20)), Column("failure", String(100)), Column("failure_args", Text),
    Column("start", Integer), Column("end", Integer),
    Column("arg_values", Text),      # the arguments as JSON data (designators as objects), beside the printed args
    Column("outcome", String(20)),   # a handler's: retry | return | fall-through
    Column("steps", Integer),        # simulated steps the task took
)

events = Table(
    "events", metadata,
    Column("run_id", Integer, ForeignKey("runs.id", ondelete="CASCADE"), index=True),
    Column("seq", Integer), Column("kind", String(40)), Column("object", String(200)), Column("detail", Text),
)


class TraceStore:
    """One database of runs (``readonly``: for questions, never written)."""

    def __init__(self, url: str = DEFAULT_URL, *, readonly: bool = False) -> None:
        self.url = url
        self.readonly = readonly
        try:
            self.engine: Engine = readonly_engine(url) if readonly else writable_engine(url)
            if readonly:
                if not inspect(self.engine).has_table("runs"):
                    raise StoreError(f"{url}: not a semplan trace store (it has no runs table)")
            else:
                _create_schema(self.engine)
        except SQLAlchemyError as e:
            raise StoreError(f"{url}: cannot open the trace store: {_first_line(e)}") from None

    # -- explorations ------------------------------------------------------------------------------
    def create_exploration(self, spec: str, source: str, scene: str, params: dict, vary: str, seed: int,
                           runs: int, name: str | None = None) -> str:
        """Register a new exploration and return its id; a ``name`` already taken is a ``StoreError``."""
        key = uuid.uuid4().hex[:12]
        try:
            with self.engine.begin() as conn:
                if name is not None:
                    taken = conn.execute(select(explorations.c.key).where(explorations.c.name == name)).first()
                    if taken is not None:
                        raise name_taken(name, taken[0])
                conn.execute(explorations.insert().values(
                    key=key, name=name, spec=spec, source=source, scene=scene,
                    params=json.dumps(params, sort_keys=True), vary=vary, seed=seed, runs=runs,
                    created=datetime.now(UTC)))
        except IntegrityError:
            raise StoreError(f"an exploration named {name!r} was just created by another process") from None
        return key

    def delete_exploration(self, key: str) -> None:
        """Remove one exploration with its runs, tasks and events (only ``--overwrite`` asks for this)."""
        with self.engine.begin() as conn:
            ids = select(runs.c.id).where(runs.c.exploration == key)
            conn.execute(delete(tasks).where(tasks.c.run_id.in_(ids)))
            conn.execute(delete(events).where(events.c.run_id.in_(ids)))
            conn.execute(delete(runs).where(runs.c.exploration == key))
            conn.execute(delete(explorations).where(explorations.c.key == key))

    def set_runs(self, key: str, runs_per_value: int) -> None:
        """Record that exploration ``key`` now asks for ``runs_per_value`` seeds (a resume may extend it)."""
        with self.engine.begin() as conn:
            conn.execute(explorations.update().where(explorations.c.key == key).values(runs=runs_per_value))

    def save(self, record: dict[str, Any]) -> int:
        """Commit one run record (as ``run_record`` makes it) with its task rows and events."""
        row = {k: v for k, v in record.items() if k not in ("tasks", "events")}
        row["finished"] = datetime.now(UTC)
        with self.engine.begin() as conn:
            inserted = conn.execute(runs.insert(), row).inserted_primary_key
            assert inserted is not None   # runs has an integer primary key
            run_id = inserted[0]
            if record.get("tasks"):
                _insert_rows(conn, tasks, run_id, record["tasks"])
            if record.get("events"):
                _insert_rows(conn, events, run_id, record["events"])
        return int(run_id)

    def done(self, key: str) -> set[tuple[str, str, int]]:
        """(param, value, seed) of the runs stored for exploration ``key``."""
        with self.engine.connect() as conn:
            rows = conn.execute(select(runs.c.param, runs.c.value, runs.c.seed).where(runs.c.exploration == key))
            return {(p, v, s) for p, v, s in rows}

    def rows(self, key: str) -> list[dict[str, Any]]:
        with self.engine.connect() as conn:
            result = conn.execute(select(runs).where(runs.c.exploration == key).order_by(runs.c.param, runs.c.value,
                                                                                       runs.c.seed))
            return [dict(r._mapping) for r in result]

    def event_counts(self, key: str, kinds: tuple[str, ...]) -> dict[str, int]:
        """How many events of each of ``kinds`` the exploration ``key``'s runs recorded."""
        with self.engine.connect() as conn:
            result = conn.execute(select(events.c.kind, func.count()).select_from(events.join(runs))
                                  .where(runs.c.exploration == key, events.c.kind.in_(kinds))
                                  .group_by(events.c.kind))
            found = {str(k): int(n) for k, n in result}
        return {k: found.get(k, 0) for k in kinds}

    def run_row(self, run_id: int) -> dict[str, Any] | None:
        """One run's row, or ``None``."""
        with self.engine.connect() as conn:
            found = conn.execute(select(runs).where(runs.c.id == run_id)).first()
            return dict(found._mapping) if found is not None else None

    def exploration_row(self, ref: str) -> dict[str, Any] | None:
        """The exploration named ``ref``, or whose id is ``ref`` or starts with it (``latest``: the
        newest); ``None`` if none or several match."""
        with self.engine.connect() as conn:
            if ref == "latest":
                query = select(explorations).order_by(explorations.c.created.desc()).limit(1)
            else:
                named = conn.execute(select(explorations).where(explorations.c.name == ref)).first()
                if named is not None:
                    return dict(named._mapping)
                query = select(explorations).where(explorations.c.key.startswith(ref)).limit(2)
            found = [dict(r._mapping) for r in conn.execute(query)]
            return found[0] if len(found) == 1 else None

    def explorations(self) -> list[dict[str, Any]]:
        """Every exploration, newest first."""
        with self.engine.connect() as conn:
            return [dict(r._mapping) for r in conn.execute(select(explorations)
                                                           .order_by(explorations.c.created.desc()))]

    def exploration_tasks(self, key: str) -> dict[int, list[dict[str, Any]]]:
        """Every task row of an exploration's runs, by run id."""
        ids = select(runs.c.id).where(runs.c.exploration == key)
        out: dict[int, list[dict[str, Any]]] = {}
        with self.engine.connect() as conn:
            for r in conn.execute(select(tasks).where(tasks.c.run_id.in_(ids)).order_by(tasks.c.run_id, tasks.c.node)):
                row = dict(r._mapping)
                out.setdefault(row["run_id"], []).append(row)
        return out

    def exploration_events(self, key: str, kind: str | None = None) -> dict[int, list[dict[str, Any]]]:
        """An exploration's events (of one kind: ``path``, ``go-around``, ...), by run id."""
        ids = select(runs.c.id).where(runs.c.exploration == key)
        out: dict[int, list[dict[str, Any]]] = {}
        with self.engine.connect() as conn:
            query = select(events).where(events.c.run_id.in_(ids))
            if kind is not None:
                query = query.where(events.c.kind == kind)
            for r in conn.execute(query.order_by(events.c.run_id, events.c.seq)):
                row = dict(r._mapping)
                out.setdefault(row["run_id"], []).append(row)
        return out

    def task_rows(self, run_id: int) -> list[dict[str, Any]]:
        with self.engine.connect() as conn:
            result = conn.execute(select(tasks).where(tasks.c.run_id == run_id).order_by(tasks.c.node))
            return [dict(r._mapping) for r in result]

    def query(self, sql: str, limit: int | None = None, params: dict[str, Any] | None = None,
              seconds: float = QUERY_SECONDS) -> tuple[list[str], list[tuple]]:
        """Run one statement (read-only when the store is); the column names and at most ``limit``
        rows. A statement running past ``seconds`` is stopped with a ``StoreError``."""
        deadline = time.monotonic() + seconds
        with self.engine.connect() as conn:
            if conn.dialect.name == "postgresql":   # read-only transactions: see readonly_engine
                # SET LOCAL takes no bound parameter; set_config(..., true) is the same, bound
                conn.execute(text("SELECT set_config('statement_timeout', :ms, true)"),
                             {"ms": str(max(1, int(seconds * 1000)))})
            elif conn.dialect.name == "sqlite":
                raw: Any = conn.connection.dbapi_connection   # sqlite3's connection
                raw.set_progress_handler(lambda: 1 if time.monotonic() > deadline else 0, 20000)
            try:
                result = conn.execute(text(sql), params or {})
                columns = list(result.keys())
                rows = [tuple(r) for r in (result.fetchmany(limit) if limit else result.fetchall())]
            except SQLAlchemyError as e:
                if time.monotonic() > deadline or "canceling statement due to statement timeout" in str(e):
                    raise StoreError(f"the query ran past its time limit of {seconds:g} s "
                                     f"(--timeout raises it)") from None
                raise
            finally:
                if conn.dialect.name == "sqlite":
                    raw.set_progress_handler(None, 0)
                conn.rollback()
            return columns, rows

    def close(self) -> None:
        self.engine.dispose()


def _insert_rows(conn: Connection, table: Table, run_id: int, rows: list[dict[str, Any]]) -> None:
    """Insert one run's ``rows`` (task or event rows) into ``table``. On SQLite they go to the driver as
    tuples: SQLAlchemy's processing of each row's parameters was most of the time a run took to save, and
    these tables hold only numbers and text. Other databases get SQLAlchemy's batched inserts."""
    if conn.dialect.name != "sqlite":
        conn.execute(table.insert(), [{**r, "run_id": run_id} for r in rows])
        return
    names = [c.name for c in table.columns if c.name != "run_id"]
    quote = conn.dialect.identifier_preparer.quote
    sql = (f"INSERT INTO {quote(table.name)} (run_id, {', '.join(quote(n) for n in names)}) "
           f"VALUES ({', '.join('?' * (len(names) + 1))})")
    values = operator.itemgetter(*names)   # every column, or KeyError (as SQLAlchemy requires them)
    conn.exec_driver_sql(sql, [(run_id, *values(r)) for r in rows])


def writable_engine(url: str) -> Engine:
    """An engine for writing runs; SQLite waits up to 60 s for another process's transaction."""
    try:
        parsed = make_url(url)
        if parsed.get_backend_name() == "sqlite":
            database = parsed.database
            if database and database != ":memory:" and not database.startswith("file:"):
                path = Path(database).expanduser().resolve()
                if not path.parent.is_dir():
                    raise StoreError(f"{url}: the folder {path.parent} does not exist")
                if not os.access(path if path.exists() else path.parent, os.W_OK):
                    raise StoreError(f"{url}: cannot be written (permission denied)")
            return create_engine(url, connect_args={"timeout": 60})
        return create_engine(url)
    except (ArgumentError, ValueError) as e:
        raise StoreError(f"{url}: not a database URL the store understands: {_first_line(e)}") from None
    except ImportError as e:
        raise StoreError(f"{url}: no driver for this database: {_first_line(e)}") from None


def readonly_engine(url: str) -> Engine:
    """An engine that cannot write: SQLite opened with ``mode=ro`` (a missing file is an error, not a
    new store); other databases through read-only transactions (see ``TraceStore.query``)."""
    try:
        parsed = make_url(url)
    except ArgumentError as e:
        raise StoreError(f"{url}: not a database URL the store understands: {_first_line(e)}") from None
    if parsed.get_backend_name() != "sqlite":
        try:
            engine = create_engine(url)
        except ImportError as e:
            raise StoreError(f"{url}: no driver for this database: {_first_line(e)}") from None

        @event.listens_for(engine, "begin")
        def _read_only(conn: Any) -> None:
            if conn.dialect.name == "postgresql":
                conn.exec_driver_sql("SET TRANSACTION READ ONLY")
        return engine
    database = parsed.database
    if not database or database == ":memory:":
        raise StoreError(f"{url}: an in-memory database holds no runs")
    path = Path(database).expanduser()
    if not path.is_file():
        raise StoreError(f"{url}: no such database (run semplan explore first)")
    uri = f"{path.resolve().as_uri()}?mode=ro"

    def connect() -> sqlite3.Connection:
        return sqlite3.connect(uri, uri=True, timeout=60, check_same_thread=False)
    return create_engine("sqlite://", creator=connect)


def _first_line(e: BaseException) -> str:
    text_ = str(getattr(e, "orig", None) or e)
    return text_.splitlines()[0] if text_ else type(e).__name__


def _create_schema(engine: Engine, attempts: int = 5) -> None:
    """Create the tables a new store lacks. Two processes may open one new store at once: the one that
    loses the race sees "already exists" and looks again."""
    for attempt in range(attempts):
        try:
            metadata.create_all(engine)
            _add_missing_columns(engine)
            return
        except SQLAlchemyError as e:
            racing = "already exists" in str(e) or "duplicate key" in str(e) or "duplicate column" in str(e)
            if not racing or attempt == attempts - 1:
                raise
            time.sleep(0.05 * (attempt + 1))


def _add_missing_columns(engine: Engine) -> None:
    """A store written by an older semplan gets the columns added since (they stay empty for old runs)."""
    found = inspect(engine)
    for table in metadata.sorted_tables:
        have = {c["name"] for c in found.get_columns(table.name)}
        for column in table.columns:
            if column.name not in have:
                kind = column.type.compile(engine.dialect)
                with engine.begin() as conn:
                    conn.execute(text(f'ALTER TABLE {table.name} ADD COLUMN "{column.name}" {kind}'))


def task_rows(root: TaskNode) -> list[dict]:
    """One row per node of a task tree (``tree_from_rows`` makes its JSON form of them again): its
    arguments printed and as JSON data; each list or designator the tree passes down many calls is
    printed once."""
    texts: dict[int, str] = {}
    datas: dict[int, str] = {}

    def once(value: Any, made: dict[int, str], make: Any) -> str:
        if type(value) is not tuple and type(value) is not Designator:
            return json.dumps(make(value))
        key = id(value)   # lists and designators are immutable, and the tree keeps them alive
        if key not in made:
            made[key] = json.dumps(make(value))
        return made[key]

    out = []
    with deep_stack():   # values as deeply nested as the printer allows
        for node in root.walk():
            fail = node.failure.to_json() if node.failure is not None else None
            out.append({"node": node.id, "parent": node.parent.id if node.parent is not None else None,
                        "name": node.name, "kind": node.kind,
                        "args": "[" + ", ".join(once(a, texts, to_string) for a in node.args) + "]",
                        "status": node.status, "failure": fail["type"] if fail else None,
                        "failure_args": json.dumps(fail["args"]) if fail else None,
                        "start": node.start, "end": node.end,
                        "arg_values": "[" + ", ".join(once(a, datas, to_data) for a in node.args) + "]",
                        "outcome": node.outcome, "steps": node.steps})
    return out


def store_events(perceptions: Iterable, grasps: Iterable, tray_poses: Iterable,
                 go_arounds: dict[str, int] | None = None, path: Iterable = (),
                 broken: Iterable = (), dropped: Iterable = (), speech: Iterable = (),
                 handovers: Iterable = ()) -> list[dict]:
    """The run's perception, grasp and on-tray events as rows, how often the base went around each
    piece of furniture ("go-around", detail: the count), the base's path ("path", detail: JSON),
    what a grasp broke or let slip ("broken", "dropped", detail: the grasp's force), what the robot
    said ("said": object, who heard it; detail, the text) and handed to whom ("handed")."""
    out: list[dict] = []
    for said, heard in speech:
        out.append({"seq": len(out), "kind": "said", "object": ",".join(heard), "detail": said})
    for obj, person in handovers:
        out.append({"seq": len(out), "kind": "handed", "object": obj, "detail": person})
    for obj, desig in perceptions:
        out.append({"seq": len(out), "kind": "perceived", "object": obj, "detail": desig})
    for obj, strength in grasps:
        out.append({"seq": len(out), "kind": "grasped", "object": obj, "detail": json.dumps({"strength": strength})})
    for kind, events in (("broken", broken), ("dropped", dropped)):
        for obj, force in events:
            out.append({"seq": len(out), "kind": kind, "object": obj, "detail": json.dumps({"force": force})})
    for trip, poses in enumerate(tray_poses):
        for obj, pose in poses:
            out.append({"seq": len(out), "kind": "on-tray", "object": obj,
                        "detail": json.dumps({"trip": trip, "pose": pose})})
    for name, count in (go_arounds or {}).items():
        out.append({"seq": len(out), "kind": "go-around", "object": name, "detail": str(count)})
    points = [[round(x, 3), round(y, 3)] for x, y in path]
    if points:
        out.append({"seq": len(out), "kind": "path", "object": "base", "detail": json.dumps(points)})
    return out


def tree_from_rows(rows: list[dict[str, Any]]) -> dict[str, Any] | None:
    """A task tree's JSON form rebuilt from its rows in the trace store."""
    nodes: dict[int, dict[str, Any]] = {}
    root = None
    for r in sorted(rows, key=lambda r: r["node"]):
        failure = None
        if r.get("failure"):
            failure = {"type": r["failure"], "args": json.loads(r["failure_args"] or "[]")}
        node = {"id": r["node"], "name": r["name"], "kind": r["kind"], "args": json.loads(r["args"] or "[]"),
                "values": json.loads(r["arg_values"]) if r.get("arg_values") else None, "status": r["status"],
                "failure": failure, "start": r["start"], "end": r["end"], "steps": r.get("steps") or 0,
                "outcome": r.get("outcome"), "children": []}
        nodes[r["node"]] = node
        if r["parent"] is None:
            root = node
        elif r["parent"] in nodes:
            nodes[r["parent"]]["children"].append(node)
    for node in nodes.values():
        node["children"].sort(key=lambda c: c["start"])
    return root
