"""The semplan command, end to end through the CLI."""

import json

import pytest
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


def test_demo_runs_every_plan_language_example():
    result = runner.invoke(app, ["demo", "--plan-language"])
    assert result.exit_code == 0, result.stdout
    assert "Zero divisor!" in result.stdout
    assert "trip: (cup-1 cup-2 cup-3) -> (goal-1 goal-2 goal-3)" in result.stdout
    assert "grasping cup-1 with strength 10.0" in result.stdout
    assert "value: (cup 12)" in result.stdout


# -- semspecs and rules through the CLI ----------------------------------------------

EXAMPLES = __import__("pathlib").Path(__file__).parent.parent / "examples"
FIXTURES = __import__("pathlib").Path(__file__).parent / "fixtures"


def test_interpret_prints_the_program():
    result = runner.invoke(app, ["interpret", "-f", str(EXAMPLES / "divide.semspec"),
                                 "--rules", str(EXAMPLES / "arithmetic.rules")])
    assert result.exit_code == 0, result.stderr
    assert result.stdout.startswith("(defun op (a b &key (f +)) (f a b))\n\n(defun div (a b)")
    assert "(op a b :f /)" in result.stdout and result.stdout.rstrip().endswith("(div 12 4)")


def test_interpret_json_and_trace():
    result = runner.invoke(app, ["interpret", "-f", str(EXAMPLES / "divide.semspec"),
                                 "--rules", str(EXAMPLES / "arithmetic.rules"), "--json"])
    data = json.loads(result.stdout)
    assert set(data) == {"program", "steps", "listing"}
    assert [s["phase"] for s in data["steps"]] == ["fusion", "fusion", "execution"]
    assert data["steps"][1] == {"phase": "fusion", "rule": "arithmetic.rules:11", "path": [],
                                "bindings": {"?a": "a", "?b": "b", "?f": "f"},
                                "rule_id": data["steps"][1]["rule_id"]}
    assert data["steps"][1]["rule_id"].startswith("rule-")
    traced = runner.invoke(app, ["interpret", "-f", str(EXAMPLES / "divide.semspec"),
                                 "--rules", str(EXAMPLES / "arithmetic.rules"), "--trace"])
    assert "arithmetic.rules:11" in traced.stderr and "execution" in traced.stderr


def test_run_without_a_world_executes_the_program():
    result = runner.invoke(app, ["run", "-f", str(EXAMPLES / "divide-by-zero.semspec"),
                                 "--rules", str(EXAMPLES / "arithmetic.rules"), "--scene", "none", "--json"])
    assert result.exit_code == 0
    data = json.loads(result.stdout)
    assert set(data) == {"program", "value", "output", "failure", "tasks"}
    assert data["output"] == '"Zero divisor!"\n' and data["value"] == "nil"


def test_run_robot_plans_fail_with_no_world(tmp_path):
    spec = tmp_path / "two.semspec"
    spec.write_text("[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 2)])]")
    result = runner.invoke(app, ["run", "-f", str(spec), "--rules", str(FIXTURES), "--scene", "none", "--json"])
    assert result.exit_code == 1
    data = json.loads(result.stdout)
    assert data["failure"]["type"] == "no-world"
    assert data["program"].startswith("[(:fn . (defun perform (objects places) (transport* objects places)))")


def test_uninterpretable_semspec_exits_2(tmp_path):
    spec = tmp_path / "juggle.semspec"
    spec.write_text("[(:dispositivematerialaction . juggle) (:actee . cup)]")
    result = runner.invoke(app, ["interpret", "-f", str(spec), "--rules", str(FIXTURES)])
    assert result.exit_code == 2
    assert "no rule could interpret" in result.stderr
    assert "[(:dispositivematerialaction . juggle) (:actee . cup)]" in result.stderr


def test_bad_rule_file_exits_2_with_location(tmp_path):
    rules = tmp_path / "bad.rules"
    rules.write_text("; ok\n(:- [(:a . ?x)] [(:b . ?y)])\n")
    result = runner.invoke(app, ["interpret", "-f", str(EXAMPLES / "add.semspec"), "--rules", str(rules)])
    assert result.exit_code == 2
    assert f"{rules}:2:1: rule bad.rules:2: consequent variable(s) ?y unbound in the antecedent" in result.stderr


def test_bad_semspec_file_exits_2(tmp_path):
    spec = tmp_path / "bad.semspec"
    spec.write_text("[(:a . 1)\n")
    result = runner.invoke(app, ["interpret", "-f", str(spec), "--rules", str(EXAMPLES / "arithmetic.rules")])
    assert result.exit_code == 2 and f"{spec}:1:1: unclosed '['" in result.stderr


