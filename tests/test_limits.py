"""Every input bounded, every bad input a located error: runaway programs, rules, sentences
and data files stop with a named failure or exit 2 within the default limits; no traceback anywhere."""

import json
import os
import sys
import tempfile
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from semplan.cli import app
from semplan.cli.guard import guarded
from semplan.experiment import Spec, explore
from semplan.limits import Limits, deep_stack, parse_limits
from semplan.plan import PlanContext, evaluate, plan_language

EXAMPLES = Path(__file__).parent.parent / "examples"
TRAY_FILE = EXAMPLES / "set-table-for-four-tray.semspec"
runner = CliRunner()

LOL_YAML = "a: &a [x, x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"{chr(98 + i)}: &{chr(98 + i)} [{', '.join(['*' + chr(97 + i)] * 10)}]\n" for i in range(8))


def run_program(text: str, limits: Limits | None = None):
    ctx = PlanContext(plan_language(), limits=limits or Limits())
    return evaluate(text, "<test>", ctx)


def semplan(*args: str, timeout: float = 60):
    """Run the CLI and check it neither crashes nor takes longer than ``timeout`` seconds."""
    start = time.monotonic()
    result = runner.invoke(app, list(args))
    assert time.monotonic() - start < timeout, args
    assert not isinstance(result.exception, Exception) or isinstance(result.exception, SystemExit), (
        args, result.exception)
    assert "Traceback" not in result.output + result.stderr
    return result


# -- runaway programs ---------------------------------------------------------------------------------

@pytest.mark.parametrize("program, failure", [
    ("(defun f (n) (f (+ n 1))) (f 0)", "stack-exhausted"),                        # endless recursion
    ("(defun fib (n) (if (< n 2) n (+ (fib (- n 1)) (fib (- n 2))))) (fib 60)", "resource-exhausted"),
    ("(expt 10 (expt 10 10))", "resource-exhausted"),
    ("(defun sq (x) (sq (* x x))) (sq 3)", "resource-exhausted"),                   # integers past 4300 digits
    ("(defun dbl (x) (dbl (append x x))) (dbl '(1))", "resource-exhausted"),          # lists past a million
    ("(defun s (x) (s (format nil \"~a~a\" x x))) (s \"ab\")", "output-exhausted"),   # a resource-exhausted
    ("(defun p (n) (print n) (p (+ n 1))) (p 0)", "stack-exhausted"),
])
def test_runaway_programs_end_with_a_named_failure(program, failure):
    start = time.monotonic()
    result = run_program(program)
    assert result.failure is not None and result.failure.type.name == failure, result.failure
    assert time.monotonic() - start < 30


def test_steps_and_time_limits_and_a_handler_that_catches_them():
    many = "(defun up (n acc) (if (= n 0) acc (up (- n 1) (+ acc 1)))) " \
           "(defun loop (k) (if (= k 0) 0 (progn (up 500 0) (loop (- k 1))))) (loop 300)"
    assert run_program(many).failure is None
    small = run_program(many, Limits(steps=10_000))
    assert small.failure.type.name == "resource-exhausted" and "10000 evaluation steps" in small.failure.describe()
    start = time.monotonic()
    slow = run_program("(defun fib (n) (if (< n 2) n (+ (fib (- n 1)) (fib (- n 2))))) (fib 40)",
                       Limits(seconds=0.5, tasks=10**9, steps=10**9))
    assert slow.failure.type.name == "resource-exhausted" and "0.5 s" in slow.failure.describe()
    assert time.monotonic() - start < 5
    caught = run_program("(with-failure-handling ((resource-exhausted (e) (return 'stopped))) "
                         "(defun f (n) (f (+ n 1))) (expt 10 100000))")
    assert caught.failure is None and caught.value.name == "stopped"
    stubborn = run_program("(with-failure-handling ((resource-exhausted (e) (retry))) "
                           "(defun up (n) (up (+ n 1))) (up 0))", Limits(steps=5000, depth=10**6))
    assert stubborn.failure is not None      # a retrying handler cannot keep a run going past the margin


