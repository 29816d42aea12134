"""The interpreter: rewrite a semspec phase by phase until it is executable (section 3.2, 3.3).

Idiom rules run to fixpoint, then fusion rules, then execution-preparation rules until the top-level
semspec has ``:fn`` and ``:args``. At each step the innermost semspec some rule applies to is rewritten
(children before the semspecs that contain them), by the preferred applicable rule.
"""

from __future__ import annotations

import io
from collections import Counter
from dataclasses import dataclass, field
from typing import Any

from semplan.errors import SemplanError
from semplan.limits import DEFAULT_LIMITS, Limits
from semplan.lisp.errors import Failure
from semplan.lisp.printer import pretty, to_string
from semplan.lisp.types import QUOTE, Keyword, Symbol
from semplan.plan.context import PlanContext
from semplan.plan.printing import PLAN_LAYOUT
from semplan.plan.program import plan_language, run_forms
from semplan.rules.rule import CATEGORIES, Rule
from semplan.rules.rulebase import RuleBase
from semplan.semspec.consequent import ConsequentError, instantiate
from semplan.semspec.semspec import Semspec, semspec_size
from semplan.semspec.unify import Match, match

Locator = tuple[Any, ...]  # keys and list indices from the top-level semspec


SHOWN_VALUES = 2000   # a semspec reached that is larger prints as its beginning


class InterpretationError(SemplanError):
    """No executable semspec could be reached, or the rules did not terminate."""

    def __init__(self, message: str, reached: Semspec | None = None, parts: list[str] | None = None,
                 steps: list[Step] | None = None) -> None:
        self.message = message
        self.reached = reached
        self.parts = parts or []
        self.steps = steps or []
        super().__init__(self.describe())

    def describe(self) -> str:
        out = [self.message]
        if self.reached is not None:
            size = semspec_size(self.reached, SHOWN_VALUES)
            if size > SHOWN_VALUES:   # too big to read: its beginning only
                out.append(f"semspec reached (more than {SHOWN_VALUES} values; its beginning):")
                out.append("  " + to_string(self.reached)[:1500] + " ...")
            else:
                out.append("semspec reached:")
                out.append("  " + pretty(self.reached, 76, PLAN_LAYOUT).replace("\n", "\n  "))
        if self.parts:
            out.append("no rule could interpret:")
            out.extend(f"  {p}" for p in self.parts)
        return "\n".join(out)


@dataclass
class Step:
    """One rewrite: phase, rule (its display name and its stable id), where (path of keys), bindings,
    and the whole semspec after it."""

    phase: str
    rule: str
    path: tuple[str, ...]
    bindings: dict[str, str]
    after: Semspec
    rule_id: str = ""

    def to_json(self, with_semspec: bool = False) -> dict[str, Any]:
        out: dict[str, Any] = {"phase": self.phase, "rule": self.rule, "rule_id": self.rule_id or self.rule,
                               "path": list(self.path), "bindings": self.bindings}
        if with_semspec:
            out["semspec"] = to_string(self.after)
        return out


@dataclass
class Interpretation:
    """The executable program semspec and the trace of rewrites that built it."""

    program: Semspec
    steps: list[Step] = field(default_factory=list)

    @property
    def rules_used(self) -> list[str]:
        """The stable ids of the rules applied, in order (what learned scores are keyed by)."""
        return [s.rule_id or s.rule for s in self.steps]

    def to_json(self) -> dict[str, Any]:
        return {"program": to_string(self.program), "steps": [s.to_json() for s in self.steps]}


def knowledge_context(rules: RuleBase, *, output: Any = None, robot: Any = None,
                      limits: Limits = DEFAULT_LIMITS, knowledge: Any = None) -> PlanContext:
    """A plan context holding the rule base's knowledge (its functions and Python auxiliaries), with
    ``robot`` to act with and ``knowledge`` of the world to ask (``plan.robot``)."""
    ctx = PlanContext(plan_language(rules.aux_builtins()), output=output if output is not None else io.StringIO(),
                      robot=robot, sources=rules.sources, limits=limits, knowledge=knowledge)
    if rules.knowledge:
        result = run_forms(rules.knowledge, ctx)
        if result.failure is not None:
            raise InterpretationError(f"loading the rules' knowledge failed: {result.failure.describe()}")
    return ctx


