"""How the commands print what they computed: a program's result, a projected run, a failure (its
type, arguments, message and where), the readings a choice weighed, an interpretation's steps and an
exploration's summary tables and its progress."""

from __future__ import annotations

import time
from typing import TYPE_CHECKING, Any

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn
from rich.table import Table
from rich.text import Text

from semplan.cli.common import err, out, print_json
from semplan.cli.tree import print_tree
from semplan.lisp.errors import Failure
from semplan.lisp.printer import to_string
from semplan.plan.program import EvalResult
from semplan.plan.tasks import Status, TaskNode

if TYPE_CHECKING:   # the types printed here (the modules load the simulator; printing does not need it)
    from semplan.experiment.exploration import Exploration, ExploreOptions
    from semplan.experiment.worker import Spec
    from semplan.pipeline.choice import Choice
    from semplan.pipeline.projecting import RunResult


def failure_path(result: EvalResult) -> str:
    """The task-tree path where the escaping failure was signalled."""
    if result.failure is None:
        return ""
    path = list(result.failure.task_path or _deepest_failed(result.tasks.root).path())
    if len(path) > 12:   # a deep recursion: its two ends
        path = [*path[:5], f"... {len(path) - 10} more ...", *path[-5:]]
    return " > ".join(path)


def _deepest_failed(node: TaskNode) -> TaskNode:
    for child in reversed(node.children):
        if child.status == Status.FAILED:
            return _deepest_failed(child)
    return node


def print_failure(result: EvalResult) -> None:
    """The failure that escaped ``result``: its type and arguments, the sentence that explains it (when
    its description does not already hold it), and where in the task tree it was signalled."""
    failure: Failure | None = result.failure
    if failure is None:
        return
    text = failure.describe()
    err.print(f"failure: {text}", markup=False)
    if failure.message and failure.message not in text:
        err.print(f"    why: {failure.message}", markup=False)
    err.print(f"    at: {failure_path(result)}", markup=False)


def print_result(result: EvalResult, as_json: bool, streamed: bool, extra: dict | None = None) -> None:
    """Print a program's result (``extra`` fields go first in the JSON); exits 1 when a failure escaped."""
    if as_json:
        print_json({**(extra or {}), **result.to_json()})
    else:
        if not streamed and result.output:
            out.print(result.output, end="", markup=False)
        if result.failure is None:
            out.print(to_string(result.value, limit=result.limit), markup=False)
        else:
            print_failure(result)
    if result.failure is not None:
        raise typer.Exit(1)


def print_run(run: RunResult, tree: bool = False) -> None:
    """A projected run: its task tree (``tree``), what it printed, its figures in a line, what it left
    undone of what was asked, and the failure that ended it."""
    data = run.to_json()
    if tree:
        print_tree(data["tasks"])
    if run.result.output:
        out.print(run.result.output, end="", markup=False)
    goal = data["goal"]
    loads = "+".join(map(str, data["tray_loads"])) or "-"
    line = (f"seed {run.seed}: {'success' if run.success else 'FAILED'}  distance {data['distance']:.2f} m  "
            f"navigations {data['navigations']}  picks {data['picks']}  places {data['places']}  "
            f"tray loads {loads}  goal {goal['satisfied']}/{goal['total']}")
    asked = data["instruction_goal"]
    if asked is not None:
        line += f"  asked {asked['satisfied']}/{asked['total']}"
    out.print(Text(line, style="bold green" if run.success else "bold red"))
    for said in data["said"]:   # what the robot said, and who heard it (the home's people)
        heard = f"  (heard by {', '.join(said['heard_by'])})" if said["heard_by"] else "  (heard by nobody)"
        out.print(f"said: {said['text']!r}{heard}", markup=False)
    for given in data["handed"]:
        out.print(f"handed: {given['object']} to {given['person']}", markup=False)
    if asked is not None and asked["unmet"]:
        err.print(f"not done of what was asked: {'; '.join(asked['unmet'])}", markup=False)
    print_failure(run.result)


def print_pictures(render: str | None) -> None:
    """Say which pictures a run with ``--render PREFIX`` wrote."""
    if render:
        out.print(f"wrote {render}-start.png, {render}-end.png, {render}-top.png", markup=False)


def print_choice(choice: Choice) -> None:
    """The candidates, best first: semspec, program, goal rate and distance, or why rejected."""
    out.print(Text(f'{len(choice.candidates)} candidate(s) for "{choice.sentence}":', style="bold"))
    for c in choice.candidates:
        mark = "  (chosen)" if c is choice.chosen else ""
        out.print(Text(f"reading {c.reading}{mark}: ", style="bold green" if mark else "bold").append(
            to_string(c.semspec), style=""))
        if c.program is not None:
            out.print(f"    program: {c.summary}", markup=False)
        if c.request is not None:
            out.print(f"    asks: {'; '.join(x.phrase for x in c.request.conditions) or 'nothing'}", markup=False)
        if c.runs:
            dist = f"{c.mean_distance:.1f} m" if c.mean_distance is not None else "-"
            asked = f"asked {c.instruction_rate:.0%}, " if c.instruction_rate is not None else ""
            out.print(f"    {len(c.runs)} projections: {asked}scene goal {c.goal_rate:.0%}, "
                      f"success {c.success_rate:.0%}, distance {dist}", markup=False)
            if c.success_rate and c.unmet:
                out.print(f"    the program succeeds but leaves undone: {'; '.join(c.unmet)}", markup=False)
        if c.rejected:
            out.print(f"    rejected: {c.rejected}", markup=False)
    if choice.chosen is not None:
        out.print(f"chosen: reading {choice.chosen.reading}, {choice.reason}", markup=False)
    else:
        out.print(f"no candidate: {choice.reason}", markup=False)


