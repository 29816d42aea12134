"""Interpretation rules: rule files, the rule base, specificity ordering and the three-phase interpreter."""

from semplan.rules.execute import execute, program_call
from semplan.rules.interpreter import (
    Interpretation,
    InterpretationError,
    Step,
    interpret,
    interpret_all,
    knowledge_context,
)
from semplan.rules.listing import listing_forms, print_listing, reachable_functions
from semplan.rules.loader import RuleError, infer_category, load_rule_text
from semplan.rules.rule import CATEGORIES, Rule, Scope, ScopeKey, compare_scopes
from semplan.rules.rulebase import RuleBase, load_rules, rules_from_text, rules_or_shipped, shipped_rule_paths

__all__ = ["CATEGORIES", "Interpretation", "InterpretationError", "Rule", "RuleBase", "RuleError", "Scope",
           "ScopeKey", "Step", "compare_scopes", "execute", "infer_category", "interpret", "interpret_all", "knowledge_context",
           "listing_forms", "load_rule_text", "load_rules", "print_listing", "program_call",
           "reachable_functions", "rules_from_text", "rules_or_shipped", "shipped_rule_paths"]