def test_rules_check_reports_unknown_keys_and_ties(tmp_path):
    rules = tmp_path / "tie.rules"
    rules.write_text("(:- [(:actee . ?x) ...] [(:actee . 1) ...])\n(:- [(:actee . ?y) ...] [(:actee . 2) ...])\n"
                     "(:- [(:colour-of-sky . ?z)] [(:actee . ?z)])\n")
    result = runner.invoke(app, ["rules", "check", str(rules)])
    assert result.exit_code == 1
    assert "tie.rules:2:1: rule tie.rules:2 can never fire: rule tie.rules:1" in result.stdout
    assert "by file order only" in result.stdout
    assert "tie.rules:3:6: rule tie.rules:3: key :colour-of-sky is neither in the ontology nor declared" in result.stdout
    assert "tie.rules:1:1: idiom rule tie.rules:1 rewrites a semspec into one it matches again" in result.stdout
    clean = runner.invoke(app, ["rules", "check", str(EXAMPLES / "arithmetic.rules")])  # the paper's example
    assert clean.exit_code == 0, clean.stdout


def test_user_ontology_option(tmp_path):
    from test_ontology import OWL
    owl = tmp_path / "k.owl"
    owl.write_text(OWL)
    rules = tmp_path / "pour.rules"
    rules.write_text("(:- [(:pouringvessel . ?v) ...] [(:fn . list) (:args (?v))])\n")
    result = runner.invoke(app, ["rules", "check", str(rules), "--ontology", str(owl)])
    assert result.exit_code == 0, result.stdout


# -- projection through the CLI ---------------------------------------------------------

def test_run_program_in_the_kitchen_json(tmp_path):
    result = runner.invoke(app, ["run", "--program", str(EXAMPLES / "set-table-tray.lisp"), "--seed", "3",
                                 "--json", "--render", str(tmp_path / "r")])
    assert result.exit_code == 0, result.stdout + result.stderr
    data = json.loads(result.stdout)
    for key in ("success", "failure", "distance", "navigations", "picks", "places", "tray_loads", "goal", "seed",
                "tasks"):
        assert key in data
    assert data["success"] is True and data["goal"] == {"satisfied": 4, "total": 4} and data["seed"] == 3
    assert sum(data["tray_loads"]) == 4
    for part in ("start", "end", "top"):
        assert (tmp_path / f"r-{part}.png").stat().st_size > 1000


def test_run_program_text_output_and_failure_exit(tmp_path):
    prog = tmp_path / "p.lisp"
    prog.write_text("(go-to (a location (pose (-1.6 0.0 0.0))))")
    result = runner.invoke(app, ["run", "--program", str(prog)])
    assert result.exit_code == 1
    assert "FAILED" in result.stdout and "navigation-pose-unreachable" in result.stderr


def test_run_bad_scene_exits_2(tmp_path):
    scene = tmp_path / "s.yaml"
    scene.write_text("room: {x: [0, 1]}\n")
    prog = tmp_path / "p.lisp"
    prog.write_text("(robot-pose)")
    result = runner.invoke(app, ["run", "--program", str(prog), "--scene", str(scene)])
    assert result.exit_code == 2 and "room.y: missing" in result.stderr
    result = runner.invoke(app, ["run", "--program", str(prog), "--scene-param", "cups"])
    assert result.exit_code == 2 and "expected NAME=VALUE" in result.stderr


# -- end to end through the CLI -------------------------------------------------------------

def test_run_semspec_with_the_shipped_rules_json():
    result = runner.invoke(app, ["run", "-f", str(EXAMPLES / "set-table-for-four-tray.semspec"), "--seed", "5",
                                 "--param", "max-tray-load=2", "--json"])
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["program"].startswith("[(:fn . (defun perform")
    assert data["success"] and data["goal"]["satisfied"] == 4 and max(data["tray_loads"]) <= 2


def test_run_semspec_text_prints_program_and_run():
    result = runner.invoke(app, ["run", "-f", str(EXAMPLES / "set-table-for-four.semspec"), "--seed", "1"])
    assert result.exit_code == 0
    assert "(defun for-all (&key actee placement action) (map action actee placement))" in result.stdout
    assert "seed 1: success" in result.stdout


def test_run_unknown_param_and_uninterpretable_semspec_exit_2(tmp_path):
    result = runner.invoke(app, ["run", "-f", str(EXAMPLES / "set-table-for-four-tray.semspec"),
                                 "--param", "colour=red"])
    assert result.exit_code == 2 and "reads no *colour*" in result.stderr
    spec = tmp_path / "juggle.semspec"
    spec.write_text("[(:dispositivematerialaction . juggle) (:actee . cup)]")
    result = runner.invoke(app, ["run", "-f", str(spec)])
    assert result.exit_code == 2 and "no rule could interpret" in result.stderr


