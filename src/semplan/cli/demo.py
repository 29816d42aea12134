"""``semplan demo``: the paper's pipeline on its example sentence."""

from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path
from typing import Annotated

import typer
from rich.rule import Rule
from rich.table import Table

from semplan.cli.app import app
from semplan.cli.common import MAX_SEED, bad_input, check_writable, out
from semplan.cli.eval import plan_language_demo
from semplan.cli.explore import ExploreOptions, run_exploration
from semplan.cli.run import print_run
from semplan.cli.store import check_store
from semplan.experiment.params import best_tray_poses
from semplan.experiment.plot import plot_exploration
from semplan.experiment.report import write_report
from semplan.experiment.stats import PAPER_TABLE_1, by_pattern, contrast, summary, welch
from semplan.experiment.worker import SourceKind, Spec
from semplan.lisp.printer import pretty
from semplan.pipeline.single import prepare, run
from semplan.plan.printing import PLAN_LAYOUT
from semplan.rules import print_listing
from semplan.semspec import read_semspec
from semplan.traces.store import DEFAULT_URL, TraceStore
from semplan.world import Scene, SceneError, World, load_scene

SENTENCE = "set the table for four using the tray"
SEMSPEC = ("[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 4)]) "
           "(:manner . [(:affectingspatialaction . use) (:actee . tray)])]")


@app.command()
def demo(
    runs: Annotated[int, typer.Option(min=1, max=1_000_000, help="Natural runs (the paper ran 340).")] = 340,
    scene: Annotated[str, typer.Option(help="A shipped scene or a scene .yaml file (its goal is the table set).")]
    = "kitchen",
    follow_up: Annotated[int, typer.Option(help="Runs of each follow-up plan (stored tray poses, max-tray-load 2); "
                                                "0: none.")] = 100,
    workers: Annotated[int, typer.Option(min=1, help="Worker processes (at most the cores).")] = 2,
    db: Annotated[str, typer.Option(help="SQLAlchemy URL of the trace store.")] = DEFAULT_URL,
    plot: Annotated[str, typer.Option(help="Where to draw the distributions.")] = "semplan-demo.png",
    report: Annotated[str, typer.Option(help="Where to write the natural runs' HTML report.")] = "semplan-demo.html",
    single: Annotated[bool, typer.Option("--single", help="Instead: interpret, print the program, project one "
                                                          "seeded run and render it.")] = False,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="First seed (with --single: the run's seed).")] = 0,
    render: Annotated[str, typer.Option(help="With --single: prefix of the three pictures.")] = "semplan-demo",
    plan_language: Annotated[bool, typer.Option("--plan-language",
                                                help="Instead, run the plan language's example programs.")] = False,
) -> None:
    """The paper's experiment (section 4.2): RUNS natural runs of "set the table for four using the tray",
    Table 1 beside the paper's, 2+2 against 3+1 with its test, the no-tray baseline, and the follow-up."""
    if plan_language:
        plan_language_demo()
        return
    if not single:
        if runs < 1 or workers < 1 or follow_up < 0:
            raise bad_input("--runs and --workers must be at least 1, --follow-up at least 0")
        try:
            load_scene(scene)
        except SceneError as e:
            raise bad_input(str(e)) from None
        check_writable(Path(report), "--report")
        check_store(db)
        check_writable(Path(plot), "--plot")
        cores = os.cpu_count() or 1
        if workers > cores:
            out.print(f"note: this machine has {cores} core(s): running {cores} worker(s), not {workers}", markup=False)
            workers = cores
        experiment_demo(ExploreOptions(runs, seed, workers=workers, db=db), plot=plot, follow_up=follow_up,
                        scene=scene, report=report)
        return
    semspec = read_semspec(SEMSPEC)
    out.print(Rule(f'"{SENTENCE}"'))
    out.print(pretty(semspec, layout=PLAN_LAYOUT), markup=False)
    world = World(load_scene("kitchen"))
    try:
        prepared = prepare(semspec, world.scene)
        assert prepared.interpretation is not None and prepared.program is not None   # a semspec was interpreted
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


