"""Checking a rule base before anything runs: every problem a typo or a rule conflict causes, located.

``check_rules`` reports keys that are neither in the ontology nor declared (``(declare-keys :a ...)``),
calls of functions no rule, builtin or knowledge file defines (with "did you mean"), variables used
but never bound, failure types no ``define-failure`` declares, knowledge functions another file defines
again, rules that can never fire because another rule always wins, a user's rule that overrides a
shipped one (it ties it, and a later file wins a tie), and idiom rules whose results re-trigger each
other (a rewrite cycle). ``semplan rules check`` exits 1 on any of them;
``run``, ``interpret`` and ``explore`` print them as warnings and go on.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from semplan.lisp.errors import Failure
from semplan.lisp.evaluator import Language
from semplan.lisp.functions import Function, LambdaList, parse_lambda_list
from semplan.lisp.printer import to_string
from semplan.lisp.scoping import Part, Scoping, sub_forms
from semplan.lisp.source import split_where
from semplan.lisp.types import (
    NIL,
    QUOTE,
    Bracket,
    Designator,
    DottedList,
    Keyword,
    KeywordVariable,
    Symbol,
    T,
    Unquote,
    Variable,
)
from semplan.plan.failures import DEFAULT_HIERARCHY
from semplan.plan.program import plan_language
from semplan.rules.rule import Rule, compare_scopes, scope_covers
from semplan.rules.rulebase import RuleBase, is_literal
from semplan.semspec.ontology import Ontology, normalize
from semplan.semspec.semspec import FunctionPattern, FunctionReference, FunctionTemplate, Semspec
from semplan.semspec.unify import subsumes


@dataclass(frozen=True)
class Problem:
    """One finding: where (``file:line:col``), what kind, and a sentence saying what is wrong."""

    where: str
    kind: str
    message: str
    related: tuple[str, ...] = ()   # the other rules involved (a shadowing rule, the rest of a cycle)

    def __str__(self) -> str:
        return f"{self.where}: {self.message}"

    @property
    def is_note(self) -> bool:
        """Worth saying but not wrong: a user's rule overriding a shipped one is what user files are for."""
        return self.kind in NOTES


KINDS = ("unknown-key", "unknown-function", "unbound-variable", "unknown-failure-type", "redefinition",
         "never-fires", "overrides", "rewrite-cycle")
NOTES = frozenset({"overrides"})   # kinds that are said but make no check fail


def check_rules(base: RuleBase, only: Iterable[str] | None = None, *, language: Language | None = None) -> list[Problem]:
    """Every problem of ``base``, sorted by place; ``only``: report just those in these files.
    ``language``: the one the rules' code runs in (default: the plan language with the base's Python
    auxiliaries); its special forms' declared scoping is what the code is walked by."""
    problems = (_key_problems(base) + _code_problems(base, language) + _redefinitions(base) + _shadow_problems(base)
                + _cycle_problems(base))
    if only is not None:
        files = set(only)
        problems = [p for p in problems if any(_file_of(w) in files for w in (p.where, *p.related))]
    return sorted(set(problems), key=lambda p: (_file_of(p.where), *_line_col(p.where), p.message))


def _file_of(where: str) -> str:
    return split_where(where)[0]


def _line_col(where: str) -> tuple[int, int]:
    return split_where(where)[1:]


# -- keys -------------------------------------------------------------------------------------------


def _key_problems(base: RuleBase) -> list[Problem]:
    onto = base.ontology
    known = set(onto.parents) | base.declared_keys
    out = []
    for rule in base.rules:
        sites = _key_sites(rule.source, base)
        for k in sorted(_keys(rule.antecedent) | _keys(rule.consequent), key=lambda k: k.name):
            if onto.knows(k) or normalize(k.name) in base.declared_keys:
                continue
            where, written = sites.get(k.name, (rule.where, k.name))
            out.append(Problem(where, "unknown-key",
                               f"rule {rule.name}: key :{written} is neither in the ontology nor declared "
                               f"(declare it with (declare-keys :{written})){_near(k.name, known)}"))
        for sk in rule.scope.keys:
            if not onto.knows(sk.key) and normalize(sk.key.name) not in base.declared_keys:
                out.append(Problem(rule.where, "unknown-key", f"rule {rule.name}: scope key :{sk.key.name} "
                                   f"is neither in the ontology nor declared{_near(sk.key.name, known)}"))
    return out


