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
from semplan.cli.store import jsonable, natural_value, open_store_or_exit
from semplan.traces.statement import StatementError
from semplan.traces.store import DEFAULT_URL, QUERY_BYTES, StoreError

QUESTIONS = {
    "cups-on-tray": ("How many cups each run put on the tray, per trip and in all",
                     "SELECT seed, param, value, tray_loads, pattern, {asked} AS asked, goal_satisfied, goal_total "
                     "FROM runs "
                     "WHERE exploration = :exploration ORDER BY param, value, seed"),
    "failures": ("Failure types handled during the runs, by varied value and count",
                 "SELECT r.param, r.value, substr(h.name, 8) AS handled_failure, SUM(h.n) AS handled, "
                 "COUNT(DISTINCT h.run_id) AS runs FROM ({handlers}) h JOIN runs r ON r.id = h.run_id "
                 "WHERE r.exploration = :exploration "
                 "GROUP BY r.param, r.value, handled_failure ORDER BY r.param, r.value, handled DESC, handled_failure"),
    "escaped": ("Failures that ended runs, by varied value and type",
                "SELECT param, value, failure_type, COUNT(*) AS runs FROM runs "
                "WHERE failure_type IS NOT NULL AND exploration = :exploration "
                "GROUP BY param, value, failure_type ORDER BY param, value, runs DESC"),
    "patterns": ("Distance by tray-load pattern over the natural runs that did what was asked (the paper's Table 1)",
                 "SELECT pattern, COUNT(*) AS count, AVG(distance) AS avg, MIN(distance) AS min, "
                 "MAX(distance) AS max FROM runs WHERE {asked} AND exploration = :exploration "
                 "AND value = :natural GROUP BY pattern ORDER BY count DESC"),
}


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
    if question is not None:
        if question not in QUESTIONS:
            raise bad_input(f"--question {question}: expected one of {', '.join(QUESTIONS)}")
        title, sql = QUESTIONS[question]
    else:
        assert sql is not None   # one of the two is given (checked above)
        title = sql
        if not sql.lstrip().lower().startswith(("select", "with")):
            raise bad_input("only SELECT (or WITH ... SELECT) queries are allowed")
    store = open_store_or_exit(db, wait=timeout)
    try:
        if question is not None:   # did what was asked: the instruction's goal, else the scene's
            sql = sql.replace("{asked}", store.asked_sql())
        params: dict[str, Any] = {}
        if ":exploration" in sql or ":natural" in sql:
            row = store.exploration_row(exploration)
            if row is None:
                raise bad_input(f"--exploration {exploration}: no such exploration in {db} (or several match)")
            params = {"exploration": row["key"], "natural": natural_value(row)}
            if question is not None:
                title = f"{title}: exploration {row['name'] or row['key']}"
                # handler nodes from the trees' summaries where the exploration has them (no tree is read)
                sql = sql.replace("{handlers}", store.handler_nodes_sql(row["key"]))
        try:
            columns, rows = store.query(sql, limit + 1, params, seconds=timeout, max_bytes=max_bytes)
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