NO_TRAY = "[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 4)])]"


def experiment_demo(options: ExploreOptions, *, plot: str, follow_up: int = 100, scene: str = "kitchen",
                    report: str | None = None) -> None:
    """Section 4.2: ``options.runs`` natural runs of the tray program, Table 1 beside the paper's, 2+2 against 3+1,
    the no-tray baseline over the same seeds, and the follow-up: parameters explored to do better;
    ``report``: where to write the natural runs' HTML page."""
    runs, seed, db = options.runs, options.seed, options.db

    out.print(Rule(f'"{SENTENCE}": {runs} natural runs (seeds {seed}..{seed + runs - 1}, no max-tray-load)'))
    natural = run_exploration(Spec(SEMSPEC, SourceKind.SEMSPEC, scene), options)
    rows = natural.rows
    table_1(rows)
    goal_tables = destination_tables(load_scene(scene))
    arounds = go_arounds_by_pattern(db, natural.key, goal_tables)
    c = contrast(rows)
    sa, sb, w = c["a_summary"], c["b_summary"], c["welch"]
    loads = [int(n) for r in rows if r.get("goal_reached") for n in (r.get("pattern") or "").split("+") if n]
    out.print(f"cups on one load: at most {max(loads, default=0)}; loads of four: {loads.count(4)}", markup=False)
    if arounds:
        out.print("times the base went around " + ", ".join(goal_tables) + ", per run: " +
                  ", ".join(f"{p} {m:.2f}" for p, m in arounds.items()), markup=False)
    out.print(Rule("the paper's comparison: 2+2 against 3+1"))
    if sa["count"] and sb["count"]:
        out.print(f"2+2: {sa['mean']:.1f} m (n={sa['count']}), 3+1: {sb['mean']:.1f} m (n={sb['count']}); "
                  f"3+1 - 2+2 = {c['difference']:+.1f} m (the paper: +2.4 m, 18.0 vs 20.4)", markup=False)
        if w["p"] is not None:
            holds = c["difference"] > 0 and w["p"] < 0.05
            out.print(f"Welch's t-test: t = {w['t']:.2f}, p = {w['p']:.4f}. The paper's finding (two then two "
                      f"drives less than three then one) {'HOLDS' if holds else 'DOES NOT HOLD'} here at 5%.",
                      markup=False)
        else:
            out.print("too few runs of a pattern for a test: the finding is not decided", markup=False)
    else:
        out.print("2+2 or 3+1 never happened: the paper's comparison cannot be made in this scene", markup=False)

    out.print(Rule(f"the no-tray baseline: \"set the table for four\" over the same {runs} seeds"))
    no_tray = run_exploration(Spec(NO_TRAY, SourceKind.SEMSPEC, scene), options)
    tray_d = [r["distance"] for r in rows if r.get("goal_reached")]
    plain_d = [r["distance"] for r in no_tray.rows if r.get("goal_reached")]
    ways = [("the tray, natural", tray_d), ("no tray (one cup at a time)", plain_d)]
    if tray_d and plain_d:
        w2 = welch(tray_d, plain_d)
        better = summary(tray_d)["mean"] < summary(plain_d)["mean"]
        p = f", Welch p = {w2['p']:.4g}" if w2["p"] is not None else ""
        out.print(f"with the tray {summary(tray_d)['mean']:.1f} m, without {summary(plain_d)['mean']:.1f} m{p}: "
                  f"the tray {'beats' if better else 'does not beat'} carrying the cups one by one.", markup=False)

    if follow_up > 0:
        out.print(Rule(f"follow-up (section 4.2): parameters explored to do better, {follow_up} runs each"))
        follow = replace(options, runs=follow_up)
        run3, poses = best_tray_poses(rows)
        if run3 is not None and len(poses) >= 3:
            out.print(f"stored on-tray poses of seed {run3['seed']} ({len(poses)} cups on one load, "
                      f"{run3['distance']:.1f} m), tried first on every load:", markup=False)
            stored = run_exploration(Spec(SEMSPEC, SourceKind.SEMSPEC, scene, preferred=(("tray", tuple(map(tuple, poses))),)),
                                     follow)
            table_1(stored.rows, paper=False)
            ways.append((f"the tray, seed {run3['seed']}'s on-tray poses", _ok(stored.rows)))
        else:
            out.print("no natural run put three cups on one load: no three-cup poses to store", markup=False)
        capped = run_exploration(Spec(SEMSPEC, SourceKind.SEMSPEC, scene, params=(("max-tray-load", "2"),)), follow)
        ways.append(("the tray, max-tray-load 2", _ok(capped.rows)))
        options_table(ways, {"the tray, natural": len(rows), "no tray (one cup at a time)": len(no_tray.rows)},
                      follow_up)
    plot_exploration(rows, None, plot, title=f"{len(rows)} natural runs of \"{SENTENCE}\"", natural=rows)
    out.print(f"wrote {plot}; every run's trace is in {db} (semplan query --db {db} --question failures "
              f"--exploration {natural.key})", markup=False)
    if report:
        written = write_report(natural.key, report, db=db, title=f'semplan demo: {len(rows)} natural runs of "{SENTENCE}"')
        out.print(f"wrote {written}: the natural runs as a web page (semplan report {natural.key} --db {db})",
                  markup=False)


