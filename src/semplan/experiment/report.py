"""An exploration as one self-contained HTML page, to look at and to share.

The page holds its data and its scripts (no network at view time): the instruction or program, Table 1
beside the paper's, the distance distributions per tray pattern and per varied value (every run's, as
histograms; a sample of runs as points: hover one for its run, click it to choose it), the statistics
with the test used, the failures ranked, and a bounded sample of runs in detail (the best, the worst,
one of each failure type, and some spread over the seeds): their table, the chosen run's base path on
a map of the room and its task tree (collapsible). Counts are aggregated by the database; the page's
size does not grow with the number of runs. Task trees travel gzip-compressed and are unpacked by
the browser when a run is chosen.
"""

from __future__ import annotations

import base64
import gzip
import html
import json
import math
import re
import statistics
from importlib import resources
from pathlib import Path
from typing import Any

from semplan.errors import SemplanError
from semplan.experiment import stats
from semplan.experiment.exploration import Exploration
from semplan.outputs import write_text
from semplan.pipeline.worlds import opened_world
from semplan.traces.store import DEFAULT_URL, StoreError, TraceStore, tree_from_rows
from semplan.world.scene import SceneError

SPREAD = 40        # runs shown in detail besides the best, the worst and one of each failure type
KINDS = 20         # failure types and statuses that get a run of their own in the sample, at most
BINS = 40          # histogram bins of a distribution, at most
GROUPS = 12        # tray patterns drawn, at most (the others together as "other")
TREE_NODES = 3000  # nodes of one run's task tree on the page, at most (the rest counted)


class ReportError(SemplanError, ValueError):
    """No such exploration, or nothing to report."""


def report_data(store: TraceStore, key: str, spread: int = SPREAD) -> dict[str, Any]:
    """Everything the page shows, as JSON data, for the exploration ``key`` (a key, a prefix or
    ``latest``): figures over every run, and ``runs`` (with paths and trees) for a bounded sample."""
    found = store.exploration_row(key)
    if found is None:
        raise ReportError(f"no exploration {key!r} in {store.url} (or the prefix is ambiguous)")
    key = found["key"]
    vary_json = json.loads(found["vary"] or "null")
    vary = (vary_json[0], tuple(vary_json[1])) if vary_json else None
    rows = store.summary_rows(key)
    if not rows:
        raise ReportError(f"exploration {key} has no runs")
    exploration = Exploration.of_rows(key, rows, vary)
    summary = exploration.summary()
    chosen = sample_runs(rows, spread)
    ids = [r["id"] for r in chosen]
    trees = dict(store.iter_tasks(key, run_ids=ids))
    paths = {rid: json.loads(evs[0]["detail"]) for rid, evs in store.exploration_events(key, "path", ids).items()}
    totals = _totals(store, key)
    compact = {str(rid): _compact(tree_from_rows(task_rows)) for rid, task_rows in trees.items()}
    reached = [r for r in exploration.natural_rows() if stats.asked(r) and r.get("distance") is not None]
    return {
        "key": key,
        "created": str(found["created"]),
        "source": found["source"],
        "scene": found["scene"],
        "params": json.loads(found["params"] or "{}"),
        "vary": [vary[0], list(vary[1])] if vary else None,
        "natural": exploration.natural_value,
        "keep_trees": found.get("keep_trees") or "all",
        "totals": totals,
        "runs": [{**_run(r), "role": role} for r, role in zip(chosen, _roles(chosen, rows), strict=True)],
        "table1": summary["by_pattern"],
        "paper": stats.PAPER_TABLE_1,
        "contrast": summary["contrast"],
        "by_param": summary["by_param"],
        "best": summary["best"],
        "contrast_by_param": summary["contrast_by_param"],
        "hist": {"by_pattern": histograms(reached, "pattern"),
                 "by_param": histograms([r for r in rows if stats.asked(r) and r.get("distance") is not None],
                                        "value", list(vary[1]) if vary else None) if vary else []},
        "failures": {"escaped": totals.pop("escaped"), "handled": sorted(store.handled_counts(key).items(),
                                                                        key=lambda kv: (-kv[1], kv[0]))},
        "map": scene_map(found["scene"]),
        "paths": {str(k): v for k, v in paths.items()},
        "trees": base64.b64encode(gzip.compress(json.dumps(compact).encode(), mtime=0)).decode(),
    }