def _keys(s: Any) -> set[Keyword]:
    found: set[Keyword] = set()
    if type(s) is Semspec:
        for k, v in s.items():
            found.add(k)
            found |= _keys(v)
    elif type(s) is tuple:
        for v in s:
            found |= _keys(v)
    return found


def _key_sites(form: Any, base: RuleBase) -> dict[str, tuple[str, str]]:
    """Where each key (by canonical name) of a rule's text is first written, and how it was spelt."""
    out: dict[str, tuple[str, str]] = {}
    stack = [form]
    while stack:
        x = stack.pop()
        items = x.items if type(x) in (Bracket, DottedList) else x if type(x) is tuple else None
        if items is None:
            continue
        if items and type(items[0]) is Keyword:
            where = base.sources.where(x)
            name = normalize(items[0].name)
            if where is not None and name not in out:
                out[name] = (where, items[0].name)
        stack.extend(reversed(items))
        if type(x) is DottedList:
            stack.append(x.tail)
    return out


def _near(name: str, known: Iterable[str]) -> str:
    near = difflib.get_close_matches(name, sorted(set(known) - {name}), n=2, cutoff=0.75)
    return f"; did you mean {' or '.join(near)}?" if near else ""


def semspec_problems(semspec: Semspec, base: RuleBase, where: str = "<semspec>") -> list[Problem]:
    """Keys of a semspec to interpret that neither the ontology nor a rule file declares (a typo there
    otherwise shows only as "no rule sequence produced an executable semspec")."""
    known = set(base.ontology.parents) | base.declared_keys
    return [Problem(where, "unknown-key", f"key :{k.name} is neither in the ontology nor declared by a rule file"
                                          f"{_near(k.name, known)}")
            for k in sorted(_keys(semspec), key=lambda k: k.name)
            if not base.ontology.knows(k) and normalize(k.name) not in base.declared_keys]


# -- code: unknown functions and unbound variables ---------------------------------------------------


@dataclass
class _Known:
    """The names code may use: functions, global variables, failure types; and the special forms, by
    how each reads its sub-forms."""

    functions: set[str]
    variables: set[str]
    special: dict[str, Scoping]
    failures: set[str]

    def define(self, part: Part, name: str) -> None:
        """``name``, written where a form defines a global (``part``), is known from now on."""
        if part is Part.FUNCTION_NAME:
            self.functions.add(name)
        if part in (Part.FUNCTION_NAME, Part.VARIABLE_NAME):
            self.variables.add(name)   # a global (setf of an unbound name makes one)
        elif part is Part.FAILURE_NAME:
            self.failures.add(name)


_DEFINERS = (Part.FUNCTION_NAME, Part.VARIABLE_NAME, Part.FAILURE_NAME)
_BINDERS = (Part.BINDINGS, Part.SEQUENTIAL_BINDINGS)


