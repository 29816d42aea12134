"""``semplan query``: SQL, or a named question about one exploration, over the trace store opened
read-only."""

from __future__ import annotations

from typing import Annotated, Any

import typer
from rich.table import Table
from rich.text import Text

from semplan.cli.app import app
from semplan.cli.common import bad_input, err, out, print_json
from semplan.cli.options import DbOption
from semplan.cli.printing import cell
from semplan.cli.store import jsonable, open_store_or_exit
from semplan.traces.questions import QUESTIONS, natural_value
from semplan.traces.questions import question as asked
from semplan.traces.statement import StatementError
from semplan.traces.store import DEFAULT_URL, QUERY_BYTES, StoreError


@app.command("query")
def query_command(
    sql: Annotated[str | None, typer.Argument(help="A SELECT over the tables runs, tasks, events, explorations; "
                                                   ":exploration stands for the chosen exploration's id.")] = None,
    db: DbOption = DEFAULT_URL,
    question: Annotated[str | None, typer.Option(help=f"One of: {', '.join(QUESTIONS)}.")] = None,
    exploration: Annotated[str, typer.Option(help="The exploration (id, id prefix or name) that --question and "
                                                  ":exploration mean.")] = "latest",
    as_json: Annotated[bool, typer.Option("--json", help="Print rows as JSON.")] = False,
    limit: Annotated[int, typer.Option(min=1, help="At most this many rows (more are announced).")] = 1000,
    timeout: Annotated[float, typer.Option(min=0.001, max=86400, help="Stop the statement (and the reading of "
                                                                   "its rows) after this many seconds.")] = 30.0,
    max_bytes: Annotated[int, typer.Option(min=1, max=10**12, help="Stop when the rows hold more than this many "
                                                                  "bytes.")] = QUERY_BYTES,
) -> None:
    """Ask the trace store (opened read-only): SQL, or a named question about one exploration."""
    if (sql is None) == (question is None):
        raise bad_input("give a SELECT statement or --question NAME")
    if question is not None and question not in QUESTIONS:
        raise bad_input(f"--question {question}: expected one of {', '.join(QUESTIONS)}")
    if sql is not None and not sql.lstrip().lower().startswith(("select", "with")):
        raise bad_input("only SELECT (or WITH ... SELECT) queries are allowed")
    store = open_store_or_exit(db, wait=timeout)
    try:
        params: dict[str, Any] = {}
        title, statement = sql or "", sql or ""
        if question is not None or ":exploration" in statement or ":natural" in statement:
            row = store.exploration_row(exploration)
            if row is None:
                raise bad_input(f"--exploration {exploration}: no such exploration in {db} (or several match)")
            params = {"exploration": row["key"], "natural": natural_value(row)}
            if question is not None:
                title, statement, params = asked(store, question, row)
        try:
            columns, rows = store.query(statement, limit + 1, params, seconds=timeout, max_bytes=max_bytes)
        except (StoreError, StatementError):
            raise   # the app prints it
        except Exception as e:  # the database's own message names the problem (a write is refused here)
            raise bad_input(f"query failed: {str(getattr(e, 'orig', e)).splitlines()[0]}") from None
    finally:
        store.close()
    if len(rows) > limit:
        rows = rows[:limit]
        err.print(f"showing the first {limit} rows; there are more (--limit N shows more, semplan export "
                  f"writes them all)", markup=False)
    if as_json:
        print_json([dict(zip(columns, [jsonable(v) for v in row])) for row in rows])
        return
    table = Table(title=Text(title))
    for c in columns:
        table.add_column(Text(str(c)))
    for values in rows:
        table.add_row(*[Text(cell(v)) for v in values])
    out.print(table)
