"""``semplan interpret``, ``semplan run`` and ``semplan rules check``: semspecs through the rules."""

from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from semplan.cli.app import app
from semplan.cli.common import bad_input, err, out, print_json
from semplan.lisp.errors import ReadError
from semplan.lisp.printer import to_string
from semplan.rules import (
    InterpretationError,
    RuleBase,
    compare_scopes,
    interpret,
    load_rules,
    print_listing,
)
from semplan.semspec import Semspec, default_ontology, load_owl, read_semspec_file, subsumes

rules_app = typer.Typer(no_args_is_help=True, help="Work with rule files.")
app.add_typer(rules_app, name="rules")

RulesOption = Annotated[list[Path] | None, typer.Option(
    "--rules", "-r", help="A .rules/.lisp file or a directory of them (repeatable). Default: the shipped rules.")]
OntologyOption = Annotated[Path | None, typer.Option(
    "--ontology", help="An OWL file whose classes and properties extend the GUM ontology.")]


def shipped_rules() -> list[Path]:
    """The rule directory shipped in the package (empty until rules are shipped)."""
    folder = Path(str(resources.files("semplan") / "data" / "rules"))
    return [folder] if folder.is_dir() and any(folder.iterdir()) else []


def load_rule_base(paths: list[Path] | None, ontology: Path | None) -> RuleBase:
    """Rules from ``paths`` (or the shipped ones); errors exit 2 with file, line and column."""
    chosen = list(paths) if paths else shipped_rules()
    if not chosen:
        raise bad_input("no rules: give --rules FILE_OR_DIR")
    for p in chosen:
        if not p.exists():
            raise bad_input(f"{p}: no such rules file or directory")
    try:
        onto = load_owl(ontology, default_ontology()) if ontology else default_ontology()
    except Exception as e:  # rdflib's parse errors come in many types
        raise bad_input(f"{ontology}: cannot read the OWL file: {e}") from None
    try:
        return load_rules(chosen, onto)
    except ReadError as e:
        raise bad_input(e.describe()) from None


def read_semspec_arg(file: Path | None) -> Semspec:
    if file is None:
        raise bad_input("give a semspec file with -f FILE.semspec")
    try:
        return read_semspec_file(file)
    except ReadError as e:
        raise bad_input(e.describe()) from None


def interpret_or_exit(semspec: Semspec, rules: RuleBase, max_steps: int):  # noqa: ANN201
    try:
        return interpret(semspec, rules, max_steps=max_steps)
    except InterpretationError as e:
        raise bad_input(e.describe()) from None


def print_trace(steps: list) -> None:
    table = Table(title="interpretation", show_lines=False)
    for col in ("#", "phase", "rule", "path", "bindings"):
        table.add_column(col, overflow="fold")
    for i, s in enumerate(steps, 1):
        bindings = " ".join(f"{k}={v if len(v) < 40 else v[:37] + '...'}" for k, v in s.bindings.items())
        table.add_row(str(i), s.phase, s.rule, " ".join(":" + p for p in s.path) or "top", bindings)
    err.print(table)


@app.command("interpret")
def interpret_command(
    file: Annotated[Path | None, typer.Option("-f", "--file", help="The semspec to interpret (.semspec).")] = None,
    rules: RulesOption = None,
    ontology: OntologyOption = None,
    trace: Annotated[bool, typer.Option("--trace", help="Show every rewrite step.")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print {program, steps} as JSON.")] = False,
    max_steps: Annotated[int, typer.Option(help="Give up after this many rewrites.")] = 1000,
) -> None:
    """Rewrite a semspec with interpretation rules into an executable program and print its listing
    (the rules' knowledge, every function the program reaches, then the call)."""
    base = load_rule_base(rules, ontology)
    result = interpret_or_exit(read_semspec_arg(file), base, max_steps)
    if as_json:
        data = result.to_json()
        data["listing"] = print_listing(result.program, base.knowledge)
        if trace:
            data["steps"] = [s.to_json(with_semspec=True) for s in result.steps]
        print_json(data)
        return
    if trace:
        print_trace(result.steps)
    out.print(print_listing(result.program, base.knowledge), markup=False)


@rules_app.command("check")
def rules_check(
    files: Annotated[list[Path], typer.Argument(help="Rule files or directories to check.")],
    ontology: OntologyOption = None,
) -> None:
    """Load rule files and report problems: read errors (exit 2), unknown keys and ties (exit 1)."""
    base = load_rule_base(files, ontology)
    problems = rule_problems(base)
    for p in problems:
        out.print(p, markup=False)
    out.print(f"{len(base.rules)} rules, {len(problems)} problem(s)", markup=False)
    if problems:
        raise typer.Exit(1)


def rule_problems(base: RuleBase) -> list[str]:
    """Unknown keys (not in the ontology) and pairs of rules only file order can separate."""
    problems = []
    for rule in base.rules:
        unknown = sorted({k.name for k in _keys(rule.antecedent) | _keys(rule.consequent)
                          if not base.ontology.knows(k)})
        if unknown:
            problems.append(f"{rule.where}: rule {rule.name}: keys not in the ontology: "
                            + ", ".join(":" + k for k in unknown))
        for k in rule.scope.keys:
            if not base.ontology.knows(k.key):
                problems.append(f"{rule.where}: rule {rule.name}: scope key :{k.key.name} is not in the ontology")
    for i, a in enumerate(base.rules):
        for b in base.rules[i + 1:]:
            if a.category != b.category or compare_scopes(a.scope, b.scope, base.ontology):
                continue
            if base.score(a) != base.score(b):
                continue
            if subsumes(a.antecedent, b.antecedent, base.ontology) and \
                    subsumes(b.antecedent, a.antecedent, base.ontology):
                problems.append(f"{b.where}: rule {b.name} ties with {a.name} ({a.where}) on specificity and "
                                f"score; only file order decides (antecedent {to_string(a.antecedent)})")
    return problems


def _keys(s: Semspec) -> set:
    out_keys = set()
    for k, v in s.items():
        out_keys.add(k)
        if type(v) is Semspec:
            out_keys |= _keys(v)
    return out_keys
