"""``semplan run``: a plan-language program, or a semspec through the rules, run in a scene."""

from __future__ import annotations

import math
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.text import Text

from semplan.cli.app import app, current_limits
from semplan.cli.common import (
    MAX_SEED,
    bad_input,
    check_writable,
    err,
    failure_path,
    out,
    print_json,
    read_text,
    report,
)
from semplan.cli.inputs import build_world, parse_assignments, run_parameters
from semplan.cli.interpret import (
    NoShippedOntologyOption,
    NoShippedRulesOption,
    OntologyOption,
    RulesOption,
    interpret_or_exit,
    load_rule_base,
    print_trace,
    read_semspec_arg,
    warn_semspec,
)
from semplan.cli.learn import choose_or_exit, print_choice, rules_with_scores
from semplan.cli.parse import LexiconOption, NoShippedLexiconOption, lexicon_or_exit
from semplan.cli.tree import print_tree
from semplan.goals.request import RequestError
from semplan.limits import Limits
from semplan.lisp.errors import ReadError
from semplan.lisp.printer import to_string
from semplan.lisp.reader import read_located
from semplan.lisp.source import SourceMap
from semplan.pipeline.projecting import RunResult
from semplan.pipeline.single import ProgramError, parameter_bindings, prepare, run
from semplan.plan import PlanContext, plan_language, run_forms
from semplan.rules import InterpretationError, execute, print_listing
from semplan.rules.interpreter import knowledge_context
from semplan.world import World
from semplan.world.simulation.display import display_problem


@dataclass(frozen=True)
class RunOptions:
    """``semplan run``'s options, read and checked once: where to run, with which parameters, how the
    run is projected and what is shown of it."""

    scene: str
    scene_params: dict[str, Any]
    params: dict[str, Any]
    preferred: dict
    seed: int
    render: str | None
    max_rejections: int
    max_steps: int
    limits: Limits
    live: tuple[float, float] | None = None     # with --gui: (speed, seconds held open afterwards)
    trace: bool = False
    tree: bool = False
    as_json: bool = False
    explain: bool = False
    seeds: int = 5


def project_prepared(world: World, prepared: Any, options: RunOptions, show_listing: bool) -> RunResult:
    """Check the parameters, print the program's listing if asked, and project one run (shown in the
    GUI when ``options.live``)."""
    try:
        parameter_bindings(options.params, prepared.parameters)
    except ProgramError as e:
        raise bad_input(str(e)) from None
    if show_listing:
        out.print(print_listing(prepared.program, prepared.prelude), markup=False)
        out.print()
    live = options.live
    try:
        return run(None, world=world, prepared=prepared, seed=options.seed, params=options.params,
                   render=options.render, max_rejections=options.max_rejections,
                   preferred=options.preferred or None, gui=live is not None, speed=live[0] if live else 1.0,
                   hold=live[1] if live else 0.0, limits=options.limits)
    except RequestError as e:
        raise bad_input(f"refused: {e}") from None


def print_run(run: RunResult, tree: bool = False) -> None:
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
    if asked is not None and asked["unmet"]:
        err.print(f"not done of what was asked: {'; '.join(asked['unmet'])}", markup=False)
    if run.failure is not None:
        err.print(f"failure: {run.failure.describe()}", markup=False)
        err.print(f"    at: {failure_path(run.result)}", markup=False)


