"""Loading rule files (``.rules``) and knowledge files (``.lisp``).

A rule file holds, in any order: the paper's forms verbatim, ``((:- A C) (:@ KEY...))``,
``(:- A C (:@ KEY...))`` and ``(:- A C)`` (also several ``(:- ...)`` in one list, as section 3.1 prints the arithmetic rules);
``(defrule NAME :category idiom|fusion|execution :score N [:alternative t] (:- A C) [(:@ ...)])``;
knowledge forms (``defun``, ``defvar``, ``defparameter``, ``define-failure``) that consequents'
``,expr`` and the programs can call; and ``(declare-keys :k ...)``, the keys the file uses beside the
ontology's. An anonymous rule's id is a hash of its text. Every error names file, line and column.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from semplan.lisp.errors import Failure, ReadError
from semplan.lisp.printer import to_string
from semplan.lisp.reader import iter_read
from semplan.lisp.source import SourceMap
from semplan.lisp.types import Keyword, Symbol
from semplan.rules.rule import CATEGORIES, Rule, Scope, ScopeKey
from semplan.semspec.consequent import open_paths, variables
from semplan.semspec.ontology import key as canonical
from semplan.semspec.ontology import normalize
from semplan.semspec.semspec import (
    ANTECEDENT,
    CONSEQUENT,
    FunctionTemplate,
    Semspec,
    SemspecError,
    to_semspec,
)

RULE_HEAD = Keyword("-")  # the reader reads ":-" as the keyword named "-"
SCOPE_HEAD = Keyword("@")
KNOWLEDGE_HEADS = {"defun", "defvar", "defparameter", "define-failure"}


class RuleError(ReadError):
    """A rule file that reads but does not make rules; located like a read error."""


@dataclass
class RuleFile:
    """What one file contributed: its rules, its knowledge forms and the non-GUM keys it declares."""

    rules: list[Rule]
    knowledge: list[Any]
    declared: set[str] = field(default_factory=set)


DECLARE_KEYS = "declare-keys"


def declared_keys(form: Any, error: Any) -> set[str] | None:
    """``(declare-keys :a :operands)``: the keys a file introduces beside the ontology's (else ``None``)."""
    if not (type(form) is tuple and form and type(form[0]) is Symbol and form[0].name == DECLARE_KEYS):
        return None
    bad = [x for x in form[1:] if type(x) is not Keyword]
    if bad:
        raise error(f"(declare-keys :KEY ...) lists keys such as :operands, got {to_string(bad[0])}")
    return {normalize(k.name) for k in form[1:]}


def load_rule_text(text: str, file: str = "<rules>", first_index: int = 0,
                   sources: SourceMap | None = None) -> RuleFile:
    """Parse a rule file's text into rules (numbered from ``first_index``, in file order) and knowledge;
    where each list was written goes into ``sources`` when given."""
    lines = text.split("\n")
    rules: list[Rule] = []
    knowledge: list[Any] = []
    declared: set[str] = set()
    for form, line, col in iter_read(text, file, sources):
        src = lines[line - 1] if line - 1 < len(lines) else ""

        def error(message: str, line: int = line, col: int = col, src: str = src) -> RuleError:
            return RuleError(message, file, line, col, src)

        if type(form) is tuple and form and type(form[0]) is Symbol and form[0].name in KNOWLEDGE_HEADS:
            knowledge.append(form)
            continue
        keys = declared_keys(form, error)
        if keys is not None:
            declared |= keys
            continue
        for spec in _rule_specs(form, error):
            rules.append(_make_rule(spec, file, line, col, first_index + len(rules), error))
    return RuleFile(rules, knowledge, declared)


def _is_rule(x: Any) -> bool:
    return type(x) is tuple and len(x) >= 1 and x[0] is RULE_HEAD


def _is_scope(x: Any) -> bool:
    return type(x) is tuple and len(x) >= 1 and x[0] is SCOPE_HEAD


def _rule_specs(form: Any, error: Any) -> list[dict]:
    if _is_rule(form):
        if len(form) == 4 and _is_scope(form[3]):  # (:- A C (:@ ...)), as section 4.1 prints use-tray
            return [{"rule": form[:3], "scope": form[3]}]
        return [{"rule": form}]
    if type(form) is tuple and form and type(form[0]) is Symbol and form[0].name == "defrule":
        return [_defrule(form, error)]
    if type(form) is tuple and form and all(_is_rule(x) or _is_scope(x) for x in form):
        rules = [x for x in form if _is_rule(x)]
        scopes = [x for x in form if _is_scope(x)]
        if not rules:
            raise error("a scope (:@ ...) needs a rule (:- ANTECEDENT CONSEQUENT) beside it")
        if len(scopes) > 1 or (scopes and len(rules) > 1):
            raise error("a scope restriction (:@ ...) belongs to exactly one rule")
        return [{"rule": r, "scope": scopes[0] if scopes else None} for r in rules]
    raise error(f"expected a rule (:- ANTECEDENT CONSEQUENT), ((:- ...) (:@ ...)), (defrule ...) or a "
                f"knowledge form (defun ...), got {_short(form)}")


