"""Unification of rule antecedents with semspecs, and subsumption between antecedents (section 3.1, 3.3).

A ``?variable`` binds the whole value at its place. A semspec pattern without ``...`` matches only
semspecs with exactly its keys; with ``...`` the other keys are kept (per path) for the consequent.
``(k nil)`` means "k absent". A key matches the same key or a GUM sub-concept / sub-relation of it
(exact keys are preferred). A function pattern matches a function object by name and signature only.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from semplan.lisp.builtins import equal
from semplan.lisp.functions import Function, LambdaList
from semplan.lisp.types import NIL, Designator, DottedList, Keyword, KeywordVariable, Symbol, Variable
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


def match(pattern: Semspec, value: Semspec, ontology: Ontology | None = None) -> Match | None:
    """Unify antecedent ``pattern`` with semspec ``value``; ``None`` if they do not unify."""
    m = Match()
    return m if _match(pattern, value, m, (), ontology, general=False) else None


def subsumes(general: Semspec, specific: Semspec, ontology: Ontology | None = None) -> bool:
    """True when every semspec ``specific`` matches is matched by ``general`` (``general`` is less specific)."""
    return _match(general, specific, Match(), (), ontology, general=True)


def _bind(var: Variable, value: Any, m: Match) -> bool:
    old = m.vars.get(var, _UNBOUND)
    if old is _UNBOUND:
        m.vars[var] = value
        return True
    return _same(old, value)


_UNBOUND = object()


def _same(a: Any, b: Any) -> bool:
    if isinstance(a, Semspec | Function | Designator | FunctionPattern) or isinstance(b, Semspec | Function):
        return a == b
    return equal(a, b)


def _match(p: Any, v: Any, m: Match, path: Path, onto: Ontology | None, general: bool) -> bool:
    tp = type(p)
    if tp is Variable:
        return _bind(p, v, m)
    if general and type(v) is Variable:
        return False  # the specific side is more general here
    if tp is KeywordVariable:
        return type(v) is Keyword and _bind(p.variable, Symbol(v.name), m)
    if tp is Semspec:
        return type(v) is Semspec and _match_semspec(p, v, m, path, onto, general)
    if tp is FunctionPattern:
        if general:
            return type(v) is FunctionPattern and _match_signature(p, v.name, v.params, m)
        if type(v) is not Function or v.name is None:
            return False
        if not _match_signature(p, v.name, v.params, m):
            return False
        m.functions[v.name] = v
        return True
    if tp is Designator:
        return type(v) is Designator and _match_designator(p, v, m, path, onto, general)
    if tp is tuple:
        return (type(v) is tuple and len(v) == len(p)
                and all(_match(a, b, m, path, onto, general) for a, b in zip(p, v)))
    if tp is DottedList:
        return (type(v) is DottedList and len(v.items) == len(p.items)
                and all(_match(a, b, m, path, onto, general) for a, b in zip(p.items, v.items))
                and _match(p.tail, v.tail, m, path, onto, general))
    return _same(p, v)


def _match_signature(p: FunctionPattern, name: Any, params: LambdaList, m: Match) -> bool:
    if not _match_name(p.name, name, m):
        return False
    pp = p.params
    if (len(pp.required) != len(params.required) or len(pp.optional) != len(params.optional)
            or len(pp.keys) != len(params.keys) or (pp.rest is None) != (params.rest is None)):
        return False
    pairs = list(zip(pp.required, params.required)) + [(a[0], b[0]) for a, b in zip(pp.optional, params.optional)]
    pairs += [(a[0], b[0]) for a, b in zip(pp.keys, params.keys)]
    if pp.rest is not None:
        pairs.append((pp.rest, params.rest))
    return all(_match_name(a, b, m) for a, b in pairs)


def _match_name(p: Any, v: Any, m: Match) -> bool:
    if type(p) is Variable:
        return _bind(p, v, m)
    return p is v


def _match_designator(p: Designator, v: Designator, m: Match, path: Path, onto: Ontology | None,
                      general: bool) -> bool:
    if p.kind is not v.kind or len(p.properties) != len(v.properties):
        return False
    by_key = {prop[0]: prop for prop in v.properties}
    for prop in p.properties:
        other = by_key.get(prop[0])
        if other is None or len(other) != len(prop):
            return False
        if not all(_match(a, b, m, path, onto, general) for a, b in zip(prop[1:], other[1:])):
            return False
    return True


def find_key(k: Keyword, v: Semspec, taken: set[Keyword], explicit: set[Keyword], onto: Ontology | None
             ) -> Keyword | None:
    """The key of ``v`` that pattern key ``k`` matches: ``k`` itself, else the first GUM sub-key of ``k``
    that no other pattern key names explicitly."""
    if k in v._map and k not in taken:
        return k
    if onto is None:
        return None
    for vk in v._map:
        if vk not in taken and vk not in explicit and onto.is_sub(vk, k):
            return vk
    return None


def _match_semspec(p: Semspec, v: Semspec, m: Match, path: Path, onto: Ontology | None, general: bool) -> bool:
    explicit = set(p._map)
    taken: set[Keyword] = set()
    for k, pv in p._pairs:
        if pv == NIL:  # "k absent"
            if general:
                other = v._map.get(k, _UNBOUND)
                if other is not _UNBOUND and other == NIL:
                    taken.add(k)
                    continue
                if v.open or find_key(k, v, taken, explicit, onto) is not None:
                    return False
                continue
            if find_key(k, v, taken, explicit, onto) is not None:
                return False
            continue
        vk = find_key(k, v, taken, explicit, onto)
        if vk is None:
            return False
        vv = v._map[vk]
        if general and vv == NIL:
            return False
        taken.add(vk)
        if not _match(pv, vv, m, path + (k,), onto, general):
            return False
    rest = tuple((k, x) for k, x in v._pairs if k not in taken and not (general and x == NIL))
    if not p.open:
        return not rest and not (general and v.open)
    if not general:
        m.rests[path] = rest
    return True
