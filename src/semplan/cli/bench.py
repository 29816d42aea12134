"""``semplan bench``: the performance figures beside their targets, met or not."""

from __future__ import annotations

from typing import Annotated

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn
from rich.table import Table

from semplan.bench import figures as bench_figures
from semplan.bench.targets import verdict
from semplan.cli.app import app
from semplan.cli.common import bad_input, err, out, print_json


@app.command("bench")
def bench_command(
    runs: Annotated[int, typer.Option(min=1, max=100_000, help="Runs of the 2-worker wall-time measurement.")] = 340,
    as_json: Annotated[bool, typer.Option("--json", help="Print the figures as JSON.")] = False,
) -> None:
    """Measure, against their targets: the per-run median beside the PyBullet floor of the same runs,
    interpretation, parsing, DB writes, 16 cups against 4 (tables grown with the cups, and crowded),
    the 340-run wall time, and how much two processes making runs at once slow each other (the ceiling
    of a second worker) beside the 1 -> 2 worker speed-up as a share of it."""
    if runs < 1:
        raise bad_input("--runs must be at least 1")
    with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), console=err,
                  disable=as_json, transient=True) as bar:
        task = bar.add_task("starting", total=1)

        def stage(what: str, done: int, total: int) -> None:
            bar.update(task, description=what, completed=done, total=max(total, 1))

        figures = bench_figures.bench(runs=runs, progress=stage)
    if as_json:
        print_json(figures)
        return
    table = Table(title="semplan bench (set the table for four using the tray, kitchen)")
    for col in ("figure", "value", "target", "met"):
        table.add_column(col, justify="right" if col == "value" else "left")
    targets = figures["targets"]

    def met(name: str) -> tuple[str, str]:
        t = targets.get(name)
        return (t["target"], verdict(t["met"])) if t else ("", "")

    rows = [
        ("per-run median, one process (60 seeds)", f"{figures['run_median_ms']:.1f} ms", "", ""),
        ("the same, seeds 0-9", f"{figures['floor_run_median_ms']:.1f} ms", "", ""),
        ("PyBullet floor: their calls replayed", f"{figures['floor_ms']:.1f} ms", "", ""),
        ("run / floor", f"{figures['floor_ratio']:.2f}x", *met("floor_ratio")),
        ("load rules + interpret (semspec -> program)", f"{figures['interpret_ms']:.1f} ms", "once per exploration", ""),
        ("parse (English -> semspec)", f"{figures['parse_ms']:.1f} ms", *met("parse_ms")),
        ("database write per run", f"{figures['db_write_median_ms']:.1f} ms ({figures['db_write_share']:.0%})",
         *met("db_write_share")),
        ("16 against 4 cups, tables grown with the cups", f"{figures['run_16_cups_median_ms']:.0f} ms / "
         f"{figures['run_4_cups_paired_median_ms']:.0f} ms ({figures['ratio_16_to_4']:.2f}x)",
         *met("ratio_16_to_4")),
        ("the same, PyBullet floors only (seeds 0-3)", f"{figures['floor_16_cups_ms']:.0f} ms "
         f"({figures['floor_16_to_4']:.2f}x)", "", ""),
        ("16 cups crowded on the 4-cup tables", f"{figures['run_16_cups_crowded_median_ms']:.0f} ms "
         f"({figures['ratio_16_to_4_crowded']:.2f}x)", "", ""),
        ("the same, PyBullet floors only (seeds 0-3)", f"{figures['floor_16_cups_crowded_ms']:.0f} ms "
         f"({figures['floor_16_to_4_crowded']:.2f}x)", "", ""),
        (f"per basic action: apartment / kitchen (seeds 0-{figures['home_seeds'] - 1})",
         f"{figures['home_action_ms']:.1f} ms / {figures['kitchen_action_ms']:.1f} ms "
         f"({figures['home_to_kitchen_per_action']:.2f}x)", *met("home_to_kitchen")),
        ("navigations per cup (4 / grown 16 / crowded 16)",
         " / ".join(f"{figures['navigations_per_cup'][k]:.2f}" for k in ("four", "grown", "crowded")), "", ""),
        ("two processes' runs at once, each (one alone)", f"{figures['corunning_together_ms']:.1f} ms "
         f"({figures['corunning_alone_ms']:.1f} ms)", "", ""),
        ("so 1 -> 2 workers reach at most (2 / their ratio)", f"{figures['speedup_ceiling_1_to_2']:.2f}x", "", ""),
        ("runs/s, 1 worker", f"{figures['runs_per_s_1_worker']:.1f}", "", ""),
        ("runs/s, 2 workers", f"{figures['runs_per_s_2_workers']:.1f}", "", ""),
        (f"speed-up 1 -> 2 workers ({figures['speedup_runs']} runs, start-up included)",
         f"{figures['speedup_1_to_2']:.2f}x", "", ""),
        ("the same, as a share of the ceiling", f"{figures['speedup_share_of_ceiling']:.2f}",
         *met("speedup_1_to_2")),
        ("from the first run saved to the last (share)", f"{figures['speedup_1_to_2_after_start']:.2f}x "
         f"({figures['speedup_share_of_ceiling_after_start']:.2f})", "", ""),
        (f"the same over all {figures['runs']} runs (one pair)", f"{figures['speedup_1_to_2_all_runs']:.2f}x", "", ""),
        ("start-up: the first run saved after (1 / 2 workers)", f"{figures['first_run_saved_s_1_worker']:.2f} s / "
         f"{figures['first_run_saved_s_2_workers']:.2f} s", "", ""),
        ("semplan --help, a new process", f"{figures['cli_help_s']:.2f} s", *met("cli_help_s")),
        ("semplan parse SENTENCE, a new process", f"{figures['cli_parse_s']:.2f} s", *met("cli_parse_s")),
        ("340 runs, 2 workers, with start-up" + ("" if figures["runs"] == 340 else
                                                  f" (scaled from {figures['runs']})"),
         f"{figures['wall_s_340_runs_2_workers']:.1f} s", *met("wall_s_340_runs_2_workers")),
    ]
    for r in rows:
        table.add_row(*r)
    out.print(table)
    calls = list(figures["pybullet_calls_per_run"].items())[:6]
    out.print("PyBullet calls per run: " + ", ".join(f"{k} {v:g}" for k, v in calls), markup=False)
