"""Rule files, scope restrictions, specificity ordering and the interpreter."""

import pytest

from semplan.lisp import Keyword, ReadError, to_string
from semplan.rules import (
    InterpretationError,
    RuleError,
    Scope,
    ScopeKey,
    compare_scopes,
    interpret,
    load_rule_text,
    rules_from_text,
)
from semplan.semspec import default_ontology, read_semspec

ONTO = default_ontology()


def run_rules(rules_text, semspec_text, **kw):
    return interpret(read_semspec(semspec_text), rules_from_text(rules_text, "t.rules"), **kw)


EXEC = "\n(:- [(:x . ?v) ...] [(:fn . list) (:args (?v))])\n"  # (:args (x)): a one-element list


# -- loading ----------------------------------------------------------------------------------

def test_every_rule_form_loads_with_names_and_categories():
    text = """
    (:- [(:a . 1)] [(:a . 2)])
    ((:- [(:a . 2) ...] [(:a . (defun f (x) x)) ...]) (:@ :thing* :manner))
    ((:- [(:b . 1)] [(:b . 2)]) (:- [(:b . 2)] [(:fn . list) (:args . ())]))
    (:- [(:c . 1)] [(:c . 2)] (:@ :manner))
    (defrule my-rule :category fusion :score 3 (:- [(:d . 1)] [(:d . 2)]) (:@ :actee))
    (defun helper (x) x)
    """
    loaded = load_rule_text(text, "dir/t.rules")
    rules = loaded.rules
    assert [r.name for r in rules] == ["t.rules:2", "t.rules:3", "t.rules:4", "t.rules:4", "t.rules:5", "my-rule"]
    assert [r.category for r in rules] == ["idiom", "fusion", "idiom", "execution", "idiom", "fusion"]
    assert str(rules[1].scope) == "(:@ :thing* :manner)"
    assert str(rules[4].scope) == "(:@ :manner)"
    assert rules[5].score == 3.0 and str(rules[5].scope) == "(:@ :actee)"
    assert [r.index for r in rules] == list(range(6))
    assert len(loaded.knowledge) == 1
    assert rules[0].line == 2 and rules[0].column == 5


@pytest.mark.parametrize("text, line, column, words", [
    ("(:- [(:a . 1)] [(:a . 2)]", 1, 1, "unclosed '('"),
    ("\n(defrule r :category magic (:- [(:a . 1)] [(:a . 2)]))", 2, 1, "unknown category magic"),
    ("(:- [(:a . ?x)] [(:a . ?y)])", 1, 1, "?y unbound in the antecedent"),
    ("(:- [(:a . 1)] [(:a . (defun f () ?z))])", 1, 1, "?z unbound"),
    ("(:- [(:a . 1)] [(:a . :?k)])", 1, 1, "?k unbound"),
    ("(:- [(:a . 1)] [(:a . 2) ...])", 1, 1, "'...' in the consequent at the top level has no '...'"),
    ("(:- [(:a . 1)])", 1, 1, "expected (:- ANTECEDENT CONSEQUENT)"),
    ("((:- [(:a . 1)] [(:b . 1)]) (:@ manner))", 1, 1, "lists keys like :manner"),
    ("(defrule r :colour red (:- [(:a . 1)] [(:a . 2)]))", 1, 1, "unknown option :colour"),
    ("(defrule r :score high (:- [(:a . 1)] [(:a . 2)]))", 1, 1, ":score expects a number"),
    ("(foo bar)", 1, 1, "expected a rule"),
    ("(:- (a b) [(:a . 2)])", 1, 1, "antecedent: expected a semspec"),
    ("(:- [(:a . (defun f (x) (body))) ] [(:a . 2)])", 1, 1, "a function pattern ignores the body"),
    ("((:- [(:a . 1)] [(:b . 1)]) (:- [(:c . 1)] [(:d . 1)]) (:@ :manner))", 1, 1, "exactly one rule"),
])
def test_bad_rule_files(text, line, column, words):
    with pytest.raises(ReadError) as info:
        load_rule_text(text, "bad.rules")
    e = info.value
    assert (e.file, e.line, e.column) == ("bad.rules", line, column)
    assert words in e.message, e.message


def test_rule_error_is_a_located_read_error():
    with pytest.raises(RuleError) as info:
        load_rule_text("\n\n   (:- [(:a . ?x)] [(:a . ?y)])", "f.rules")
    assert info.value.describe().startswith("f.rules:3:4: ")


# -- scopes ----------------------------------------------------------------------------------

def scope(*keys):
    return Scope(tuple(ScopeKey(Keyword(k.rstrip("*")), k.endswith("*")) for k in keys))


