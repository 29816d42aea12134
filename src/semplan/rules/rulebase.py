"""A rule base: rules in file order, indexed by their antecedents' literal keys and values, plus the
knowledge (plan-language functions and Python auxiliary functions) consequents and programs use.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from importlib import resources
from itertools import groupby
from pathlib import Path
from typing import Any

from semplan.inputs import InputError, read_input
from semplan.lisp.errors import ReadError
from semplan.lisp.functions import Builtin
from semplan.lisp.reader import read_located
from semplan.lisp.source import SourceMap
from semplan.lisp.types import NIL, Symbol, Variable
from semplan.rules.loader import declared_keys, load_rule_text, rule_paths
from semplan.rules.rule import Rule, compare_scopes
from semplan.semspec.ontology import Ontology, default_ontology
from semplan.semspec.semspec import Semspec
from semplan.semspec.unify import subsumes

_LITERALS = (Symbol, int, float, str)


def is_literal(value: Any) -> bool:
    """A value a pattern can be indexed by: a symbol, number or string (not a variable or ``...``)."""
    return (isinstance(value, _LITERALS) and type(value) is not Variable and type(value) is not bool) \
        and not (isinstance(value, Symbol) and value.name == "...")


@dataclass(eq=False)
class RuleBase:
    """Rules plus what they need: the ontology, knowledge forms, Python auxiliary functions, learned scores."""

    rules: list[Rule] = field(default_factory=list)
    ontology: Ontology = field(default_factory=default_ontology)
    knowledge: list[Any] = field(default_factory=list)
    aux: dict[str, Callable[..., Any]] = field(default_factory=dict)
    score_adjustments: dict[str, float] = field(default_factory=dict)
    sources: SourceMap = field(default_factory=SourceMap)   # where the rules' and knowledge's code was written
    declared_keys: set[str] = field(default_factory=set)    # non-GUM keys rule files declare

    def __post_init__(self) -> None:
        self._index: dict[str, dict[Any, list[Rule]]] = {}
        self._subsumes: dict[tuple[int, int], bool] = {}
        self._file_rank: dict[str, tuple[bool, int]] = {}
        self.reindex()

    # -- building ----------------------------------------------------------------
    def add(self, rules: Iterable[Rule]) -> None:
        for r in rules:
            r.index = len(self.rules)
            self.rules.append(r)
        self.reindex()

    def reindex(self) -> None:
        """Index each rule under one literal (key, value) of its antecedent, else one key, else 'any';
        rank the rules' files (``file_rank``)."""
        self._file_rank = _file_ranks(self.rules)
        self._index = {}
        frequency: dict[str, int] = {}
        for rule in self.rules:
            for k, v in rule.antecedent.items():
                if v != NIL:
                    frequency[k.name] = frequency.get(k.name, 0) + 1
        for rule in self.rules:
            slot = self._index.setdefault(rule.category, {})
            slot.setdefault(_index_key(rule.antecedent, frequency), []).append(rule)

    def by_category(self, category: str) -> list[Rule]:
        return [r for r in self.rules if r.category == category]

    # -- lookup -------------------------------------------------------------------
    def candidates(self, s: Semspec, category: str) -> list[Rule]:
        """Rules of ``category`` whose index entry fits ``s`` (a superset of the applicable ones)."""
        slot = self._index.get(category)
        if not slot:
            return []
        found: dict[int, Rule] = {}
        for r in slot.get(("any",), ()):
            found[r.index] = r
        onto = self.ontology
        for k, v in s.items():
            for name in onto.ancestors(k):
                for r in slot.get(("key", name), ()):
                    found[r.index] = r
                if is_literal(v):
                    for r in slot.get(("kv", name, v), ()):
                        found[r.index] = r
        # rules whose only indexable pair is "key absent" match semspecs without that key
        for r in slot.get(("absent",), ()):
            found[r.index] = r
        return [found[i] for i in sorted(found)]

    def score(self, rule: Rule) -> float:
        return rule.score + self.score_adjustments.get(rule.id, 0.0)

    def unmatched_scores(self) -> list[str]:
        """Learned score adjustments that name no rule of this base (their rule was removed or changed)."""
        ids = {r.id for r in self.rules}
        return sorted(k for k in self.score_adjustments if k not in ids)

    def more_specific(self, a: Rule, b: Rule) -> bool:
        """Section 3.3: ``a`` is preferred to ``b`` by scope, then by antecedent subsumption."""
        c = compare_scopes(a.scope, b.scope, self.ontology)
        if c:
            return c > 0
        return self._subsumed(b, a) and not self._subsumed(a, b)

    def _subsumed(self, general: Rule, specific: Rule) -> bool:
        key = (id(general), id(specific))
        found = self._subsumes.get(key)
        if found is None:
            found = subsumes(general.antecedent, specific.antecedent, self.ontology)
            self._subsumes[key] = found
        return found

    def best(self, rules: list[Rule]) -> list[Rule]:
        """The applicable rules in preference order: the most specific first (rules no other rule is
        more specific than), ties broken by score, then by file: a rule of a later file overrides one
        of an earlier file (a user's files count as later than the shipped ones, whatever order they
        were given in: ``file_rank``), and within one file the rule written first wins.

        Within a file the first written keeps winning, as before: overriding is what a later file is
        for (a user overrides a shipped rule by writing it in a file of their own), and turning the
        order inside a file around would change which of a file's own tied rules fires, the shipped
        files' included. Tied rules of which one is ``:alternative`` are all followed (the readings
        to choose among), so none overrides another: they keep load order.
        """
        remaining = list(rules)
        ordered: list[Rule] = []
        while remaining:
            top = [r for r in remaining if not any(self.more_specific(o, r) for o in remaining if o is not r)]
            if not top:  # a preference cycle cannot arise from the orders above; stay safe
                top = remaining
            top.sort(key=lambda r: (-self.score(r), r.index))
            for _, group in groupby(top, key=self.score):
                tied = list(group)
                if len(tied) > 1 and not any(r.alternative for r in tied):
                    tied.sort(key=self.file_rank, reverse=True)   # stable: within a file, written order
                ordered.extend(tied)
            remaining = [r for r in remaining if r not in top]
        return ordered

    def file_rank(self, rule: Rule) -> tuple[bool, int]:
        """Where ``rule``'s file stands in the load order, the shipped files before every user file:
        at a tie, a rule of a higher-ranked file overrides one of a lower-ranked file."""
        return self._file_rank.get(rule.file, (True, len(self._file_rank)))

    def overrides(self, a: Rule, b: Rule) -> bool:
        """Does ``a`` win a tie with ``b`` (same specificity and score, neither ``:alternative``) by
        its file coming later (not merely by being written first in the same file)?"""
        return a.file != b.file and self.file_rank(a) > self.file_rank(b)

    def shipped(self, rule: Rule) -> bool:
        """Was ``rule`` loaded from the rules shipped in the package?"""
        return not self.file_rank(rule)[0]

    # -- knowledge --------------------------------------------------------------------
    def aux_builtins(self) -> dict[Symbol, Builtin]:
        return {Symbol(name): Builtin(name, fn) for name, fn in self.aux.items()}


