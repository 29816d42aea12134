"""Simulation as the filter of interpretation (sections 1, 3.3, 6): every reading of a sentence (and
every program the rules allow for it) is projected for a few seeds, and the candidates are ranked by
goal rate, then mean distance. A reading whose program cannot be built, or that fails in every
projection, is rejected with its reason. ``learn`` turns such outcomes into rule score adjustments.
"""

from __future__ import annotations

import math
import statistics
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from semplan.goals.request import Request, RequestError, request_for
from semplan.inputs import InputError, load_yaml, read_input
from semplan.language.lexicon import Lexicon, load_lexicon
from semplan.language.parser import parse
from semplan.lisp.printer import to_string
from semplan.outputs import write_text
from semplan.pipeline.projecting import RunResult
from semplan.pipeline.settings import RunSettings
from semplan.pipeline.single import prepared_from, project
from semplan.pipeline.worlds import opened_world
from semplan.plan.program import plan_language
from semplan.rules.interpreter import InterpretationError, interpret_all, knowledge_context
from semplan.rules.listing import reachable_functions
from semplan.rules.rulebase import RuleBase, rules_or_shipped
from semplan.semspec.semspec import Semspec
from semplan.world.simulation.world import World
from semplan.world.spatial.knowledge import SceneKnowledge


@dataclass
class Candidate:
    """One reading (and one of its programs) with how its projections went."""

    reading: int
    semspec: Semspec
    program: Any = None                 # the Prepared program, when it could be built
    rules_used: list[str] = field(default_factory=list)
    runs: list[RunResult] = field(default_factory=list)
    rejected: str | None = None
    request: Request | None = None      # what the reading asks for (None: nothing semplan can check)
    refusal: str | None = None          # what the scene lacks, when it cannot give what the reading asks

    @property
    def refused(self) -> bool:
        return self.refusal is not None

    @property
    def instruction_rate(self) -> float | None:
        """Mean share of the reading's own goal met per run (a run whose plan failed meets none);
        ``None`` when the reading asks for nothing semplan can check."""
        rates = [(r.instruction_rate or 0.0) if r.success else 0.0 for r in self.runs if r.instruction is not None]
        return statistics.fmean(rates) if rates else None

    @property
    def score(self) -> float:
        """What ranks candidates: the instruction's own goal where there is one, else the scene's."""
        rate = self.instruction_rate
        return rate if rate is not None else self.goal_rate

    @property
    def unmet(self) -> list[str]:
        """What successful runs left undone of what the reading asked (empty: every run did it)."""
        return sorted({u for r in self.runs if r.success and r.instruction is not None for u in r.instruction.unmet})

    @property
    def goal_rate(self) -> float:
        """Mean share of the scene's goal reached per run (a failed run reaches none)."""
        if not self.runs:
            return 0.0
        return statistics.fmean(r.goal[0] / r.goal[1] if r.success and r.goal[1] else 0.0 for r in self.runs)

    @property
    def success_rate(self) -> float:
        return statistics.fmean(1.0 if r.success else 0.0 for r in self.runs) if self.runs else 0.0

    @property
    def mean_distance(self) -> float | None:
        ok = [r.metrics.distance for r in self.runs if r.success]
        return statistics.fmean(ok) if ok else None

    @property
    def summary(self) -> str:
        """The program in a line: the function it calls and the functions that one reaches."""
        if self.program is None:
            return "-"
        fn = self.program.program["fn"]
        names = [f.name.name for f in reversed(reachable_functions(fn)) if f.name is not None]
        return " -> ".join(names[:6]) + (" ..." if len(names) > 6 else "")

    def to_json(self) -> dict[str, Any]:
        return {"reading": self.reading, "semspec": to_string(self.semspec), "program": self.summary,
                "rules": self.rules_used, "rejected": self.rejected, "refused": self.refused,
                "request": self.request.to_json() if self.request is not None else None,
                "instruction_rate": self.instruction_rate, "unmet": self.unmet, "goal_rate": self.goal_rate,
                "success_rate": self.success_rate, "mean_distance": self.mean_distance, "runs": len(self.runs)}


@dataclass
class Choice:
    """The candidates of a sentence, ranked, and the one chosen (with why)."""

    sentence: str
    candidates: list[Candidate]
    chosen: Candidate | None
    reason: str

    def to_json(self) -> dict[str, Any]:
        return {"sentence": self.sentence, "chosen": self.chosen.reading if self.chosen else None,
                "reason": self.reason, "candidates": [c.to_json() for c in self.candidates]}