@pytest.mark.parametrize("keys, path, expected", [
    ((), (), True),
    ((), ("manner",), True),
    (("thing*", "manner"), ("manner",), True),
    (("thing*", "manner"), ("actee", "manner"), True),
    (("thing*", "manner"), (), False),
    (("thing*", "manner"), ("manner", "actee"), False),
    (("manner",), ("manner",), True),
    (("manner",), ("actee", "manner"), False),
    (("generalizedmeans",), ("manner",), True),      # manner is a sub-relation of generalizedMeans
    (("manner",), ("generalizedmeans",), False),
    (("thing*",), (), True),
    (("thing*",), ("a", "b", "c"), True),
    (("manner*", "actee"), ("manner", "manner", "actee"), True),
    (("manner*", "actee"), ("actee", "actee"), False),
])
def test_scope_matching(keys, path, expected):
    assert scope(*keys).matches(tuple(Keyword(k) for k in path), ONTO) is expected


@pytest.mark.parametrize("a, b, expected", [
    (("manner",), (), 1),
    (("thing*", "manner"), ("manner",), 1),           # longer wins
    (("manner",), ("generalizedmeans",), 1),          # sub-relation wins
    (("generalizedmeans",), ("manner",), -1),
    (("manner",), ("manner*",), 1),                   # unstarred over starred
    (("manner",), ("actee",), 0),                     # incomparable: equally specific
    (("manner",), ("manner",), 0),
])
def test_scope_specificity(a, b, expected):
    assert compare_scopes(scope(*a), scope(*b), ONTO) == expected


# -- ordering ---------------------------------------------------------------------------------

def chosen(rules_text, semspec_text):
    """Which rule rewrote first (each test rule writes its own :x)."""
    result = run_rules(rules_text + EXEC, semspec_text)
    return result.steps[0].rule


def test_longer_scope_wins():
    rules = """
    (defrule any (:- [(:q . 1)] [(:x . any)]))
    (defrule in-manner (:- [(:q . 1)] [(:x . in-manner)]) (:@ :thing* :manner))
    (:- [(:manner . [(:x . ?v)]) ...] [(:x . ?v)])"""
    assert chosen(rules, "[(:manner . [(:q . 1)])]") == "in-manner"


def test_sub_concept_scope_wins():
    rules = """
    (defrule means (:- [(:q . 1)] [(:x . means)]) (:@ :generalizedmeans))
    (defrule manner (:- [(:q . 1)] [(:x . manner)]) (:@ :manner))
    (:- [(:manner . [(:x . ?v)]) ...] [(:x . ?v)])"""
    assert chosen(rules, "[(:manner . [(:q . 1)])]") == "manner"


def test_unstarred_scope_wins():
    rules = """
    (defrule starred (:- [(:q . 1)] [(:x . starred)]) (:@ :manner*))
    (defrule plain (:- [(:q . 1)] [(:x . plain)]) (:@ :manner))
    (:- [(:manner . [(:x . ?v)]) ...] [(:x . ?v)])"""
    assert chosen(rules, "[(:manner . [(:q . 1)])]") == "plain"


def test_more_specific_antecedent_wins():
    rules = """
    (defrule general :score 5 (:- [(:q . ?any) ...] [(:x . general)]))
    (defrule specific (:- [(:q . 1) (:m nil) ...] [(:x . specific)]))"""
    assert chosen(rules, "[(:q . 1) (:r . 2)]") == "specific"


def test_score_breaks_specificity_ties():
    rules = """
    (defrule low :score 1 (:- [(:q . 1) ...] [(:x . low)]))
    (defrule high :score 2 (:- [(:q . 1) ...] [(:x . high)]))"""
    assert chosen(rules, "[(:q . 1)]") == "high"


def test_file_order_breaks_the_rest():
    rules = """
    (defrule first (:- [(:q . 1) ...] [(:x . first)]))
    (defrule second (:- [(:q . 1) ...] [(:x . second)]))"""
    assert chosen(rules, "[(:q . 1)]") == "first"


def test_incomparable_antecedents_fall_to_score():
    rules = """
    (defrule by-q (:- [(:q . 1) ...] [(:x . by-q)]))
    (defrule by-r :score 1 (:- [(:r . 2) ...] [(:x . by-r)]))"""
    assert chosen(rules, "[(:q . 1) (:r . 2)]") == "by-r"


# -- the interpreter ------------------------------------------------------------------------------

def test_phases_run_in_order_idiom_fusion_execution():
    rules = """
    (:- [(:step . 2)] [(:step . 3) (:done . (defun f (x) (* x 2)))])
    (:- [(:step . 1)] [(:step . 2)])
    (:- [(:step . 3) (:done . ?f)] [(:fn . ?f) (:args . (21))])"""
    result = run_rules(rules, "[(:step . 1)]")
    assert [s.phase for s in result.steps] == ["idiom", "fusion", "execution"]


def test_inner_semspecs_are_rewritten_first():
    rules = """
    (defrule outer (:- [(:q . 1) (:m . ?m)] [(:x . ?m)]))
    (defrule inner (:- [(:q . 1)] [(:q . 2)]))"""
    result = run_rules(rules + EXEC, "[(:q . 1) (:m . [(:q . 1)])]")
    assert [(s.rule, s.path) for s in result.steps][:2] == [("inner", ("m",)), ("outer", ())]
    assert to_string(result.program) == "[(:fn . list) (:args ([(:q . 2)]))]"


