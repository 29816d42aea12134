"""The named questions ``semplan query --question`` asks of one exploration: each a title and one
SELECT, made for the store it is asked of (``question``)."""

from __future__ import annotations

import json
from typing import Any

from semplan.traces.store import TraceStore

QUESTIONS = {
    "cups-on-tray": ("How many cups each run put on the tray, per trip and in all",
                     "SELECT seed, param, value, tray_loads, pattern, {asked} AS asked, goal_satisfied, goal_total "
                     "FROM runs "
                     "WHERE exploration = :exploration ORDER BY param, value, seed"),
    "failures": ("Failure types handled during the runs, by varied value and count",
                 "SELECT r.param, r.value, substr(h.name, 8) AS handled_failure, SUM(h.n) AS handled, "
                 "COUNT(DISTINCT h.run_id) AS runs FROM ({handlers}) h JOIN runs r ON r.id = h.run_id "
                 "WHERE r.exploration = :exploration "
                 "GROUP BY r.param, r.value, handled_failure ORDER BY r.param, r.value, handled DESC, handled_failure"),
    "escaped": ("Failures that ended runs, by varied value and type",
                "SELECT param, value, failure_type, COUNT(*) AS runs FROM runs "
                "WHERE failure_type IS NOT NULL AND exploration = :exploration "
                "GROUP BY param, value, failure_type ORDER BY param, value, runs DESC"),
    "patterns": ("Distance by tray-load pattern over the natural runs that did what was asked (the paper's Table 1)",
                 "SELECT pattern, COUNT(*) AS count, AVG(distance) AS avg, MIN(distance) AS min, "
                 "MAX(distance) AS max FROM runs WHERE {asked} AND exploration = :exploration "
                 "AND value = :natural GROUP BY pattern ORDER BY count DESC"),
}


def natural_value(row: dict[str, Any]) -> str:
    """The varied value an exploration's Table 1 is made of ("" when nothing was varied)."""
    vary = json.loads(row.get("vary") or "null")
    if not vary:
        return ""
    return "nil" if "nil" in vary[1] else vary[1][-1]


def question(store: TraceStore, name: str, exploration: dict[str, Any]) -> tuple[str, str, dict[str, Any]]:
    """Question ``name`` (a key of ``QUESTIONS``) about ``exploration`` (its row) in ``store``: its
    title, its SQL and the SQL's parameters. "Did what was asked" is the instruction's goal where the
    store has it, else the scene's; handler nodes come from the trees' summaries where every kept
    tree of the exploration has one (no tree is unpacked), else from the ``tasks`` rows."""
    title, sql = QUESTIONS[name]
    sql = sql.replace("{asked}", store.asked_sql()).replace("{handlers}", store.handler_nodes_sql(exploration["key"]))
    return (f"{title}: exploration {exploration['name'] or exploration['key']}", sql,
            {"exploration": exploration["key"], "natural": natural_value(exploration)})
