"""``semplan show RUN-ID``: a stored run's task tree, printed as ``semplan.cli.tree`` prints one."""

from __future__ import annotations

from typing import Annotated

import typer

from semplan.cli.app import app
from semplan.cli.common import bad_input, print_json
from semplan.cli.options import DbOption
from semplan.cli.store import open_store_or_exit
from semplan.cli.tree import print_tree
from semplan.traces.store import DEFAULT_URL, tree_from_rows


@app.command("show")
def show_command(
    run_id: Annotated[int, typer.Argument(min=0, max=2**63 - 1, help="A run's id in the trace store (semplan query "
                                                "\"SELECT id, seed, pattern FROM runs\").")],
    db: DbOption = DEFAULT_URL,
    as_json: Annotated[bool, typer.Option("--json", help="Print the task tree as JSON.")] = False,
) -> None:
    """Print a stored run's task tree: each task's arguments, status, simulated steps, failures and
    which handler took them."""
    store = open_store_or_exit(db)
    try:
        run = store.run_row(run_id)
        if run is None:
            raise bad_input(f"run {run_id}: no such run in {db}")
        root = tree_from_rows(store.task_rows(run_id))
        found = store.exploration_row(run["exploration"]) if root is None and run.get("exploration") else None
    finally:
        store.close()
    if root is None:
        kept = (found or {}).get("keep_trees") or "all"
        raise bad_input(f"run {run_id}: no task tree stored" +
                        (f" (its exploration kept trees: {kept}; --keep-trees all keeps every run's)"
                         if kept != "all" else ""))
    if as_json:
        print_json({"run": run_id, "seed": run["seed"], "tasks": root})
        return
    title = (f"run {run_id}: seed {run['seed']}, {run['status']}, {run['distance'] or 0:.1f} m, "
             f"tray loads {run['pattern'] or '-'}")
    print_tree(root, title)