def _known_names(base: RuleBase, language: Language) -> _Known:
    special = {s.name: form.scoping for s, form in language.special_forms.items()}
    known = _Known({s.name for s in language.builtins}, {s.name for s in language.builtins} | {"t", "nil"},
                   special, {name for name, _ in DEFAULT_HIERARCHY})
    for rule in base.rules:
        for fn in _parts(rule.consequent, FunctionTemplate) + _parts(rule.antecedent, FunctionPattern):
            if type(fn.name) is Symbol:
                known.functions.add(fn.name.name)
                known.variables.add(fn.name.name)
    # definitions anywhere in code (top-level knowledge or nested) define global names
    stack: list[Any] = list(base.knowledge) + [t.body for r in base.rules for t in _parts(r.consequent, FunctionTemplate)]
    while stack:
        x = stack.pop()
        if type(x) is not tuple or not x:
            continue
        scoping = special.get(x[0].name) if type(x[0]) is Symbol else None
        if scoping is not None and scoping.applies(x):
            for part, sub in sub_forms(scoping, x):
                if part in _DEFINERS and type(sub) is Symbol:
                    known.define(part, sub.name)
                elif part in _BINDERS and type(sub) is tuple:
                    for name in _bound_names(sub):   # a special variable bound anywhere is read elsewhere
                        if name.is_dynamic:
                            known.variables.add(name.name)
        stack.extend(x)
    return known


def _bound_names(bindings: tuple) -> list[Symbol]:
    """The names a ``((name value) ...)`` list binds (a bare ``name`` too)."""
    out = []
    for b in bindings:
        name = b if type(b) is Symbol else b[0] if type(b) is tuple and b else None
        if type(name) is Symbol:
            out.append(name)
    return out


def _parts(x: Any, kind: type) -> list[Any]:
    """The values of type ``kind`` inside a pattern or template (through semspecs and lists)."""
    out: list[Any] = []
    if type(x) is kind:
        out.append(x)
    elif type(x) is Semspec:
        for v in x.values():
            out.extend(_parts(v, kind))
    elif type(x) is tuple:
        for v in x:
            out.extend(_parts(v, kind))
    return out


def _code_problems(base: RuleBase, language: Language | None) -> list[Problem]:
    known = _known_names(base, language if language is not None else plan_language(base.aux_builtins()))
    out: list[Problem] = []
    for form in base.knowledge:
        _Walk(known, base, None, out).form(form, frozenset(), base.sources.where(form) or "<knowledge>")
    for rule in base.rules:
        walk = _Walk(known, base, rule, out)
        walk.consequent(rule.consequent)
    return out


def _lambda_list(source: Any) -> LambdaList | None:
    """``source`` parsed as a lambda list, or ``None`` when it is not one (the evaluator reports that)."""
    if type(source) is not tuple:
        return None
    try:
        return parse_lambda_list(source, "check")
    except Failure:
        return None