def test_run_whose_plan_fails_exits_1_with_the_failure():
    result = runner.invoke(app, ["run", "-f", str(EXAMPLES / "set-table-for-four-tray.semspec"),
                                 "--param", "max-tray-load=0", "--trace"])
    assert result.exit_code == 1
    assert "failure: manipulation-failure nothing-fits-on-the-tray" in result.stderr
    assert "at: top-level > perform > transport* > use-tray > handle container-full" in result.stderr
    assert "interpretation" in result.stderr


def test_demo_interprets_runs_and_renders(tmp_path):
    result = runner.invoke(app, ["demo", "--single", "--render", str(tmp_path / "d")])
    assert result.exit_code == 0, result.stdout
    assert "(defun transport* (obj loc)" in result.stdout and "seed 0: success" in result.stdout
    assert all((tmp_path / f"d-{k}.png").exists() for k in ("start", "end", "top"))


def test_the_shipped_rules_check_clean():
    from semplan.pipeline.single import shipped_rule_paths
    result = runner.invoke(app, ["rules", "check", str(shipped_rule_paths()[0])])
    assert result.exit_code == 0, result.stdout


# -- the command table (a CLI that starts fast) -----------------------------------------------

def test_every_command_in_the_table_is_defined_by_its_module_and_none_is_missing():
    import importlib

    import typer.main

    from semplan.cli.app import COMMANDS, LazyCommands
    from semplan.cli.app import app as root

    for module, summary in COMMANDS.values():
        importlib.import_module(module)
        assert summary.endswith(".")
    registered = ({info.name or typer.main.get_command_name(info.callback.__name__) for info in root.registered_commands}
                  | {g.name for g in root.registered_groups})
    assert registered == set(COMMANDS)
    group = LazyCommands(name="semplan")
    for name in COMMANDS:
        result = runner.invoke(app, [name, "--help"])
        assert result.exit_code == 0 and "Usage:" in result.output, name
    assert group.get_command(None, "no-such-command") is None


HEAVY = ("pybullet", "sqlalchemy", "matplotlib", "scipy", "pyarrow", "pydantic", "multiprocessing", "optuna",
         "concurrent.futures")


def _heavy_modules_loaded_by(*commands: list[str]) -> list[str]:
    """Which of ``HEAVY`` a new Python process has loaded after running ``commands`` (each must succeed)."""
    import subprocess
    import sys

    probe = ("import json, sys\nfrom typer.testing import CliRunner\nfrom semplan.cli import app\n"
             f"for args in {json.dumps(list(commands))}:\n"
             "    assert CliRunner().invoke(app, args).exit_code == 0, args\n"
             f"print(json.dumps(sorted(m for m in {json.dumps(HEAVY)} if m in sys.modules)))")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.splitlines()[-1])


def test_help_and_parse_load_no_simulator_database_plotting_or_pydantic():
    assert _heavy_modules_loaded_by(["--help"], ["parse", "set the table for two using the tray"],
                                    ["eval", "-e", "(+ 1 2)"]) == []
    listing = runner.invoke(app, ["--help"]).output
    assert all(name in listing for name in ("run", "explore", "query", "export", "demo", "rules"))


def test_one_run_loads_no_database_plotting_or_worker_pool():
    """``semplan run`` needs the simulator, not the explorations' trace store (SQLAlchemy), plots or
    process pools; nor does ``learn`` to start."""
    assert _heavy_modules_loaded_by(["run", "set the table for two using the tray", "--tree"],
                                    ["learn", "--help"]) == ["pybullet"]


def test_the_experiment_package_gives_its_names_when_asked():
    """``semplan.experiment`` loads a name's module when the name is first asked for: the names are
    the functions and classes (``explore`` is the function), and an unknown one is an AttributeError."""
    import semplan.experiment as experiment
    from semplan.experiment import Spec, exploration, explore
    from semplan.pipeline import prepare, run

    assert callable(explore) and explore is exploration.explore and explore.__module__.endswith("exploration")
    assert run.__module__.endswith("single") and prepare.__module__.endswith("single")
    assert Spec.__module__.endswith("worker")
    assert set(experiment.__all__) <= set(dir(experiment))
    with pytest.raises(AttributeError):
        experiment.no_such_name  # noqa: B018