def print_trace(steps: list) -> None:
    """An interpretation's rewrite steps as a table (on standard error)."""
    table = Table(title="interpretation", show_lines=False)
    for col in ("#", "phase", "rule", "path", "bindings"):
        table.add_column(col, overflow="fold")
    for i, s in enumerate(steps, 1):
        bindings = " ".join(f"{k}={v if len(v) < 40 else v[:37] + '...'}" for k, v in s.bindings.items())
        table.add_row(str(i), s.phase, s.rule, " ".join(":" + p for p in s.path) or "top", bindings)
    err.print(table)


def print_summary(summary: dict[str, Any], param: str | None) -> None:
    """An exploration's summary: distance by tray pattern, by the varied value (with Welch's test
    against the best) and 2+2 against 3+1 per value, then the counts and the best value."""
    table = Table(title="Distance travelled by the robot base vs. cups per tray transfer (runs reaching the goal)")
    for col in ("pattern", "Avg", "Stdev", "Min", "Max", "Count"):
        table.add_column(col, justify="right")
    for row in summary["by_pattern"]:
        table.add_row(row["pattern"], cell(row["mean"], 1), cell(row["stdev"], 1), cell(row["min"], 1),
                      cell(row["max"], 1), str(row["count"]))
    out.print(table)
    if param and summary["by_param"]:
        table = Table(title=f"By {param} (* best)")
        for col in ("value", "runs", "goal", "rate", "mean", "stdev", "min", "max", "Welch t vs best", "p"):
            table.add_column(col, justify="right")
        best = summary["best"]
        for row in summary["by_param"]:
            w = row["welch_vs_best"] or {}
            mark = " *" if best and row["value"] == best["value"] else ""
            table.add_row(f"{row['value']}{mark}", str(row["runs"]), str(row["succeeded"]),
                          f"{row['success_rate']:.0%}", cell(row["mean"]), cell(row["stdev"]), cell(row["min"]),
                          cell(row["max"]), cell(w.get("t")), cell(w.get("p"), 4))
        out.print(table)
    contrasts = [c for c in summary.get("contrast_by_param") or [] if c["a_summary"]["count"] or c["b_summary"]["count"]]
    if param and contrasts:
        table = Table(title=f"2+2 against 3+1 by {param} (the paper: 18.0 vs 20.4 m)")
        for col in ("value", "2+2 mean", "n", "3+1 mean", "n", "3+1 - 2+2", "Welch t", "p"):
            table.add_column(col, justify="right")
        for c in contrasts:
            sa, sb, w = c["a_summary"], c["b_summary"], c["welch"]
            table.add_row(str(c["value"]), cell(sa["mean"]), str(sa["count"]), cell(sb["mean"]), str(sb["count"]),
                          cell(c["difference"]), cell(w["t"]), cell(w["p"], 4))
        out.print(table)
    out.print(f"{summary['runs']} runs, {judged(summary)}, {summary['errors']} errors", markup=False)
    c = summary.get("consequences") or {}
    if c.get("broken") or c.get("dropped"):   # a manner's consequences (scene mass and fragility)
        ended = ", ".join(f"{k} {n}" for k, n in c["failures"].items()) or "none"
        out.print(f"grasps that broke an object {c['broken']}, that let one slip {c['dropped']}; "
                  f"runs ended by: {ended}", markup=False)
    if summary.get("best"):
        b = summary["best"]
        out.print(f"best: {b['param']} = {b['value']} (mean distance {cell(b['mean'])} m over {b['succeeded']} runs)",
                  markup=False)


def judged(summary: dict[str, Any]) -> str:
    """How many runs did what was asked, and (judged by the instruction's own goal) how many reached the
    scene's goal beside it."""
    if summary.get("judged_by") == "request":
        return f"{summary['succeeded']} did what was asked ({summary['scene_goal_reached']} reached the scene's goal)"
    return f"{summary['succeeded']} reached the goal"


def cell(v: Any, digits: int = 2) -> str:
    """A value as a table cell: ``-`` for none, floats to ``digits`` places."""
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.{digits}f}"
    return visible(str(v))


def visible(text: str) -> str:
    """``text`` with its control characters (ESC, newlines, ...) written as escapes: stored text never
    reaches the terminal raw."""
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() else c.encode("unicode_escape").decode("ascii") for c in text)


def explored(spec: Spec, options: ExploreOptions, quiet: bool = False) -> Exploration:
    """``options.explore(spec)`` with a progress bar of the runs on standard error (none if ``quiet``)."""
    if quiet:
        return options.explore(spec)
    columns = (TextColumn("[progress.description]{task.description}"), BarColumn(), MofNCompleteColumn(),
               TextColumn("{task.fields[rate]} runs/s"), TimeRemainingColumn())
    with Progress(*columns, console=err, transient=False) as bar:
        task = bar.add_task("runs", total=None, rate="-")
        start = time.perf_counter()

        def progress(done: int, total: int) -> None:
            elapsed = time.perf_counter() - start
            bar.update(task, completed=done, total=total, rate=f"{done / elapsed:.1f}" if elapsed > 0 else "-")

        return options.explore(spec, progress=progress)
