"""The trace store: every run, its parameters, program, figures, whole task tree and events, in a
database through SQLAlchemy (SQLite by default; any SQLAlchemy URL, e.g. PostgreSQL, works).

A run's task tree is kept packed, one compressed document per run in ``trees`` (see
``traces.packing``), and ``tasks`` is a view that shows every node as the row it always was, so SQL over
``tasks`` keeps its answers: on SQLite the view unpacks through the function ``semplan_tree``, which
every connection the store opens has (other SQLite programs see ``runs``, ``events`` and ``trees`` but
cannot read the view); on PostgreSQL through its own JSON functions. A store made by an older semplan
keeps its ``tasks`` table, and new runs in it are written there as before.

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
import threading
import time
import uuid
from collections.abc import Iterable, Iterator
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
    LargeBinary,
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
from sqlalchemy.pool import NullPool

from semplan.errors import SemplanError
from semplan.limits import OUTPUT_CHARS
from semplan.plan.tasks import TaskNode
from semplan.traces import packing
from semplan.traces.statement import single_statement

DEFAULT_URL = "sqlite:///semplan-runs.sqlite"
QUERY_SECONDS = 30.0   # the default statement time limit of a read-only query
QUERY_BYTES = 10_000_000   # the default bound on the text and bytes of a query's rows
# a run's long texts, which summaries and statistics do not read
LONG_COLUMNS = ("program", "tray_poses", "failure_args", "error")


class StoreError(SemplanError):
    """A trace store that cannot be opened or used as asked (bad URL, not a store, a name taken)."""

    def describe(self) -> str:
        return str(self)


RESERVED_NAMES = ("latest",)   # a reference that means something else: the newest exploration
MAX_NAME = 200                 # the explorations.name column's width; longer references are refused


def check_name(name: str) -> None:
    """A ``StoreError`` for a name an exploration cannot have: empty or blank, reserved (``latest``),
    longer than ``MAX_NAME`` or holding control characters (they would reach a terminal raw)."""
    if not name.strip():
        raise StoreError(f"--name {name!r}: an exploration's name cannot be empty or blank")
    if name.strip().lower() in RESERVED_NAMES:
        raise StoreError(f"--name {name}: reserved ({name.strip().lower()} means the newest exploration); "
                         f"choose another name")
    if len(name) > MAX_NAME:
        raise StoreError(f"--name: {len(name)} characters; an exploration's name is at most {MAX_NAME}")
    bad = next((c for c in name if not c.isprintable()), None)
    if bad is not None:
        raise StoreError(f"--name {name!r}: holds the control character U+{ord(bad):04X}; names are printable text")


def check_reference(ref: str) -> None:
    """A ``StoreError`` for a reference (id, id prefix, name, ``latest``) no exploration can have."""
    if len(ref) > MAX_NAME:
        raise StoreError(f"exploration {ref[:40]!r}...: a reference of {len(ref)} characters; an id, id prefix "
                         f"or name is at most {MAX_NAME}")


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
    Column("keep_trees", String(40)),   # whose task trees are kept: all | failed | sample:N (empty: all)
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
    # what the instruction itself asked (NULL: the source has no goal of its own, or an older store)
    Column("request_met", Boolean), Column("request_satisfied", Integer), Column("request_total", Integer),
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

trees = Table(   # one packed task tree per run (see traces.packing); the view tasks shows its rows
    "trees", metadata,
    Column("run_id", Integer, ForeignKey("runs.id", ondelete="CASCADE"), primary_key=True, autoincrement=False),
    Column("format", Integer, nullable=False),       # packing.TEXTS (packing.ZLIB: older), packing.JSON_ROWS
    Column("dict", Integer),                         # the tree_dicts row it was compressed against
    Column("nodes", Integer),
    Column("data", LargeBinary),                     # none when the exploration did not keep this tree
    Column("handled", Text),                         # failures handlers took, by type: {"type": count}
    Column("handlers", Text),                        # its handler nodes by name: {"name": count} (empty: older)
)

tree_dicts = Table(   # what an exploration's trees are compressed against: its first packed tree
    "tree_dicts", metadata,
    Column("id", Integer, primary_key=True, autoincrement=True),
    Column("exploration", String(64), index=True),
    Column("data", LargeBinary, nullable=False),
)

events = Table(
    "events", metadata,
    Column("run_id", Integer, ForeignKey("runs.id", ondelete="CASCADE"), index=True),
    Column("seq", Integer), Column("kind", String(40)), Column("object", String(200)), Column("detail", Text),
)


class TraceStore:
    """One database of runs (``readonly``: for questions, never written)."""

    def __init__(self, url: str = DEFAULT_URL, *, readonly: bool = False, wait: float = 60.0,
                 packed: bool | None = None) -> None:
        """``wait``: how long a read-only store waits for another process's lock (SQLite).
        ``packed``: how a new store keeps task trees (default: packed where the database can show
        them as the ``tasks`` view, SQLite and PostgreSQL; ``False``: as rows, as older stores do)."""
        self.url = url
        self.readonly = readonly
        self._tidy = _wal_files_to_tidy(url) if readonly else None
        self._dicts: dict[str, tuple[int, bytes]] = {}   # exploration -> its tree dictionary (writing)
        try:
            self.engine: Engine = readonly_engine(url, wait) if readonly else writable_engine(url)
            if readonly:
                names = set(inspect(self.engine).get_table_names())
                if "runs" not in names:
                    raise StoreError(f"{url}: not a semplan trace store (it has no runs table)")
                self.packed = "tasks" not in names and "trees" in names
            else:
                self.packed = _create_schema(self.engine, packed)
            found = inspect(self.engine)
            self._have = {t: {c["name"] for c in found.get_columns(t)} for t in ("explorations", "runs", "trees")
                          if found.has_table(t)}
        except SQLAlchemyError as e:
            raise StoreError(f"{url}: cannot open the trace store: {_first_line(e)}") from None

    def _select(self, table: Table) -> Any:
        """A SELECT of ``table``'s columns this store has (one opened read-only may be older)."""
        have = self._have.get(table.name)
        return select(*[c for c in table.columns if have is None or c.name in have])

    # -- explorations ------------------------------------------------------------------------------
    def create_exploration(self, spec: str, source: str, scene: str, params: dict, vary: str, seed: int,
                           runs: int, name: str | None = None, keep_trees: str = "all") -> str:
        """Register a new exploration and return its id; a ``name`` already taken is a ``StoreError``.
        ``keep_trees`` records whose task trees it keeps (``all``, ``failed``, ``sample:N``)."""
        key = uuid.uuid4().hex[:12]
        if name is not None:
            check_name(name)
        try:
            with self.engine.begin() as conn:
                if name is not None:
                    taken = conn.execute(select(explorations.c.key).where(explorations.c.name == name)).first()
                    if taken is not None:
                        raise name_taken(name, taken[0])
                conn.execute(explorations.insert().values(
                    key=key, name=name, spec=spec, source=source, scene=scene,
                    params=json.dumps(params, sort_keys=True), vary=vary, seed=seed, runs=runs,
                    created=datetime.now(UTC), keep_trees=keep_trees))
        except IntegrityError:
            raise StoreError(f"an exploration named {name!r} was just created by another process") from None
        return key

    def delete_exploration(self, key: str) -> None:
        """Remove one exploration with its runs, tasks and events (``--overwrite`` and ``semplan store rm``
        ask for this; nothing else deletes)."""
        with self.engine.begin() as conn:
            ids = select(runs.c.id).where(runs.c.exploration == key)
            if self.packed:
                conn.execute(delete(trees).where(trees.c.run_id.in_(ids)))
                conn.execute(delete(tree_dicts).where(tree_dicts.c.exploration == key))
            else:
                conn.execute(delete(tasks).where(tasks.c.run_id.in_(ids)))
            conn.execute(delete(events).where(events.c.run_id.in_(ids)))
            conn.execute(delete(runs).where(runs.c.exploration == key))
            conn.execute(delete(explorations).where(explorations.c.key == key))

    def vacuum(self) -> int:
        """Give the space of deleted rows back to the file system (SQLite's VACUUM, PostgreSQL's VACUUM);
        the bytes the SQLite file shrank by (0 elsewhere)."""
        size = self._file_size()
        with self.engine.connect().execution_options(isolation_level="AUTOCOMMIT") as conn:
            conn.exec_driver_sql("VACUUM")
        return max(0, size - self._file_size())

    def _file_size(self) -> int:
        database = self.engine.url.database if self.engine.dialect.name == "sqlite" else None
        try:
            return os.path.getsize(database) if database and database != ":memory:" else 0
        except OSError:
            return 0

    def set_runs(self, key: str, runs_per_value: int) -> None:
        """Record that exploration ``key`` now asks for ``runs_per_value`` seeds (a resume may extend it)."""
        with self.engine.begin() as conn:
            conn.execute(explorations.update().where(explorations.c.key == key).values(runs=runs_per_value))

    def save(self, record: dict[str, Any]) -> int:
        """Commit one run record (as ``Worker.run`` makes it) with its task tree (``tree``, packed, or
        ``tasks``, rows) and events."""
        row = {k: v for k, v in record.items() if k not in ("tasks", "events", "tree", "keep_tree")}
        row["finished"] = datetime.now(UTC)
        tree, task_list = record.get("tree"), record.get("tasks")
        if not record.get("keep_tree", True):   # only its summary is kept (packed stores), or nothing
            task_list = None
            if not self.packed:
                tree = None
        try:
            return self._save(row, tree, task_list, record.get("events"), record.get("keep_tree", True))
        except BaseException:
            self._dicts.pop(str(row.get("exploration")), None)   # a dictionary made in the lost transaction
            raise

    def _save(self, row: dict[str, Any], tree: dict[str, Any] | None, task_list: list[dict[str, Any]] | None,
              event_list: list[dict[str, Any]] | None, keep: bool) -> int:
        with self.engine.begin() as conn:
            inserted = conn.execute(runs.insert(), row).inserted_primary_key
            assert inserted is not None   # runs has an integer primary key
            run_id = inserted[0]
            if self.packed:
                packed = tree if tree is not None else packing.pack_rows(task_list) if task_list else None
                if packed is not None and packing.node_count(packed):
                    conn.execute(trees.insert(), self._tree_row(conn, str(row.get("exploration")), run_id, packed,
                                                                keep))
            else:
                task_list = packing.rows(tree) if tree is not None else task_list
                if task_list:
                    _insert_rows(conn, tasks, run_id, task_list)
            if event_list:
                _insert_rows(conn, events, run_id, event_list)
        return int(run_id)

    def _tree_row(self, conn: Connection, exploration: str, run_id: int, packed: dict[str, Any],
                  keep: bool = True) -> dict[str, Any]:
        """The ``trees`` row of one packed tree: on SQLite compressed against the exploration's
        dictionary (made of this tree if it has none yet); elsewhere the rows as JSON. A tree not
        kept leaves its size and what its handlers took."""
        summary = {"run_id": run_id, "nodes": packing.node_count(packed),
                   "handled": json.dumps(packing.handled(packed), sort_keys=True),
                   "handlers": json.dumps(packing.handlers(packed), sort_keys=True, separators=(",", ":"))}
        if not keep:
            return {**summary, "format": packing.ZLIB, "dict": None, "data": None}
        if conn.dialect.name != "sqlite":
            return {**summary, "format": packing.JSON_ROWS, "dict": None, "data": packing.json_rows(packed)}
        if exploration not in self._dicts:
            found = conn.execute(select(tree_dicts.c.id, tree_dicts.c.data)
                                 .where(tree_dicts.c.exploration == exploration)
                                 .order_by(tree_dicts.c.id).limit(1)).first()
            if found is not None:
                self._dicts[exploration] = (int(found[0]), bytes(found[1]))
            else:
                zdict = packing.document(packed, packing.TEXTS)
                made = conn.execute(tree_dicts.insert().values(exploration=exploration, data=zdict))
                assert made.inserted_primary_key is not None
                self._dicts[exploration] = (int(made.inserted_primary_key[0]), zdict)
        zid, zdict = self._dicts[exploration]
        return {**summary, "format": packing.TEXTS, "dict": zid, "data": packing.compress(packed, zdict, packing.TEXTS)}

    def done(self, key: str) -> set[tuple[str, str, int]]:
        """(param, value, seed) of the runs stored for exploration ``key``."""
        with self.engine.connect() as conn:
            rows = conn.execute(select(runs.c.param, runs.c.value, runs.c.seed).where(runs.c.exploration == key))
            return {(p, v, s) for p, v, s in rows}

    def asked_sql(self) -> str:
        """The SQL for "the run did what was asked": the instruction's own goal where the run has one,
        else the scene's goal (an older store, without the column: the scene's goal)."""
        if "request_met" in self._have.get("runs", set()):
            return "COALESCE(request_met, goal_reached)"
        return "goal_reached"

    def handler_nodes_sql(self, key: str) -> str:
        """SQL for the handler nodes of the kept trees, as (run_id, name, n): ``n`` nodes of that name in
        the run. From each tree's summary (``trees.handlers``) when every kept tree of exploration
        ``key`` has one, which reads no tree; else from the ``tasks`` rows (one each)."""
        from_rows = "SELECT run_id, name, 1 AS n FROM tasks WHERE kind = 'handler'"
        if not self.packed or "handlers" not in self._have.get("trees", set()):
            return from_rows
        with self.engine.connect() as conn:
            older = conn.execute(select(trees.c.run_id).where(
                trees.c.run_id.in_(select(runs.c.id).where(runs.c.exploration == key)),
                trees.c.data.is_not(None), trees.c.handlers.is_(None)).limit(1)).first()
        if older is not None or self.engine.dialect.name not in HANDLER_NODES:
            return from_rows
        return HANDLER_NODES[self.engine.dialect.name]

    def rows(self, key: str) -> list[dict[str, Any]]:
        missing = dict.fromkeys(runs.columns.keys())   # columns an older store lacks read as unknown
        with self.engine.connect() as conn:
            result = conn.execute(self._select(runs).where(runs.c.exploration == key).order_by(runs.c.param, runs.c.value,
                                                                                       runs.c.seed))
            return [{**missing, **r._mapping} for r in result]

    def iter_rows(self, key: str, batch: int = 1000) -> Iterator[dict[str, Any]]:
        """The rows of ``rows``, read ``batch`` at a time."""
        query = self._select(runs).where(runs.c.exploration == key).order_by(runs.c.param, runs.c.value, runs.c.seed)
        with self.engine.connect() as conn:
            for r in conn.execute(query.execution_options(yield_per=batch)):
                yield dict(r._mapping)

    def summary_rows(self, key: str) -> list[dict[str, Any]]:
        """Every run of exploration ``key`` without its long texts (``LONG_COLUMNS``: program, poses,
        messages), in the order of ``rows``: what statistics read."""
        return list(self.iter_summary_rows(key))

    def iter_summary_rows(self, key: str, batch: int = 5000) -> Iterator[dict[str, Any]]:
        """The rows of ``summary_rows``, read ``batch`` at a time."""
        have = self._have.get("runs")
        chosen = [c for c in runs.columns if c.name not in LONG_COLUMNS and (have is None or c.name in have)]
        query = select(*chosen).where(runs.c.exploration == key).order_by(runs.c.param, runs.c.value, runs.c.seed)
        with self.engine.connect() as conn:
            for r in conn.execute(query.execution_options(yield_per=batch)):
                yield dict(r._mapping)

    def handled_counts(self, key: str) -> dict[str, int]:
        """How many failures handlers took in exploration ``key``'s runs, by type: summed from each
        run's tree summary (packed stores), or counted over the handler rows of ``tasks``."""
        ids = select(runs.c.id).where(runs.c.exploration == key)
        out: dict[str, int] = {}
        if self.packed and "handled" not in self._have.get("trees", set()):   # an early packed store
            for _, task_list in self.iter_tasks(key):
                for t in task_list:
                    if t["kind"] == "handler":
                        first = (json.loads(t["arg_values"] or "[null]") or [None])[0]
                        out[str(first)] = out.get(str(first), 0) + 1
            return out
        with self.engine.connect() as conn:
            if self.packed:
                for (found,) in conn.execute(select(trees.c.handled).where(trees.c.run_id.in_(ids))
                                             .execution_options(yield_per=5000)):
                    for kind, count in json.loads(found or "{}").items():
                        out[kind] = out.get(kind, 0) + int(count)
            else:
                for (values,) in conn.execute(select(tasks.c.arg_values)
                                              .where(tasks.c.run_id.in_(ids), tasks.c.kind == "handler")
                                              .execution_options(yield_per=5000)):
                    first = (json.loads(values or "[null]") or [None])[0]
                    out[str(first)] = out.get(str(first), 0) + 1
        return out

    def iter_events(self, key: str, batch: int = 5000) -> Iterator[dict[str, Any]]:
        """An exploration's events in run and sequence order, read ``batch`` at a time."""
        ids = select(runs.c.id).where(runs.c.exploration == key)
        query = select(events).where(events.c.run_id.in_(ids)).order_by(events.c.run_id, events.c.seq)
        with self.engine.connect() as conn:
            for r in conn.execute(query.execution_options(yield_per=batch)):
                yield dict(r._mapping)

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
            found = conn.execute(self._select(runs).where(runs.c.id == run_id)).first()
            return {**dict.fromkeys(runs.columns.keys()), **found._mapping} if found is not None else None

    def exploration_row(self, ref: str) -> dict[str, Any] | None:
        """The exploration named ``ref`` exactly, or whose id is ``ref`` or starts with it (``latest``: the
        newest); ``None`` if none or several match. ``%`` and ``_`` are themselves, never wildcards."""
        check_reference(ref)
        with self.engine.connect() as conn:
            if ref == "latest":
                query = self._select(explorations).order_by(explorations.c.created.desc()).limit(1)
            else:
                named = conn.execute(self._select(explorations).where(explorations.c.name == ref)).first()
                if named is not None:
                    return dict(named._mapping)
                if not ref or not all(c in "0123456789abcdef" for c in ref):
                    return None   # ids are lowercase hexadecimal
                query = self._select(explorations).where(explorations.c.key.startswith(ref, autoescape=True)).limit(2)
            found = [dict(r._mapping) for r in conn.execute(query)]
            return found[0] if len(found) == 1 else None

    def explorations(self) -> list[dict[str, Any]]:
        """Every exploration, newest first."""
        with self.engine.connect() as conn:
            return [dict(r._mapping) for r in conn.execute(self._select(explorations)
                                                           .order_by(explorations.c.created.desc()))]

    def exploration_tasks(self, key: str) -> dict[int, list[dict[str, Any]]]:
        """Every task row of an exploration's runs, by run id (``iter_tasks`` streams them)."""
        return dict(self.iter_tasks(key))

    def iter_tasks(self, key: str, run_ids: Iterable[int] | None = None,
                   batch: int = 200) -> Iterator[tuple[int, list[dict[str, Any]]]]:
        """(run id, its task rows in node order) for each run of exploration ``key`` that has a tree
        (only ``run_ids`` when given), in run id order, read ``batch`` runs at a time."""
        ids: Any = select(runs.c.id).where(runs.c.exploration == key)
        if run_ids is not None:
            ids = sorted(set(run_ids))
        if not self.packed:
            yield from self._iter_task_rows(ids, batch)
            return
        zdicts: dict[int, bytes] = {}
        query = (select(trees.c.run_id, trees.c.format, trees.c.dict, trees.c.data)
                 .where(trees.c.run_id.in_(ids), trees.c.data.is_not(None)).order_by(trees.c.run_id))
        with self.engine.connect() as conn:
            result = conn.execute(query.execution_options(yield_per=batch))
            for run_id, fmt, zid, data in result:
                if zid is not None and zid not in zdicts:
                    zdicts[zid] = self._tree_dict(zid)
                values = packing.unpack(data, fmt, zdicts.get(zid) if zid is not None else None)
                found = [{"run_id": run_id, **dict(zip(packing.COLUMNS, v, strict=True))} for v in values]
                yield run_id, sorted(found, key=operator.itemgetter("node"))

    def iter_documents(self, key: str, batch: int = 200) -> Iterator[tuple[int, dict[str, Any]]]:
        """(run id, its packed tree as ``packing.pack_tree`` made it) for each run of exploration
        ``key`` whose tree is kept, in run id order (a packed store's; the columnar export reads them)."""
        assert self.packed, "only a packed store holds packed trees"
        ids = select(runs.c.id).where(runs.c.exploration == key)
        zdicts: dict[int, bytes] = {}
        query = (select(trees.c.run_id, trees.c.format, trees.c.dict, trees.c.data)
                 .where(trees.c.run_id.in_(ids), trees.c.data.is_not(None)).order_by(trees.c.run_id))
        with self.engine.connect() as conn:
            for run_id, fmt, zid, data in conn.execute(query.execution_options(yield_per=batch)):
                if zid is not None and zid not in zdicts:
                    zdicts[zid] = self._tree_dict(zid)
                yield run_id, packing.unpack_document(data, fmt, zdicts.get(zid) if zid is not None else None)

    def _tree_dict(self, zid: int) -> bytes:
        with self.engine.connect() as conn:
            found = conn.execute(select(tree_dicts.c.data).where(tree_dicts.c.id == zid)).scalar()
        if found is None:
            raise StoreError(f"{self.url}: the dictionary {zid} of stored task trees is missing")
        return bytes(found)

    def _iter_task_rows(self, ids: Any, batch: int) -> Iterator[tuple[int, list[dict[str, Any]]]]:
        """``iter_tasks`` of a store that keeps its trees as rows."""
        query = select(tasks).where(tasks.c.run_id.in_(ids)).order_by(tasks.c.run_id, tasks.c.node)
        with self.engine.connect() as conn:
            result = conn.execute(query.execution_options(yield_per=batch * 100))
            current: int | None = None
            group: list[dict[str, Any]] = []
            for r in result:
                row = dict(r._mapping)
                if row["run_id"] != current:
                    if group:
                        yield current, group   # type: ignore[misc]  # current is set with group
                    current, group = row["run_id"], []
                group.append(row)
            if group:
                yield current, group   # type: ignore[misc]  # as above

    def exploration_events(self, key: str, kind: str | None = None,
                           run_ids: Iterable[int] | None = None) -> dict[int, list[dict[str, Any]]]:
        """An exploration's events (of one kind: ``path``, ``go-around``, ...; of ``run_ids`` only
        when given), by run id."""
        ids: Any = select(runs.c.id).where(runs.c.exploration == key) if run_ids is None else sorted(set(run_ids))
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
        """One run's task rows in node order (none when its tree was not kept)."""
        if not self.packed:
            with self.engine.connect() as conn:
                result = conn.execute(select(tasks).where(tasks.c.run_id == run_id).order_by(tasks.c.node))
                return [dict(r._mapping) for r in result]
        for _, found in self.iter_tasks("", run_ids=[run_id]):
            return found
        return []

    def query(self, sql: str, limit: int | None = None, params: dict[str, Any] | None = None,
              seconds: float = QUERY_SECONDS, max_bytes: int = QUERY_BYTES) -> tuple[list[str], list[tuple]]:
        """Run one statement (a second one is a ``StatementError`` at its place; on a read-only store it
        runs in a read-only transaction it cannot end or alter); the column names and at most ``limit``
        rows. Past ``seconds`` (running, waiting for a lock, or while its rows are drawn), or once its
        rows hold more than ``max_bytes``, it is stopped with a ``StoreError``."""
        sql = single_statement(sql, self.engine.dialect.name)
        deadline = time.monotonic() + seconds
        ms = str(max(1, int(seconds * 1000)))
        with self.engine.connect() as conn:
            dialect = conn.dialect.name
            raw: Any = conn.connection.dbapi_connection
            if dialect == "postgresql":   # read-only transactions: see readonly_engine
                # SET LOCAL takes no bound parameter; set_config(..., true) is the same, bound
                conn.execute(text("SELECT set_config('statement_timeout', :ms, true), "
                                  "set_config('lock_timeout', :ms, true)"), {"ms": ms})
            elif dialect == "sqlite":
                raw.set_progress_handler(lambda: 1 if time.monotonic() > deadline else 0, 20000)
                raw.setlimit(sqlite3.SQLITE_LIMIT_LENGTH, max(1000, min(max_bytes, 1_000_000_000)))
                raw.execute(f"PRAGMA busy_timeout = {int(ms)}")
            # a statement can lower its own session's timeouts for the statements that draw its rows (set_config
            # in a row): the client cancels it at the deadline whatever the session says
            watchdog = threading.Timer(seconds, raw.cancel) if dialect == "postgresql" else None
            if watchdog is not None:
                watchdog.daemon = True
                watchdog.start()
            try:
                # a server-side cursor on PostgreSQL: DECLARE takes one SELECT, sent by the extended
                # protocol (one statement), and the rows come in batches
                result = conn.execution_options(stream_results=True, max_row_buffer=200).execute(
                    text(sql), params or {})
                columns = list(result.keys())
                rows = _draw(result, limit, deadline, seconds, max_bytes)
                if self.readonly and dialect == "postgresql":
                    _check_read_only(conn)
            except SQLAlchemyError as e:
                message = str(e)
                stopped = ("due to statement timeout", "due to lock timeout", "due to user request", "interrupted")
                if time.monotonic() > deadline or any(m in message for m in stopped):
                    raise StoreError(f"the query ran past its time limit of {seconds:g} s "
                                     f"(--timeout raises it)") from None
                if "string or blob too big" in message:
                    raise _too_big(max_bytes) from None
                raise
            finally:
                if watchdog is not None:
                    watchdog.cancel()
                if dialect == "sqlite":
                    raw.set_progress_handler(None, 0)
                conn.rollback()
            return columns, rows

    def close(self) -> None:
        self.engine.dispose()
        if self._tidy is not None and any(Path(f"{self._tidy}{s}").exists() for s in ("-wal", "-shm")):
            # a read-only connection to a WAL store leaves -wal and -shm behind (it may not checkpoint):
            # closing one ordinary connection lets SQLite remove them, if no one else has the store open
            try:
                tidy = sqlite3.connect(self._tidy, timeout=1)
                try:
                    tidy.execute("SELECT COUNT(*) FROM sqlite_master").fetchall()
                finally:
                    tidy.close()
            except sqlite3.Error:
                pass


