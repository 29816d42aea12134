"""``semplan run``: a sentence, a semspec through the rules, or a plan-language program, run in a scene."""

from __future__ import annotations

import math
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated

import typer

from semplan.cli.app import app, current_limits
from semplan.cli.common import bad_input, check_writable, err, out, print_json, read_text
from semplan.cli.loading import (
    Source,
    load_rule_base,
    rules_with_scores,
    run_parameters,
    scene_parameters,
    semspec_from,
    source_from,
)
from semplan.cli.options import (
    MAX_SEED,
    LexiconOption,
    NoShippedLexiconOption,
    NoShippedOntologyOption,
    NoShippedRulesOption,
    OntologyOption,
    ParamOption,
    ParamsFileOption,
    ProgramOption,
    RulesOption,
    SceneParamOption,
    SemspecFileOption,
    SentenceArgument,
)
from semplan.cli.printing import print_choice, print_pictures, print_result, print_run, print_trace
from semplan.cli.tree import print_tree
from semplan.cli.words import load_words
from semplan.goals.request import RequestError
from semplan.language.lexicon import Lexicon
from semplan.lisp.printer import to_string
from semplan.lisp.reader import read_located
from semplan.lisp.source import SourceMap
from semplan.pipeline.choice import choose
from semplan.pipeline.projecting import RunResult
from semplan.pipeline.settings import RunSettings
from semplan.pipeline.single import Prepared, parameter_bindings, prepare, project
from semplan.pipeline.worlds import opened_world
from semplan.plan import PlanContext, plan_language, run_forms
from semplan.rules import RuleBase, execute, interpret, print_listing
from semplan.rules.interpreter import knowledge_context
from semplan.world import World
from semplan.world.simulation.display import display_problem


@dataclass(frozen=True)
class Shown:
    """What ``semplan run`` shows of a run besides its result: the rewrite steps, the task tree, JSON
    instead of text, every reading weighed."""

    trace: bool = False
    tree: bool = False
    as_json: bool = False
    explain: bool = False


