"""``semplan demo``: the paper's pipeline on its example sentence."""

from __future__ import annotations

from typing import Annotated

import typer
from rich.rule import Rule

from semplan.cli.app import app
from semplan.cli.common import out
from semplan.cli.lang import plan_language_demo
from semplan.cli.run import print_run
from semplan.experiment.single import prepare, run
from semplan.lisp.printer import pretty
from semplan.rules import print_listing
from semplan.semspec import read_semspec
from semplan.traces.store import DEFAULT_URL
from semplan.world import World, load_scene

SENTENCE = "set the table for four using the tray"
SEMSPEC = ("[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 4)]) "
           "(:manner . [(:affectingspatialaction . use) (:actee . tray)])]")


@app.command()
def demo(
    runs: Annotated[int, typer.Option(help="Seeds per max-tray-load value (the paper ran 340).")] = 340,
    workers: Annotated[int, typer.Option(help="Worker processes.")] = 2,
    db: Annotated[str, typer.Option(help="SQLAlchemy URL of the trace store.")] = DEFAULT_URL,
    plot: Annotated[str, typer.Option(help="Where to draw the distributions.")] = "semplan-demo.png",
    single: Annotated[bool, typer.Option("--single", help="Instead: interpret, print the program, project one "
                                                          "seeded run and render it.")] = False,
    seed: Annotated[int, typer.Option(help="First seed (with --single: the run's seed).")] = 0,
    render: Annotated[str, typer.Option(help="With --single: prefix of the three pictures.")] = "semplan-demo",
    plan_language: Annotated[bool, typer.Option("--plan-language",
                                                help="Instead, run the plan language's example programs.")] = False,
) -> None:
    """The paper's experiment (section 4.2): "set the table for four using the tray", RUNS seeded runs for
    max-tray-load 2, 3 and 4, Table 1, the per-value table, the verdict, a plot and the trace database."""
    if plan_language:
        plan_language_demo()
        return
    if not single:
        experiment_demo(runs, workers, db, plot, seed)
        return
    semspec = read_semspec(SEMSPEC)
    out.print(Rule(f'"{SENTENCE}"'))
    out.print(pretty(semspec), markup=False)
    world = World(load_scene("kitchen"))
    try:
        prepared = prepare(semspec, world.scene)
        out.print(Rule("interpretation"))
        for i, step in enumerate(prepared.interpretation.steps, 1):
            where = " ".join(":" + p for p in step.path) or "top"
            out.print(f"{i}. {step.phase:9s} {step.rule:22s} at {where}", markup=False)
        out.print(Rule("the program"))
        out.print(print_listing(prepared.program, prepared.prelude), markup=False)
        out.print(Rule(f"projection in the kitchen, seed {seed}"))
        result = run(None, world=world, prepared=prepared, seed=seed, render=render)
    finally:
        world.close()
    print_run(result)
    out.print(f"wrote {render}-start.png, {render}-end.png, {render}-top.png", markup=False)
    if not result.success:
        raise typer.Exit(1)


def experiment_demo(runs: int, workers: int, db: str, plot: str, seed: int) -> None:
    from semplan.cli.explore import print_tables, run_exploration
    from semplan.experiment.plot import plot_exploration
    from semplan.experiment.worker import Spec

    out.print(Rule(f'"{SENTENCE}": {runs} runs for each max-tray-load 2, 3, 4'))
    out.print("max-tray-load 4 never stops a load of four cups, so its runs are the natural ones (Table 1).",
              markup=False)
    vary = ("max-tray-load", ("2", "3", "4"))
    exploration = run_exploration(Spec(SEMSPEC, "semspec"), runs, seed, vary, workers, "local", None, db,
                                  False, quiet=False)
    summary = exploration.summary()
    print_tables(summary, "max-tray-load")
    plot_exploration(exploration.rows, "max-tray-load", plot, f"{summary['runs']} runs of \"{SENTENCE}\"",
                     natural=exploration.natural_rows())
    common = sorted((r for r in summary["by_pattern"] if r["count"] >= 5), key=lambda r: r["mean"])
    best = summary["best"]
    out.print(Rule("verdict"))
    if common:
        order = ", then ".join(f"{r['pattern']} ({r['mean']:.1f} m, {r['count']} runs)" for r in common)
        out.print(f"Natural runs, by cups per trip (patterns with at least 5 runs): {order}.", markup=False)
    if best:
        out.print(f"Capping the load: max-tray-load {best['value']} drives least "
                  f"({best['mean']:.1f} m on average over {best['succeeded']} runs).", markup=False)
        for row in summary["by_param"]:
            w = row["welch_vs_best"]
            if w and w["p"] is not None:
                verdict = "significant" if w["p"] < 0.05 else "not significant"
                out.print(f"  against {row['value']}: Welch t = {w['t']:.2f}, p = {w['p']:.4f} ({verdict} at 5%)",
                          markup=False)
    out.print(f"wrote {plot}; every run's trace is in {db} (semplan query --db {db} --question failures)",
              markup=False)