def _wal_files_to_tidy(url: str) -> str | None:
    """A SQLite store's path when it is in WAL mode and no -wal or -shm file is there yet (nobody has it
    open): the files this process's read-only connection makes are then its own to have removed."""
    try:
        parsed = make_url(url)
    except ArgumentError:
        return None
    database = parsed.database if parsed.get_backend_name() == "sqlite" else None
    if not database or database == ":memory:" or database.startswith("file:"):
        return None
    path = Path(database).expanduser()
    try:
        with path.open("rb") as handle:
            header = handle.read(20)
    except OSError:
        return None
    wal_mode = len(header) == 20 and header[:16] == b"SQLite format 3\x00" and header[18] == 2
    if not wal_mode or any(Path(f"{path}{s}").exists() for s in ("-wal", "-shm")):
        return None
    return str(path) if os.access(path, os.W_OK) and os.access(path.parent, os.W_OK) else None


def _draw(result: Any, limit: int | None, deadline: float, seconds: float, max_bytes: int) -> list[tuple]:
    """The result's rows, at most ``limit``, counted against ``max_bytes`` and the deadline as they come."""
    rows: list[tuple] = []
    size = 0
    while limit is None or len(rows) < limit:
        batch = result.fetchmany(200 if limit is None else min(200, limit - len(rows)))
        if not batch:
            break
        for r in batch:
            size += sum(len(v) if isinstance(v, str | bytes) else 8 for v in r)
            if size > max_bytes:
                raise _too_big(max_bytes)
            rows.append(tuple(r))
        if time.monotonic() > deadline:
            raise StoreError(f"the query ran past its time limit of {seconds:g} s while its rows were read "
                             f"(--timeout raises it)")
    return rows