@app.command("run")
def run_command(
    ctx: typer.Context,
    sentence: SentenceArgument = None,
    file: SemspecFileOption = None,
    program: ProgramOption = None,
    rules: RulesOption = None,
    no_shipped_rules: NoShippedRulesOption = False,
    ontology: OntologyOption = None,
    no_shipped_ontology: NoShippedOntologyOption = False,
    scene: Annotated[str, typer.Option(help="A shipped scene (kitchen), a scene .yaml file, or 'none' "
                                            "(no world: robot plans fail with no-world).")] = "kitchen",
    scene_param: SceneParamOption = None,
    param: ParamOption = None,
    params_file: ParamsFileOption = None,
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
    source = source_from(sentence, file, program)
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
    if sentence is not None and scene == "none":
        raise bad_input("a sentence needs a scene to be understood in (not --scene none)")
    params, preferred = run_parameters(params_file, param)
    settings = RunSettings(seed=seed, params=params, preferred=preferred or None, max_rejections=max_rejections,
                           limits=current_limits(ctx), render=render, gui=gui, speed=speed if gui else 1.0,
                           hold=(hold if hold is not None else -1.0 if sys.stdin.isatty() else 0.0) if gui else 0.0)
    shown = Shown(trace, tree, as_json, explain)
    scene_params = scene_parameters(params_file, scene_param)

    def rule_base() -> RuleBase:
        return load_rule_base(rules, ontology, shipped=not no_shipped_rules, shipped_ontology=not no_shipped_ontology)

    if scene == "none":
        _run_without_world(source, rule_base, max_steps, settings, shown)
        return
    if source.sentence is not None:   # the rules and words first, then the scene they are understood in
        chosen_rules, words = rules_with_scores(rule_base(), scores), load_words(lexicon, not no_shipped_lexicon)
    with opened_world(scene, scene_params, gui=gui, visuals=render is not None, limits=settings.limits) as world:
        if source.sentence is not None:
            projected, extra = _run_sentence(source.sentence, chosen_rules, words, world, seeds, settings, shown)
        else:
            prepared = _prepared(source, rule_base, world, settings, shown)
            projected, extra = _project(world, prepared, settings, shown, listing=prepared.interpretation is not None), {}
    if as_json:
        print_json({**extra, **projected.to_json()})
    else:
        print_run(projected, tree)
        print_pictures(render)
    if not projected.success:
        raise typer.Exit(1)


def _prepared(source: Source, rule_base: Callable[[], RuleBase], world: World, settings: RunSettings,
              shown: Shown) -> Prepared:
    """The program file read, or the semspec file interpreted by the rules, for ``world``'s scene."""
    if source.program is not None:
        read_text(source.program, settings.limits.file_bytes)   # unreadable: exit 2 here
        return prepare(source.program, world.scene)
    base = rule_base()
    prepared = prepare(semspec_from(source.file, base), world.scene, base)
    if shown.trace and prepared.interpretation is not None and not shown.as_json:
        print_trace(prepared.interpretation.steps)
    return prepared


def _project(world: World, prepared: Prepared, settings: RunSettings, shown: Shown, listing: bool) -> RunResult:
    """Check the parameters, print the program's listing (``listing``, not with --json), and project one
    run; a request the scene cannot give is refused."""
    parameter_bindings(settings.params, prepared.parameters)
    if listing and not shown.as_json and prepared.program is not None:
        out.print(print_listing(prepared.program, prepared.prelude), markup=False)
        out.print()
    try:
        return project(prepared, world, settings)
    except RequestError as e:
        raise bad_input(f"refused: {e}") from None


def _run_sentence(sentence: str, rules: RuleBase, words: Lexicon, world: World, seeds: int, settings: RunSettings,
                  shown: Shown) -> tuple[RunResult, dict]:
    """Parse, choose among the readings by projecting each, and project the chosen one; the run and the
    JSON fields that go before it (the sentence and the choice)."""
    choice = choose(sentence, seeds=seeds, rules=rules, lexicon=words, world=world)
    if shown.explain and not shown.as_json:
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
    note = choice.chosen.semspec.get("note") if "note" in choice.chosen.semspec else None
    if note is not None and not shown.as_json:   # what the reader did to the sentence ("read 'teh' as 'the'")
        err.print(f"note: {note}", markup=False)
    projected = _project(world, choice.chosen.program, settings, shown, listing=not shown.explain)
    return projected, {"sentence": sentence, "choice": choice.to_json()}


def _run_without_world(source: Source, rule_base: Callable[[], RuleBase], max_steps: int, settings: RunSettings,
                       shown: Shown) -> None:
    """``--scene none``: interpret and execute with no robot (its plans fail with no-world)."""
    limits, as_json = settings.limits, shown.as_json
    if source.program is not None:
        sources = SourceMap()
        forms = read_located(read_text(source.program, limits.file_bytes), str(source.program), sources,
                             limits.nesting)
        result = run_forms(forms, PlanContext(plan_language(), sources=sources, limits=limits))
        if shown.tree and not as_json:
            print_tree(result.tasks.root.to_json())
        print_result(result, as_json, streamed=False)
        return
    base = rule_base()
    semspec = semspec_from(source.file, base)
    interpretation = interpret(semspec, base, max_steps=max_steps, ctx=knowledge_context(base, limits=limits),
                               max_nodes=limits.semspec_nodes)
    if shown.trace and not as_json:
        print_trace(interpretation.steps)
    if not as_json:
        out.print(print_listing(interpretation.program, base.knowledge), markup=False)
        out.print()
    executed = execute(interpretation.program, base, ctx=knowledge_context(base, limits=limits))
    if shown.tree and not as_json:
        print_tree(executed.tasks.root.to_json())
    print_result(executed, as_json, streamed=False, extra={"program": to_string(interpretation.program)})