@app.command("run")
def run_command(
    ctx: typer.Context,
    sentence: Annotated[str | None, typer.Argument(help="An English instruction (instead of -f or --program).")] = None,
    file: Annotated[Path | None, typer.Option("-f", "--file", help="A semspec to interpret and run.")] = None,
    program: Annotated[Path | None, typer.Option("--program", help="A plan-language program (.lisp) to run.")] = None,
    rules: RulesOption = None,
    no_shipped_rules: NoShippedRulesOption = False,
    ontology: OntologyOption = None,
    no_shipped_ontology: NoShippedOntologyOption = False,
    scene: Annotated[str, typer.Option(help="A shipped scene (kitchen), a scene .yaml file, or 'none' "
                                            "(no world: robot plans fail with no-world).")] = "kitchen",
    scene_param: Annotated[list[str] | None, typer.Option(
        "--scene-param", help="Set a scene parameter, e.g. cups=8 (repeatable).")] = None,
    param: Annotated[list[str] | None, typer.Option(
        "--param", help="Bind a dynamic variable the program reads: max-tray-load=2 sets *max-tray-load* "
                        "(repeatable).")] = None,
    params_file: Annotated[Path | None, typer.Option(
        "--params", help="Parameters and on-tray poses saved by semplan explore --save-params.")] = None,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="Seed of the randomized scene and of every sampler.")] = 0,
    render: Annotated[str | None, typer.Option(help="Write PREFIX-start.png, PREFIX-end.png, PREFIX-top.png.")] = None,
    trace: Annotated[bool, typer.Option("--trace", help="Show every rewrite step.")] = False,
    tree: Annotated[bool, typer.Option("--tree", help="Print the run's task tree: each task's arguments, "
                                                      "status, steps, failures and handlers.")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print the run's figures and task tree as JSON.")] = False,
    max_steps: Annotated[int, typer.Option(min=1, help="Give up interpreting after this many rewrites.")] = 1000,
    max_rejections: Annotated[int, typer.Option(
        min=1, help="Consecutive rejected samples after which a location designator is not resolved.")] = 30,
    explain: Annotated[bool, typer.Option("--explain", help="Show every reading, its program, goal rate and "
                                                            "distance, and why one was chosen.")] = False,
    seeds: Annotated[int, typer.Option(min=1, max=10_000, help="Projections per candidate when choosing among readings.")] = 5,
    scores: Annotated[Path | None, typer.Option(help="Rule score adjustments from semplan learn.")] = None,
    lexicon: LexiconOption = None,
    no_shipped_lexicon: NoShippedLexiconOption = False,
    gui: Annotated[bool, typer.Option("--gui", help="Watch the run in the PyBullet window (needs a display; "
                                                    "without one: xvfb-run -a semplan run ... --gui).")] = False,
    speed: Annotated[float, typer.Option(help="With --gui: 1.0 is real time, 2.0 twice as fast, 0 as fast as "
                                              "it goes.")] = 1.0,
    hold: Annotated[float | None, typer.Option(help="With --gui: seconds the window stays open after the run "
                                                    "(default: until Enter, when run from a terminal).")] = None,
) -> None:
    """Run a sentence, a semspec (-f, interpreted by the rules) or a program (--program) in a scene."""
    if sum(x is not None for x in (sentence, file, program)) != 1:
        raise bad_input("give an instruction, a semspec with -f FILE.semspec or a program with --program FILE.lisp")
    if speed < 0 or not math.isfinite(speed):
        raise bad_input(f"--speed {speed}: expected a number >= 0")
    if hold is not None and not math.isfinite(hold):
        raise bad_input(f"--hold {hold}: expected seconds (a negative number: until Enter)")
    if render is not None:
        check_writable(Path(f"{render}-start.png"), "--render")
    if gui and scene == "none":
        raise bad_input("--gui needs a scene to show (not --scene none)")
    if gui:
        problem = display_problem()
        if problem is not None:
            raise bad_input(problem)
    live = (speed, hold if hold is not None else (-1.0 if sys.stdin.isatty() else 0.0)) if gui else None
    if sentence is not None and scene == "none":
        raise bad_input("a sentence needs a scene to be understood in (not --scene none)")
    params, preferred = run_parameters(params_file, param)
    options = RunOptions(scene, parse_assignments(scene_param, "--scene-param"), params, preferred, seed, render,
                         max_rejections, max_steps, current_limits(ctx), live, trace, tree, as_json, explain, seeds)

    def rule_base() -> Any:
        return load_rule_base(rules, ontology, shipped=not no_shipped_rules,
                              shipped_ontology=not no_shipped_ontology)

    if sentence is not None:
        _run_sentence(sentence, rules_with_scores(rule_base(), scores),
                      lexicon_or_exit(lexicon, not no_shipped_lexicon), options)
    elif scene == "none":
        _run_without_world(file, program, rule_base, options)
    else:
        _run_in_scene(file, program, rule_base, options)


