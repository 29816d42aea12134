"""``semplan export``: every row of one exploration as CSV, JSON lines or Parquet."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated

import typer

from semplan.cli.app import app
from semplan.cli.common import bad_input, check_writable, err
from semplan.cli.options import DbOption
from semplan.cli.store import open_store_or_exit
from semplan.traces.export import FORMATS, TABLES, exploration_records, write_export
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
        records = exploration_records(store, row["key"], table)
    finally:
        store.close()
    try:
        write_export(records, fmt, output if output is not None else sys.stdout)
    except BrokenPipeError:
        raise   # the reader of standard output went away (| head): the guard ends quietly
    except OSError as e:   # the file system's message, with the path
        raise bad_input(str(e)) from None
    if output is not None:
        err.print(f"wrote {len(records)} {table} rows of exploration {row['name'] or row['key']} to {output}",
                  markup=False)
