"""Control forms and the task tree."""

import json

from semplan.lisp import to_string

from conftest import run


def test_seq_returns_the_last_value():
    assert to_string(run("(seq 1 2 3)").value) == "3"


def test_try_in_order_stops_at_the_first_success():
    result = run("(try-in-order (fail plan-failure) (progn (print 'second) 2) (progn (print 'third) 3))")
    assert to_string(result.value) == "2"
    assert result.output == "second\n"
    node = result.tasks.root.children[0]
    assert node.name == "try-in-order"
    assert [(c.name, c.status) for c in node.children] == [("branch-1", "failed"), ("branch-2", "succeeded")]


def test_try_in_order_failing_everywhere_is_a_composite_failure():
    result = run("(try-in-order (fail gripping-failed 'a) (fail navigation-failure 'b))")
    f = result.failure
    assert f.type.name == "composite-failure"
    assert [to_string(a) for a in f.args_] == ["(gripping-failed a)", "(navigation-failure b)"]


def test_try_in_order_branch_failure_is_not_offered_to_outer_handlers():
    result = run("(with-failure-handling ((plan-failure () (print 'outer) (return 'x)))"
                 "  (try-in-order (fail plan-failure) 'ok))")
    assert result.output == "" and to_string(result.value) == "ok"


def test_par_runs_every_branch():
    result = run("(par (print 1) (print 2) (print 3))")
    assert result.output == "1\n2\n3\n"
    node = result.tasks.root.children[0]
    assert node.concurrent and [c.status for c in node.children] == ["succeeded"] * 3


def test_par_fails_with_the_first_failure_and_evaporates_the_rest():
    result = run("(par (print 1) (fail gripping-failed) (print 3))")
    assert result.failure.type.name == "gripping-failed"
    assert result.output == "1\n"
    node = result.tasks.root.children[0]
    assert [c.status for c in node.children] == ["succeeded", "failed", "evaporated"]
    assert node.status == "failed"


def test_pursue_first_branch_decides():
    result = run("(pursue (progn (print 'a) 'first) (print 'b))")
    assert to_string(result.value) == "first" and result.output == "a\n"
    assert [c.status for c in result.tasks.root.children[0].children] == ["succeeded", "evaporated"]


def test_try_all_runs_all_and_succeeds_if_one_does():
    result = run("(try-all (fail plan-failure) (progn (print 'b) 'b) (progn (print 'c) 'c))")
    assert to_string(result.value) == "b" and result.output == "b\nc\n"
    assert run("(try-all (fail plan-failure) (fail gripping-failed))").failure.type.name == "composite-failure"


def test_task_tree_records_calls_statuses_and_sequence_numbers():
    program = """
    (defun pick (o) (when (eq o 'bad) (fail gripping-failed o)) o)
    (defun pick-all (os) (mapcar #'pick os))
    (with-failure-handling ((gripping-failed (o) (return o)))
      (pick-all '(a b bad c)))"""
    result = run(program)
    root = result.tasks.root
    pick_all = root.find("pick-all")[0]
    picks = pick_all.children
    assert [to_string(p.args[0]) for p in picks] == ["a", "b", "bad"]
    assert [p.status for p in picks] == ["succeeded", "succeeded", "failed"]
    assert picks[2].failure.type.name == "gripping-failed"
    assert pick_all.status == "evaporated"  # unwound by (return) from a handler outside it
    handler = root.find("handle gripping-failed")[0]
    assert handler.parent is root and handler.status == "succeeded"
    starts = [n.start for n in root.walk()]
    assert starts == sorted(starts)
    for n in root.walk():
        if n is not root:
            assert n.start < n.end
            for c in n.children:
                assert n.start < c.start and c.end < n.end


def test_task_tree_json_and_failure_path():
    result = run("(defun a () (b)) (defun b () (c 1)) (defun c (x) (fail navigation-pose-unreachable x)) (a)")
    assert result.failure.task_path == ("top-level", "a", "b", "c")
    data = json.loads(json.dumps(result.to_json()))
    assert data["failure"] == {"type": "navigation-pose-unreachable", "args": ["1"]}
    node = data["tasks"]["children"][0]["children"][0]["children"][0]
    assert node["name"] == "c" and node["args"] == ["1"] and node["status"] == "failed"
    assert data["tasks"]["status"] == "failed"


def test_designator_forms():
    result = run("(defun near-of (loc) (a location (near loc))) (near-of (an object (type cup) (name cup-2)))")
    assert to_string(result.value) == "(a location (near (an object (type cup) (name cup-2))))"
    assert to_string(run("(a location (pose (1.0 2.0 0.5)))").value) == "(a location (pose (1.0 2.0 0.5)))"
    assert to_string(run("(let ((a 2)) (defun f (x) x) (f a))").value) == "2"
