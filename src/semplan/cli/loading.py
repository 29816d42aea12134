"""What the commands load from their options: rules, ontology, lexicon, semspec files, parameters,
and what to run. A user's mistake is a ``SemplanError`` (the app prints it and exits 2) or an
exit 2 with a message naming the option and what was expected; warnings go to standard error."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from semplan import pipeline  # its names load when used: the light commands load no simulator
from semplan.cli.common import bad_input, err
from semplan.experiment.params import load_params, load_scene_params
from semplan.lisp.reader import read
from semplan.rules import RuleBase, load_rules, rules_or_shipped
from semplan.rules.check import check_rules, semspec_problems
from semplan.semspec import Semspec, default_ontology, load_owl, read_semspec_file
from semplan.semspec.ontology import Ontology


def load_ontology(ontology: Path | None, shipped: bool = True) -> Ontology:
    """The shipped GUM ontology, extended by (or, ``shipped=False``, replaced with) an OWL file."""
    if ontology is None:
        if not shipped:
            raise bad_input("--no-shipped-ontology needs --ontology FILE.owl")
        return default_ontology()
    if not ontology.is_file():
        raise bad_input(f"{ontology}: no such OWL file")
    try:
        return load_owl(ontology, default_ontology() if shipped else None)
    except Exception as e:  # rdflib's parse errors come in many types (and OntologyError)
        raise bad_input(f"{ontology}: cannot read the OWL file: {e}") from None


def load_rule_base(paths: list[Path] | None, ontology: Path | None, *, shipped: bool = True,
                   shipped_ontology: bool = True, warn: bool = True) -> RuleBase:
    """The shipped rules plus ``paths`` (only ``paths`` when ``shipped`` is false); a read error names
    file, line and column; the checks' findings are printed as warnings (``warn``)."""
    chosen = list(paths or [])
    if not chosen and not shipped:
        raise bad_input("--no-shipped-rules needs --rules FILE_OR_DIR")
    for p in chosen:
        if not p.exists():
            raise bad_input(f"{p}: no such rules file or directory")
    base = load_rules(chosen, load_ontology(ontology, shipped_ontology), shipped=shipped)
    if warn:
        for problem in check_rules(base):
            err.print(f"{'note' if problem.is_note else 'warning'}: {problem}", markup=False)
    return base


def rules_with_scores(rules: RuleBase | None, scores: Path | None) -> RuleBase:
    """The rule base (shipped when ``rules`` is None) with learned score adjustments applied; scores
    that name no rule are reported (their rule was removed or changed since they were learned)."""
    base = rules_or_shipped(rules)
    if scores is not None:
        try:
            base.score_adjustments = pipeline.load_scores(scores)
        except ValueError as e:
            raise bad_input(str(e)) from None
        for rule_id in base.unmatched_scores():
            err.print(f"warning: {scores}: the score for {rule_id} matches no rule (was it changed or removed?)",
                      markup=False)
    return base


def semspec_from(file: Path | None, rules: RuleBase) -> Semspec:
    """The semspec in ``file`` (``-f``); its keys no ontology or rule file knows are printed as warnings."""
    if file is None:
        raise bad_input("give a semspec file with -f FILE.semspec")
    semspec = read_semspec_file(file)
    for problem in semspec_problems(semspec, rules, str(file)):
        err.print(f"warning: {problem}", markup=False)
    return semspec


@dataclass(frozen=True)
class Source:
    """What a command runs, said one way in every command: a sentence (the positional argument), a
    semspec file (``-f``) or a program file (``--program``); exactly one is given."""

    sentence: str | None = None
    file: Path | None = None
    program: Path | None = None


def source_from(sentence: str | None, file: Path | None, program: Path | None, *,
                files_as_sentence: bool = False) -> Source:
    """The one thing to run, or exit 2 saying how to give it. With ``files_as_sentence`` a positional
    path to an existing ``.semspec`` or ``.lisp`` file is taken as that file (the older form of
    ``explore``), and a positional ending in ``.semspec`` as a semspec file."""
    if files_as_sentence and sentence is not None and file is None and program is None:
        path = Path(sentence)
        if path.suffix == ".lisp" and path.is_file():
            return Source(program=path)
        if path.suffix == ".semspec" or (path.is_file() and path.suffix != ".lisp"):
            return Source(file=path)
    if sum(x is not None for x in (sentence, file, program)) != 1:
        raise bad_input("give an instruction, a semspec with -f FILE.semspec or a program with --program FILE.lisp")
    return Source(sentence, file, program)


def scene_parameters(params_file: Path | None, scene_param: list[str] | None) -> dict[str, Any]:
    """The scene parameters: a --params file's ``scene_params``, then --scene-param NAME=VALUE."""
    found = load_scene_params(params_file) if params_file is not None else {}
    return {**found, **parse_assignments(scene_param, "--scene-param")}


def parse_assignments(items: list[str] | None, what: str) -> dict[str, Any]:
    """``NAME=VALUE`` pairs; values read as plan-language data (numbers, symbols, strings, lists)."""
    out_: dict[str, Any] = {}
    for item in items or []:
        name, sep, value = item.partition("=")
        if not sep or not name:
            raise bad_input(f"{what} {item!r}: expected NAME=VALUE")
        out_[name.strip()] = read(value, f"{what} {name}")
    return out_


def run_parameters(params_file: Path | None, param: list[str] | None) -> tuple[dict[str, Any], dict]:
    """The parameters (a --params file, then --param NAME=VALUE) and the preferred on-tray poses."""
    params: dict[str, Any] = {}
    preferred: dict = {}
    if params_file is not None:
        params, preferred = load_params(params_file)
    params.update(parse_assignments(param, "--param"))
    return params, preferred
