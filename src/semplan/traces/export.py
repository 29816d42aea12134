"""Exporting an exploration: every row of its runs (or tasks, or events) with typed columns, as CSV,
JSON lines or Parquet, for analysis outside semplan.

Rows are read and written in batches, so memory stays flat however many there are: CSV and JSON
lines are streamed; Parquet is written a record batch at a time, each column of the type a
whole-table conversion would give it (see ``_write_parquet``). A file is written beside its
target and renamed onto it when complete (``semplan.outputs``), so a failed export leaves the
target as it was."""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Callable, Iterable, Iterator
from datetime import datetime
from itertools import islice
from pathlib import Path
from typing import IO, Any, TextIO

from sqlalchemy import func, select

from semplan.errors import SemplanError
from semplan.outputs import open_output, replacing
from semplan.traces.columnar import Values, task_batches
from semplan.traces.store import TraceStore, events, runs, tasks, trees

FORMATS = ("csv", "jsonl", "parquet")
TABLES = ("runs", "tasks", "events")
BATCH = 20_000   # rows per Parquet record batch
Progress = Callable[[int], None]   # called with the number of rows written so far

# columns stored as JSON text that are exported as the data they hold
JSON_COLUMNS = {
    "runs": ("params", "failure_args", "tray_loads", "tray_poses"),
    "tasks": ("args", "arg_values", "failure_args"),
    "events": (),
}


class ExportError(SemplanError, ValueError):
    """An export that cannot be made (an unknown exploration, format or table)."""


def exploration_records(store: TraceStore, key: str, table: str = "runs") -> list[dict[str, Any]]:
    """Every row of ``table`` for exploration ``key``, JSON columns decoded, dates as ISO text
    (``iter_records`` streams them)."""
    return list(iter_records(store, key, table))


def iter_records(store: TraceStore, key: str, table: str = "runs") -> Iterator[dict[str, Any]]:
    """The rows of ``exploration_records``, read from the store in batches."""
    if table not in TABLES:
        raise ExportError(f"unknown table {table!r}: expected one of {', '.join(TABLES)}")
    json_columns = JSON_COLUMNS[table]
    if table == "runs":
        rows: Iterable[dict[str, Any]] = store.iter_rows(key)
    elif table == "tasks":
        rows = (row for _, task_list in store.iter_tasks(key) for row in task_list)
    else:
        rows = store.iter_events(key)
    decoded: dict[str, Any] = {}   # a text many rows repeat (a run's arguments) is decoded once
    for row in rows:
        if len(decoded) > 20_000:
            decoded.clear()
        yield _typed(row, json_columns, decoded)


def export_table(store: TraceStore, key: str, table: str, fmt: str, target: Path | TextIO,
                 progress: Progress | None = None) -> int:
    """Write exploration ``key``'s ``table`` as ``fmt`` (see ``write_export``); the number of rows. The
    tasks of a packed SQLite store are written from columns made straight from the packed trees
    (``traces.columnar``), with the same contents as row by row."""
    if fmt not in FORMATS:
        raise ExportError(f"unknown format {fmt!r}: expected one of {', '.join(FORMATS)}")
    if table != "tasks" or not store.packed or store.engine.dialect.name != "sqlite":
        # (PostgreSQL's trees are rows of JSON: packing them again costs more than it saves)
        return write_export(lambda: iter_records(store, key, table), fmt, target, progress)
    if fmt == "parquet":
        if not isinstance(target, Path):
            raise ExportError("parquet is written to a file: give -o FILE.parquet")
        with replacing(target) as temporary:   # whole, or not at all
            return _write_parquet(lambda: task_batches(store.iter_documents(key), BATCH), temporary, progress)
    batches = task_batches(store.iter_documents(key), BATCH)
    if isinstance(target, Path):
        with open_output(target, "w", encoding="utf-8", newline="") as handle:   # whole, or not at all
            return write_text_batches(batches, fmt, handle, progress)
    return write_text_batches(batches, fmt, target, progress)


def write_text_batches(batches: Iterable[tuple[list[str], list[Values]]], fmt: str, handle: TextIO | IO[Any],
                       progress: Progress | None = None) -> int:
    """Batches of columns written as ``_write_text`` writes their rows (csv, jsonl): each distinct
    value's cell or JSON made once, the rows joined from them; the number of rows."""
    count = 0
    writer = csv.writer(handle) if fmt == "csv" else None
    for columns, sources in batches:
        if writer is not None:
            if not count:
                writer.writerow(columns)
            writer.writerows(zip(*[v.each(_cell, str) for v in sources], strict=True))
        else:
            keys = [json.dumps(c) + ": " for c in columns]
            fragments = [v.each(_fragment, str) for v in sources]
            handle.write("".join("{" + ", ".join([k + f for k, f in zip(keys, row, strict=True)]) + "}\n"
                                 for row in zip(*fragments, strict=True)))
        count += len(sources[0])
        if progress is not None:
            progress(count)
    if writer is not None and not count:
        writer.writerow([])
    return count


