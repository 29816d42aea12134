"""Semspecs, the GUM ontology of their keys, patterns, unification and consequent instantiation."""

from semplan.semspec.consequent import ConsequentError, instantiate, open_paths, variables
from semplan.semspec.ontology import Ontology, default_ontology, load_owl, normalize
from semplan.semspec.reading import read_semspec, read_semspec_file
from semplan.semspec.semspec import (
    ANTECEDENT,
    CONSEQUENT,
    DATA,
    FunctionPattern,
    FunctionTemplate,
    Semspec,
    SemspecError,
    to_semspec,
)
from semplan.semspec.unify import Match, match, subsumes

__all__ = [
    "ANTECEDENT", "CONSEQUENT", "DATA", "ConsequentError", "FunctionPattern", "FunctionTemplate", "Match",
    "Ontology", "Semspec", "SemspecError", "default_ontology", "instantiate", "load_owl", "match", "normalize",
    "open_paths", "read_semspec", "read_semspec_file", "subsumes", "to_semspec", "variables",
]
