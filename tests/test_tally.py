"""The summary added up run by run (``Tally``) gives the figures the statistics give over the rows, and an
exploration holds no rows until they are asked for."""

from __future__ import annotations

import math
from typing import Any

from hypothesis import given, settings
from hypothesis import strategies as st

from semplan.experiment import stats
from semplan.experiment.exploration import Exploration, explore
from semplan.experiment.replication import SEMSPEC
from semplan.experiment.tally import tally
from semplan.experiment.worker import SourceKind, Spec
from semplan.traces.store import TraceStore

row_values = st.fixed_dictionaries({
    "value": st.sampled_from(["1", "2", "nil"]),
    "seed": st.integers(0, 50),
    "pattern": st.sampled_from(["2+2", "3+1", "2+1+1", None]),
    "distance": st.one_of(st.none(), st.floats(0.5, 40.0)),
    "goal_reached": st.booleans(),
    "request_met": st.one_of(st.none(), st.booleans()),
    "status": st.sampled_from(["ok", "failed", "error", "timeout"]),
    "failure_type": st.sampled_from([None, "object-not-found", "manipulation-failure"]),
})


def _ordered(rows: list[dict[str, Any]], param: str) -> list[dict[str, Any]]:
    return sorted(({**r, "param": param} for r in rows), key=lambda r: (r["param"], r["value"], r["seed"]))


def _close(a: Any, b: Any) -> bool:
    if isinstance(a, float) and isinstance(b, float):
        return math.isclose(a, b, rel_tol=1e-12) or (math.isnan(a) and math.isnan(b))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_close(a[k], b[k]) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_close(x, y) for x, y in zip(a, b, strict=True))
    return bool(a == b)


@settings(max_examples=60, deadline=None)
@given(st.lists(row_values, max_size=40), st.booleans())
def test_tally_gives_the_figures_of_the_rows(found: list[dict[str, Any]], varied: bool) -> None:
    # rows whose run did what was asked have a distance, as the worker records them
    found = [r if not stats.asked(r) or r["distance"] is not None else {**r, "distance": 1.0} for r in found]
    vary = ("max-tray-load", ("1", "2", "nil")) if varied else None
    rows = _ordered(found, vary[0] if vary else "")
    summary = tally(rows).summary(vary, "nil" if vary else None)
    natural = [r for r in rows if r["value"] == "nil"] if vary else rows
    assert summary["runs"] == len(rows)
    assert summary["succeeded"] == sum(1 for r in rows if stats.asked(r))
    assert summary["errors"] == sum(1 for r in rows if r["status"] == "error")
    assert summary["timeouts"] == sum(1 for r in rows if r["status"] == "timeout")
    assert _close(summary["by_pattern"], stats.by_pattern(natural))
    assert _close(summary["contrast"], stats.contrast(natural))
    if vary:
        assert _close([summary["by_param"], summary["best"]], list(stats.by_param(rows, vary[0])))
        assert _close(summary["contrast_by_param"], stats.contrast_by_param(rows, vary[0]))
    else:
        assert summary["by_param"] == [] and summary["best"] is None


def test_an_exploration_reads_its_rows_only_when_asked(tmp_path) -> None:
    db = f"sqlite:///{tmp_path / 'runs.sqlite'}"
    found = explore(Spec(SEMSPEC, SourceKind.SEMSPEC), 3, db=db)
    assert found.given is None   # the summary came from the tally, not from rows held
    summary = found.summary()
    store = TraceStore(db, readonly=True)
    try:
        rows = store.rows(found.key)
    finally:
        store.close()
    assert found.rows == rows and len(rows) == 3 == summary["runs"]
    again = Exploration.of_rows(found.key, rows).summary()
    assert _close({k: v for k, v in again.items() if k != "consequences"},
                  {k: v for k, v in summary.items() if k != "consequences"})


def test_the_rows_are_those_stored_when_the_exploration_ended(tmp_path) -> None:
    db = f"sqlite:///{tmp_path / 'runs.sqlite'}"
    first = explore(Spec(SEMSPEC, SourceKind.SEMSPEC), 2, seed=5, db=db)
    resumed = explore(Spec(SEMSPEC, SourceKind.SEMSPEC), 3, seed=5, db=db, resume=first.key)
    assert [r["seed"] for r in first.rows] == [5, 6] and [r["seed"] for r in resumed.rows] == [5, 6, 7]
