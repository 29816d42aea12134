"""Special forms declare how they read their sub-forms beside their compilers, and the rule checker walks
code by those declarations: what it calls unbound is what the evaluator finds unbound."""

from __future__ import annotations

import pytest

from semplan.lisp.evaluator import Compiler, declare_forms, make_entry, syntax_error
from semplan.lisp.functions import parse_lambda_list
from semplan.lisp.printer import to_string
from semplan.lisp.reader import read
from semplan.lisp.scoping import CODE_ONLY, Part, Scoping, sub_forms
from semplan.lisp.types import Symbol
from semplan.plan import PlanContext, evaluate, plan_language
from semplan.rules import rules_from_text
from semplan.rules.check import check_rules


def rule_with(code: str) -> str:
    """A rule whose program is a function of ``o`` running ``code``."""
    return f"(define-failure oops plan-failure)\n(:- [(:actee . ?x)] [(:fn . (defun f (o) {code})) (:args . (?x))])\n"


def unbound_in_check(code: str, **kwargs) -> list[str]:
    return [p.message for p in check_rules(rules_from_text(rule_with(code), "s.rules"), **kwargs)
            if p.kind == "unbound-variable"]


def unbound_at_run_time(code: str) -> bool:
    result = evaluate(f"(define-failure oops plan-failure) (defun f (o) {code}) (f 1)", "<t>",
                      PlanContext(plan_language()))
    return result.failure is not None and result.failure.type.name == "unbound-variable"


@pytest.mark.parametrize("code, unbound", [
    ("(let ((a 1)) (list a o))", False),
    ("(let ((a 1) (b a)) b)", True),                                   # let: values outside the new names
    ("(let* ((a 1) (b a)) b)", False),                                 # let*: each sees the ones before
    ("(progn (let ((a 1)) a) a)", True),                               # a binding ends with its form
    ("(dolist (x (list 1 2) x) x)", False),                            # the result sees the loop variable
    ("(progn (dolist (x (list 1)) x) x)", True),
    ("((lambda (a &optional (b a) &key (c b)) c) 1)", False),          # a default sees the parameters before
    ("((lambda (&optional (b a) a) b))", True),
    ("(with-retry-counters ((n 1) (m n)) m)", True),                   # counters: counts outside them
    ("(with-retry-counters ((n 1)) (do-retry n 1))", False),
    ("(with-failure-handling ((oops (e) (return e))) (fail oops o))", False),
    ("(with-failure-handling ((oops (e) (return e))) e)", True),       # a handler's parameter is its own
    ("(cond ((= o 1) zz) (t 1))", True),
    ("(setf y 1)", False),                                             # a setf makes a global
    ("(list (quote zz) (a location (near zz)))", False),               # data, and a property standing for itself
    ("(progn (defvar *v* 1) *v*)", False),
])
def test_the_checker_binds_what_the_evaluator_binds(code, unbound):
    assert unbound_at_run_time(code) is unbound
    assert bool(unbound_in_check(code)) is unbound


def _with_symbol(c: Compiler, form: tuple):
    """``(with-symbol (name) body...)``: ``name`` is bound to the symbol ``cup`` in the body."""
    if len(form) < 2:
        raise syntax_error(form, "(with-symbol (name) body...)")
    entry = make_entry(c, parse_lambda_list(form[1], "with-symbol"), form[2:], "with-symbol")
    return lambda ctx, env: entry(ctx, [Symbol("cup")], env)


def test_a_new_form_declared_once_is_checked_as_it_compiles():
    code = "(list (with-symbol (c) (list c o)) c)"       # c is bound inside the form only
    declared = plan_language().extend(declare_forms({"with-symbol": (_with_symbol, Scoping((Part.PARAMS,)))}))
    result = evaluate("(defun f (o) (with-symbol (c) (list c o))) (f 1)", "<t>", PlanContext(declared))
    assert result.failure is None and to_string(result.value) == "(cup 1)"
    assert unbound_in_check(code, language=declared) == ["rule s.rules:2: uses the variable c, which nothing binds"]
    as_code = plan_language().extend(declare_forms({"with-symbol": (_with_symbol, CODE_ONLY)}))
    problems = check_rules(rules_from_text(rule_with(code), "s.rules"), language=as_code)
    assert sorted(p.kind for p in problems) == ["unbound-variable", "unbound-variable", "unknown-function"]  # (c) a call


def test_sub_forms_pairs_each_sub_form_with_its_role():
    setf = Scoping(rest=(Part.VARIABLE_NAME, Part.CODE))
    assert [p for p, _ in sub_forms(setf, read("(setf a 1 b 2)"))] == [Part.VARIABLE_NAME, Part.CODE] * 2
    defvar = Scoping((Part.VARIABLE_NAME, Part.CODE), rest=(Part.DATA,))
    assert [p for p, _ in sub_forms(defvar, read('(defvar *x* 1 "doc")'))] == [Part.VARIABLE_NAME, Part.CODE, Part.DATA]
    language = plan_language()
    assert language.special_forms[Symbol("let*")].scoping.parts == (Part.SEQUENTIAL_BINDINGS,)
    assert all(form.scoping is not None for form in language.special_forms.values())