class _Walk:
    """A walk over code that knows which names each form binds (the plan language's binding forms)."""

    def __init__(self, known: _Known, base: RuleBase, rule: Rule | None, out: list[Problem]) -> None:
        self.known = known
        self.base = base
        self.rule = rule
        self.out = out
        self.where_fallback = rule.where if rule is not None else "<knowledge>"

    def report(self, form: Any, kind: str, message: str, name: str, near_pool: Iterable[str], where: str) -> None:
        located = self.base.sources.where(form) or where
        owner = f"rule {self.rule.name}: " if self.rule is not None else ""
        self.out.append(Problem(located, kind, f"{owner}{message}{_near(name, near_pool)}"))

    # -- consequents: the code inside function objects and ,expr
    def consequent(self, x: Any) -> None:
        t = type(x)
        if t is FunctionTemplate:
            params = self.params(x.params)
            self.body(x.body, frozenset(params), self.base.sources.where(x.form) or self.where_fallback)
        elif t is FunctionReference:
            if type(x.name) is Symbol and x.name.name not in self.known.functions:
                self.report(None, "unknown-function", f"(function {x.name.name}) names no function",
                            x.name.name, self.known.functions, self.base.sources.find(x.name.name, self.where_fallback))
        elif t is Unquote:
            self.unquoted(x.expr, self.where_fallback)
        elif t is Semspec:
            for v in x.values():
                self.consequent(v)
        elif t is tuple:
            for v in x:
                self.consequent(v)
        elif t is Designator:
            for p in x.properties:
                for v in p[1:]:
                    self.consequent(v)

    def unquoted(self, form: Any, where: str) -> None:
        """``,expr``: a call whose bare-symbol arguments stand for themselves (``tableset``)."""
        if type(form) is tuple and form and form[0] is not QUOTE:
            head = form[0]
            if type(head) is Symbol and head.name in self.known.special:
                self.form(form, frozenset(), where)
                return
            self.call_head(form, head, frozenset(), where)
            for a in form[1:]:
                if type(a) is tuple:
                    self.unquoted(a, where)

    def params(self, source: Any) -> list[str]:
        ll = _lambda_list(source)
        if ll is None:
            return []
        return [n.name for n in ll.names if isinstance(n, Symbol)]

    def lambda_list(self, source: Any, scope: frozenset[str], where: str) -> frozenset[str]:
        """A lambda list's defaults checked as a call binds them (each sees the parameters before it:
        required, optional, rest, then keys); the scope with every parameter bound."""
        ll = _lambda_list(source)
        if ll is None:
            return scope
        inner = set(scope) | {n.name for n in ll.required if isinstance(n, Symbol)}
        for name, default in ll.optional:
            self.form(default, frozenset(inner), where)
            inner.add(name.name)
        if ll.rest is not None:
            inner.add(ll.rest.name)
        for name, default in ll.keys:
            self.form(default, frozenset(inner), where)
            inner.add(name.name)
        return frozenset(inner)

    def body(self, forms: tuple, scope: frozenset[str], where: str) -> None:
        for f in forms:
            self.form(f, scope, where)

    # -- plan-language code
    def form(self, x: Any, scope: frozenset[str], where: str) -> None:
        t = type(x)
        if t is Symbol:
            self.symbol(x, scope, where)
            return
        if t is not tuple or not x:
            return
        here = self.base.sources.where(x) or where
        head = x[0]
        if type(head) is not Symbol:
            if type(head) is tuple:
                self.form(head, scope, here)
            for a in x[1:]:
                self.form(a, scope, here)
            return
        scoping = self.known.special.get(head.name) if head.name not in scope else None
        if scoping is None or not scoping.applies(x):
            self.call_head(x, head, scope, here)
            for a in x[1:]:
                self.form(a, scope, here)
            return
        self.special(scoping, x, scope, here)

    def special(self, scoping: Scoping, x: tuple, scope: frozenset[str], here: str) -> None:
        """A special form, walked by the roles its declaration gives its sub-forms: a binding part
        (parameters, bindings, a loop variable) binds its names in the sub-forms after it."""
        for part, sub in sub_forms(scoping, x):
            scope = self.part(part, sub, x, scope, here)

    def part(self, part: Part, sub: Any, x: tuple, scope: frozenset[str], here: str) -> frozenset[str]:
        """Check one sub-form ``sub`` of the special form ``x`` by its role; the scope after it."""
        if part is Part.CODE:
            self.form(sub, scope, here)
        elif part is Part.FUNCTION:
            if type(sub) is not Symbol:
                self.form(sub, scope, here)
            elif sub.name not in scope and sub.name not in self.known.functions:
                self.report(x, "unknown-function", f"#'{sub.name} names no function",
                            sub.name, self.known.functions | scope, here)
        elif part is Part.FAILURE_TYPE:
            if type(sub) is Symbol:
                self.failure_type(x, sub, here)
        elif part is Part.PARAMS:
            return self.lambda_list(sub, scope, here)
        elif part in _BINDERS:
            return self.bindings(sub, scope, here, sequential=part is Part.SEQUENTIAL_BINDINGS)
        elif part is Part.LOOP:
            if type(sub) is tuple and sub and type(sub[0]) is Symbol:
                self.body(sub[1:2], scope, here)
                inner = scope | {sub[0].name}
                self.body(sub[2:], inner, here)
                return inner
        elif part is Part.HANDLERS:
            for clause in sub if type(sub) is tuple else ():
                if type(clause) is tuple and clause and type(clause[0]) is Symbol:
                    self.failure_type(clause, clause[0], here)
                if type(clause) is tuple and len(clause) >= 2:
                    self.body(clause[2:], self.lambda_list(clause[1], scope, here), here)
        elif part is Part.CLAUSE:
            if type(sub) is tuple:
                self.body(sub, scope, here)
        elif part is Part.PROPERTY:
            for v in sub[1:] if type(sub) is tuple else ():
                self.property_value(v, scope, here)
        return scope   # DATA and the names a form defines: nothing read

    def bindings(self, source: Any, scope: frozenset[str], where: str, *, sequential: bool) -> frozenset[str]:
        """``((name value) ...)``: each value checked (seeing the names before it when ``sequential``);
        the scope with every name bound."""
        inner = set(scope)
        for b in source if type(source) is tuple else ():
            if type(b) is Symbol:
                inner.add(b.name)
            elif type(b) is tuple and b and type(b[0]) is Symbol:
                for v in b[1:]:
                    self.form(v, frozenset(inner) if sequential else scope, where)
                inner.add(b[0].name)
        return frozenset(inner)

    def failure_type(self, form: Any, name: Symbol, where: str) -> None:
        if name.name not in self.known.failures:
            self.report(form, "unknown-failure-type", f"names the failure type {name.name}, which no "
                        f"define-failure declares", name.name, self.known.failures, where)

    def property_value(self, v: Any, scope: frozenset[str], where: str) -> None:
        """A designator property: a bare symbol stands for itself; a list with a symbol head is a call."""
        if type(v) is tuple and v:
            if type(v[0]) is Symbol:
                self.form(v, scope, where)
            else:
                for x in v:
                    self.property_value(x, scope, where)

    def call_head(self, form: tuple, head: Any, scope: frozenset[str], where: str) -> None:
        if type(head) is not Symbol or head.name in scope or head.name in self.known.functions:
            return
        if head.is_dynamic or head.name in self.known.variables:
            return
        self.report(form, "unknown-function", f"calls {head.name}, which no rule, builtin or knowledge file "
                    f"defines", head.name, self.known.functions | scope, where)

    def symbol(self, sym: Symbol, scope: frozenset[str], where: str) -> None:
        if sym is T or sym.name in scope or sym.name in self.known.variables or sym.name == "...":
            return
        if sym.is_dynamic:
            message = (f"reads {sym.name}, which no defvar or defparameter defines (give it a default with "
                       f"defvar; --param and a scene's settings override it)")
        else:
            message = f"uses the variable {sym.name}, which nothing binds"
        self.report(None, "unbound-variable", message, sym.name, self.known.variables | scope,
                    self.base.sources.find(sym.name, where))


