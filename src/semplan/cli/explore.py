"""``semplan explore`` and ``semplan query``: many projected runs, stored and asked about."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn
from rich.table import Table

from semplan.cli.app import app, current_limits
from semplan.cli.common import MAX_SEED, bad_input, check_writable, err, out, print_json, read_text
from semplan.cli.inputs import build_world, parse_assignments, run_parameters
from semplan.cli.interpret import NoShippedRulesOption, RulesOption, load_rule_base
from semplan.cli.learn import choose_or_exit, rules_with_scores
from semplan.cli.store import cell, check_store
from semplan.experiment.exploration import Executor, Exploration, ExploreError, check_workers, explore
from semplan.experiment.params import save_params
from semplan.experiment.plot import plot_exploration
from semplan.experiment.worker import SourceKind, Spec, prepare_spec
from semplan.limits import DEFAULT_LIMITS, Limits
from semplan.lisp.errors import ReadError
from semplan.lisp.printer import to_string
from semplan.lisp.reader import read_all
from semplan.pipeline.single import ProgramError, parameter_bindings
from semplan.rules import InterpretationError, load_rules, shipped_rule_paths
from semplan.semspec import read_semspec
from semplan.traces.store import DEFAULT_URL, StoreError
from semplan.world import SceneError, load_scene


def parse_vary(vary: str | None) -> tuple[str, tuple[str, ...]] | None:
    if vary is None:
        return None
    name, sep, values = vary.partition("=")
    parts = tuple(v.strip() for v in values.split(",") if v.strip())
    if not sep or not name.strip() or not parts:
        raise bad_input(f"--vary {vary!r}: expected NAME=V1,V2,...")
    return name.strip().strip("*"), parts


def spec_from_options(source: Path | None, *, program: Path | None, scene: str, scene_params: dict[str, Any],
                      rules: list[Path] | None, params: dict[str, Any], preferred: dict,
                      text: str | None = None) -> Spec:
    """What to explore, checked here (read errors exit 2 with the file's name) before workers start;
    ``text`` is the semspec's text when it was not read from ``source`` (an instruction's reading)."""
    if text is None:
        if (source is None) == (program is None):
            raise bad_input("give a semspec file (SENTENCE_FILE.semspec) or --program FILE.lisp")
        path = source if source is not None else program
        assert path is not None
        text = read_text(path)
        name = str(path)
    else:
        name = "<reading>"
    kind = SourceKind.SEMSPEC if program is None else SourceKind.PROGRAM
    try:
        if kind == SourceKind.SEMSPEC:
            read_semspec(text, name)
        else:
            read_all(text, name)
    except ReadError as e:
        raise bad_input(e.describe()) from None
    return Spec(text, kind, scene, tuple(sorted(scene_params.items())), tuple(str(r) for r in rules or ()),
                tuple(sorted(params.items())), tuple((k, tuple(tuple(p) for p in v)) for k, v in preferred.items()))




def print_tables(summary: dict[str, Any], param: str | None) -> None:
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
    out.print(f"{summary['runs']} runs, {summary['succeeded']} reached the goal, {summary['errors']} errors",
              markup=False)
    if summary.get("best"):
        b = summary["best"]
        out.print(f"best: {b['param']} = {b['value']} (mean distance {cell(b['mean'])} m over {b['succeeded']} runs)",
                  markup=False)


@dataclass(frozen=True)
class ExploreOptions:
    """How an exploration runs and where it is kept (``semplan explore``'s options, read once; the demo
    builds its own)."""

    runs: int
    seed: int = 0
    vary: tuple[str, tuple[str, ...]] | None = None
    workers: int = 1
    executor: Executor = Executor.LOCAL
    ray_address: str | None = None
    db: str = DEFAULT_URL
    name: str | None = None
    resume: str | None = None
    overwrite: bool = False
    force_workers: bool = False
    limits: Limits = DEFAULT_LIMITS
    quiet: bool = False     # no progress bar


def run_exploration(spec: Spec, options: ExploreOptions) -> Exploration:
    """``explore`` with a progress bar (unless ``options.quiet``); a request that cannot start exits 2."""
    o = options
    kwargs: dict[str, Any] = dict(seed=o.seed, vary=o.vary, workers=o.workers, executor=o.executor,
                                  ray_address=o.ray_address, db=o.db, resume=o.resume, name=o.name,
                                  overwrite=o.overwrite, force_workers=o.force_workers, limits=o.limits)
    try:
        if o.quiet:
            return explore(spec, o.runs, **kwargs)
        columns = (TextColumn("[progress.description]{task.description}"), BarColumn(), MofNCompleteColumn(),
                   TextColumn("{task.fields[rate]} runs/s"), TimeRemainingColumn())
        with Progress(*columns, console=err, transient=False) as bar:
            task = bar.add_task("runs", total=None, rate="-")
            start = time.perf_counter()

            def progress(done: int, total: int) -> None:
                elapsed = time.perf_counter() - start
                bar.update(task, completed=done, total=total, rate=f"{done / elapsed:.1f}" if elapsed > 0 else "-")

            return explore(spec, o.runs, progress=progress, **kwargs)
    except (ExploreError, StoreError) as e:
        raise bad_input(e.describe()) from None


@app.command("explore")
def explore_command(
    ctx: typer.Context,
    source: Annotated[str | None, typer.Argument(help="A semspec file, or an English instruction.")] = None,
    program: Annotated[Path | None, typer.Option("--program", help="Explore a plan-language program instead.")] = None,
    runs: Annotated[int, typer.Option(min=1, max=1_000_000, help="Seeds per parameter value.")] = 20,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="Run i uses seed SEED+i.")] = 0,
    workers: Annotated[int, typer.Option(min=1, help="Worker processes (or Ray actors); at most the cores "
                                                     "unless --force-workers.")] = 1,
    force_workers: Annotated[bool, typer.Option("--force-workers", help="Allow more workers than cores.")] = False,
    executor: Annotated[str, typer.Option(help="local or ray.")] = "local",
    ray_address: Annotated[str | None, typer.Option(help="A Ray cluster's address (default: start a local one).")] = None,
    vary: Annotated[str | None, typer.Option(help="Run every seed for each value: NAME=V1,V2,...")] = None,
    db: Annotated[str, typer.Option(help="SQLAlchemy URL of the trace store.")] = DEFAULT_URL,
    name: Annotated[str | None, typer.Option(help="Name the new exploration (unique in the store).")] = None,
    resume: Annotated[str | None, typer.Option(
        "--resume", metavar="ID|NAME", help="Continue that exploration: run only its seeds missing from the store.")] = None,
    overwrite: Annotated[bool, typer.Option("--overwrite", help="Replace the exploration called --name.")] = False,
    scene: Annotated[str, typer.Option(help="A shipped scene or a scene .yaml file.")] = "kitchen",
    scene_param: Annotated[list[str] | None, typer.Option("--scene-param", help="cups=8 (repeatable).")] = None,
    param: Annotated[list[str] | None, typer.Option("--param", help="Fix a dynamic variable: NAME=VALUE.")] = None,
    params_file: Annotated[Path | None, typer.Option("--params", help="Parameters saved by --save-params.")] = None,
    save_params_file: Annotated[Path | None, typer.Option("--save-params", help="Write the best values here.")] = None,
    rules: RulesOption = None,
    no_shipped_rules: NoShippedRulesOption = False,
    plot: Annotated[Path | None, typer.Option(help="Draw the distance distributions to this PNG.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the summary as JSON.")] = False,
) -> None:
    """Project many seeded runs (and parameter values), store every trace, and summarize them."""

    if executor not in tuple(Executor):
        raise bad_input(f"--executor {executor}: expected local or ray")
    if seed + runs - 1 > MAX_SEED:
        raise bad_input(f"--seed {seed} --runs {runs}: the last seed would pass {MAX_SEED}")
    check_writable(plot, "--plot")
    check_writable(save_params_file, "--save-params")
    check_store(db, name, overwrite)
    try:
        check_workers(workers, executor, force_workers)
    except ExploreError as e:
        raise bad_input(e.describe()) from None
    vary_spec = parse_vary(vary)
    if rules or no_shipped_rules:   # read errors exit 2 and the checks' findings are shown before any run
        load_rule_base(rules, None, shipped=not no_shipped_rules)
        rules = ([] if no_shipped_rules else shipped_rule_paths()) + list(rules or [])
    fixed, preferred = run_parameters(params_file, param)
    fixed = {k: v if isinstance(v, str) else to_string(v) for k, v in fixed.items()}
    scene_params = parse_assignments(scene_param, "--scene-param")
    source_path, text = None, None
    if source is not None:
        path = Path(source)
        if path.exists() or path.suffix == ".semspec":
            source_path = path
        else:  # an instruction: its best reading (projected for a few seeds) is explored
            text = _sentence_semspec(source, scene, scene_params, rules)
    spec = spec_from_options(source_path, program=program, scene=scene, scene_params=scene_params, rules=rules,
                             params=fixed, preferred=preferred, text=text)
    _check_start(spec, vary_spec)
    options = ExploreOptions(runs, seed, vary_spec, workers, Executor(executor), ray_address, db, name, resume, overwrite,
                             force_workers, current_limits(ctx), quiet=as_json)
    exploration = run_exploration(spec, options)
    summary = exploration.summary()
    if save_params_file is not None:
        written = save_params(save_params_file, summary, exploration.rows)
        if not as_json:
            out.print(f"wrote {save_params_file}: params {written['params']}, "
                      f"{len(written['tray_poses'])} tray poses", markup=False)
    if plot is not None:
        plot_exploration(exploration.rows, vary_spec[0] if vary_spec else None, plot,
                         title=f"{summary['runs']} runs, {summary['succeeded']} reached the goal",
                         natural=exploration.natural_rows())
    if as_json:
        print_json(summary)
    else:
        print_tables(summary, vary_spec[0] if vary_spec else None)
        for problem in exploration.errors[:5]:
            err.print(f"error: {problem}", markup=False)
        if plot is not None:
            out.print(f"wrote {plot}", markup=False)
    if exploration.interrupted:
        err.print(f"interrupted: {exploration.ran} runs of this session saved in {db}; "
                  f"--resume {exploration.name or exploration.key} continues", markup=False)
        raise typer.Exit(130)


def _sentence_semspec(sentence: str, scene: str, scene_params: dict, rules: Any) -> str:
    """Choose the reading of ``sentence`` to explore; its semspec text."""
    base = rules_with_scores(load_rules(rules) if rules else None, None)
    world = build_world(scene, scene_params)
    try:
        choice = choose_or_exit(sentence, None, world, base, 5)
    finally:
        world.close()
    if choice.chosen is None:
        raise bad_input(f"no reading of {sentence!r} works: " +
                        "; ".join(f"reading {c.reading}: {c.rejected}" for c in choice.candidates))
    return f"; {sentence}\n{to_string(choice.chosen.semspec)}\n"


def _check_start(spec: Spec, vary: Any) -> None:
    """Bad scenes, semspecs no rule finishes and unknown parameters exit 2 before any worker starts."""

    try:
        scene = load_scene(spec.scene, dict(spec.scene_params))
        prepared = prepare_spec(spec, scene)
        names = dict(spec.params)
        if vary and vary[0] in scene.parameters:   # a scene parameter: every value must give a scene
            for value in vary[1]:
                load_scene(spec.scene, {**dict(spec.scene_params), vary[0]: value})
        elif vary:
            names[vary[0]] = vary[1][0]
        parameter_bindings(names, prepared.parameters)
    except ReadError as e:
        raise bad_input(e.describe()) from None
    except (SceneError, ProgramError) as e:
        raise bad_input(str(e)) from None
    except InterpretationError as e:
        raise bad_input(e.describe()) from None












