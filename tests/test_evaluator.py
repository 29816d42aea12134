"""The evaluator: special forms, function objects, dynamic variables, builtins, output."""

import pytest

from semplan.lisp import Function, Symbol, to_string

from conftest import run


def value(text: str) -> str:
    result = run(text)
    assert result.failure is None, result.failure
    return to_string(result.value)


def failure_type(text: str) -> str:
    result = run(text)
    assert result.failure is not None, f"expected a failure, got {to_string(result.value)}"
    return result.failure.type.name


@pytest.mark.parametrize("text, expected", [
    ("(quote (a b))", "(a b)"),
    ("'x", "x"),
    ("(if nil 1 2)", "2"),
    ("(if 0 1 2)", "1"),
    ("(if nil 1)", "nil"),
    ("(when t 1 2)", "2"),
    ("(unless t 1)", "nil"),
    ("(cond ((= 1 2) 'a) ((= 1 1) 'b) (t 'c))", "b"),
    ("(cond (nil 1) (3))", "3"),
    ("(progn 1 2 3)", "3"),
    ("(progn)", "nil"),
    ("(let ((a 1) (b 2)) (+ a b))", "3"),
    ("(let ((a 1)) (let ((a 2) (b a)) b))", "1"),
    ("(let* ((a 1) (b (+ a 1))) b)", "2"),
    ("(let ((x 1)) (setf x (+ x 1)) x)", "2"),
    ("(let ((x 1) (y 2)) (setq x 10 y 20) (list x y))", "(10 20)"),
    ("(and 1 2 3)", "3"),
    ("(and 1 nil 3)", "nil"),
    ("(or nil 2)", "2"),
    ("(or)", "nil"),
    ("(not nil)", "t"),
    ("(funcall (lambda (x) (* x x)) 5)", "25"),
    ("(apply #'+ 1 2 '(3 4))", "10"),
    ("(funcall 'car '(a b))", "a"),
    ("(defun f (a &optional (b 10) &rest r) (list a b r)) (list (f 1) (f 1 2 3 4))", "((1 10 nil) (1 2 (3 4)))"),
    ("(defun g (&key (x 1) y) (list x y)) (list (g) (g :y 2) (g :y 3 :x 4))", "((1 nil) (1 2) (4 3))"),
    ("(defun h (a &key (b (* a 2))) b) (h 4)", "8"),
    ("(let ((n 0)) (dolist (x '(1 2 3) n) (setf n (+ n x))))", "6"),
])
def test_special_forms(text, expected):
    assert value(text) == expected


def test_defun_yields_a_function_object():
    result = run("(defun op (a b &key (f +)) (f a b))")
    fn = result.value
    assert isinstance(fn, Function) and fn.name is Symbol("op")
    assert fn.params.required == (Symbol("a"), Symbol("b"))
    assert [n.name for n, _ in fn.params.keys] == ["f"]
    assert to_string(fn) == "(defun op (a b &key (f +)) (f a b))"


def test_lisp_1_functions_are_values():
    assert value("(defun twice (f x) (f (f x))) (twice (lambda (y) (* 2 y)) 3)") == "12"
    assert value("(defun op (a b &key (f +)) (f a b)) (list (op 1 2) (op 6 3 :f /) (op 2 5 :f max))") == "(3 2 5)"


def test_closures_capture_their_environment():
    assert value("(defun adder (n) (lambda (x) (+ x n))) (let ((add3 (adder 3))) (add3 4))") == "7"
    assert value("(defun counter () (let ((n 0)) (lambda () (setf n (+ n 1))))) "
                 "(let ((c (counter))) (c) (c) (c))") == "3"


def test_dynamic_variables_are_seen_by_callees_and_restored():
    program = """
    (defvar *grasp-strength* 10)
    (defun grasp (o) *grasp-strength*)
    (defun grasp* (o) (let ((*grasp-strength* (* *grasp-strength* 3))) (grasp o)))
    (list (grasp* 'cup) (grasp 'cup) *grasp-strength*)"""
    assert value(program) == "(30 10 10)"


def test_setf_of_a_dynamic_variable_changes_the_innermost_binding():
    program = """
    (defvar *x* 1)
    (defun bump () (setf *x* (+ *x* 100)))
    (list (let ((*x* 5)) (bump) *x*) *x*)"""
    assert value(program) == "(105 1)"


def test_defvar_keeps_and_defparameter_replaces():
    assert value("(defvar *a* 1) (defvar *a* 2) (defparameter *b* 1) (defparameter *b* 2) (list *a* *b*)") == "(1 2)"