def _redefinitions(base: RuleBase) -> list[Problem]:
    """A knowledge function defined again in another file replaces the first one for every rule."""
    first: dict[str, str] = {}
    out = []
    for form in base.knowledge:
        if not (type(form) is tuple and len(form) >= 3 and form[0] == Symbol("defun") and type(form[1]) is Symbol):
            continue
        where = base.sources.where(form) or "<knowledge>"
        earlier = first.get(form[1].name)
        if earlier is None:
            first[form[1].name] = where
        elif _file_of(earlier) != _file_of(where):
            out.append(Problem(where, "redefinition", f"defun {form[1].name} replaces the one at {earlier} for "
                               f"every rule and program that calls it", (earlier,)))
    named: dict[str, Rule] = {}
    for rule in base.rules:   # a rule's id keys learned scores: two rules must not share one
        other = named.setdefault(rule.id, rule)
        if other is not rule and rule.id == rule.name:
            out.append(Problem(rule.where, "redefinition", f"defrule {rule.name} is defined again (first at "
                               f"{other.where}): learned scores and traces could not tell them apart",
                               (other.where,)))
    return out


# -- rules that can never fire ----------------------------------------------------------------------


def _literal_pairs(s: Semspec) -> list[tuple[str, Any]]:
    """The top-level (key, literal value) pairs of a pattern or template."""
    return [(k.name, v) for k, v in s.items() if is_literal(v)]


