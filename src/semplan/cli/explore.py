"""``semplan explore``: many seeded runs (and parameter values) of a sentence, a semspec or a program,
stored and summarized."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import typer

from semplan.cli.app import app, current_limits
from semplan.cli.common import bad_input, check_plot, check_writable, err, out, print_json
from semplan.cli.loading import (
    load_rule_base,
    run_parameters,
    scene_parameters,
    source_from,
)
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
from semplan.cli.printing import explored, judged, print_summary
from semplan.cli.specs import source_spec
from semplan.cli.store import check_store
from semplan.experiment.exploration import Executor, ExploreOptions, check_workers
from semplan.experiment.keeping import parse_keep_trees
from semplan.experiment.params import save_params
from semplan.experiment.plot import plot_exploration
from semplan.experiment.worker import Spec, prepare_spec
from semplan.lisp.printer import to_string
from semplan.pipeline.single import parameter_bindings
from semplan.rules import shipped_rule_paths
from semplan.traces.store import DEFAULT_URL
from semplan.world import load_scene


def parse_vary(vary: str | None) -> tuple[str, tuple[str, ...]] | None:
    """``--vary NAME=V1,V2,...`` as (name, values); ``None`` when nothing is varied."""
    if vary is None:
        return None
    name, sep, values = vary.partition("=")
    parts = tuple(v.strip() for v in values.split(",") if v.strip())
    if not sep or not name.strip() or not parts:
        raise bad_input(f"--vary {vary!r}: expected NAME=V1,V2,...")
    return name.strip().strip("*"), parts


@app.command("explore")
def explore_command(
    ctx: typer.Context,
    sentence: Annotated[str | None, typer.Argument(
        help="An English instruction (instead of -f or --program; a path to a .semspec file is taken as -f, "
             "to a .lisp file as --program).")] = None,
    file: SemspecFileOption = None,
    program: ProgramOption = None,
    runs: Annotated[int, typer.Option(min=1, max=1_000_000, help="Seeds per parameter value.")] = 20,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="Run i uses seed SEED+i.")] = 0,
    workers: Annotated[int, typer.Option(min=1, help="Worker processes (or Ray actors); at most the cores "
                                                     "unless --force-workers.")] = 1,
    force_workers: Annotated[bool, typer.Option("--force-workers", help="Allow more workers than cores.")] = False,
    executor: Annotated[str, typer.Option(help="local or ray.")] = "local",
    ray_address: Annotated[str | None, typer.Option(help="A Ray cluster's address (default: start a local one).")] = None,
    vary: Annotated[str | None, typer.Option(help="Run every seed for each value: NAME=V1,V2,...")] = None,
    db: DbOption = DEFAULT_URL,
    name: Annotated[str | None, typer.Option(help="Name the new exploration (unique in the store).")] = None,
    resume: Annotated[str | None, typer.Option(
        "--resume", metavar="ID|NAME", help="Continue that exploration: run only its seeds missing from the store.")] = None,
    overwrite: Annotated[bool, typer.Option("--overwrite", help="Replace the exploration called --name.")] = False,
    scene: SceneOption = "kitchen",
    scene_param: Annotated[list[str] | None, typer.Option("--scene-param", help="cups=8 (repeatable).")] = None,
    param: Annotated[list[str] | None, typer.Option("--param", help="Fix a dynamic variable: NAME=VALUE.")] = None,
    params_file: Annotated[Path | None, typer.Option("--params", help="Parameters saved by --save-params.")] = None,
    save_params_file: Annotated[Path | None, typer.Option("--save-params", help="Write the best values here.")] = None,
    rules: RulesOption = None,
    no_shipped_rules: NoShippedRulesOption = False,
    lexicon: LexiconOption = None,
    no_shipped_lexicon: NoShippedLexiconOption = False,
    plot: Annotated[Path | None, typer.Option(help="Draw the distance distributions to this PNG.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the summary as JSON.")] = False,
    keep_trees: Annotated[str | None, typer.Option(
        "--keep-trees", metavar="all|failed|sample:N",
        help="Whose task trees to store: every run's (all, the default), the failed runs' (failed), or the "
             "failed runs' and N others per value (sample:N). Runs and events are always stored.")] = None,
) -> None:
    """Project many seeded runs (and parameter values), store every trace, and summarize them."""
    source = source_from(sentence, file, program, files_as_sentence=True)
    if executor not in tuple(Executor):
        raise bad_input(f"--executor {executor}: expected local or ray")
    if seed + runs - 1 > MAX_SEED:
        raise bad_input(f"--seed {seed} --runs {runs}: the last seed would pass {MAX_SEED}")
    check_plot(plot, "--plot")
    check_writable(save_params_file, "--save-params")
    check_workers(workers, executor, force_workers)
    parse_keep_trees(keep_trees)   # a bad choice exits 2 before any work
    check_store(db, name, overwrite)
    vary_spec = parse_vary(vary)
    if rules or no_shipped_rules:   # read errors exit 2 and the checks' findings are shown before any run
        load_rule_base(rules, None, shipped=not no_shipped_rules)
        rules = ([] if no_shipped_rules else shipped_rule_paths()) + list(rules or [])
    fixed, preferred = run_parameters(params_file, param)
    fixed = {k: v if isinstance(v, str) else to_string(v) for k, v in fixed.items()}
    scene_params = scene_parameters(params_file, scene_param)
    spec = source_spec(source, lexicon=lexicon, shipped_lexicon=not no_shipped_lexicon, scene=scene,
                       scene_params=scene_params, rules=rules, params=fixed, preferred=preferred)
    _check_start(spec, vary_spec)
    options = ExploreOptions(runs, seed, vary_spec, workers, Executor(executor), ray_address, db, name, resume,
                             overwrite, force_workers, current_limits(ctx), keep_trees)
    exploration = explored(spec, options, quiet=as_json)
    summary = exploration.summary()
    if save_params_file is not None:
        written = save_params(save_params_file, summary, exploration.rows)
        if not as_json:
            out.print(f"wrote {save_params_file}: params {written['params']}, "
                      f"{len(written['tray_poses'])} tray poses", markup=False)
    if plot is not None:
        plot_exploration(exploration.rows, vary_spec[0] if vary_spec else None, plot,
                         title=f"{summary['runs']} runs, {judged(summary)}",
                         natural=exploration.natural_rows())
    if as_json:
        print_json(summary)
    else:
        print_summary(summary, vary_spec[0] if vary_spec else None)
        for problem in exploration.errors[:5]:
            err.print(f"error: {problem}", markup=False)
        if plot is not None:
            out.print(f"wrote {plot}", markup=False)
    if exploration.interrupted:
        err.print(f"interrupted: {exploration.ran} runs of this session saved in {db}; "
                  f"--resume {exploration.name or exploration.key} continues", markup=False)
        raise typer.Exit(130)


def _check_start(spec: Spec, vary: Any) -> None:
    """Bad scenes, semspecs no rule finishes and unknown parameters stop here, before any worker starts
    (each a ``SemplanError``: the app prints it and exits 2)."""
    scene = load_scene(spec.scene, dict(spec.scene_params))
    prepared = prepare_spec(spec, scene)
    names = dict(spec.params)
    if vary and vary[0] in scene.parameters:   # a scene parameter: every value must give a scene
        for value in vary[1]:
            load_scene(spec.scene, {**dict(spec.scene_params), vary[0]: value})
    elif vary:
        names[vary[0]] = vary[1][0]
    parameter_bindings(names, prepared.parameters)
