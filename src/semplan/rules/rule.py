"""Interpretation rules: antecedent, consequent, scope restriction, category, score (section 3.1-3.3).

A scope restriction ``(:@ k1 k2* ...)`` is the path of keys from the top-level semspec to the one the
rule rewrites; ``k*`` stands for zero or more repetitions, and a key matches a path key that is the
same or a GUM sub-concept / sub-relation of it. No scope means anywhere.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from semplan.lisp.types import Keyword
from semplan.semspec.ontology import Ontology
from semplan.semspec.semspec import Semspec

CATEGORIES = ("idiom", "fusion", "execution")


@dataclass(frozen=True)
class ScopeKey:
    key: Keyword
    starred: bool

    def __str__(self) -> str:
        return ":" + self.key.name + ("*" if self.starred else "")


@dataclass(frozen=True)
class Scope:
    """A scope restriction; ``keys`` is empty for "anywhere"."""

    keys: tuple[ScopeKey, ...] = ()

    def __str__(self) -> str:
        return "(:@ " + " ".join(map(str, self.keys)) + ")" if self.keys else "anywhere"

    def matches(self, path: tuple[Keyword, ...], onto: Ontology) -> bool:
        """Does a semspec at ``path`` (keys from the top) lie in this scope?"""
        if not self.keys:
            return True
        keys = self.keys
        # reachable[j]: the first j scope keys can match the path prefix read so far
        reachable = _closure({0}, keys)
        for step in path:
            nxt: set[int] = set()
            for j in reachable:
                if j < len(keys) and onto.is_sub(step, keys[j].key):
                    nxt.add(j if keys[j].starred else j + 1)
            reachable = _closure(nxt, keys)
            if not reachable:
                return False
        return len(keys) in reachable


def _closure(states: set[int], keys: tuple[ScopeKey, ...]) -> set[int]:
    out = set(states)
    stack = list(states)
    while stack:
        j = stack.pop()
        if j < len(keys) and keys[j].starred and j + 1 not in out:
            out.add(j + 1)
            stack.append(j + 1)
    return out


def scope_covers(big: Scope, small: Scope, onto: Ontology) -> bool:
    """Does every path ``small`` matches lie in ``big``? (A subset test of the two key patterns; a path
    key stands for any of its sub-keys, so the most general key is the hardest case to cover.)"""
    if not big.keys:
        return True
    if not small.keys:
        return all(k.starred and k.key.name == "thing" for k in big.keys)
    start = (frozenset(_closure({0}, small.keys)), frozenset(_closure({0}, big.keys)))
    seen = set()
    stack = [start]
    while stack:
        state = stack.pop()
        if state in seen:
            continue
        seen.add(state)
        in_small, in_big = state
        if len(small.keys) in in_small and len(big.keys) not in in_big:
            return False
        for j in in_small:
            if j >= len(small.keys):
                continue
            key = small.keys[j]
            nxt_big = {i if big.keys[i].starred else i + 1 for i in in_big
                       if i < len(big.keys) and onto.is_sub(key.key, big.keys[i].key)}
            stack.append((frozenset(_closure({j if key.starred else j + 1}, small.keys)),
                          frozenset(_closure(nxt_big, big.keys))))
    return True


def compare_scopes(a: Scope, b: Scope, onto: Ontology) -> int:
    """+1 if ``a`` is more specific, -1 if ``b`` is, 0 if equally specific (or incomparable).

    Longer is more specific; at equal length, one whose keys are all sub-concepts of the other's
    (position by position) is more specific; with the same keys, the one without stars is preferred.
    """
    if len(a.keys) != len(b.keys):
        return 1 if len(a.keys) > len(b.keys) else -1
    names_a = [k.key for k in a.keys]
    names_b = [k.key for k in b.keys]
    if names_a != names_b:
        a_sub = all(onto.is_sub(x, y) for x, y in zip(names_a, names_b))
        b_sub = all(onto.is_sub(y, x) for x, y in zip(names_a, names_b))
        if a_sub and not b_sub:
            return 1
        if b_sub and not a_sub:
            return -1
        return 0
    stars_a = any(k.starred for k in a.keys)
    stars_b = any(k.starred for k in b.keys)
    if stars_a != stars_b:
        return 1 if not stars_a else -1
    return 0


@dataclass(eq=False)
class Rule:
    """One interpretation rule, with where it was written. ``id`` is its stable identity (learned
    scores, traces): the ``defrule`` name, or a hash of the rule's text for an anonymous rule, whose
    ``name`` (``file:line``) is only for display."""

    name: str
    category: str
    antecedent: Semspec
    consequent: Semspec
    scope: Scope = field(default_factory=Scope)
    score: float = 0.0
    file: str = "<rules>"
    line: int = 0
    column: int = 0
    index: int = 0
    alternative: bool = False
    source: Any = None
    id: str = ""

    def __post_init__(self) -> None:
        if not self.id:
            self.id = self.name

    @property
    def where(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"

    def __repr__(self) -> str:
        return f"Rule({self.name!r}, {self.category})"
