"""``semplan learn``, and the choosing among readings that ``run`` and ``explore`` share."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import typer
from rich.table import Table
from rich.text import Text

from semplan.cli.app import app
from semplan.cli.common import bad_input, check_writable, err, out, print_json
from semplan.cli.inputs import build_world
from semplan.cli.interpret import NoShippedRulesOption, RulesOption, load_rule_base
from semplan.cli.parse import LexiconOption, NoShippedLexiconOption, lexicon_or_exit
from semplan.language.lexicon import Lexicon, SentenceError, load_lexicon
from semplan.lisp.printer import to_string
from semplan.pipeline.choice import Choice, choose, learn, load_scores, save_scores
from semplan.rules import rules_or_shipped


def rules_with_scores(rules: Any, scores: Path | None) -> Any:
    """The rule base (shipped when ``rules`` is None) with learned score adjustments applied; scores
    that name no rule are reported (their rule was removed or changed since they were learned)."""
    base = rules_or_shipped(rules)
    if scores is not None:
        try:
            base.score_adjustments = load_scores(scores)
        except ValueError as e:
            raise bad_input(str(e)) from None
        for rule_id in base.unmatched_scores():
            err.print(f"warning: {scores}: the score for {rule_id} matches no rule (was it changed or removed?)",
                      markup=False)
    return base


def choose_or_exit(sentence: str, lexicon: Lexicon | None, world: Any, rules: Any, seeds: int) -> Choice:
    try:
        return choose(sentence, seeds=seeds, rules=rules, lexicon=lexicon or load_lexicon(), world=world)
    except SentenceError as e:
        raise bad_input(e.describe()) from None


def print_choice(choice: Choice) -> None:
    """The candidates, best first: semspec, program, goal rate and distance, or why rejected."""
    out.print(Text(f'{len(choice.candidates)} candidate(s) for "{choice.sentence}":', style="bold"))
    for c in choice.candidates:
        mark = "  (chosen)" if c is choice.chosen else ""
        out.print(Text(f"reading {c.reading}{mark}: ", style="bold green" if mark else "bold").append(
            to_string(c.semspec), style=""))
        if c.program is not None:
            out.print(f"    program: {c.summary}", markup=False)
        if c.request is not None:
            out.print(f"    asks: {'; '.join(x.phrase for x in c.request.conditions) or 'nothing'}", markup=False)
        if c.runs:
            dist = f"{c.mean_distance:.1f} m" if c.mean_distance is not None else "-"
            asked = f"asked {c.instruction_rate:.0%}, " if c.instruction_rate is not None else ""
            out.print(f"    {len(c.runs)} projections: {asked}scene goal {c.goal_rate:.0%}, "
                      f"success {c.success_rate:.0%}, distance {dist}", markup=False)
            if c.success_rate and c.unmet:
                out.print(f"    the program succeeds but leaves undone: {'; '.join(c.unmet)}", markup=False)
        if c.rejected:
            out.print(f"    rejected: {c.rejected}", markup=False)
    if choice.chosen is not None:
        out.print(f"chosen: reading {choice.chosen.reading}, {choice.reason}", markup=False)
    else:
        out.print(f"no candidate: {choice.reason}", markup=False)


@app.command("learn")
def learn_command(
    sentences: Annotated[list[str], typer.Argument(help="Instructions to learn from.")],
    runs: Annotated[int, typer.Option(min=1, max=10_000, help="Projections per candidate.")] = 5,
    save_scores_file: Annotated[Path, typer.Option("--save-scores", help="Where to write the scores.")] = Path(
        "semplan-scores.yaml"),
    rules: RulesOption = None,
    no_shipped_rules: NoShippedRulesOption = False,
    scene: Annotated[str, typer.Option(help="A shipped scene or a scene .yaml file.")] = "kitchen",
    lexicon: LexiconOption = None,
    no_shipped_lexicon: NoShippedLexiconOption = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print the scores as JSON.")] = False,
) -> None:
    """Project every candidate program of the sentences and learn rule score adjustments from them
    (keyed by each rule's stable id: its defrule name, or a hash of its text)."""
    check_writable(save_scores_file, "--save-scores")
    base = load_rule_base(rules, None, shipped=not no_shipped_rules)
    words = lexicon_or_exit(lexicon, not no_shipped_lexicon)
    world = build_world(scene, {})
    try:
        choices = [choose_or_exit(s, words, world, base, runs) for s in sentences]
    finally:
        world.close()
    scores = learn(choices)
    save_scores(save_scores_file, scores)
    if as_json:
        print_json({"scores": scores, "choices": [c.to_json() for c in choices]})
        return
    for c in choices:
        print_choice(c)
    table = Table(title=f"score adjustments (written to {save_scores_file})")
    table.add_column("rule")
    table.add_column("adjustment", justify="right")
    for rule, value in scores.items():
        table.add_row(rule, f"{value:+.3f}")
    out.print(table)