def _too_big(max_bytes: int) -> StoreError:
    return StoreError(f"the query's rows hold more than {max_bytes} bytes (--max-bytes raises it; "
                      f"semplan export writes whole explorations)")


def _check_read_only(conn: Connection) -> None:
    """The session is still read-only after the statement (it cannot be: this is the check)."""
    found = conn.exec_driver_sql("SELECT current_setting('transaction_read_only'), "
                                 "current_setting('default_transaction_read_only')").first()
    if found is None or tuple(found) != ("on", "on"):
        raise StoreError("the query left the read-only transaction: its rows are not shown")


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
            engine = create_engine(url, connect_args={"timeout": 60})
            event.listen(engine, "connect", _add_functions)
            return engine
        return create_engine(url)
    except (ArgumentError, ValueError) as e:
        raise StoreError(f"{url}: not a database URL the store understands: {_first_line(e)}") from None
    except ImportError as e:
        raise StoreError(f"{url}: no driver for this database: {_first_line(e)}") from None


def readonly_engine(url: str, wait: float = 60.0) -> Engine:
    """An engine that cannot write: SQLite opened with ``mode=ro`` (a missing file is an error, not a
    new store); other databases through read-only transactions (see ``TraceStore.query``)."""
    try:
        parsed = make_url(url)
    except ArgumentError as e:
        raise StoreError(f"{url}: not a database URL the store understands: {_first_line(e)}") from None
    if parsed.get_backend_name() != "sqlite":
        try:
            engine = create_engine(url, poolclass=NullPool)   # a session is never reused by another query
        except ImportError as e:
            raise StoreError(f"{url}: no driver for this database: {_first_line(e)}") from None

        @event.listens_for(engine, "connect")
        def _read_only_session(dbapi_connection: Any, record: Any) -> None:
            if engine.dialect.name == "postgresql":   # every transaction of the session read-only
                with dbapi_connection.cursor() as cursor:
                    cursor.execute("SET SESSION CHARACTERISTICS AS TRANSACTION READ ONLY")
                    cursor.execute(f"SET statement_timeout = {int(QUERY_SECONDS * 1000)}")
                    cursor.execute(f"SET lock_timeout = {int(QUERY_SECONDS * 1000)}")
                    cursor.execute("SET idle_in_transaction_session_timeout = 60000")
                dbapi_connection.commit()

        @event.listens_for(engine, "begin")
        def _read_only(conn: Any) -> None:
            if conn.dialect.name == "postgresql":   # on the driver's cursor: a streaming connection's own
                with conn.connection.dbapi_connection.cursor() as cursor:   # would DECLARE it
                    cursor.execute("SET TRANSACTION READ ONLY")
        return engine
    database = parsed.database
    if not database or database == ":memory:":
        raise StoreError(f"{url}: an in-memory database holds no runs")
    path = Path(database).expanduser()
    if not path.is_file():
        raise StoreError(f"{url}: no such database (run semplan explore first)")
    uri = f"{path.resolve().as_uri()}?mode=ro"

    def connect() -> sqlite3.Connection:
        return sqlite3.connect(uri, uri=True, timeout=wait, check_same_thread=False)
    engine = create_engine("sqlite://", creator=connect)
    event.listen(engine, "connect", _add_functions)
    return engine