def _run_in_scene(file: Path | None, program: Path | None, rule_base: Callable[[], Any], options: RunOptions) -> None:
    """A semspec (interpreted) or a program, projected in the scene."""
    world = build_world(options.scene, options.scene_params, options.live is not None, options.limits,
                        pictured=options.render is not None)
    try:
        if program is not None:
            read_text(program, options.limits.file_bytes)  # unreadable: exit 2 here
            try:
                prepared = prepare(program, world.scene)
            except ReadError as e:
                raise bad_input(e.describe()) from None
        else:
            base = rule_base()
            semspec = read_semspec_arg(file)
            warn_semspec(semspec, base, str(file))
            try:
                prepared = prepare(semspec, world.scene, base)
            except InterpretationError as e:
                raise bad_input(e.describe()) from None
        if options.trace and prepared.interpretation is not None and not options.as_json:
            print_trace(prepared.interpretation.steps)
        projected = project_prepared(world, prepared, options,
                                     show_listing=prepared.interpretation is not None and not options.as_json)
    finally:
        world.close()
    if options.as_json:
        print_json(projected.to_json())
    else:
        print_run(projected, options.tree)
        if options.render:
            r = options.render
            out.print(f"wrote {r}-start.png, {r}-end.png, {r}-top.png", markup=False)
    if not projected.success:
        raise typer.Exit(1)


def _run_without_world(file: Path | None, program: Path | None, rule_base: Callable[[], Any],
                       options: RunOptions) -> None:
    """``--scene none``: interpret and execute with no robot (its plans fail with no-world)."""
    trace, as_json, tree, limits = options.trace, options.as_json, options.tree, options.limits
    if program is not None:
        sources = SourceMap()
        try:
            forms = read_located(read_text(program, limits.file_bytes), str(program), sources, limits.nesting)
        except ReadError as e:
            raise bad_input(e.describe()) from None
        result = run_forms(forms, PlanContext(plan_language(), sources=sources, limits=limits))
        if tree and not as_json:
            print_tree(result.tasks.root.to_json())
        report(result, as_json, streamed=False)
        return
    base = rule_base()
    semspec = read_semspec_arg(file)
    warn_semspec(semspec, base, str(file))
    result = interpret_or_exit(semspec, base, options.max_steps)
    if trace and not as_json:
        print_trace(result.steps)
    if not as_json:
        out.print(print_listing(result.program, base.knowledge), markup=False)
        out.print()
    executed = execute(result.program, base, ctx=knowledge_context(base, limits=limits))
    if tree and not as_json:
        print_tree(executed.tasks.root.to_json())
    report(executed, as_json, streamed=False, extra={"program": to_string(result.program)})


def _run_sentence(sentence: str, rules: Any, lexicon: Any, options: RunOptions) -> None:
    """Parse, choose among the readings by projecting each, and run the chosen one."""
    world = build_world(options.scene, options.scene_params, options.live is not None, options.limits,
                        pictured=options.render is not None)
    try:
        choice = choose_or_exit(sentence, lexicon, world, rules, options.seeds)
        if options.explain and not options.as_json:
            print_choice(choice)
        if choice.chosen is None and all(c.refused for c in choice.candidates):
            raise bad_input(f"cannot do {sentence!r}: " + "; ".join(
                dict.fromkeys(str(c.refusal) for c in choice.candidates)))
        if choice.chosen is None:
            reasons = "; ".join(f"reading {c.reading}: {c.rejected}" for c in choice.candidates)
            if all(c.program is None for c in choice.candidates):
                raise bad_input(f"no reading of {sentence!r} could be made a program: {reasons}")
            err.print(f"every reading failed: {reasons}", markup=False)
            raise typer.Exit(1)
        projected = project_prepared(world, choice.chosen.program, options,
                                     show_listing=not options.as_json and not options.explain)
    finally:
        world.close()
    if options.as_json:
        print_json({"sentence": sentence, "choice": choice.to_json(), **projected.to_json()})
    else:
        print_run(projected, options.tree)
    if not projected.success:
        raise typer.Exit(1)
