"""Experiments judged by the request, parameter search (``semplan optimize``), learning checked on
held-out seeds, and how close the demo is to the paper."""

import json
import os
import sqlite3
import subprocess
import sys
import time

from typer.testing import CliRunner

from semplan.cli import app
from semplan.experiment import stats
from semplan.experiment.optimization import parse_space
from semplan.traces.store import TraceStore

runner = CliRunner()


# -- experiments judged by the request -----------------------------------------------------------------

def test_explore_counts_the_runs_that_did_what_the_sentence_asked(tmp_path):
    db = f"sqlite:///{tmp_path / 'runs.sqlite'}"
    result = runner.invoke(app, ["explore", "move the red cup to the dining table", "--runs", "2", "--db", db,
                                 "--json"])
    assert result.exit_code == 0, result.output
    summary = json.loads(result.stdout)
    assert summary["judged_by"] == "request"
    assert summary["succeeded"] == 2                 # the cup is on the dining table every time
    assert summary["scene_goal_reached"] == 0        # the scene's goal (the table set for four) is not
    assert sum(p["count"] for p in summary["by_pattern"]) == 2   # Table 1 is over the runs that did it
    rows = TraceStore(db).rows(summary["exploration"])
    assert [(r["request_met"], r["request_satisfied"], r["request_total"]) for r in rows] == [(True, 1, 1)] * 2
    asked = runner.invoke(app, ["query", "--question", "cups-on-tray", "--db", db, "--json"])
    assert [r["asked"] for r in json.loads(asked.stdout)] == [1, 1]
    patterns = runner.invoke(app, ["query", "--question", "patterns", "--db", db, "--json"])
    assert json.loads(patterns.stdout)[0]["count"] == 2
    exported = runner.invoke(app, ["export", summary["exploration"], "--format", "jsonl", "--db", db])
    assert [json.loads(line)["request_met"] for line in exported.stdout.splitlines()] == [True, True]
    text = runner.invoke(app, ["explore", "move the red cup to the dining table", "--runs", "1", "--db", db])
    assert "1 runs, 1 did what was asked (0 reached the scene's goal), 0 errors" in text.stdout


def test_a_program_is_judged_by_the_scene_goal():
    rows = [{"goal_reached": True, "request_met": None}, {"goal_reached": False}, {"goal_reached": False,
                                                                                    "request_met": True}]
    assert [stats.asked(r) for r in rows] == [True, False, True]


def test_an_older_store_without_the_request_columns_reads_them_as_unknown(tmp_path):
    path = tmp_path / "old.sqlite"
    db = f"sqlite:///{path}"
    result = runner.invoke(app, ["explore", "move the red cup to the dining table", "--runs", "1", "--db", db,
                                 "--json", "--name", "old"])
    assert result.exit_code == 0, result.output
    with sqlite3.connect(path) as conn:   # as an older semplan wrote it: no request columns
        for column in ("request_met", "request_satisfied", "request_total"):
            conn.execute(f"ALTER TABLE runs DROP COLUMN {column}")
    store = TraceStore(db, readonly=True)
    try:
        (row,) = store.rows(store.exploration_row("old")["key"])
        assert row["request_met"] is None and row["goal_reached"] is False
        assert store.asked_sql() == "goal_reached"
    finally:
        store.close()
    asked = runner.invoke(app, ["query", "--question", "cups-on-tray", "--db", db, "--json"])
    assert asked.exit_code == 0, asked.output
    assert [r["asked"] for r in json.loads(asked.stdout)] == [0]


# -- semplan optimize --------------------------------------------------------------------------------

# carries cup-1 to its goal place, then drives *k* more times: fewer than 2 fails, each one more drives
# once more, so the best k is 2 (all runs succeed, the fewest navigations)
K_PROGRAM = """(defvar *k* 0)
(go-to (a location (near (an object (type cup) (name cup-1)))))
(pick (an object (name cup-1)))
(go-to (a location (near (a location (name cup-goal-1)))))
(place (an object (name cup-1)) (a location (name cup-goal-1)))
(dolist (i (list 1 2 3 4 5 6))
  (when (<= i *k*)
    (go-to (a location (near (an object (name (nth (mod i 2) (list 'source-table 'destination-table)))))))))
(when (< *k* 2) (fail plan-failure 'too-few))
"""