def interpret(semspec: Semspec, rules: RuleBase, *, max_steps: int = 1000,
              ctx: PlanContext | None = None, max_nodes: int = DEFAULT_LIMITS.semspec_nodes) -> Interpretation:
    """Rewrite ``semspec`` with ``rules`` into an executable semspec (one with ``:fn`` and ``:args``);
    more than ``max_steps`` rewrites, or a semspec grown past ``max_nodes`` values, is an
    ``InterpretationError``."""
    return interpret_all(semspec, rules, max_steps=max_steps, ctx=ctx, limit=1, max_nodes=max_nodes)[0]


def interpret_all(semspec: Semspec, rules: RuleBase, *, max_steps: int = 1000, ctx: PlanContext | None = None,
                  limit: int = 8, max_nodes: int = DEFAULT_LIMITS.semspec_nodes) -> list[Interpretation]:
    """Every program the rules allow: where applicable rules of equal rank (specificity and score) are
    marked ``:alternative``, each of them is followed. At most ``limit`` interpretations; the first is
    what ``interpret`` returns. Raises ``InterpretationError`` when none is executable."""
    ctx = ctx if ctx is not None else knowledge_context(rules)
    evaluate = _evaluator(ctx)
    results: list[Interpretation] = []
    errors: list[InterpretationError] = []
    stack: list[tuple[Semspec, list[Step], int]] = [(semspec, [], 0)]
    while stack and len(results) < limit:
        current, steps, phase_index = stack.pop()
        try:
            outcome = _run_phases(current, steps, phase_index, rules, evaluate, max_steps, max_nodes)
        except InterpretationError as e:
            errors.append(e)
            continue
        if isinstance(outcome, Interpretation):
            results.append(outcome)
            continue
        branches = outcome  # a choice among alternatives: continue each (the first on top of the stack)
        stack.extend(reversed(branches))
    if not results:
        raise errors[0]
    return results


def _run_phases(current: Semspec, steps: list[Step], phase_index: int, rules: RuleBase, evaluate: Any,
                max_steps: int, max_nodes: int) -> Interpretation | list[tuple[Semspec, list[Step], int]]:
    for index in range(phase_index, len(CATEGORIES)):
        phase = CATEGORIES[index]
        if not rules.by_category(phase):
            continue
        while not (phase == "execution" and current.executable):
            found = _find(current, phase, rules)
            if found is None:
                break
            locator, path, options = found
            chosen = _alternatives(options, rules)
            if len(chosen) > 1:
                branches, failed = [], []
                for rule, m in chosen:
                    branch_steps = list(steps)
                    try:
                        after = _apply(current, locator, path, rule, m, phase, branch_steps, evaluate, max_nodes)
                    except InterpretationError as e:
                        failed.append(e)
                        continue
                    branches.append((after, branch_steps, index))
                if not branches:
                    raise failed[0]
                return branches
            rule, m = chosen[0]
            current = _apply(current, locator, path, rule, m, phase, steps, evaluate, max_nodes)
            if len(steps) >= max_steps:
                counts = Counter(s.rule for s in steps[-100:])
                names = ", ".join(f"{n} ({c}x)" for n, c in counts.most_common(5))
                raise InterpretationError(f"no executable semspec after {max_steps} steps; the rules kept "
                                          f"firing: {names}", current, steps=steps)
    if not current.executable:
        raise InterpretationError("no rule sequence produced an executable semspec (one with :fn and :args)",
                                  current, _uninterpreted(current, rules), steps)
    return Interpretation(current, steps)


def _alternatives(options: list[tuple[Rule, Match]], rules: RuleBase) -> list[tuple[Rule, Match]]:
    """The preferred option, or every option of its rank when one of them is marked ``:alternative``."""
    top = options[0][0]
    tied = [(r, m) for r, m in options
            if r is top or (not rules.more_specific(top, r) and not rules.more_specific(r, top)
                            and rules.score(r) == rules.score(top))]
    if len(tied) > 1 and any(r.alternative for r, _ in tied):
        return tied
    return options[:1]