def candidates_for(readings: list[Semspec], world: World, rules: RuleBase, limit: int = 8) -> list[Candidate]:
    """A candidate per reading and per program the rules allow for it (``:alternative`` rules)."""

    out: list[Candidate] = []
    ctx = knowledge_context(rules, knowledge=SceneKnowledge(world.scene))
    language = plan_language(rules.aux_builtins())
    for i, semspec in enumerate(readings, 1):
        try:
            request = request_for(semspec, world)
        except RequestError as e:   # asks for what the scene does not have: refused before any projection
            out.append(Candidate(i, semspec, rejected=f"refused: {e}", refusal=str(e)))
            continue
        try:
            interpretations = interpret_all(semspec, rules, ctx=ctx, limit=limit)
        except InterpretationError as e:
            out.append(Candidate(i, semspec, rejected=f"no program: {e.message}", request=request))
            continue
        for interpretation in interpretations:
            out.append(Candidate(i, semspec, prepared_from(interpretation, rules, language, semspec),
                                 interpretation.rules_used, request=request))
    return out


def project_candidates(candidates: list[Candidate], world: World, seeds: int, first_seed: int = 0) -> None:
    for c in candidates:
        if c.program is None:
            continue
        c.runs = [project(c.program, world, RunSettings(seed=first_seed + s)) for s in range(seeds)]
        if not any(r.success for r in c.runs):
            first = next(r for r in c.runs if not r.success)
            c.rejected = f"fails in every projection ({first.failure.describe()})"


def rank(candidates: list[Candidate]) -> list[Candidate]:
    """What the instruction asked first (its own goal met; the scene's goal where it asks for nothing
    semplan can check), then the scene's goal, then mean distance (shorter first); rejected last."""
    return sorted(candidates, key=lambda c: (c.rejected is not None, -c.score, -c.goal_rate,
                                             c.mean_distance if c.mean_distance is not None else float("inf"),
                                             c.reading))


def choose(sentence: str, *, scene: str | Any = "kitchen", seeds: int = 5, rules: RuleBase | None = None,
           lexicon: Lexicon | None = None, world: World | None = None, first_seed: int = 0) -> Choice:
    """Parse ``sentence``, build and project every candidate, and choose the best one."""

    if world is None:
        with opened_world(scene) as own:
            return choose(sentence, seeds=seeds, rules=rules, lexicon=lexicon, world=own, first_seed=first_seed)
    readings = parse(sentence, lexicon=lexicon, scene=world.scene)
    candidates = candidates_for(readings, world, rules_or_shipped(rules))
    for c in candidates:   # a refusal says a number as the user said it ("six", not "6")
        if c.refusal is not None:
            c.refusal = (lexicon or load_lexicon()).numbers_as_said(c.refusal, sentence)
            c.rejected = f"refused: {c.refusal}"
    if len(candidates) > 1:
        project_candidates(candidates, world, seeds, first_seed)
    ranked = rank(candidates)
    viable = [c for c in ranked if c.rejected is None]
    if not viable:
        return Choice(sentence, ranked, None, "every reading was rejected")
    chosen = viable[0]
    if len(candidates) == 1:
        reason = "the only reading"
    elif len(viable) == 1:
        reason = "the only candidate not rejected"
    else:
        other = viable[1]
        asked = chosen.instruction_rate is not None
        if chosen.score > other.score:
            reason = (f"does more of what was asked ({chosen.score:.0%} against {other.score:.0%})" if asked else
                      f"highest goal rate ({chosen.goal_rate:.0%} against {other.goal_rate:.0%})")
        elif chosen.goal_rate > other.goal_rate:
            reason = f"as much of what was asked, higher scene goal rate ({chosen.goal_rate:.0%} against " \
                     f"{other.goal_rate:.0%})"
        elif asked:
            reason = (f"as much of what was asked ({chosen.score:.0%}), shorter drive "
                      f"({chosen.mean_distance or 0:.1f} m against {other.mean_distance or 0:.1f} m)")
        else:
            reason = (f"same goal rate ({chosen.goal_rate:.0%}), shorter drive "
                      f"({chosen.mean_distance or 0:.1f} m against {other.mean_distance or 0:.1f} m)")
    return Choice(sentence, ranked, chosen, reason + swapped(chosen, ranked))


def swapped(chosen: Candidate, ranked: list[Candidate]) -> str:
    """Why the sentence was not done as it first reads, when another reading was chosen because the
    first (the literal one: its phrases attached where they stand) was rejected; empty otherwise."""
    literal = next((c for c in ranked if c.reading == 1), None)
    if literal is None or chosen.reading == 1 or literal.rejected is None:
        return ""
    return f"; not reading 1, the sentence as it first reads ({to_string(literal.semspec)}): {literal.rejected}"