def _first_line(e: BaseException) -> str:
    text_ = str(getattr(e, "orig", None) or e)
    return text_.splitlines()[0] if text_ else type(e).__name__


def _create_schema(engine: Engine, packed: bool | None = None, attempts: int = 5) -> bool:
    """Create the tables (and the ``tasks`` view) a new store lacks; whether its trees are packed.
    Two processes may open one new store at once: the one that loses the race sees "already exists"
    and looks again."""
    for attempt in range(attempts):
        try:
            names = set(inspect(engine).get_table_names())
            if "tasks" in names or engine.dialect.name not in VIEWS:   # an older store, or no view here
                packed = False
            elif packed is None:
                packed = "runs" not in names or "trees" in names
            kept = [t for t in metadata.sorted_tables if t is not tasks] if packed else \
                [t for t in metadata.sorted_tables if t not in (trees, tree_dicts)]
            metadata.create_all(engine, tables=kept)
            _add_missing_columns(engine, kept)
            if packed:
                with engine.begin() as conn:
                    conn.execute(text(VIEWS[engine.dialect.name]))
            return bool(packed)
        except SQLAlchemyError as e:
            racing = "already exists" in str(e) or "duplicate key" in str(e) or "duplicate column" in str(e)
            if not racing or attempt == attempts - 1:
                raise
            time.sleep(0.05 * (attempt + 1))
    raise AssertionError("unreachable")   # the last attempt returns or raises