def test_a_stack_exhausted_handler_runs_at_the_point_of_failure():
    result = run_program("(with-failure-handling ((stack-exhausted (e) (return 'caught))) "
                         "(defun deep (n) (+ 1 (deep n))) (deep 0))")
    assert result.failure is None and result.value.name == "caught"
    deeper = run_program("(defun deep (n) (if (= n 0) 0 (+ 1 (deep (- n 1))))) (deep 3000)", Limits(depth=5000))
    assert deeper.failure is None and deeper.value == 3000


def test_deep_results_and_task_trees_print_as_json(tmp_path):
    nest = tmp_path / "nest.lisp"
    nest.write_text("(defun nest (x n) (if (= n 0) x (nest (list x) (- n 1)))) (nest 1 990)")
    deep = tmp_path / "deep.lisp"
    deep.write_text("(defun deep (n) (if (= n 0) 0 (+ 1 (deep (- n 1))))) (deep 990)")
    for f in (nest, deep):
        result = semplan("run", "--program", str(f), "--scene", "none", "--json")
        with deep_stack():   # Python's own json reader needs a deeper stack for this
            assert result.exit_code == 0 and json.loads(result.stdout)["tasks"]
    result = semplan("run", "--program", str(deep), "--scene", "none")
    assert result.exit_code == 0 and result.stdout.strip() == "990"
    very = tmp_path / "very.lisp"
    very.write_text("(defun nest (x n) (if (= n 0) x (nest (list x) (- n 1)))) "
                    "(defun loop (x k) (if (= k 0) x (loop (nest x 900) (- k 1)))) (loop 1 5)")
    result = semplan("run", "--program", str(very), "--scene", "none", "--json")
    assert result.exit_code == 0 and "#<deeper>" in result.stdout


def test_limit_option():
    assert parse_limits(["steps=1e7", "seconds=60"]).steps == 10_000_000
    for bad in (["steps"], ["colour=2"], ["steps=abc"], ["steps=-1"], ["seconds=inf"]):
        with pytest.raises(ValueError):
            parse_limits(bad)
    program = Path(tempfile.mkdtemp()) / "p.lisp"
    program.write_text("(defun up (n) (if (= n 0) 0 (up (- n 1)))) (up 2000)")
    assert semplan("run", "--program", str(program), "--scene", "none").exit_code == 1
    assert semplan("--limit", "depth=5000", "run", "--program", str(program), "--scene", "none").exit_code == 0
    assert semplan("--limit", "depth=x", "run", "--program", str(program), "--scene", "none").exit_code == 2


# -- reader, printer, rules, sentences ---------------------------------------------------------------------

def test_reader_limits_are_located_errors(tmp_path):
    deep = tmp_path / "deep.lisp"
    deep.write_text("(" * 2000 + ")" * 2000)
    result = semplan("run", "--program", str(deep), "--scene", "none")
    assert result.exit_code == 2 and "deep.lisp:1:401" in result.stderr and "nested more than 400" in result.stderr
    quotes = tmp_path / "quotes.lisp"
    quotes.write_text("'" * 5000 + "x")
    assert semplan("run", "--program", str(quotes), "--scene", "none").exit_code == 2
    big = tmp_path / "big.lisp"
    big.write_text("(+ 1 " + "9" * 5000 + ")")
    result = semplan("run", "--program", str(big), "--scene", "none")
    assert result.exit_code == 2 and "big.lisp:1:6" in result.stderr and "4300 digits" in result.stderr
    ok = tmp_path / "ok.lisp"
    ok.write_text("(list " * 390 + ")" * 390)        # within the limit: compiled and run
    assert semplan("run", "--program", str(ok), "--scene", "none").exit_code == 0
    raised = tmp_path / "raised.lisp"
    raised.write_text("(list " * 3000 + ")" * 3000)
    result = semplan("--limit", "nesting=4000", "run", "--program", str(raised), "--scene", "none")
    assert result.exit_code in (0, 1)