def _could_meet(rules: list[Rule], onto: Ontology) -> Any:
    """``candidates(semspec)``: the rules whose antecedent the semspec could meet as far as its keys
    say: each rule is indexed by one literal pair it asks for (else by one key it needs), and a semspec
    meets it only with that pair or key (or a sub-key). A necessary condition of matching, looked up so
    that a check of many rules is not quadratic in subsumption tests."""
    anywhere: list[Rule] = []
    by_pair: dict[str, dict[Any, list[Rule]]] = {}   # key -> literal value -> rules
    by_key: dict[str, list[Rule]] = {}
    for rule in rules:
        pairs = _literal_pairs(rule.antecedent)
        needed = [k.name for k, v in rule.antecedent.items() if v != NIL]
        if pairs:
            by_pair.setdefault(pairs[0][0], {}).setdefault(pairs[0][1], []).append(rule)
        elif needed:
            by_key.setdefault(needed[0], []).append(rule)
        else:
            anywhere.append(rule)

    def candidates(s: Semspec) -> list[Rule]:
        found = set(anywhere)
        for k, v in s.items():
            wild = type(v) in (Variable, KeywordVariable)   # a copied value may be any literal
            for name in onto.ancestors(k):
                found.update(by_key.get(name, ()))
                values = by_pair.get(name, {})
                if wild:
                    for group in values.values():
                        found.update(group)
                elif is_literal(v):
                    found.update(values.get(v, ()))
        return sorted(found, key=lambda r: r.index)
    return candidates


def _shadow_problems(base: RuleBase) -> list[Problem]:
    """Rules another rule always wins over; a user's rule that wins a tie with a shipped one is reported
    in the user's file as overriding it."""
    out = []
    onto = base.ontology
    candidates = _could_meet(base.rules, onto)
    for r in base.rules:
        found = [(s, why) for s in candidates(r.antecedent) if s is not r and s.category == r.category
                 and subsumes(s.antecedent, r.antecedent, onto) and scope_covers(s.scope, r.scope, onto)
                 and (why := _preferred(base, s, r)) is not None]
        if not found:
            continue
        overriding = [s for s, why in found if why is _LATER_FILE and base.shipped(r) and not base.shipped(s)]
        if overriding:   # the user's rule that wins: of the last file
            s = max(overriding, key=base.file_rank)
            out.append(Problem(s.where, "overrides", f"rule {s.name} overrides the shipped rule {r.name} "
                               f"({r.file}:{r.line}): it applies wherever that one does, with the same "
                               f"specificity and score, and at a tie a user's file wins", (r.where,)))
            continue
        s, why = found[0]
        if why is _LATER_FILE:
            why = f"by file order only (a later file overrides an earlier one; {_tie(s)})"
        out.append(Problem(r.where, "never-fires", f"rule {r.name} can never fire: rule {s.name} ({s.where}) "
                           f"applies wherever it does and is preferred {why}", (s.where,)))
    return out


_LATER_FILE = "later file"


def _tie(s: Rule) -> str:
    return f"same specificity and score; antecedent {to_string(s.antecedent)}"


def _preferred(base: RuleBase, s: Rule, r: Rule) -> str | None:
    """Why ``s`` always wins over ``r`` when both apply, or ``None`` if it does not always;
    ``_LATER_FILE`` when it wins a tie by its file coming later (``RuleBase.best``)."""
    c = compare_scopes(s.scope, r.scope, base.ontology)
    if c > 0:
        return "by its more specific scope"
    if c < 0:
        return None
    if base.more_specific(s, r):
        return "by its more specific antecedent"
    if base.more_specific(r, s):
        return None
    if s.alternative or r.alternative:
        return None  # equal rank and an alternative: both are followed
    if base.score(s) > base.score(r):
        return f"by its higher score ({base.score(s):g} against {base.score(r):g})"
    if base.score(s) != base.score(r):
        return None
    if base.overrides(s, r):
        return _LATER_FILE
    if s.file == r.file and s.index < r.index:
        return f"by file order only ({_tie(s)})"
    return None


