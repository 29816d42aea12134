"""The semplan command, end to end through the CLI."""

import json

from typer.testing import CliRunner

from semplan.cli import app

runner = CliRunner()


def test_eval_expression():
    result = runner.invoke(app, ["eval", "-e", "(+ 1 2)"])
    assert result.exit_code == 0
    assert result.stdout.strip() == "3"


def test_eval_file_streams_output_then_value(tmp_path):
    prog = tmp_path / "p.lisp"
    prog.write_text('(print "hi") (list 1 2)')
    result = runner.invoke(app, ["eval", str(prog)])
    assert result.exit_code == 0
    assert result.stdout == '"hi"\n(1 2)\n'


def test_eval_json_shape():
    result = runner.invoke(app, ["eval", "--json", "-e", "(defun f (x) (princ x) x) (f 7)"])
    assert result.exit_code == 0
    data = json.loads(result.stdout)
    assert set(data) == {"value", "output", "failure", "tasks"}
    assert data["value"] == "7" and data["output"] == "7" and data["failure"] is None
    assert data["tasks"]["children"][0]["name"] == "f"


def test_read_error_exits_2_with_location(tmp_path):
    prog = tmp_path / "bad.lisp"
    prog.write_text("(defun f (x)\n  (+ x 1)\n")
    result = runner.invoke(app, ["eval", str(prog)])
    assert result.exit_code == 2
    assert f"{prog}:1:1: unclosed '('" in result.stderr
    assert "^" in result.stderr


def test_plan_failure_exits_1_with_its_task_path():
    result = runner.invoke(app, ["eval", "-e", "(defun go (p) (fail navigation-pose-unreachable p)) (go 3)"])
    assert result.exit_code == 1
    assert "failure: navigation-pose-unreachable 3" in result.stderr
    assert "at: top-level > go" in result.stderr


def test_plan_failure_json_exits_1():
    result = runner.invoke(app, ["eval", "--json", "-e", "(/ 1 0)"])
    assert result.exit_code == 1
    data = json.loads(result.stdout)
    assert data["failure"]["type"] == "zero-division-error" and data["value"] is None


def test_missing_file_and_bad_usage_exit_2(tmp_path):
    assert runner.invoke(app, ["eval", str(tmp_path / "missing.lisp")]).exit_code == 2
    assert runner.invoke(app, ["eval"]).exit_code == 2


def test_max_retries_option():
    result = runner.invoke(app, ["eval", "--max-retries", "3", "-e",
                                 "(with-failure-handling ((plan-failure () (retry))) (fail plan-failure))"])
    assert result.exit_code == 1 and "retry-limit-exceeded 4" in result.stderr


def test_demo_runs_every_example():
    result = runner.invoke(app, ["demo"])
    assert result.exit_code == 0, result.stdout
    assert "Zero divisor!" in result.stdout
    assert "trip: (cup-1 cup-2 cup-3) -> (goal-1 goal-2 goal-3)" in result.stdout
    assert "grasping cup-1 with strength 10.0" in result.stdout
    assert "value: (cup 12)" in result.stdout