def learn(choices: list[Choice]) -> dict[str, float]:
    """Score adjustments from how the candidates a rule took part in fared: the difference of their
    scores (the share of what the instruction asked that was met, or the scene's goal rate where it asks
    for nothing semplan can check) with and without the rule (distance breaks even scores, a metre
    costing 0.001)."""
    adjustments: dict[str, list[float]] = {}
    for choice in choices:
        built = [c for c in choice.candidates if c.program is not None]
        if len(built) < 2:
            continue
        rules = {r for c in built for r in c.rules_used}
        for rule in rules:
            with_r = [c for c in built if rule in c.rules_used]
            without = [c for c in built if rule not in c.rules_used]
            if not with_r or not without:
                continue
            delta = statistics.fmean(c.score for c in with_r) - statistics.fmean(c.score for c in without)
            d_with = [c.mean_distance for c in with_r if c.mean_distance is not None]
            d_without = [c.mean_distance for c in without if c.mean_distance is not None]
            if d_with and d_without:
                delta -= 0.001 * (statistics.fmean(d_with) - statistics.fmean(d_without))
            adjustments.setdefault(rule, []).append(delta)
    return {rule: round(statistics.fmean(v), 4) for rule, v in sorted(adjustments.items())}


def held_out(choices: list[Choice], world: World, seeds: int, first_seed: int) -> dict[str, Any]:
    """Whether what was learned holds on other seeds: every candidate of each choice projected again
    for ``seeds`` seeds from ``first_seed`` (disjoint from those it was learned on), ranked again, and
    the learned choice (the candidate ranked first before) compared with the one ranked first now;
    and the score adjustments learned again from those runs beside the first ones (same sign: holds)."""
    learned = learn(choices)
    again: list[Choice] = []
    sentences = []
    for choice in choices:
        fresh = [Candidate(c.reading, c.semspec, c.program, list(c.rules_used), request=c.request,
                           refusal=c.refusal, rejected=c.rejected if c.program is None else None)
                 for c in choice.candidates]
        built = [c for c in fresh if c.program is not None]
        if len(built) > 1:
            project_candidates(fresh, world, seeds, first_seed)
        ranked = rank(fresh)
        again.append(Choice(choice.sentence, ranked, None, ""))
        before = choice.chosen
        now = next((c for c in ranked if c.rejected is None), None)
        entry: dict[str, Any] = {"sentence": choice.sentence, "candidates": len(built),
                                 "learned": _name(before), "held_out": _name(now), "holds": None}
        if len(built) > 1 and before is not None:
            entry["holds"] = now is not None and _key(now) == _key(before)
            entry["learned_score"] = {"score": before.score, "distance": before.mean_distance}
            entry["held_out_scores"] = [{"candidate": _name(c), "score": c.score, "distance": c.mean_distance}
                                        for c in ranked if c.program is not None]
        sentences.append(entry)
    relearned = learn(again)
    rules = {rule: {"learned": v, "held_out": relearned.get(rule),
                    "holds": relearned.get(rule) is not None and (v > 0) == (relearned[rule] > 0) if v else None}
             for rule, v in learned.items()}
    return {"seeds": [first_seed, first_seed + seeds - 1], "sentences": sentences, "rules": rules}


def _key(c: Candidate) -> tuple:
    return (c.reading, tuple(c.rules_used))


def _name(c: Candidate | None) -> str | None:
    """A candidate as a person reads it: its reading and its program's functions."""
    return None if c is None else f"reading {c.reading}: {c.summary}"


def save_scores(path: str | Path, scores: dict[str, float]) -> None:
    write_text(path, yaml.safe_dump({"scores": scores}, sort_keys=True))


def load_scores(path: str | Path) -> dict[str, float]:
    """Rule score adjustments saved by ``semplan learn``."""
    p = Path(path)
    try:
        data = load_yaml(read_input(p), str(p)) or {}
    except InputError as e:
        raise ValueError(f"cannot read scores: {e}") from None
    scores = data.get("scores") if isinstance(data, dict) else None
    if not isinstance(scores, dict) or not all(isinstance(v, int | float) and not isinstance(v, bool)
                                               and math.isfinite(v) for v in scores.values()):
        raise ValueError(f"{p}: expected scores: {{rule name: number}}")
    return {str(k): float(v) for k, v in scores.items()}
