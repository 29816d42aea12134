"""``semplan learn``: every candidate program of some sentences projected, and rule score adjustments
learned from how they fared."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from semplan.cli.app import app
from semplan.cli.common import check_writable, out, print_json
from semplan.cli.loading import load_rule_base
from semplan.cli.options import (
    LexiconOption,
    NoShippedLexiconOption,
    NoShippedRulesOption,
    RulesOption,
    SceneOption,
)
from semplan.cli.printing import print_choice
from semplan.cli.words import load_words
from semplan.pipeline.choice import choose, held_out, learn, save_scores
from semplan.pipeline.worlds import opened_world


@app.command("learn")
def learn_command(
    sentences: Annotated[list[str], typer.Argument(help="Instructions to learn from.")],
    runs: Annotated[int, typer.Option(min=1, max=10_000, help="Projections per candidate.")] = 5,
    save_scores_file: Annotated[Path, typer.Option("--save-scores", help="Where to write the scores.")] = Path(
        "semplan-scores.yaml"),
    rules: RulesOption = None,
    no_shipped_rules: NoShippedRulesOption = False,
    scene: SceneOption = "kitchen",
    lexicon: LexiconOption = None,
    no_shipped_lexicon: NoShippedLexiconOption = False,
    holdout: Annotated[int, typer.Option("--holdout", min=0, max=10_000, metavar="K",
                                         help="Then project every candidate for K other seeds and report "
                                              "whether the learned choice still wins (0: no check).")] = 0,
    as_json: Annotated[bool, typer.Option("--json", help="Print the scores as JSON.")] = False,
) -> None:
    """Project every candidate program of the sentences and learn rule score adjustments from them
    (keyed by each rule's stable id: its defrule name, or a hash of its text)."""
    check_writable(save_scores_file, "--save-scores")
    base = load_rule_base(rules, None, shipped=not no_shipped_rules)
    words = load_words(lexicon, not no_shipped_lexicon)
    with opened_world(scene) as world:
        choices = [choose(s, seeds=runs, rules=base, lexicon=words, world=world) for s in sentences]
        checked = held_out(choices, world, holdout, first_seed=runs) if holdout else None
    scores = learn(choices)
    save_scores(save_scores_file, scores)
    if as_json:
        print_json({"scores": scores, "choices": [c.to_json() for c in choices], "holdout": checked})
        return
    for c in choices:
        print_choice(c)
    table = Table(title=f"score adjustments (written to {save_scores_file})")
    table.add_column("rule")
    table.add_column("adjustment", justify="right")
    for rule, value in scores.items():
        table.add_row(rule, f"{value:+.3f}")
    out.print(table)
    if checked is not None:
        print_holdout(checked, runs)


def print_holdout(checked: dict, runs: int) -> None:
    """Whether each learned choice (and each adjustment's sign) holds on the held-out seeds."""
    first, last = checked["seeds"]
    table = Table(title=f"learned on seeds 0..{runs - 1}, checked on seeds {first}..{last}")
    for col in ("sentence", "learned choice", "held-out winner", "holds"):
        table.add_column(col)
    for s in checked["sentences"]:
        holds = "-" if s["holds"] is None else "yes" if s["holds"] else "NO"
        table.add_row(s["sentence"], s["learned"] or "-", s["held_out"] or "-",
                      holds if s["candidates"] > 1 else "- (one candidate)")
    out.print(table)
    for rule, r in checked["rules"].items():
        again = "-" if r["held_out"] is None else f"{r['held_out']:+.3f}"
        verdict = "-" if r["holds"] is None else "holds" if r["holds"] else "DOES NOT HOLD"
        out.print(f"{rule}: learned {r['learned']:+.3f}, held out {again}: {verdict}", markup=False)