def _add_missing_columns(engine: Engine, tables: list[Table]) -> None:
    """A store written by an older semplan gets the columns added since (they stay empty for old runs)."""
    found = inspect(engine)
    for table in tables:
        have = {c["name"] for c in found.get_columns(table.name)}
        for column in table.columns:
            if column.name not in have:
                kind = column.type.compile(engine.dialect)
                with engine.begin() as conn:
                    conn.execute(text(f'ALTER TABLE {table.name} ADD COLUMN "{column.name}" {kind}'))


def _view_columns(extract: Any) -> str:
    return ", ".join(f'{extract(i, c)} AS "{c}"' for i, c in enumerate(packing.COLUMNS))


def _sqlite_value(i: int, column: str) -> str:
    return f"json_extract(j.value, '$[{i}]')"


def _postgres_value(i: int, column: str) -> str:
    return f"(j.r->>{i})::integer" if column in INTEGER_COLUMNS else f"j.r->>{i}"


INTEGER_COLUMNS = ("node", "parent", "start", "end", "steps")

# the tasks view: every node of every kept tree as the row the tasks table held
VIEWS = {
    "sqlite": (f"CREATE VIEW IF NOT EXISTS tasks AS SELECT t.run_id AS run_id, {_view_columns(_sqlite_value)} "
               f"FROM trees AS t JOIN json_each(semplan_tree(t.data, t.format, "
               f"(SELECT d.data FROM tree_dicts AS d WHERE d.id = t.dict))) AS j"),
    "postgresql": (f"CREATE OR REPLACE VIEW tasks AS SELECT t.run_id AS run_id, {_view_columns(_postgres_value)} "
                   f"FROM trees AS t CROSS JOIN LATERAL json_array_elements(convert_from(t.data, 'UTF8')::json) "
                   f"AS j(r) WHERE t.format = {packing.JSON_ROWS}"),
}


