"""Filling a thing means as many as fit on it (the scene's ``holds``), the rest left where they are;
and a tray the plan makes room on is packed with each thing turned across it, so that the things it
holds fit whatever heading they stood at."""

import json

import pytest
from typer.testing import CliRunner

from semplan.cli import app
from semplan.goals.request import RequestError, request_for
from semplan.language import parse
from semplan.lisp.types import Symbol
from semplan.world import World, load_scene

runner = CliRunner()


@pytest.fixture(scope="module")
def kitchen():
    return World(load_scene("kitchen"))


def _quantity(semspec):
    actee = semspec.get("actee")
    return dict((p[0].name, p[1]) for p in actee.properties)["quantity"]


@pytest.mark.parametrize("said", ["fill up the tray with mugs", "please fill the tray with the cups"])
def test_filling_with_all_of_a_kind_is_as_many_as_fit_and_the_note_says_so(kitchen, said):
    (s, *_) = parse(said, scene=kitchen.scene)
    assert _quantity(s) == 3
    assert "3 of the 4" in str(s.get("note"))
    request = request_for(s, kitchen)   # no longer refused as four on a tray that holds three
    assert request is not None and request.conditions[0].count == 3


def test_a_number_said_or_a_plain_put_of_all_is_read_as_said(kitchen):
    (s, *_) = parse("fill the tray with two mugs", scene=kitchen.scene)
    assert _quantity(s) == 2 and s.get("note") is None
    (s, *_) = parse("put all of the mugs onto the tray", scene=kitchen.scene)
    assert _quantity(s) == Symbol("all")
    with pytest.raises(RequestError, match="holds at most 3"):
        request_for(s, kitchen)


def test_filling_runs_and_leaves_the_rest():
    result = runner.invoke(app, ["run", "fill the tray up with cups", "--seed", "1", "--json"])
    data = json.loads(result.stdout)
    assert data["success"], data["failure"]
    assert data["instruction_goal"]["satisfied"] == data["instruction_goal"]["total"]


def test_a_tray_whose_cups_fit_only_turned_is_packed_with_them_turned():
    # seed 24: the cups stand with their handles along the tray's length; packed as they are, three do
    # not fit in either order; turned across it, they do
    result = runner.invoke(app, ["run", "set three mugs onto the tray", "--seed", "24", "--json"])
    data = json.loads(result.stdout)
    assert data["success"], data["failure"]
    assert data["instruction_goal"]["unmet"] == []
    assert "turn-held" in json.dumps(data["tasks"])
