"""``semplan demo``: the paper's pipeline on its example sentence, its replication of section 4.2
(computed by ``semplan.experiment.replication``, printed here), or the plan language's examples."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Annotated

import typer
from rich.rule import Rule
from rich.table import Table

from semplan.cli.app import app
from semplan.cli.common import bad_input, check_plot, check_writable, out
from semplan.cli.examples import plan_language_demo
from semplan.cli.loading import run_parameters, scene_parameters
from semplan.cli.options import MAX_SEED, DbOption, ParamsFileOption
from semplan.cli.printing import explored, print_pictures, print_run
from semplan.cli.store import check_store
from semplan.experiment.exploration import Exploration, ExploreOptions
from semplan.experiment.replication import SEMSPEC, SENTENCE, Replication, replicate
from semplan.experiment.stats import PAPER_TABLE_1, by_pattern
from semplan.experiment.worker import Spec
from semplan.lisp.printer import pretty, to_string
from semplan.pipeline.settings import RunSettings
from semplan.pipeline.single import prepare, project
from semplan.pipeline.worlds import opened_world
from semplan.plan.printing import PLAN_LAYOUT
from semplan.rules import print_listing
from semplan.semspec import read_semspec
from semplan.traces.store import DEFAULT_URL
from semplan.world import load_scene


@app.command()
def demo(
    runs: Annotated[int, typer.Option(min=1, max=1_000_000, help="Natural runs (the paper ran 340).")] = 340,
    scene: Annotated[str, typer.Option(help="A shipped scene or a scene .yaml file (its goal is the table set).")]
    = "kitchen",
    follow_up: Annotated[int, typer.Option(help="Runs of each follow-up plan (stored tray poses, max-tray-load 2); "
                                                "0: none.")] = 100,
    workers: Annotated[int, typer.Option(min=1, help="Worker processes (at most the cores).")] = 2,
    db: DbOption = DEFAULT_URL,
    plot: Annotated[str, typer.Option(help="Where to draw the distributions.")] = "semplan-demo.png",
    report: Annotated[str, typer.Option(help="Where to write the natural runs' HTML report.")] = "semplan-demo.html",
    single: Annotated[bool, typer.Option("--single", help="Instead: interpret, print the program, project one "
                                                          "seeded run and render it.")] = False,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="First seed (with --single: the run's seed).")] = 0,
    render: Annotated[str, typer.Option(help="With --single: prefix of the three pictures.")] = "semplan-demo",
    plan_language: Annotated[bool, typer.Option("--plan-language",
                                                help="Instead, run the plan language's example programs.")] = False,
    params_file: ParamsFileOption = None,
) -> None:
    """The paper's experiment (section 4.2): RUNS natural runs of "set the table for four using the tray",
    Table 1 beside the paper's, 2+2 against 3+1 with its test, the no-tray baseline, and the follow-up."""
    if plan_language:
        plan_language_demo()
        return
    if not single:
        if runs < 1 or workers < 1 or follow_up < 0:
            raise bad_input("--runs and --workers must be at least 1, --follow-up at least 0")
        load_scene(scene)
        check_writable(Path(report), "--report")
        check_store(db)
        check_plot(Path(plot), "--plot")
        cores = os.cpu_count() or 1
        if workers > cores:
            out.print(f"note: this machine has {cores} core(s): running {cores} worker(s), not {workers}", markup=False)
            workers = cores
        options = ExploreOptions(runs, seed, workers=workers, db=db)
        fixed, preferred = run_parameters(params_file, None)
        fixed = {k: v if isinstance(v, str) else to_string(v) for k, v in fixed.items()}
        scene_params = scene_parameters(params_file, None)
        if fixed or scene_params or preferred:
            given = ", ".join(f"{k} {v}" for k, v in {**fixed, **scene_params}.items())
            out.print(f"every run with the parameters of {params_file}: {given or 'its on-tray poses'}",
                      markup=False, soft_wrap=False)
        print_replication(replicate(options, scene=scene, follow_up=follow_up, plot=plot, report=report,
                                    explorer=_explorer, params=fixed, scene_params=scene_params,
                                    preferred=preferred))
        return
    semspec = read_semspec(SEMSPEC)
    out.print(Rule(f'"{SENTENCE}"'))
    out.print(pretty(semspec, layout=PLAN_LAYOUT), markup=False)
    with opened_world("kitchen", visuals=True) as world:
        prepared = prepare(semspec, world.scene)
        assert prepared.interpretation is not None and prepared.program is not None   # a semspec was interpreted
        out.print(Rule("interpretation"))
        for i, step in enumerate(prepared.interpretation.steps, 1):
            where = " ".join(":" + p for p in step.path) or "top"
            out.print(f"{i}. {step.phase:9s} {step.rule:22s} at {where}", markup=False)
        out.print(Rule("the program"))
        out.print(print_listing(prepared.program, prepared.prelude), markup=False)
        out.print(Rule(f"projection in the kitchen, seed {seed}"))
        result = project(prepared, world, RunSettings(seed=seed, render=render))
    print_run(result)
    print_pictures(render)
    if not result.success:
        raise typer.Exit(1)