def _totals(store: TraceStore, key: str) -> dict[str, Any]:
    """Counts over every run, by the database: runs, those that did what was asked (``reached``: the
    instruction's goal where it has one) and those that reached the scene's goal, by status, failures
    that ended runs."""
    params = {"exploration": key}
    asked = store.asked_sql()
    judged = "SUM(CASE WHEN request_met IS NOT NULL THEN 1 ELSE 0 END)" if asked != "goal_reached" else "0"
    _, counted = store.query(f"SELECT COUNT(*), SUM(CASE WHEN {asked} THEN 1 ELSE 0 END), "
                             f"SUM(CASE WHEN goal_reached THEN 1 ELSE 0 END), {judged} FROM runs "
                             "WHERE exploration = :exploration", params=params)
    _, statuses = store.query("SELECT status, COUNT(*) FROM runs WHERE exploration = :exploration "
                              "GROUP BY status ORDER BY COUNT(*) DESC, status", params=params)
    _, escaped = store.query("SELECT failure_type, COUNT(*) FROM runs WHERE exploration = :exploration AND "
                             "failure_type IS NOT NULL GROUP BY failure_type ORDER BY COUNT(*) DESC, failure_type",
                             params=params)
    return {"runs": int(counted[0][0]), "reached": int(counted[0][1] or 0), "scene_goal": int(counted[0][2] or 0),
            "judged_by": "request" if int(counted[0][3] or 0) else "scene",
            "status": {str(s): int(n) for s, n in statuses}, "escaped": [[str(t), int(n)] for t, n in escaped]}


