"""Seeing what the robot did: readable task trees, the HTML report in a real browser, and
the live PyBullet view under a virtual display."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from semplan.cli import app
from semplan.experiment.report import render_report, report_data
from semplan.lisp.types import Designator, Symbol
from semplan.plan import PlanContext, evaluate, plan_language
from semplan.plan.tasks import to_data
from semplan.traces.store import TraceStore, tree_from_rows
from semplan.world.simulation.display import display_problem
from xwd import read_xwd, shoot_gui_run

runner = CliRunner()
ROOT = Path(__file__).parent.parent
PROGRAM = """(go-to (a location (near (an object (type cup) (name cup-1)))))
(pick (an object (name cup-1)))
(go-to (a location (near (a location (name cup-goal-1)))))
(place (an object (name cup-1)) (a location (name cup-goal-1)))
"""
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser") or shutil.which("google-chrome")
XVFB = shutil.which("Xvfb")


# -- task trees -------------------------------------------------------------------------------------

def handled(body: str) -> dict:
    program = f"(define-failure f1 plan-failure) (defvar *n* 0) {body}"
    return evaluate(program, "<t>", PlanContext(plan_language())).tasks.root.to_json()


def test_a_handler_node_says_how_it_ended():
    retried = handled("(with-failure-handling ((f1 (e) (setf *n* (+ *n* 1)) (when (< *n* 2) (retry)) (return 7)))"
                      " (fail f1))")
    outcomes = [c.get("outcome") for c in retried["children"] if c["kind"] == "handler"]
    assert outcomes == ["retry", "return"]
    fell = handled("(with-failure-handling ((plan-failure (e) (return 1)))"
                   " (with-failure-handling ((f1 (e) (print 1))) (fail f1)))")
    kinds = [(c["name"], c.get("outcome")) for c in fell["children"] if c["kind"] == "handler"]
    assert kinds == [("handle f1", "fall-through"), ("handle f1", "return")]


def test_arguments_are_stored_as_data_beside_their_printed_form():
    d = Designator("a", Symbol("location"), ((Symbol("near"), (Symbol("cup-1"), 2.5)), (Symbol("on"), Symbol("t1"))))
    assert to_data(d) == {"designator": "location", "properties": {"near": ["cup-1", 2.5], "on": "t1"}}
    assert to_data(()) is None and to_data("s") == "s" and to_data(3) == 3
    tree = handled("(defun keep (x n) x) (keep (an object (type cup)) 3)")
    (call,) = [c for c in tree["children"] if c["name"] == "keep"]
    assert call["args"] == ["(an object (type cup))", "3"]
    assert call["values"] == [{"designator": "object", "properties": {"type": "cup"}}, 3]


def test_run_tree_prints_tasks_with_arguments_status_steps_and_handlers(tmp_path):
    program = tmp_path / "p.lisp"
    program.write_text(PROGRAM)
    result = runner.invoke(app, ["run", "--program", str(program), "--seed", "3", "--tree"])
    assert result.exit_code == 0, result.stderr
    lines = result.stdout
    assert "top-level" in lines and "go-to (a location (pose (" in lines     # arguments as resolved
    assert "pick (an object (name cup-1) (pose (" in lines
    assert "steps" in lines    # placing simulates physics steps
    data = json.loads(runner.invoke(app, ["run", "--program", str(program), "--seed", "3", "--json"]).stdout)
    place = next(c for c in data["tasks"]["children"] if c["name"] == "place")
    assert place["steps"] > 0 and place["values"][0]["properties"]["name"] == "cup-1"
    assert place["values"][1]["designator"] == "location" and len(place["values"][1]["properties"]["pose"]) == 3


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    """A small stored exploration with a varied parameter."""
    db = f"sqlite:///{tmp_path_factory.mktemp('db')}/runs.sqlite"
    result = runner.invoke(app, ["explore", str(ROOT / "examples" / "set-table-for-four-tray.semspec"), "--runs", "3",
                                 "--workers", "1", "--db", db, "--vary", "max-tray-load=2,nil", "--json"])
    assert result.exit_code == 0, result.stderr
    return db


def test_show_prints_a_stored_runs_tree(store):
    result = runner.invoke(app, ["show", "1", "--db", store])
    assert result.exit_code == 0, result.stderr
    assert result.stdout.startswith("run 1: seed 0,") and "transport" in result.stdout
    as_json = json.loads(runner.invoke(app, ["show", "1", "--db", store, "--json"]).stdout)
    live = TraceStore(store)
    try:
        rows = live.task_rows(1)
    finally:
        live.close()
    assert as_json["tasks"] == tree_from_rows(rows) and as_json["tasks"]["name"] == "top-level"
    assert any(r["arg_values"] not in (None, "[]") for r in rows)
    missing = runner.invoke(app, ["show", "999", "--db", store])
    assert missing.exit_code == 2 and "no such run" in missing.stderr


# -- the report -------------------------------------------------------------------------------------

def test_report_data_holds_the_tables_runs_paths_and_trees(store):
    live = TraceStore(store)
    try:
        data = report_data(live, "latest")
    finally:
        live.close()
    assert len(data["runs"]) == 6 and data["vary"] == ["max-tray-load", ["2", "nil"]] and data["natural"] == "nil"
    assert sum(r["count"] for r in data["table1"]) == 3      # Table 1: the natural runs only
    assert set(data["paths"]) == {str(r["id"]) for r in data["runs"]}
    assert data["map"]["furniture"] and data["paper"]["2+2"][4] == 211
    page = render_report(data)
    assert "<script" in page and "http://" not in page.replace("http://www.w3.org/2000/svg", "")


def test_report_cli_and_its_bad_input(store, tmp_path):
    out = tmp_path / "r.html"
    result = runner.invoke(app, ["report", "latest", "--db", store, "-o", str(out)])
    assert result.exit_code == 0, result.stderr
    assert out.stat().st_size > 10_000
    assert runner.invoke(app, ["report", "nosuchkey", "--db", store, "-o", str(out)]).exit_code == 2
    bad_dir = runner.invoke(app, ["report", "latest", "--db", store, "-o", str(tmp_path / "no" / "r.html")])
    assert bad_dir.exit_code == 2 and "does not exist" in bad_dir.stderr


def test_strings_in_the_data_cannot_end_or_escape_the_data_script():
    hostile = {"key": "k</script><script>alert(1)</script>", "source": "<!--<script>", "runs": ["</SCRIPT >&<b>"]}
    page = render_report(hostile, title="%DATA% </title><b>")
    data_script = re.search(r'<script id="data" type="application/json">(.*?)</script>', page, re.S).group(1)
    assert "<" not in data_script and ">" not in data_script and "&" not in data_script
    assert json.loads(data_script) == hostile                                # the browser reads back the same data
    assert page.count("<script") == 2 and page.count("</script>") == 2 and "<!--" not in page
    assert "<title>%DATA% &lt;/title&gt;&lt;b&gt;</title>" in page           # the title escaped and filled once


def test_the_page_styles_and_script_are_package_files_that_cannot_end_their_elements():
    from importlib import resources

    assets = resources.files("semplan") / "data" / "report"
    script, style = (assets / "report.js").read_text(encoding="utf-8"), (assets / "report.css").read_text(encoding="utf-8")
    assert "</script" not in script.lower() and "<!--" not in script and "</style" not in style.lower()
    page = render_report({"key": "k"})
    assert f"<script>\n{script}</script>" in page and f"<style>\n{style}</style>" in page
    assert "%" not in (assets / "page.html").read_text(encoding="utf-8").replace("%TITLE%", "").replace(
        "%STYLE%", "").replace("%DATA%", "").replace("%SCRIPT%", "")


@pytest.mark.skipif(CHROMIUM is None, reason="no Chromium here (Debian: apt-get install chromium); .ci/run installs it")
def test_the_report_renders_in_a_real_browser(store, tmp_path):
    page = tmp_path / "report.html"
    assert runner.invoke(app, ["report", "latest", "--db", store, "-o", str(page)]).exit_code == 0
    browser = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--virtual-time-budget=8000"]
    dom = subprocess.run(browser + ["--dump-dom", f"file://{page}#selftest"], capture_output=True, text=True,
                         timeout=120).stdout
    assert dom.count('<tr data-run="') == 6                          # every run in the table
    assert re.search(r'<circle[^>]*class="run"', dom)               # the distributions drawn
    table1 = re.search(r'<table id="table1">.*?<tbody>(.*?)</tbody>', dom, re.S).group(1)
    assert table1.count("<tr>") >= 1 and "<td>2+2</td>" in table1    # Table 1 filled, the paper's rows too
    assert 'data-chosen="' in dom and "<details" in dom              # a click chose a run: its tree is shown
    assert re.search(r'<polyline[^>]*points="', dom)                # and its path on the map
    shot = tmp_path / "report.png"
    subprocess.run(browser + ["--window-size=1280,1600", f"--screenshot={shot}", f"file://{page}#selftest"],
                   capture_output=True, timeout=120)
    assert shot.stat().st_size > 20_000


# -- the live view ------------------------------------------------------------------------------------

def test_gui_without_a_display_exits_2_and_says_how(tmp_path, monkeypatch):
    program = tmp_path / "p.lisp"
    program.write_text(PROGRAM)
    monkeypatch.delenv("DISPLAY", raising=False)
    assert display_problem() is not None
    result = runner.invoke(app, ["run", "--program", str(program), "--gui"])
    assert result.exit_code == 2 and "xvfb-run" in result.stderr
    monkeypatch.setenv("DISPLAY", ":987")
    result = runner.invoke(app, ["run", "--program", str(program), "--gui"])
    assert result.exit_code == 2 and "no X server" in result.stderr
    assert runner.invoke(app, ["run", "--program", str(program), "--gui", "--speed", "-1"]).exit_code == 2
    forever = runner.invoke(app, ["run", "--program", str(program), "--gui", "--hold", "inf"])
    assert forever.exit_code == 2 and "--hold inf" in forever.stderr


@pytest.mark.skipif(XVFB is None, reason="no Xvfb here (Debian: apt-get install xvfb); .ci/run installs it")
def test_a_gui_run_under_xvfb_is_the_same_run_and_its_window_is_not_blank(tmp_path):
    program = tmp_path / "p.lisp"
    program.write_text(PROGRAM)
    plain = subprocess.run([sys.executable, "-m", "semplan", "run", "--program", str(program), "--seed", "3",
                            "--json"], capture_output=True, text=True, timeout=120)
    shot = tmp_path / "gui.png"
    image = shoot_gui_run(["run", "--program", str(program), "--seed", "3", "--speed", "0"], shot)
    assert shot.exists() and image.std() > 5 and len({tuple(p) for p in image.reshape(-1, 3)[::31]}) > 20
    xvfb_run = shutil.which("xvfb-run")
    if xvfb_run is None:
        pytest.skip("no xvfb-run here to compare the figures")
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    gui = subprocess.run([xvfb_run, "-a", "-s", "-screen 0 1024x768x24", sys.executable, "-m", "semplan", "run",
                          "--program", str(program), "--seed", "3", "--gui", "--speed", "0", "--json"],
                         capture_output=True, text=True, timeout=300, env=env)
    assert gui.returncode == 0, gui.stderr[-2000:]
    assert json.loads(gui.stdout) == json.loads(plain.stdout)     # the same trace and figures


def test_read_xwd_reads_a_true_colour_dump(tmp_path):
    import struct

    import numpy as np

    width, height = 3, 2
    header = struct.pack(">25I", 100, 7, 2, 24, width, height, 0, 0, 32, 0, 32, 32, width * 4, 4,
                         0xFF0000, 0xFF00, 0xFF, 8, 0, 0, width, height, 0, 0, 0)
    pixels = np.array([[0x112233, 0x445566, 0x778899], [0, 0xFFFFFF, 0x010203]], dtype="<u4").tobytes()
    (tmp_path / "x.xwd").write_bytes(header + pixels)
    image = read_xwd(tmp_path / "x.xwd")
    assert image.shape == (2, 3, 3) and tuple(image[0, 0]) == (0x11, 0x22, 0x33) and tuple(image[1, 1]) == (255,) * 3
