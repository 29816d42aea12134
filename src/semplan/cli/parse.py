"""``semplan parse``: every reading of an English instruction, as GUM semspecs (a light command: it
loads no simulator)."""

from __future__ import annotations

from typing import Annotated

import typer

from semplan.cli.app import app
from semplan.cli.common import current_limits, out, print_json
from semplan.cli.options import LexiconOption, NoShippedLexiconOption
from semplan.cli.words import load_words
from semplan.language.parser import parse
from semplan.lisp.printer import pretty, to_string
from semplan.plan.printing import PLAN_LAYOUT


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
    readings = parse(sentence, lexicon=load_words(lexicon, not no_shipped_lexicon), scene=scene,
                     max_readings=current_limits(ctx).readings)
    if as_json:
        print_json([to_string(r) for r in readings])
        return
    for i, r in enumerate(readings, 1):
        if len(readings) > 1:
            out.print(f"reading {i}:", markup=False)
        out.print(pretty(r, layout=PLAN_LAYOUT), markup=False)