def _fragment(value: Any) -> str:
    """``value`` as ``json.dumps`` writes it."""
    return str(value) if type(value) is int else json.dumps(value)


def count_records(store: TraceStore, key: str, table: str = "runs") -> int:
    """How many rows ``iter_records`` gives (for progress)."""
    ids = select(runs.c.id).where(runs.c.exploration == key)
    if table == "runs":
        query = select(func.count()).select_from(runs).where(runs.c.exploration == key)
    elif table == "events":
        query = select(func.count()).select_from(events).where(events.c.run_id.in_(ids))
    elif store.packed:
        query = select(func.coalesce(func.sum(trees.c.nodes), 0)).where(trees.c.run_id.in_(ids),
                                                                      trees.c.data.is_not(None))
    else:
        query = select(func.count()).select_from(tasks).where(tasks.c.run_id.in_(ids))
    with store.engine.connect() as conn:
        return int(conn.execute(query).scalar() or 0)


def _typed(row: dict[str, Any], json_columns: tuple[str, ...], decoded: dict[str, Any] | None = None) -> dict[str, Any]:
    """``row`` with its JSON columns decoded (through ``decoded``, texts already decoded: the values
    are shared, and only read) and dates as ISO text."""
    out = {}
    for name, value in row.items():
        if name in json_columns and isinstance(value, str):
            if decoded is not None and value in decoded:
                value = decoded[value]
            else:
                try:
                    loaded = json.loads(value)
                except ValueError:
                    loaded = value
                if decoded is not None:
                    decoded[value] = loaded
                value = loaded
        elif isinstance(value, datetime):
            value = value.isoformat()
        out[name] = value
    return out


def write_export(records: Iterable[dict[str, Any]] | Callable[[], Iterable[dict[str, Any]]], fmt: str,
                 target: Path | TextIO, progress: Progress | None = None) -> int:
    """Write ``records`` as ``fmt`` to a path or (csv, jsonl) an open text stream; the number of rows.
    Parquet may read the rows again (see ``_write_parquet``): give a function that returns them anew
    (a list also does)."""
    if fmt not in FORMATS:
        raise ExportError(f"unknown format {fmt!r}: expected one of {', '.join(FORMATS)}")
    if fmt == "parquet":
        if not isinstance(target, Path):
            raise ExportError("parquet is written to a file: give -o FILE.parquet")
        again = records if callable(records) else (lambda: records)
        with replacing(target) as temporary:   # whole, or not at all
            return _write_parquet(lambda: _batches(again(), BATCH), temporary, progress)
    rows = _Counted(records() if callable(records) else records, progress)
    if isinstance(target, Path):
        with open_output(target, "w", encoding="utf-8", newline="") as handle:   # whole, or not at all
            _write_text(rows, fmt, handle)
    else:
        _write_text(rows, fmt, target)
    rows.told()
    return rows.count


class _Counted:
    """Rows passed through, counted, and told to ``progress`` every ``every`` rows."""

    def __init__(self, rows: Iterable[dict[str, Any]], progress: Progress | None, every: int = 1000) -> None:
        self.rows, self.progress, self.every, self.count = rows, progress, every, 0

    def __iter__(self) -> Iterator[dict[str, Any]]:
        for row in self.rows:
            yield row
            self.count += 1
            if self.progress is not None and self.count % self.every == 0:
                self.progress(self.count)

    def told(self) -> None:
        if self.progress is not None and self.count % self.every:
            self.progress(self.count)


def _write_text(records: Iterable[dict[str, Any]], fmt: str, handle: TextIO | IO[Any]) -> None:
    if fmt == "jsonl":
        for record in records:
            handle.write(json.dumps(record, sort_keys=False) + "\n")
        return
    writer = csv.writer(handle)
    columns: list[str] | None = None
    for record in records:
        if columns is None:
            columns = list(record)
            writer.writerow(columns)
        writer.writerow([_cell(record[c]) for c in columns])   # lists and objects as JSON text; numbers as numbers
    if columns is None:
        writer.writerow([])


