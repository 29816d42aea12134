"""The options several commands share, declared once as typer ``Annotated`` types: what to run (a
sentence, ``-f FILE.semspec``, ``--program FILE.lisp``), the rules, ontology and lexicon, the scene and
the parameters."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

MAX_SEED = 2**31 - 1   # seeds are stored as 32-bit integers (PostgreSQL's INTEGER)

SentenceArgument = Annotated[str | None, typer.Argument(
    help="An English instruction (instead of -f or --program).")]
SemspecFileOption = Annotated[Path | None, typer.Option("-f", "--file", help="A semspec to interpret (.semspec).")]
ProgramOption = Annotated[Path | None, typer.Option("--program", help="A plan-language program (.lisp) to run.")]

RulesOption = Annotated[list[Path] | None, typer.Option(
    "--rules", "-r", help="A .rules/.lisp file or a directory of them, added to the shipped rules (repeatable).")]
NoShippedRulesOption = Annotated[bool, typer.Option(
    "--no-shipped-rules", help="Use only the --rules files: the shipped rules are not loaded.")]
OntologyOption = Annotated[Path | None, typer.Option(
    "--ontology", help="An OWL file whose classes and properties extend the shipped GUM ontology.")]
NoShippedOntologyOption = Annotated[bool, typer.Option(
    "--no-shipped-ontology", help="Use only the --ontology file's classes and properties, not the shipped GUM.")]
LexiconOption = Annotated[Path | None, typer.Option("--lexicon", help="A lexicon YAML file extending the shipped one.")]
NoShippedLexiconOption = Annotated[bool, typer.Option(
    "--no-shipped-lexicon", help="Use only the --lexicon file's words, not the shipped English lexicon.")]

SceneOption = Annotated[str, typer.Option(help="A shipped scene or a scene .yaml file.")]
SceneParamOption = Annotated[list[str] | None, typer.Option(
    "--scene-param", help="Set a scene parameter, e.g. cups=8 (repeatable).")]
ParamOption = Annotated[list[str] | None, typer.Option(
    "--param", help="Bind a dynamic variable the program reads: max-tray-load=2 sets *max-tray-load* "
                    "(repeatable).")]
ParamsFileOption = Annotated[Path | None, typer.Option(
    "--params", help="Parameters and on-tray poses saved by semplan explore --save-params or semplan optimize.")]
DbOption = Annotated[str, typer.Option(help="SQLAlchemy URL of the trace store.")]
JsonOption = Annotated[bool, typer.Option("--json", help="Print the result as JSON.")]

__all__ = ["MAX_SEED", "DbOption", "JsonOption", "LexiconOption", "NoShippedLexiconOption",
           "NoShippedOntologyOption", "NoShippedRulesOption", "OntologyOption", "ParamOption", "ParamsFileOption",
           "ProgramOption", "RulesOption", "SceneOption", "SceneParamOption", "SemspecFileOption",
           "SentenceArgument"]
