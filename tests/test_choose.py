"""Several readings, simulation as the filter, and learned rule preferences."""

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from semplan.cli import app
from semplan.lisp import to_string
from semplan.pipeline import choose, learn, load_scores, save_scores
from semplan.pipeline.single import shipped_rule_paths
from semplan.rules import interpret, interpret_all, knowledge_context, load_rules
from semplan.semspec import read_semspec
from semplan.world import World, load_scene
from semplan.world.spatial.knowledge import SceneKnowledge

runner = CliRunner()

CLUMSY = """
;; A manner of equal rank to the default one (section 4.1), marked as an alternative:
;; it looks for a spoon before each cup, and there is no spoon.
(defrule clumsy-manner :category fusion :alternative t
  (:- [(:affectingspatialaction . transport) (:manner nil) ...]
      [(:affectingspatialaction . transport)
       (:manner
        ((:precede . (defun find-pick-spoon (o)
                       (perceive (an object (type spoon)))
                       (go-to (a location (near o)))
                       (pick o)))
         (:follow . (defun place-object (o l) (place o l)))
         (:circumstance . (defun for-all (&key actee placement action) (map action actee placement)))))
       ...]))
"""


@pytest.fixture(scope="module")
def world():
    w = World(load_scene("kitchen"))
    yield w
    w.close()


def test_the_filter_chooses_the_reading_that_works(world):
    choice = choose("put the cup on the tray on the table", world=world, seeds=3)
    assert to_string(choice.chosen.semspec) == (
        "[(:affectingspatialaction . put) (:actee . (an object (type cup))) "
        "(:placement . (a location (on (an object (type table))))) "
        "(:manner . [(:affectingspatialaction . use) (:actee . tray)])]")
    assert choice.chosen.goal_rate > 0
    rejected = {c.reading: c.rejected for c in choice.candidates if c.rejected}
    assert any("refused: the scene has no cup on the tray" in r
               for r in rejected.values())
    assert "higher scene goal rate" in choice.reason


def test_the_filter_prefers_carrying_with_the_tray(world):
    choice = choose("carry the cups to the table with the tray", world=world, seeds=3)
    assert choice.chosen.semspec["manner"] is not None
    other = next(c for c in choice.candidates if c is not choice.chosen)
    assert other.goal_rate == 0.0 and choice.chosen.goal_rate == 1.0


def test_a_single_reading_is_not_projected(world):
    choice = choose("set the table for two", world=world)
    assert choice.reason == "the only reading" and choice.chosen.runs == []


def test_alternative_rules_give_several_programs_and_learned_scores_break_the_tie(world, tmp_path):
    alt = tmp_path / "0-clumsy.rules"
    alt.write_text(CLUMSY)
    rules = load_rules([alt, *shipped_rule_paths()])
    semspec = read_semspec("[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 2)])]")
    ctx = knowledge_context(rules, knowledge=SceneKnowledge(world.scene))
    programs = interpret_all(semspec, rules, ctx=ctx)
    assert len(programs) == 2
    assert "clumsy-manner" in interpret(semspec, rules, ctx=ctx).rules_used     # file order decides the tie
    choice = choose("set the table for two", world=world, rules=rules, seeds=2)
    assert len(choice.candidates) == 2
    assert "clumsy-manner" not in choice.chosen.rules_used
    clumsy = next(c for c in choice.candidates if "clumsy-manner" in c.rules_used)
    assert clumsy.rejected.startswith("fails in every projection (perception-object-not-found")
    scores = learn([choice])
    assert scores["clumsy-manner"] < 0
    saved = tmp_path / "scores.yaml"
    save_scores(saved, scores)
    rules.score_adjustments = load_scores(saved)
    assert "clumsy-manner" not in interpret(semspec, rules, ctx=ctx).rules_used  # the learned score decides


def test_parse_cli():
    result = runner.invoke(app, ["parse", "carry the cups to the table with the tray", "--json"])
    assert result.exit_code == 0
    assert len(json.loads(result.stdout)) == 2
    result = runner.invoke(app, ["parse", "set the tabbek"])   # two edits, and not how "table" sounds
    assert result.exit_code == 2 and "did you mean 'table'" in result.stderr


def test_run_a_sentence_with_explain():
    result = runner.invoke(app, ["run", "put the cup on the tray on the table", "--explain", "--seeds", "2",
                                 "--seed", "3"])
    assert result.exit_code == 0, result.stderr
    assert "4 candidate(s)" in result.stdout and "(chosen)" in result.stdout and "rejected:" in result.stdout
    assert "seed 3: success" in result.stdout
    result = runner.invoke(app, ["run", "set the table for two using the tray", "--json"])
    data = json.loads(result.stdout)
    assert data["goal"]["satisfied"] == 2 and data["choice"]["reason"] == "the only reading"


def test_run_a_sentence_no_reading_works_exits_2():
    result = runner.invoke(app, ["run", "move the white cup to the other table"])
    assert result.exit_code == 2
    assert "the scene has no white cup (its cups are blue, green, red, yellow)" in result.stderr


def test_explore_a_sentence():
    result = runner.invoke(app, ["explore", "set the table for two using the tray", "--runs", "2", "--json",
                                 "--db", "sqlite:///:memory:"])
    assert result.exit_code == 0, result.stderr
    assert json.loads(result.stdout)["runs"] == 2


def test_learn_cli_and_scores_option(tmp_path):
    alt = tmp_path / "rules"
    alt.mkdir()
    (alt / "0-clumsy.rules").write_text(CLUMSY)
    for p in shipped_rule_paths()[0].iterdir():
        (alt / p.name).write_text(p.read_text())
    scores = tmp_path / "s.yaml"
    result = runner.invoke(app, ["learn", "set the table for two", "--runs", "2", "--rules", str(alt),
                                 "--no-shipped-rules", "--save-scores", str(scores), "--json"])
    assert result.exit_code == 0, result.stderr
    assert json.loads(result.stdout)["scores"]["clumsy-manner"] < 0
    run = runner.invoke(app, ["run", "-f", str(Path(__file__).parent.parent / "examples" / "set-table.semspec"),
                              "--rules", str(alt), "--no-shipped-rules", "--json"])
    assert run.exit_code == 1   # without the scores the clumsy manner wins the tie and fails
    result = runner.invoke(app, ["run", "set the table", "--rules", str(alt), "--no-shipped-rules", "--scores", str(scores), "--json"])
    assert result.exit_code == 0, result.stderr
