"""The paper's experiment (section 4.2), replicated: natural runs of "set the table for four using the
tray" (Table 1), 2+2 against 3+1 with Welch's test, the no-tray baseline over the same seeds, and the
follow-up, parameters explored to do better (stored on-tray poses, max-tray-load 2).

``replicate`` runs the explorations and returns a ``Replication``: the figures, for a caller to show.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from semplan.experiment import stats
from semplan.experiment.exploration import Exploration, ExploreOptions
from semplan.experiment.params import best_tray_poses
from semplan.experiment.plot import plot_exploration
from semplan.experiment.report import write_report
from semplan.experiment.worker import SourceKind, Spec, prepare_spec
from semplan.traces.store import TraceStore
from semplan.world import Scene, load_scene

SENTENCE = "set the table for four using the tray"
SEMSPEC = ("[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 4)]) "
           "(:manner . [(:affectingspatialaction . use) (:actee . tray)])]")
NO_TRAY = "[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 4)])]"

Explorer = Callable[[str, Spec, ExploreOptions], Exploration]   # (what is run, spec, options) -> its runs


@dataclass
class Way:
    """One way of setting the table and the distances of its runs that reached the goal."""

    name: str
    runs: int
    distances: list[float]

    @property
    def summary(self) -> dict[str, Any]:
        return stats.summary(self.distances)


@dataclass
class Replication:
    """What the replication found: the natural runs (Table 1, the loads, the go-arounds), the 2+2
    against 3+1 contrast, the no-tray baseline, the follow-up's ways and the best of them, and the files
    written (the plot; the natural runs' report, if asked)."""

    runs: int
    seed: int
    scene: str
    db: str
    natural: Exploration
    goal_tables: list[str]
    go_arounds: dict[str, float]
    contrast: dict[str, Any]
    max_load: int
    loads_of_four: int
    no_tray: Exploration
    tray_against_plain: dict[str, Any] | None   # {"tray", "plain" (mean m), "p", "better"}
    follow_up: int
    stored_from: dict[str, Any] | None = None   # the natural run whose on-tray poses were stored
    stored_poses: int = 0
    stored: Exploration | None = None
    capped: Exploration | None = None
    ways: list[Way] = field(default_factory=list)
    closeness: dict[str, Any] = field(default_factory=dict)   # against the paper: stats.paper_closeness
    params: dict[str, Any] = field(default_factory=dict)      # the program's parameters every run was given
    plot: str = ""
    report: Path | None = None

    @property
    def holds(self) -> bool | None:
        """Whether the paper's finding (2+2 drives less than 3+1) holds at 5%; ``None``: not decided."""
        p = self.contrast["welch"]["p"]
        if not (self.contrast["a_summary"]["count"] and self.contrast["b_summary"]["count"]) or p is None:
            return None
        return bool(self.contrast["difference"] > 0 and p < 0.05)

    @property
    def best(self) -> tuple[float, str] | None:
        """The way that reached the goal in at least 90% of its runs with the least driving: (mean, name)."""
        scored = [(w.summary["mean"], w.name) for w in self.ways
                  if w.summary["mean"] is not None and w.summary["count"] >= 0.9 * w.runs]
        return min(scored) if scored else None


def replicate(options: ExploreOptions, *, scene: str = "kitchen", follow_up: int = 100, plot: str,
              report: str | None = None, explorer: Explorer | None = None, params: dict[str, Any] | None = None,
              scene_params: dict[str, Any] | None = None, preferred: dict | None = None) -> Replication:
    """Section 4.2: ``options.runs`` natural runs of the tray program from ``options.seed``, the
    no-tray baseline over the same seeds, and (``follow_up`` > 0) that many runs of each follow-up plan;
    draws the natural runs' distributions to ``plot`` and writes their page to ``report``.
    ``explorer`` makes each exploration (default: ``options.explore``; a caller may show progress).
    ``params`` (the program's, as text: ``{"drive-weight": "0.4"}``), ``scene_params`` and ``preferred``
    on-tray poses (a ``--params`` file's) hold in every exploration, each program given those it reads."""
    make = explorer or (lambda _what, spec, o: o.explore(spec))
    world = tuple(sorted((scene_params or {}).items()))
    given_poses = tuple((k, tuple(tuple(p) for p in v)) for k, v in (preferred or {}).items())

    def spec(source: str, extra: dict[str, Any] | None = None, tray: tuple = ()) -> Spec:
        plain = Spec(source, SourceKind.SEMSPEC, scene, world)
        reads = prepare_spec(plain, load_scene(scene, dict(world))).parameters if params or extra else set()
        given = {k: v for k, v in {**(params or {}), **(extra or {})}.items() if k in reads}
        return replace(plain, params=tuple(sorted(given.items())), preferred=tray or given_poses)

    natural_spec = spec(SEMSPEC)
    natural = make(f"{options.runs} natural runs", natural_spec, options)
    rows = natural.rows
    tables = destination_tables(load_scene(scene, dict(world)))
    loads = [int(n) for r in rows if r.get("goal_reached") for n in (r.get("pattern") or "").split("+") if n]
    no_tray = make("the no-tray baseline", spec(NO_TRAY), options)
    tray_d, plain_d = _ok(rows), _ok(no_tray.rows)
    found = Replication(options.runs, options.seed, scene, options.db, natural, tables,
                        go_arounds_by_pattern(options.db, natural.key, tables), stats.contrast(rows),
                        max(loads, default=0), loads.count(4), no_tray, _against(tray_d, plain_d), follow_up,
                        ways=[Way("the tray, natural", len(rows), tray_d),
                              Way("no tray (one cup at a time)", len(no_tray.rows), plain_d)],
                        closeness=stats.paper_closeness(rows), params=dict(natural_spec.params))
    if follow_up > 0:
        follow = replace(options, runs=follow_up)
        run3, poses = best_tray_poses(rows)
        if run3 is not None and len(poses) >= 3:
            found.stored_from, found.stored_poses = run3, len(poses)
            stored = (("tray", tuple(map(tuple, poses))),)
            found.stored = make("stored on-tray poses", spec(SEMSPEC, tray=stored), follow)
            found.ways.append(Way(f"the tray, seed {run3['seed']}'s on-tray poses", follow_up, _ok(found.stored.rows)))
        found.capped = make("max-tray-load 2", spec(SEMSPEC, {"max-tray-load": "2"}), follow)
        found.ways.append(Way("the tray, max-tray-load 2", follow_up, _ok(found.capped.rows)))
    plot_exploration(rows, None, plot, title=f"{len(rows)} natural runs of \"{SENTENCE}\"", natural=rows)
    found.plot = plot
    if report:
        found.report = write_report(natural.key, report, db=options.db,
                                    title=f'semplan demo: {len(rows)} natural runs of "{SENTENCE}"')
    return found


def _ok(rows: list[dict]) -> list[float]:
    return [r["distance"] for r in rows if r.get("goal_reached")]


def _against(tray: list[float], plain: list[float]) -> dict[str, Any] | None:
    """The tray's mean distance against the no-tray one, with Welch's p (``None`` without both)."""
    if not tray or not plain:
        return None
    a, b = stats.summary(tray)["mean"], stats.summary(plain)["mean"]
    return {"tray": a, "plain": b, "p": stats.welch(tray, plain)["p"], "better": a < b}


def destination_tables(scene: Scene) -> list[str]:
    """The furniture the scene's goal places stand on."""
    return sorted({t for t in (scene.location_support(g.location) for g in scene.goal) if t is not None})


def go_arounds_by_pattern(db: str, key: str, tables: list[str]) -> dict[str, float]:
    """Mean number of go-arounds of ``tables`` per run, by tray pattern (from the stored events)."""
    if not tables:
        return {}
    names = {f"table_{i}": t for i, t in enumerate(tables)}   # one bound parameter per table
    store = TraceStore(db)
    try:
        _, rows = store.query(
            "SELECT r.pattern, AVG(CAST(e.detail AS FLOAT)) FROM runs r JOIN events e ON e.run_id = r.id "
            f"WHERE e.kind = 'go-around' AND e.object IN ({', '.join(':' + n for n in names)}) "
            "AND r.goal_reached AND r.exploration = :exploration GROUP BY r.pattern ORDER BY COUNT(*) DESC",
            params={**names, "exploration": key})
    finally:
        store.close()
    return {p: float(m) for p, m in rows}
