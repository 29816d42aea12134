"""CRAM failure semantics: hierarchy, with-failure-handling, retry/return, retry counters."""

import pytest

from semplan.lisp import Symbol, to_string
from semplan.plan import FailureTypes

from conftest import run

OP_DIV = """
(defun op (a b &key (f +)) (f a b))
(defun div (a b)
  (with-failure-handling
      ((zero-division-error (e)
         (print "Zero divisor!")
         (return)))
    (op a b :f /)))
"""


def ok(text: str, **kw) -> str:
    result = run(text, **kw)
    assert result.failure is None, result.failure
    return to_string(result.value)


def test_paper_op_and_div():
    result = run(OP_DIV + "(list (op 2 3) (div 6 3) (div 1 0))")
    assert to_string(result.value) == "(5 2 nil)"
    assert result.output == '"Zero divisor!"\n'


def test_required_hierarchy_exists():
    types = FailureTypes()
    for name in ["plan-failure", "high-level-failure", "low-level-failure", "designator-error",
                 "desig-not-resolved", "navigation-failure", "navigation-pose-unreachable",
                 "manipulation-failure", "manipulation-pose-unreachable", "gripping-failed",
                 "perception-object-not-found", "object-unstable", "zero-division-error", "retry-limit-exceeded"]:
        assert types.known(Symbol(name)), name
    assert types.is_a(Symbol("desig-not-resolved"), Symbol("designator-error"))
    assert types.is_a(Symbol("gripping-failed"), Symbol("plan-failure"))
    assert not types.is_a(Symbol("plan-failure"), Symbol("gripping-failed"))


def test_handler_for_a_supertype_catches_subtypes_and_binds_arguments():
    assert ok("(with-failure-handling ((manipulation-failure (obj why) (return (list obj why))))"
              "  (fail gripping-failed 'cup-1 'slipped))") == "(cup-1 slipped)"


def test_missing_handler_parameters_are_nil_and_extra_arguments_ignored():
    assert ok("(with-failure-handling ((plan-failure (a b c) (return (list a b c)))) (fail plan-failure 1))") \
        == "(1 nil nil)"
    assert ok("(with-failure-handling ((plan-failure () (return 'ok))) (fail plan-failure 1 2))") == "ok"


def test_define_failure_and_user_types():
    assert ok("(define-failure container-full high-level-failure)"
              "(with-failure-handling ((high-level-failure (n) (return n))) (fail container-full 3))") == "3"
    assert run("(fail contaner-full 1)").failure.type.name == "unknown-failure-type"
    assert run("(define-failure x no-such-parent)").failure.type.name == "unknown-failure-type"
    assert run("(with-failure-handling ((no-such-type () 1)) 2)").failure.type.name == "unknown-failure-type"


def test_fail_accepts_a_quoted_type():
    assert run("(fail 'gripping-failed 'cup)").failure.type.name == "gripping-failed"


def test_innermost_handler_first_then_fall_through_outward():
    program = """
    (with-failure-handling ((plan-failure (x) (print 'outer) (return 'outer-result)))
      (with-failure-handling ((plan-failure (x) (print 'inner)))
        (fail plan-failure 1)))"""
    result = run(program)
    assert result.output == "inner\nouter\n"
    assert to_string(result.value) == "outer-result"


def test_first_matching_clause_of_a_form_wins():
    assert ok("(with-failure-handling ((gripping-failed () (return 'specific)) (plan-failure () (return 'general)))"
              "  (fail gripping-failed))") == "specific"


def test_non_matching_handler_lets_failure_propagate():
    result = run("(with-failure-handling ((navigation-failure () (return 1))) (fail gripping-failed 'cup))")
    assert result.failure.type.name == "gripping-failed"
    assert [to_string(a) for a in result.failure.args_] == ["cup"]


def test_handler_runs_at_the_point_of_failure():
    """Dynamic bindings in effect where the failure happened are visible to the handler."""
    program = """
    (defvar *where* 'outside)
    (with-failure-handling ((plan-failure () (return *where*)))
      (let ((*where* 'inside)) (fail plan-failure)))"""
    assert ok(program) == "inside"


def test_retry_reruns_with_the_variables_current_values():
    program = """
    (let ((tries 0))
      (with-failure-handling ((plan-failure () (setf tries (+ tries 1)) (retry)))
        (when (< tries 3) (fail plan-failure))
        (list 'done tries)))"""
    assert ok(program) == "(done 3)"


