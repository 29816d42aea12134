"""``semplan interpret`` and ``semplan rules check``: a semspec through the rules, and rule files checked."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from semplan.cli.app import app
from semplan.cli.common import bad_input, current_limits, out, print_json
from semplan.cli.loading import load_rule_base, semspec_from
from semplan.cli.options import (
    NoShippedOntologyOption,
    NoShippedRulesOption,
    OntologyOption,
    RulesOption,
    SemspecFileOption,
)
from semplan.cli.printing import print_trace
from semplan.limits import output_exhausted
from semplan.rules import interpret, print_listing
from semplan.rules.check import check_rules
from semplan.rules.interpreter import knowledge_context
from semplan.rules.loader import rule_paths

rules_app = typer.Typer(no_args_is_help=True, help="Work with rule files.")
app.add_typer(rules_app, name="rules")


@app.command("interpret")
def interpret_command(
    ctx: typer.Context,
    file: SemspecFileOption = None,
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
    semspec = semspec_from(file, base)
    limits = current_limits(ctx)
    result = interpret(semspec, base, max_steps=max_steps, ctx=knowledge_context(base, limits=limits),
                       max_nodes=limits.semspec_nodes)
    listing = print_listing(result.program, base.knowledge)
    if len(listing) > limits.output:   # a consequent can build a value that prints long
        raise output_exhausted(limits.output, "the program's listing is")
    if as_json:
        data = result.to_json()
        data["listing"] = listing
        if trace:
            data["steps"] = [s.to_json(with_semspec=True) for s in result.steps]
        print_json(data)
        return
    if trace:
        print_trace(result.steps)
    out.print(listing, markup=False)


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
    functions, unbound variables, rules that can never fire, idiom rewrite cycles, and (as notes) user rules that override shipped
    ones. Exit 2 on a read error, 1 on any problem (an override is not one)."""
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
        notes = sum(p.is_note for p in problems)
        out.print(f"{len(base.rules)} rules, {len(problems) - notes} problem(s)"
                  + (f", {notes} override(s) of shipped rules" if notes else ""), markup=False)
    if any(not p.is_note for p in problems):
        raise typer.Exit(1)