def _apply(current: Semspec, locator: Locator, path: tuple, rule: Rule, m: Match, phase: str, steps: list[Step],
           evaluate: Any, max_nodes: int) -> Semspec:
    """Rewrite the semspec at ``locator`` with ``rule``; the step is appended to ``steps``."""
    try:
        replacement = instantiate(rule.consequent, m, evaluate)
    except (ConsequentError, Failure) as e:
        raise InterpretationError(f"rule {rule.name} ({rule.where}) could not build its consequent: "
                                  f"{getattr(e, 'message', '') or e}", current, steps=steps) from None
    after = _replace(current, locator, replacement)
    if semspec_size(after, max_nodes) > max_nodes:
        raise InterpretationError(f"rule {rule.name} ({rule.where}) grew the semspec past {max_nodes} values "
                                  f"(--limit semspec_nodes=N raises it)", current, steps=steps)
    steps.append(Step(phase, rule.name, tuple(k.name for k in path),
                      {f"?{v.name}": to_string(x) for v, x in m.vars.items()}, after, rule.id))
    return after


def _evaluator(ctx: PlanContext) -> Any:
    def evaluate(form: Any) -> Any:
        form = _literal_symbols(form, ctx)
        return ctx.eval(form)
    return evaluate


def _literal_symbols(form: Any, ctx: PlanContext) -> Any:
    """In ``,(get-obj tableset ?n)`` a symbol bound to nothing (``tableset``) stands for itself."""
    if type(form) is tuple and form and form[0] is not QUOTE:
        head = form[0]
        if isinstance(head, Symbol) and head in ctx.language.special_forms:
            return form
        return (head,) + tuple(_literal_arg(a, ctx) for a in form[1:])
    return form


def _literal_arg(a: Any, ctx: PlanContext) -> Any:
    if type(a) is Symbol and a.name != "t" and not a.is_dynamic and a not in ctx.globals:
        return (QUOTE, a)
    return _literal_symbols(a, ctx)


def subsemspecs(s: Semspec, locator: Locator = (), path: tuple[Keyword, ...] = ()) -> list[tuple]:
    """Every semspec inside ``s`` (children first, then ``s``) with its locator and key path."""
    out: list[tuple] = []
    for k, v in s.items():
        _inner(v, locator + (k,), path + (k,), out)
    out.append((locator, path, s))
    return out


def _inner(v: Any, locator: Locator, path: tuple[Keyword, ...], out: list[tuple]) -> None:
    if type(v) is Semspec:
        out.extend(subsemspecs(v, locator, path))
    elif type(v) is tuple:
        for i, x in enumerate(v):
            _inner(x, locator + (i,), path, out)


def applicable(s: Semspec, path: tuple[Keyword, ...], category: str, rules: RuleBase) -> list[tuple[Rule, Match]]:
    """The rules of ``category`` that apply to ``s`` at ``path``, in preference order, with their matches."""
    found = []
    for rule in rules.candidates(s, category):
        if not rule.scope.matches(path, rules.ontology):
            continue
        m = match(rule.antecedent, s, rules.ontology)
        if m is not None:
            found.append((rule, m))
    if len(found) > 1:
        order = rules.best([r for r, _ in found])
        by_rule = {id(r): (r, m) for r, m in found}
        found = [by_rule[id(r)] for r in order]
    return found


def _find(current: Semspec, phase: str, rules: RuleBase) -> tuple | None:
    """The innermost semspec some rule of ``phase`` applies to: its locator, path and ranked options."""
    for locator, path, s in subsemspecs(current):
        options = applicable(s, path, phase, rules)
        if options:
            return locator, path, options
    return None


def _replace(s: Any, locator: Locator, new: Semspec) -> Any:
    if not locator:
        return new
    head, rest = locator[0], locator[1:]
    if type(s) is Semspec:
        return s.set(head, _replace(s[head], rest, new))
    items = list(s)
    items[head] = _replace(items[head], rest, new)
    return tuple(items)


def _uninterpreted(current: Semspec, rules: RuleBase) -> list[str]:
    parts = []
    for _, path, s in subsemspecs(current):
        if s.executable or all(type(v) is Semspec or hasattr(v, "params") for v in s.values()):
            continue  # executable, or already made of function objects (a fused manner)
        if not any(applicable(s, path, c, rules) for c in CATEGORIES):
            where = " ".join(":" + k.name for k in path) or "top level"
            parts.append(f"{where}: {to_string(s)}")
    return parts


__all__ = ["Interpretation", "InterpretationError", "Step", "applicable", "interpret", "interpret_all",
           "knowledge_context",
           "subsemspecs"]