def test_run_prints_a_failures_message_beside_its_type_and_arguments(tmp_path):
    """A failure that carries a sentence explaining it (beyond its type and arguments) shows it."""
    program = tmp_path / "lost.lisp"
    program.write_text("(go-to (a location (near (an object (name no-such-thing)))))")
    result = runner.invoke(app, ["run", "--program", str(program)])
    assert result.exit_code == 1
    assert "failure: perception-object-not-found (an object (name no-such-thing))" in result.stderr
    assert "why: no object matches (an object (name no-such-thing))" in result.stderr
    assert "at: top-level > go-to" in result.stderr


def test_run_a_sentence_with_render_writes_the_pictures_and_says_so(tmp_path):
    prefix = tmp_path / "s"
    result = runner.invoke(app, ["run", "set the table for two using the tray", "--render", str(prefix)])
    assert result.exit_code == 0, result.stderr
    assert f"wrote {prefix}-start.png, {prefix}-end.png, {prefix}-top.png" in result.stdout
    assert all((tmp_path / f"s-{k}.png").stat().st_size > 0 for k in ("start", "end", "top"))


def test_explore_says_what_to_run_as_run_does(tmp_path):
    """``-f FILE.semspec`` and ``--program FILE.lisp`` as in ``run`` (the positional semspec file still
    works); a sentence is explored with the words of ``--lexicon``."""
    from pathlib import Path

    examples = Path(__file__).parent.parent / "examples"
    db = f"sqlite:///{tmp_path / 'e.sqlite'}"
    by_option = runner.invoke(app, ["explore", "-f", str(examples / "set-table-for-four-tray.semspec"), "--runs", "1",
                                    "--db", db, "--json"])
    assert by_option.exit_code == 0, by_option.stderr
    by_position = runner.invoke(app, ["explore", str(examples / "set-table-for-four-tray.semspec"), "--runs", "1",
                                      "--db", db, "--json"])
    assert by_position.exit_code == 0, by_position.stderr
    assert json.loads(by_option.stdout)["by_pattern"] == json.loads(by_position.stdout)["by_pattern"]
    program = runner.invoke(app, ["explore", "--program", str(examples / "set-table-tray.lisp"), "--runs", "1",
                                  "--db", db, "--json"])
    assert program.exit_code == 0, program.stderr
    assert json.loads(program.stdout)["runs"] == 1
    both = runner.invoke(app, ["explore", "set the table", "-f", str(examples / "set-table.semspec"), "--db", db])
    assert both.exit_code == 2 and "give an instruction, a semspec with -f" in both.stderr

    words = tmp_path / "words.yaml"
    words.write_text("verbs:\n  furnish: [dispositivematerialaction, set]\n")
    unknown = runner.invoke(app, ["explore", "furnish the table for two using the tray", "--runs", "1", "--db", db])
    assert unknown.exit_code == 2 and "unknown word 'furnish'" in unknown.stderr
    known = runner.invoke(app, ["explore", "furnish the table for two using the tray", "--lexicon", str(words),
                                "--runs", "1", "--db", db, "--json"])
    assert known.exit_code == 0, known.stderr
    assert json.loads(known.stdout)["runs"] == 1
    alone = runner.invoke(app, ["explore", "furnish the table", "--no-shipped-lexicon", "--db", db])
    assert alone.exit_code == 2 and "--no-shipped-lexicon needs --lexicon" in alone.stderr


def test_no_command_module_imports_another():
    """The commands declare options and print: what several share (options, loading, printing) is in
    modules of its own, never in another command's module."""
    import ast
    from pathlib import Path

    from semplan.cli.app import COMMANDS

    commands = {module for module, _ in COMMANDS.values()}
    folder = Path(__file__).parent.parent / "src" / "semplan" / "cli"
    for module in commands:
        tree = ast.parse((folder / (module.rsplit(".", 1)[1] + ".py")).read_text())
        imported = {node.module for node in ast.walk(tree) if isinstance(node, ast.ImportFrom) and node.module}
        assert not (imported & (commands - {module})), (module, imported & commands)


def test_the_replication_returns_its_figures_and_prints_nothing(tmp_path, capsys):
    from semplan.experiment.exploration import ExploreOptions
    from semplan.experiment.replication import Replication, replicate

    db = f"sqlite:///{tmp_path / 'r.sqlite'}"
    found = replicate(ExploreOptions(2, seed=0, db=db), follow_up=0, plot=str(tmp_path / "p.png"))
    assert isinstance(found, Replication) and found.runs == 2 and len(found.natural.rows) == 2
    assert len(found.no_tray.rows) == 2 and [w.runs for w in found.ways] == [2, 2]
    assert found.stored is None and found.capped is None and found.report is None
    assert (tmp_path / "p.png").exists()
    assert capsys.readouterr().out == ""
