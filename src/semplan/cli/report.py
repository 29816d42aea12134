"""``semplan report EXPLORATION -o report.html``: an exploration as one self-contained web page."""

from __future__ import annotations

import base64
import io
from pathlib import Path
from typing import Annotated

import typer

from semplan.cli.app import app
from semplan.cli.common import bad_input, check_writable, out
from semplan.cli.options import DbOption
from semplan.experiment.optimization import study_data, study_names
from semplan.experiment.plot import plot_study
from semplan.experiment.report import ReportError, write_report
from semplan.traces.store import DEFAULT_URL


@app.command("report")
def report_command(
    exploration: Annotated[str, typer.Argument(help="An exploration's key, a prefix of it, or 'latest' "
                                                    "(semplan query \"SELECT key, created FROM explorations\").")]
    = "latest",
    db: DbOption = DEFAULT_URL,
    output: Annotated[Path, typer.Option("-o", "--output", help="Where to write the page.")] = Path("report.html"),
    study: Annotated[str | None, typer.Option(help="A study of semplan optimize: its history and parameter "
                                                   "importances, above its best values' confirmation runs.")] = None,
) -> None:
    """Write one self-contained HTML page (no network needed to view it): the instruction and program,
    Table 1 beside the paper's, distance distributions per tray pattern and per varied value, the
    statistics with their test, every run with its base path and task tree, and the failures ranked."""
    check_writable(output, "--output")
    optimization = None
    if study is not None:
        if study not in study_names(db):
            raise ReportError(f"--study {study}: no study with this name in {db}")
        optimization = study_data(db, study)
        picture = io.BytesIO()
        plot_study(optimization["history"], picture, title=f"study {study}")
        optimization["plot"] = base64.b64encode(picture.getvalue()).decode()
        if exploration == "latest":   # the best values' confirmation runs; the natural trial's when it was best
            best_natural = optimization["best_natural"] and optimization["best_exploration"]
            exploration = optimization["best_exploration"] if best_natural else f"{study}#best"
    try:
        written = write_report(exploration, output, db=db, optimization=optimization)
    except OSError as e:   # the file system's message, with the path
        raise bad_input(str(e)) from None
    out.print(f"wrote {written}", markup=False)
