"""``semplan report EXPLORATION -o report.html``: an exploration as one self-contained web page."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from semplan.cli.app import app
from semplan.cli.common import bad_input, check_writable, out
from semplan.cli.options import DbOption
from semplan.experiment.report import write_report
from semplan.traces.store import DEFAULT_URL


@app.command("report")
def report_command(
    exploration: Annotated[str, typer.Argument(help="An exploration's key, a prefix of it, or 'latest' "
                                                    "(semplan query \"SELECT key, created FROM explorations\").")]
    = "latest",
    db: DbOption = DEFAULT_URL,
    output: Annotated[Path, typer.Option("-o", "--output", help="Where to write the page.")] = Path("report.html"),
) -> None:
    """Write one self-contained HTML page (no network needed to view it): the instruction and program,
    Table 1 beside the paper's, distance distributions per tray pattern and per varied value, the
    statistics with their test, every run with its base path and task tree, and the failures ranked."""
    check_writable(output, "--output")
    try:
        written = write_report(exploration, output, db=db)
    except OSError as e:   # the file system's message, with the path
        raise bad_input(str(e)) from None
    out.print(f"wrote {written}", markup=False)