def _file_ranks(rules: list[Rule]) -> dict[str, tuple[bool, int]]:
    """Each rule file's rank: (a user's file, its position among the files in load order)."""
    shipped_dirs = [p.resolve() for p in shipped_rule_paths()]
    ranks: dict[str, tuple[bool, int]] = {}
    for rule in rules:
        if rule.file not in ranks:
            resolved = Path(rule.file).resolve()
            ranks[rule.file] = (not any(resolved.is_relative_to(d) for d in shipped_dirs), len(ranks))
    return ranks


def _index_key(antecedent: Semspec, frequency: dict[str, int]) -> tuple:
    """A literal (key, value) of the antecedent if it has one, else its rarest key."""
    present = [(k, v) for k, v in antecedent.items() if v != NIL]
    for k, v in present:
        if is_literal(v):
            return ("kv", k.name, v)
    if present:
        k = min((k for k, _ in present), key=lambda k: frequency.get(k.name, 0))
        return ("key", k.name)
    if antecedent.items():
        return ("absent",)
    return ("any",)


def rules_or_shipped(rules: RuleBase | None) -> RuleBase:
    """``rules``, or (when none are given) the shipped rules, loaded."""
    return rules if rules is not None else load_rules(shipped_rule_paths())


def shipped_rule_paths() -> list[Path]:
    """The rule directory shipped in the package: the paper's knowledge, transport and language rules."""
    return [Path(str(resources.files("semplan") / "data" / "rules"))]


def load_rules(paths: Iterable[str | Path], ontology: Ontology | None = None,
               aux: dict[str, Callable[..., Any]] | None = None, *, shipped: bool = False) -> RuleBase:
    """Load ``.rules`` and ``.lisp`` files (directories expand to their files, sorted) into a rule base;
    ``shipped=True`` loads the shipped rules first, so that ``paths`` add to them. A file named twice
    loads once.

    Errors are ``ReadError``/``RuleError`` naming file, line and column.
    """
    base = RuleBase(ontology=ontology or default_ontology(), aux=dict(aux or {}))
    rules: list[Rule] = []
    chosen = (shipped_rule_paths() if shipped else []) + list(paths)
    for path in rule_paths(chosen):
        try:
            text = read_input(path)
        except InputError as e:
            raise ReadError.from_input(e) from None
        if path.suffix == ".lisp":
            for form in read_located(text, str(path), base.sources):
                keys = declared_keys(form, lambda message, file=str(path): ReadError(message, file, 1, 1))
                if keys is None:
                    base.knowledge.append(form)
                else:
                    base.declared_keys |= keys
            continue
        loaded = load_rule_text(text, str(path), len(rules), base.sources)
        rules.extend(loaded.rules)
        base.knowledge.extend(loaded.knowledge)
        base.declared_keys |= loaded.declared
    base.add(rules)
    return base


def rules_from_text(text: str, file: str = "<rules>", ontology: Ontology | None = None) -> RuleBase:
    """A rule base from one rule text (handy in tests and notebooks)."""
    sources = SourceMap()
    loaded = load_rule_text(text, file, sources=sources)
    base = RuleBase(ontology=ontology or default_ontology(), knowledge=list(loaded.knowledge), sources=sources,
                    declared_keys=set(loaded.declared))
    base.add(loaded.rules)
    return base


__all__ = ["RuleBase", "load_rules", "rules_from_text", "shipped_rule_paths"]
