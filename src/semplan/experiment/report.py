"""An exploration as one self-contained HTML page, to look at and to share.

The page holds its data and its scripts (no network at view time): the instruction or program, Table 1
beside the paper's, the distance distributions per tray pattern and per varied value (hover a point
for its run, click it to choose the run), the statistics with the test used, every run in a table,
the chosen run's base path on a map of the room and its task tree (collapsible), and the failures
ranked. Task trees travel gzip-compressed and are unpacked by the browser when a run is chosen.
"""

from __future__ import annotations

import base64
import gzip
import html
import json
import re
from collections import Counter
from importlib import resources
from pathlib import Path
from typing import Any

from semplan.errors import SemplanError
from semplan.experiment import stats
from semplan.experiment.exploration import Exploration
from semplan.outputs import write_text
from semplan.pipeline.worlds import opened_world
from semplan.plan.tasks import Kind
from semplan.traces.store import DEFAULT_URL, StoreError, TraceStore, tree_from_rows
from semplan.world.scene import SceneError


class ReportError(SemplanError, ValueError):
    """No such exploration, or nothing to report."""


def report_data(store: TraceStore, key: str) -> dict[str, Any]:
    """Everything the page shows, as JSON data, for the exploration ``key`` (a key, a prefix or ``latest``)."""
    found = store.exploration_row(key)
    if found is None:
        raise ReportError(f"no exploration {key!r} in {store.url} (or the prefix is ambiguous)")
    key = found["key"]
    vary_json = json.loads(found["vary"] or "null")
    vary = (vary_json[0], tuple(vary_json[1])) if vary_json else None
    rows = store.rows(key)
    if not rows:
        raise ReportError(f"exploration {key} has no runs")
    exploration = Exploration(key, rows, vary)
    summary = exploration.summary()
    trees = store.exploration_tasks(key)
    paths = {rid: json.loads(evs[0]["detail"]) for rid, evs in store.exploration_events(key, "path").items()}
    handled_by_handler: Counter[str] = Counter()   # failures a handler took, by type
    for task_rows in trees.values():
        for t in task_rows:
            if t["kind"] == Kind.HANDLER:   # its first argument is the failure type it handled
                handled_by_handler[str(json.loads(t["arg_values"] or "[null]")[0])] += 1
    escaped = Counter(r["failure_type"] for r in rows if r["failure_type"])
    compact = {str(rid): _compact(tree_from_rows(task_rows)) for rid, task_rows in trees.items()}
    return {
        "key": key,
        "created": str(found["created"]),
        "source": found["source"],
        "scene": found["scene"],
        "params": json.loads(found["params"] or "{}"),
        "vary": [vary[0], list(vary[1])] if vary else None,
        "natural": exploration.natural_value,
        "runs": [_run(r) for r in rows],
        "table1": summary["by_pattern"],
        "paper": stats.PAPER_TABLE_1,
        "contrast": summary["contrast"],
        "by_param": summary["by_param"],
        "best": summary["best"],
        "contrast_by_param": summary["contrast_by_param"],
        "failures": {"escaped": escaped.most_common(), "handled": handled_by_handler.most_common()},
        "map": scene_map(found["scene"]),
        "paths": {str(k): v for k, v in paths.items()},
        "trees": base64.b64encode(gzip.compress(json.dumps(compact).encode(), mtime=0)).decode(),
    }


def _run(r: dict[str, Any]) -> dict[str, Any]:
    return {"id": r["id"], "seed": r["seed"], "value": r["value"], "status": r["status"],
            "goal": bool(r["goal_reached"]), "goal_satisfied": r["goal_satisfied"], "goal_total": r["goal_total"],
            "distance": round(r["distance"], 3) if r["distance"] is not None else None,
            "pattern": r["pattern"] or "", "failure": r["failure_type"] or ""}


def _compact(node: dict[str, Any] | None) -> list | None:
    """[name, status, args, failure, outcome, steps, kind, children] with long arguments cut."""
    if node is None:
        return None
    args = " ".join(node.get("args") or [])
    failure = node.get("failure")
    fail_text = " ".join([failure["type"], *failure.get("args", [])]) if failure else ""
    return [node["name"], node["status"], args if len(args) <= 200 else args[:197] + "...",
            fail_text[:200], node.get("outcome") or "", node.get("steps") or 0, node["kind"],
            [_compact(c) for c in node.get("children", [])]]


def scene_map(scene: str) -> dict[str, Any] | None:
    """The room and the furniture's footprints (as loaded), for drawing paths; ``None`` if the scene
    cannot be loaded any more."""
    try:
        with opened_world(scene) as world:
            rect = world.room
            furniture = []
            for body in world.bodies.values():
                if not body.movable:
                    f = world.footprint(body.id)
                    furniture.append([body.name, round(f.x0, 3), round(f.y0, 3), round(f.x1, 3), round(f.y1, 3)])
            return {"room": [rect.x0, rect.y0, rect.x1, rect.y1], "furniture": furniture}
    except (SceneError, OSError, ValueError):   # moved, edited, or a model that no longer loads
        return None


def render_report(data: dict[str, Any], title: str = "semplan exploration") -> str:
    """The page: data and scripts inline. The page, its styles and its script are the files of
    ``semplan/data/report``; each ``%NAME%`` of the page is filled once (what is filled in is not
    searched again), the title HTML-escaped, the data as JSON inside its ``<script>`` element."""
    values = {"TITLE": html.escape(title), "STYLE": _asset("report.css"), "DATA": script_json(data),
              "SCRIPT": _asset("report.js")}
    return _SLOT.sub(lambda m: values[m.group(1)], _asset("page.html"))


_SLOT = re.compile(r"%(TITLE|STYLE|DATA|SCRIPT)%")


def script_json(data: Any) -> str:
    """``data`` as JSON that can stand inside a ``<script>`` element whatever its strings hold: every
    ``<``, ``>`` and ``&`` is written as a ``\\u`` escape (a JSON string may say ``\\u003c``), so that
    neither ``</script>`` nor ``<!--<script>`` (which would make the browser look past the next
    ``</script>``) can appear in the element."""
    text = json.dumps(data, separators=(",", ":"))
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


def _asset(name: str) -> str:
    """One of the report's files, shipped in the package."""
    return (resources.files("semplan") / "data" / "report" / name).read_text(encoding="utf-8")


def write_report(key: str, path: str | Path, *, db: str = DEFAULT_URL, title: str | None = None) -> Path:
    """Write the page for exploration ``key`` of the store at ``db`` to ``path``."""
    try:
        store = TraceStore(db, readonly=True)
    except StoreError as e:
        raise ReportError(e.describe()) from None
    try:
        data = report_data(store, key)
    finally:
        store.close()
    out = Path(path)
    write_text(out, render_report(data, title or f"semplan exploration {data['key']}"))
    return out


__all__ = ["ReportError", "render_report", "report_data", "scene_map", "script_json", "write_report"]
