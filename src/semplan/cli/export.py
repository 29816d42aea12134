"""``semplan export``: every row of one exploration as CSV, JSON lines or Parquet."""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Annotated

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

from semplan.cli.app import app
from semplan.cli.common import bad_input, check_writable, err
from semplan.cli.options import DbOption
from semplan.cli.store import open_store_or_exit
from semplan.traces.export import FORMATS, TABLES, count_records, export_table
from semplan.traces.store import DEFAULT_URL


@app.command("export")
def export_command(
    exploration: Annotated[str, typer.Argument(help="The exploration: its id, an id prefix, its name or latest.")]
    = "latest",
    fmt: Annotated[str, typer.Option("--format", help=f"One of: {', '.join(FORMATS)}.")] = "csv",
    table: Annotated[str, typer.Option(help=f"Which rows: {', '.join(TABLES)}.")] = "runs",
    output: Annotated[Path | None, typer.Option("-o", "--output", help="Write here (csv and jsonl: default "
                                                                       "standard output).")] = None,
    db: DbOption = DEFAULT_URL,
) -> None:
    """Write all rows of an exploration's runs (or tasks, events), typed: numbers as numbers, tray loads
    as lists, task arguments as JSON."""
    if fmt not in FORMATS:
        raise bad_input(f"--format {fmt}: expected one of {', '.join(FORMATS)}")
    if table not in TABLES:
        raise bad_input(f"--table {table}: expected one of {', '.join(TABLES)}")
    if fmt == "parquet" and output is None:
        raise bad_input("--format parquet needs -o FILE.parquet")
    check_writable(output, "--output")
    store = open_store_or_exit(db)
    try:
        row = store.exploration_row(exploration)
        if row is None:
            raise bad_input(f"{exploration}: no such exploration in {db} (or several match)")
        key = row["key"]
        to_file = output is not None
        with _progress(count_records(store, key, table) if to_file and err.is_terminal else None, table) as shown:
            try:
                written = export_table(store, key, table, fmt, output if output is not None else sys.stdout,
                                       shown)
            except BrokenPipeError:
                raise   # the reader of standard output went away (| head): the guard ends quietly
            except OSError as e:   # the file system's message, with the path
                raise bad_input(str(e)) from None
    finally:
        store.close()
    if output is not None:
        err.print(f"wrote {written} {table} rows of exploration {row['name'] or row['key']} to {output}",
                  markup=False)


@contextmanager
def _progress(total: int | None, table: str) -> Iterator[Callable[[int], None] | None]:
    """A progress bar of the rows written, on a terminal (``total`` given); else no progress."""
    if total is None:
        yield None
        return
    columns = (TextColumn("[progress.description]{task.description}"), BarColumn(), MofNCompleteColumn(),
               TimeRemainingColumn())
    with Progress(*columns, console=err, transient=True) as bar:
        task = bar.add_task(f"{table} rows", total=total)
        yield lambda done: bar.update(task, completed=done)
