"""Plots of an exploration: the distance distributions per tray-load pattern and per parameter value."""

from __future__ import annotations

from pathlib import Path
from typing import IO, Any

from semplan.experiment.stats import asked
from semplan.outputs import plot_format, replacing
from semplan.world.views.render import pyplot


def plot_exploration(rows: list[dict[str, Any]], param: str | None, path: str | Path, *, title: str = "",
                     natural: list[dict[str, Any]] | None = None) -> None:
    """Box plots of distance by pattern (over ``natural`` runs, default all, that did what was asked) and,
    with a parameter, by value."""
    ok = [r for r in rows if asked(r) and r.get("distance") is not None]
    natural_ok = ok if natural is None else [r for r in natural if asked(r) and r.get("distance") is not None]
    panels = 2 if param else 1
    plt = pyplot()
    fig, axes = plt.subplots(1, panels, figsize=(6 * panels, 4.5), dpi=100, squeeze=False)
    groups: dict[str, list[float]] = {}
    for r in natural_ok:
        groups.setdefault(r.get("pattern") or "-", []).append(r["distance"])
    names = sorted(groups, key=lambda g: -len(groups[g]))
    ax = axes[0][0]
    if names:
        ax.boxplot([groups[n] for n in names])
        ax.set_xticks(range(1, len(names) + 1), [f"{n}\n({len(groups[n])})" for n in names])
    ax.set_title("distance by cups per tray trip")
    ax.set_ylabel("base distance (m)")
    if param:
        by_value: dict[str, list[float]] = {}
        for r in ok:
            if r.get("param") == param:
                by_value.setdefault(r["value"], []).append(r["distance"])
        values = sorted(by_value, key=lambda v: (len(v), v))
        ax = axes[0][1]
        if values:
            ax.boxplot([by_value[v] for v in values])
            ax.set_xticks(range(1, len(values) + 1), [f"{v}\n({len(by_value[v])})" for v in values])
        ax.set_title(f"distance by {param}")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    _save(plt, fig, path)


def plot_study(history: list[dict[str, Any]], path: str | Path | IO[bytes], *, title: str = "") -> None:
    """A study's history: each finished trial's mean metric over the runs that did what was asked
    (pruned trials hollow) with the best so far, and the share of runs that did what was asked."""
    plt = pyplot()
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4), dpi=100)
    best, line = None, []
    for t in history:
        if t.get("mean") is None or t["state"] not in ("complete", "pruned"):
            continue
        pruned = t["state"] == "pruned"
        left.scatter([t["number"]], [t["mean"]], facecolors="none" if pruned else "#3b73b9",
                     edgecolors="#3b73b9", s=24)
        if not pruned and (best is None or (t["value"] is not None and t["value"] < best[0])):
            best = (t["value"], t["mean"])
        if best is not None:
            line.append((t["number"], best[1]))
    if line:
        left.step([n for n, _ in line], [m for _, m in line], where="post", color="#d9534f", label="best so far")
        left.legend()
    left.set_xlabel("trial")
    left.set_ylabel("mean over the runs that did what was asked")
    rated = [t for t in history if t.get("rate") is not None]
    right.plot([t["number"] for t in rated], [t["rate"] for t in rated], "o", color="#5cb85c")
    right.set_ylim(-0.05, 1.05)
    right.set_xlabel("trial")
    right.set_ylabel("share of runs that did what was asked")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    _save(plt, fig, path)


def _save(plt: Any, fig: Any, path: str | Path | IO[bytes]) -> None:
    """Write the figure: to a file whole or not at all (its suffix names the format), or into a buffer
    as PNG; the figure is closed either way."""
    try:
        if isinstance(path, str | Path):
            with replacing(path) as temporary:   # whole, or not at all
                fig.savefig(str(temporary), format=plot_format(path) or "png")
        else:
            fig.savefig(path, format="png")
    finally:
        plt.close(fig)
