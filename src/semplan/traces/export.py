"""Exporting an exploration: every row of its runs (or tasks, or events) with typed columns, as CSV,
JSON lines or Parquet, for analysis outside semplan."""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Iterator
from datetime import datetime
from pathlib import Path
from typing import IO, Any, TextIO

from semplan.errors import SemplanError
from semplan.outputs import open_output, replacing
from semplan.traces.store import TraceStore

FORMATS = ("csv", "jsonl", "parquet")
TABLES = ("runs", "tasks", "events")

# columns stored as JSON text that are exported as the data they hold
JSON_COLUMNS = {
    "runs": ("params", "failure_args", "tray_loads", "tray_poses"),
    "tasks": ("args", "arg_values", "failure_args"),
    "events": (),
}


class ExportError(SemplanError, ValueError):
    """An export that cannot be made (an unknown exploration, format or table)."""


def exploration_records(store: TraceStore, key: str, table: str = "runs") -> list[dict[str, Any]]:
    """Every row of ``table`` for exploration ``key``, JSON columns decoded, dates as ISO text."""
    if table not in TABLES:
        raise ExportError(f"unknown table {table!r}: expected one of {', '.join(TABLES)}")
    if table == "runs":
        rows = store.rows(key)
    else:
        by_run = store.exploration_tasks(key) if table == "tasks" else store.exploration_events(key)
        rows = [row for run_id in sorted(by_run) for row in by_run[run_id]]
    return [_typed(row, JSON_COLUMNS[table]) for row in rows]


def _typed(row: dict[str, Any], json_columns: tuple[str, ...]) -> dict[str, Any]:
    out = {}
    for name, value in row.items():
        if name in json_columns and isinstance(value, str):
            try:
                value = json.loads(value)
            except ValueError:
                pass
        elif isinstance(value, datetime):
            value = value.isoformat()
        out[name] = value
    return out


def write_export(records: list[dict[str, Any]], fmt: str, target: Path | TextIO) -> None:
    """Write ``records`` as ``fmt`` to a path or (csv, jsonl) an open text stream."""
    if fmt not in FORMATS:
        raise ExportError(f"unknown format {fmt!r}: expected one of {', '.join(FORMATS)}")
    if fmt == "parquet":
        if not isinstance(target, Path):
            raise ExportError("parquet is written to a file: give -o FILE.parquet")
        _write_parquet(records, target)
        return
    if isinstance(target, Path):
        with open_output(target, "w", encoding="utf-8", newline="") as handle:   # whole, or not at all
            _write_text(records, fmt, handle)
    else:
        _write_text(records, fmt, target)


def _write_text(records: list[dict[str, Any]], fmt: str, handle: TextIO | IO[Any]) -> None:
    if fmt == "jsonl":
        for record in records:
            handle.write(json.dumps(record, sort_keys=False) + "\n")
        return
    columns = list(records[0]) if records else []
    writer = csv.writer(handle)
    writer.writerow(columns)
    for record in records:   # lists and objects as JSON text in their cell; numbers as numbers
        writer.writerow([_cell(record[c]) for c in columns])


def _cell(value: Any) -> Any:
    if value is None:
        return ""
    if isinstance(value, list | dict):
        return json.dumps(value)
    return value


def _write_parquet(records: list[dict[str, Any]], path: Path) -> None:
    """Parquet with lists as list columns; nested objects (task arguments, parameters) as JSON text."""
    import pyarrow as pa  # noqa: PLC0415 - large: loaded only for parquet
    import pyarrow.parquet as pq  # noqa: PLC0415 - as above

    columns = list(records[0]) if records else []
    data: dict[str, list] = {c: [] for c in columns}
    for record in records:
        for c in columns:
            data[c].append(record[c])
    arrays = {}
    for c, values in data.items():
        try:
            arrays[c] = pa.array(values)
        except (pa.ArrowInvalid, pa.ArrowTypeError):   # mixed shapes: JSON text keeps them exact
            arrays[c] = pa.array([None if v is None else json.dumps(v) for v in values], type=pa.string())
        if pa.types.is_struct(arrays[c].type):
            arrays[c] = pa.array([None if v is None else json.dumps(v) for v in values], type=pa.string())
    with replacing(path) as temporary:   # whole, or not at all
        pq.write_table(pa.table(arrays) if arrays else pa.table({}), temporary)


def iter_lines(records: list[dict[str, Any]], fmt: str) -> Iterator[str]:
    """The export as text lines (csv, jsonl), for printing."""
    buffer = io.StringIO()
    _write_text(records, fmt, buffer)
    yield from buffer.getvalue().splitlines(keepends=True)