def _ok(rows: list[dict]) -> list[float]:
    return [r["distance"] for r in rows if r.get("goal_reached")]


def table_1(rows: list[dict], paper: bool = True) -> None:
    """Distance by tray-load pattern, semplan's runs beside the paper's Table 1."""

    table = Table(title="Table 1: distance travelled by the robot base (m) vs. cups per tray transfer"
                        + (" — semplan | the paper" if paper else ""))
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
    out.print(f"{len(rows)} runs, {len(rows) - failed} reached the goal, {failed} did not", markup=False)


def options_table(options: list[tuple[str, list[float]]], counts: dict[str, int], follow_up: int) -> None:
    table = Table(title="ways to set the table (runs reaching the goal)")
    for col in ("plan", "runs", "goal", "mean (m)", "stdev"):
        table.add_column(col, justify="right")
    scored = []
    for name, d in options:
        s = summary(d)
        n = counts.get(name, follow_up)
        table.add_row(name, str(n), str(s["count"]), "-" if s["mean"] is None else f"{s['mean']:.1f}",
                      "-" if s["stdev"] is None else f"{s['stdev']:.1f}")
        if s["mean"] is not None and s["count"] >= 0.9 * n:
            scored.append((s["mean"], name))
    out.print(table)
    if scored:
        mean, name = min(scored)
        out.print(f"best found (goal in at least 90% of its runs, least driving): {name}, {mean:.1f} m", markup=False)


def destination_tables(scene: Scene) -> list[str]:
    """The furniture the scene's goal places stand on."""
    return sorted({t for t in (scene.location_support(g.location) for g in scene.goal) if t is not None})


def go_arounds_by_pattern(db: str, key: str, tables: list[str]) -> dict[str, float]:
    """Mean number of go-arounds of ``tables`` per run, by tray pattern (from the stored events)."""

    if not tables:
        return {}
    store = TraceStore(db)
    try:
        names = ", ".join("'" + t.replace("'", "''") + "'" for t in tables)
        _, rows = store.query(
            "SELECT r.pattern, AVG(CAST(e.detail AS FLOAT)) FROM runs r JOIN events e ON e.run_id = r.id "
            f"WHERE e.kind = 'go-around' AND e.object IN ({names}) AND r.goal_reached "
            f"AND r.exploration = '{key}' GROUP BY r.pattern ORDER BY COUNT(*) DESC")
    finally:
        store.close()
    return {p: float(m) for p, m in rows}
