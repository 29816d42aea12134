"""``semplan interpret`` and ``semplan rules check``: semspecs through the rules, and the rule options
other commands share (``--rules``, ``--no-shipped-rules``)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from semplan.cli.app import app
from semplan.cli.common import bad_input, current_limits, err, out, print_json
from semplan.limits import DEFAULT_LIMITS, Limits
from semplan.lisp.errors import ReadError
from semplan.rules import (
    InterpretationError,
    RuleBase,
    interpret,
    load_rules,
    print_listing,
)
from semplan.rules.check import check_rules, semspec_problems
from semplan.rules.interpreter import knowledge_context
from semplan.rules.loader import rule_paths
from semplan.semspec import Semspec, default_ontology, load_owl, read_semspec_file
from semplan.semspec.ontology import Ontology

rules_app = typer.Typer(no_args_is_help=True, help="Work with rule files.")
app.add_typer(rules_app, name="rules")

RulesOption = Annotated[list[Path] | None, typer.Option(
    "--rules", "-r", help="A .rules/.lisp file or a directory of them, added to the shipped rules (repeatable).")]
NoShippedRulesOption = Annotated[bool, typer.Option(
    "--no-shipped-rules", help="Use only the --rules files: the shipped rules are not loaded.")]
OntologyOption = Annotated[Path | None, typer.Option(
    "--ontology", help="An OWL file whose classes and properties extend the shipped GUM ontology.")]
NoShippedOntologyOption = Annotated[bool, typer.Option(
    "--no-shipped-ontology", help="Use only the --ontology file's classes and properties, not the shipped GUM.")]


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
    """The shipped rules plus ``paths`` (only ``paths`` when ``shipped`` is false); read errors exit 2
    with file, line and column; the checks' findings are printed as warnings (``warn``)."""
    chosen = list(paths or [])
    if not chosen and not shipped:
        raise bad_input("--no-shipped-rules needs --rules FILE_OR_DIR")
    for p in chosen:
        if not p.exists():
            raise bad_input(f"{p}: no such rules file or directory")
    onto = load_ontology(ontology, shipped_ontology)
    try:
        base = load_rules(chosen, onto, shipped=shipped)
    except ReadError as e:
        raise bad_input(e.describe()) from None
    if warn:
        for problem in check_rules(base):
            err.print(f"warning: {problem}", markup=False)
    return base


def read_semspec_arg(file: Path | None) -> Semspec:
    if file is None:
        raise bad_input("give a semspec file with -f FILE.semspec")
    try:
        return read_semspec_file(file)
    except ReadError as e:
        raise bad_input(e.describe()) from None


def warn_semspec(semspec: Semspec, rules: RuleBase, where: str) -> None:
    """Print, as warnings, the semspec's keys no ontology or rule file knows."""
    for problem in semspec_problems(semspec, rules, where):
        err.print(f"warning: {problem}", markup=False)


def interpret_or_exit(semspec: Semspec, rules: RuleBase, max_steps: int,
                      limits: Limits = DEFAULT_LIMITS):
    try:
        ctx = knowledge_context(rules, limits=limits)
        return interpret(semspec, rules, max_steps=max_steps, ctx=ctx, max_nodes=limits.semspec_nodes)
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
    ctx: typer.Context,
    file: Annotated[Path | None, typer.Option("-f", "--file", help="The semspec to interpret (.semspec).")] = None,
    rules: RulesOption = None,
    no_shipped_rules: NoShippedRulesOption = False,
    ontology: OntologyOption = None,
    no_shipped_ontology: NoShippedOntologyOption = False,
    trace: Annotated[bool, typer.Option("--trace", help="Show every rewrite step.")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print {program, steps} as JSON.")] = False,
    max_steps: Annotated[int, typer.Option(min=1, help="Give up after this many rewrites.")] = 1000,
) -> None:
    """Rewrite a semspec with interpretation rules into an executable program and print its listing
    (the rules' knowledge, every function the program reaches, then the call)."""
    base = load_rule_base(rules, ontology, shipped=not no_shipped_rules, shipped_ontology=not no_shipped_ontology)
    semspec = read_semspec_arg(file)
    warn_semspec(semspec, base, str(file))
    result = interpret_or_exit(semspec, base, max_steps, current_limits(ctx))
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
    files: Annotated[list[Path] | None, typer.Argument(
        help="Rule files or directories to check (default: the shipped rules).")] = None,
    ontology: OntologyOption = None,
    no_shipped_rules: NoShippedRulesOption = False,
    no_shipped_ontology: NoShippedOntologyOption = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print the problems as JSON.")] = False,
) -> None:
    """Load rule files beside the shipped ones and report, with file:line:column, unknown keys, unknown
    functions, unbound variables, rules that can never fire and idiom rewrite cycles. Exit 2 on a read
    error, 1 on any problem."""
    if no_shipped_rules and not files:
        raise bad_input("rules check --no-shipped-rules needs the rule files to check")
    base = load_rule_base(files, ontology, shipped=not no_shipped_rules,
                          shipped_ontology=not no_shipped_ontology, warn=False)
    only = None
    if files:
        only = {str(p) for p in rule_paths(list(files))}
    problems = check_rules(base, only)
    if as_json:
        print_json({"rules": len(base.rules), "problems": [
            {"where": p.where, "kind": p.kind, "message": p.message} for p in problems]})
    else:
        for p in problems:
            out.print(str(p), markup=False)
        out.print(f"{len(base.rules)} rules, {len(problems)} problem(s)", markup=False)
    if problems:
        raise typer.Exit(1)
