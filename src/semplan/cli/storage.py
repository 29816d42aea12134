"""``semplan store``: look after the trace store — list its explorations, remove one (``rm NAME --yes``,
the only deletion besides ``explore --overwrite``), give freed space back (``vacuum``)."""

from __future__ import annotations

from typing import Annotated

import typer
from rich.table import Table
from rich.text import Text

from semplan.cli.app import app
from semplan.cli.common import bad_input, out, print_json
from semplan.cli.options import DbOption
from semplan.cli.printing import visible
from semplan.cli.store import jsonable
from semplan.traces.store import DEFAULT_URL, TraceStore

store_app = typer.Typer(no_args_is_help=True, help="Look after the trace store: list, remove, vacuum.")
app.add_typer(store_app, name="store")


def _writable(db: str) -> TraceStore:
    return TraceStore(db)


@store_app.command("ls")
def store_ls(db: DbOption = DEFAULT_URL,
             as_json: Annotated[bool, typer.Option("--json", help="Print as JSON.")] = False) -> None:
    """List the explorations, newest first: id, name, runs asked for, created."""
    store = TraceStore(db, readonly=True)
    try:
        rows = store.explorations()
    finally:
        store.close()
    if as_json:
        print_json([{k: jsonable(r[k]) for k in ("key", "name", "runs", "created")} for r in rows])
        return
    table = Table(title=Text(f"explorations in {visible(db)}"))
    for column in ("id", "name", "runs", "created"):
        table.add_column(column)
    for r in rows:
        table.add_row(r["key"], Text(visible(r["name"] or "-")), str(r["runs"]), str(r["created"])[:19])
    out.print(table)


@store_app.command("rm")
def store_rm(
    exploration: Annotated[str, typer.Argument(help="The exploration to remove: its name, id or a unique id "
                                                    "prefix (exactly; 'latest' is not accepted here).")],
    db: DbOption = DEFAULT_URL,
    yes: Annotated[bool, typer.Option("--yes", help="Really remove it, with its runs, tasks and events.")] = False,
) -> None:
    """Remove one exploration with all its runs, tasks and events (needs --yes)."""
    if exploration == "latest":
        raise bad_input("store rm latest: name the exploration to remove (its name or id), not 'latest'")
    store = _writable(db)
    try:
        row = store.exploration_row(exploration)
        if row is None:
            raise bad_input(f"store rm {visible(exploration)}: no such exploration in {visible(db)} (or several match)")
        what = f"exploration {row['key']}" + (f" ({visible(row['name'])})" if row["name"] else "")
        runs = len(store.done(row["key"]))
        if not yes:
            raise bad_input(f"store rm: this removes {what} and its {runs} runs; add --yes to do it")
        store.delete_exploration(row["key"])
    finally:
        store.close()
    out.print(Text(f"removed {what} and its {runs} runs (semplan store vacuum gives the space back)"))


@store_app.command("vacuum")
def store_vacuum(db: DbOption = DEFAULT_URL) -> None:
    """Give the space of removed explorations back to the file system."""
    store = _writable(db)
    try:
        freed = store.vacuum()
    finally:
        store.close()
    out.print(Text(f"vacuumed {visible(db)}" + (f": {freed} bytes freed" if freed else "")))
