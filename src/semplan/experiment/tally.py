"""An exploration's summary added up one run at a time, so that summarizing 10^5 runs holds no rows:
counts, and each group's distances in a float array (8 bytes a run)."""

from __future__ import annotations

from array import array
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

from semplan.experiment import stats
from semplan.experiment.worker import RunStatus


@dataclass
class Tally:
    """What ``Exploration.summary`` is made of, over the runs added so far in the store's order
    (parameter, value, seed): the statistics read the distances in the order the rows would give them."""

    runs: int = 0
    succeeded: int = 0
    scene_goal: int = 0
    judged_by_request: bool = False
    errors: int = 0
    timeouts: int = 0
    ended: dict[str, int] = field(default_factory=dict)   # failure type -> runs it ended
    # (param, value) -> [runs, distances of the runs that did what was asked]
    values: dict[tuple[str, str], tuple[list[int], array]] = field(default_factory=dict)
    # (param, value) -> pattern -> distances of the runs that did what was asked (with a distance)
    patterns: dict[tuple[str, str], dict[str, array]] = field(default_factory=dict)

    def add(self, row: dict[str, Any]) -> None:
        """Count one run (a row of the store's ``runs`` table)."""
        done = stats.asked(row)
        self.runs += 1
        self.succeeded += done
        self.scene_goal += bool(row.get("goal_reached"))
        self.judged_by_request |= row.get("request_met") is not None
        self.errors += row.get("status") == RunStatus.ERROR
        self.timeouts += row.get("status") == RunStatus.TIMEOUT
        if row.get("failure_type"):
            self.ended[row["failure_type"]] = self.ended.get(row["failure_type"], 0) + 1
        group = (row.get("param") or "", row.get("value") or "")
        count, ok = self.values.setdefault(group, ([0], array("d")))
        count[0] += 1
        if done and row.get("distance") is not None:
            ok.append(row["distance"])
            by_pattern = self.patterns.setdefault(group, {})
            by_pattern.setdefault(row.get("pattern") or "-", array("d")).append(row["distance"])

    def pattern_groups(self, value: str | None) -> dict[str, array]:
        """Distances by pattern of the runs of ``value`` (all runs when ``None``), in the rows' order."""
        merged: dict[str, array] = {}
        for (_, v), groups in self.patterns.items():
            if value is None or v == value:
                for pattern, found in groups.items():
                    merged.setdefault(pattern, array("d")).extend(found)
        return merged

    def summary(self, vary: tuple[str, tuple[str, ...]] | None, natural: str | None) -> dict[str, Any]:
        """The figures of ``Exploration.summary`` that come from the runs (``natural``: the value Table 1
        is made of, ``None`` without --vary)."""
        if vary:
            by_param, best = stats.param_table(vary[0], {v: (n[0], ok) for (p, v), (n, ok) in self.values.items()
                                                         if p == vary[0]})
            contrasts = stats.contrast_table({v: _contrast(groups) for (p, v), groups in self._all_values()
                                              if p == vary[0]})
        else:
            by_param, best, contrasts = [], None, []
        groups = self.pattern_groups(natural)
        return {
            "runs": self.runs,
            "succeeded": self.succeeded,
            "scene_goal_reached": self.scene_goal,
            "judged_by": "request" if self.judged_by_request else "scene",
            "errors": self.errors,
            "timeouts": self.timeouts,
            "by_pattern": stats.pattern_table(groups),
            "by_param": by_param,
            "best": best,
            "contrast": _contrast(groups),
            "contrast_by_param": contrasts,
        }

    def _all_values(self) -> Iterable[tuple[tuple[str, str], dict[str, array]]]:
        return ((group, self.patterns.get(group, {})) for group in self.values)


def _contrast(groups: dict[str, array], a: str = "2+2", b: str = "3+1") -> dict[str, Any]:
    return stats.contrast_of(groups.get(a, array("d")), groups.get(b, array("d")), a, b)


def tally(rows: Iterable[dict[str, Any]]) -> Tally:
    """The tally of ``rows`` (the store's runs rows, in its order)."""
    found = Tally()
    for row in rows:
        found.add(row)
    return found
