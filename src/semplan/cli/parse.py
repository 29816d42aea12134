"""``semplan parse``, and the lexicon and readings that ``run``, ``learn`` and ``explore`` share (a light
module: it loads no simulator)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from semplan.cli.app import app
from semplan.cli.common import bad_input, current_limits, out, print_json
from semplan.language.lexicon import Lexicon, SentenceError, load_lexicon
from semplan.language.parser import parse
from semplan.lisp.printer import pretty, to_string
from semplan.plan.printing import PLAN_LAYOUT
from semplan.world.scene import SceneError

LexiconOption = Annotated[Path | None, typer.Option("--lexicon", help="A lexicon YAML file extending the shipped one.")]
NoShippedLexiconOption = Annotated[bool, typer.Option(
    "--no-shipped-lexicon", help="Use only the --lexicon file's words, not the shipped English lexicon.")]


def lexicon_or_exit(lexicon_file: Path | None, shipped: bool = True) -> Lexicon:
    """The shipped lexicon extended by (or, ``shipped=False``, replaced with) a lexicon file."""
    if lexicon_file is None and not shipped:
        raise bad_input("--no-shipped-lexicon needs --lexicon FILE.yaml")
    try:
        return load_lexicon(lexicon_file, shipped=shipped)
    except SentenceError as e:
        raise bad_input(e.describe()) from None


def readings_or_exit(sentence: str, lexicon: Lexicon, scene: str = "kitchen", max_readings: int = 64) -> list:
    try:
        return parse(sentence, lexicon=lexicon, scene=scene, max_readings=max_readings)
    except SentenceError as e:
        raise bad_input(e.describe()) from None
    except SceneError as e:
        raise bad_input(str(e)) from None



@app.command("parse")
def parse_command(
    ctx: typer.Context,
    sentence: Annotated[str, typer.Argument(help="An English instruction, e.g. \"set the table for two\".")],
    lexicon: LexiconOption = None,
    no_shipped_lexicon: NoShippedLexiconOption = False,
    scene: Annotated[str, typer.Option(help="The scene whose things' names and aliases the sentence may use.")] = (
        "kitchen"),
    as_json: Annotated[bool, typer.Option("--json", help="Print the readings as a JSON list.")] = False,
) -> None:
    """Parse an English instruction into GUM semspecs: every reading of it."""
    readings = readings_or_exit(sentence, lexicon_or_exit(lexicon, not no_shipped_lexicon), scene,
                                current_limits(ctx).readings)
    if as_json:
        print_json([to_string(r) for r in readings])
        return
    for i, r in enumerate(readings, 1):
        if len(readings) > 1:
            out.print(f"reading {i}:", markup=False)
        out.print(pretty(r, layout=PLAN_LAYOUT), markup=False)