# the handler nodes of every kept tree, from the trees' summaries (see TraceStore.handler_nodes_sql)
HANDLER_NODES = {
    "sqlite": "SELECT t.run_id AS run_id, j.key AS name, j.value AS n FROM trees AS t, json_each(t.handlers) AS j "
              "WHERE t.data IS NOT NULL",
    "postgresql": "SELECT t.run_id AS run_id, j.key AS name, j.value::integer AS n FROM trees AS t "
                  "CROSS JOIN LATERAL json_each_text(t.handlers::json) AS j(key, value) WHERE t.data IS NOT NULL",
}


def _tree_json(data: bytes | None, fmt: int | None, zdict: bytes | None) -> str:
    """``semplan_tree(data, format, dictionary)`` in SQLite: a stored tree's rows as a JSON array."""
    if data is None or fmt is None:
        return "[]"
    return json.dumps(packing.unpack(data, fmt, zdict), separators=(",", ":"))


def _add_functions(dbapi_connection: Any, record: Any) -> None:
    """Every SQLite connection of a store can read the ``tasks`` view."""
    dbapi_connection.create_function("semplan_tree", 3, _tree_json, deterministic=True)


def task_rows(root: TaskNode, limit: int = OUTPUT_CHARS) -> list[dict]:
    """One row per node of a task tree, as the ``tasks`` view shows them (``tree_from_rows`` makes
    its JSON form of them again); more than ``limit`` of printed arguments is ``Exhausted`` (see
    ``packing.pack_tree``)."""
    return packing.rows(packing.pack_tree(root, limit))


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