def k_study(tmp_path, *extra: str) -> list[str]:
    program = tmp_path / "k.lisp"
    program.write_text(K_PROGRAM)
    return ["optimize", "--program", str(program), "--scene-param", "cups=1", "--space", "k=0..4:int",
            "--metric", "navigations", "--seeds", "2", "--db", f"sqlite:///{tmp_path / 'runs.sqlite'}",
            "--save-params", str(tmp_path / "best.yaml"), *extra]


def test_optimize_finds_the_known_best_and_a_resumed_study_goes_on(tmp_path):
    result = runner.invoke(app, k_study(tmp_path, "--name", "k", "--trials", "10", "--confirm", "3", "--json"))
    assert result.exit_code == 0, result.output
    found = json.loads(result.stdout)
    assert found["best"] == {"k": 2}
    assert found["best_score"] == {"rate": 1.0, "mean": 4.0, "runs": 2}
    assert found["trials"] == 10 == len([t for t in found["history"] if t["state"] in ("complete", "pruned")])
    confirmation = found["confirmation"]
    assert confirmation["seeds"] == [2, 4] and "p" in confirmation
    assert confirmation["best"]["rate"] == 1.0 and confirmation["natural"]["rate"] == 0.0   # *k* 0 fails
    assert "k" in found["importances"]
    # the parameter file: what run reads with --params
    assert "k: 2" in (tmp_path / "best.yaml").read_text()
    run = runner.invoke(app, ["run", "--program", str(tmp_path / "k.lisp"), "--scene-param", "cups=1",
                              "--params", str(tmp_path / "best.yaml")])
    assert run.exit_code == 0 and "navigations 4" in run.stdout
    # the trials' runs are stored as explorations
    store = TraceStore(f"sqlite:///{tmp_path / 'runs.sqlite'}")
    assert {e["name"] for e in store.explorations()} >= {"k#0", "k#best", "k#natural"}
    store.close()
    resumed = runner.invoke(app, ["optimize", "--resume", "k", "--trials", "12", "--confirm", "0", "--json",
                                  "--db", f"sqlite:///{tmp_path / 'runs.sqlite'}",
                                  "--save-params", str(tmp_path / "best.yaml")])
    assert resumed.exit_code == 0, resumed.output
    again = json.loads(resumed.stdout)
    assert (again["trials"], again["ran"], again["best"]) == (12, 2, {"k": 2})
    page = runner.invoke(app, ["report", "--study", "k", "--db", f"sqlite:///{tmp_path / 'runs.sqlite'}",
                               "-o", str(tmp_path / "study.html")])
    assert page.exit_code == 0, page.output
    html = (tmp_path / "study.html").read_text()
    assert '"optimization":{"study":"k"' in html and '"importances":{"k":' in html and '"plot":"iVBOR' in html
    taken = runner.invoke(app, k_study(tmp_path, "--name", "k", "--trials", "1"))
    assert taken.exit_code == 2 and "--resume k continues it" in taken.output


def test_the_first_trial_is_the_natural_plan_and_may_stay_the_best(tmp_path):
    # *k* is 2 by default: the natural plan is the best, and 3..4 only add drives
    args = [a if a != "k=0..4:int" else "k=3..4:int" for a in k_study(tmp_path, "--trials", "3", "--confirm", "2")]
    (tmp_path / "k.lisp").write_text(K_PROGRAM.replace("(defvar *k* 0)", "(defvar *k* 2)"))
    result = runner.invoke(app, [*args, "--name", "n", "--json"])
    assert result.exit_code == 0, result.output
    found = json.loads(result.stdout)
    first = found["history"][0]
    assert first["natural"] and first["params"] == {} and first["mean"] == 4.0
    assert all(not t["natural"] and t["params"]["k"] in (3, 4) for t in found["history"][1:])
    assert found["best_is_natural"] and found["best"] == {} and found["best_trial"] == 0
    assert found["confirmation"] is None   # nothing to set, so nothing to confirm
    text = runner.invoke(app, [*args, "--name", "n2"])
    assert text.exit_code == 0, text.output
    assert "the natural plan (the program's own values)" in text.stdout and "nothing to confirm" in text.stdout
    page = runner.invoke(app, ["report", "--study", "n", "--db", f"sqlite:///{tmp_path / 'runs.sqlite'}",
                               "-o", str(tmp_path / "n.html")])
    assert page.exit_code == 0, page.output
    without = runner.invoke(app, [*args, "--name", "n3", "--no-natural-first", "--json"])
    assert without.exit_code == 0, without.output
    found = json.loads(without.stdout)
    assert not any(t["natural"] for t in found["history"])
    assert found["best"] == {"k": min(t["params"]["k"] for t in found["history"])}


