"""``semplan demo``: the paper's pipeline on its example sentence."""

from __future__ import annotations

from typing import Annotated

import typer
from rich.rule import Rule

from semplan.cli.app import app
from semplan.cli.common import out
from semplan.cli.lang import plan_language_demo
from semplan.cli.run import print_run
from semplan.experiment.run import prepare, run
from semplan.lisp.printer import pretty
from semplan.rules import print_listing
from semplan.semspec import read_semspec
from semplan.world import World, load_scene

SENTENCE = "set the table for four using the tray"
SEMSPEC = ("[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 4)]) "
           "(:manner . [(:affectingspatialaction . use) (:actee . tray)])]")


@app.command()
def demo(
    seed: Annotated[int, typer.Option(help="Seed of the projected run.")] = 0,
    render: Annotated[str, typer.Option(help="Prefix of the three pictures written.")] = "semplan-demo",
    plan_language: Annotated[bool, typer.Option("--plan-language",
                                                help="Instead, run the plan language's example programs.")] = False,
) -> None:
    """Interpret "set the table for four using the tray", print the program, project one seeded run."""
    if plan_language:
        plan_language_demo()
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
