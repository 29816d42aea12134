"""The home's GPSR-style commands (tests/fixtures/home-commands.yaml), each run end to end through the
CLI on the apartment and judged by what the run reports at the end: where the base is, what was handed
to whom, what was said and who heard it, what the camera found, the instruction's own goal; impossible
ones refused naming why."""

from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from semplan.cli import app
from semplan.world import load_scene

FIXTURE = Path(__file__).parent / "fixtures" / "home-commands.yaml"
COMMANDS = yaml.safe_load(FIXTURE.read_text())["commands"]
CATEGORIES = {"rooms", "people", "speech", "questions", "manners"}
runner = CliRunner()


@pytest.fixture(scope="module")
def apartment():
    return load_scene("apartment")


def test_the_fixture_has_forty_commands_of_each_category():
    assert len(COMMANDS) >= 40
    assert {c["category"] for c in COMMANDS} == CATEGORIES
    for category in CATEGORIES:
        assert sum(c["category"] == category and "refused" not in c for c in COMMANDS) >= 5, category
    assert any("refused" in c for c in COMMANDS) and any("fails" in c for c in COMMANDS)


def _id(c: dict) -> str:
    return f"{c['say']} (seed {c.get('seed', 0)})"


@pytest.mark.parametrize("command", COMMANDS, ids=[_id(c) for c in COMMANDS])
def test_a_home_command_achieves_what_it_must(command, apartment):
    seed = str(command.get("seed", 0))
    result = runner.invoke(app, ["run", "--scene", "apartment", "--seed", seed, "--json", command["say"]])
    if "refused" in command:
        assert result.exit_code == 2, result.output
        assert command["refused"] in result.output
        assert "Traceback" not in result.output
        return
    run = _json(result.stdout)
    if "fails" in command:   # a failing plan is a result: exit status 1, the failure named
        assert result.exit_code == 1 and not run["success"] and run["failure"]["type"] == command["fails"]
        return
    assert result.exit_code == 0, result.output
    assert run["success"], run["failure"]
    asked = run["instruction_goal"]
    assert asked is not None
    if command.get("asked") == "unmet":   # a manner's consequence: the rules went on without it
        assert asked["satisfied"] < asked["total"], asked
    else:
        assert asked["satisfied"] == asked["total"], asked
    for item in command.get("expect", []):
        ((kind, want),) = item.items()
        if kind == "robot-in":
            x, y = run["path"][-1]
            assert apartment.room_at(x, y).name == want
        elif kind == "handed":
            assert want in run["handed"]
        elif kind == "broken":
            assert want in [b["object"] for b in run["broken"]]
        elif kind == "seen":
            assert want in run["perceived"]
        elif kind == "said":
            heard = [s["text"] for s in run["said"] if want["to"] in s["heard_by"]]
            if "text" in want:
                assert want["text"] in heard, run["said"]
            else:
                assert any(want["contains"] in text for text in heard), run["said"]
        else:
            raise AssertionError(f"unknown expectation {kind}")


def _json(text: str) -> dict:
    import json
    return json.loads(text[text.index("{"):])


def test_what_is_said_is_in_the_task_tree_and_the_store(tmp_path):
    store = f"sqlite:///{tmp_path / 'runs.sqlite'}"
    result = runner.invoke(app, ["explore", "--scene", "apartment", "say good night to anna", "--runs", "2",
                                 "--workers", "1", "--db", store])
    assert result.exit_code == 0, result.output
    rows = runner.invoke(app, ["query", "--db", store,
                               "select object, detail from events where kind = 'said' order by run_id"])
    assert rows.exit_code == 0, rows.output
    assert rows.output.count("good night") == 2 and "anna" in rows.output
    tasks = runner.invoke(app, ["query", "--db", store, "select args from tasks where name = 'say'"])
    assert tasks.exit_code == 0 and tasks.output.count("good night") == 2, tasks.output
