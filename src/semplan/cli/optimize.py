"""``semplan optimize``: search declared parameters (or ``--space`` ranges) of a sentence, a semspec or
a program with Optuna, keep the study in the trace store, write the best values as a parameter file
and confirm them on fresh seeds against the natural runs."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from semplan.cli.app import app, current_limits
from semplan.cli.common import bad_input, check_plot, check_writable, err, out, print_json
from semplan.cli.loading import load_rule_base, run_parameters, scene_parameters, source_from
from semplan.cli.options import (
    MAX_SEED,
    DbOption,
    LexiconOption,
    NoShippedLexiconOption,
    NoShippedRulesOption,
    ProgramOption,
    RulesOption,
    SceneOption,
    SemspecFileOption,
)
from semplan.cli.printing import cell
from semplan.cli.specs import source_spec
from semplan.cli.store import check_store
from semplan.experiment.exploration import Executor, check_workers
from semplan.experiment.optimization import (
    METRICS,
    SAMPLERS,
    Optimization,
    OptimizeOptions,
    optimize,
    parse_space,
    write_best,
)
from semplan.experiment.plot import plot_study
from semplan.lisp.printer import to_string
from semplan.rules import shipped_rule_paths
from semplan.traces.store import DEFAULT_URL
from semplan.world import load_scene


@app.command("optimize")
def optimize_command(
    ctx: typer.Context,
    sentence: Annotated[str | None, typer.Argument(
        help="An English instruction (instead of -f or --program; none with --resume).")] = None,
    file: SemspecFileOption = None,
    program: ProgramOption = None,
    space: Annotated[list[str] | None, typer.Option(
        "--space", help="A parameter to search: NAME=LOW..HIGH, NAME=LOW..HIGH:int, NAME=LOW..HIGH:log or "
                        "NAME=V1,V2,... (repeatable; default: the declared parameters the program reads).")] = None,
    trials: Annotated[int, typer.Option(min=1, max=100_000, help="Finished trials in the study (a resumed or "
                                                                 "shared study counts them all).")] = 20,
    seeds: Annotated[int, typer.Option(min=1, max=100_000, help="Seeds each trial projects.")] = 10,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="Trials use seeds SEED.. SEED+SEEDS-1; the "
                                                                "confirmation the next CONFIRM.")] = 0,
    confirm: Annotated[int, typer.Option(min=0, max=100_000, help="Fresh seeds for the best values against "
                                                                  "the natural runs (0: no confirmation).")] = 20,
    metric: Annotated[str, typer.Option(help=f"Minimized among the runs that did what was asked: "
                                             f"{', '.join(METRICS)}.")] = "distance",
    sampler: Annotated[str, typer.Option(help=f"{', '.join(SAMPLERS)} (auto: CMA-ES when every dimension is a "
                                              f"range, else TPE).")] = "auto",
    name: Annotated[str | None, typer.Option(help="The new study's name (unique in the store).")] = None,
    natural_first: Annotated[bool, typer.Option("--natural-first/--no-natural-first", help=(
        "A new study's first trial is the natural plan (the program's own values), the one to beat."))] = True,
    resume: Annotated[str | None, typer.Option("--resume", metavar="NAME",
                                               help="Continue that study up to --trials finished trials.")] = None,
    workers: Annotated[int, typer.Option(min=1, help="Worker processes (or Ray actors) per trial.")] = 1,
    force_workers: Annotated[bool, typer.Option("--force-workers", help="Allow more workers than cores.")] = False,
    executor: Annotated[str, typer.Option(help="local or ray.")] = "local",
    ray_address: Annotated[str | None, typer.Option(help="A Ray cluster's address.")] = None,
    db: DbOption = DEFAULT_URL,
    scene: SceneOption = "kitchen",
    scene_param: Annotated[list[str] | None, typer.Option("--scene-param", help="cups=8 (repeatable).")] = None,
    param: Annotated[list[str] | None, typer.Option("--param", help="Fix a dynamic variable: NAME=VALUE.")] = None,
    params_file: Annotated[Path | None, typer.Option("--params", help="Fixed parameters from a file.")] = None,
    save_params_file: Annotated[Path, typer.Option("--save-params", help="Write the best values here (a "
                                                   "--params file for run, explore and demo).")] = Path(
        "semplan-best.yaml"),
    rules: RulesOption = None,
    no_shipped_rules: NoShippedRulesOption = False,
    lexicon: LexiconOption = None,
    no_shipped_lexicon: NoShippedLexiconOption = False,
    plot: Annotated[Path | None, typer.Option(help="Draw the optimization history to this PNG.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the outcome as JSON.")] = False,
) -> None:
    """Search parameter values with Optuna (each trial projects SEEDS seeds), store the study beside the
    traces, write the best values and confirm them on fresh seeds against the natural runs."""
    dimensions = [parse_space(s) for s in space or []]   # a bad --space exits 2 before anything runs
    if len({d.name for d in dimensions}) != len(dimensions):
        raise bad_input("--space: each parameter once")
    if executor not in tuple(Executor):
        raise bad_input(f"--executor {executor}: expected local or ray")
    if resume and (name or dimensions):
        raise bad_input("--resume continues a study with its own space: it takes no --name or --space")
    if seed + seeds + confirm - 1 > MAX_SEED:
        raise bad_input(f"--seed {seed}: the last seed would pass {MAX_SEED}")
    check_writable(save_params_file, "--save-params")
    check_plot(plot, "--plot")
    check_store(db)
    check_workers(workers, executor, force_workers)
    spec = None
    if not resume or sentence or file or program:
        source = source_from(sentence, file, program, files_as_sentence=True)
        if rules or no_shipped_rules:
            load_rule_base(rules, None, shipped=not no_shipped_rules)
            rules = ([] if no_shipped_rules else shipped_rule_paths()) + list(rules or [])
        fixed, preferred = run_parameters(params_file, param)
        fixed = {k: v if isinstance(v, str) else to_string(v) for k, v in fixed.items()}
        spec = source_spec(source, lexicon=lexicon, shipped_lexicon=not no_shipped_lexicon, scene=scene,
                           scene_params=scene_parameters(params_file, scene_param), rules=rules, params=fixed,
                           preferred=preferred)
    options = OptimizeOptions(trials, seeds, seed, confirm, metric, sampler, workers=workers,
                              executor=Executor(executor), ray_address=ray_address, db=db,
                              force_workers=force_workers, limits=current_limits(ctx), natural_first=natural_first)
    study = resume or name or f"optimize-{time.strftime('%Y%m%d-%H%M%S')}"
    started = time.perf_counter()
    found = _optimized(spec, dimensions, options, study, bool(resume), quiet=as_json)
    seconds = time.perf_counter() - started
    scene_names = set(load_scene(found.spec.scene, dict(found.spec.scene_params)).parameters) if found.best is not None else set()
    written = write_best(save_params_file, found, scene_names) if found.best is not None else None
    if plot is not None:
        plot_study(found.history, plot, title=f"study {found.name}: {found.metric}")
    if as_json:
        print_json({**found.summary(), "params_file": str(save_params_file) if written else None,
                    "seconds": round(seconds, 1)})
    else:
        _print(found, seconds)
        if written is not None:
            out.print(f"wrote {save_params_file}", markup=False)
        if plot is not None:
            out.print(f"wrote {plot}", markup=False)
    if found.interrupted:
        err.print(f"interrupted: {found.trials} trials of study {found.name} kept in {db}; "
                  f"--resume {found.name} continues", markup=False)
        raise typer.Exit(130)


def _optimized(spec: Any, space: list, options: OptimizeOptions, name: str, resume: bool,
               quiet: bool) -> Optimization:
    """``optimize`` with a progress bar of the trials (and the best so far) on standard error."""
    if quiet:
        return optimize(spec, space, options, name=name, resume=resume)
    columns = (TextColumn("[progress.description]{task.description}"), BarColumn(), MofNCompleteColumn(),
               TextColumn("best {task.fields[best]}"), TimeElapsedColumn())
    bar = Progress(*columns, console=err, transient=False)
    task = None

    def progress(done: int, total: int, best: dict[str, Any] | None) -> None:
        nonlocal task
        if task is None:   # shown once the study is open (a study that cannot be opened shows none)
            bar.start()
            task = bar.add_task(f"trials of {name}", total=total, best="-")
        shown = "-"
        if best is not None:
            s = best["score"]
            shown = f"#{best['number']}: {s['rate']:.0%} asked, {cell(s['mean'])} {options.metric}"
        bar.update(task, completed=min(done, total), total=total, best=shown)

    try:
        return optimize(spec, space, options, name=name, resume=resume, progress=progress)
    finally:
        if task is not None:
            bar.stop()


def _print(found: Optimization, seconds: float) -> None:
    """The study's best values, what they scored, the importances and the confirmation."""
    pruned = sum(1 for t in found.history if t["state"] == "pruned")
    out.print(f"study {found.name}: {found.trials} trials ({pruned} pruned), {found.ran} this time, "
              f"{seconds:.0f} s; space {' '.join(d.text for d in found.space)}", markup=False)
    if found.best is None:
        out.print("no trial finished: nothing to confirm", markup=False)
        return
    s = found.best_score or {}
    if found.best_natural:
        out.print(f"best: trial #{found.best_number}, the natural plan (the program's own values): "
                  f"{s.get('rate', 0):.0%} did what was asked, mean {found.metric} {cell(s.get('mean'))} "
                  f"over {s.get('runs')} seeds; no values tried did better, so there is nothing to confirm",
                  markup=False)
        return
    table = Table(title=f"best values (trial #{found.best_number})")
    for col in ("parameter", "value", "importance"):
        table.add_column(col, justify="right")
    for k, v in found.best.items():
        table.add_row(k, cell(v), cell(found.importances.get(k)))
    out.print(table)
    out.print(f"best: {s.get('rate', 0):.0%} did what was asked, mean {found.metric} {cell(s.get('mean'))} "
              f"over {s.get('runs')} seeds", markup=False)
    c = found.confirmation
    if c is None:
        return
    b, n = c["best"], c["natural"]
    ci = c["ci"]
    out.print(f"confirmed on seeds {c['seeds'][0]}..{c['seeds'][1]}: best {b['rate']:.0%} asked, "
              f"{cell(b['mean'])}; natural {n['rate']:.0%} asked, {cell(n['mean'])}", markup=False)
    out.print(f"best - natural {cell(c['difference'])} {found.metric} "
              f"(95% CI {cell(ci[0]) if ci else '-'} .. {cell(ci[1]) if ci else '-'}), Welch t {cell(c['t'])}, "
              f"p {cell(c['p'], 4)}, Hedges' g {cell(c['hedges_g'])}", markup=False)