def _explorer(what: str, spec: Spec, options: ExploreOptions) -> Exploration:
    """An exploration of the replication, with its progress bar."""
    return explored(spec, options)


def print_replication(found: Replication) -> None:
    """The replication's figures: Table 1 beside the paper's, the loads and go-arounds, 2+2 against 3+1
    with its test, the no-tray baseline, the follow-up's ways and the best of them, and the files."""
    runs, seed, db, rows = found.runs, found.seed, found.db, found.natural.rows
    out.print(Rule(f'{runs} natural runs of "{SENTENCE}"'))
    cap = found.params.get("max-tray-load")
    out.print(f"seeds {seed}..{seed + runs - 1}, " + (f"max-tray-load {cap}" if cap else "no max-tray-load"),
              markup=False, soft_wrap=False)
    table_1(rows)
    out.print(f"cups on one load: at most {found.max_load}; loads of four: {found.loads_of_four}", markup=False, soft_wrap=False)
    if found.go_arounds:
        out.print("times the base went around " + ", ".join(found.goal_tables) + ", per run: " +
                  ", ".join(f"{p} {m:.2f}" for p, m in found.go_arounds.items()), markup=False, soft_wrap=False)
    out.print(Rule("the paper's comparison: 2+2 against 3+1"))
    c = found.contrast
    sa, sb, w = c["a_summary"], c["b_summary"], c["welch"]
    if sa["count"] and sb["count"]:
        out.print(f"2+2: {sa['mean']:.1f} m (n={sa['count']}), 3+1: {sb['mean']:.1f} m (n={sb['count']}); "
                  f"3+1 - 2+2 = {c['difference']:+.1f} m (the paper: +2.4 m, 18.0 vs 20.4)", markup=False, soft_wrap=False)
        if w["p"] is not None:
            out.print(f"Welch's t-test: t = {w['t']:.2f}, p = {w['p']:.4f}. The paper's finding (two then two "
                      f"drives less than three then one) {'HOLDS' if found.holds else 'DOES NOT HOLD'} here at 5%.",
                      markup=False, soft_wrap=False)
        else:
            out.print("too few runs of a pattern for a test: the finding is not decided", markup=False, soft_wrap=False)
    else:
        out.print("2+2 or 3+1 never happened: the paper's comparison cannot be made in this scene", markup=False, soft_wrap=False)
    closeness(found.closeness)
    out.print(Rule(f"the no-tray baseline over the same {runs} seeds"))
    out.print('"set the table for four": one cup at a time', markup=False, soft_wrap=False)
    against = found.tray_against_plain
    if against is not None:
        p = f", Welch p = {against['p']:.4g}" if against["p"] is not None else ""
        out.print(f"with the tray {against['tray']:.1f} m, without {against['plain']:.1f} m{p}: the tray "
                  f"{'beats' if against['better'] else 'does not beat'} carrying the cups one by one.", markup=False, soft_wrap=False)
    if found.follow_up > 0:
        out.print(Rule(f"follow-up (section 4.2): parameters explored to do better, {found.follow_up} runs each"))
        if found.stored is not None and found.stored_from is not None:
            run3 = found.stored_from
            out.print(f"stored on-tray poses of seed {run3['seed']} ({found.stored_poses} cups on one load, "
                      f"{run3['distance']:.1f} m), tried first on every load:", markup=False, soft_wrap=False)
            table_1(found.stored.rows, paper=False)
        else:
            out.print("no natural run put three cups on one load: no three-cup poses to store", markup=False, soft_wrap=False)
        ways_table(found)
    store = "" if db == DEFAULT_URL else f" --db {db}"   # the commands below fit 80 columns with the default
    out.print(f"wrote {found.plot}; every run's trace is in {db}:", markup=False)
    out.print(f"  semplan query{store} --question failures --exploration {found.natural.key}", markup=False)
    if found.report is not None:
        out.print(f"wrote {found.report}: the natural runs as a web page:", markup=False)
        out.print(f"  semplan report {found.natural.key}{store}", markup=False)