def test_a_study_shared_by_two_processes(tmp_path):
    args = [sys.executable, "-m", "semplan", *k_study(tmp_path, "--trials", "14", "--confirm", "0", "--json")]
    env = {**os.environ, "COLUMNS": "200"}
    first = subprocess.Popen([*args, "--name", "shared"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env,
                             cwd=tmp_path)
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:   # the second joins once the first has made the study
            if (tmp_path / "runs.sqlite").exists():
                with sqlite3.connect(tmp_path / "runs.sqlite", timeout=30) as conn:
                    try:
                        if conn.execute("SELECT 1 FROM studies WHERE study_name = 'shared'").fetchall():
                            break
                    except sqlite3.OperationalError:
                        pass
            time.sleep(0.2)
        second = subprocess.run([sys.executable, "-m", "semplan", "optimize", "--resume", "shared", "--trials", "14",
                                 "--confirm", "0", "--json", "--db", f"sqlite:///{tmp_path / 'runs.sqlite'}",
                                 "--save-params", str(tmp_path / "best2.yaml")],
                                capture_output=True, text=True, env=env, cwd=tmp_path, timeout=300)
        out, errors = first.communicate(timeout=300)
    finally:
        if first.poll() is None:
            first.kill()
    assert first.returncode == 0, errors
    assert second.returncode == 0, second.stderr
    a, b = json.loads(out), json.loads(second.stdout)
    # the two ran one study: its trials are both processes' (one more may finish while the other stops)
    assert 14 <= max(a["trials"], b["trials"]) <= 15
    assert a["ran"] + b["ran"] == max(a["trials"], b["trials"])
    assert b["ran"] >= 1


def test_the_same_seed_gives_the_same_study(tmp_path):
    histories = []
    for store in ("a", "b"):
        (tmp_path / store).mkdir()
        args = k_study(tmp_path / store, "--space", "tray-scale=0.8..1.2", "--name", "same", "--trials", "4",
                       "--confirm", "0", "--json")
        result = runner.invoke(app, args)
        assert result.exit_code == 0, result.output
        histories.append([(t["params"], t["state"], t["value"]) for t in json.loads(result.stdout)["history"]])
    assert histories[0] == histories[1] and len(histories[0]) == 4


def test_bad_space_exits_2_naming_the_option(tmp_path):
    for space, expected in (("k", "expected NAME=LOW..HIGH"), ("k=4..0", "LOW must be below HIGH"),
                            ("k=1..2:weird", "expected :int, :float or :log"), ("k=1.5..3:int", "whole numbers"),
                            ("nosuch=1..2", "the program reads *nosuch*")):
        args = k_study(tmp_path, "--name", "bad", "--trials", "1")
        args[args.index("k=0..4:int")] = space
        result = runner.invoke(app, args)
        assert result.exit_code == 2, (space, result.output)
        assert "--space" in result.output and expected in result.output, (space, result.output)


def test_bad_metric_sampler_and_resume_exit_2(tmp_path):
    for extra, expected in ((["--metric", "speed"], "--metric speed: expected one of distance"),
                            (["--sampler", "grid"], "--sampler grid: expected one of auto"),
                            (["--space", "k=1..2", "--space", "k=0,1"], "each parameter once")):
        result = runner.invoke(app, [*k_study(tmp_path, "--name", "bad", "--trials", "1"), *extra])
        assert result.exit_code == 2 and expected in result.output, result.output
    missing = runner.invoke(app, ["optimize", "--resume", "nope", "--db", f"sqlite:///{tmp_path / 'r.sqlite'}"])
    assert missing.exit_code == 2 and "--resume nope: no study with this name" in missing.output


def test_parse_space_kinds():
    assert parse_space("drive-weight=0..4").text == "drive-weight=0..4"
    assert parse_space("base-candidates=1..30:int").kind == "int"
    assert parse_space("max-tray-load=2,3,nil").choices == ("2", "3", "nil")
    assert parse_space("*softness*=0.1..1:log").name == "softness"


# -- the demo says how close it is ---------------------------------------------------------------------

def test_paper_closeness_ratios_and_chi_square():
    rows = ([{"goal_reached": True, "pattern": "2+2", "distance": 9.0}] * 211
            + [{"goal_reached": True, "pattern": "3+1", "distance": 10.2}] * 41
            + [{"goal_reached": True, "pattern": "2+1+1", "distance": 10.45}] * 88)
    same = stats.paper_closeness(rows)   # the paper's frequencies at half its distances
    assert same["ratios"] == {"3+1": 0.5, "2+2": 0.5, "2+1+1": 0.5}
    assert abs(same["ratio"] - 0.5) < 1e-9 and same["p"] > 0.99
    other = stats.paper_closeness([{"goal_reached": True, "pattern": "1+1+1+1", "distance": 30.0}] * 50)
    assert other["ratios"] == {} and other["p"] < 1e-6
    assert other["frequencies"][-1] == {"pattern": "1+1+1+1", "count": 50, "share": 1.0, "paper_count": 0,
                                        "paper_share": 0.0}


def test_the_demo_says_how_close_it_is_in_80_columns(tmp_path):
    result = subprocess.run([sys.executable, "-m", "semplan", "demo", "--runs", "6", "--follow-up", "2",
                             "--workers", "1"], cwd=tmp_path,   # the store, plot and page where a user's go
                            capture_output=True, text=True, env={**os.environ, "COLUMNS": "80"}, timeout=300)
    assert result.returncode == 0, result.stderr
    assert max(len(line) for line in result.stdout.splitlines()) <= 80
    text = " ".join(result.stdout.split())
    assert "mean distance, semplan / the paper: " in text
    assert "chi-square test of the frequencies against the paper's: chi2 = " in text
    assert "The paper does not give its world's size" in text


# -- learning that is checked ------------------------------------------------------------------------

def test_learn_holdout_checks_the_learned_choice_on_other_seeds(tmp_path):
    result = runner.invoke(app, ["learn", "carry the cups to the table with the tray", "move the red cup to the "
                                 "dining table", "--runs", "1", "--holdout", "2", "--json",
                                 "--save-scores", str(tmp_path / "s.yaml")])
    assert result.exit_code == 0, result.output
    checked = json.loads(result.stdout)["holdout"]
    assert checked["seeds"] == [1, 2]
    carry, move = checked["sentences"]
    assert carry["candidates"] == 2 and isinstance(carry["holds"], bool)
    assert len(carry["held_out_scores"]) == 2
    assert move["holds"] is None   # one candidate: nothing to check
    assert set(checked["rules"]) == set(json.loads(result.stdout)["scores"])


def test_the_demo_takes_a_params_file(tmp_path):
    (tmp_path / "best.yaml").write_text("params:\n  max-tray-load: 1\nscene_params:\n  tray-scale: 1.1\n")
    result = runner.invoke(app, ["demo", "--runs", "2", "--follow-up", "0", "--workers", "1", "--params",
                                 str(tmp_path / "best.yaml"), "--db", f"sqlite:///{tmp_path / 'd.sqlite'}",
                                 "--plot", str(tmp_path / "d.png"), "--report", str(tmp_path / "d.html")])
    assert result.exit_code == 0, result.output
    assert "max-tray-load 1, tray-scale 1.1" in result.output and "seeds 0..1, max-tray-load 1" in result.output
    store = TraceStore(f"sqlite:///{tmp_path / 'd.sqlite'}")
    natural = min(store.explorations(), key=lambda e: e["created"])
    assert json.loads(natural["params"]) == {"max-tray-load": "1"} and natural["scene"] == "kitchen"
    assert {r["pattern"] for r in store.rows(natural["key"])} == {"1+1+1+1"}   # one cup per trip
    store.close()
