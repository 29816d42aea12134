"""The command sets of the language benchmark (benchmarks/commands/) and its checker: the files are
well-formed and name only what the kitchen has, the held-out split stays apart, and the checker judges
runs by what holds in the world at the end. No coverage figure is asserted here: those are the
benchmark's to report."""

import importlib.util
import re
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest
import yaml

from semplan.language import load_lexicon
from semplan.pipeline.metrics import Metrics
from semplan.world import World, load_scene

ROOT = Path(__file__).parent.parent
COMMANDS = ROOT / "benchmarks" / "commands"
RED_TO_DINING = "move the red cup to the dining table"


@pytest.fixture(scope="module")
def bench():
    spec = importlib.util.spec_from_file_location("bench_language", ROOT / "benchmarks" / "bench_language.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module   # its dataclasses look their module up while being built
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def kitchen():
    return load_scene("kitchen")


@pytest.fixture(scope="module")
def world(kitchen):
    w = World(kitchen, visuals=False)
    yield w
    w.close()


def on(color, place="destination-table", **more):
    return {"on": {"object": {"type": "cup", "color": color}, "place": place, **more}}


@pytest.mark.parametrize("name, at_least", [("dev.yaml", 70), ("dev-2.yaml", 150), ("dev-4.yaml", 250),
                                             ("dev-5.yaml", 200)])
def test_command_files_are_well_formed(bench, kitchen, name, at_least):
    entries = bench.load_commands(COMMANDS / name, kitchen)
    assert len(entries) >= at_least
    assert {(e["style"], e["possible"]) for e in entries} == {(s, p) for s in ("human", "template")
                                                              for p in (True, False)}
    furniture = {f.name for f in kitchen.furniture}
    for e in entries:
        for item in e.get("expect", []):
            (kind,) = item
            assert kind in bench.KINDS
            if kind == "at":
                assert item["at"] in furniture
            if kind == "on":
                assert item["on"]["place"] in furniture | {"tray"}


@pytest.mark.parametrize("name", ["heldout.yaml", "dev-8.yaml", "heldout-6.yaml"])
def test_the_heldout_splits_are_well_formed(bench, kitchen, name):
    entries = bench.load_commands(COMMANDS / name, kitchen)
    assert len(entries) >= 250 and sum(e["style"] == "human" and e["possible"] for e in entries) >= 150


def test_heldout_split_stays_apart():
    def says(name):
        return {e["say"].lower() for e in yaml.safe_load((COMMANDS / name).read_text())["commands"]}
    dev, dev2 = says("dev.yaml"), says("dev-2.yaml")
    assert not dev & dev2
    assert (COMMANDS / "heldout.yaml").exists()   # the blind split: nothing in it is in a development split
    development = dev | dev2 | says("dev-3.yaml") | says("dev-4.yaml") | says("dev-5.yaml")
    assert not development & says("heldout.yaml")
    assert not (development | says("heldout.yaml")) & says("dev-6.yaml")
    assert not (development | says("dev-6.yaml") | says("heldout.yaml")) & says("dev-7.yaml")
    assert not (development | says("dev-6.yaml") | says("dev-7.yaml") | says("heldout.yaml")) & says("dev-8.yaml")
    later = development | says("dev-6.yaml") | says("dev-7.yaml") | says("dev-8.yaml") | says("heldout.yaml")
    assert not later & says("heldout-6.yaml")
    here = Path(__file__).resolve()
    readers = [p for p in [*(ROOT / "tests").rglob("*.py"), *(ROOT / "src").rglob("*.py")] if p.resolve() != here]
    assert not [p for p in readers if {"heldout.yaml", "heldout-6.yaml"} & set(re.findall(r"heldout[-\w]*\.yaml",
                                                                                    p.read_text(encoding="utf-8")))]


def test_malformed_entries_are_named(bench, kitchen):
    data = {"commands": [
        {"say": "put the red cup on the counter", "style": "human", "possible": True,
         "expect": [{"on": {"object": {"type": "cup", "color": "red"}, "place": "kitchen-counter"}}]},
        {"say": "go to the sofa", "style": "human", "possible": True, "expect": [{"at": "sofa"}]},
        {"say": "wave", "style": "human", "possible": True, "expect": [{"waved": True}]},
        {"say": "lift the purple cup", "style": "template", "possible": True, "expect": [{"holding": {"color": "purple"}}]},
        {"say": "move five cups", "style": "template", "possible": True,
         "expect": [{"on": {"object": {"type": "cup"}, "place": "destination-table", "count": 5}}]},
        {"say": "bring a knife", "style": "spoken", "possible": False},
        {"style": "human", "possible": True, "expect": [{"at": "source-table"}]},
    ]}
    problems = "\n".join(bench.command_problems(data, kitchen))
    assert "command 1 ('put the red cup on the counter'): on: place 'kitchen-counter'" in problems
    assert "at: 'sofa' is no furniture" in problems
    assert "unknown expect kind 'waved'" in problems
    assert "the scene has no {'color': 'purple'}" in problems
    assert "count 5 is more than the scene has" in problems
    assert "'style' must be human or template, not 'spoken'" in problems
    assert "needs 'lacks'" in problems
    assert "command 7: 'say' must be a non-empty string" in problems


def test_a_bare_on_key_reads_as_on(bench, kitchen, tmp_path):
    path = tmp_path / "c.yaml"   # YAML 1.1 reads a bare on: as true; the checker reads it as on
    path.write_text("commands:\n  - say: move the red cup to the dining table\n    style: template\n"
                    "    possible: true\n    expect:\n"
                    "      - on: {object: {type: cup, color: red}, place: destination-table}\n")
    (entry,) = bench.load_commands(path, kitchen)
    assert entry["expect"] == [on("red")]


def test_a_malformed_file_is_exit_2_naming_it(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("commands:\n  - say: go to the sofa\n    style: human\n    possible: true\n"
                    "    expect: [{at: sofa}]\n")
    done = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "bench_language.py"), "--commands", str(path)],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 2
    assert f"{path}: command 1 ('go to the sofa'): at: 'sofa' is no furniture" in done.stderr
    assert "Traceback" not in done.stderr