def _defrule(form: tuple, error: Any) -> dict:
    if len(form) < 3 or not isinstance(form[1], Symbol) or type(form[1]) is Keyword:
        raise error("expected (defrule NAME [:category C] [:score N] (:- ANTECEDENT CONSEQUENT) [(:@ ...)])")
    spec: dict[str, Any] = {"name": form[1].name}
    rest = list(form[2:])
    while rest and type(rest[0]) is Keyword and rest[0] not in (RULE_HEAD, SCOPE_HEAD):
        opt = rest.pop(0)
        if not rest:
            raise error(f"defrule {spec['name']}: :{opt.name} needs a value")
        val = rest.pop(0)
        if opt.name == "category":
            if not isinstance(val, Symbol) or val.name not in CATEGORIES:
                raise error(f"defrule {spec['name']}: unknown category {to_string(val)} "
                            f"(expected idiom, fusion or execution)")
            spec["category"] = val.name
        elif opt.name == "score":
            if type(val) not in (int, float):
                raise error(f"defrule {spec['name']}: :score expects a number, got {to_string(val)}")
            spec["score"] = float(val)
        elif opt.name == "alternative":
            spec["alternative"] = val != ()
        else:
            raise error(f"defrule {spec['name']}: unknown option :{opt.name} "
                        f"(expected :category, :score, :alternative)")
    rules = [x for x in rest if _is_rule(x)]
    scopes = [x for x in rest if _is_scope(x)]
    others = [x for x in rest if not _is_rule(x) and not _is_scope(x)]
    if len(rules) != 1 or len(scopes) > 1 or others:
        raise error(f"defrule {spec['name']}: expected one (:- ANTECEDENT CONSEQUENT) and at most one (:@ ...)")
    spec["rule"] = rules[0]
    spec["scope"] = scopes[0] if scopes else None
    return spec


def _scope(form: Any, error: Any) -> Scope:
    if form is None:
        return Scope()
    keys = []
    for k in form[1:]:
        if type(k) is not Keyword:
            raise error(f"a scope restriction lists keys like :manner or :thing*, got {to_string(k)}")
        starred = k.name.endswith("*") and len(k.name) > 1
        keys.append(ScopeKey(canonical(k.name[:-1] if starred else k.name), starred))
    return Scope(tuple(keys))


def infer_category(consequent: Semspec) -> str:
    """Section 3.2: ``:fn`` makes execution preparation; building function objects makes fusion; else idiom."""
    if "fn" in consequent:
        return "execution"
    return "fusion" if _builds_functions(consequent) else "idiom"


def _builds_functions(x: Any) -> bool:
    if type(x) is FunctionTemplate:
        return True
    if type(x) is Semspec:
        return any(_builds_functions(v) for v in x.values())
    if type(x) is tuple:
        return any(_builds_functions(v) for v in x) or (bool(x) and x[0] is Symbol("lambda"))
    return False


def _make_rule(spec: dict, file: str, line: int, col: int, index: int, error: Any) -> Rule:
    form = spec["rule"]
    name = spec.get("name") or f"{Path(file).name}:{line}"
    if len(form) != 3:
        raise error(f"rule {name}: expected (:- ANTECEDENT CONSEQUENT), got {len(form) - 1} part(s)")
    try:
        antecedent = to_semspec(form[1], ANTECEDENT)
    except (SemspecError, Failure) as e:
        raise error(f"rule {name}: antecedent: {_message(e)}") from None
    try:
        consequent = to_semspec(form[2], CONSEQUENT)
    except (SemspecError, Failure) as e:
        raise error(f"rule {name}: consequent: {_message(e)}") from None
    unbound = sorted(v.name for v in variables(consequent) - variables(antecedent))
    if unbound:
        raise error(f"rule {name}: consequent variable(s) {', '.join('?' + v for v in unbound)} "
                    f"unbound in the antecedent")
    missing = sorted(open_paths(consequent) - open_paths(antecedent))
    if missing:
        where = " ".join(":" + k.name for k in missing[0]) or "the top level"
        raise error(f"rule {name}: '...' in the consequent at {where} has no '...' in the antecedent there")
    scope = _scope(spec.get("scope"), error)
    return Rule(name=name, category=spec.get("category") or infer_category(consequent), antecedent=antecedent,
                consequent=consequent, scope=scope, score=spec.get("score", 0.0),
                file=file, line=line, column=col, index=index, alternative=spec.get("alternative", False),
                source=form, id=spec.get("name") or text_id(form, scope))


def text_id(form: Any, scope: Scope) -> str:
    """The identity of an anonymous rule: a hash of its text as read (layout and comments do not count),
    so that it survives edits elsewhere in its file."""
    digest = hashlib.sha256(f"{to_string(form)} {scope}".encode()).hexdigest()
    return f"rule-{digest[:10]}"


def _message(e: Exception) -> str:
    return getattr(e, "message", None) or str(e)


def _short(form: Any) -> str:
    text = to_string(form)
    return text if len(text) <= 60 else text[:57] + "..."


def rule_paths(paths: list[str | Path]) -> list[Path]:
    """Expand directories to their ``.rules`` and ``.lisp`` files (sorted); keep files as given; a file
    reached twice (named, or inside a named directory) is kept the first time only."""
    out: list[Path] = []
    seen: set[Path] = set()
    for p in map(Path, paths):
        found = sorted(q for q in p.iterdir() if q.suffix in (".rules", ".lisp")) if p.is_dir() else [p]
        for q in found:
            key = q.resolve()
            if key not in seen:
                seen.add(key)
                out.append(q)
    return out
