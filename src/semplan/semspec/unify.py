"""Unification of rule antecedents with semspecs, and subsumption between antecedents (section 3.1, 3.3).

A ``?variable`` binds the whole value at its place. A semspec pattern without ``...`` matches only
semspecs with exactly its keys; with ``...`` the other keys are kept (per path) for the consequent.
``(k nil)`` means "k absent". A key matches the same key or, when the semspec has no such key, a GUM
sub-concept / sub-relation of it that no other key of the pattern names. A function pattern matches a
function object by name and signature only.

``match`` (a pattern against a semspec) and ``subsumes`` (a pattern against a pattern: is the first the
less specific?) are two walks. Both search: each step yields every way it can succeed, with bindings
copied, never changed in place, so that when a key has several GUM sub-keys in the semspec and the
first one chosen fails further on, the next is tried.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

from semplan.lisp.functions import Function, LambdaList
from semplan.lisp.types import NIL, Designator, DottedList, Keyword, KeywordVariable, Symbol, Variable, equal
from semplan.semspec.ontology import Ontology
from semplan.semspec.semspec import FunctionPattern, Semspec

Path = tuple[Keyword, ...]


@dataclass
class Match:
    """The result of unifying an antecedent: variable bindings, the ``...`` rests by path, and the
    function objects the antecedent matched (by name, for the closures of new functions)."""

    vars: dict[Variable, Any] = field(default_factory=dict)
    rests: dict[Path, tuple[tuple[Keyword, Any], ...]] = field(default_factory=dict)
    functions: dict[Symbol, Function] = field(default_factory=dict)

    def bound(self, var: Variable, value: Any) -> Match | None:
        """This match with ``var`` bound to ``value`` (a copy), itself if it already is, else ``None``."""
        old = self.vars.get(var, _UNBOUND)
        if old is _UNBOUND:
            return Match({**self.vars, var: value}, self.rests, self.functions)
        return self if _same(old, value) else None

    def with_rest(self, path: Path, rest: tuple[tuple[Keyword, Any], ...]) -> Match:
        return Match(self.vars, {**self.rests, path: rest}, self.functions)

    def with_function(self, fn: Function) -> Match:
        assert fn.name is not None
        return Match(self.vars, self.rests, {**self.functions, fn.name: fn})


_UNBOUND = object()
_ATOMS = frozenset({Symbol, Keyword, int, float, str, bool})   # (a Variable is not: it binds)


def match(pattern: Semspec, value: Semspec, ontology: Ontology | None = None) -> Match | None:
    """Unify antecedent ``pattern`` with semspec ``value``: the first way they unify, else ``None``."""
    if type(pattern) is not Semspec or type(value) is not Semspec:
        return next(_unify(pattern, value, Match(), (), ontology), None)
    if not _has_keys(pattern, value, ontology):
        return None   # most rules fail here, before any search
    return next(_unify_semspec(pattern, value, Match(), (), ontology), None)


def _is_nil(x: Any) -> bool:
    return type(x) is tuple and not x


def _has_keys(p: Semspec, v: Semspec, onto: Ontology | None) -> bool:
    """Does ``v`` have, for every key ``p`` needs, a key it could match?"""
    explicit = p.by_key.keys()
    values = v.by_key
    for k, pv in p.items():
        if _is_nil(pv) or k in values:
            continue
        if onto is None or not any(vk not in explicit and onto.is_sub(vk, k) for vk in values):
            return False
    return True


def subsumes(general: Semspec, specific: Semspec, ontology: Ontology | None = None) -> bool:
    """True when every semspec ``specific`` matches is matched by ``general`` (``general`` is less specific)."""
    return next(_subsume(general, specific, Match(), ontology), None) is not None


def _same(a: Any, b: Any) -> bool:
    if isinstance(a, Semspec | Function | Designator | FunctionPattern) or isinstance(b, Semspec | Function):
        return a == b
    return equal(a, b)


def candidate_keys(k: Keyword, v: Semspec, taken: frozenset[Keyword], explicit: set[Keyword],
                   onto: Ontology | None) -> list[Keyword]:
    """The keys of ``v`` that pattern key ``k`` may match: ``k`` itself if ``v`` has it (and it is not
    taken), else every GUM sub-key of ``k`` in ``v`` (in ``v``'s order) that no other pattern key names
    and none has taken."""
    values = v.by_key
    if k in values and k not in taken:
        return [k]
    if onto is None:
        return []
    return [vk for vk in values if vk not in taken and vk not in explicit and onto.is_sub(vk, k)]


# -- matching: a pattern against a semspec ----------------------------------------------------------

def _unify(p: Any, v: Any, m: Match, path: Path, onto: Ontology | None) -> Iterator[Match]:
    """Every extension of ``m`` under which pattern ``p`` matches value ``v``."""
    tp = type(p)
    if tp is Variable or tp is KeywordVariable:
        bound = _variable(p, v, m)
        if bound is not None:
            yield bound
    elif tp is Semspec:
        if type(v) is Semspec:
            yield from _unify_semspec(p, v, m, path, onto)
    elif tp is FunctionPattern:
        if type(v) is Function and v.name is not None:
            signed = _signature(p, v.name, v.params, m)
            if signed is not None:
                yield signed.with_function(v)
    elif tp is Designator:
        if type(v) is Designator:
            yield from _unify_designator(p, v, m, path, onto)
    elif tp is tuple:
        if type(v) is tuple and len(v) == len(p):
            yield from _unify_all(p, v, m, path, onto)
    elif tp is DottedList:
        if type(v) is DottedList and len(v.items) == len(p.items):
            yield from _unify_all((*p.items, p.tail), (*v.items, v.tail), m, path, onto)
    elif _same(p, v):
        yield m


Walk = Callable[[Any, Any, Match, Path, "Ontology | None"], Iterator[Match]]


def _each(walk: Walk, ps: tuple, vs: tuple, m: Match, path: Path, onto: Ontology | None) -> Iterator[Match]:
    """Every way ``walk`` takes the patterns ``ps`` to the values ``vs``, pairwise, in order."""
    if not ps:
        yield m
        return
    for m1 in walk(ps[0], vs[0], m, path, onto):
        yield from _each(walk, ps[1:], vs[1:], m1, path, onto)


def _variable(p: Variable | KeywordVariable, v: Any, m: Match) -> Match | None:
    """``m`` with ``?x`` bound to ``v``, or ``:?x``'s ``?x`` bound to keyword ``v``'s name; ``None`` if not."""
    if isinstance(p, KeywordVariable):
        return m.bound(p.variable, Symbol(v.name)) if type(v) is Keyword else None
    return m.bound(p, v)


def _unify_all(ps: tuple, vs: tuple, m: Match, path: Path, onto: Ontology | None) -> Iterator[Match]:
    return _each(_unify, ps, vs, m, path, onto)


def _designator_values(p: Designator, v: Designator) -> tuple[tuple, tuple] | None:
    """The property values of ``p`` and of ``v``, key by key, when they have the same kind and keys."""
    if p.kind is not v.kind or len(p.properties) != len(v.properties):
        return None
    by_key = {prop[0]: prop for prop in v.properties}
    ps: list[Any] = []
    vs: list[Any] = []
    for prop in p.properties:
        other = by_key.get(prop[0])
        if other is None or len(other) != len(prop):
            return None
        ps.extend(prop[1:])
        vs.extend(other[1:])
    return tuple(ps), tuple(vs)


def _unify_designator(p: Designator, v: Designator, m: Match, path: Path, onto: Ontology | None
                      ) -> Iterator[Match]:
    values = _designator_values(p, v)
    if values is not None:
        yield from _unify_all(*values, m, path, onto)


def _unify_semspec(p: Semspec, v: Semspec, m: Match, path: Path, onto: Ontology | None) -> Iterator[Match]:
    explicit = set(p.by_key)
    pattern_pairs, value_pairs, values = p.items(), v.items(), v.by_key

    def pairs_from(i: int, m: Match, taken: frozenset[Keyword]) -> Iterator[Match]:
        if i == len(pattern_pairs):
            rest = tuple((k, x) for k, x in value_pairs if k not in taken)
            if not p.open:
                if not rest:
                    yield m
            else:
                yield m.with_rest(path, rest)
            return
        k, pv = pattern_pairs[i]
        keys = candidate_keys(k, v, taken, explicit, onto)
        if _is_nil(pv):   # "k absent"
            if not keys:
                yield from pairs_from(i + 1, m, taken)
            return
        for vk in keys:
            value = values[vk]
            if type(pv) in _ATOMS:   # the common case, decided without a search
                if _same(pv, value):
                    yield from pairs_from(i + 1, m, taken | {vk})
                continue
            for m1 in _unify(pv, value, m, path + (k,), onto):
                yield from pairs_from(i + 1, m1, taken | {vk})

    yield from pairs_from(0, m, frozenset())


def _signature(p: FunctionPattern, name: Any, params: LambdaList, m: Match) -> Match | None:
    """``m`` extended so that pattern ``p`` names a function ``name`` with ``params``, else ``None``."""
    pp = p.params
    if (len(pp.required) != len(params.required) or len(pp.optional) != len(params.optional)
            or len(pp.keys) != len(params.keys) or (pp.rest is None) != (params.rest is None)):
        return None
    pairs = [(p.name, name), *zip(pp.required, params.required)]
    pairs += [(a[0], b[0]) for a, b in zip(pp.optional, params.optional)]
    pairs += [(a[0], b[0]) for a, b in zip(pp.keys, params.keys)]
    if pp.rest is not None:
        pairs.append((pp.rest, params.rest))
    out: Match | None = m
    for a, b in pairs:
        if out is None:
            return None
        out = out.bound(a, b) if type(a) is Variable else (out if a is b else None)
    return out


# -- subsumption: a pattern against a pattern --------------------------------------------------------

def _subsume(g: Any, s: Any, m: Match, onto: Ontology | None) -> Iterator[Match]:
    """Every extension of ``m`` under which pattern ``g`` matches all that pattern ``s`` matches."""
    tg = type(g)
    if tg is not Variable and type(s) is Variable:
        return   # the specific side is more general here
    if tg is Variable or tg is KeywordVariable:
        bound = _variable(g, s, m)
        if bound is not None:
            yield bound
    elif tg is Semspec:
        if type(s) is Semspec:
            yield from _subsume_semspec(g, s, m, onto)
    elif tg is FunctionPattern:
        if type(s) is FunctionPattern:
            signed = _signature(g, s.name, s.params, m)
            if signed is not None:
                yield signed
    elif tg is Designator:
        if type(s) is Designator:
            yield from _subsume_designator(g, s, m, onto)
    elif tg is tuple:
        if type(s) is tuple and len(s) == len(g):
            yield from _subsume_all(g, s, m, onto)
    elif tg is DottedList:
        if type(s) is DottedList and len(s.items) == len(g.items):
            yield from _subsume_all((*g.items, g.tail), (*s.items, s.tail), m, onto)
    elif _same(g, s):
        yield m


def _subsume_all(gs: tuple, ss: tuple, m: Match, onto: Ontology | None) -> Iterator[Match]:
    return _each(lambda g, s, m, _, onto: _subsume(g, s, m, onto), gs, ss, m, (), onto)


def _subsume_designator(g: Designator, s: Designator, m: Match, onto: Ontology | None) -> Iterator[Match]:
    values = _designator_values(g, s)
    if values is not None:
        yield from _subsume_all(*values, m, onto)


def _subsume_semspec(g: Semspec, s: Semspec, m: Match, onto: Ontology | None) -> Iterator[Match]:
    """``g`` subsumes ``s`` key by key: what ``g`` requires, ``s`` requires (no less specifically); what
    ``g`` says is absent, ``s`` says is absent too (or cannot have); a closed ``g`` allows nothing more."""
    explicit = set(g.by_key)
    general_pairs, specific_pairs, specific = g.items(), s.items(), s.by_key

    def pairs_from(i: int, m: Match, taken: frozenset[Keyword]) -> Iterator[Match]:
        if i == len(general_pairs):
            rest = tuple((k, x) for k, x in specific_pairs if k not in taken and x != NIL)
            if g.open or (not rest and not s.open):
                yield m
            return
        k, gv = general_pairs[i]
        if gv == NIL:   # g: "k absent"
            if specific.get(k, _UNBOUND) == NIL:   # s says so too
                yield from pairs_from(i + 1, m, taken | {k})
            elif not s.open and not candidate_keys(k, s, taken, explicit, onto):
                yield from pairs_from(i + 1, m, taken)
            return
        for sk in candidate_keys(k, s, taken, explicit, onto):
            sv = specific[sk]
            if sv == NIL:   # s says absent what g requires
                continue
            for m1 in _subsume(gv, sv, m, onto):
                yield from pairs_from(i + 1, m1, taken | {sk})

    yield from pairs_from(0, m, frozenset())


__all__ = ["Match", "Path", "candidate_keys", "match", "subsumes"]