def test_the_checker_judges_what_holds_at_the_end(bench, world):
    lexicon = load_lexicon()

    def judge(*expect):
        return bench.judge_possible({"say": RED_TO_DINING, "style": "template", "expect": list(expect)}, world, lexicon)

    assert judge(on("red")).outcome == "done"
    assert judge(on("red"), {"perceived": {"type": "cup", "color": "red"}}).ok
    blue = judge(on("red"), on("blue"))
    assert (blue.outcome, blue.ok) == ("expectation unmet", False)
    assert "blue cup on destination-table, found 0" in blue.detail
    assert judge(on("blue", count=0)).ok                          # count is exact: none of the blue cups there
    assert judge({"on": {"object": {"type": "cup"}, "place": "destination-table", "count": 2}}).outcome \
        == "expectation unmet"                                    # one cup moved, not two
    assert judge({"holding": {}}).outcome == "expectation unmet"  # the cup was put down
    assert not judge(on("red", place="tray")).ok


def test_the_checker_judges_refusals(bench, world):
    lexicon = load_lexicon()
    knife = {"say": "bring the knife to the dining table", "style": "template", "possible": False}
    named = bench.judge_impossible({**knife, "lacks": ["knife", "knives"]}, world, lexicon)
    assert (named.outcome, named.ok, named.named) == ("refused", True, True)
    unnamed = bench.judge_impossible({**knife, "lacks": "fridge"}, world, lexicon)
    assert (unnamed.ok, unnamed.named) == (True, False)   # refused, but not for the fridge
    ran = bench.judge_impossible({"say": RED_TO_DINING, "style": "template", "lacks": "knife"}, world, lexicon)
    assert (ran.outcome, ran.ok) == ("not refused", False)


def test_a_refusal_names_the_lack_as_a_word(bench):
    assert bench.lack_named(["knife", "knives"], ["unknown word 'knives'"])
    assert bench.lack_named("plate", ["unknown word 'plates'"])
    assert bench.lack_named("living room", ["the scene has no Living Room"])
    assert not bench.lack_named("me", ["the scene has no such name"])
    assert not bench.lack_named("sink", ["unknown word 'sinking'"])


def test_what_the_hand_holds_follows_the_picks_and_places(bench):
    def held(picked, places):
        m = Metrics(picks=len(picked), places=places, grasps=[(name, 0.5) for name in picked])
        return bench.held_at_end(SimpleNamespace(metrics=m))

    assert held([], 0) is None
    assert held(["cup-0"], 0) == "cup-0"
    assert held(["cup-0"], 1) is None
    assert held(["cup-0", "tray"], 1) == "tray"


def test_the_report_counts_by_style_and_lists_misses(bench):
    verdicts = [bench.Verdict("a", "human", True, "done"), bench.Verdict("b", "human", True, "parse error", "x"),
                bench.Verdict("c", "template", True, "done"),
                bench.Verdict("d", "human", False, "refused", "no d", named=False),
                bench.Verdict("e", "template", False, "not refused", "ran")]
    r = bench.commands_report(verdicts, "f.yaml", [0.001, 0.003, 0.002], misses=True)
    assert (r["possible"], r["done"], r["impossible"], r["refused"], r["refused_naming_lack"]) == (3, 2, 2, 1, 0)
    assert r["by_style"]["human"]["done"] == 1 and r["by_style"]["template"]["done"] == 1
    assert r["parse_median_ms"] == pytest.approx(2.0)
    assert [m["say"] for m in r["misses"]] == ["b", "d", "e"]
    assert r["misses_by_outcome"] == {"possible: parse error": 1, "impossible: not refused": 1}
    text = "\n".join(bench.report_lines(r))
    assert "'b': parse error: x" in text and "'d': refused, not naming what is lacking" in text