def test_use_tray_pattern_setf_remaining_work_and_retry():
    program = """
    (define-failure container-full high-level-failure)
    (defun load (objs cap)
      (let ((picked 0))
        (with-failure-handling ((desig-not-resolved (e) (fail container-full picked)))
          (mapcar (lambda (o) (when (>= picked cap) (fail desig-not-resolved)) (setf picked (1+ picked)) o) objs))))
    (defun carry-all (objs)
      (let ((trips nil))
        (with-failure-handling
            ((container-full (n)
               (setf trips (cons (subseq objs 0 n) trips))
               (setf objs (subseq objs n))
               (retry)))
          (load objs 2)
          (setf trips (cons objs trips)))
        (reverse trips)))
    (carry-all '(c1 c2 c3 c4 c5))"""
    result = run(program)
    assert to_string(result.value) == "((c1 c2) (c3 c4) (c5))"
    handled = [n for n in result.tasks.root.walk() if n.kind == "handler"]
    assert [n.name for n in handled] == ["handle desig-not-resolved", "handle container-full"] * 2
    # the failing inner handler records the failure it signalled
    assert handled[0].status == "failed" and handled[0].failure.type.name == "container-full"


def test_nested_handlers_signal_a_different_failure_outward():
    program = """
    (define-failure container-full high-level-failure)
    (with-failure-handling ((container-full (n) (return (list 'full n))))
      (with-failure-handling ((desig-not-resolved () (fail container-full 2)))
        (fail desig-not-resolved)))"""
    assert ok(program) == "(full 2)"


def test_a_failure_inside_a_handler_is_not_offered_to_the_same_form():
    program = """
    (with-failure-handling ((plan-failure (x) (print x) (fail plan-failure (+ x 1))))
      (fail plan-failure 1))"""
    result = run(program)
    assert result.output == "1\n"
    assert to_string(result.failure.args_[0]) == "2"


def test_return_without_value_is_nil():
    assert ok("(with-failure-handling ((plan-failure () (return))) (fail plan-failure))") == "nil"


def test_retry_limit():
    result = run("(with-failure-handling ((plan-failure () (retry))) (fail plan-failure))", max_retries=7)
    assert result.failure.type.name == "retry-limit-exceeded"
    assert to_string(result.failure.args_[0]) == "8"


def test_default_retry_limit_is_100():
    program = "(let ((n 0)) (with-failure-handling ((retry-limit-exceeded () (return n)))" \
              "  (with-failure-handling ((gripping-failed () (setf n (+ n 1)) (retry))) (fail gripping-failed))))"
    assert ok(program) == "101"  # the first run and 100 retries fail; the 101st retry is refused


def test_retry_counters():
    program = """
    (let ((attempts 0))
      (with-retry-counters ((tries 2))
        (with-failure-handling ((gripping-failed () (do-retry tries (retry))))
          (setf attempts (+ attempts 1))
          (fail gripping-failed attempts))))"""
    result = run(program)
    assert result.failure.type.name == "gripping-failed"
    assert to_string(result.failure.args_[0]) == "3"  # one try plus two retries


def test_retry_and_return_outside_handlers():
    assert run("(retry)").failure.type.name == "control-error"
    assert run("(return 1)").failure.type.name == "control-error"


def test_dynamic_bindings_restored_after_a_failure():
    program = """
    (defvar *speed* 1)
    (defun fast () (let ((*speed* 99)) (fail navigation-failure *speed*)))
    (list (with-failure-handling ((navigation-failure (s) (return s))) (fast)) *speed*)"""
    assert ok(program) == "(99 1)"
    result = run("(defvar *speed* 1) (defun fast () (let ((*speed* 99)) (fail navigation-failure)))"
                 "(with-failure-handling ((navigation-failure () (return *speed*))) (fast))")
    assert to_string(result.value) == "99"  # handler at point of failure sees the inner binding
    result = run("(defvar *speed* 1) (defun fast () (let ((*speed* 99)) (fail navigation-failure)))"
                 "(try-in-order (fast) *speed*)")
    assert to_string(result.value) == "1"  # after unwinding, restored


@pytest.mark.parametrize("kind", ["zero-division-error", "type-error", "unknown-function"])
def test_language_errors_can_be_handled(kind):
    programs = {"zero-division-error": "(/ 1 0)", "type-error": "(+ 'a 1)", "unknown-function": "(nope)"}
    assert ok(f"(with-failure-handling (({kind} () (return 'caught))) {programs[kind]})") == "caught"