# -- idiom rules that undo each other ---------------------------------------------------------------


def _cycle_problems(base: RuleBase) -> list[Problem]:
    idioms = base.by_category("idiom")
    onto = base.ontology
    candidates = _could_meet(idioms, onto)
    edges = {id(a): [b for b in candidates(a.consequent) if may_match(b.antecedent, a.consequent, onto)]
             for a in idioms}
    out = []
    reported: set[frozenset[int]] = set()
    for a in idioms:
        cycle = _cycle_from(a, edges)
        if cycle is None:
            continue
        key = frozenset(id(r) for r in cycle)
        if key in reported:
            continue
        reported.add(key)
        found = cycle
        last = max(range(len(found)), key=lambda i: found[i].index)   # start at the rule loaded last (yours)
        cycle = cycle[last:] + cycle[:last]
        if len(cycle) == 1:
            message = (f"idiom rule {a.name} rewrites a semspec into one it matches again: it can fire "
                       f"forever (the interpreter stops at --max-steps)")
        else:
            chain = " -> ".join(f"{r.name} ({r.where})" for r in cycle + [cycle[0]])
            message = f"idiom rules undo each other, each result matching the next rule: {chain}"
        out.append(Problem(cycle[0].where, "rewrite-cycle", message, tuple(r.where for r in cycle[1:])))
    return out


def _cycle_from(start: Rule, edges: dict[int, list[Rule]]) -> list[Rule] | None:
    """A shortest cycle through ``start`` (breadth first), or ``None``."""
    paths: list[list[Rule]] = [[start]]
    seen = {id(start)}
    while paths:
        nxt = []
        for path in paths:
            for b in edges[id(path[-1])]:
                if b is start:
                    return path
                if id(b) not in seen:
                    seen.add(id(b))
                    nxt.append(path + [b])
        paths = nxt
    return None


_WILD = (Variable, KeywordVariable)


def may_match(pattern: Any, template: Any, onto: Ontology) -> bool:
    """Could some instance of consequent ``template`` match antecedent ``pattern``? A variable in the
    template (a value copied from the semspec) may be anything; a key the pattern asks for must be written
    in the template (its ``...`` brings back only what the rule's own antecedent left alone); a value
    computed by ``,expr`` or a built function is not assumed to equal a literal the pattern asks for
    (so that only cycles that must happen are reported)."""
    tp, tt = type(pattern), type(template)
    if tp is Variable or tt in _WILD:
        return True
    if tt in (Unquote, FunctionTemplate, FunctionReference):
        return tp is FunctionPattern and tt is FunctionTemplate
    if tp is KeywordVariable:
        return tt is Keyword
    if tp is FunctionPattern:
        return tt is Function
    if tp is Semspec:
        return tt is Semspec and _may_match_semspec(pattern, template, onto)
    if tp is Designator:
        return tt is Designator and pattern.kind is template.kind
    if tp is tuple:
        return tt is tuple and len(pattern) == len(template) and all(
            may_match(a, b, onto) for a, b in zip(pattern, template))
    if tp is DottedList:
        return tt is DottedList and len(pattern.items) == len(template.items)
    return pattern == template


def _may_match_semspec(p: Semspec, t: Semspec, onto: Ontology) -> bool:
    taken: set[Keyword] = set()
    for k, pv in p.items():
        found = next((tk for tk in t.keys() if tk not in taken and onto.is_sub(tk, k)), None)
        if pv == NIL:
            if found is not None and t[found] != NIL:
                return False
            continue
        if found is None:
            return False   # a template's '...' brings back only keys its own antecedent left alone
        taken.add(found)
        if not may_match(pv, t[found], onto):
            return False
    if not p.open and not t.open and any(tk not in taken for tk in t.keys()):
        return False
    return True


__all__ = ["KINDS", "Problem", "check_rules", "may_match", "semspec_problems"]