def _cell(value: Any) -> Any:
    if value is None:
        return ""
    if isinstance(value, list | dict):
        return json.dumps(value)
    return value


def _batches(records: Iterable[dict[str, Any]], size: int) -> Iterator[tuple[list[str], list[Values]]]:
    """Rows as batches of columns (each its list of values), ``size`` rows a batch."""
    it = iter(records)
    while batch := list(islice(it, size)):
        names = list(batch[0])
        yield names, [Values([r[c] for r in batch]) for c in names]


class _Wider(SemplanError):
    """A batch whose values need a wider column type than the batches written before it."""


Batches = Callable[[], Iterable[tuple[list[str], list[Values]]]]   # the batches of columns, read anew


def _write_parquet(batches: Batches, path: Path, progress: Progress | None) -> int:
    """Parquet with lists as list columns; nested objects (task arguments, parameters) and columns of
    mixed shapes as JSON text, each column's type the one a conversion of all its values at once
    gives. The rows are written a record batch at a time, each column typed as the batches so far
    say; a batch that needs a wider type (a column empty so far, numbers that turn fractional, shapes
    that turn mixed) starts the file again with it, so a few early passes may be cut short."""
    import pyarrow as pa  # noqa: PLC0415 - large: loaded only for parquet

    types: dict[str, Any] = {}     # column -> its Arrow type so far (None: JSON text)
    while True:
        try:
            return _parquet_pass(pa, batches(), path, types, progress)
        except _Wider:
            continue


def _parquet_pass(pa: Any, batches: Iterable[tuple[list[str], list[Values]]], path: Path, types: dict[str, Any],
                  progress: Progress | None) -> int:
    import pyarrow.parquet as pq  # noqa: PLC0415 - large: loaded only for parquet

    writer: Any = None
    count = 0
    try:
        for columns, sources in batches:
            arrays = [_column(pa, c, v, types, written=writer is not None) for c, v in zip(columns, sources, strict=True)]
            schema = pa.schema([pa.field(c, a.type) for c, a in zip(columns, arrays, strict=True)])
            if writer is None:
                writer = pq.ParquetWriter(path, schema)
            writer.write_batch(pa.RecordBatch.from_arrays(arrays, schema=schema))
            count += len(sources[0])
            if progress is not None:
                progress(count)
        if writer is None:
            pq.write_table(pa.table({}), path)
        return count
    finally:
        if writer is not None:
            writer.close()


def _column(pa: Any, name: str, values: Values, types: dict[str, Any], written: bool) -> Any:
    """One batch's column as an Arrow array of the column's type so far, widening it (and raising
    ``_Wider`` when batches of the narrower type were already written)."""
    if name in types and types[name] is None:
        return values.json_texts(pa)
    known = types.get(name)
    array = _arrow_array(pa, values)
    found = None if array is None else array.type
    if found is not None and (found == known or (known is not None and pa.types.is_null(found))):
        return array if found == known else values.array(pa, known)
    if found is None:
        wider = None
    elif known is None or pa.types.is_null(known):
        wider = found
    else:
        try:
            wider = pa.unify_schemas([pa.schema([(name, known)]), pa.schema([(name, found)])],
                                     promote_options="permissive").field(name).type
        except (pa.ArrowInvalid, pa.ArrowTypeError):
            wider = None
    if (wider is None and known is not None and pa.types.is_floating(known)
            and all(v is None or isinstance(v, bool | int | float) for v in values.distinct())):
        try:   # a column of floats takes later booleans, as converting it whole does
            return values.array(pa, known)
        except (pa.ArrowInvalid, pa.ArrowTypeError, OverflowError):
            pass
    had = name in types
    types[name] = wider
    if had and written and wider != known:
        raise _Wider(name)
    if wider is None:
        return values.json_texts(pa)
    return array if wider == found else values.array(pa, wider)


def _arrow_array(pa: Any, values: Values) -> Any:
    """``pa.array`` of the values; ``None`` for values only JSON text keeps exact (mixed shapes, or objects)."""
    try:
        array = values.array(pa)
    except (pa.ArrowInvalid, pa.ArrowTypeError, OverflowError):
        return None
    return None if pa.types.is_struct(array.type) else array


def iter_lines(records: Iterable[dict[str, Any]], fmt: str) -> Iterator[str]:
    """The export as text lines (csv, jsonl), for printing."""
    buffer = io.StringIO()
    _write_text(records, fmt, buffer)
    yield from buffer.getvalue().splitlines(keepends=True)