def test_files_that_are_not_utf8_or_too_large_or_have_a_bom(tmp_path):
    bad = tmp_path / "bad.semspec"
    bad.write_bytes(b'[(:a . "ok")\n (:b . "\xff")]')
    result = semplan("run", "-f", str(bad), "--scene", "none")
    assert result.exit_code == 2 and "bad.semspec:2:9: not UTF-8" in result.stderr
    for name, args in (("bad.rules", ["rules", "check"]), ("bad.lisp", ["run", "--scene", "none", "--program"]),
                       ("bad.yaml", ["run", "-f", str(TRAY_FILE), "--scene"])):
        f = tmp_path / name
        f.write_bytes(b"; \xc3\x28 not utf-8\n")
        result = semplan(*args, str(f))
        assert result.exit_code == 2 and "not UTF-8" in result.stderr, (name, result.stderr)
    lexicon = tmp_path / "lex.yaml"
    lexicon.write_bytes(b"nouns: {\xff: cup}")
    assert semplan("parse", "move the cup", "--lexicon", str(lexicon)).exit_code == 2
    bom = tmp_path / "bom.lisp"
    bom.write_bytes("\ufeff(+ 1 2)".encode())
    result = semplan("run", "--program", str(bom), "--scene", "none")
    assert result.exit_code == 0 and result.stdout.strip() == "3"
    start = time.monotonic()
    result = semplan("run", "-f", str(TRAY_FILE), "--scene", "/dev/zero")
    assert result.exit_code == 2 and "larger than" in result.stderr and time.monotonic() - start < 30
    huge = tmp_path / "huge.lisp"
    huge.write_text("; padding\n" * 200_000)
    result = semplan("--limit", "file_bytes=100000", "run", "--program", str(huge), "--scene", "none")
    assert result.exit_code == 2 and "larger than 100000 bytes" in result.stderr


def test_a_rule_that_doubles_the_semspec_stops(tmp_path):
    rules = tmp_path / "grow.rules"
    rules.write_text("(declare-keys :a :b :c)\n(defrule grow :category idiom\n"
                     "  (:- [(:a . ?x)] [(:a . [(:b . ?x) (:c . ?x)])]))\n")
    semspec = tmp_path / "g.semspec"
    semspec.write_text("[(:a . 1)]")
    result = semplan("run", "-f", str(semspec), "--rules", str(rules), "--no-shipped-rules", "--scene", "none",
                     timeout=30)
    assert result.exit_code == 2 and "grew the semspec past" in result.stderr and len(result.stderr) < 5000


def test_a_very_ambiguous_sentence_is_parsed_within_bounds():
    sentence = "move the cup " + " ".join(["on the table near the tray"] * 10) + " to the table"
    start = time.monotonic()
    result = semplan("parse", sentence, "--json")
    assert time.monotonic() - start < 10
    assert result.exit_code in (0, 2)
    long = "move the cup " + "and the cup " * 60
    result = semplan("parse", long)
    assert result.exit_code == 2 and "at most 80" in result.stderr


# -- data files ------------------------------------------------------------------------------------------