def sample_runs(rows: list[dict[str, Any]], spread: int = SPREAD) -> list[dict[str, Any]]:
    """The runs shown in detail, at most ``spread + 2 + KINDS``: the best (shortest distance to the
    goal) and the worst (longest) of those that reached it, the first of each failure type and
    status, and ``spread`` runs evenly spread over the rest, in the order of ``rows``."""
    reached = [r for r in rows if stats.asked(r) and r.get("distance") is not None]
    picked: dict[int, dict[str, Any]] = {}
    if reached:
        for r in (min(reached, key=lambda r: r["distance"]), max(reached, key=lambda r: r["distance"])):
            picked[r["id"]] = r
    kinds: dict[str, dict[str, Any]] = {}
    for r in rows:
        for kind in (r.get("failure_type"), None if r.get("status") in ("ok", "failed") else r.get("status")):
            if kind and kind not in kinds and len(kinds) < KINDS:
                kinds[kind] = r
    picked.update({r["id"]: r for r in kinds.values()})
    rest = [r for r in rows if r["id"] not in picked]
    step = max(1, -(-len(rest) // max(1, spread)))
    picked.update({r["id"]: r for r in rest[::step][:spread]})
    return [r for r in rows if r["id"] in picked]


def _roles(chosen: list[dict[str, Any]], rows: list[dict[str, Any]]) -> list[str]:
    """Why each sampled run is shown: best, worst, its failure type or status, or sample."""
    reached = [r for r in rows if stats.asked(r) and r.get("distance") is not None]
    best = min(reached, key=lambda r: r["distance"])["id"] if reached else None
    worst = max(reached, key=lambda r: r["distance"])["id"] if reached else None
    out = []
    for r in chosen:
        if r["id"] == best:
            out.append("best")
        elif r["id"] == worst:
            out.append("worst")
        elif r.get("failure_type") or r.get("status") not in ("ok", "failed"):
            out.append(r.get("failure_type") or str(r.get("status")))
        else:
            out.append("sample")
    return out


def histograms(rows: list[dict[str, Any]], key: str, order: list[str] | None = None) -> list[dict[str, Any]]:
    """The distances of ``rows`` per value of ``key`` as histograms on one set of at most ``BINS``
    bins: [{"label", "n", "mean", "lo", "width", "counts"}]; the ``GROUPS`` largest groups (or
    ``order``), the rest together as "other"."""
    if not rows:
        return []
    lo = math.floor(min(r["distance"] for r in rows))
    hi = math.ceil(max(r["distance"] for r in rows)) + 1
    width = max(1.0, (hi - lo) / BINS)
    bins = max(1, math.ceil((hi - lo) / width))
    groups: dict[str, list[float]] = {}
    for r in rows:
        groups.setdefault(str(r.get(key) or "-"), []).append(r["distance"])
    names = [v for v in order if v in groups] if order else sorted(groups, key=lambda g: (-len(groups[g]), g))
    if len(names) > GROUPS:
        kept, others = names[:GROUPS - 1], names[GROUPS - 1:]
        groups["other"] = [d for g in others for d in groups[g]]
        names = [*kept, "other"]
    out = []
    for name in names:
        counts = [0] * bins
        for d in groups[name]:
            counts[min(bins - 1, int((d - lo) // width))] += 1
        out.append({"label": name, "n": len(groups[name]), "mean": statistics.fmean(groups[name]), "lo": lo,
                    "width": width, "counts": counts})
    return out


def _run(r: dict[str, Any]) -> dict[str, Any]:
    return {"id": r["id"], "seed": r["seed"], "value": r["value"], "status": r["status"],
            "goal": stats.asked(r), "scene_goal": bool(r["goal_reached"]),
            "request_satisfied": r.get("request_satisfied"), "request_total": r.get("request_total"),
            "goal_satisfied": r["goal_satisfied"], "goal_total": r["goal_total"],
            "distance": round(r["distance"], 3) if r["distance"] is not None else None,
            "pattern": r["pattern"] or "", "failure": r["failure_type"] or ""}


def _compact(node: dict[str, Any] | None, budget: list[int] | None = None) -> list | None:
    """[name, status, args, failure, outcome, steps, kind, children] with long arguments cut, and at
    most ``TREE_NODES`` nodes (a last child says how many more were left out)."""
    if node is None:
        return None
    budget = budget if budget is not None else [TREE_NODES]
    budget[0] -= 1
    args = " ".join(node.get("args") or [])
    failure = node.get("failure")
    fail_text = " ".join([failure["type"], *failure.get("args", [])]) if failure else ""
    children: list = []
    for i, c in enumerate(node.get("children", [])):
        if budget[0] <= 0:
            left = len(node["children"]) - i
            children.append([f"... {left} more task{'s' if left != 1 else ''} (semplan show prints them all)",
                             "", "", "", "", 0, "cut", []])
            break
        children.append(_compact(c, budget))
    return [node["name"], node["status"], args if len(args) <= 200 else args[:197] + "...",
            fail_text[:200], node.get("outcome") or "", node.get("steps") or 0, node["kind"], children]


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


def write_report(key: str, path: str | Path, *, db: str = DEFAULT_URL, title: str | None = None,
                 optimization: dict[str, Any] | None = None) -> Path:
    """Write the page for exploration ``key`` of the store at ``db`` to ``path`` (with ``optimization``,
    a study's history, importances and history plot: shown above the exploration, its best values')."""
    try:
        store = TraceStore(db, readonly=True)
    except StoreError as e:
        raise ReportError(e.describe()) from None
    try:
        data = report_data(store, key)
        if optimization is not None:
            data["optimization"] = optimization
    finally:
        store.close()
    out = Path(path)
    write_text(out, render_report(data, title or f"semplan exploration {data['key']}"))
    return out


__all__ = ["ReportError", "render_report", "report_data", "scene_map", "script_json", "write_report"]