def closeness(c: dict) -> None:
    """How far the figures are from the paper's: the ratio of mean distances, the pattern frequencies
    against the paper's with a chi-square test, and why the distances differ."""
    out.print(Rule("how close to the paper"))
    if c["ratio"] is None:
        out.print("no run reached the goal: nothing to compare", markup=False, soft_wrap=False)
        return
    per = ", ".join(f"{p} {r:.2f}" for p, r in c["ratios"].items())
    out.print(f"mean distance, semplan / the paper: {c['ratio']:.2f} ({c['mean']:.1f} m against "
              f"{c['paper_mean']:.1f} m over all patterns){'; by pattern: ' + per if per else ''}", markup=False, soft_wrap=False)
    shares = ", ".join(f"{f['pattern']} {f['share']:.0%}|{f['paper_share']:.0%}" for f in c["frequencies"])
    out.print(f"patterns, semplan|the paper: {shares}", markup=False, soft_wrap=False)
    if c["p"] is not None:
        out.print(f"chi-square test of the frequencies against the paper's: chi2 = {c['chi2']:.1f}, "
                  f"p = {c['p']:.2g}: they {'differ' if c['p'] < 0.05 else 'do not differ'} at 5%.", markup=False, soft_wrap=False)
    out.print("The paper does not give its world's size (the room, the tables, where cups and tray stand): "
              "the kitchen is semplan's own, so its metres are on their own scale; what carries over is "
              "the order of the patterns, not the distances.", markup=False, soft_wrap=False)


def table_1(rows: list[dict], paper: bool = True) -> None:
    """Distance by tray-load pattern, semplan's runs beside the paper's Table 1."""

    table = Table(title="Table 1: base distance (m) by cups per tray trip" + (", semplan | the paper" if paper else ""))
    table.add_column("pattern", justify="right", no_wrap=True)
    for col in ("Avg", "SD", "Min", "Max", "n") + (("paper: Avg SD Min-Max n",) if paper else ()):
        table.add_column(col, justify="right", no_wrap=True)
    seen = by_pattern(rows)
    patterns = [r["pattern"] for r in seen] + ([p for p in PAPER_TABLE_1 if p not in {r["pattern"] for r in seen}]
                                               if paper else [])
    by = {r["pattern"]: r for r in seen}

    def f(v: float | None) -> str:
        return "-" if v is None else f"{v:.1f}"

    for p in patterns:
        r = by.get(p)
        mine = [f(r["mean"]), f(r["stdev"]), f(r["min"]), f(r["max"]), str(r["count"])] if r else ["-"] * 4 + ["0"]
        paper_row = PAPER_TABLE_1.get(p)
        theirs = [f"{paper_row[0]:.1f} {paper_row[1]:.1f} {paper_row[2]:.1f}-{paper_row[3]:.1f} {paper_row[4]}"
                  if paper_row else "-"]
        table.add_row(p, *mine, *(theirs if paper else []))
    out.print(table)
    failed = sum(1 for r in rows if not r.get("goal_reached"))
    out.print(f"{len(rows)} runs, {len(rows) - failed} reached the goal, {failed} did not", markup=False, soft_wrap=False)


def ways_table(found: Replication) -> None:
    """The ways to set the table, with the best found."""
    table = Table(title="ways to set the table (runs reaching the goal)")
    for col in ("plan", "runs", "goal", "mean (m)", "stdev"):
        table.add_column(col, justify="right")
    for way in found.ways:
        s = way.summary
        table.add_row(way.name, str(way.runs), str(s["count"]), "-" if s["mean"] is None else f"{s['mean']:.1f}",
                      "-" if s["stdev"] is None else f"{s['stdev']:.1f}")
    out.print(table)
    if found.best is not None:
        mean, name = found.best
        out.print(f"best found (goal in at least 90% of its runs, least driving): {name}, {mean:.1f} m", markup=False, soft_wrap=False)