def test_yaml_bombs_and_recursive_aliases_are_refused(tmp_path):
    lol = tmp_path / "lol.yaml"
    lol.write_text(LOL_YAML)
    rec = tmp_path / "rec.yaml"
    rec.write_text("name: x\nroom: &r {x: [0, 1], y: *r}\n")
    for f in (lol, rec):
        start = time.monotonic()
        result = semplan("run", "-f", str(TRAY_FILE), "--scene", str(f))
        assert result.exit_code == 2 and time.monotonic() - start < 30
        assert f"{f}:" in result.stderr
        assert semplan("parse", "move the cup", "--lexicon", str(f)).exit_code == 2
        assert semplan("run", "-f", str(TRAY_FILE), "--params", str(f)).exit_code == 2
    assert "expands to more than" in semplan("parse", "x", "--lexicon", str(lol)).stderr
    wide = tmp_path / "wide.yaml"
    wide.write_text("name: x\nroom: {x: [" + ", ".join(["1"] * 5000) + "]}\n")
    result = semplan("--limit", "yaml_nodes=1000", "run", "-f", str(TRAY_FILE), "--scene", str(wide))
    assert result.exit_code == 2 and "more than 1000 values" in result.stderr
    assert "recursive YAML alias" in semplan("parse", "x", "--lexicon", str(rec)).stderr


def test_owl_entities_are_refused(tmp_path):
    owl = tmp_path / "lol.owl"
    owl.write_text('<?xml version="1.0"?>\n<!DOCTYPE r [\n <!ENTITY a "aaaaaaaaaa">\n'
                   ' <!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">\n]>\n'
                   '<rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#" '
                   'xmlns:owl="http://www.w3.org/2002/07/owl#"><owl:Class rdf:about="http://x/&b;"/></rdf:RDF>\n')
    result = semplan("rules", "check", str(EXAMPLES / "wave.rules"), "--ontology", str(owl))
    assert result.exit_code == 2 and "lol.owl:3:2" in result.stderr and "entity" in result.stderr


def test_bad_lexicon_params_scores_and_scene_values(tmp_path):
    lexicon = tmp_path / "numbers.yaml"
    lexicon.write_text("numbers: {zillion: lots}\n")
    result = semplan("parse", "move the cup", "--lexicon", str(lexicon))
    assert result.exit_code == 2 and "numbers.zillion" in result.stderr
    params = tmp_path / "p.yaml"
    params.write_text("params: {max-tray-load: 2}\ntray_poses: [[a, b, c]]\n")
    result = semplan("run", "-f", str(TRAY_FILE), "--params", str(params))
    assert result.exit_code == 2 and "tray_poses[0]" in result.stderr
    scores = tmp_path / "s.yaml"
    scores.write_text("scores: {x: .nan}\n")
    assert semplan("run", "move the cup to the dining table", "--scores", str(scores)).exit_code == 2
    for value in ("abc", "2.5", "-1", "100000000", "[1]"):
        result = semplan("run", "-f", str(TRAY_FILE), "--scene-param", f"cups={value}")
        assert result.exit_code == 2, value
    robot = tmp_path / "robot.yaml"
    scene = (Path(__file__).parent.parent / "src" / "semplan" / "data" / "scenes" / "kitchen.yaml").read_text()
    robot.write_text(scene.replace("franka_panda/panda.urdf", "no/such/robot.urdf"))
    result = semplan("run", "-f", str(TRAY_FILE), "--scene", str(robot))
    assert result.exit_code == 2 and "robot.model" in result.stderr


def test_bad_counts_seeds_and_output_paths_exit_2_before_any_work(tmp_path):
    for args in (["demo", "--runs", "-3"], ["bench", "--runs", "-1"], ["run", "move the cup", "--seeds", "0"],
                 ["run", "-f", str(TRAY_FILE), "--max-steps", "-1"], ["run", "-f", str(TRAY_FILE), "--seed",
                                                                       "99999999999999999999"],
                 ["run", "-f", str(TRAY_FILE), "--render", str(tmp_path / "no" / "x")],
                 ["explore", str(TRAY_FILE), "--plot", str(tmp_path / "no" / "p.png")],
                 ["explore", str(TRAY_FILE), "--save-params", str(tmp_path)],
                 ["learn", "move the cup", "--save-scores", str(tmp_path / "no" / "s.yaml")]):
        start = time.monotonic()
        result = semplan(*args)
        assert result.exit_code == 2, args
        assert time.monotonic() - start < 10, args