def test_trace_records_phase_rule_path_bindings_and_semspec():
    result = run_rules("(defrule r (:- [(:q . ?n) ...] [(:x . ?n) ...]))" + EXEC, "[(:q . 4) (:z . 1)]")
    step = result.steps[0]
    assert (step.phase, step.rule, step.path, step.bindings) == ("idiom", "r", (), {"?n": "4"})
    assert to_string(step.after) == "[(:x . 4) (:z . 1)]"
    assert result.to_json()["steps"][0] == {"phase": "idiom", "rule": "r", "rule_id": "r", "path": [],
                                            "bindings": {"?n": "4"}}


def test_uninterpretable_semspec_reports_what_was_reached():
    with pytest.raises(InterpretationError) as info:
        run_rules("(:- [(:x . 1)] [(:fn . list) (:args . ())])", "[(:dispositivematerialaction . juggle) (:actee . cup)]")
    text = info.value.describe()
    assert "[(:dispositivematerialaction . juggle) (:actee . cup)]" in text
    assert "no rule could interpret" in text and "top level" in text


def test_step_cap_names_the_rules_that_kept_firing():
    rules = "(defrule ping (:- [(:q . 1)] [(:q . 2)])) (defrule pong (:- [(:q . 2)] [(:q . 1)]))"
    with pytest.raises(InterpretationError) as info:
        run_rules(rules, "[(:q . 1)]", max_steps=50)
    assert "after 50 steps" in info.value.message
    assert "ping (50x)" not in info.value.message and "ping" in info.value.message and "pong" in info.value.message


def test_keyword_variables_and_substitution_in_bodies():
    rules = """
    (:- [(:f . (defun ?g (&key ?k) ...))]
        [(:fn . (defun call-it () (?g :?k 5))) (:args . nil)])
    (:- [(:f . g)] [(:f . (defun g (&key amount) (* amount 2)))])"""
    result = run_rules(rules, "[(:f . g)]")
    from semplan.rules import execute
    assert to_string(result.program["fn"]) == "(defun call-it () (g :amount 5))"
    assert execute(result.program, rules_from_text(rules)).value == 10


def test_unquote_evaluates_with_bindings_and_knowledge():
    rules = """
    (defun twice (x) (* 2 x))
    (:- [(:n . ?n)] [(:fn . list) (:args . ,(list (twice ?n) 'tableset))])"""
    result = run_rules(rules, "[(:n . 21)]")
    assert to_string(result.program["args"]) == "(42 tableset)"


def test_unquote_symbols_without_binding_stand_for_themselves():
    rules = """
    (defun get-obj (what n) (list what n))
    (:- [(:n . ?n)] [(:fn . list) (:args . ,(get-obj tableset ?n))])"""
    assert to_string(run_rules(rules, "[(:n . 2)]").program["args"]) == "(tableset 2)"


def test_failing_unquote_is_an_interpretation_error():
    with pytest.raises(InterpretationError, match="could not build its consequent"):
        run_rules("(:- [(:n . ?n)] [(:fn . list) (:args . ,(/ ?n 0))])", "[(:n . 1)]")


def test_new_functions_close_over_matched_and_sibling_functions():
    rules = """
    (:- [(:a . start)] [(:a . (defun base (x) (+ x 1)))])
    (:- [(:a . (defun base (?x) ...))]
        [(:a . (defun wrapped (?x) (helper (base ?x))))
         (:b . (defun helper (y) (* y 10)))])
    (:- [(:a . ?f) (:b . ?h)] [(:fn . ?f) (:args . (4))])"""
    from semplan.rules import execute
    base = rules_from_text(rules)
    result = interpret(read_semspec("[(:a . start)]"), base)
    assert execute(result.program, base).value == 50


def test_interpret_many_distractor_rules_same_result():
    plain = "(:- [(:q . 1)] [(:x . done)])" + EXEC
    distractors = "\n".join(f"(:- [(:q{i} . v{i}) (:w . ?w)] [(:x . ?w)])" for i in range(300))
    a = run_rules(plain, "[(:q . 1)]")
    b = run_rules(distractors + plain, "[(:q . 1)]")
    assert a.program == b.program and [s.rule.split(":")[0] for s in b.steps] == ["t.rules", "t.rules"]


def test_python_auxiliary_functions(tmp_path):
    from semplan.rules import load_rules
    rules = tmp_path / "aux.rules"
    rules.write_text("(:- [(:n . ?n)] [(:fn . list) (:args . ,(places-for ?n))])\n")
    base = load_rules([rules], aux={"places-for": lambda n: tuple(f"goal-{i}" for i in range(1, n + 1))})
    result = interpret(read_semspec("[(:n . 3)]"), base)
    assert to_string(result.program["args"]) == '("goal-1" "goal-2" "goal-3")'
