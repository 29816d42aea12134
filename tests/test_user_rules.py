"""Rules and scenes as users write them: function objects, layering over the shipped rules,
located checks, call sites of unknown functions, stable rule identities."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from semplan.cli import app
from semplan.lisp.reader import read
from semplan.rules import execute, interpret, load_rules, rules_from_text
from semplan.rules.check import check_rules, may_match
from semplan.rules.loader import load_rule_text
from semplan.rules.rule import Scope, ScopeKey, scope_covers
from semplan.semspec import default_ontology, read_semspec
from semplan.semspec.ontology import key
from semplan.semspec.semspec import CONSEQUENT, to_semspec

runner = CliRunner()
ROOT = Path(__file__).parent.parent


def run_value(rules_text: str, semspec: str):
    base = rules_from_text(rules_text)
    program = interpret(read_semspec(semspec), base).program
    return execute(program, base).value


# -- 1. function objects ------------------------------------------------------------------------

def test_a_lambda_consequent_is_a_function_object_closing_over_the_bindings():
    rules = "(:- [(:action . add) (:by . ?n)] [(:fn . (lambda (x) (+ x ?n))) (:args . (7))])"
    assert run_value(rules, "[(:action . add) (:by . 5)]") == 12


def test_function_names_a_knowledge_a_builtin_or_a_sibling_function():
    rules = """
    (defun tenfold (x) (* 10 x))
    (:- [(:action . k)] [(:fn . (function tenfold)) (:args . (7))])
    (:- [(:action . b)] [(:fn . #'list) (:args . (1 2))])
    (:- [(:action . s)] [(:fn . (function twice)) (:helper . (defun twice (x) (* 2 x))) (:args . (7))])
    """
    assert run_value(rules, "[(:action . k)]") == 70
    assert run_value(rules, "[(:action . b)]") == (1, 2)
    assert run_value(rules, "[(:action . s)]") == 14


def test_a_closure_built_by_an_unquoted_expression_is_a_function_object():
    rules = """
    (defun adder (n) (lambda (x) (+ x n)))
    (:- [(:action . add) (:by . ?n)] [(:fn . ,(adder ?n)) (:args . (7))])
    """
    assert run_value(rules, "[(:action . add) (:by . 3)]") == 10


def test_lambdas_defuns_and_closures_see_the_same_bindings():
    rules = """
    (defun make (n) (lambda (x) (* x n)))
    (:- [(:how . lambda) (:n . ?n)] [(:fn . (lambda (x) (* x ?n))) (:args . (6))])
    (:- [(:how . defun) (:n . ?n)] [(:fn . (defun times (x) (* x ?n))) (:args . (6))])
    (:- [(:how . closure) (:n . ?n)] [(:fn . ,(make ?n)) (:args . (6))])
    """
    values = {how: run_value(rules, f"[(:how . {how}) (:n . 4)]") for how in ("lambda", "defun", "closure")}
    assert values == {"lambda": 24, "defun": 24, "closure": 24}


def test_a_lambda_in_a_consequent_can_be_run_from_the_cli(tmp_path):
    rules = tmp_path / "inc.rules"
    rules.write_text("(declare-keys :action :by)\n"
                     "(:- [(:action . inc) (:by . ?n)] [(:fn . (lambda (x) (+ x ?n))) (:args . (1))])\n")
    spec = tmp_path / "inc.semspec"
    spec.write_text("[(:action . inc) (:by . 41)]\n")
    result = runner.invoke(app, ["run", "-f", str(spec), "--rules", str(rules), "--scene", "none", "--json"])
    assert result.exit_code == 0, result.stderr
    assert json.loads(result.stdout)["value"] == "42"


# -- 2. --rules adds to the shipped rules ---------------------------------------------------------

WAVE = """;; a new action beside the shipped ones: wave at a place, using the shipped knowledge
(defrule wave :category execution
  (:- [(:dispositivematerialaction . wave) (:actee . ?where)]
      [(:fn . (defun wave-at (place)
                (go-to (a location (near place)))
                *grasp-strength*))
       (:args . (?where))]))
"""


def test_a_user_rule_file_adds_an_action_to_the_shipped_rules(tmp_path):
    rules = tmp_path / "wave.rules"
    rules.write_text(WAVE)
    spec = tmp_path / "wave.semspec"
    spec.write_text("[(:dispositivematerialaction . wave) (:actee . (a location (on destination-table)))]\n")
    result = runner.invoke(app, ["run", "-f", str(spec), "--rules", str(rules), "--json"])
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["success"] and data["navigations"] == 1
    shipped = runner.invoke(app, ["run", "-f", str(ROOT / "examples" / "set-table.semspec"), "--rules", str(rules),
                                  "--json"])
    assert shipped.exit_code == 0, shipped.stderr   # the shipped actions still work beside it
    assert json.loads(shipped.stdout)["goal"] == {"satisfied": 4, "total": 4}


def test_no_shipped_rules_replaces_them_and_the_checks_say_what_is_missing(tmp_path):
    rules = tmp_path / "wave.rules"
    rules.write_text(WAVE)
    result = runner.invoke(app, ["rules", "check", str(rules), "--no-shipped-rules"])
    assert result.exit_code == 1
    assert f"{rules}:6:17: rule wave: reads *grasp-strength*, which no defvar or defparameter defines" \
        in result.stdout
    assert runner.invoke(app, ["rules", "check", str(rules)]).exit_code == 0
    assert runner.invoke(app, ["interpret", "--no-shipped-rules", "-f", "x.semspec"]).exit_code == 2
    nothing = runner.invoke(app, ["rules", "check", "--no-shipped-rules"])
    assert nothing.exit_code == 2 and "needs the rule files" in nothing.stderr


MY_GRASP = """;; My grasp: it says so, then does what the shipped one does.
(:- [(:dispositivematerialaction . grasp) ...]
    [(:dispositivematerialaction .
      (defun grasp (o) (print 'mine) (go-to (a location (near o))) (perceive o) (pick o))) ...])
"""
GRASP = "[(:dispositivematerialaction . grasp) (:actee . (an object (type cup)))]\n"


@pytest.fixture()
def my_grasp(tmp_path):
    """A user's rule tying the shipped grasp rule (same antecedent, scope and score), and a semspec for it."""
    (tmp_path / "mine.rules").write_text(MY_GRASP)
    (tmp_path / "grasp.semspec").write_text(GRASP)
    return tmp_path / "mine.rules", tmp_path / "grasp.semspec"


def test_a_user_rule_tying_a_shipped_one_overrides_it(my_grasp):
    from semplan import run
    from semplan.rules import shipped_rule_paths

    mine, spec = my_grasp
    interpreted = runner.invoke(app, ["interpret", "-f", str(spec), "--rules", str(mine), "--json"])
    assert interpreted.exit_code == 0, interpreted.stderr
    assert [s["rule"] for s in json.loads(interpreted.stdout)["steps"]][0] == "mine.rules:2"
    ran = runner.invoke(app, ["run", "-f", str(spec), "--rules", str(mine), "--json"])
    assert ran.exit_code == 0, ran.stderr
    assert json.loads(ran.stdout)["output"] == "mine\n" and json.loads(ran.stdout)["picks"] == 1
    shipped = json.loads(runner.invoke(app, ["run", "-f", str(spec), "--json"]).stdout)
    assert shipped["output"] == "" and shipped["picks"] == 1                    # the shipped grasp says nothing
    semspec = read_semspec(GRASP)
    for base in (load_rules([mine], shipped=True), load_rules([mine, *shipped_rule_paths()])):   # in any order
        assert interpret(semspec, base).steps[0].rule == "mine.rules:2"
    assert run(semspec, rules=load_rules([mine], shipped=True), seed=0).result.output == "mine\n"


def test_rules_check_says_a_user_rule_overrides_a_shipped_one(my_grasp):
    mine, _ = my_grasp
    checked = runner.invoke(app, ["rules", "check", str(mine)])
    assert checked.exit_code == 0 and "0 problem(s), 1 override(s) of shipped rules" in checked.stdout
    assert f"{mine}:2:1: rule mine.rules:2 overrides the shipped rule 2-transport.rules:152 (" in checked.stdout
    assert "2-transport.rules:152)" in checked.stdout and "can never fire" not in checked.stdout
    (problem,) = check_rules(load_rules([mine], shipped=True))
    assert problem.kind == "overrides" and problem.related[0].endswith("2-transport.rules:152:1")


def test_between_user_files_the_later_one_wins_a_tie_and_the_earlier_rule_can_never_fire(my_grasp, tmp_path):
    mine, spec = my_grasp
    theirs = tmp_path / "theirs.rules"
    theirs.write_text(MY_GRASP.replace("'mine", "'theirs"))
    base = load_rules([mine, theirs], shipped=True)
    assert interpret(read_semspec(GRASP), base).steps[0].rule == "theirs.rules:2"
    problems = {(p.kind, p.where.rsplit("/", 1)[-1]): p.message for p in check_rules(base)}
    assert set(problems) == {("never-fires", "mine.rules:2:1"), ("overrides", "theirs.rules:2:1")}
    assert problems[("never-fires", "mine.rules:2:1")].startswith(
        "rule mine.rules:2 can never fire: rule theirs.rules:2 (")
    assert "by file order only (a later file overrides an earlier one;" in problems[("never-fires", "mine.rules:2:1")]


def test_load_rules_shipped_loads_a_file_once(tmp_path):
    from semplan.rules import shipped_rule_paths

    twice = load_rules([*shipped_rule_paths(), *shipped_rule_paths()[0].iterdir()], shipped=True)
    once = load_rules([], shipped=True)
    assert len(twice.rules) == len(once.rules) and len(twice.knowledge) == len(once.knowledge)


def test_no_shipped_lexicon_and_ontology(tmp_path):
    shipped = yaml.safe_load((ROOT / "src" / "semplan" / "data" / "lexicon" / "english.yaml").read_text())
    shipped["verbs"] = {"shift": ["affectingspatialaction", "move"]}
    words = tmp_path / "words.yaml"
    words.write_text(yaml.safe_dump(shipped))
    sentence = "{} the red cup to the other table"
    only = runner.invoke(app, ["parse", sentence.format("shift"), "--lexicon", str(words), "--no-shipped-lexicon"])
    assert only.exit_code == 0, only.stderr
    gone = runner.invoke(app, ["parse", sentence.format("move"), "--lexicon", str(words), "--no-shipped-lexicon"])
    assert gone.exit_code == 2 and "move" in gone.stderr
    both = runner.invoke(app, ["parse", sentence.format("move"), "--lexicon", str(words)])
    assert both.exit_code == 0, both.stderr   # added to the shipped words, not replacing them
    assert runner.invoke(app, ["parse", "move the cup", "--no-shipped-lexicon"]).exit_code == 2
    from test_ontology import OWL
    owl = tmp_path / "k.owl"
    owl.write_text(OWL)
    rules = tmp_path / "pour.rules"
    rules.write_text("(:- [(:pouringvessel . ?v) (:actee . ?v)] [(:fn . list) (:args (?v))])\n")
    mixed = runner.invoke(app, ["rules", "check", str(rules), "--ontology", str(owl)])
    assert mixed.exit_code == 0, mixed.stdout
    alone = runner.invoke(app, ["rules", "check", str(rules), "--ontology", str(owl), "--no-shipped-ontology",
                                "--no-shipped-rules"])
    assert alone.exit_code == 1 and "key :actee is neither in the ontology" in alone.stdout
    assert runner.invoke(app, ["rules", "check", str(rules), "--no-shipped-ontology"]).exit_code == 2


# -- 3. checks, located ---------------------------------------------------------------------------

TYPOS = """(defun find-place (x) x)
(:- [(:dispositive-materal-action . set) (:actee . ?x)]
    [(:fn . (defun go (o) (find-plac o) (print stray))) (:args . (?x))])
(:- [(:actee . ?y) (:dispositivematerialaction . lay)] [(:fn . (defun lay (o) (list o))) (:args . (?y))])
(:- [(:dispositivematerialaction . lay) (:actee . ?z)] [(:fn . (defun lay2 (o) o)) (:args . (?z))])
(:- [(:affectingspatialaction . fly) ...] [(:affectingspatialaction . soar) ...])
(:- [(:affectingspatialaction . soar) ...] [(:affectingspatialaction . fly) ...])
(:- [(:affectingspatialaction . spin) ...] [(:affectingspatialaction . spin) (:manner . fast) ...])
"""


@pytest.fixture()
def typos(tmp_path):
    path = tmp_path / "typos.rules"
    path.write_text(TYPOS)
    return path


def test_every_kind_of_problem_is_found_with_its_place(typos):
    problems = check_rules(load_rules([typos], shipped=True))
    found = {(p.kind, p.where.rsplit("/", 1)[-1]) for p in problems}
    assert found == {("unknown-key", "typos.rules:2:6"), ("unknown-function", "typos.rules:3:27"),
                     ("unbound-variable", "typos.rules:3:48"), ("never-fires", "typos.rules:5:1"),
                     ("rewrite-cycle", "typos.rules:7:1"), ("rewrite-cycle", "typos.rules:8:1")}
    text = "\n".join(map(str, problems))
    assert "did you mean dispositivematerialaction?" in text
    assert "calls find-plac, which no rule, builtin or knowledge file defines; did you mean find-place" in text
    assert "uses the variable stray, which nothing binds" in text
    assert "rule typos.rules:5 can never fire: rule typos.rules:4" in text


def test_failure_types_in_fail_and_handlers_must_be_declared():
    base = rules_from_text("(define-failure tray-full plan-failure)\n"
                           "(:- [(:actee . ?x)] [(:fn . (defun j (o) (with-failure-handling ((tray-ful (e) (return 1))\n"
                           "  (plan-failure () (return 2))) (fail tray-full o) (fail trayfull o)))) (:args . (?x))])\n",
                           "f.rules")
    problems = check_rules(base)
    assert [(p.kind, p.where) for p in problems] == [("unknown-failure-type", "f.rules:2:66"),
                                                     ("unknown-failure-type", "f.rules:3:52")]
    assert "did you mean tray-full?" in problems[0].message


def test_rules_check_exits_1_and_run_warns_and_goes_on(typos, tmp_path):
    checked = runner.invoke(app, ["rules", "check", str(typos), "--json"])
    assert checked.exit_code == 1
    assert len(json.loads(checked.stdout)["problems"]) == 6
    result = runner.invoke(app, ["run", "-f", str(ROOT / "examples" / "set-table.semspec"), "--rules", str(typos),
                                 "--json"])
    assert result.exit_code == 0
    assert result.stderr.count("warning: ") == 6 and f"warning: {typos}:3:27: rule typos.rules:2" in result.stderr


def test_a_misspelled_key_in_a_semspec_is_named_before_the_rules_give_up(tmp_path):
    spec = tmp_path / "typo.semspec"
    spec.write_text("[(:dispositive-materal-action . set) (:actee . table)]\n")
    result = runner.invoke(app, ["run", "-f", str(spec)])
    assert result.exit_code == 2
    assert "key :dispositivemateralaction is neither in the ontology" in result.stderr
    assert "did you mean dispositivematerialaction?" in result.stderr


def test_clean_rule_sets_check_clean():
    assert check_rules(load_rules([], shipped=True)) == []
    assert check_rules(load_rules([ROOT / "examples" / "arithmetic.rules"])) == []


def test_declared_keys_and_what_they_cover(tmp_path):
    text = "(:- [(:a . arithmetic-op) ...] [(:a . (defun op (a b) (+ a b))) ...])\n"
    assert [p.kind for p in check_rules(rules_from_text(text))] == ["unknown-key"]
    assert check_rules(rules_from_text("(declare-keys :a)\n" + text)) == []
    with pytest.raises(Exception, match="declare-keys :KEY"):
        load_rule_text("(declare-keys a)", "bad.rules")


def test_higher_score_and_more_specific_scope_shadow_but_alternatives_do_not():
    onto = default_ontology()
    scored = rules_from_text("(defrule low :score 1 (:- [(:actee . ?x)] [(:fn . list) (:args (?x))]))\n"
                             "(defrule high :score 2 (:- [(:actee . ?y)] [(:fn . list) (:args (?y))]))\n")
    assert [(p.kind, p.message.split(" can")[0]) for p in check_rules(scored)] == [("never-fires", "rule low")]
    alternatives = rules_from_text(
        "(defrule a :alternative t (:- [(:actee . ?x)] [(:fn . list) (:args (?x))]))\n"
        "(defrule b :alternative t (:- [(:actee . ?y)] [(:fn . list) (:args (?y))]))\n")
    assert check_rules(alternatives) == []
    anywhere = Scope()
    every = Scope((ScopeKey(key("thing"), True),))
    manner = Scope((ScopeKey(key("thing"), True), ScopeKey(key("manner"), False)))
    assert scope_covers(every, anywhere, onto) and scope_covers(anywhere, manner, onto)
    assert not scope_covers(manner, every, onto) and scope_covers(every, manner, onto)


def test_may_match_treats_copied_values_as_anything_but_computed_ones_as_unknown():
    onto = default_ontology()
    pattern = read_semspec("[(:actee . cup)]")
    assert may_match(pattern, to_semspec(read("[(:actee . ?x)]"), CONSEQUENT), onto)
    assert not may_match(pattern, to_semspec(read("[(:actee . ,(f ?x))]"), CONSEQUENT), onto)  # only might
    assert not may_match(pattern, to_semspec(read("[(:manner . x) ...]"), CONSEQUENT), onto)
    assert not may_match(pattern, to_semspec(read("[(:actee . tray)]"), CONSEQUENT), onto)
    assert not may_match(pattern, to_semspec(read("[(:actee . cup) (:manner . x)]"), CONSEQUENT), onto)


# -- 4. unknown functions at run time -------------------------------------------------------------

def test_an_unknown_function_at_run_time_names_the_rule_line_and_near_names(tmp_path):
    rules = tmp_path / "lok.rules"
    rules.write_text("(declare-keys :action)\n(defun get-loc (x) x)\n"
                     "(:- [(:action . find) (:actee . ?x)]\n"
                     "    [(:fn . (defun finder (o) (get-lok o))) (:args . (?x))])\n")
    spec = tmp_path / "find.semspec"
    spec.write_text("[(:action . find) (:actee . 3)]\n")
    result = runner.invoke(app, ["run", "-f", str(spec), "--rules", str(rules), "--scene", "none"])
    assert result.exit_code == 1
    assert f"unknown-function get-lok (called at {rules}:4:31; did you mean get-loc?)" in result.stderr


def test_an_unknown_function_in_a_program_names_its_form(tmp_path):
    program = tmp_path / "p.lisp"
    program.write_text("(defun pick-cup (x) x)\n(defun go (c)\n  (pick-cpu c))\n(go 1)\n")
    result = runner.invoke(app, ["run", "--program", str(program), "--scene", "none", "--json"])
    failure = json.loads(result.stdout)["failure"]
    assert failure["type"] == "unknown-function"
    assert failure["detail"] == f"called at {program}:3:3; did you mean pick-cup?"


# -- 5. stable rule identities --------------------------------------------------------------------

def test_rule_ids_survive_edits_elsewhere_and_follow_the_rule_text():
    rule = "(:- [(:actee . ?x)] [(:fn . list) (:args (?x))])"
    first = load_rule_text(rule, "a.rules").rules[0]
    moved = load_rule_text(";; a comment\n\n(defun f () 1)\n" + rule.replace(" ", "   "), "a.rules").rules[0]
    changed = load_rule_text(rule.replace("list", "vector"), "a.rules").rules[0]
    named = load_rule_text(f"(defrule listing {rule})", "a.rules").rules[0]
    assert first.id == moved.id and first.name != moved.name and first.id.startswith("rule-")
    assert changed.id != first.id and named.id == "listing"


def test_scores_that_match_no_rule_are_reported(tmp_path):
    scores = tmp_path / "s.yaml"
    scores.write_text("scores:\n  no-such-rule: 0.5\n")
    result = runner.invoke(app, ["run", "set the table for two", "--scores", str(scores), "--seeds", "1", "--json"])
    assert result.exit_code == 0, result.stderr
    assert "the score for no-such-rule matches no rule" in result.stderr


def test_a_learned_score_follows_an_anonymous_rule_through_an_edit_of_its_file():
    rule = "(:- [(:actee . ?x)] [(:fn . list) (:args (?x))])\n"
    before = rules_from_text(rule, "a.rules")
    scores = {before.rules[0].id: 0.75}
    after = rules_from_text(";; a new first rule moves this one down\n(:- [(:manner . ?m)] [(:fn . list) (:args (?m))])\n"
                            + rule, "a.rules")
    after.score_adjustments = dict(scores)
    moved = next(r for r in after.rules if r.id == before.rules[0].id)
    assert moved.line == 3 and after.score(moved) == 0.75 and after.unmatched_scores() == []
    edited = rules_from_text(rule.replace("list", "vector"), "a.rules")
    edited.score_adjustments = dict(scores)
    assert edited.unmatched_scores() == [before.rules[0].id] and edited.score(edited.rules[0]) == 0.0


def test_code_users_write_checks_clean(tmp_path):
    """Rest parameters, apply and #', let* chains, dolist, cond, handler variables, keyword defaults,
    dynamic variables bound by a let and read elsewhere, an ,expr result that only might re-match."""
    fixture = Path(__file__).parent / "fixtures" / "idioms-users-write.rules"
    assert [str(p) for p in check_rules(load_rules([fixture], shipped=True))] == []
    knowledge = tmp_path / "k.lisp"
    knowledge.write_text("(declare-keys :job)\n(defun f () 1)\n")
    base = load_rules([knowledge])
    assert "job" in base.declared_keys and len(base.knowledge) == 1


def test_a_user_rule_that_undoes_a_shipped_one_is_reported_in_the_users_file(tmp_path):
    undo = tmp_path / "undo.rules"
    undo.write_text("(:- [(:affectingspatialaction . move) ...] [(:affectingspatialaction . bring) ...])\n")
    result = runner.invoke(app, ["rules", "check", str(undo)])
    assert result.exit_code == 1
    assert f"{undo}:1:1: idiom rules undo each other" in result.stdout and "3-language.rules:5" in result.stdout


def test_two_rules_with_one_name_are_reported():
    base = rules_from_text("(defrule dup (:- [(:actee . ?x)] [(:fn . list) (:args (?x))]))\n"
                           "(defrule dup (:- [(:manner . ?x)] [(:fn . list) (:args (?x))]))\n", "d.rules")
    (problem,) = check_rules(base)
    assert problem.kind == "redefinition" and problem.where == "d.rules:2:1" and "first at d.rules:1:1" in str(problem)


def test_a_cycle_through_a_copied_value_is_found():
    """The rule swaps two values: its result matches it again through the variable it copied."""
    base = rules_from_text("(:- [(:affectingspatialaction . fly) (:actee . ?x) ...]"
                           " [(:affectingspatialaction . ?x) (:actee . fly) ...])\n", "w.rules")
    assert [p.kind for p in check_rules(base)] == ["rewrite-cycle"]