def test_explore_records_a_timeout_and_goes_on(tmp_path):
    program = tmp_path / "slow.lisp"
    program.write_text("(defvar *n* 5)\n(defun fib (n) (if (< n 2) n (+ (fib (- n 1)) (fib (- n 2)))))\n"
                       "(fib *n*)\n")
    db = f"sqlite:///{tmp_path / 't.sqlite'}"
    spec = Spec(program.read_text(), "program", "none" if False else "kitchen")
    e = explore(spec, 2, vary=("n", ("5", "40")), db=db, limits=Limits(seconds=0.5, tasks=10**9, steps=10**9))
    statuses = {(r["value"], r["status"]) for r in e.rows}
    assert statuses == {("5", "ok"), ("40", "timeout")}
    assert e.summary()["timeouts"] == 2 and all("0.5 s" in r["error"] for r in e.rows if r["status"] == "timeout")


def test_explore_sentence_leaves_no_temporary_file(tmp_path):
    before = set(Path(tempfile.gettempdir()).glob("*.semspec"))
    result = semplan("explore", "move the cup to the dining table", "--runs", "1", "--db",
                     f"sqlite:///{tmp_path / 's.sqlite'}", "--json", timeout=120)
    assert result.exit_code == 0, result.stderr
    assert set(Path(tempfile.gettempdir()).glob("*.semspec")) == before


def test_records_do_not_depend_on_what_the_worker_ran_before():
    from semplan.experiment.worker import Job, Worker

    spec = Spec(TRAY_FILE.read_text(), "semspec")

    def record(worker, seed):
        r = worker.run(Job(seed))
        r.pop("duration_ms")
        return r

    busy = Worker(spec)
    try:
        history = {s: record(busy, s) for s in (9, 3, 0, 7, 5)}
    finally:
        busy.close()
    for seed in (5, 7):
        fresh = Worker(spec)
        try:
            assert record(fresh, seed) == history[seed]
        finally:
            fresh.close()


# -- the guard ---------------------------------------------------------------------------------------------

def test_the_guard_turns_a_bug_into_a_message_and_a_log(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("SEMPLAN_LOG_DIR", str(tmp_path / "logs"))

    def buggy():
        raise KeyError("a bug in semplan")

    with pytest.raises(SystemExit) as stop:
        guarded(buggy)
    assert stop.value.code == 3
    err = capsys.readouterr().err
    assert "internal error: KeyError" in err and "please report" in err.lower() and "Traceback" not in err
    logs = list((tmp_path / "logs").glob("crash-*.log"))
    assert len(logs) == 1 and "Traceback" in logs[0].read_text() and "buggy" in logs[0].read_text()


def test_the_console_script_runs_behind_the_guard(tmp_path):
    import subprocess

    env = {**os.environ, "SEMPLAN_LOG_DIR": str(tmp_path)}
    script = str(Path(sys.executable).parent / "semplan")
    done = subprocess.run([script, "--limit", "steps=0", "run", "--program", "x.lisp"], capture_output=True,
                          text=True, env=env, timeout=60)
    assert done.returncode == 2 and "Traceback" not in done.stderr


def test_libyaml_and_pyyaml_compose_the_shipped_files_alike():
    import yaml

    from semplan import inputs

    data = Path(__file__).parent.parent / "src" / "semplan" / "data"
    for path in (data / "scenes" / "kitchen.yaml", data / "lexicon" / "english.yaml"):
        text = path.read_text()
        fast = inputs.load_yaml(text, str(path))
        assert fast == yaml.safe_load(text)    # PyYAML's own loader, libyaml or not
    with pytest.raises(inputs.InputError, match=r"deep.yaml:1:\d+: "):   # too deep: located, not a crash
        inputs.load_yaml("x: " + "[" * 5000 + "]" * 5000, "deep.yaml")