@pytest.mark.parametrize("text, expected", [
    ("(+ 1 2 3)", "6"), ("(- 10 4 1)", "5"), ("(- 3)", "-3"), ("(* 2 3.5)", "7.0"),
    ("(/ 12 4)", "3"), ("(/ 1 4)", "0.25"), ("(1+ 1)", "2"), ("(1- 1)", "0"),
    ("(= 1 1 1)", "t"), ("(< 1 2 3)", "t"), ("(< 1 3 2)", "nil"), ("(> 3 2)", "t"),
    ("(<= 2 2)", "t"), ("(>= 1 2)", "nil"), ("(min 3 1 2)", "1"), ("(max 3 1 2)", "3"), ("(abs -4)", "4"),
    ("(list 1 2)", "(1 2)"), ("(cons 1 '(2))", "(1 2)"), ("(cons 1 2)", "(1 . 2)"),
    ("(car '(a b))", "a"), ("(cdr '(a b))", "(b)"), ("(car nil)", "nil"),
    ("(first '(a b))", "a"), ("(rest '(a b))", "(b)"), ("(nth 1 '(a b c))", "b"), ("(nth 5 '(a))", "nil"),
    ("(length '(a b c))", "3"), ("(subseq '(a b c d) 1 3)", "(b c)"), ("(subseq '(a b c) 1)", "(b c)"),
    ("(append '(1) '(2 3) nil)", "(1 2 3)"), ("(reverse '(1 2 3))", "(3 2 1)"),
    ("(member 2 '(1 2 3))", "(2 3)"), ("(member 5 '(1 2))", "nil"), ("(null nil)", "t"), ("(null '(1))", "nil"),
    ("(mapcar #'1+ '(1 2 3))", "(2 3 4)"), ("(map #'+ '(1 2) '(10 20))", "(11 22)"),
    ("(map 'list #'1+ '(1 2))", "(2 3)"), ("(mapcar #'+ '(1 2 3) '(1 2))", "(2 4)"),
    ("(reduce #'+ '(1 2 3 4))", "10"), ("(reduce #'+ nil :initial-value 7)", "7"),
    ("(eq 'a 'a)", "t"), ("(eq '(1) '(1))", "nil"), ("(equal '(1 (2)) '(1 (2)))", "t"), ("(eq 3 3)", "t"),
    ("(equal \"a\" \"a\")", "t"), ("(remove-if #'oddp '(1 2 3 4))", "(2 4)"),
    ("(format nil \"~a and ~s: ~d~%\" \"x\" \"y\" 3)", '"x and \\"y\\": 3\\n"'),
])
def test_builtins(text, expected):
    assert value(text) == expected


def test_print_princ_format_write_to_the_captured_output():
    result = run('(print "a") (princ "b") (princ \'c) (terpri) (format t "~a-~a~%" 1 2) (print \'(x "y"))')
    assert result.output == '"a"\nbc\n1-2\n(x "y")\n'


@pytest.mark.parametrize("text, kind", [
    ("(/ 1 0)", "zero-division-error"),
    ("(mod 5 0)", "zero-division-error"),
    ("(+ 1 'a)", "type-error"),
    ("(car 5)", "type-error"),
    ("(subseq '(1 2) 0 5)", "index-error"),
    ("(format nil \"~q\" 1)", "format-error"),
    ("(format nil \"~a ~a\" 1)", "format-error"),
    ("(nosuch 1)", "unknown-function"),
    ("(+ undefined-var 1)", "unbound-variable"),
    ("(defun f (a) a) (f)", "wrong-number-of-arguments"),
    ("(defun f (a) a) (f 1 2)", "wrong-number-of-arguments"),
    ("(defun f (&key a) a) (f :b 1)", "unknown-keyword-argument"),
    ("(5 1)", "not-a-function"),
    ("(let ((x 1)) (x))", "not-a-function"),
    ("(if)", "syntax-error"),
    ("(let (1) 1)", "syntax-error"),
    ("(defun f (:a) 1)", "syntax-error"),
    ("(sqrt -1)", "lisp-error"),
    ("?x", "unbound-pattern-variable"),
    ("(defun loop-forever (n) (+ 1 (loop-forever n))) (loop-forever 1)", "stack-exhausted"),
])
def test_errors_become_typed_failures(text, kind):
    assert failure_type(text) == kind


def test_failure_carries_the_python_message():
    result = run("(sqrt -1)")
    assert "math domain error" in result.failure.message


def test_function_objects_run_in_another_context():
    """A function object built in one run (as an interpretation rule builds them) runs in another."""
    fn = run("(defun sq (x) (* x x))").value
    from semplan.plan import PlanContext, plan_language
    ctx = PlanContext(plan_language())
    assert ctx.apply(fn, [7]) == 49


def test_a_program_run_in_many_contexts_is_compiled_once_and_its_closures_stay_apart():
    """Seeds reuse one language: a program's forms, and the functions its defuns and lambdas make,
    are compiled once; each closure still sees its own variables, and each context its own globals."""
    from semplan.lisp import read_all
    from semplan.plan import PlanContext, plan_language
    from semplan.plan.program import run_forms
    language = plan_language()
    forms = read_all("(defun adder (n) (lambda (x) (+ x n))) (mapcar (lambda (n) (funcall (adder n) 100)) '(1 2 3))")
    contexts = [PlanContext(language) for _ in range(2)]
    results = [run_forms(forms, ctx) for ctx in contexts]
    assert [to_string(r.value) for r in results] == ["(101 102 103)", "(101 102 103)"]
    first, second = (ctx.globals[Symbol("adder")] for ctx in contexts)
    assert first is not second   # each run defines its own function ...
    assert first.compiled is second.compiled and len(first.compiled) == 1   # ... compiled once for both
    made = [run_forms(read_all("(adder 5)"), ctx).value for ctx in contexts]
    assert made[0].compiled is made[1].compiled and made[0].closure is not made[1].closure
    assert contexts[0].apply(made[0], [1]) == 6


def test_a_language_keeps_a_bounded_number_of_compiled_program_forms():
    from semplan.lisp import read_all
    from semplan.lisp.evaluator import KEPT_FORMS
    from semplan.plan import PlanContext, plan_language
    from semplan.plan.program import run_forms
    language = plan_language()
    ctx = PlanContext(language)
    forms = read_all(" ".join(f"(+ {i} 1)" for i in range(KEPT_FORMS + 50)))
    result = run_forms(forms, ctx)
    assert result.value == KEPT_FORMS + 50
    kept = language.compiler._kept
    assert len(kept) == KEPT_FORMS and id(forms[-1]) in kept and id(forms[0]) not in kept   # the last ones
